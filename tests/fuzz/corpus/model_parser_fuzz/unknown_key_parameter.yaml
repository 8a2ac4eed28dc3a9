# expect: 4:18: unknown key 'unit' in parameter 'm1'
name: bad
parameters:
  m1: {value: 1, unit: kg}
links:
  - name: link1
    joint: {name: q1}
