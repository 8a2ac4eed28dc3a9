# expect: 7:12: a fixed joint cannot have a rotor or friction
name: bad
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {type: fixed, friction: {viscous: 0.1}}
