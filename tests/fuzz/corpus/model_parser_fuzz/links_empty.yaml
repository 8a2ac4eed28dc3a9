# expect: 3:8: links must be a non-empty list
name: bad
links: []
