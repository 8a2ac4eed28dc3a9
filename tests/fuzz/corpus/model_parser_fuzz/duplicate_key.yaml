# expect: 7:5: duplicate key 'mass' in a link
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    mass: 2
