# tau = M qdd + H + G - Q with Q = J^T F typed by hand (see the model file).
tau:
  - "(m1/3 + m2)*L1^2*theta1_ddot + m2*L2^2/3*(theta1_ddot + theta2_ddot) + m2*L1*L2*C2*(theta1_ddot + theta2_ddot/2) - m2*L1*L2*S2*(theta1_dot*theta2_dot + theta2_dot^2/2) + (m1/2 + m2)*L1*g*C1 + m2*L2*g*C12/2 + Fx*(L1*S1 + L2*S12) - Fy*(L1*C1 + L2*C12) - Nz - Fn*(L1*C2 + L2)"
  - "m2*L2^2/3*(theta1_ddot + theta2_ddot) + m2*L1*L2*C2*theta1_ddot/2 + m2*L1*L2*S2*theta1_dot^2/2 + m2*L2*g*C12/2 + Fx*L2*S12 - Fy*L2*C12 - Fn*L2"
