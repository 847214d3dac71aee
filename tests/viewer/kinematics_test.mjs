// The replay viewer's kinematics (viewer/src/kinematics.js) against MuJoCo's mj_kinematics on a
// scene with turned bodies, off-centre hinges, slide, ball, free and mocap bodies
// (kinematics_reference.cpp). Usage: node kinematics_test.mjs KINEMATICS_REFERENCE SOURCE_DIR
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [reference, source] = process.argv.slice(2);
const { Kinematics } = await import(pathToFileURL(join(source, 'viewer', 'src', 'kinematics.js')));
const { scene, samples } = JSON.parse(execFileSync(reference, { encoding: 'utf8' }));

test('every body where MuJoCo puts it, for random configurations', () => {
  assert.deepEqual(scene.joints.map((joint) => joint.type), ['free', 'hinge', 'slide', 'hinge', 'ball']);
  const kinematics = new Kinematics(scene);
  for (const { qpos, positions, orientations } of samples) {
    kinematics.update(qpos, 0, null);
    positions.forEach((expected, b) => {
      const error = Math.hypot(...kinematics.positions[b].toArray().map((x, i) => x - expected[i]));
      assert.ok(error < 1e-9, `${scene.bodies[b].name}: ${error} m`);
      const [w, x, y, z] = orientations[b];
      const q = kinematics.orientations[b];
      // q and −q are one rotation.
      const dot = Math.abs(q.w * w + q.x * x + q.y * y + q.z * z);
      assert.ok(1 - dot < 1e-12, `${scene.bodies[b].name}: |<q, q_mujoco>| = ${dot}`);
    });
  }
});

test('a mocap body moves by the offset it is given', () => {
  const kinematics = new Kinematics(scene);
  const marker = scene.bodies.findIndex((body) => body.name === 'marker');
  kinematics.update(samples[0].qpos, 0, { x: 0.1, y: -0.2, z: 0.3 });
  assert.deepEqual(kinematics.positions[marker].toArray().map((v) => Math.round(v * 1e9) / 1e9), [1.1, 1.8, 0.8]);
});
