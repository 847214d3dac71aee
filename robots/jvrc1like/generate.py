#!/usr/bin/python3
"""Writes jvrc1like: a full-size (JVRC-1-class) humanoid description packaged as published
robots are, and its robot module. Python 3 standard library only: /usr/bin/python3 generate.py

Written by us from public figures of the class (JVRC-1, AIST's virtual humanoid for the Virtual
Robotics Challenge: 1.71 m, 62 kg, HRP-style joint layout; its published segment lengths are
quoted below). No file of any robot description was copied. Every mass, inertia, limit, gain and
armature is an ESTIMATE.

What it exercises, on purpose (robots/README.md, "What the loader reads"):
- a ROS-style package, jvrc1like_description/ with urdf/ and meshes/, the URDF naming its meshes
  package://jvrc1like_description/...;
- a massless root `base_link` and the pelvis fixed to it;
- meshes in four formats: binary STL in millimetres (scale 0.001; legs), single-object OBJ
  (arms), COLLADA .dae (pelvis, waist, torso, head) and ASCII STL (fingers); collision meshes
  on the feet, shins, thighs, torso, head, forearms and hands;
- <mimic> finger joints (one a mimic of a mimic), locked in the left hand;
- no sole, palm or camera links: the module adds them as `frames` by offset;
- placeholder <limit effort="100" velocity="10"> on every joint, as published URDFs often
  have, replaced by the module's drives;
- <transmission> and <gazebo> elements, which the loader ignores;
- the controller's defaults: the module gives no task gains.

Conventions at q = 0: x forward, y left, z up in every link; legs stretched, arms hanging.
"""

import math
import os
import struct
import sys

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import urdfkit as uk  # noqa: E402
from urdfkit import Shape, cyl_x, cyl_y, cyl_z, f, v3  # noqa: E402

D = math.radians
PACKAGE = "jvrc1like_description"

# ----------------------------------------------------------------------------- figures (m, kg)
HEIGHT, MASS = 1.71, 62.0
THIGH, SHANK, ANKLE_H = 0.389, 0.357, 0.108   # JVRC-1's published leg lengths
HIP_Y = 0.096                                 # JVRC-1's lateral hip spacing, +-y
UPPER_ARM, FOREARM = 0.305, 0.239             # JVRC-1's arm lengths
HIP_YAW_Z = 0.05          # hip yaw axis above the hip roll/pitch centre
SOLE_L, SOLE_W, SOLE_T = 0.25, 0.14, 0.03
SOLE_X = 0.012            # sole centre ahead of the ankle axis: half-sitting CoM over it
WAIST_P_Z, WAIST_Y_Z = 0.11, 0.035
SHOULDER_Z, SHOULDER_P_Y, SHOULDER_R_Y, SHOULDER_Y_Z = 0.32, 0.17, 0.035, 0.045
WRIST_Y_Z = 0.11          # wrist yaw below the elbow; wrist pitch/roll at FOREARM
NECK_Y_Z, NECK_P_Z = 0.42, 0.055
HEAD_R = 0.11
HEAD_C = HEIGHT - (ANKLE_H + SHANK + THIGH + WAIST_P_Z + WAIST_Y_Z + NECK_Y_Z + NECK_P_Z) - HEAD_R
CAM_PITCH_DEG = 30.0      # JVRC-1's camera pitch
CAM_XYZ = (0.105, 0.0, HEAD_C)   # optical centre in the head link

M = {  # link masses, total 62.0 kg
    "pelvis": 8.5,
    "hip_yaw": 1.0, "hip_roll": 1.5, "thigh": 5.2, "shank": 3.3, "ankle_pitch": 0.6,
    "foot": 1.6,
    "waist": 1.2, "torso": 14.2, "neck": 0.3, "head": 3.0,
    "shoulder_pitch": 0.6, "shoulder_roll": 0.6, "upper_arm": 1.5, "forearm": 1.0,
    "wrist_yaw": 0.4, "wrist_pitch": 0.15, "hand": 0.45,
    "finger1": 0.05, "finger2": 0.05, "finger2_tip": 0.03,
}

