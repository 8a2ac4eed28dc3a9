# expect: 5:34: a cycle
name: h
links:
  - name: l1
    joint: &j {name: q1, spring: *j}
