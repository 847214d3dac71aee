// What the replay draws over the robot: the floor, the planned and the actual footsteps, the
// CoM and ZMP paths up to the current time, the support polygon and the ZMP now.
import * as THREE from 'three';

export const FOOT_COLOURS = { left: 0x1f77b4, right: 0xd62728 };
const COM_COLOUR = 0xff7f0e;
const ZMP_COLOUR = 0x2ca02c;
const SUPPORT_COLOUR = 0x555555;
// What each drawing means, for the page's legend.
export const LEGEND = [
  { label: 'planned footstep, left / right (dashed)', colours: [FOOT_COLOURS.left, FOOT_COLOURS.right], style: 'dashed' },
  { label: 'actual footstep (the simulated sole)', colours: [FOOT_COLOURS.left, FOOT_COLOURS.right], style: 'filled' },
  { label: 'CoM path and its floor projection', colours: [COM_COLOUR], style: 'line' },
  { label: 'ZMP path (from the contact forces) and now', colours: [ZMP_COLOUR], style: 'line' },
  { label: 'support polygon now (loaded soles)', colours: [SUPPORT_COLOUR], style: 'line' },
];
const LIFT = 0.001; // m, floor drawings above the floor plane
// N: a sole carrying more than this is in the support polygon (the run's own ZMP threshold).
const SUPPORT_FORCE = 1;

function floor(extent) {
  const group = new THREE.Group();
  const plane = new THREE.Mesh(
    new THREE.PlaneGeometry(2 * extent, 2 * extent),
    new THREE.MeshStandardMaterial({ color: 0xd9dde2, roughness: 1 }),
  );
  plane.receiveShadow = true;
  group.add(plane);
  const grid = new THREE.GridHelper(2 * extent, 2 * extent * 4, 0x9aa3ad, 0xbcc3cb);
  grid.rotateX(Math.PI / 2);
  grid.position.z = LIFT / 2;
  group.add(grid);
  return group;
}

function rectangle([x, y, yaw], [halfLength, halfWidth]) {
  const c = Math.cos(yaw);
  const s = Math.sin(yaw);
  return [
    [halfLength, halfWidth],
    [-halfLength, halfWidth],
    [-halfLength, -halfWidth],
    [halfLength, -halfWidth],
  ].map(([u, v]) => new THREE.Vector3(x + c * u - s * v, y + s * u + c * v, 2 * LIFT));
}

function outline(points, colour, dashed) {
  const geometry = new THREE.BufferGeometry().setFromPoints(points);
  const material = dashed
    ? new THREE.LineDashedMaterial({ color: colour, dashSize: 0.02, gapSize: 0.012 })
    : new THREE.LineBasicMaterial({ color: colour });
  const line = new THREE.LineLoop(geometry, material);
  if (dashed) {
    line.computeLineDistances();
  }
  return line;
}

function filled(points, colour, opacity) {
  const shape = new THREE.Shape(points.map((p) => new THREE.Vector2(p.x, p.y)));
  const mesh = new THREE.Mesh(
    new THREE.ShapeGeometry(shape),
    new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity, depthWrite: false }),
  );
  mesh.position.z = LIFT;
  return mesh;
}

// A path through (x[i], y[i], z[i]) drawn up to a tick.
function path(x, y, z, colour) {
  const positions = new Float32Array(3 * x.length);
  for (let i = 0; i < x.length; ++i) {
    positions.set([x[i] ?? 0, y[i] ?? 0, typeof z === 'number' ? z : z[i] ?? 0], 3 * i);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour }));
}

