# expect: 7:12: frame name 'link1' is already the name of a link
name: bad
links:
  - name: link1
    joint: {name: q1}
frames:
  - {name: link1, parent: link1}
