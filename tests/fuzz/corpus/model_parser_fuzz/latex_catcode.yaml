# expect: 5:12: uses \catcode, which is not allowed
name: h
parameters:
  m:
    latex: "\\catcode`\\^^M=13"
    value: 1
links:
  - name: l1
    joint: {name: q1}
    mass: m
    com: [1, 0, 0]