# RIGHT-side / centre limits (deg) and the module's motors (effort N m, velocity rad/s). Left
# roll and yaw joints are mirrored.
LIMITS = {
    "hip_yaw": (-45, 25, 100, 6.0), "hip_roll": (-30, 20, 200, 6.0),
    "hip_pitch": (-120, 45, 250, 7.0), "knee": (0, 150, 300, 7.0),
    "ankle_pitch": (-70, 45, 200, 6.0), "ankle_roll": (-25, 25, 150, 6.0),
    "waist_pitch": (-20, 50, 200, 4.0), "waist_yaw": (-60, 60, 150, 4.0),
    "neck_yaw": (-70, 70, 20, 5.0), "neck_pitch": (-35, 45, 20, 5.0),
    "shoulder_pitch": (-180, 60, 80, 5.0), "shoulder_roll": (-95, 15, 80, 5.0),
    "shoulder_yaw": (-90, 90, 50, 6.0), "elbow": (-145, 3, 60, 6.0),
    "wrist_yaw": (-90, 90, 30, 7.0), "wrist_pitch": (-70, 70, 30, 7.0),
    "wrist_roll": (-45, 45, 30, 7.0), "finger1": (-10, 60, 10, 3.0),
    # The mimic fingers' own ranges, which cover finger1's through their multipliers (-1, -0.8).
    "finger2": (-60, 10, 10, 3.0), "finger2_tip": (-50, 10, 10, 3.0),
}
MIRRORED = {"hip_yaw", "hip_roll", "ankle_roll", "shoulder_roll", "shoulder_yaw", "wrist_yaw",
            "wrist_roll"}
# Position-mode gains and armature: hrp4like's scaled by the gravity load ratio, mass x length
# (62/39 x 1.71/1.51 = 1.8), armature by 1.6 (the explicit-PD margin printed below stays > 2x).
GAINS = {  # (kp N m/rad, kd N m s/rad, armature kg m^2)
    "hip_yaw": (5400, 108, 0.13), "hip_roll": (5400, 108, 0.19), "hip_pitch": (5400, 108, 0.19),
    "knee": (6500, 108, 0.19), "ankle_pitch": (3200, 108, 0.13), "ankle_roll": (3200, 108, 0.12),
    "waist_pitch": (5400, 36, 0.16), "waist_yaw": (5400, 36, 0.13),
    "neck_yaw": (540, 9, 0.016), "neck_pitch": (540, 9, 0.016),
    "shoulder_pitch": (1260, 54, 0.08), "shoulder_roll": (1260, 54, 0.08),
    "shoulder_yaw": (1260, 54, 0.064), "elbow": (1260, 54, 0.064),
    "wrist_yaw": (540, 18, 0.032), "wrist_pitch": (540, 18, 0.032),
    "wrist_roll": (540, 18, 0.032), "finger1": (90, 1.8, 0.008),
}
HALF_SITTING_DEG = {}
for _s in ("r", "l"):
    HALF_SITTING_DEG.update({f"{_s}_hip_pitch_joint": -22.0, f"{_s}_knee_joint": 41.0,
                             f"{_s}_ankle_pitch_joint": -19.0})
HALF_SITTING_DEG["waist_pitch_joint"] = 8.0
for _s, _roll in (("r", -10.0), ("l", 10.0)):
    HALF_SITTING_DEG.update({f"{_s}_shoulder_pitch_joint": -3.0,
                             f"{_s}_shoulder_roll_joint": _roll, f"{_s}_elbow_joint": -30.0})
LOCKED = {"l_finger1_joint": 0.2}   # rad: the left hand closed a little, its mimics with it

COLORS = {"white": (0.9, 0.9, 0.92, 1), "dark": (0.22, 0.22, 0.26, 1),
          "orange": (0.9, 0.45, 0.1, 1), "glass": (0.05, 0.05, 0.1, 1)}
X_AXIS, Y_AXIS, Z_AXIS = [1, 0, 0], [0, 1, 0], [0, 0, 1]


# ----------------------------------------------------------------------------- description
class Link:
    """A link: mass and solid primitives (inertia, and the mesh they are written to)."""

    def __init__(self, name, mass=None, shapes=(), fmt="stl", color="white"):
        self.name, self.mass, self.shapes = name, mass, list(shapes)
        self.fmt, self.color = fmt, color


