# expect: 10:7: inertia of link 'link1' breaks the triangle inequality: principal moments 0.5, 0.5, 1.5, and 0.5 + 0.5 < 1.5 (each principal moment must be at most the sum of the other two)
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
