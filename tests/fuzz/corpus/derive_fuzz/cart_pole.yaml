# The cart–pole (inverted pendulum on a cart): a cart of mass mc on a horizontal
# rail, pushed by a force; a pole with a point mass m at distance l from its pivot,
# theta = 0 upright, counter-clockwise positive. The textbook linear model
# (Åström & Murray, "Feedback Systems", 2.1; Ogata) about the upright position.
# Only the cart is driven: the pole's joint is passive (underactuated).
name: cart_pole
title: Cart-pole, point-mass pole
gravity: [0, -g, 0]
parameters:
  mc: {value: 1.0, latex: 'm_c', doc: 'mass of the cart'}
  m: {value: 0.2, doc: 'mass at the tip of the pole'}
  l: {value: 0.5, doc: 'length of the pole'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: cart
    joint: {name: x, type: prismatic, axis: [1, 0, 0]}
    mass: mc
  - name: pole
    joint: {name: theta, type: revolute, axis: [0, 0, 1], actuated: false}
    mass: m
    com: [0, l, 0]
