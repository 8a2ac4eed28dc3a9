# expect: 6:32: unknown key 'offset' in dh
name: bad
links:
  - name: link1
    joint: {name: q1}
    dh: {a: 0, alpha: 0, d: 0, offset: 0}
