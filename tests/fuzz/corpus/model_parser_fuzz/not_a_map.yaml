# expect: 2:1: the model must be a mapping
- name: bad
- links: []
