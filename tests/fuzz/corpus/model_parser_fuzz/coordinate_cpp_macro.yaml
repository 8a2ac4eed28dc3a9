# expect: 5:19: coordinate name 'linux' is a macro
name: h
links:
  - name: l1
    joint: {name: linux}
    mass: 1
