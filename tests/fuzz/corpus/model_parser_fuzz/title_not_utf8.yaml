# expect: 3:8: title is not valid UTF-8 (byte 255 at position 5)
name: h
title: "arm ÿ"
links:
  - name: l1
    joint: {name: q1}
