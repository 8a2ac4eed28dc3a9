# Typed from the textbook form (S2 = sin(theta2), C2 = cos(theta2)); J1 is the
# arm's inertia about its centre of mass, so the arm adds m1 L1^2/4 about the axis.
M:
  - ["J1 + m1*L1^2/4 + m2*L1^2 + m2*L2^2*S2^2/3", "-m2*L1*L2*C2/2"]
  - ["-m2*L1*L2*C2/2", "m2*L2^2/3"]
H:
  - "2*m2*L2^2*S2*C2*theta1_dot*theta2_dot/3 + m2*L1*L2*S2*theta2_dot^2/2"
  - "-m2*L2^2*S2*C2*theta1_dot^2/3"
G: ["0", "-m2*g*L2*S2/2"]
