# expect: 4:24: uses \def, which is not allowed
name: h
parameters:
  m: {value: 1, latex: '\def\x{\x}\x'}
links:
  - name: l1
    joint: {name: q1}
    mass: m
    com: [1, 0, 0]
