# expect: 4:24: has a '}' without its '{'
name: h
parameters:
  m: {value: 1, latex: 'm}\end{document}'}
links:
  - name: l1
    joint: {name: q1}
    mass: m
    com: [1, 0, 0]
