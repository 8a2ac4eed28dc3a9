# expect: 4:22: doc is not valid UTF-8
name: h
parameters:
  m: {value: 1, doc: "mass Ã"}
links:
  - name: l1
    joint: {name: q1}
    mass: m
