# expect: 5:47: unknown key 'ratio' in a rotor
name: bad
links:
  - name: link1
    joint: {name: q1, rotor: {inertia: 0.001, ratio: 50}}