class Joint:
    def __init__(self, name, jtype, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None,
                 lower=0.0, upper=0.0, mimic=None):
        self.name, self.type, self.parent, self.child = name, jtype, parent, child
        self.xyz, self.rpy, self.axis = list(xyz), list(rpy), axis
        self.lower, self.upper, self.mimic = lower, upper, mimic


def build():
    links, joints = [], []

    def rev(side, kind, parent, child, xyz, axis, mimic=None):
        lo, hi = LIMITS[kind][:2]
        if side == "l" and kind in MIRRORED:
            lo, hi = -hi, -lo
        prefix = f"{side}_" if side else ""
        joints.append(Joint(f"{prefix}{kind}_joint", "revolute", parent, child, xyz, axis=axis,
                            lower=D(lo), upper=D(hi), mimic=mimic))

    links.append(Link("base_link"))
    joints.append(Joint("base_link_to_pelvis", "fixed", "base_link", "pelvis"))
    links.append(Link("pelvis", M["pelvis"], [
        Shape("box", [0.16, 0.27, 0.13], [0, 0, 0.045], collision=True),
        Shape("box", [0.11, 0.14, 0.05], [-0.015, 0, 0.13])], fmt="dae"))

    for side, sy in (("r", -1.0), ("l", 1.0)):
        n = lambda s: f"{side}_{s}_link"  # noqa: E731
        rev(side, "hip_yaw", "pelvis", n("hip_yaw"), [0, sy * HIP_Y, HIP_YAW_Z], Z_AXIS)
        links.append(Link(n("hip_yaw"), M["hip_yaw"], [cyl_z(0.04, 0.055, [0, 0, -0.012])],
                          color="dark"))
        rev(side, "hip_roll", n("hip_yaw"), n("hip_roll"), [0, 0, -HIP_YAW_Z], X_AXIS)
        links.append(Link(n("hip_roll"), M["hip_roll"], [cyl_x(0.045, 0.11, [0, 0, 0])],
                          color="dark"))
        rev(side, "hip_pitch", n("hip_roll"), n("thigh"), [0, 0, 0], Y_AXIS)
        links.append(Link(n("thigh"), M["thigh"], [
            cyl_y(0.05, 0.10, [0, 0, 0]),
            cyl_z(0.062, 0.27, [0, 0, -0.2], collision=True),
            cyl_y(0.05, 0.10, [0, 0, -THIGH], solid=False)]))
        rev(side, "knee", n("thigh"), n("shank"), [0, 0, -THIGH], Y_AXIS)
        links.append(Link(n("shank"), M["shank"], [
            cyl_z(0.055, 0.26, [0, 0, -0.18], collision=True),
            cyl_y(0.04, 0.09, [0, 0, -SHANK], solid=False)]))
        rev(side, "ankle_pitch", n("shank"), n("ankle_pitch"), [0, 0, -SHANK], Y_AXIS)
        links.append(Link(n("ankle_pitch"), M["ankle_pitch"], [cyl_y(0.034, 0.08, [0, 0, 0])],
                          color="dark"))
        rev(side, "ankle_roll", n("ankle_pitch"), n("foot"), [0, 0, 0], X_AXIS)
        links.append(Link(n("foot"), M["foot"], [
            Shape("box", [SOLE_L, SOLE_W, SOLE_T], [SOLE_X, 0, -ANKLE_H + SOLE_T / 2],
                  collision=True),
            Shape("box", [0.09, 0.08, ANKLE_H - SOLE_T - 0.005],
                  [0, 0, -(ANKLE_H + SOLE_T) / 2 - 0.0025])], color="orange"))

    rev("", "waist_pitch", "pelvis", "waist_link", [0, 0, WAIST_P_Z], Y_AXIS)
    links.append(Link("waist_link", M["waist"], [
        cyl_y(0.045, 0.11, [0, 0, 0]), cyl_z(0.055, 0.035, [0, 0, 0.017])], fmt="dae",
        color="dark"))
    rev("", "waist_yaw", "waist_link", "torso_link", [0, 0, WAIST_Y_Z], Z_AXIS)
    links.append(Link("torso_link", M["torso"], [
        Shape("box", [0.18, 0.26, 0.35], [0, 0, 0.195], collision=True),
        Shape("box", [0.07, 0.18, 0.22], [-0.115, 0, 0.21])], fmt="dae"))
    rev("", "neck_yaw", "torso_link", "neck_link", [0, 0, NECK_Y_Z], Z_AXIS)
    links.append(Link("neck_link", M["neck"], [cyl_z(0.028, 0.055, [0, 0, 0.022])], fmt="dae",
                      color="dark"))
    rev("", "neck_pitch", "neck_link", "head_link", [0, 0, NECK_P_Z], Y_AXIS)
    links.append(Link("head_link", M["head"], [
        Shape("sphere", [HEAD_R], [0, 0, HEAD_C], collision=True),
        Shape("box", [0.03, 0.15, 0.055], [0.095, 0, HEAD_C])], fmt="dae"))

    for side, sy in (("r", -1.0), ("l", 1.0)):
        n = lambda s: f"{side}_{s}_link"  # noqa: E731
        rev(side, "shoulder_pitch", "torso_link", n("shoulder_pitch"),
            [0, sy * SHOULDER_P_Y, SHOULDER_Z], Y_AXIS)
        links.append(Link(n("shoulder_pitch"), M["shoulder_pitch"],
                          [cyl_y(0.04, 0.055, [0, -sy * 0.01, 0])], fmt="obj", color="dark"))
        rev(side, "shoulder_roll", n("shoulder_pitch"), n("shoulder_roll"),
            [0, sy * SHOULDER_R_Y, 0], X_AXIS)
        links.append(Link(n("shoulder_roll"), M["shoulder_roll"],
                          [Shape("sphere", [0.05], [0, 0, 0])], fmt="obj"))
        rev(side, "shoulder_yaw", n("shoulder_roll"), n("upper_arm"), [0, 0, -SHOULDER_Y_Z],
            Z_AXIS)
        ua = UPPER_ARM - SHOULDER_Y_Z
        links.append(Link(n("upper_arm"), M["upper_arm"], [
            cyl_z(0.043, ua - 0.055, [0, 0, -(ua - 0.055) / 2 - 0.012]),
            cyl_y(0.04, 0.08, [0, 0, -ua])], fmt="obj"))
        rev(side, "elbow", n("upper_arm"), n("forearm"), [0, 0, -ua], Y_AXIS)
        links.append(Link(n("forearm"), M["forearm"], [
            cyl_z(0.036, WRIST_Y_Z - 0.045, [0, 0, -WRIST_Y_Z / 2 - 0.012], collision=True)],
            fmt="obj"))
        rev(side, "wrist_yaw", n("forearm"), n("wrist_yaw"), [0, 0, -WRIST_Y_Z], Z_AXIS)
        wp = FOREARM - WRIST_Y_Z
        links.append(Link(n("wrist_yaw"), M["wrist_yaw"], [
            cyl_z(0.033, wp - 0.035, [0, 0, -(wp - 0.035) / 2])], fmt="obj"))
        rev(side, "wrist_pitch", n("wrist_yaw"), n("wrist_pitch"), [0, 0, -wp], Y_AXIS)
        links.append(Link(n("wrist_pitch"), M["wrist_pitch"], [cyl_y(0.022, 0.05, [0, 0, 0])],
                          fmt="obj", color="dark"))
        rev(side, "wrist_roll", n("wrist_pitch"), n("hand"), [0, 0, 0], X_AXIS)
        links.append(Link(n("hand"), M["hand"], [
            Shape("box", [0.08, 0.035, 0.085], [0, 0, -0.065], collision=True)], fmt="obj",
            color="dark"))
        # A gripper: finger1 is driven; finger2 opposes it (mimic, -1) and finger2's tip curls
        # with finger2 (a mimic of the mimic, 0.8).
        rev(side, "finger1", n("hand"), n("finger1"), [0.025, 0, -0.108], Y_AXIS)
        rev(side, "finger2", n("hand"), n("finger2"), [-0.025, 0, -0.108], Y_AXIS,
            mimic=(f"{side}_finger1_joint", -1.0, 0.0))
        rev(side, "finger2_tip", n("finger2"), n("finger2_tip"), [0, 0, -0.05], Y_AXIS,
            mimic=(f"{side}_finger2_joint", 0.8, 0.0))
        for finger, length in (("finger1", 0.055), ("finger2", 0.05), ("finger2_tip", 0.03)):
            links.append(Link(n(finger), M[finger], [
                Shape("box", [0.018, 0.028, length], [0, 0, -length / 2])], fmt="ascii_stl",
                color="dark"))
    return links, joints


