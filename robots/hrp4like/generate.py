#!/usr/bin/python3
"""Writes hrp4like.urdf and module.yaml: an HRP-4-class humanoid written by us from published
figures (Kaneko et al., IROS 2011: 1.51 m, 39 kg, 34 DoF). Python 3 standard library only:
/usr/bin/python3 generate.py

Every segment length, mass, limit, gain and armature below is an ESTIMATE. Lengths and masses
start from de Leva (1996) segment tables scaled to 1.51 m / 39 kg (printed by this script),
then are adjusted to the HRP-4 figures (stretched leg ~0.8 m hip joint to sole, pelvis 0.747 m
in half-sitting, a light and slim upper body) and compared with the public JVRC-1 figures
scaled by 1.51/1.71. No proprietary HRP-4 model file was used.

Conventions at q = 0: x forward, y left, z up in every link; the robot stands straight, legs
stretched, arms hanging. Pitch joints turn about +y, roll about +x, yaw about +z.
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

# ----------------------------------------------------------------------------- reference figures
HEIGHT, MASS = 1.51, 39.0
# de Leva 1996, Table 4 (males): segment mass as % of body mass, length in mm for a 1741 mm
# stature (head: vertex-cervicale; trunk: cervicale-mid-hip; shank: knee-lateral malleolus).
DE_LEVA_MALE = {
    "head": (6.94, 242.9), "trunk": (43.46, 603.5), "upper_arm": (2.71, 281.7),
    "forearm": (1.62, 268.9), "hand": (0.61, 86.2), "thigh": (14.16, 422.2),
    "shank": (4.33, 434.0), "foot": (1.37, 258.1),
}
DE_LEVA_STATURE = 1.741
JVRC1 = {"height": 1.71, "thigh": 0.389, "shank": 0.357, "ankle": 0.108, "hip_y": 0.096,
         "upper_arm": 0.305, "forearm": 0.239}

# ----------------------------------------------------------------------------- our dimensions (m)
THIGH = 0.360          # hip pitch axis to knee axis (de Leva 0.366, JVRC-1 scaled 0.343)
SHANK = 0.336          # knee axis to ankle axis (JVRC-1 scaled 0.315)
ANKLE_H = 0.0955       # ankle axis above the sole (JVRC-1 scaled 0.095)
HIP_Y = 0.085          # lateral hip spacing, +-y (JVRC-1 scaled 0.0848)
HIP_YAW_Z = 0.045      # hip yaw motor above the hip roll/pitch centre
SOLE_L, SOLE_W, SOLE_T = 0.224, 0.13, 0.03   # sole rectangle and foot plate thickness
SOLE_X = 0.010         # sole centre ahead of the ankle axis (tuned: half-sitting CoM over it)
CHEST_P_Z = 0.100      # CHEST_P axis above the pelvis origin (hip roll/pitch height)
CHEST_Y_Z = 0.030      # CHEST_Y above CHEST_P; `torso` origin
SHOULDER_Z = 0.280     # shoulder axes above the torso origin
SHOULDER_P_Y = 0.150   # SHOULDER_P axis origin, +-y from the torso
SHOULDER_R_Y = 0.030   # SHOULDER_R further out: shoulder centre at +-0.18
SHOULDER_Y_Z = 0.040   # SHOULDER_Y below the shoulder centre
UPPER_ARM = 0.270      # shoulder centre to elbow axis (JVRC-1 scaled 0.269)
FOREARM = 0.211        # elbow axis to wrist centre (JVRC-1 scaled 0.211)
WRIST_Y_Z = 0.100      # WRIST_Y below the elbow; WRIST_P/R at FOREARM below the elbow
NECK_Y_Z = 0.340       # NECK_Y above the torso origin
NECK_P_Z = 0.050       # NECK_P above NECK_Y
HEAD_R = 0.095         # head sphere radius
HEAD_C = 0.1035        # head sphere centre above NECK_P -> top of head at q=0 is 1.51 m
CAM_PITCH_DEG = 25.0   # camera optical axis pitched down (JVRC-1: 30)
CAM_XYZ = (0.097, 0.0, 0.110)   # optical centre in the head (NECK_P_LINK) frame

# Link masses (kg), total 39.0. Legs near the human fraction but shifted toward the shank and
# foot (ankle actuators); trunk and head lighter than human (slim upper body); arms heavier
# than the human fraction (seven actuators and a gripper each).
M = {
    "base_link": 5.0,
    "HIP_Y_LINK": 0.60, "HIP_R_LINK": 0.95, "HIP_P_LINK": 3.30, "KNEE_P_LINK": 2.05,
    "ANKLE_P_LINK": 0.40, "ANKLE_R_LINK": 0.95,
    "CHEST_P_LINK": 0.80, "torso": 8.70, "NECK_Y_LINK": 0.20, "NECK_P_LINK": 2.00,
    "SHOULDER_P_LINK": 0.35, "SHOULDER_R_LINK": 0.35, "SHOULDER_Y_LINK": 0.90,
    "ELBOW_P_LINK": 0.60, "WRIST_Y_LINK": 0.25, "WRIST_P_LINK": 0.10, "WRIST_R_LINK": 0.25,
    "HAND_J0_LINK": 0.05, "HAND_J1_LINK": 0.05,
}

# Limits for the RIGHT side / centre joints: (lower deg, upper deg, velocity rad/s, effort Nm).
# Left roll and yaw joints are mirrored (lower, upper) -> (-upper, -lower).
LIMITS = {
    "HIP_Y": (-45, 25, 6.0, 60), "HIP_R": (-30, 20, 6.0, 120), "HIP_P": (-120, 45, 7.0, 150),
    "KNEE_P": (0, 150, 7.0, 150), "ANKLE_P": (-70, 45, 6.0, 100), "ANKLE_R": (-25, 25, 6.0, 80),
    "CHEST_P": (-20, 50, 4.0, 120), "CHEST_Y": (-60, 60, 4.0, 80),
    "NECK_Y": (-70, 70, 5.0, 10), "NECK_P": (-35, 45, 5.0, 10),
    "SHOULDER_P": (-180, 60, 5.0, 40), "SHOULDER_R": (-95, 15, 5.0, 40),
    "SHOULDER_Y": (-90, 90, 6.0, 25), "ELBOW_P": (-145, 3, 6.0, 30),
    "WRIST_Y": (-90, 90, 7.0, 20), "WRIST_P": (-70, 70, 7.0, 20), "WRIST_R": (-45, 45, 7.0, 20),
    "HAND_J0": (-10, 60, 3.0, 5), "HAND_J1": (-60, 10, 3.0, 5),
}
MIRRORED = {"HIP_Y", "HIP_R", "ANKLE_R", "SHOULDER_R", "SHOULDER_Y", "WRIST_Y", "WRIST_R"}

# Position-mode PD gains and reflected rotor inertia. JVRC-1 (62 kg) uses hip 5000/30, knee
# 6000/50, ankle 3000/20, waist 5000/32, arms 1100-1200/70-80; the gravity load scales with
# mass x length (39/62 x 1.51/1.71 = 0.56), so ours are those x ~0.6 (arm kd x 0.4: the arm
# links are light and the explicit-PD margin below stays > 2.5x). The leg joints' kd is 60:
# in single support the whole robot swings on the stance ankle's servo (about 14 kg m^2 on
# kp 1800), a mode that kd 12 damps at only 4 %, and whose sway takes the real ZMP away from
# the model's, onto the sole's edge. kd 60 damps it at 20 % and keeps the explicit-PD margin
# at 2x (ANKLE_R).
# Armature = rotor inertia x gear ratio^2, e.g. a 1e-5 kg m^2 rotor through 100:1 = 0.1 kg m^2.
GAINS = {  # (kp Nm/rad, kd Nm s/rad, armature kg m^2)
    "HIP_Y": (3000, 60, 0.08), "HIP_R": (3000, 60, 0.12), "HIP_P": (3000, 60, 0.12),
    "KNEE_P": (3600, 60, 0.12), "ANKLE_P": (1800, 60, 0.08), "ANKLE_R": (1800, 60, 0.06),
    "CHEST_P": (3000, 20, 0.10), "CHEST_Y": (3000, 20, 0.08),
    "NECK_Y": (300, 5, 0.01), "NECK_P": (300, 5, 0.01),
    "SHOULDER_P": (700, 30, 0.05), "SHOULDER_R": (700, 30, 0.05), "SHOULDER_Y": (700, 30, 0.04),
    "ELBOW_P": (700, 30, 0.04), "WRIST_Y": (300, 10, 0.02), "WRIST_P": (300, 10, 0.02),
    "WRIST_R": (300, 10, 0.02), "HAND_J0": (50, 1, 0.005), "HAND_J1": (50, 1, 0.005),
}

# The pelvis orientation task off: with it on (the controller's default), walk_mixed and
# walk_sideways in torque mode each meet a one-tick dip of the simulated contact force, beyond the
# force-step bound (docs/scenario.md, controller).
CONTROLLER = ["# The pelvis task off: with it, two torque-mode walks meet a one-tick contact-force dip",
              "# of the 1 ms physics step (docs/scenario.md, controller).",
              "controller: {pelvis: {weight: 0}}"]

HALF_SITTING_DEG = {}
for s in ("R", "L"):
    HALF_SITTING_DEG.update({f"{s}_HIP_P": -22.1, f"{s}_KNEE_P": 41.1, f"{s}_ANKLE_P": -18.9})
HALF_SITTING_DEG["CHEST_P"] = 8.0
for s, roll in (("R", -10.0), ("L", 10.0)):
    HALF_SITTING_DEG.update({f"{s}_SHOULDER_P": -3.0, f"{s}_SHOULDER_R": roll,
                             f"{s}_ELBOW_P": -30.0})

MATERIALS = {"grey": (0.6, 0.6, 0.65, 1.0), "dark": (0.2, 0.2, 0.25, 1.0),
             "white": (0.92, 0.92, 0.92, 1.0), "blue": (0.15, 0.3, 0.75, 1.0),
             "glass": (0.05, 0.05, 0.1, 1.0)}

X_AXIS, Y_AXIS, Z_AXIS = [1, 0, 0], [0, 1, 0], [0, 0, 1]


def limit(kind, side):
    lo, hi, vel, eff = LIMITS[kind]
    if side == "L" and kind in MIRRORED:
        lo, hi = -hi, -lo
    return dict(lower=D(lo), upper=D(hi), velocity=vel, effort=eff)


def build():
    links, joints = [], []

    def rev(name, kind, side, parent, child, xyz, axis):
        joints.append(Joint(name, "revolute", parent, child, xyz, axis=axis,
                            **limit(kind, side)))

    def fixed(name, parent, child, xyz, rpy=(0, 0, 0)):
        joints.append(Joint(name, "fixed", parent, child, xyz, rpy))
        links.append(Link(child))

    # Pelvis: origin at the height of the hip roll/pitch centres, midway between them.
    links.append(Link("base_link", M["base_link"], [
        Shape("box", [0.14, 0.24, 0.12], [0, 0, 0.04], material="white", collision=True),
        Shape("box", [0.10, 0.12, 0.04], [-0.01, 0, 0.115], material="dark")]))

    for side, sy in (("R", -1.0), ("L", 1.0)):
        n = lambda s: f"{side}_{s}"  # noqa: E731
        # legs
        rev(n("HIP_Y"), "HIP_Y", side, "base_link", n("HIP_Y_LINK"), [0, sy * HIP_Y, HIP_YAW_Z],
            Z_AXIS)
        links.append(Link(n("HIP_Y_LINK"), M["HIP_Y_LINK"], [
            cyl_z(0.035, 0.05, [0, 0, -0.01], material="dark")]))
        rev(n("HIP_R"), "HIP_R", side, n("HIP_Y_LINK"), n("HIP_R_LINK"), [0, 0, -HIP_YAW_Z],
            X_AXIS)
        links.append(Link(n("HIP_R_LINK"), M["HIP_R_LINK"], [
            cyl_x(0.04, 0.10, [0, 0, 0], material="dark")]))
        rev(n("HIP_P"), "HIP_P", side, n("HIP_R_LINK"), n("HIP_P_LINK"), [0, 0, 0], Y_AXIS)
        links.append(Link(n("HIP_P_LINK"), M["HIP_P_LINK"], [
            cyl_y(0.045, 0.09, [0, 0, 0], material="dark"),
            cyl_z(0.055, 0.25, [0, 0, -0.185], material="white", collision=True),
            cyl_y(0.045, 0.09, [0, 0, -THIGH], material="dark", solid=False)]))
        rev(n("KNEE_P"), "KNEE_P", side, n("HIP_P_LINK"), n("KNEE_P_LINK"), [0, 0, -THIGH],
            Y_AXIS)
        links.append(Link(n("KNEE_P_LINK"), M["KNEE_P_LINK"], [
            cyl_z(0.05, 0.24, [0, 0, -0.17], material="white", collision=True),
            cyl_y(0.035, 0.08, [0, 0, -SHANK], material="dark", solid=False)]))
        rev(n("ANKLE_P"), "ANKLE_P", side, n("KNEE_P_LINK"), n("ANKLE_P_LINK"), [0, 0, -SHANK],
            Y_AXIS)
        links.append(Link(n("ANKLE_P_LINK"), M["ANKLE_P_LINK"], [
            cyl_y(0.03, 0.07, [0, 0, 0], material="dark")]))
        rev(n("ANKLE_R"), "ANKLE_R", side, n("ANKLE_P_LINK"), n("ANKLE_R_LINK"), [0, 0, 0],
            X_AXIS)
        links.append(Link(n("ANKLE_R_LINK"), M["ANKLE_R_LINK"], [
            Shape("box", [SOLE_L, SOLE_W, SOLE_T], [SOLE_X, 0, -ANKLE_H + SOLE_T / 2],
                  material="blue", collision=True),
            Shape("box", [0.08, 0.07, ANKLE_H - SOLE_T - 0.005],
                  [0, 0, -(ANKLE_H + SOLE_T) / 2 - 0.0025], material="dark")]))
        fixed(f"{side.lower()}_sole_fixed", n("ANKLE_R_LINK"), f"{side.lower()}_sole",
              [SOLE_X, 0, -ANKLE_H])

    # Waist and chest.
    rev("CHEST_P", "CHEST_P", "", "base_link", "CHEST_P_LINK", [0, 0, CHEST_P_Z], Y_AXIS)
    links.append(Link("CHEST_P_LINK", M["CHEST_P_LINK"], [
        cyl_y(0.04, 0.10, [0, 0, 0], material="dark"),
        cyl_z(0.05, 0.03, [0, 0, 0.015], material="dark")]))
    rev("CHEST_Y", "CHEST_Y", "", "CHEST_P_LINK", "torso", [0, 0, CHEST_Y_Z], Z_AXIS)
    links.append(Link("torso", M["torso"], [
        Shape("box", [0.15, 0.22, 0.31], [0, 0, 0.175], material="white", collision=True),
        Shape("box", [0.06, 0.16, 0.20], [-0.095, 0, 0.19], material="dark")]))  # backpack

    # Neck and head.
    rev("NECK_Y", "NECK_Y", "", "torso", "NECK_Y_LINK", [0, 0, NECK_Y_Z], Z_AXIS)
    links.append(Link("NECK_Y_LINK", M["NECK_Y_LINK"], [
        cyl_z(0.025, 0.05, [0, 0, 0.02], material="dark")]))
    rev("NECK_P", "NECK_P", "", "NECK_Y_LINK", "NECK_P_LINK", [0, 0, NECK_P_Z], Y_AXIS)
    links.append(Link("NECK_P_LINK", M["NECK_P_LINK"], [
        Shape("sphere", [HEAD_R], [0, 0, HEAD_C], material="white", collision=True),
        Shape("box", [0.03, 0.13, 0.05], [0.08, 0, CAM_XYZ[2]], material="glass")]))
    # Camera optical frame: z along the optical axis (forward, pitched down), x right, y down.
    a = D(CAM_PITCH_DEG)
    z_opt = [math.cos(a), 0.0, -math.sin(a)]
    x_opt = [0.0, -1.0, 0.0]
    y_opt = uk.cross(z_opt, x_opt)
    R_head_cam = [[x_opt[i], y_opt[i], z_opt[i]] for i in range(3)]
    fixed("head_camera_fixed", "NECK_P_LINK", "head_camera", CAM_XYZ, uk.mat_to_rpy(R_head_cam))

    # Arms: shoulder centre at (0, +-(SHOULDER_P_Y + SHOULDER_R_Y), SHOULDER_Z) in the torso.
    for side, sy in (("R", -1.0), ("L", 1.0)):
        n = lambda s: f"{side}_{s}"  # noqa: E731
        rev(n("SHOULDER_P"), "SHOULDER_P", side, "torso", n("SHOULDER_P_LINK"),
            [0, sy * SHOULDER_P_Y, SHOULDER_Z], Y_AXIS)
        links.append(Link(n("SHOULDER_P_LINK"), M["SHOULDER_P_LINK"], [
            cyl_y(0.035, 0.05, [0, -sy * 0.01, 0], material="dark")]))
        rev(n("SHOULDER_R"), "SHOULDER_R", side, n("SHOULDER_P_LINK"), n("SHOULDER_R_LINK"),
            [0, sy * SHOULDER_R_Y, 0], X_AXIS)
        links.append(Link(n("SHOULDER_R_LINK"), M["SHOULDER_R_LINK"], [
            Shape("sphere", [0.045], [0, 0, 0], material="white")]))
        rev(n("SHOULDER_Y"), "SHOULDER_Y", side, n("SHOULDER_R_LINK"), n("SHOULDER_Y_LINK"),
            [0, 0, -SHOULDER_Y_Z], Z_AXIS)
        ua = UPPER_ARM - SHOULDER_Y_Z  # SHOULDER_Y to elbow
        links.append(Link(n("SHOULDER_Y_LINK"), M["SHOULDER_Y_LINK"], [
            cyl_z(0.038, ua - 0.05, [0, 0, -(ua - 0.05) / 2 - 0.01], material="white",
                  collision=True),
            cyl_y(0.035, 0.07, [0, 0, -ua], material="dark")]))
        rev(n("ELBOW_P"), "ELBOW_P", side, n("SHOULDER_Y_LINK"), n("ELBOW_P_LINK"),
            [0, 0, -ua], Y_AXIS)
        links.append(Link(n("ELBOW_P_LINK"), M["ELBOW_P_LINK"], [
            cyl_z(0.032, WRIST_Y_Z - 0.04, [0, 0, -WRIST_Y_Z / 2 - 0.01], material="white",
                  collision=True)]))
        rev(n("WRIST_Y"), "WRIST_Y", side, n("ELBOW_P_LINK"), n("WRIST_Y_LINK"),
            [0, 0, -WRIST_Y_Z], Z_AXIS)
        wp = FOREARM - WRIST_Y_Z  # WRIST_Y to WRIST_P
        links.append(Link(n("WRIST_Y_LINK"), M["WRIST_Y_LINK"], [
            cyl_z(0.03, wp - 0.03, [0, 0, -(wp - 0.03) / 2], material="white",
                  collision=True)]))
        rev(n("WRIST_P"), "WRIST_P", side, n("WRIST_Y_LINK"), n("WRIST_P_LINK"), [0, 0, -wp],
            Y_AXIS)
        links.append(Link(n("WRIST_P_LINK"), M["WRIST_P_LINK"], [
            cyl_y(0.02, 0.045, [0, 0, 0], material="dark")]))
        rev(n("WRIST_R"), "WRIST_R", side, n("WRIST_P_LINK"), n("WRIST_R_LINK"), [0, 0, 0],
            X_AXIS)
        links.append(Link(n("WRIST_R_LINK"), M["WRIST_R_LINK"], [
            Shape("box", [0.07, 0.03, 0.075], [0, 0, -0.0575], material="dark",
                  collision=True)]))
        fixed(f"{side.lower()}_hand_palm_fixed", n("WRIST_R_LINK"), f"{side.lower()}_hand_palm",
              [0, 0, -0.0575])
        for j, fx in (("HAND_J0", 0.022), ("HAND_J1", -0.022)):
            rev(n(j), j, side, n("WRIST_R_LINK"), n(f"{j}_LINK"), [fx, 0, -0.095], Y_AXIS)
            links.append(Link(n(f"{j}_LINK"), M[f"{j}_LINK"], [
                Shape("box", [0.016, 0.026, 0.05], [0, 0, -0.025], material="grey",
                      collision=True)]))
    return links, joints


def command_order():
    legs = ["HIP_Y", "HIP_R", "HIP_P", "KNEE_P", "ANKLE_P", "ANKLE_R"]
    arm = ["SHOULDER_P", "SHOULDER_R", "SHOULDER_Y", "ELBOW_P", "WRIST_Y", "WRIST_P", "WRIST_R",
           "HAND_J0", "HAND_J1"]
    return ([f"R_{j}" for j in legs] + [f"L_{j}" for j in legs] +
            ["CHEST_P", "CHEST_Y", "NECK_Y", "NECK_P"] +
            [f"R_{j}" for j in arm] + [f"L_{j}" for j in arm])


def kind_of(joint):
    return joint[2:] if joint[:2] in ("R_", "L_") else joint


def main():
    urdf = os.path.join(HERE, "hrp4like.urdf")
    links, joints = build()
    uk.write_urdf(urdf, "hrp4like", links, joints, MATERIALS,
                  "Generated by robots/hrp4like/generate.py; do not edit by hand. An HRP-4-class "
                  "humanoid written from published figures; all segment figures are estimates.")
    order = command_order()
    gains = {j: GAINS[kind_of(j)] for j in order}
    uk.write_module_yaml(
        os.path.join(HERE, "module.yaml"),
        "Robot module of hrp4like. Generated by generate.py; gains and armature are estimates\n"
        "(see README.md). Schema: robots/README.md.",
        "hrp4like", "hrp4like.urdf", 0.7,
        {"left": ("l_sole", SOLE_L, SOLE_W), "right": ("r_sole", SOLE_L, SOLE_W)},
        {"left": "l_hand_palm", "right": "r_hand_palm"}, "torso",
        ("head_camera", 640, 480, 60), HALF_SITTING_DEG, gains, CONTROLLER)
    report(urdf, order, gains)


def report(urdf, order, gains):
    m = uk.Model(urdf)
    m.validate()
    assert sorted(m.actuated) == sorted(order) and len(order) == 34, "joint set mismatch"
    for j in HALF_SITTING_DEG:
        assert j in m.actuated, j
    s = HEIGHT / DE_LEVA_STATURE
    print("de Leva 1996 (male) scaled to 1.51 m / 39 kg -> ours:")
    ours = {"head": M["NECK_P_LINK"] + M["NECK_Y_LINK"],
            "trunk": M["base_link"] + M["CHEST_P_LINK"] + M["torso"],
            "upper_arm": M["SHOULDER_P_LINK"] + M["SHOULDER_R_LINK"] + M["SHOULDER_Y_LINK"],
            "forearm": M["ELBOW_P_LINK"] + M["WRIST_Y_LINK"],
            "hand": M["WRIST_P_LINK"] + M["WRIST_R_LINK"] + M["HAND_J0_LINK"] + M["HAND_J1_LINK"],
            "thigh": M["HIP_Y_LINK"] + M["HIP_R_LINK"] + M["HIP_P_LINK"],
            "shank": M["KNEE_P_LINK"] + M["ANKLE_P_LINK"], "foot": M["ANKLE_R_LINK"]}
    ours_len = {"head": HEAD_C + HEAD_R + NECK_P_Z, "trunk": NECK_Y_Z + CHEST_Y_Z + CHEST_P_Z,
                "upper_arm": UPPER_ARM, "forearm": FOREARM, "hand": 0.145, "thigh": THIGH,
                "shank": SHANK, "foot": SOLE_L}
    for seg, (pct, mm) in DE_LEVA_MALE.items():
        print(f"  {seg:10s} mass {pct * MASS / 100:5.2f} kg -> {ours[seg]:5.2f} kg   "
              f"length {mm / 1000 * s:.3f} m -> {ours_len[seg]:.3f} m")
    q0 = {}
    X0 = m.fk(q0)
    lo, hi = m.geom_z_extent(q0)
    sole_z = X0["r_sole"][1][2]
    assert abs(X0["l_sole"][1][2] - sole_z) < 1e-12
    print(f"total mass            {m.total_mass():.3f} kg")
    print(f"standing height q=0   {hi - sole_z:.4f} m (sole to top of head); lowest geometry "
          f"{lo - sole_z:+.4f} m")
    print(f"stretched leg         {-sole_z:.4f} m (hip joint to sole)")
    qh = {j: D(v) for j, v in HALF_SITTING_DEG.items()}
    Xh = m.fk(qh)
    soles = [Xh["r_sole"][1], Xh["l_sole"][1]]
    mid = uk.scale(0.5, uk.add(*soles))
    c = m.com(qh)
    print(f"half-sitting pelvis   {-mid[2]:.4f} m above the soles")
    print(f"half-sitting CoM      x {c[0] - mid[0]:+.4f} y {c[1] - mid[1]:+.4f} m from the "
          f"middle of the soles, height {c[2] - mid[2]:.4f} m")
    R_cam = X0["head_camera"][0]
    z_cam = [R_cam[i][2] for i in range(3)]
    x_cam = [R_cam[i][0] for i in range(3)]
    a = D(CAM_PITCH_DEG)
    assert max(abs(z_cam[i] - [math.cos(a), 0, -math.sin(a)][i]) for i in range(3)) < 1e-8
    assert max(abs(x_cam[i] - [0, -1, 0][i]) for i in range(3)) < 1e-8
    mid0 = uk.scale(0.5, uk.add(X0["r_sole"][1], X0["l_sole"][1]))
    p_cam = uk.sub(X0["head_camera"][1], mid0)
    print(f"head_camera at q=0    x {p_cam[0]:+.4f}, {p_cam[2]:.4f} m above the soles, optical axis "
          f"({z_cam[0]:.3f}, {abs(z_cam[1]):.3f}, {z_cam[2]:.3f}) = {CAM_PITCH_DEG:g} deg down, "
          f"x right, y down")
    for side in ("r", "l"):
        pp = uk.sub(X0[f"{side}_hand_palm"][1], mid0)
        print(f"{side}_hand_palm at q=0   ({pp[0]:+.4f}, {pp[1]:+.4f}, {pp[2]:.4f}) m from "
              f"the middle of the soles")
    for name, q in (("q=0", q0), ("half-sitting", qh)):
        hits = m.collision_overlaps(q)
        print(f"collision AABB overlaps at {name}: {hits if hits else 'none'}")
    h = 0.001
    rows = uk.pd_stability_rows(gains, h)
    worst = min(rows, key=lambda r: r[5])
    print(f"explicit PD at h = {h * 1000:g} ms: armature > h kd/2 + h^2 kp/4 for "
          f"{sum(r[5] > 1 for r in rows)}/{len(rows)} joints; smallest margin {worst[5]:.2f}x "
          f"({worst[0]}: {worst[3]} > {worst[4]:.5f})")
    for kind in dict.fromkeys(kind_of(j) for j in order):
        kp, kd, arm = GAINS[kind]
        need = h * kd / 2 + h * h * kp / 4
        print(f"  {kind:10s} kp {kp:5d} kd {kd:3d} armature {arm:.3f} need {need:.5f} "
              f"margin {arm / need:5.2f}x")


if __name__ == "__main__":
    main()
