# expect: 10:7: breaks the triangle inequality
name: bad
parameters:
  I1: 0.5
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    inertia:
      ixx: I1
      iyy: I1
      izz: 3*I1
