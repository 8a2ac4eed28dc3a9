# expect: 6:5: unknown key 'masss' in a link
name: bad
links:
  - name: link1
    joint: {name: q1}
    masss: 1