# ----------------------------------------------------------------------------- meshes
def shape_triangles(s):
    """Triangles (outward, counter-clockwise) of a primitive, in its link's frame."""
    if s.kind == "box":
        hx, hy, hz = (x / 2 for x in s.size)
        c = [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
        quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4),
                 (1, 5, 7, 3)]
        tris = [(c[a], c[b], c[d]) for a, b, _, d in quads] + \
               [(c[b], c[cc], c[d]) for _, b, cc, d in quads]
    elif s.kind == "cylinder":
        r, h, k = s.size[0], s.size[1], 24
        ring = [[r * math.cos(2 * math.pi * i / k), r * math.sin(2 * math.pi * i / k)]
                for i in range(k)]
        tris = []
        for i in range(k):
            a, b = ring[i], ring[(i + 1) % k]
            lo_a, lo_b = [a[0], a[1], -h / 2], [b[0], b[1], -h / 2]
            hi_a, hi_b = [a[0], a[1], h / 2], [b[0], b[1], h / 2]
            tris += [(lo_a, lo_b, hi_b), (lo_a, hi_b, hi_a),
                     ([0, 0, h / 2], hi_a, hi_b), ([0, 0, -h / 2], lo_b, lo_a)]
    else:
        r, nlat, nlon = s.size[0], 8, 16
        pt = lambda i, j: [r * math.sin(math.pi * i / nlat) * math.cos(2 * math.pi * j / nlon),  # noqa: E731
                           r * math.sin(math.pi * i / nlat) * math.sin(2 * math.pi * j / nlon),
                           r * math.cos(math.pi * i / nlat)]
        tris = []
        for i in range(nlat):
            for j in range(nlon):
                a, b, c, d = pt(i, j), pt(i + 1, j), pt(i + 1, j + 1), pt(i, j + 1)
                if i > 0:
                    tris.append((a, b, d))
                if i < nlat - 1:
                    tris.append((b, c, d))
    R = uk.rpy_to_mat(s.rpy)
    return [tuple(uk.add(uk.mat_vec(R, v), s.xyz) for v in t) for t in tris]


