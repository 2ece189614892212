#!/usr/bin/env python3
"""Writes the embedded robot descriptions robots/{ur10,lwa4p,kr16}.urdf and
tests/urdf/arm7.urdf from the published kinematic parameters quoted below.

Run from the repository root: python3 robots/generate_urdfs.py
Kinematics are exact to the quoted sources; link inertias are plausible
solid-cylinder approximations with the published (or estimated) masses, so
that the dynamics algorithms have real, non-trivial tensors to work on.
"""
import math
import os

PI = math.pi


def cylinder(mass, radius, length, axis):
    """Inertia tensor of a solid cylinder and the rpy that turns its z axis
    onto `axis` ('x', 'y' or 'z')."""
    ia = 0.5 * mass * radius ** 2
    it = mass * (3 * radius ** 2 + length ** 2) / 12.0
    rpy = {"z": (0.0, 0.0, 0.0), "x": (0.0, PI / 2, 0.0), "y": (-PI / 2, 0.0, 0.0)}[axis]
    return (it, it, ia), rpy


def fmt(v):
    return " ".join(repr(float(x)) if x != int(x) else str(int(x)) for x in v)


def link(name, inertial=None, shape=None):
    """A link; `inertial` is (mass, com, (ixx, iyy, izz), rpy). With `shape`
    (radius, length), the solid cylinder the tensor stands for is also its
    visual, so that RViz draws the robot the dynamics see."""
    if inertial is None:
        return f'  <link name="{name}"/>\n'
    mass, com, (ixx, iyy, izz), rpy = inertial
    s = (
        f'  <link name="{name}">\n'
        f"    <inertial>\n"
        f'      <origin xyz="{fmt(com)}" rpy="{fmt(rpy)}"/>\n'
        f'      <mass value="{mass!r}"/>\n'
        f'      <inertia ixx="{ixx!r}" ixy="0" ixz="0" iyy="{iyy!r}" iyz="0" izz="{izz!r}"/>\n'
        f"    </inertial>\n"
    )
    if shape is not None:
        radius, length = shape
        s += (
            f"    <visual>\n"
            f'      <origin xyz="{fmt(com)}" rpy="{fmt(rpy)}"/>\n'
            f'      <geometry><cylinder radius="{radius!r}" length="{length!r}"/></geometry>\n'
            f'      <material name="grey"><color rgba="0.75 0.75 0.78 1"/></material>\n'
            f"    </visual>\n"
        )
    return s + "  </link>\n"


def solid(name, mass, com, radius, length, axis):
    """A link whose mass is a solid cylinder of `radius` and `length` along
    `axis`, centred on `com`."""
    tensor, rpy = cylinder(mass, radius, length, axis)
    return link(name, (mass, com, tensor, rpy), (radius, length))


def joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=None, limit=None, comment=None):
    s = f"  <!-- {comment} -->\n" if comment else ""
    s += f'  <joint name="{name}" type="{kind}">\n'
    s += f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    s += f'    <origin xyz="{fmt(xyz)}" rpy="{fmt(rpy)}"/>\n'
    if axis is not None:
        s += f'    <axis xyz="{fmt(axis)}"/>\n'
    if limit is not None:
        lo, hi, vel, eff = limit
        s += f'    <limit lower="{lo!r}" upper="{hi!r}" velocity="{vel!r}" effort="{eff!r}"/>\n'
    s += "  </joint>\n"
    return s


def tool_links(flange, sensor_offset, tcp_offset):
    """The frames every embedded robot shares below its flange `tool0`."""
    return (
        joint("tool0-sensor_link", "fixed", flange, "sensor_link", (0, 0, sensor_offset),
              comment=f"force-torque sensor on the flange ({sensor_offset * 1000:.1f} mm high, 0.3 kg like a Robotiq FT 150)")
        + solid("sensor_link", 0.3, (0, 0, -sensor_offset / 2), 0.04, sensor_offset, "z")
        + joint("sensor_link-tcp", "fixed", "sensor_link", "tcp", (0, 0, tcp_offset),
                comment=f"tool centre point of a {tcp_offset * 1000:.0f} mm rod tool (0.5 kg)")
        + solid("tcp", 0.5, (0, 0, -tcp_offset / 2), 0.015, tcp_offset, "z")
    )


