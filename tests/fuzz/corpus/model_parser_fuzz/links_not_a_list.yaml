# expect: 4:3: links must be a non-empty list
name: bad
links:
  link1: {joint: {name: q1}}
