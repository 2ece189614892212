#!/usr/bin/env python3
"""Writes the arms of the driver presets (cpp/fdcc_controllers/config/*_controllers.yaml)
as URDFs with their description packages' link and joint names:

- robots/ur10e.urdf and robots/ur10_cb3.urdf: ur_description (noetic),
  urdf/inc/ur_macro.xacro with config/<model>/default_kinematics.yaml and
  joint_limits.yaml: base_link, base_link_inertia, shoulder_link ...
  wrist_3_link, flange, tool0;
- robots/kr6r900sixx.urdf: kuka_experimental's kuka_kr6_support,
  kr6r900sixx_macro.xacro: base_link, link_1 ... link_6, flange, tool0;
- robots/irb120.urdf: abb_experimental's abb_irb120_support,
  irb120_3_58_macro.xacro: base_link, link_1 ... link_6, flange, tool0.

Kinematics and limits are the packages' numbers. Links carry no inertia:
the controller builds its own virtual model, and these files only serve
the presets' tests and `fdcc check-urdf`. Run from the repository root:
python3 robots/generate_driver_urdfs.py
"""
import math

from generate_urdfs import joint, link
from generate_urdfs import write as write_urdf


def write(path, name, header, body):
    write_urdf(path, name, header, body, by="robots/generate_driver_urdfs.py")

PI = math.pi


def rad(deg):
    return math.radians(deg)


def ur(model, kinematics, path, header):
    """ur_macro.xacro: base_link -> base_link_inertia (turned by pi about
    z), the six joints from default_kinematics.yaml (each origin xyz and
    rpy, axis z), wrist_3_link -> flange -> tool0."""
    # joint_limits.yaml (the same for the UR10 and the UR10e).
    limits = [(2 * PI, rad(120), 330.0), (2 * PI, rad(120), 330.0), (PI, rad(180), 150.0),
              (2 * PI, rad(180), 56.0), (2 * PI, rad(180), 56.0), (2 * PI, rad(180), 56.0)]
    names = ["shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"]
    links = ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"]
    body = link("base_link") + link("base_link_inertia")
    body += joint("base_link-base_link_inertia", "fixed", "base_link", "base_link_inertia", (0, 0, 0), (0, 0, PI))
    body += link("base") + joint("base_link-base_fixed_joint", "fixed", "base_link", "base", (0, 0, 0), (0, 0, PI))
    parent = "base_link_inertia"
    for i in range(6):
        xyz, rpy = kinematics[i]
        rng, vel, eff = limits[i]
        body += link(links[i])
        body += joint(f"{names[i]}_joint", "revolute", parent, links[i], xyz, rpy, (0, 0, 1), (-rng, rng, vel, eff))
        parent = links[i]
    body += link("flange") + joint("wrist_3-flange", "fixed", parent, "flange", (0, 0, 0), (0, -PI / 2, -PI / 2))
    body += link("tool0") + joint("flange-tool0", "fixed", "flange", "tool0", (0, 0, 0), (PI / 2, 0, PI / 2))
    write(path, model, header, body)


def ur10e():
    # ur_description/config/ur10e/default_kinematics.yaml: (x y z), (roll pitch yaw).
    k = [((0, 0, 0.1807), (0, 0, 0)),
         ((0, 0, 0), (1.570796327, 0, 0)),
         ((-0.6127, 0, 0), (0, 0, 0)),
         ((-0.57155, 0, 0.17415), (0, 0, 0)),
         ((0, -0.11985, -2.458164590756244e-11), (1.570796327, 0, 0)),
         ((0, 0.11655, -2.390480459346185e-11), (1.570796326589793, 3.141592653589793, 3.141592653589793))]
    ur("ur10e", k, "robots/ur10e.urdf",
       ["Universal Robots UR10e with ur_description's names and default kinematics",
        "(ur_description noetic, config/ur10e); kinematics only, no inertias."])