// The convex hull (counter-clockwise) of points in x-y: Andrew's monotone chain.
export function convexHull(points) {
  const sorted = [...points].sort((a, b) => a.x - b.x || a.y - b.y);
  const cross = (o, a, b) => (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  const half = (sequence) => {
    const chain = [];
    for (const p of sequence) {
      while (chain.length >= 2 && cross(chain[chain.length - 2], chain[chain.length - 1], p) <= 0) {
        chain.pop();
      }
      chain.push(p);
    }
    chain.pop();
    return chain;
  };
  return [...half(sorted), ...half([...sorted].reverse())];
}

export class Overlays {
  constructor(data, sites) {
    this.traces = data.traces;
    this.sites = sites;
    this.root = new THREE.Group();
    this.layers = {};
    this.root.add(floor(Math.max(5, Math.ceil(this.extent(data)))));
    this.addFootsteps(data.footsteps);
    this.addPaths();
    // The hull of two soles' corners has at most 8 vertices.
    this.support = outline(Array.from({ length: 8 }, () => new THREE.Vector3()), SUPPORT_COLOUR, false);
    this.support.frustumCulled = false;
    this.layer('support', this.support);
  }

  // How far from the origin the run went, m.
  extent(data) {
    const x = this.traces.com_x ?? [0];
    const y = this.traces.com_y ?? [0];
    let far = 0;
    for (let i = 0; i < x.length; ++i) {
      far = Math.max(far, Math.abs(x[i] ?? 0), Math.abs(y[i] ?? 0));
    }
    for (const target of [this.traces.target_true_x, this.traces.target_true_y]) {
      far = Math.max(far, ...(target ?? [0]).map((v) => Math.abs(v ?? 0)));
    }
    return far + 2;
  }

  layer(name, object) {
    this.layers[name] = object;
    this.root.add(object);
  }

  soleHalfSize(side) {
    const site = this.sites.get(`${side}_sole`);
    const size = site ? site.userData.size : [0.112, 0.065];
    return [size[0], size[1]];
  }

  addFootsteps(footsteps) {
    const planned = new THREE.Group();
    const actual = new THREE.Group();
    this.footsteps = footsteps.map((step) => {
      const size = this.soleHalfSize(step.side);
      const colour = FOOT_COLOURS[step.side];
      const plan = outline(rectangle(step.planned, size), colour, true);
      plan.material.transparent = true;
      const real = filled(rectangle(step.actual, size), colour, 0.25);
      planned.add(plan);
      actual.add(real);
      return { step, plan, real };
    });
    this.layer('planned footsteps', planned);
    this.layer('actual footsteps', actual);
  }

  addPaths() {
    const t = this.traces;
    this.paths = [];
    if (t.com_x) {
      const group = new THREE.Group();
      group.add(path(t.com_x, t.com_y, t.com_z, COM_COLOUR));
      group.add(path(t.com_x, t.com_y, 3 * LIFT, COM_COLOUR));
      this.paths.push(...group.children);
      this.layer('CoM', group);
    }
    if (t.zmp_x) {
      const group = new THREE.Group();
      group.add(path(t.zmp_x, t.zmp_y, 3 * LIFT, ZMP_COLOUR));
      this.zmpNow = new THREE.Mesh(
        new THREE.SphereGeometry(0.012, 16, 8),
        new THREE.MeshBasicMaterial({ color: ZMP_COLOUR }),
      );
      group.add(this.zmpNow);
      this.paths.push(group.children[0]);
      this.layer('ZMP', group);
    }
  }

  // The drawing at tick `row`, time `now` (s): footsteps not started yet are faint.
  update(row, now) {
    for (const { step, plan, real } of this.footsteps) {
      real.visible = step.start <= now;
      plan.material.opacity = step.start <= now ? 1 : 0.45;
    }
    for (const line of this.paths) {
      line.geometry.setDrawRange(0, row + 1);
    }
    const t = this.traces;
    if (this.zmpNow) {
      const loaded = (t.left_fz?.[row] ?? 0) + (t.right_fz?.[row] ?? 0) > SUPPORT_FORCE;
      this.zmpNow.visible = loaded;
      this.zmpNow.position.set(t.zmp_x[row] ?? 0, t.zmp_y[row] ?? 0, 3 * LIFT);
    }
    this.updateSupport(row);
  }

  // The convex hull of the loaded soles' rectangles as the simulated robot holds them.
  updateSupport(row) {
    const corners = [];
    for (const side of ['left', 'right']) {
      const site = this.sites.get(`${side}_sole`);
      if (!site || !((this.traces[`${side}_fz`]?.[row] ?? 0) > SUPPORT_FORCE)) {
        continue;
      }
      const [hx, hy] = site.userData.size;
      for (const [u, v] of [[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]]) {
        const corner = site.localToWorld(new THREE.Vector3(u, v, 0));
        corner.z = 2 * LIFT;
        corners.push(corner);
      }
    }
    const hull = corners.length >= 3 ? convexHull(corners) : [];
    const positions = this.support.geometry.attributes.position;
    hull.forEach((p, i) => positions.setXYZ(i, p.x, p.y, p.z));
    positions.needsUpdate = true;
    this.support.geometry.setDrawRange(0, hull.length);
  }
}
