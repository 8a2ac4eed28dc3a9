# expect: 5:43: negative Coulomb friction
name: bad
links:
  - name: link1
    joint: {name: q1, friction: {coulomb: -0.5}}
