# Lecture 1 (ME G511, Lecture 24), first example: a massless block on a spring of
# stiffness k slides along x and carries a simple pendulum of length l with a point
# mass m at its end. x is the block's displacement from the spring's rest position;
# theta is the pendulum's angle from the downward vertical (at theta = 0 the mass
# hangs at (x, -l)). Gravity along -y.
# Expected (Lagrange): m x_ddot + m l cos(theta) theta_ddot - m l sin(theta) theta_dot^2 + k x = 0,
#                      m l^2 theta_ddot + m l cos(theta) x_ddot + m g l sin(theta) = 0.
name: cart_spring_pendulum
title: Massless block on a spring carrying a pendulum
gravity: [0, -g, 0]
parameters:
  m: {value: 1.0, doc: 'pendulum bob mass (a point mass)'}
  l: {value: 1.0, doc: 'pendulum length'}
  k: {value: 10.0, doc: 'spring stiffness'}
  g: {value: 9.81, doc: 'acceleration of gravity'}
links:
  - name: block
    joint: {name: x, type: prismatic, axis: [1, 0, 0], spring: {stiffness: k, rest: 0}}
    mass: 0
  - name: pendulum
    joint: {name: theta, type: revolute, axis: [0, 0, 1]}
    mass: m
    com: [0, -l, 0]
