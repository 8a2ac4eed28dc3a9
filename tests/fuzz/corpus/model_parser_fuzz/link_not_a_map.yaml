# expect: 4:5: a link must be a mapping
name: bad
links:
  - link1