def write(path, name, header, body, by="robots/generate_urdfs.py"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n')
        f.write(f"<!-- Written for fdcc by {by}; do not edit by hand. -->\n")
        for line in header:
            f.write(f"<!-- {line} -->\n")
        f.write(f'<robot name="{name}">\n{body}</robot>\n')


def rot_x(a, v):
    c, s = math.cos(a), math.sin(a)
    return (v[0], c * v[1] - s * v[2], s * v[1] + c * v[2])


def ur10():
    # Universal Robots UR10 (CB3) DH parameters as published by Universal
    # Robots ("DH parameters for calculations of kinematics and dynamics").
    a = [0, -0.612, -0.5723, 0, 0, 0]
    d = [0.1273, 0, 0, 0.163941, 0.1157, 0.0922]
    alpha = [PI / 2, 0, 0, PI / 2, -PI / 2, 0]
    # Link masses and centres of mass (in DH frame i) from the same page.
    mass = [7.1, 12.7, 4.27, 2.0, 2.0, 0.365]
    com_dh = [(0.021, 0, 0.027), (0.38, 0, 0.158), (0.24, 0, 0.068),
              (0, 0.007, 0.018), (0, 0.007, 0.018), (0, 0, -0.026)]
    shape = [(0.075, 0.18, "z"), (0.075, 0.612, "x"), (0.06, 0.5723, "x"),
             (0.045, 0.12, "z"), (0.045, 0.12, "z"), (0.045, 0.05, "z")]
    # Joint ranges +-360 deg (elbow +-180 deg, as the UR software restricts it
    # against self-collision); speeds 120 deg/s (base, shoulder) and 180 deg/s
    # (elbow, wrists), efforts 330/330/150/56/56/56 N m: UR10 technical specs.
    lim = [(-2 * PI, 2 * PI, 2.0944, 330), (-2 * PI, 2 * PI, 2.0944, 330), (-PI, PI, 3.1416, 150),
           (-2 * PI, 2 * PI, 3.1416, 56), (-2 * PI, 2 * PI, 3.1416, 56), (-2 * PI, 2 * PI, 3.1416, 56)]
    names = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
    links = ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"]
    body = solid("base_link", 4.0, (0, 0, 0.05), 0.075, 0.1, "z")
    parent = "base_link"
    for i in range(6):
        # Link frame i = DH frame i-1 turned by theta_i; the next joint sits at
        # Tz(d_i) Tx(a_i) Rx(alpha_i) in it.
        xyz, rpy = ((0, 0, 0), (0, 0, 0)) if i == 0 else ((a[i - 1], 0, d[i - 1]), (alpha[i - 1], 0, 0))
        body += joint(f"{names[i]}_joint", "revolute", parent, links[i], xyz, rpy, (0, 0, 1), lim[i],
                      comment=f"DH: a={a[i - 1] if i else 0}, d={d[i - 1] if i else 0}, alpha={alpha[i - 1] / PI if i else 0} pi" if i else "DH joint 1 at the base origin")
        c = rot_x(alpha[i], com_dh[i])
        com = (a[i] + c[0], c[1], d[i] + c[2])
        r, length, ax = shape[i]
        body += solid(links[i], mass[i], com, r, length, ax)
        parent = links[i]
    body += joint("wrist_3-tool0", "fixed", parent, "tool0", (a[5], 0, d[5]), (alpha[5], 0, 0),
                  comment="flange: DH d6 = 0.0922 m; z points out of the flange")
    body += link("tool0")
    body += tool_links("tool0", 0.0375, 0.15)
    write("robots/ur10.urdf", "ur10",
          ["Universal Robots UR10 (CB3): kinematics, masses and centres of mass from the",
           "DH parameters Universal Robots publishes; limits from the UR10 technical",
           "specification; tensors approximated as solid cylinders."], body)


def lwa4p():
    # Schunk LWA 4P (Powerball): three ERB Powerball modules, each with two
    # intersecting orthogonal axes. Lengths from the Schunk LWA 4P datasheet:
    # 205 mm base to shoulder axis, 350 mm shoulder to elbow, 305 mm elbow to
    # wrist; the 75 mm wrist-to-flange makes the 730 mm reach of the paper's
    # Table I. Zero pose: arm stretched upwards (a singular configuration).
    # Ranges +-170 deg on every axis, 72 deg/s, from the ERB module datasheets.
    r170 = math.radians(170)
    v72 = math.radians(72)
    spec = [
        ("arm_1_joint", "arm_1_link", (0, 0, 0.205), (0, 0, 1), 3.6, (0.06, 0.1, "z"), (0, 0, -0.05), 216),
        ("arm_2_joint", "arm_2_link", (0, 0, 0), (0, 1, 0), 3.2, (0.05, 0.35, "z"), (0, 0, 0.175), 216),
        ("arm_3_joint", "arm_3_link", (0, 0, 0.350), (0, 1, 0), 2.4, (0.05, 0.1, "z"), (0, 0, 0.03), 81),
        ("arm_4_joint", "arm_4_link", (0, 0, 0), (0, 0, 1), 2.2, (0.045, 0.305, "z"), (0, 0, 0.15), 81),
        ("arm_5_joint", "arm_5_link", (0, 0, 0.305), (0, 1, 0), 1.4, (0.045, 0.08, "z"), (0, 0, 0.02), 20),
        ("arm_6_joint", "arm_6_link", (0, 0, 0), (0, 0, 1), 0.6, (0.04, 0.06, "z"), (0, 0, 0.04), 20),
    ]
    body = solid("base_link", 1.5, (0, 0, 0.1), 0.07, 0.2, "z")
    parent = "base_link"
    for name, child, xyz, axis, m, (r, length, ax), com, eff in spec:
        body += joint(name, "revolute", parent, child, xyz, (0, 0, 0), axis, (-r170, r170, v72, eff))
        body += solid(child, m, com, r, length, ax)
        parent = child
    body += joint("arm_6-tool0", "fixed", parent, "tool0", (0, 0, 0.075), comment="flange 75 mm beyond the wrist")
    body += link("tool0")
    body += tool_links("tool0", 0.0375, 0.15)
    write("robots/lwa4p.urdf", "lwa4p",
          ["Schunk LWA 4P: lengths from the Schunk datasheet (205/350/305 mm) and the",
           "730 mm reach of the paper's Table I; +-170 deg and 72 deg/s per ERB module;",
           "masses summing to about the 15 kg of Table I; tensors as solid cylinders."], body)


def kr16():
    # KUKA KR 16-2: dimensions from the KUKA KR 16-2 datasheet (675 mm base to
    # A2 height, 260 mm A1-A2 offset, 680 mm A2-A3, 35 mm A3-A4 offset, 670 mm
    # A3 to wrist centre, 158 mm wrist centre to flange). Axes follow KUKA's
    # directions (A1, A4, A6 turn about negative axes). Zero pose here is
    # KUKA's home (A2 = -90 deg, A3 = +90 deg): upper arm vertical, forearm
    # horizontal, so A2 and A3 ranges are the datasheet's shifted by 90 deg.
    # Speeds from the datasheet: 200, 200, 195, 370, 310, 610 deg/s.
    d = math.radians
    spec = [
        ("joint_a1", "link_1", (0, 0, 0.675), (0, 0, -1), (d(-185), d(185), d(200)), 80.0, (0.25, 0.4, "z"), (0.05, 0, -0.2)),
        ("joint_a2", "link_2", (0.260, 0, 0), (0, 1, 0), (d(-65), d(125), d(200)), 55.0, (0.12, 0.68, "z"), (0, 0, 0.34)),
        ("joint_a3", "link_3", (0, 0, 0.680), (0, 1, 0), (d(-220), d(64), d(195)), 30.0, (0.12, 0.3, "x"), (0.1, 0, 0.035)),
        ("joint_a4", "link_4", (0, 0, 0.035), (-1, 0, 0), (d(-350), d(350), d(370)), 12.0, (0.08, 0.5, "x"), (0.35, 0, 0)),
        ("joint_a5", "link_5", (0.670, 0, 0), (0, 1, 0), (d(-130), d(130), d(310)), 5.0, (0.06, 0.12, "y"), (0.05, 0, 0)),
        ("joint_a6", "link_6", (0, 0, 0), (-1, 0, 0), (d(-350), d(350), d(610)), 1.0, (0.05, 0.03, "x"), (0.14, 0, 0)),
    ]
    body = solid("base_link", 52.0, (0, 0, 0.15), 0.3, 0.3, "z")
    parent = "base_link"
    for name, child, xyz, axis, (lo, hi, vel), m, (r, length, ax), com in spec:
        body += joint(name, "revolute", parent, child, xyz, (0, 0, 0), axis, (lo, hi, vel, 1000))
        body += solid(child, m, com, r, length, ax)
        parent = child
    body += joint("link_6-tool0", "fixed", parent, "tool0", (0.158, 0, 0), (0, PI / 2, 0),
                  comment="flange 158 mm beyond the wrist centre; z out of the flange (REP 199)")
    body += link("tool0")
    body += tool_links("tool0", 0.0375, 0.15)
    write("robots/kr16.urdf", "kr16",
          ["KUKA KR 16-2: dimensions, ranges and speeds from the KUKA datasheet; masses",
           "summing to the 235 kg of the paper's Table I; tensors as solid cylinders."], body)


def arm7():
    # A 7-DoF test arm with the link lengths of a KUKA LBR iiwa 7 (360, 420,
    # 400, 126 mm), used to test null-space behaviour of redundant chains.
    d = math.radians
    spec = [
        ("j1", "l1", (0, 0, 0.36), (0, 0, 1), d(170), 4.0),
        ("j2", "l2", (0, 0, 0), (0, 1, 0), d(120), 4.0),
        ("j3", "l3", (0, 0, 0.21), (0, 0, 1), d(170), 3.0),
        ("j4", "l4", (0, 0, 0.21), (0, -1, 0), d(120), 2.7),
        ("j5", "l5", (0, 0, 0.2), (0, 0, 1), d(170), 1.7),
        ("j6", "l6", (0, 0, 0.2), (0, 1, 0), d(120), 1.8),
        ("j7", "l7", (0, 0, 0), (0, 0, 1), d(175), 0.3),
    ]
    body = link("base_link")
    parent = "base_link"
    for name, child, xyz, axis, rng, m in spec:
        body += joint(name, "revolute", parent, child, xyz, (0, 0, 0), axis, (-rng, rng, d(100), 100))
        body += solid(child, m, (0, 0.01, 0.1), 0.06, 0.2, "z")
        parent = child
    body += joint("l7-tool0", "fixed", parent, "tool0", (0, 0, 0.126))
    body += link("tool0")
    body += tool_links("tool0", 0.0375, 0.15)
    write("tests/urdf/arm7.urdf", "arm7",
          ["A 7-DoF test arm with the segment lengths of a KUKA LBR iiwa 7."], body)


if __name__ == "__main__":
    ur10()
    lwa4p()
    kr16()
    arm7()
