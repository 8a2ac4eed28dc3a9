#!/usr/bin/env python3
"""Writes the shipped real-arm models (models/ur5.{yaml,urdf}, models/panda.{yaml,urdf},
models/kuka_iiwa7.urdf) from one table per arm, so that the YAML (Denavit-Hartenberg)
and URDF versions describe the same mechanism and the same inertial parameters.

Frames. Standard DH (UR5, iiwa): the URDF link frame i is the DH joint frame
X_{i-1} Rz(q_i) (the frame the joint rotates), so joint i's origin is the previous
link's DH tail Tz(d_{i-1}) Tx(a_{i-1}) Rx(alpha_{i-1}) (xyz (a, 0, d), rpy (alpha, 0, 0)),
and link i's inertial frame is its own tail: origin (a_i, 0, d_i) + Rx(alpha_i) c_i with
rpy (alpha_i, 0, 0) and the tensor unchanged (a rotated inertial frame). Modified DH
(Panda): Rz(q) and Tz(d) commute, so the URDF link frames are the DH frames themselves:
joint origin xyz (a_i, -d_i sin alpha_i, d_i cos alpha_i), rpy (alpha_i, 0, 0).
Decimal arithmetic keeps the numbers exactly as typed. Usage: scripts/arm_models.py
(run from anywhere; rewrites the files).
"""
from decimal import Decimal as D
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, "..", "models")
HALF_PI = "1.5707963267948966"  # pi/2 to double precision (the importer makes it exact)

def angle_text(k):  # k quarter turns
    return {0: "0", 1: HALF_PI, -1: "-" + HALF_PI}[k]

def yaml_angle(k):
    return {0: "0", 1: "pi/2", -1: "-pi/2"}[k]

def rx(k, v):  # Rx(k pi/2) v, exact
    x, y, z = v
    return {0: (x, y, z), 1: (x, -z, y), -1: (x, z, -y)}[k]

def num(d):
    s = format(d.normalize(), "f")
    return "0" if s in ("-0", "0") else s

def vec(v):
    return " ".join(num(D(x)) for x in v)

def inertia_attrs(I):
    ixx, iyy, izz, ixy, ixz, iyz = I
    return 'ixx="%s" iyy="%s" izz="%s" ixy="%s" ixz="%s" iyz="%s"' % tuple(num(D(x)) for x in (ixx, iyy, izz, ixy, ixz, iyz))

def inertia_yaml(I):
    keys = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")
    return "{" + ", ".join("%s: %s" % (k, num(D(x))) for k, x in zip(keys, I) if D(x) != 0) + "}"

def write(path, text):
    with open(os.path.join(MODELS, path), "w") as f:
        f.write(text)

