# expect: 5:55: unknown friction model 'stribeck'
name: bad
links:
  - name: link1
    joint: {name: q1, friction: {coulomb: 0.5, model: stribeck}}
