# Lecture 1 (ME G511, Lecture 24), the planar 2R arm with slender uniform links:
# the final result "tau_i = M_i1 theta1_ddot + M_i2 theta2_ddot + H_i + G_i", typed
# from the slides in their notation (S2 = sin(theta2), C12 = cos(theta1 + theta2)).
# Check with: eomgen check models/two_link_planar.yaml models/two_link_planar.expected.yaml
#
# Slips in the slides (the final result below is right; tests/check_test.cpp):
# - the slides call link 2's centre-of-mass speed "the velocity of the end of link 2";
#   x2, y2 are the centre of mass (L1 + L2/2 along the arm), not the end;
# - "the mass of each link is assumed to be a point mass located at the center of
#   mass" contradicts the I = m L^2/12 used right after: the links are slender rods;
# - two lines of the v2^2 derivation show "L1 L2 (theta1_dot + theta1_dot theta2_dot)"
#   where theta1_dot^2 is meant (the next line has it right), and one writes
#   "S1 C1 S2 - S2" for S1 C1 S2 - C1 S1 S2 = 0 (extraction artefacts, most likely).
M:
  - ["(m1/3 + m2)*L1^2 + m2*L1*L2*C2 + m2*L2^2/3", "m2*(L1*L2*C2/2 + L2^2/3)"]
  - ["m2*(L1*L2*C2/2 + L2^2/3)", "m2*L2^2/3"]
H:
  - "-m2*L1*L2*S2*theta1_dot*theta2_dot - m2*L1*L2*S2*theta2_dot^2/2"
  - "m2*L1*L2*S2*theta1_dot^2/2"
G:
  - "(m1/2 + m2)*g*L1*C1 + m2*g*L2*C12/2"
  - "m2*g*L2*C12/2"
tau:
  - "((m1/3 + m2)*L1^2 + m2*L1*L2*C2 + m2*L2^2/3)*theta1_ddot + m2*(L1*L2*C2/2 + L2^2/3)*theta2_ddot
     - m2*L1*L2*S2*theta1_dot*theta2_dot - m2*L1*L2*S2*theta2_dot^2/2
     + (m1/2 + m2)*g*L1*C1 + m2*g*L2*C12/2"
  - "m2*(L1*L2*C2/2 + L2^2/3)*theta1_ddot + m2*L2^2/3*theta2_ddot + m2*L1*L2*S2*theta1_dot^2/2
     + m2*g*L2*C12/2"
# The energies of the slides (V with the base at height 0).
T: "m1*L1^2*theta1_dot^2/6 + m2*L1^2*theta1_dot^2/2 + m2*L1*L2*C2*(theta1_dot^2 + theta1_dot*theta2_dot)/2
    + m2*L2^2*(theta1_dot + theta2_dot)^2/6"
V: "(m1/2 + m2)*g*L1*S1 + m2*g*L2*S12/2"
