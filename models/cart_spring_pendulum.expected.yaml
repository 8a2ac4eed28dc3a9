# Lecture 1 (ME G511, Lecture 24), first example: a massless block on a spring k
# carrying a pendulum of length l with a point mass m; coordinates x and theta.
# The exact nonlinear equations (the pendulum bob is at (x + l sin(theta), -l cos(theta))):
#   m x_ddot + m l cos(theta) theta_ddot - m l sin(theta) theta_dot^2 + k x = 0
#   m l cos(theta) x_ddot + m l^2 theta_ddot + m g l sin(theta) = 0
# The slides linearize from the start: they write the bob's displacement as
# x + l theta and its velocity as x_dot + l theta_dot (small angles), and later
# sin(theta) = theta, so their equations m (x_ddot + l theta_ddot) + k x = 0 and
# m l (x_ddot + l theta_ddot) + m g l theta = 0 are the linearization of these at
# theta = 0 (eomgen derive --linearize reproduces them, and their
# omega^2 = g / (l + m g / k)). Their V = k x^2/2 + m g l (1 - cos(theta)) differs from
# eomgen's only by the constant m g l (eomgen measures height from the pivot); given
# here, it passes as "ok (equal up to the constant m*g*l ...)".
M:
  - ["m", "m*l*cos(theta)"]
  - ["m*l*cos(theta)", "m*l^2"]
H: ["-m*l*sin(theta)*theta_dot^2", "0"]
G: ["k*x", "m*g*l*sin(theta)"]
tau:
  - "m*x_ddot + m*l*cos(theta)*theta_ddot - m*l*sin(theta)*theta_dot^2 + k*x"
  - "m*l*cos(theta)*x_ddot + m*l^2*theta_ddot + m*g*l*sin(theta)"
T: "m*(x_dot^2 + 2*l*cos(theta)*x_dot*theta_dot + l^2*theta_dot^2)/2"
V: "k*x^2/2 - m*g*l*cos(theta)"
