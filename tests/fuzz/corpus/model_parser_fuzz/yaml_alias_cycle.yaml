# expect: 3:8: a cycle
name: h
x: &x [*x]
links: []
