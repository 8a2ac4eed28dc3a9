# expect: 7:19: duplicate coordinate name 'q1'
name: bad
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {name: q1}
