# expect: 5:19: coordinate name 'constexpr' is a C++ keyword
name: h
links:
  - name: l1
    joint: {name: constexpr}
    mass: 1
