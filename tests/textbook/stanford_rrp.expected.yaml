# Typed from the textbook form of the spherical (Stanford-type) RRP arm with the
# mass m3 at the end of the boom, d3 from the shoulder (S2 = sin(theta2)).
M:
  - ["I1 + I2 + m3*d3^2*S2^2", "0", "0"]
  - ["0", "I2 + m3*d3^2", "0"]
  - ["0", "0", "m3"]
H:
  - "2*m3*d3^2*S2*C2*theta1_dot*theta2_dot + 2*m3*d3*S2^2*theta1_dot*d3_dot"
  - "-m3*d3^2*S2*C2*theta1_dot^2 + 2*m3*d3*theta2_dot*d3_dot"
  - "-m3*d3*S2^2*theta1_dot^2 - m3*d3*theta2_dot^2"
G: ["0", "-m3*g*d3*S2", "m3*g*C2"]
