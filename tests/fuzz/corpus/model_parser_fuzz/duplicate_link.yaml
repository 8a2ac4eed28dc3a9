# expect: 8:11: duplicate link name 'arm'
name: bad
links:
  - name: arm
    joint: {name: q1}
  - name: link2
    joint: {name: q2}
  - name: arm
    joint: {name: q3}
