#!/usr/bin/python3
"""Writes biped12.urdf and module.yaml: a simple 12-DoF biped used in tests so that nothing in
the code is specific to hrp4like. Python 3 standard library only: /usr/bin/python3 generate.py

It differs from hrp4like on purpose, to catch code that assumes one robot's conventions:
- other link and joint names, other masses (about 21 kg) and lengths, a box torso as the root;
- the left hip yaw axis is tilted 45 deg (axis 0 0.7071 0.7071), the right one is plain z;
- the right hip pitch, knee and ankle pitch turn about 0 -1 0, so the right knee bends with
  NEGATIVE angles (see half_sitting_deg);
- the left thigh frame is yawed 90 deg by its joint origin (its pitch axis is then written as
  1 0 0 in that frame) and the left knee origin yaws it back: non-identity joint-origin rpy;
- lateral and vertical offsets between the hip joints (no coincident hip axes);
- a massive `battery` link welded to the torso by a fixed joint (fixed-link inertia merging);
- massless hand frames on the torso sides and a camera optical frame on the torso top.
All figures are made up for testing; they describe no real robot.
"""

import math
import os
import sys

sys.dont_write_bytecode = True
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import urdfkit as uk  # noqa: E402
from urdfkit import Shape, Link, Joint, cyl_x, cyl_y, cyl_z  # noqa: E402

D = math.radians
THIGH, SHANK, ANKLE_H = 0.26, 0.24, 0.06
SOLE_L, SOLE_W, SOLE_T = 0.18, 0.10, 0.025
SOLE_X = -0.005         # sole centre behind the ankle (tuned: half-sitting CoM over the feet)
HIP_Y, HIP_Z = 0.08, -0.17   # hip yaw joints in the torso frame
TILT = [0.0, math.sqrt(0.5), math.sqrt(0.5)]   # left hip yaw axis

MASS = {"torso": 8.0, "battery": 2.0, "hip_yaw_link": 0.5, "hip_roll_link": 0.7,
        "thigh": 2.0, "shank": 1.3, "ankle_link": 0.3, "foot": 0.7}

LIMITS = {  # lower deg, upper deg, velocity rad/s, effort Nm, for a +y / +x / +z axis
    "hip_yaw": (-40, 40, 5.0, 30), "hip_roll": (-25, 25, 5.0, 60),
    "hip_pitch": (-110, 40, 6.0, 80), "knee": (0, 140, 6.0, 80),
    "ankle_pitch": (-60, 40, 5.0, 50), "ankle_roll": (-25, 25, 5.0, 40)}

GAINS = {"hip_yaw": (1200, 8, 0.04), "hip_roll": (1500, 10, 0.06), "hip_pitch": (1500, 10, 0.06),
         "knee": (2000, 15, 0.07), "ankle_pitch": (800, 6, 0.03), "ankle_roll": (800, 6, 0.025)}

MATERIALS = {"orange": (0.9, 0.5, 0.1, 1.0), "dark": (0.2, 0.2, 0.2, 1.0),
             "green": (0.2, 0.6, 0.3, 1.0)}


def lim(kind, flip=False):
    lo, hi, vel, eff = LIMITS[kind]
    if flip:  # the axis is reversed: the same motion has the opposite sign
        lo, hi = -hi, -lo
    return dict(lower=D(lo), upper=D(hi), velocity=vel, effort=eff)


