# expect: 6:5: gives more than one of origin, dh, mdh
name: bad
links:
  - name: link1
    joint: {name: q1}
  - name: link2
    joint: {name: q2}
    dh: {a: 1}
    mdh: {a: 1}