def normal(t):
    n = uk.cross(uk.sub(t[1], t[0]), uk.sub(t[2], t[0]))
    length = uk.norm(n)
    return [x / length for x in n] if length > 0 else [0.0, 0.0, 1.0]


def write_binary_stl(path, tris, unit):
    with open(path, "wb") as fh:
        fh.write(b"jvrc1like binary STL".ljust(80, b" "))
        fh.write(struct.pack("<I", len(tris)))
        for t in tris:
            fh.write(struct.pack("<3f", *normal(t)))
            for v in t:
                fh.write(struct.pack("<3f", *(x / unit for x in v)))
            fh.write(struct.pack("<H", 0))


def write_ascii_stl(path, name, tris):
    out = [f"solid {name}"]
    for t in tris:
        out.append(f"  facet normal {v3(normal(t))}\n    outer loop")
        out += [f"      vertex {v3(v)}" for v in t]
        out.append("    endloop\n  endfacet")
    out.append(f"endsolid {name}")
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")


def write_obj(path, name, tris):
    out = [f"o {name}"]
    for t in tris:
        out += [f"v {v3(v)}" for v in t]
    out += [f"f {3 * i + 1} {3 * i + 2} {3 * i + 3}" for i in range(len(tris))]
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")


def write_dae(path, name, tris):
    positions = " ".join(v3(v) for t in tris for v in t)
    indices = " ".join(str(i) for i in range(3 * len(tris)))
    with open(path, "w") as fh:
        fh.write(f"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="{name}" name="{name}">
      <mesh>
        <source id="{name}-positions">
          <float_array id="{name}-positions-array" count="{9 * len(tris)}">{positions}</float_array>
          <technique_common>
            <accessor source="#{name}-positions-array" count="{3 * len(tris)}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="{name}-vertices"><input semantic="POSITION" source="#{name}-positions"/></vertices>
        <triangles count="{len(tris)}"><input semantic="VERTEX" source="#{name}-vertices" offset="0"/><p>{indices}</p></triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene"><node id="{name}-node"><instance_geometry url="#{name}"/></node></visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
""")


EXTENSION = {"stl": "stl", "ascii_stl": "stl", "obj": "obj", "dae": "dae"}


def write_mesh(link, kind, shapes):
    """Writes the link's mesh of `shapes` under meshes/KIND/; returns (uri, scale)."""
    tris = [t for s in shapes for t in shape_triangles(s)]
    base = f"{link.name}.{EXTENSION[link.fmt]}"
    path = os.path.join(HERE, PACKAGE, "meshes", kind, base)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    scale = 1.0
    if link.fmt == "stl":
        scale = 0.001   # millimetres, as CAD exports are
        write_binary_stl(path, tris, scale)
    elif link.fmt == "ascii_stl":
        write_ascii_stl(path, link.name, tris)
    elif link.fmt == "obj":
        write_obj(path, link.name, tris)
    else:
        write_dae(path, link.name, tris)
    return f"package://{PACKAGE}/meshes/{kind}/{base}", scale


def mesh_xml(uri, scale):
    return f'<mesh filename="{uri}" scale="{v3([scale] * 3)}"/>'


def write_urdf(path, links, joints):
    out = ['<?xml version="1.0"?>',
           "<!-- Generated by robots/jvrc1like/generate.py; do not edit by hand. A full-size",
           "     (JVRC-1-class) humanoid written from public figures; every mass, inertia and",
           "     limit is an estimate; the limits' effort and velocity are placeholders. -->",
           '<robot name="jvrc1like">']
    for name, rgba in COLORS.items():
        out.append(f'  <material name="{name}"><color rgba="{v3(rgba)}"/></material>')
    for link in links:
        if link.mass is None:
            out.append(f'  <link name="{link.name}"/>')
            continue
        com, I = uk.composite_inertial(link.mass, link.shapes, link.name)
        out += [f'  <link name="{link.name}">', "    <inertial>",
                f'      <origin xyz="{v3(com)}" rpy="0 0 0"/>',
                f'      <mass value="{f(link.mass)}"/>',
                f'      <inertia ixx="{f(I[0][0])}" ixy="{f(I[0][1])}" ixz="{f(I[0][2])}" '
                f'iyy="{f(I[1][1])}" iyz="{f(I[1][2])}" izz="{f(I[2][2])}"/>', "    </inertial>"]
        uri, scale = write_mesh(link, "visual", link.shapes)
        out += ["    <visual>", '      <origin xyz="0 0 0" rpy="0 0 0"/>',
                f"      <geometry>{mesh_xml(uri, scale)}</geometry>",
                f'      <material name="{link.color}"/>', "    </visual>"]
        collision = [s for s in link.shapes if s.collision]
        if collision:
            uri, scale = write_mesh(link, "collision", collision)
            out += ["    <collision>", '      <origin xyz="0 0 0" rpy="0 0 0"/>',
                    f"      <geometry>{mesh_xml(uri, scale)}</geometry>", "    </collision>"]
        out.append("  </link>")
    for j in joints:
        out += [f'  <joint name="{j.name}" type="{j.type}">', f'    <parent link="{j.parent}"/>',
                f'    <child link="{j.child}"/>',
                f'    <origin xyz="{v3(j.xyz)}" rpy="{v3(j.rpy)}"/>']
        if j.type != "fixed":
            out += [f'    <axis xyz="{v3(j.axis)}"/>',
                    f'    <limit lower="{f(j.lower)}" upper="{f(j.upper)}" effort="100" '
                    'velocity="10"/>']
        if j.mimic:
            leader, multiplier, offset = j.mimic
            out.append(f'    <mimic joint="{leader}" multiplier="{f(multiplier)}" '
                       f'offset="{f(offset)}"/>')
        out.append("  </joint>")
    for j in joints:
        if j.type != "fixed" and not j.mimic:
            out += [f'  <transmission name="{j.name}_transmission">',
                    "    <type>transmission_interface/SimpleTransmission</type>",
                    f'    <joint name="{j.name}"><hardwareInterface>'
                    "hardware_interface/EffortJointInterface</hardwareInterface></joint>",
                    f'    <actuator name="{j.name}_motor"><mechanicalReduction>100'
                    "</mechanicalReduction></actuator>", "  </transmission>"]
    out += ['  <gazebo reference="head_link"><material>Gazebo/White</material></gazebo>',
            "</robot>"]
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")


# ----------------------------------------------------------------------------- module
def kind_of(joint):
    name = joint[:-len("_joint")]
    return name[2:] if name[:2] in ("r_", "l_") else name


def camera_rpy():
    a = D(CAM_PITCH_DEG)
    z_opt = [math.cos(a), 0.0, -math.sin(a)]
    x_opt = [0.0, -1.0, 0.0]
    y_opt = uk.cross(z_opt, x_opt)
    return uk.mat_to_rpy([[x_opt[i], y_opt[i], z_opt[i]] for i in range(3)])


def write_module(path, joints):
    actuated = [j.name for j in joints if j.type != "fixed" and not j.mimic and
                j.name not in LOCKED]
    out = ["# Robot module of jvrc1like. Generated by generate.py; gains, armature and motor",
           "# limits are estimates (see README.md). Schema: robots/README.md.",
           "name: jvrc1like",
           "urdf: jvrc1like_description/urdf/jvrc1like.urdf   # relative to this file",
           f"package_paths: {{{PACKAGE}: {PACKAGE}}}",
           "friction: 0.7",
           "# The URDF has no sole, palm or camera links: they are frames by offset (m, rad).",
           "frames:"]
    for side in ("l", "r"):
        out.append(f"  {side}_sole: {{parent: {side}_foot_link, xyz: [{f(SOLE_X)}, 0, "
                   f"{f(-ANKLE_H)}]}}")
    for side in ("l", "r"):
        out.append(f"  {side}_palm: {{parent: {side}_hand_link, xyz: [0, 0, -0.065]}}")
    out.append(f"  head_camera: {{parent: head_link, xyz: [{v3(CAM_XYZ).replace(' ', ', ')}], "
               f"rpy: [{v3(camera_rpy()).replace(' ', ', ')}]}}")
    out += ["feet:",
            f"  left:  {{frame: l_sole, length: {f(SOLE_L)}, width: {f(SOLE_W)}}}",
            f"  right: {{frame: r_sole, length: {f(SOLE_L)}, width: {f(SOLE_W)}}}",
            "hands:", "  left:  {frame: l_palm}", "  right: {frame: r_palm}",
            "torso: {frame: torso_link}",
            "camera: {frame: head_camera, width: 640, height: 480, hfov_deg: 60}",
            "locked_joints: {" + ", ".join(f"{k}: {f(v)}" for k, v in LOCKED.items()) + "}",
            "half_sitting_deg:                # joints not listed are at 0"]
    out += [f"  {j}: {f(v)}" for j, v in HALF_SITTING_DEG.items()]
    out.append("joints:   # kp N m/rad, kd N m s/rad, armature kg m^2; effort N m and velocity "
               "rad/s replace the URDF's placeholders")
    for j in actuated:
        kp, kd, arm = GAINS[kind_of(j)]
        effort, velocity = LIMITS[kind_of(j)][2:]
        out.append(f"  {j}: {{kp: {f(kp)}, kd: {f(kd)}, armature: {f(arm)}, effort: {f(effort)}, "
                   f"velocity: {f(velocity)}}}")
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")
    return actuated


# ----------------------------------------------------------------------------- report
def report(links, actuated):
    """Figures from the generator's own primitives (the meshes are written from them)."""
    mass = sum(link.mass or 0.0 for link in links)
    print(f"total mass            {mass:.3f} kg")
    print(f"actuated joints       {len(actuated)} (mimic and locked joints excluded)")
    print(f"stretched leg         {ANKLE_H + SHANK + THIGH:.4f} m (hip pitch axis to sole)")
    print(f"head centre           {HEAD_C:.4f} m above neck pitch; top of head at q=0 "
          f"{HEIGHT:.3f} m")
    rows = uk.pd_stability_rows({k: v for k, v in GAINS.items()}, 0.001)
    worst = min(rows, key=lambda r: r[5])
    print(f"explicit PD at h = 1 ms: smallest armature margin {worst[5]:.2f}x ({worst[0]}; the "
          f"joint's own link inertia adds to it)")


def main():
    links, joints = build()
    write_urdf(os.path.join(HERE, PACKAGE, "urdf", "jvrc1like.urdf"), links, joints)
    actuated = write_module(os.path.join(HERE, "module.yaml"), joints)
    report(links, actuated)


if __name__ == "__main__":
    main()
