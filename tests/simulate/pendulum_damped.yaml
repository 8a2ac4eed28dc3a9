# A simple pendulum (a point mass m on a massless rod of length l) with viscous
# damping b in its pivot, for the simulator's energy balance: in free motion
# E(0) - E(t) = E_dissipated(t) = integral of b thetadot^2 dt (tests/simulate_test.cpp).
name: pendulum_damped
title: Simple pendulum with viscous damping
gravity: [0, -g, 0]
parameters:
  m: 1.5
  l: 0.8
  b: {value: 0.25, doc: 'viscous damping of the pivot, N m s/rad'}
  g: 9.81
links:
  - name: rod
    joint: {name: theta, type: revolute, axis: [0, 0, 1], damping: b}
    mass: m
    com: [l, 0, 0]
