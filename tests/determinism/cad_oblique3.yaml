# A CAD-like model on which outputs once differed from run to run with the address layout
# (found by an outside audit; tests/determinism_test.sh).
name: rand1
gravity: [0.9291790411*g, -0.05897759214*g, -0.3648944412*g]
parameters:
  b3: 1.539348828
  g: 9.80665
links:
  - name: link1
    joint: {name: q1, type: revolute, axis: [1, 0, 0]}
    origin: {xyz: [-0.0726406909, 0.03967495014, -0.3779527094], rpy: [0.2288598793, 0, -1.180831024]}
    mass: 3.791933749
    com: [-0.1463833211, -0.03875480542, -0.1186179037]
    inertia: {ixx: 0.02624163784, iyy: 0.03683478396, izz: 0.03331712378, ixy: 0.001362023297, ixz: -0.006430054585, iyz: 0.0004782912202}
  - name: link2
    joint: {name: q2, type: prismatic, axis: [0.1346708132, 0.08766630805, -0.9870047571], damping: 1.681364227}
    origin: {xyz: [-0.2816623714, 0.2557013753, 0.1466295248], rpy: [-1.850302446, -1.852056444, -1.5707963268]}
    mass: 6.931882921
    com: [0.1506148386, -0.01123611226, -0.09038064455]
    inertia: {ixx: 0.01743142025, iyy: 0.05114577569, izz: 0.04913849305, ixy: 0.007057947508, ixz: 0.007284274391, iyz: -0.003426742491}
  - name: link3
    joint: {name: q3, type: revolute, axis: [-0.2263010696, -0.9713841247, -0.07211593505], damping: b3}
    origin: {xyz: [0.2603902507, -0.2683941868, -0.0998824028], rpy: [0, -1.928568731, 0]}
    mass: 0.3448493823
    com: [-0.0950021149, -0.03152447431, -0.1576315053]
    inertia: {ixx: 0.002495059847, iyy: 0.001818595085, izz: 0.002552649821, ixy: -0.0002427412364, ixz: -0.0001305464685, iyz: 0.000008327863}
