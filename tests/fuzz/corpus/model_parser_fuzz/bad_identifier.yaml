# expect: 2:7: name '2link' is not an identifier
name: 2link
links:
  - name: link1
    joint: {name: q1}