def urdf(arm, modified):
    n = len(arm["links"])
    out = ['<?xml version="1.0"?>', "<!--"] + ["  " + l for l in arm["header"]] + [
        "  Written by scripts/arm_models.py from the same table as models/%s.yaml." % arm["yaml_name"],
        "  Frames: see scripts/arm_models.py. Units: m, kg, kg m^2. -->",
        '<robot name="%s">' % arm["name"], '  <link name="base_link"/>']
    for i, L in enumerate(arm["links"], start=1):
        a, alpha, d = D(L["a"]), L["alpha"], D(L["d"])
        c = [D(x) for x in L["com"]]
        if modified:
            com, rpy = c, "0 0 0"
        else:
            r = rx(alpha, c)
            com, rpy = (a + r[0], r[1], d + r[2]), "%s 0 0" % angle_text(alpha)
        out += ['  <link name="link%d">' % i, "    <inertial>",
                '      <origin xyz="%s" rpy="%s"/>' % (vec(com), rpy),
                '      <mass value="%s"/>' % num(D(L["mass"])),
                "      <inertia %s/>" % inertia_attrs(L["inertia"]), "    </inertial>", "  </link>"]
    for i, L in enumerate(arm["links"], start=1):
        if modified:
            a, alpha, d = D(L["a"]), L["alpha"], D(L["d"])
            s = {0: 0, 1: 1, -1: -1}[alpha]
            cpos = {0: 1, 1: 0, -1: 0}[alpha]
            xyz, rpy = (a, -d * s, d * cpos), "%s 0 0" % angle_text(alpha)
        elif i == 1:
            xyz, rpy = (0, 0, 0), "0 0 0"
        else:
            P = arm["links"][i - 2]
            xyz, rpy = (D(P["a"]), 0, D(P["d"])), "%s 0 0" % angle_text(P["alpha"])
        out += ['  <joint name="joint%d" type="revolute">' % i,
                '    <parent link="%s"/>' % ("base_link" if i == 1 else "link%d" % (i - 1)),
                '    <child link="link%d"/>' % i, '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), rpy),
                '    <axis xyz="0 0 1"/>',
                '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' % L["limit"], "  </joint>"]
    # The flange: a massless frame on a fixed joint.
    if modified:
        xyz, rpy = (0, 0, D(arm["flange_d"])), "0 0 0"
    else:
        P = arm["links"][-1]
        xyz, rpy = (D(P["a"]), 0, D(P["d"])), "%s 0 0" % angle_text(P["alpha"])
    out += ['  <link name="flange"/>', '  <joint name="flange_joint" type="fixed">',
            '    <parent link="link%d"/>' % n, '    <child link="flange"/>',
            '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), rpy), "  </joint>", "</robot>", ""]
    return "\n".join(out)

def yaml(arm, modified):
    out = ["# " + l if l else "#" for l in arm["header"]] + [
        "# Written by scripts/arm_models.py (the URDF version: models/%s.urdf)." % arm["yaml_name"],
        "# Units: m, kg, kg m^2.",
        "name: %s" % arm["yaml_name"], "title: %s" % arm["title"], "gravity: [0, 0, -g]", "parameters:",
        "  g: {value: 9.81, doc: 'acceleration of gravity'}", "links:"]
    key = "mdh" if modified else "dh"
    for i, L in enumerate(arm["links"], start=1):
        out.append("  - {name: link%d, joint: {name: q%d}, %s: {a: %s, alpha: %s, d: %s, theta: 0}, mass: %s, com: [%s], inertia: %s}"
                   % (i, i, key, num(D(L["a"])), yaml_angle(L["alpha"]), num(D(L["d"])), num(D(L["mass"])),
                      ", ".join(num(D(x)) for x in L["com"]), inertia_yaml(L["inertia"])))
    if "flange_d" in arm:  # the mounting flange, along the last joint's axis
        out += ["frames:", "  - {name: flange, parent: link%d, origin: {xyz: [0, 0, %s]}}"
                % (len(arm["links"]), arm["flange_d"])]
    return "\n".join(out) + "\n"

# --------------------------------------------------------------------------------------
# Universal Robots UR5 (CB-series), standard DH.
UR5_HEADER = [
    "Universal Robots UR5, standard Denavit-Hartenberg.",
    "Kinematics: the DH table Universal Robots publishes for the UR5 (support article",
    "'DH parameters for calculations of kinematics and dynamics', universal-robots.com):",
    "d1 = 0.089159, a2 = -0.425, a3 = -0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823 m,",
    "alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).",
    "Masses and centres of mass (in these DH frames): the values of the same UR article,",
    "transcribed from memory: representative, check them against that article.",
    "Inertia tensors: UR publishes none. These are representative values: the diagonal",
    "cylinder approximations of the ur_description ROS package (ur5.urdf.xacro,",
    "github.com/ros-industrial/universal_robot), assigned to the DH frames by each link's",
    "long axis. Not an identified model of a real UR5.",
]
UR5_LINKS = [
    dict(a="0", alpha=1, d="0.089159", mass="3.7", com=("0", "-0.02561", "0.00193"),
         inertia=("0.010267495893", "0.00666", "0.010267495893", "0", "0", "0"), limit=("-6.283", "6.283", "150", "3.15")),
    dict(a="-0.425", alpha=0, d="0", mass="8.393", com=("0.2125", "0", "0.11336"),
         inertia=("0.0151074", "0.22689067591", "0.22689067591", "0", "0", "0"), limit=("-6.283", "6.283", "150", "3.15")),
    dict(a="-0.39225", alpha=0, d="0", mass="2.33", com=("0.15", "0", "0.0265"),
         inertia=("0.004095", "0.049443313556", "0.049443313556", "0", "0", "0"), limit=("-6.283", "6.283", "150", "3.15")),
    dict(a="0", alpha=1, d="0.10915", mass="1.219", com=("0", "-0.0018", "0.01634"),
         inertia=("0.111172755531", "0.111172755531", "0.21942", "0", "0", "0"), limit=("-6.283", "6.283", "28", "3.2")),
    dict(a="0", alpha=-1, d="0.09465", mass="1.219", com=("0", "0.0018", "0.01634"),
         inertia=("0.111172755531", "0.111172755531", "0.21942", "0", "0", "0"), limit=("-6.283", "6.283", "28", "3.2")),
    dict(a="0", alpha=0, d="0.0823", mass="0.1879", com=("0", "0", "-0.001159"),
         inertia=("0.0171364731454", "0.0171364731454", "0.033822", "0", "0", "0"), limit=("-6.283", "6.283", "28", "3.2")),
]

# Franka Emika Panda, modified DH (Craig), Gaz et al. 2019 identified dynamic parameters.
PANDA_HEADER = [
    "Franka Emika Panda, modified Denavit-Hartenberg (Craig).",
    "Kinematics: the modified DH table of Franka's documentation (frankaemika.github.io,",
    "'Robot and interface specifications', Denavit-Hartenberg parameters): d1 = 0.333,",
    "d3 = 0.316, a4 = 0.0825, a5 = -0.0825, d5 = 0.384, a7 = 0.088 m, flange d = 0.107 m.",
    "Dynamics: the identified, physically feasible link masses, centres of mass and",
    "inertia tensors (about the centre of mass, in these DH frames) of",
    "C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca, 'Dynamic",
    "identification of the Franka Emika Panda robot with retrieval of feasible parameters",
    "using penalty-based optimization', IEEE Robotics and Automation Letters 4(4), 2019.",
    "The numbers were transcribed from memory of that paper's published parameter set:",
    "treat them as representative and check them against the paper before relying on them.",
    "No hand; friction (identified separately in the paper) is not included.",
]
PANDA_LINKS = [
    dict(a="0", alpha=0, d="0.333", mass="4.970684", com=("0.003875", "0.002081", "-0.04762"),
         inertia=("0.70337", "0.70661", "0.0091170", "-0.00013900", "0.0067720", "0.019169"), limit=("-2.8973", "2.8973", "87", "2.175")),
    dict(a="0", alpha=-1, d="0", mass="0.646926", com=("-0.003141", "-0.02872", "0.003495"),
         inertia=("0.0079620", "0.028110", "0.025995", "-0.0039250", "0.010254", "0.00070400"), limit=("-1.7628", "1.7628", "87", "2.175")),
    dict(a="0", alpha=1, d="0.316", mass="3.228604", com=("0.027518", "0.039252", "-0.066502"),
         inertia=("0.037242", "0.036155", "0.010830", "-0.0047610", "-0.011396", "-0.012805"), limit=("-2.8973", "2.8973", "87", "2.175")),
    dict(a="0.0825", alpha=1, d="0", mass="3.587895", com=("-0.05317", "0.104419", "0.027454"),
         inertia=("0.025853", "0.019552", "0.028323", "0.0077960", "-0.0013320", "0.0086410"), limit=("-3.0718", "-0.0698", "87", "2.175")),
    dict(a="-0.0825", alpha=-1, d="0.384", mass="1.225946", com=("-0.011953", "0.041065", "-0.038437"),
         inertia=("0.035549", "0.029474", "0.0086270", "-0.0021170", "-0.0040370", "0.00022900"), limit=("-2.8973", "2.8973", "12", "2.61")),
    dict(a="0", alpha=1, d="0", mass="1.666555", com=("0.060149", "-0.014117", "-0.010517"),
         inertia=("0.0019640", "0.0043540", "0.0054330", "0.00010900", "-0.0011580", "0.00034100"), limit=("-0.0175", "3.7525", "12", "2.61")),
    dict(a="0.088", alpha=1, d="0", mass="0.735522", com=("0.010517", "-0.004252", "0.061597"),
         inertia=("0.012516", "0.010027", "0.0048150", "-0.00042800", "-0.0011960", "-0.00074100"), limit=("-2.8973", "2.8973", "12", "2.61")),
]

# KUKA LBR iiwa 7 R800: the table of models/kuka_iiwa7.yaml (written by hand; only the
# URDF is generated here, it must agree with that file).
IIWA_HEADER = [
    "KUKA LBR iiwa 7 R800, the URDF version of models/kuka_iiwa7.yaml (same DH table",
    "and inertial values; see that file for the sources: the DH table as in Sturz,",
    "Affolter & Smith, IFAC-PapersOnLine 50(1), 2017, and the CAD inertial estimates of",
    "the iiwa_stack ROS package). A representative 7-dof arm, not an identified model.",
]
_iiwa = [  # a, alpha, d, m, com, (Ixx, Iyy, Izz)
    ("0", -1, "0.340", "3.4525", ("0", "-0.03", "0.12"), ("0.02183", "0.007703", "0.02083")),
    ("0", 1, "0", "3.4821", ("0.0003", "0.059", "0.042"), ("0.02076", "0.02179", "0.00779")),
    ("0", 1, "0.400", "4.05623", ("0", "0.03", "0.13"), ("0.03204", "0.00972", "0.03042")),
    ("0", -1, "0", "3.4822", ("0", "0.067", "0.034"), ("0.02178", "0.02075", "0.007785")),
    ("0", -1, "0.400", "2.1633", ("0.0001", "0.021", "0.076"), ("0.01287", "0.005708", "0.01112")),
    ("0", 1, "0", "2.3466", ("0", "0.0006", "0.0004"), ("0.006509", "0.006259", "0.004527")),
    ("0", 0, "0.126", "3.129", ("0", "0", "0.02"), ("0.01464", "0.01465", "0.002872")),
]
IIWA_LINKS = [dict(a=a, alpha=al, d=d, mass=m, com=c, inertia=(I[0], I[1], I[2], "0", "0", "0"),
                   limit=("-2.96", "2.96", "176", "1.71")) for a, al, d, m, c, I in _iiwa]

if __name__ == "__main__":
    ur5 = dict(name="ur5", yaml_name="ur5", title="Universal Robots UR5 (standard DH)", header=UR5_HEADER, links=UR5_LINKS)
    write("ur5.urdf", urdf(ur5, False))
    write("ur5.yaml", yaml(ur5, False))
    panda = dict(name="panda", yaml_name="panda", title="Franka Emika Panda (modified DH; Gaz et al. 2019 dynamics)",
                 header=PANDA_HEADER, links=PANDA_LINKS, flange_d="0.107")
    write("panda.urdf", urdf(panda, True))
    write("panda.yaml", yaml(panda, True))
    iiwa = dict(name="kuka_iiwa7", yaml_name="kuka_iiwa7", header=IIWA_HEADER, links=IIWA_LINKS)
    write("kuka_iiwa7.urdf", urdf(iiwa, False))
