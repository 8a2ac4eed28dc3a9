# expect: 7:26: parent 'link9' of frame 'tool' is not a link
name: bad
links:
  - name: link1
    joint: {name: q1}
frames:
  - {name: tool, parent: link9}
