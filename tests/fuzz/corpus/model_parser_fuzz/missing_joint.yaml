# expect: 4:5: link 'link1' has no 'joint'
name: bad
links:
  - name: link1
    mass: 1
