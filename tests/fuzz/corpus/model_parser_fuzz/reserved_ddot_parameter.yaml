# expect: 4:3: parameter name 'v_ddot' is reserved
name: bad
parameters:
  v_ddot: 1
links:
  - name: link1
    joint: {name: q1}
