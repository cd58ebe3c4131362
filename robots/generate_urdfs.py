#!/usr/bin/env python3
"""Writes robots/solo8/solo8.urdf, robots/solo9/solo9.urdf and robots/solo12/solo12.urdf.

Source set: the ERD numbers of /work/shared/REFERENCE.md section 1, i.e. the inertials and joint
origins of example-robot-data `robots/solo_description`. ERD is chosen over the newer RPS xacro
because it is the set whose totals the project checks against (solo8 2.17785 kg, solo12 2.5 kg)
and the one the legged_gym solo8/solo12 configs were trained on. Right-side links mirror y and
the listed product of inertia; hind solo12 shoulders mirror x (COM x and, with it, Ixy).

solo9 (no public model) is solo8 with its base cut in two at x = 0 and a waist joint about x
between the halves; every number added for it is computed below from the stated assumptions
(also listed in robots/solo9/robot.json and robots/README.md).

Geometry is primitives only: base boxes, leg cylinders (along z, as URDF cylinders lie), a
sphere of radius 0.017 m at each foot frame. Python 3 stdlib only; run from anywhere:
    python3 robots/generate_urdfs.py
"""

import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
LEGS = ("FL", "FR", "HL", "HR")

# actuator (REFERENCE section 1): Kt 0.025 N*m/A, gear 9, 12 A driver config
LEG_TORQUE_NM = 0.025 * 9 * 12  # 2.7
VELOCITY_LIMIT = 80.0  # rad/s, driver
LIMITS = {"HAA": 1.1, "HFE": 2.05, "KFE": 2.6}  # rad, 12 A driver config
LEG_DAMPING, LEG_FRICTION = 0.0, 0.0  # must match robot.json actuator_models.leg

# waist (solo9): 2 x T-MOTOR MN5008 340KV, Kt = 8.27/340 N*m/A, 9:1 belt, 12 A each
WAIST_TORQUE_NM = 2 * (8.27 / 340) * 9 * 12  # 5.2539
WAIST_DAMPING, WAIST_FRICTION = 0.02, 0.02  # must match robot.json actuator_models.waist

# ERD inertials: mass, COM of the left / front-left link, (ixx, ixy, ixz, iyy, iyz, izz)
BASE8_MASS = 1.43315091
BASE12_MASS = 1.16115091
BASE_I = (0.00578574, 0.0, 0.0, 0.01938108, 0.0, 0.02476124)
SHOULDER = (0.14853845, (-0.078707, 0.01, 0.0),
            (3.024e-5, 4.671e-5, 0.0, 4.1193e-4, 0.0, 4.1107e-4))
UPPER = (0.14853845, (1.377e-5, 0.01935853, -0.078707),
         (4.1107e-4, 0.0, 0.0, 4.1193e-4, 4.671e-5, 3.024e-5))
LOWER = (0.03070001, (0.0, 0.00787644, -0.08928215),
         (1.2024e-4, 0.0, 0.0, 1.2029e-4, 3.05e-6, 2.16e-6))
FOOT = (0.00693606, (0.0, 0.0, 0.00035767), (5.7e-7, 0.0, 0.0, 8.4e-7, 0.0, 5.3e-7))

# ERD joint origins (left / front values; signs applied per leg)
HFE_SOLO8 = (0.19, 0.1046, 0.0)
HAA_SOLO12 = (0.1946, 0.0875, 0.0)
HFE_FROM_SHOULDER = (0.0, 0.014, 0.0)
KFE = (0.0, 0.03745, -0.16)
ANKLE = (0.0, 0.008, -0.16)

FOOT_RADIUS = 0.017
UPPER_RADIUS, LOWER_RADIUS = 0.0125, 0.008  # slim leg cylinders
SEGMENT = 0.16

# solo9 assumptions
WAIST_HALF_GAP = 0.037 / 2  # each half moves out by 1.85 cm (paper: +3.7 cm of length)
WAIST_MOTOR_MASS = 0.18  # MN5008 (~0.13 kg) + pulleys, belt, housing, one per half
WAIST_MOTOR_R, WAIST_MOTOR_LEN, WAIST_MOTOR_X = 0.028, 0.03, 0.03  # solid cylinder along x
BOARD_MASS = 0.04  # the extra FOC driver board for the waist motors, rear half
BOARD_SIZE = (0.06, 0.04, 0.005)


