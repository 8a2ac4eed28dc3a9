# expect: 5:29: unknown joint type 'spherical'
name: bad
links:
  - name: link1
    joint: {name: q1, type: spherical}
