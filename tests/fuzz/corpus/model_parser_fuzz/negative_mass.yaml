# expect: 8:11: negative mass of link 'link1'
name: bad
parameters:
  m1: 2.0
links:
  - name: link1
    joint: {name: q1}
    mass: -m1