def box_dims_from_inertia(mass, inertia):
    """Sides (x, y, z) of the uniform box with the given mass and principal moments."""
    ixx, _, _, iyy, _, izz = inertia
    k = 6.0 / mass  # a^2 = 6/m (Iyy + Izz - Ixx), etc.
    return (math.sqrt(k * (iyy + izz - ixx)), math.sqrt(k * (ixx + izz - iyy)),
            math.sqrt(k * (ixx + iyy - izz)))


BASE_BOX = box_dims_from_inertia(BASE8_MASS, BASE_I)  # 0.4007 x 0.2162 x 0.0412 m
# The mass model above is a uniform box; the collision and visual boxes are the bounds of ERD's
# base meshes (solo_description/meshes/stl: with_foot/solo_body.stl for solo8 and solo9,
# solo12/solo_12_base.stl for solo12), which run from z = -0.025 to +0.028 m in the base frame.
BASE8_SHAPE = (0.424, 0.2092, 0.053)
BASE12_SHAPE = (0.4482, 0.21895, 0.053)
BASE_SHAPE_Z = 0.0015  # the boxes' centre above the base frame origin


def box_inertia(mass, dims):
    a, b, c = dims
    return (mass * (b * b + c * c) / 12, 0.0, 0.0, mass * (a * a + c * c) / 12, 0.0,
            mass * (a * a + b * b) / 12)


def cylinder_x_inertia(mass, radius, length):
    side = mass * (3 * radius * radius + length * length) / 12
    return (mass * radius * radius / 2, 0.0, 0.0, side, 0.0, side)


def combine(parts):
    """(mass, com, inertia about com) of rigid parts [(mass, com, inertia about own com)].

    Inertia tuples are URDF tensor elements (ixx, ixy, ixz, iyy, iyz, izz), products being
    tensor entries (-sum m x y), as URDF defines them.
    """
    mass = sum(m for m, _, _ in parts)
    com = tuple(sum(m * c[i] for m, c, _ in parts) / mass for i in range(3))
    total = [0.0] * 6
    for m, c, inertia in parts:
        dx, dy, dz = (c[i] - com[i] for i in range(3))
        shift = (m * (dy * dy + dz * dz), -m * dx * dy, -m * dx * dz, m * (dx * dx + dz * dz),
                 -m * dy * dz, m * (dx * dx + dy * dy))
        for i in range(6):
            total[i] += inertia[i] + shift[i]
    return mass, com, tuple(total)


def solo9_halves():
    """Inertials of base_front and base_rear, in their (shared, at zero waist) base-centre frame."""
    a, b, c = BASE_BOX
    half_dims = (a / 2, b, c)
    half_mass = BASE8_MASS / 2
    box_x = WAIST_HALF_GAP + a / 4  # each half of solo8's box, pushed out by the waist
    motor_i = cylinder_x_inertia(WAIST_MOTOR_MASS, WAIST_MOTOR_R, WAIST_MOTOR_LEN)
    front = combine([
        (half_mass, (box_x, 0.0, 0.0), box_inertia(half_mass, half_dims)),
        (WAIST_MOTOR_MASS, (WAIST_MOTOR_X, 0.0, 0.0), motor_i),
    ])
    rear = combine([
        (half_mass, (-box_x, 0.0, 0.0), box_inertia(half_mass, half_dims)),
        (WAIST_MOTOR_MASS, (-WAIST_MOTOR_X, 0.0, 0.0), motor_i),
        (BOARD_MASS, (-box_x, 0.0, 0.0), box_inertia(BOARD_MASS, BOARD_SIZE)),
    ])
    return front, rear


# ---------------------------------------------------------------------------------------------
# URDF text


def num(v):
    s = f"{v:.9g}"
    return "0" if s in ("-0", "0") else s


def vec(v):
    return " ".join(num(x) for x in v)


def mirror(inertial, sx, sy):
    """Mirror a link's inertial in x (sx = -1) and/or y (sy = -1)."""
    mass, com, (ixx, ixy, ixz, iyy, iyz, izz) = inertial
    return (mass, (sx * com[0], sy * com[1], com[2]),
            (ixx, sx * sy * ixy, sx * ixz, iyy, sy * iyz, izz))


