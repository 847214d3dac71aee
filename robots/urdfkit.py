"""Small kit for writing and checking the robot descriptions under robots/ (Python 3 standard
library only, run with /usr/bin/python3).

A link is described by its mass and a list of solid primitives (box, cylinder, sphere) in the
link frame. The same primitives are the link's visuals; those flagged `collision` are also its
collision geometry. The link's mass is spread over its solid primitives in proportion to their
volume, so the inertia written to the URDF is that of a union of uniform-density solids: it is
positive definite and satisfies the triangle inequality by construction (and `check_inertia`
verifies it again on the numbers actually written).

After writing, `load_urdf` parses the written file back (independently of the generator's data)
and `Model` evaluates forward kinematics, mass, centre of mass and geometry extents from it, so
the figures printed are those of the file, not of the generator's intentions.
"""

import math
import xml.etree.ElementTree as ET

# ----------------------------------------------------------------------------- small 3D maths


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mat_vec(a, v):
    return [sum(a[i][k] * v[k] for k in range(3)) for i in range(3)]


def transpose(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def add(u, v):
    return [u[i] + v[i] for i in range(3)]


def sub(u, v):
    return [u[i] - v[i] for i in range(3)]


def scale(s, v):
    return [s * x for x in v]


def dot(u, v):
    return sum(u[i] * v[i] for i in range(3))


def cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def norm(v):
    return math.sqrt(dot(v, v))


def identity():
    return [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]


def rot_axis_angle(axis, angle):
    """Rodrigues: rotation by `angle` (rad) about the unit vector `axis`."""
    n = norm(axis)
    x, y, z = (a / n for a in axis)
    c, s = math.cos(angle), math.sin(angle)
    C = 1.0 - c
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def rpy_to_mat(rpy):
    """URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes roll, pitch, yaw."""
    r, p, y = rpy
    return mat_mul(rot_axis_angle([0, 0, 1], y),
                   mat_mul(rot_axis_angle([0, 1, 0], p), rot_axis_angle([1, 0, 0], r)))


def mat_to_rpy(R):
    """Inverse of rpy_to_mat (pitch in [-pi/2, pi/2])."""
    p = math.asin(max(-1.0, min(1.0, -R[2][0])))
    if abs(math.cos(p)) > 1e-9:
        r = math.atan2(R[2][1], R[2][2])
        y = math.atan2(R[1][0], R[0][0])
    else:  # gimbal lock: put everything in yaw
        r = 0.0
        y = math.atan2(-R[0][1], R[1][1])
    return [r, p, y]


def sym_eigenvalues(I):
    """Eigenvalues of a symmetric 3x3 matrix (closed form, trigonometric method), ascending."""
    a, b, c = I[0][0], I[1][1], I[2][2]
    d, e, f = I[0][1], I[1][2], I[0][2]
    p1 = d * d + e * e + f * f
    q = (a + b + c) / 3.0
    if p1 < 1e-30 * max(1.0, q * q):
        return sorted([a, b, c])
    p2 = (a - q) ** 2 + (b - q) ** 2 + (c - q) ** 2 + 2.0 * p1
    p = math.sqrt(p2 / 6.0)
    B = [[(I[i][j] - (q if i == j else 0.0)) / p for j in range(3)] for i in range(3)]
    detB = (B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1])
            - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0])
            + B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]))
    r = max(-1.0, min(1.0, detB / 2.0))
    phi = math.acos(r) / 3.0
    e1 = q + 2.0 * p * math.cos(phi)
    e3 = q + 2.0 * p * math.cos(phi + 2.0 * math.pi / 3.0)
    e2 = 3.0 * q - e1 - e3
    return sorted([e1, e2, e3])


def check_inertia(I, what):
    """Raise if I (about the CoM) is not a physically valid rigid-body inertia."""
    ev = sym_eigenvalues(I)
    if ev[0] <= 0.0:
        raise ValueError(f"{what}: inertia not positive definite, principal moments {ev}")
    a, b, c = ev
    tol = 1e-12 * (a + b + c)
    if a + b < c - tol:
        raise ValueError(f"{what}: principal moments {ev} violate the triangle inequality")
    return ev


# ----------------------------------------------------------------------------- primitives


