// The bodies' world poses from a MuJoCo configuration, as MuJoCo's mj_kinematics computes them
// (MuJoCo's conventions: quaternions w x y z, hinge and slide joints measured from qpos0, a
// hinge turning about its anchor).
import * as THREE from 'three';

export function mujocoQuaternion([w, x, y, z]) {
  return new THREE.Quaternion(x, y, z, w);
}

// Per body, its joints in order.
function jointsByBody(scene) {
  const out = scene.bodies.map(() => []);
  for (const joint of scene.joints) {
    out[joint.body].push({
      ...joint,
      axisVector: new THREE.Vector3(...joint.axis),
      posVector: new THREE.Vector3(...joint.pos),
    });
  }
  return out;
}

export class Kinematics {
  constructor(scene) {
    this.bodies = scene.bodies.map((body) => ({
      parent: body.parent,
      mocap: body.mocap,
      pos: new THREE.Vector3(...body.pos),
      quat: mujocoQuaternion(body.quat),
    }));
    this.joints = jointsByBody(scene);
    this.positions = this.bodies.map(() => new THREE.Vector3());
    this.orientations = this.bodies.map(() => new THREE.Quaternion());
  }

  // Poses of every body for qpos (an array) starting at `offset`; a mocap body stands at its
  // scene pose moved by mocapOffset (world, m) when given.
  update(qpos, offset, mocapOffset) {
    const anchor = new THREE.Vector3();
    const turn = new THREE.Quaternion();
    this.bodies.forEach((body, b) => {
      const pos = this.positions[b];
      const quat = this.orientations[b];
      if (body.parent < 0) {
        pos.copy(body.pos);
        quat.copy(body.quat);
      } else {
        pos.copy(body.pos).applyQuaternion(this.orientations[body.parent]).add(this.positions[body.parent]);
        quat.copy(this.orientations[body.parent]).multiply(body.quat);
      }
      if (body.mocap && mocapOffset) {
        pos.add(mocapOffset);
      }
      for (const joint of this.joints[b]) {
        const q = offset + joint.qpos;
        if (joint.type === 'free') {
          pos.set(qpos[q], qpos[q + 1], qpos[q + 2]);
          quat.set(qpos[q + 4], qpos[q + 5], qpos[q + 6], qpos[q + 3]).normalize();
        } else if (joint.type === 'slide') {
          const axis = joint.axisVector.clone().applyQuaternion(quat);
          pos.addScaledVector(axis, qpos[q] - joint.qpos0);
        } else {
          anchor.copy(joint.posVector).applyQuaternion(quat).add(pos);
          if (joint.type === 'ball') {
            turn.set(qpos[q + 1], qpos[q + 2], qpos[q + 3], qpos[q]).normalize();
          } else {
            turn.setFromAxisAngle(joint.axisVector, qpos[q] - joint.qpos0);
          }
          quat.multiply(turn);
          pos.copy(anchor).sub(joint.posVector.clone().applyQuaternion(quat));
        }
      }
      quat.normalize();
    });
  }
}
