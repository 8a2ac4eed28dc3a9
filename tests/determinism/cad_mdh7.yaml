# A CAD-like model on which outputs once differed from run to run with the address layout
# (found by an outside audit; tests/determinism_test.sh).
name: mdh7
gravity: [4.937172207, -2.44139695, 8.117882207]
links:
  - name: link1
    joint: {name: q1, type: revolute}
    mdh: {a: 0.2988427563, alpha: 1.5707963268, d: -0.2968408173, theta: -1.5707963268}
    mass: 2.633349687
    com: [-0.08862975516, -0.09805216494, -0.02196947765]
    inertia: {ixx: 0.01690838921, iyy: 0.01613132891, izz: 0.0260220155, ixy: -0.0001574629458, ixz: 0.0006389300883, iyz: 0.001332692016}
  - name: link2
    joint: {name: q2, type: revolute}
    mdh: {a: -0.3905647796, alpha: 1.152192725, d: -0.1845587136, theta: 0}
    mass: 0.3287536638
    com: [0.1320190919, -0.1382155676, -0.09296027817]
    inertia: {ixx: 0.002017359754, iyy: 0.002880660752, izz: 0.002958595595, ixy: 0.0001277959831, ixz: -0.000018534992, iyz: 0.000034721875}
  - name: link3
    joint: {name: q3, type: revolute, spring: {stiffness: 41.00056709, rest: -0.1205538284}}
    mdh: {a: 0.1411601951, alpha: -1.5707963268, d: -0.2095271885, theta: 0}
    mass: 1.044621523
    com: [0.1871312204, -0.1139983851, 0.06870606504]
    inertia: {ixx: 0.00916786528, iyy: 0.007704442354, izz: 0.004744771317, ixy: -0.0006164285344, ixz: 0.0001593043954, iyz: 0.0006274216823}
  - name: link4
    joint: {name: q4, type: revolute}
    mdh: {a: -0.2084086299, alpha: 0, d: -0.277165628, theta: 0}
    mass: 2.780657485
    com: [0.1005299679, -0.1899212517, -0.05112589097]
    inertia: {ixx: 0.02014406402, iyy: 0.01627367306, izz: 0.01607487169, ixy: 0.0002593758884, ixz: -0.0002787865566, iyz: -0.001082337714}
  - name: link5
    joint: {name: q5, type: prismatic}
    mdh: {a: 0.2522050224, alpha: -1.5707963268, d: -0.2914372862, theta: -1.5707963268}
    mass: 5.889040538
    com: [-0.1094306069, -0.1205915408, -0.05474921978]
    inertia: {ixx: 0.03499331961, iyy: 0.02660251277, izz: 0.0295630008, ixy: 0.001209337859, ixz: 0.005900550201, iyz: -0.001083537659}
  - name: link6
    joint: {name: q6, type: revolute, damping: 0.8656937552}
    mdh: {a: 0.2448313178, alpha: 1.5707963268, d: 0.10588272, theta: 0.9431214169}
    mass: 2.861647236
    com: [-0.04068977613, -0.1188352991, -0.1797183779]
    inertia: {ixx: 0.0237675851, iyy: 0.02425237748, izz: 0.0142160895, ixy: 0.0009799444943, ixz: -0.005766965565, iyz: 0.003424547998}
  - name: link7
    joint: {name: q7, type: prismatic}
    mdh: {a: -0.309436038, alpha: 0, d: 0.2480129169, theta: -1.5707963268}
    mass: 7.35039285
    com: [-0.1813391048, -0.1878844664, -0.1919137707]
    inertia: {ixx: 0.02920547971, iyy: 0.02841854867, izz: 0.02698439061, ixy: 0.00045148747, ixz: -0.0005377280553, iyz: 0.00168903425}
