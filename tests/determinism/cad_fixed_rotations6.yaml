# A seeded random 6-joint chain with CAD decimals and fixed joints whose rotations
# are CAD decimals: its documents wrote the same coefficient as a fraction in one
# run and as a decimal in another (exact or floating by GiNaC's order).
name: fixrot6
gravity: [0.7813772704*g, -0.5839818545*g, 0.2200335315*g]
parameters:
  Jm1: 0.000058731955
  r1: -94.35569423
  Jm3: 0.000028956596
  r3: -74.7139233
  k6: 33.00419141
  Jm6: 0.000021713822
  r6: -50.6363139
  g: 9.80665
links:
  - name: link1
    joint: {name: q1, type: prismatic, axis: [1, 0, 0], spring: {stiffness: 18.14457279, rest: -0.2694587534}, damping: 1.793655654, rotor: {inertia: Jm1, gear_ratio: r1}, friction: {viscous: 0.4168960406, coulomb: 0.4536161219, smoothing: 0.05213319318}}
    origin: {xyz: [0.3420133607, -0.1929831285, -0.2496878314], rpy: [2.67971222, 2.2815, 0.7853981634]}
    mass: 5.299150842
    com: [0.1486223382, -0.03676061278, -0.1122440262]
    inertia: {ixx: 0.04374586305, iyy: 0.0389258858, izz: 0.04380603655, ixy: 0.0005877543584, ixz: -0.0004099888657, iyz: 0.0009927881977}
  - name: link2
    joint: {type: fixed}
    origin: {xyz: [0.224306241, 0.3316196698, 0.1830971055], rpy: [1.268723222, 0.3495920508, -1.304157537]}
    mass: 2.011047017
    com: [0.1787872819, 0.1772466706, -0.009601149075]
    inertia: {ixx: 0.01691892447, iyy: 0.01659020606, izz: 0.01867020484, ixy: 0.0005215747831, ixz: 0.0003914432181, iyz: 0.00111775429}
  - name: link3
    joint: {name: q3, type: prismatic, axis: [-0.03511496241, 0.4791558524, 0.8770271424], rotor: {inertia: Jm3, gear_ratio: r3}, friction: {viscous: 0.6874099754, coulomb: 0.3101406784, smoothing: 0.07225959379}}
    origin: {xyz: [-0.33463319, 0.2969679027, 0.156458515], rpy: [0.6386875202, 0, 0.7853981634]}
    mass: 7.556193684
    com: [-0.1418226202, 0.008536642656, -0.1514267521]
    inertia: {ixx: 0.0405898594, iyy: 0.04397415187, izz: 0.06317096145, ixy: -0.01616153263, ixz: -0.01256422321, iyz: -0.006068233647}
  - name: link4
    joint: {type: fixed}
    origin: {xyz: [0.2009110372, 0.3226573593, -0.3541963523], rpy: [1.665960742, -0.005978811549, 0]}
    mass: 5.648949309
    com: [-0.10197893, 0.101033556, -0.1230751707]
    inertia: {ixx: 0.01780650871, iyy: 0.01380159161, izz: 0.01416471009, ixy: -0.000055110873, ixz: 0.003775654106, iyz: -0.000342481691}
  - name: link5
    joint: {type: fixed}
    origin: {xyz: [0.231851371, -0.2220437468, -0.2798572618], rpy: [0, 3.1415926536, -0.1839084659]}
    mass: 7.967660269
    com: [-0.1606670079, -0.08221019387, 0.1525164253]
    inertia: {ixx: 0.0520368924, iyy: 0.05650379487, izz: 0.04367163347, ixy: -0.01046847883, ixz: 0.0003618142936, iyz: -0.0003580600122}
  - name: link6
    joint: {name: q6, type: revolute, axis: [0.2085720575, 0.2043847821, -0.9564123366], spring: {stiffness: k6, rest: 0.1913389746}, damping: 0.3674133235, rotor: {inertia: Jm6, gear_ratio: r6}, friction: {viscous: 0.9868695256, coulomb: 0.6103502329, smoothing: 0.05307782116}}
    origin: {xyz: [-0.008828241423, 0.0607911515, 0.384854708], rpy: [0, -1.5707963268, 3.1415926536]}
    mass: 1.853239271
    com: [0.0410115961, -0.09707559095, 0.134463093]
    inertia: {ixx: 0.01552080883, iyy: 0.0125644185, izz: 0.0109052586, ixy: -0.0006704914067, ixz: 0.001534814191, iyz: 0.005901035577}