def build():
    links = [Link("torso", MASS["torso"], [
        Shape("box", [0.16, 0.26, 0.30], [0, 0, 0], material="orange", collision=True)])]
    joints = []
    joints.append(Joint("battery_weld", "fixed", "torso", "battery", [-0.12, 0, 0.03]))
    links.append(Link("battery", MASS["battery"], [
        Shape("box", [0.08, 0.18, 0.14], [0, 0, 0], material="dark", collision=True)]))
    for name, xyz in (("l_hand", [0, 0.145, 0.06]), ("r_hand", [0, -0.145, 0.06])):
        joints.append(Joint(f"{name}_fixed", "fixed", "torso", name, xyz))
        links.append(Link(name))
    # Camera optical frame: z forward pitched 35 deg down, x right, y down.
    a = D(35.0)
    z_opt, x_opt = [math.cos(a), 0, -math.sin(a)], [0, -1, 0]
    y_opt = uk.cross(z_opt, x_opt)
    R = [[x_opt[i], y_opt[i], z_opt[i]] for i in range(3)]
    joints.append(Joint("head_camera_fixed", "fixed", "torso", "head_camera", [0.085, 0, 0.13],
                        uk.mat_to_rpy(R)))
    links.append(Link("head_camera"))

    for s, sy in (("l", 1.0), ("r", -1.0)):
        left = s == "l"
        J = lambda *a, **k: joints.append(Joint(*a, **k))  # noqa: E731
        J(f"{s}_hip_yaw", "revolute", "torso", f"{s}_hip_yaw_link", [0.01, sy * HIP_Y, HIP_Z],
          axis=TILT if left else [0, 0, 1], **lim("hip_yaw"))
        links.append(Link(f"{s}_hip_yaw_link", MASS["hip_yaw_link"], [
            cyl_z(0.03, 0.04, [0, 0, -0.01], material="dark")]))
        J(f"{s}_hip_roll", "revolute", f"{s}_hip_yaw_link", f"{s}_hip_roll_link",
          [0, 0, -0.04], axis=[1, 0, 0], **lim("hip_roll"))
        links.append(Link(f"{s}_hip_roll_link", MASS["hip_roll_link"], [
            cyl_x(0.035, 0.08, [0, 0, 0], material="dark"),
            Shape("box", [0.04, 0.03, 0.04], [0, sy * 0.015, -0.01], material="dark")]))
        # Left: the thigh frame is yawed +90 deg, so +y of the hip becomes +x of the thigh.
        J(f"{s}_hip_pitch", "revolute", f"{s}_hip_roll_link", f"{s}_thigh",
          [0, sy * 0.02, -0.015], [0, 0, math.pi / 2] if left else [0, 0, 0],
          axis=[1, 0, 0] if left else [0, -1, 0], **lim("hip_pitch", flip=not left))
        links.append(Link(f"{s}_thigh", MASS["thigh"], [
            cyl_z(0.045, THIGH - 0.07, [0, 0, -THIGH / 2], material="green", collision=True)]))
        J(f"{s}_knee", "revolute", f"{s}_thigh", f"{s}_shank", [0, 0, -THIGH],
          [0, 0, -math.pi / 2] if left else [0, 0, 0],
          axis=[0, 1, 0] if left else [0, -1, 0], **lim("knee", flip=not left))
        links.append(Link(f"{s}_shank", MASS["shank"], [
            cyl_z(0.04, SHANK - 0.08, [0, 0, -SHANK / 2 + 0.005], material="green",
                  collision=True),
            cyl_y(0.035, 0.07, [0, 0, 0], material="dark", solid=False)]))
        J(f"{s}_ankle_pitch", "revolute", f"{s}_shank", f"{s}_ankle_link", [0, 0, -SHANK],
          axis=[0, 1, 0] if left else [0, -1, 0], **lim("ankle_pitch", flip=not left))
        links.append(Link(f"{s}_ankle_link", MASS["ankle_link"], [
            cyl_y(0.025, 0.06, [0, 0, 0], material="dark")]))
        J(f"{s}_ankle_roll", "revolute", f"{s}_ankle_link", f"{s}_foot", [0, 0, 0],
          axis=[1, 0, 0], **lim("ankle_roll"))
        links.append(Link(f"{s}_foot", MASS["foot"], [
            Shape("box", [SOLE_L, SOLE_W, SOLE_T], [SOLE_X, 0, -ANKLE_H + SOLE_T / 2],
                  material="orange", collision=True),
            Shape("box", [0.05, 0.05, ANKLE_H - SOLE_T], [0, 0, -(ANKLE_H + SOLE_T) / 2],
                  material="dark")]))
        J(f"{s}_sole_fixed", "fixed", f"{s}_foot", f"{s}_sole", [SOLE_X, 0, -ANKLE_H])
        links.append(Link(f"{s}_sole"))
    return links, joints