class Shape:
    """A solid primitive in its link's frame.

    kind: 'box' (size = [sx, sy, sz]), 'cylinder' (size = [radius, length], axis along the
    shape frame's z), 'sphere' (size = [radius]). xyz/rpy place the shape frame in the link.
    """

    def __init__(self, kind, size, xyz=(0, 0, 0), rpy=(0, 0, 0), material="grey",
                 collision=False, solid=True):
        self.kind, self.size = kind, list(size)
        self.xyz, self.rpy = list(xyz), list(rpy)
        self.material, self.collision, self.solid = material, collision, solid

    def volume(self):
        if self.kind == "box":
            return self.size[0] * self.size[1] * self.size[2]
        if self.kind == "cylinder":
            return math.pi * self.size[0] ** 2 * self.size[1]
        if self.kind == "sphere":
            return 4.0 / 3.0 * math.pi * self.size[0] ** 3
        raise ValueError(self.kind)

    def inertia_own(self, m):
        """Inertia about the shape's centre in the shape frame (diagonal)."""
        if self.kind == "box":
            x, y, z = self.size
            return [m * (y * y + z * z) / 12.0, m * (x * x + z * z) / 12.0,
                    m * (x * x + y * y) / 12.0]
        if self.kind == "cylinder":
            r, h = self.size
            t = m * (3.0 * r * r + h * h) / 12.0
            return [t, t, m * r * r / 2.0]
        r = self.size[0]
        return [0.4 * m * r * r] * 3


def cyl_x(r, length, xyz, **kw):
    return Shape("cylinder", [r, length], xyz, [0, math.pi / 2, 0], **kw)


def cyl_y(r, length, xyz, **kw):
    return Shape("cylinder", [r, length], xyz, [math.pi / 2, 0, 0], **kw)


def cyl_z(r, length, xyz, **kw):
    return Shape("cylinder", [r, length], xyz, [0, 0, 0], **kw)


def composite_inertial(mass, shapes, what):
    """Spread `mass` over the solid shapes by volume; return (com, inertia about com)."""
    solids = [s for s in shapes if s.solid]
    vol = sum(s.volume() for s in solids)
    com = [0.0, 0.0, 0.0]
    for s in solids:
        com = add(com, scale(mass * s.volume() / vol, s.xyz))
    com = scale(1.0 / mass, com)
    I = [[0.0] * 3 for _ in range(3)]
    for s in solids:
        m = mass * s.volume() / vol
        R = rpy_to_mat(s.rpy)
        d = s.inertia_own(m)
        Ic = mat_mul(mat_mul(R, [[d[0], 0, 0], [0, d[1], 0], [0, 0, d[2]]]), transpose(R))
        r = sub(s.xyz, com)
        rr = dot(r, r)
        for i in range(3):
            for j in range(3):
                I[i][j] += Ic[i][j] + m * ((rr if i == j else 0.0) - r[i] * r[j])
    check_inertia(I, what)
    return com, I


# ----------------------------------------------------------------------------- URDF writing


def f(x):
    """Number formatting for the URDF: 10 significant digits, no '-0'."""
    s = "%.10g" % x
    return "0" if s in ("-0", "0") else s


def v3(v):
    return " ".join(f(x) for x in v)


class Link:
    def __init__(self, name, mass=None, shapes=()):
        self.name, self.mass, self.shapes = name, mass, list(shapes)


class Joint:
    def __init__(self, name, jtype, parent, child, xyz=(0, 0, 0), rpy=(0, 0, 0), axis=None,
                 lower=None, upper=None, velocity=None, effort=None):
        self.name, self.type, self.parent, self.child = name, jtype, parent, child
        self.xyz, self.rpy, self.axis = list(xyz), list(rpy), axis
        self.lower, self.upper, self.velocity, self.effort = lower, upper, velocity, effort


def geometry_xml(s):
    if s.kind == "box":
        return f'<box size="{v3(s.size)}"/>'
    if s.kind == "cylinder":
        return f'<cylinder radius="{f(s.size[0])}" length="{f(s.size[1])}"/>'
    return f'<sphere radius="{f(s.size[0])}"/>'