def inertial_xml(inertial):
    mass, com, (ixx, ixy, ixz, iyy, iyz, izz) = inertial
    return (f'    <inertial>\n      <origin xyz="{vec(com)}" rpy="0 0 0"/>\n'
            f'      <mass value="{num(mass)}"/>\n'
            f'      <inertia ixx="{num(ixx)}" ixy="{num(ixy)}" ixz="{num(ixz)}" iyy="{num(iyy)}"'
            f' iyz="{num(iyz)}" izz="{num(izz)}"/>\n    </inertial>\n')


def shape_xml(geometry, xyz, material):
    """A <visual> and a matching <collision> with the same primitive."""
    out = ""
    for tag in ("visual", "collision"):
        out += f'    <{tag}>\n      <origin xyz="{vec(round(v, 5) for v in xyz)}" rpy="0 0 0"/>\n'
        out += f"      <geometry>{geometry}</geometry>\n"
        if tag == "visual":
            out += f'      <material name="{material}"/>\n'
        out += f"    </{tag}>\n"
    return out


def box(dims):
    return f'<box size="{vec(round(d, 5) for d in dims)}"/>'


def cylinder(radius, length):
    return f'<cylinder radius="{num(radius)}" length="{num(length)}"/>'


def sphere(radius):
    return f'<sphere radius="{num(radius)}"/>'


def link_xml(name, inertial, shapes=""):
    return f'  <link name="{name}">\n{inertial_xml(inertial)}{shapes}  </link>\n'


def joint_xml(name, kind, parent, child, xyz, axis=None, limit=None, effort=None,
              dynamics=None):
    out = f'  <joint name="{name}" type="{kind}">\n'
    out += f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    out += f'    <origin xyz="{vec(xyz)}" rpy="0 0 0"/>\n'
    if axis:
        out += f'    <axis xyz="{vec(axis)}"/>\n'
    if limit is not None:
        out += (f'    <limit lower="{num(-limit)}" upper="{num(limit)}" effort="{num(effort)}"'
                f' velocity="{num(VELOCITY_LIMIT)}"/>\n')
    elif effort is not None:
        out += f'    <limit effort="{num(effort)}" velocity="{num(VELOCITY_LIMIT)}"/>\n'
    if dynamics:
        out += f'    <dynamics damping="{num(dynamics[0])}" friction="{num(dynamics[1])}"/>\n'
    return out + "  </joint>\n"


def leg_signs(leg):
    return (1.0 if leg[0] == "F" else -1.0), (1.0 if leg[1] == "L" else -1.0)


def leg_chain(leg, parent, hip_xyz, with_haa):
    """Joints and links of one leg, depth first, hanging on `parent` at `hip_xyz`."""
    sx, sy = leg_signs(leg)
    y = lambda v: (v[0], sy * v[1], v[2])
    dyn = (LEG_DAMPING, LEG_FRICTION)
    out = ""
    hfe_parent, hfe_xyz = parent, hip_xyz
    if with_haa:
        shoulder = f"{leg}_SHOULDER"
        out += joint_xml(f"{leg}_HAA", "revolute", parent, shoulder, hip_xyz, (1, 0, 0),
                         LIMITS["HAA"], LEG_TORQUE_NM, dyn)
        s_inertial = mirror(SHOULDER, sx, sy)
        s_len = 2 * abs(SHOULDER[1][0])  # motor housing from the HAA toward the base centre
        out += link_xml(shoulder, s_inertial,
                        shape_xml(box((s_len, 0.03, 0.04)),
                                  (s_inertial[1][0], s_inertial[1][1], 0), "dark"))
        hfe_parent, hfe_xyz = shoulder, y(HFE_FROM_SHOULDER)
    upper, lower, foot = f"{leg}_UPPER_LEG", f"{leg}_LOWER_LEG", f"{leg}_FOOT"
    out += joint_xml(f"{leg}_HFE", "revolute", hfe_parent, upper, hfe_xyz, (0, 1, 0),
                     LIMITS["HFE"], LEG_TORQUE_NM, dyn)
    u_inertial = mirror(UPPER, 1, sy)
    out += link_xml(upper, u_inertial,
                    shape_xml(cylinder(UPPER_RADIUS, SEGMENT),
                              (0, u_inertial[1][1], -SEGMENT / 2), "grey"))
    out += joint_xml(f"{leg}_KFE", "revolute", upper, lower, y(KFE), (0, 1, 0),
                     LIMITS["KFE"], LEG_TORQUE_NM, dyn)
    out += link_xml(lower, mirror(LOWER, 1, sy),
                    shape_xml(cylinder(LOWER_RADIUS, SEGMENT),
                              (0, sy * ANKLE[1], -SEGMENT / 2), "grey"))
    out += joint_xml(f"{leg}_ANKLE", "fixed", lower, foot, y(ANKLE))
    out += link_xml(foot, FOOT, shape_xml(sphere(FOOT_RADIUS), (0, 0, 0), "foot"))
    return out


