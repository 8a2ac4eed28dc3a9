# A CAD export's 6-joint chain with angles typed to 9 digits (3.14159265 for pi,
# -1.5707963268 for -pi/2), oblique axes, two prismatic joints: some parameters are
# dependent only to about 1e-9 (regressor_test).
name: typed_pi_cad6
gravity: [0, 0, -9.80665]
links:
  - name: part1
    joint: {name: q1, type: prismatic, axis: [-0.127752, 0.274230, -0.953141]}
    origin: {xyz: [0.111413929, -0.0986508, -0.0827156478], rpy: [3.14159265, 3.14159265, 3.14159265]}
    mass: 4.1455021
    com: [0.091434454, 0.05988629, 0.060224159]
    inertia: {ixx: 0.012633093, iyy: 0.016115816, izz: 0.010338877, ixy: -0.0026795835, ixz: 0.0011722543, iyz: -0.00069126163}
  - name: part2
    joint: {name: q2, type: revolute, axis: [0, 1, 0]}
    origin: {xyz: [-0.22990536, -0.1126316, -0.07211598], rpy: [-1.5707963268, -0.884246, 1.5707963268]}
    mass: 4.045144959
    com: [-0.1085683, 0.1002011438, -0.1462432]
    inertia: {ixx: 0.019279071, iyy: 0.020804562, izz: 0.01164068, ixy: 0.0038482925, ixz: 0.0025488249, iyz: -0.0041487712}
  - name: part3
    joint: {name: q3, type: revolute, axis: [0.238529, -0.777569, 0.581799]}
    origin: {xyz: [0.0100119997, -0.11792295, 0.2644351], rpy: [3.14159265, 0, 1.76023118]}
    mass: 3.188168
    com: [0.073954767, -0.01459255, -0.1444377221]
    inertia: {ixx: 0.019575915, iyy: 0.01253467, izz: 0.018030379, ixy: -0.0037031216, ixz: 0.00068716707, iyz: 0.0034755966}
  - name: part4
    joint: {name: q4, type: revolute}
    dh: {a: -0.12252189, alpha: 3.1415926536, d: 0, theta: 0}
    mass: 2.8195859
    com: [0.1412298245, -0.03718716123, -0.0702587903]
    inertia: {ixx: 0.023679891, iyy: 0.014384131, izz: 0.025152967, ixy: -0.0026886712, ixz: -0.0023084837, iyz: 0.0020233321}
  - name: part5
    joint: {name: q5, type: prismatic, axis: [0.9652, -0.005119, 0.1795]}
    origin: {xyz: [-0.23990699, 0.2771775, 0.0639481], rpy: [-1.5707963268, 3.14159265, 1.5707963268]}
    mass: 4.75465
    com: [-0.138696, 0.0641806, 0.0436710488]
    inertia: {ixx: 0.028018833, iyy: 0.018796801, izz: 0.030267274, ixy: 0.0069488307, ixz: 0.0076487335, iyz: -0.0038900102}