def write_urdf(path, robot_name, links, joints, materials, header_comment):
    out = ['<?xml version="1.0"?>', f"<!-- {header_comment} -->", f'<robot name="{robot_name}">']
    for name, rgba in materials.items():
        out.append(f'  <material name="{name}"><color rgba="{" ".join(f(c) for c in rgba)}"/>'
                   "</material>")
    for link in links:
        if link.mass is None:
            out.append(f'  <link name="{link.name}"/>')
            continue
        com, I = composite_inertial(link.mass, link.shapes, link.name)
        out.append(f'  <link name="{link.name}">')
        out.append("    <inertial>")
        out.append(f'      <origin xyz="{v3(com)}" rpy="0 0 0"/>')
        out.append(f'      <mass value="{f(link.mass)}"/>')
        out.append(f'      <inertia ixx="{f(I[0][0])}" ixy="{f(I[0][1])}" ixz="{f(I[0][2])}" '
                   f'iyy="{f(I[1][1])}" iyz="{f(I[1][2])}" izz="{f(I[2][2])}"/>')
        out.append("    </inertial>")
        for s in link.shapes:
            out.append("    <visual>")
            out.append(f'      <origin xyz="{v3(s.xyz)}" rpy="{v3(s.rpy)}"/>')
            out.append(f"      <geometry>{geometry_xml(s)}</geometry>")
            out.append(f'      <material name="{s.material}"/>')
            out.append("    </visual>")
        for s in link.shapes:
            if s.collision:
                out.append("    <collision>")
                out.append(f'      <origin xyz="{v3(s.xyz)}" rpy="{v3(s.rpy)}"/>')
                out.append(f"      <geometry>{geometry_xml(s)}</geometry>")
                out.append("    </collision>")
        out.append("  </link>")
    for j in joints:
        out.append(f'  <joint name="{j.name}" type="{j.type}">')
        out.append(f'    <parent link="{j.parent}"/>')
        out.append(f'    <child link="{j.child}"/>')
        out.append(f'    <origin xyz="{v3(j.xyz)}" rpy="{v3(j.rpy)}"/>')
        if j.type != "fixed":
            out.append(f'    <axis xyz="{v3(j.axis)}"/>')
            out.append(f'    <limit lower="{f(j.lower)}" upper="{f(j.upper)}" '
                       f'effort="{f(j.effort)}" velocity="{f(j.velocity)}"/>')
        out.append("  </joint>")
    out.append("</robot>")
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")


# ----------------------------------------------------------------------------- URDF reading


def _floats(text, n, default):
    if text is None:
        return list(default)
    vals = [float(x) for x in text.split()]
    if len(vals) != n:
        raise ValueError(f"expected {n} numbers, got {text!r}")
    return vals