MATERIALS = (
    '  <material name="body"><color rgba="0.25 0.45 0.75 1"/></material>\n'
    '  <material name="dark"><color rgba="0.2 0.2 0.2 1"/></material>\n'
    '  <material name="grey"><color rgba="0.7 0.7 0.7 1"/></material>\n'
    '  <material name="foot"><color rgba="0.9 0.4 0.1 1"/></material>\n')


def header(name, note):
    return ('<?xml version="1.0"?>\n'
            f"<!-- {name}: generated by robots/generate_urdfs.py; edit that, not this file.\n"
            "     Numbers: example-robot-data solo_description (ERD, REFERENCE.md section 1).\n"
            f"     {note} -->\n"
            f'<robot name="{name}">\n{MATERIALS}')


def solo8():
    base = (BASE8_MASS, (0, 0, 0), BASE_I)
    out = header("solo8", "Total mass 2.17785 kg.")
    out += link_xml("base_link", base, shape_xml(box(BASE8_SHAPE), (0, 0, BASE_SHAPE_Z), "body"))
    for leg in LEGS:
        sx, sy = leg_signs(leg)
        out += leg_chain(leg, "base_link", (sx * HFE_SOLO8[0], sy * HFE_SOLO8[1], 0), False)
    return out + "</robot>\n"


def solo12():
    base = (BASE12_MASS, (0, 0, 0), BASE_I)
    out = header("solo12", "Total mass 2.50000 kg.")
    out += link_xml("base_link", base, shape_xml(box(BASE12_SHAPE), (0, 0, BASE_SHAPE_Z), "body"))
    for leg in LEGS:
        sx, sy = leg_signs(leg)
        out += leg_chain(leg, "base_link", (sx * HAA_SOLO12[0], sy * HAA_SOLO12[1], 0), True)
    return out + "</robot>\n"


def solo9():
    front, rear = solo9_halves()
    a, b, c = BASE8_SHAPE
    half_len = WAIST_HALF_GAP + a / 2  # collision box from the waist to the half's end
    hip_x = HFE_SOLO8[0] + WAIST_HALF_GAP
    out = header("solo9", "solo8 with a waist: base cut at x = 0, each half pushed out by\n"
                 "     1.85 cm, 0.18 kg waist motor per half, 0.04 kg driver board on the rear.")
    out += link_xml("base_front", front,
                    shape_xml(box((half_len, b, c)), (half_len / 2, 0, BASE_SHAPE_Z), "body"))
    for leg in ("FL", "FR"):
        _, sy = leg_signs(leg)
        out += leg_chain(leg, "base_front", (hip_x, sy * HFE_SOLO8[1], 0), False)
    out += joint_xml("waist", "continuous", "base_front", "base_rear", (0, 0, 0), (1, 0, 0),
                     effort=WAIST_TORQUE_NM, dynamics=(WAIST_DAMPING, WAIST_FRICTION))
    out += link_xml("base_rear", rear,
                    shape_xml(box((half_len, b, c)), (-half_len / 2, 0, BASE_SHAPE_Z), "body"))
    for leg in ("HL", "HR"):
        _, sy = leg_signs(leg)
        out += leg_chain(leg, "base_rear", (-hip_x, sy * HFE_SOLO8[1], 0), False)
    return out + "</robot>\n"


def main():
    for name, text in (("solo8", solo8()), ("solo9", solo9()), ("solo12", solo12())):
        path = os.path.join(HERE, name, f"{name}.urdf")
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        print(f"wrote {path}")
    front, rear = solo9_halves()
    for label, (mass, com, inertia) in (("base_front", front), ("base_rear", rear)):
        print(f"solo9 {label}: mass {num(mass)} com ({vec(com)}) inertia ({vec(inertia)})")
    print(f"base box {vec(BASE_BOX)}; waist torque limit {num(WAIST_TORQUE_NM)} N*m")


if __name__ == "__main__":
    main()
