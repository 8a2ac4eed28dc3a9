# expect: 2:1: missing key 'links'
name: bad
parameters:
  m1: 1
