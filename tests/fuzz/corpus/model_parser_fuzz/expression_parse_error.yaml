# expect: 8:11: cannot parse expression 'm1*(2+'
name: bad
parameters:
  m1: 1
links:
  - name: link1
    joint: {name: q1}
    mass: m1*(2+