def ur10_cb3():
    # ur_description/config/ur10/default_kinematics.yaml.
    k = [((0, 0, 0.1273), (0, 0, 0)),
         ((0, 0, 0), (1.570796327, 0, 0)),
         ((-0.612, 0, 0), (0, 0, 0)),
         ((-0.5723, 0, 0.163941), (0, 0, 0)),
         ((0, -0.1157, -2.373046667922381e-11), (1.570796327, 0, 0)),
         ((0, 0.0922, -1.891053610911353e-11), (1.570796326589793, 3.141592653589793, 3.141592653589793))]
    ur("ur10", k, "robots/ur10_cb3.urdf",
       ["Universal Robots UR10 (CB3) with ur_description's names and default kinematics",
        "(ur_description noetic, config/ur10); kinematics only, no inertias."])


def serial(name, path, header, joints, tool0_rpy):
    """base_link, link_1..link_6 on the given joints, flange on link_6,
    tool0 on the flange (the ROS-Industrial support packages' layout)."""
    body = link("base_link") + link("base") + joint("base_link-base", "fixed", "base_link", "base", (0, 0, 0))
    parent = "base_link"
    for i, (jname, xyz, axis, lo, hi, vel) in enumerate(joints, start=1):
        body += link(f"link_{i}")
        body += joint(jname, "revolute", parent, f"link_{i}", xyz, (0, 0, 0), axis, (lo, hi, vel, 0.0))
        parent = f"link_{i}"
    body += link("flange") + joint(f"{joints[-1][0]}-flange", "fixed", parent, "flange", (0, 0, 0))
    body += link("tool0") + joint("flange-tool0", "fixed", "flange", "tool0", (0, 0, 0), tool0_rpy)
    write(path, name, header, body)


def kr6r900sixx():
    # kuka_kr6_support/urdf/kr6r900sixx_macro.xacro.
    j = [("joint_a1", (0, 0, 0.400), (0, 0, -1), -rad(170), rad(170), rad(360)),
         ("joint_a2", (0.025, 0, 0), (0, 1, 0), -rad(190), rad(45), rad(300)),
         ("joint_a3", (0.455, 0, 0), (0, 1, 0), -rad(120), rad(156), rad(360)),
         ("joint_a4", (0, 0, 0.035), (-1, 0, 0), -rad(185), rad(185), rad(381)),
         ("joint_a5", (0.420, 0, 0), (0, 1, 0), -rad(120), rad(120), rad(388)),
         ("joint_a6", (0.080, 0, 0), (-1, 0, 0), -rad(350), rad(350), rad(615))]
    serial("kuka_kr6r900sixx", "robots/kr6r900sixx.urdf",
           ["KUKA KR 6 R900 sixx with kuka_kr6_support's names and kinematics",
            "(kuka_experimental, kr6r900sixx_macro.xacro); kinematics only, no inertias."], j, (0, rad(90), 0))


def irb120():
    # abb_irb120_support/urdf/irb120_3_58_macro.xacro.
    j = [("joint_1", (0, 0, 0), (0, 0, 1), -2.87979, 2.87979, 4.36332),
         ("joint_2", (0, 0, 0.29), (0, 1, 0), -1.91986, 1.91986, 4.36332),
         ("joint_3", (0, 0, 0.27), (0, 1, 0), -1.91986, 1.22173, 4.36332),
         ("joint_4", (0, 0, 0.07), (1, 0, 0), -2.79253, 2.79253, 5.58505),
         ("joint_5", (0.302, 0, 0), (0, 1, 0), -2.094395, 2.094395, 5.58505),
         ("joint_6", (0.072, 0, 0), (1, 0, 0), -6.98132, 6.98132, 7.33038)]
    serial("abb_irb120_3_58", "robots/irb120.urdf",
           ["ABB IRB 120-3/0.58 with abb_irb120_support's names and kinematics",
            "(abb_experimental, irb120_3_58_macro.xacro); kinematics only, no inertias."], j, (0, rad(90), 0))


if __name__ == "__main__":
    ur10e()
    ur10_cb3()
    kr6r900sixx()
    irb120()
