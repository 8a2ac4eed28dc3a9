# expect: 7:59: the gear ratio is zero
name: bad
parameters:
  r: 0
links:
  - name: link1
    joint: {name: q1, rotor: {inertia: 0.001, gear_ratio: r}}