ORDER = [f"{s}_{j}" for s in ("l", "r") for j in
         ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")]
# The right pitch joints turn about -y: the same posture has the opposite sign.
HALF_SITTING_DEG = {"l_hip_pitch": -25.0, "l_knee": 50.0, "l_ankle_pitch": -25.0,
                    "r_hip_pitch": 25.0, "r_knee": -50.0, "r_ankle_pitch": 25.0}


def main():
    urdf = os.path.join(HERE, "biped12.urdf")
    links, joints = build()
    uk.write_urdf(urdf, "biped12", links, joints, MATERIALS,
                  "Generated by robots/biped12/generate.py; do not edit by hand. A made-up "
                  "12-DoF test biped.")
    gains = {j: GAINS[j[2:]] for j in ORDER}
    uk.write_module_yaml(
        os.path.join(HERE, "module.yaml"),
        "Robot module of biped12, a made-up test biped. Generated by generate.py.\n"
        "Schema: robots/README.md.",
        "biped12", "biped12.urdf", 0.8,
        {"left": ("l_sole", SOLE_L, SOLE_W), "right": ("r_sole", SOLE_L, SOLE_W)},
        {"left": "l_hand", "right": "r_hand"}, "torso", ("head_camera", 320, 240, 70),
        HALF_SITTING_DEG, gains)

    m = uk.Model(urdf)
    m.validate()
    assert sorted(m.actuated) == sorted(ORDER)
    X0 = m.fk({})
    lo, hi = m.geom_z_extent({})
    sole_z = X0["l_sole"][1][2]
    assert abs(X0["r_sole"][1][2] - sole_z) < 1e-12
    qh = {j: D(v) for j, v in HALF_SITTING_DEG.items()}
    Xh = m.fk(qh)
    for s in ("l", "r"):  # the half-sitting feet are flat and the legs mirror each other
        R = Xh[f"{s}_sole"][0]
        assert abs(R[2][2] - 1.0) < 1e-12, f"{s} sole not flat in half-sitting"
    pl, pr = Xh["l_sole"][1], Xh["r_sole"][1]
    assert abs(pl[0] - pr[0]) < 1e-12 and abs(pl[2] - pr[2]) < 1e-12
    mid = uk.scale(0.5, uk.add(pl, pr))
    c = m.com(qh)
    c0 = m.com({})
    print(f"total mass            {m.total_mass():.3f} kg")
    print(f"height q=0            {hi - sole_z:.4f} m (sole to top of torso); lowest geometry "
          f"{lo - sole_z:+.4f} m")
    print(f"torso origin q=0      {-sole_z:.4f} m above the soles; half-sitting {-mid[2]:.4f} m")
    print(f"CoM q=0               ({c0[0] - X0['l_sole'][1][0]:+.4f}, {c0[1]:+.4f}) m from the "
          f"sole centres in x, y")
    print(f"half-sitting CoM      x {c[0] - mid[0]:+.4f} y {c[1] - mid[1]:+.4f} m from the "
          f"middle of the soles, height {c[2] - mid[2]:.4f} m")
    for name, q in (("q=0", {}), ("half-sitting", qh)):
        hits = m.collision_overlaps(q)
        print(f"collision AABB overlaps at {name}: {hits if hits else 'none'}")
    rows = uk.pd_stability_rows(gains, 0.001)
    worst = min(rows, key=lambda r: r[5])
    print(f"explicit PD at h = 1 ms: armature > h kd/2 + h^2 kp/4 for "
          f"{sum(r[5] > 1 for r in rows)}/{len(rows)} joints; smallest margin {worst[5]:.2f}x "
          f"({worst[0]}: {worst[3]} > {worst[4]:.5f})")


if __name__ == "__main__":
    main()
