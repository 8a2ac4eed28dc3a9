# expect: 7:17: function 'tan' called without an argument
name: bad
links:
  - name: link1
    joint: {name: q1}
    mass: 1
    com: [0, 0, sin(cos(tan()))]
