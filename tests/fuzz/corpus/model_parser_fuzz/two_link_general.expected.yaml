# Lecture 2 (NPTEL, Collaborative Robots, week 6 lecture 27: Newton-Euler for the
# 2R arm with l_c1, l_c2, I1, I2), its closed form
#   tau = [I11 I12; I21 I22] qdd + [h11 h12; h21 h22] [theta1_dot^2; theta2_dot^2]
#         + [c11; c21] theta1_dot*theta2_dot + [gamma1; gamma2]
# with (the standard entries of that form; the slide shows them as an image)
#   I11 = m1 lc1^2 + I1 + m2 (l1^2 + lc2^2 + 2 l1 lc2 C2) + I2
#   I12 = I21 = m2 (lc2^2 + l1 lc2 C2) + I2,   I22 = m2 lc2^2 + I2
#   h11 = 0, h12 = -m2 l1 lc2 S2, h21 = m2 l1 lc2 S2, h22 = 0
#   c11 = -2 m2 l1 lc2 S2, c21 = 0
#   gamma1 = (m1 lc1 + m2 l1) g C1 + m2 lc2 g C12, gamma2 = m2 lc2 g C12
# H below is built from those centripetal and Coriolis terms.
#
# Slip in the lecture: it says the four centripetal entries h11, h12, h21, h22 are
# "all different". They are not: h11 = h22 = 0 for the 2R arm (h_ii is the
# Christoffel symbol Gamma_iii = 1/2 dM_ii/dq_i, and M_11, M_22 depend on theta2
# only, M_22 not at all), and h21 = -h12. Likewise c21 = 0 (the Coriolis term
# theta1_dot*theta2_dot does not act on joint 2). tests/check_test.cpp checks this.
M:
  - ["m1*lc1^2 + I1 + m2*(l1^2 + lc2^2 + 2*l1*lc2*C2) + I2", "m2*(lc2^2 + l1*lc2*C2) + I2"]
  - ["m2*(lc2^2 + l1*lc2*C2) + I2", "m2*lc2^2 + I2"]
H:
  - "0*theta1_dot^2 + (-m2*l1*lc2*S2)*theta2_dot^2 + (-2*m2*l1*lc2*S2)*theta1_dot*theta2_dot"
  - "(m2*l1*lc2*S2)*theta1_dot^2 + 0*theta2_dot^2 + 0*theta1_dot*theta2_dot"
G:
  - "(m1*lc1 + m2*l1)*g*C1 + m2*lc2*g*C12"
  - "m2*lc2*g*C12"
