# expect: 3:8: YAML syntax
name: bad
  links: 3
