# expect: 5:19: coordinate name 'x_dot' is reserved
name: bad
links:
  - name: link1
    joint: {name: x_dot, type: prismatic, axis: [1, 0, 0]}
