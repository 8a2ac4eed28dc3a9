# expect: 2:1: missing key 'name'
title: no name
links:
  - name: link1
    joint: {name: q1}