class Model:
    """The written URDF, parsed back: a tree of links and joints with FK and mass properties."""

    def __init__(self, path):
        root = ET.parse(path).getroot()
        self.links, self.joints = {}, []
        for le in root.findall("link"):
            name = le.get("name")
            inert = le.find("inertial")
            data = {"mass": None, "com": [0, 0, 0], "I": None, "geoms": []}
            if inert is not None:
                o = inert.find("origin")
                if o is not None and any(abs(a) > 0 for a in _floats(o.get("rpy"), 3, [0] * 3)):
                    raise ValueError(f"{name}: inertial rpy not supported by this checker")
                data["com"] = _floats(o.get("xyz") if o is not None else None, 3, [0, 0, 0])
                data["mass"] = float(inert.find("mass").get("value"))
                ie = inert.find("inertia")
                g = {k: float(ie.get(k)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
                data["I"] = [[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]],
                             [g["ixz"], g["iyz"], g["izz"]]]
            for tag in ("visual", "collision"):
                for ve in le.findall(tag):
                    o = ve.find("origin")
                    xyz = _floats(o.get("xyz") if o is not None else None, 3, [0, 0, 0])
                    rpy = _floats(o.get("rpy") if o is not None else None, 3, [0, 0, 0])
                    ge = list(ve.find("geometry"))[0]
                    if ge.tag == "box":
                        size = _floats(ge.get("size"), 3, None)
                    elif ge.tag == "cylinder":
                        size = [float(ge.get("radius")), float(ge.get("length"))]
                    elif ge.tag == "sphere":
                        size = [float(ge.get("radius"))]
                    else:
                        raise ValueError(f"{name}: non-primitive geometry {ge.tag}")
                    data["geoms"].append((tag, ge.tag, size, xyz, rpy))
            self.links[name] = data
        children = set()
        for je in root.findall("joint"):
            o = je.find("origin")
            ax = je.find("axis")
            lim = je.find("limit")
            j = {"name": je.get("name"), "type": je.get("type"),
                 "parent": je.find("parent").get("link"), "child": je.find("child").get("link"),
                 "xyz": _floats(o.get("xyz") if o is not None else None, 3, [0, 0, 0]),
                 "rpy": _floats(o.get("rpy") if o is not None else None, 3, [0, 0, 0]),
                 "axis": _floats(ax.get("xyz") if ax is not None else None, 3, [1, 0, 0]),
                 "limit": None}
            if lim is not None:
                j["limit"] = {k: float(lim.get(k)) for k in ("lower", "upper", "effort",
                                                            "velocity")}
            children.add(j["child"])
            self.joints.append(j)
        roots = [n for n in self.links if n not in children]
        if len(roots) != 1:
            raise ValueError(f"expected one root link, got {roots}")
        self.root = roots[0]
        self.by_parent = {}
        for j in self.joints:
            self.by_parent.setdefault(j["parent"], []).append(j)
        self.actuated = [j["name"] for j in self.joints if j["type"] != "fixed"]

    def fk(self, q):
        """World placement (R, p) of every link, root at identity; q: dict joint -> rad."""
        X = {self.root: (identity(), [0.0, 0.0, 0.0])}
        stack = [self.root]
        while stack:
            parent = stack.pop()
            Rp, pp = X[parent]
            for j in self.by_parent.get(parent, []):
                R = mat_mul(Rp, rpy_to_mat(j["rpy"]))
                p = add(pp, mat_vec(Rp, j["xyz"]))
                if j["type"] == "revolute":
                    R = mat_mul(R, rot_axis_angle(j["axis"], q.get(j["name"], 0.0)))
                elif j["type"] != "fixed":
                    raise ValueError(f"joint type {j['type']} not handled by this checker")
                X[j["child"]] = (R, p)
                stack.append(j["child"])
        return X

    def total_mass(self):
        return sum(d["mass"] for d in self.links.values() if d["mass"] is not None)

    def com(self, q):
        X = self.fk(q)
        m, c = 0.0, [0.0, 0.0, 0.0]
        for name, d in self.links.items():
            if d["mass"] is None:
                continue
            R, p = X[name]
            c = add(c, scale(d["mass"], add(p, mat_vec(R, d["com"]))))
            m += d["mass"]
        return scale(1.0 / m, c)

    def geom_z_extent(self, q, tags=("visual", "collision")):
        """(min z, max z) over all geometry in the world, root at identity."""
        X = self.fk(q)
        lo, hi = float("inf"), -float("inf")
        for name, d in self.links.items():
            R, p = X[name]
            for tag, kind, size, xyz, rpy in d["geoms"]:
                if tag not in tags:
                    continue
                Rg = mat_mul(R, rpy_to_mat(rpy))
                c = add(p, mat_vec(R, xyz))
                if kind == "box":
                    ext = sum(abs(Rg[2][i]) * size[i] / 2.0 for i in range(3))
                elif kind == "cylinder":
                    az = abs(Rg[2][2])
                    ext = az * size[1] / 2.0 + size[0] * math.sqrt(max(0.0, 1.0 - az * az))
                else:
                    ext = size[0]
                lo, hi = min(lo, c[2] - ext), max(hi, c[2] + ext)
        return lo, hi

    def collision_aabbs(self, q):
        X = self.fk(q)
        boxes = []
        for name, d in self.links.items():
            R, p = X[name]
            for tag, kind, size, xyz, rpy in d["geoms"]:
                if tag != "collision":
                    continue
                Rg = mat_mul(R, rpy_to_mat(rpy))
                c = add(p, mat_vec(R, xyz))
                ext = []
                for k in range(3):
                    if kind == "box":
                        ext.append(sum(abs(Rg[k][i]) * size[i] / 2.0 for i in range(3)))
                    elif kind == "cylinder":
                        a = abs(Rg[k][2])
                        ext.append(a * size[1] / 2.0 + size[0] * math.sqrt(max(0.0, 1 - a * a)))
                    else:
                        ext.append(size[0])
                boxes.append((name, [c[k] - ext[k] for k in range(3)],
                              [c[k] + ext[k] for k in range(3)]))
        return boxes

    def body_of(self, link):
        """The moving body a link belongs to (fixed joints welded up to the nearest moving one)."""
        parent_joint = {j["child"]: j for j in self.joints}
        while link in parent_joint and parent_joint[link]["type"] == "fixed":
            link = parent_joint[link]["parent"]
        return link

    def collision_overlaps(self, q):
        """Pairs of collision geoms whose world AABBs overlap, excluding same-body and
        parent-child body pairs (the pairs MuJoCo excludes by default). AABBs are conservative
        for rotated shapes, so an overlap listed here is a candidate, not a proof."""
        parent_body = {}
        for j in self.joints:
            if j["type"] != "fixed":
                parent_body[j["child"]] = self.body_of(j["parent"])
        boxes = self.collision_aabbs(q)
        hits = []
        for i in range(len(boxes)):
            for k in range(i + 1, len(boxes)):
                a, b = self.body_of(boxes[i][0]), self.body_of(boxes[k][0])
                if a == b or parent_body.get(a) == b or parent_body.get(b) == a:
                    continue
                if all(boxes[i][1][d] < boxes[k][2][d] and boxes[k][1][d] < boxes[i][2][d]
                       for d in range(3)):
                    hits.append((boxes[i][0], boxes[k][0]))
        return hits

    def validate(self):
        """Every link on a moving joint's child side carries a valid inertial; frames don't."""
        for j in self.joints:
            d = self.links[j["child"]]
            if j["type"] == "revolute":
                if d["mass"] is None or d["mass"] <= 0:
                    raise ValueError(f"{j['child']}: moving link without positive mass")
                lim = j["limit"]
                if lim is None or not (lim["lower"] <= 0.0 <= lim["upper"]) or \
                        lim["effort"] <= 0 or lim["velocity"] <= 0:
                    raise ValueError(f"{j['name']}: bad limits {lim}")
                if abs(norm(j["axis"]) - 1.0) > 1e-6:
                    raise ValueError(f"{j['name']}: axis not unit")
        for name, d in self.links.items():
            if d["mass"] is not None:
                if d["mass"] <= 0:
                    raise ValueError(f"{name}: mass {d['mass']}")
                check_inertia(d["I"], name)
        return True


def pd_stability_rows(joints_gains, h):
    """Explicit-PD criterion (semi-implicit Euler): armature > h kd / 2 + h^2 kp / 4."""
    rows = []
    for name, (kp, kd, arm) in joints_gains.items():
        need = h * kd / 2.0 + h * h * kp / 4.0
        rows.append((name, kp, kd, arm, need, arm / need))
    return rows


def write_module_yaml(path, header, name, urdf, friction, feet, hands, torso, camera,
                      half_sitting_deg, gains, controller=()):
    """Writes the robot module in the schema of robots/README.md. feet: {'left': (frame, L, W)},
    hands: {'left': frame}, camera: (frame, w, h, hfov_deg), gains: ordered {joint: (kp, kd,
    armature)}, controller: lines of the optional `controller` key (comments included)."""
    out = [f"# {line}" if line else "#" for line in header.splitlines()]
    out += [f"name: {name}", f"urdf: {urdf}              # path relative to this file",
            f"friction: {f(friction)}                    # Coulomb friction, foot contacts",
            "feet:                            # sole rectangle centred on the frame, metres"]
    for side in ("left", "right"):
        fr, L, W = feet[side]
        out.append(f"  {side}:{' ' if side == 'left' else ''} {{frame: {fr}, length: {f(L)}, "
                   f"width: {f(W)}}}")
    out.append("hands:")
    for side in ("left", "right"):
        out.append(f"  {side}:{' ' if side == 'left' else ''} {{frame: {hands[side]}}}")
    out.append(f"torso: {{frame: {torso}}}")
    cf, w, hgt, fov = camera
    out.append(f"camera: {{frame: {cf}, width: {w}, height: {hgt}, hfov_deg: {f(fov)}}}")
    out.append("half_sitting_deg:                # joints not listed are at 0")
    for j, v in half_sitting_deg.items():
        out.append(f"  {j}: {f(v)}")
    out.append("joints:                          # every actuated joint, in command-vector order;"
               " kp Nm/rad, kd Nm s/rad, armature kg m^2")
    for j, (kp, kd, arm) in gains.items():
        out.append(f"  {j}: {{kp: {f(kp)}, kd: {f(kd)}, armature: {f(arm)}}}")
    out += list(controller)
    with open(path, "w") as fh:
        fh.write("\n".join(out) + "\n")
