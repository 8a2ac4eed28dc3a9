# Typed from the textbook form (C2 = cos(theta2), C23 = cos(theta2 + theta3), ...).
# The waist's own inertia I1 is isotropic, so it enters M11 alone.
M:
  - ["I1 + (m2*lc2^2 + m3*a2^2)*C2^2 + m3*lc3^2*C23^2 + 2*m3*a2*lc3*C2*C23", "0", "0"]
  - ["0", "m2*lc2^2 + m3*(a2^2 + lc3^2 + 2*a2*lc3*C3)", "m3*(lc3^2 + a2*lc3*C3)"]
  - ["0", "m3*(lc3^2 + a2*lc3*C3)", "m3*lc3^2"]
G: ["0", "(m2*lc2 + m3*a2)*g*C2 + m3*lc3*g*C23", "m3*lc3*g*C23"]
