// The replay viewer of a servowalk run (docs/viewer.md): the data that `servowalk view` put in
// the page, the robot drawn at every tick of log.csv, played at real time.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { Kinematics } from './kinematics.js';
import { buildBodies } from './scene.js';
import { LEGEND, Overlays } from './overlays.js';
import { buildPage } from './ui.js';

const data = JSON.parse(document.getElementById('servowalk-replay-data').textContent);
const { scene: model, time: times } = data;
const nq = model.nq;
const duration = times[times.length - 1];

// The index of the last of the ascending `values` at or before t; -1 when t comes before them all.
function lastAtOrBefore(values, t, value = (v) => v) {
  let low = -1;
  let high = values.length - 1;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (value(values[middle]) <= t) {
      low = middle;
    } else {
      high = middle - 1;
    }
  }
  return low;
}

// The last tick at or before t (s); the first before the run's start.
function tickAt(t) {
  return Math.max(lastAtOrBefore(times, t), 0);
}

const world = new THREE.Scene();
world.background = new THREE.Color(0xe8eef5);
const robot = new THREE.Group();
world.add(robot);
const { groups, sites } = buildBodies(model, robot);
const overlays = new Overlays(data, sites);
world.add(overlays.root);
world.add(new THREE.HemisphereLight(0xffffff, 0x8d949b, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.8);
sun.position.set(2, -3, 5);
sun.castShadow = true;
sun.shadow.mapSize.set(1024, 1024);
Object.assign(sun.shadow.camera, { left: -2, right: 2, top: 2, bottom: -2, near: 0.1, far: 15 });
world.add(sun, sun.target);

const page = buildPage(data, Object.keys(overlays.layers), LEGEND);
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.shadowMap.enabled = true;
renderer.setPixelRatio(window.devicePixelRatio);
page.view.append(renderer.domElement);
const camera = new THREE.PerspectiveCamera(45, 1, 0.02, 100);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);

const kinematics = new Kinematics(model);
const targetStart = data.traces.target_true_x
  ? new THREE.Vector3(data.traces.target_true_x[0], data.traces.target_true_y[0], data.traces.target_true_z[0])
  : null;
const mocapOffset = new THREE.Vector3();
const baseBody = model.joints.find((joint) => joint.type === 'free')?.body ?? 0;

let tick = -1;
let now = 0;
let playing = false;

function applyTick(row) {
  if (targetStart) {
    const t = data.traces;
    mocapOffset.set(t.target_true_x[row], t.target_true_y[row], t.target_true_z[row]).sub(targetStart);
  }
  kinematics.update(data.qpos, row * nq, targetStart ? mocapOffset : null);
  groups.forEach((group, b) => {
    group.position.copy(kinematics.positions[b]);
    group.quaternion.copy(kinematics.orientations[b]);
  });
  world.updateMatrixWorld(true);
  overlays.update(row, times[row]);
  showCameraFrame(times[row]);
  tick = row;
}

// The last head camera frame captured at or before t.
let shownFrame = -1;
function showCameraFrame(t) {
  const frames = data.frames;
  const index = lastAtOrBefore(frames, t, (frame) => frame.time);
  if (index !== shownFrame && index >= 0) {
    page.camera.src = `data:image/png;base64,${frames[index].png}`;
    page.cameraCaption.textContent = `captured at ${frames[index].time.toFixed(3)} s`;
  }
  shownFrame = index;
}

const lastBase = new THREE.Vector3();
function followRobot(force) {
  const base = kinematics.positions[baseBody];
  if (force) {
    controls.target.copy(base);
    camera.position.copy(base).add(new THREE.Vector3(1.6, -2.6, 0.7));
  } else if (page.follow.checked) {
    const move = base.clone().sub(lastBase);
    controls.target.add(move);
    camera.position.add(move);
  }
  lastBase.copy(base);
  sun.position.copy(base).add(new THREE.Vector3(2, -3, 5));
  sun.target.position.copy(base);
}

function seek(t) {
  now = Math.min(Math.max(t, 0), duration);
  const row = tickAt(now);
  if (row !== tick) {
    applyTick(row);
  }
  followRobot(false);
  page.slider.value = now;
  page.time.textContent = `t = ${now.toFixed(3)} / ${duration.toFixed(3)} s`;
  controls.update();
  render();
}

function resize() {
  const { clientWidth: width, clientHeight: height } = page.view;
  renderer.setSize(width, height, false);
  camera.aspect = width / Math.max(1, height);
  camera.updateProjectionMatrix();
}

function render() {
  renderer.render(world, camera);
}

function setPlaying(on) {
  playing = on;
  page.play.textContent = on ? 'Pause' : 'Play';
}

page.slider.max = duration;
page.play.addEventListener('click', () => {
  if (!playing && now >= duration) {
    seek(0);
  }
  setPlaying(!playing);
});
page.slider.addEventListener('input', () => {
  setPlaying(false);
  seek(Number(page.slider.value));
});
for (const [name, box] of Object.entries(page.layers)) {
  box.addEventListener('change', () => {
    overlays.layers[name].visible = box.checked;
    render();
  });
}
controls.addEventListener('change', render);
window.addEventListener('resize', () => {
  resize();
  render();
});

let last = null;
function frame(stamp) {
  if (playing && last !== null) {
    seek(now + ((stamp - last) / 1000) * Number(page.speed.value));
    if (now >= duration) {
      setPlaying(false);
    }
  }
  last = stamp;
  requestAnimationFrame(frame);
}

// A page opened at replay.html#t=SECONDS starts there.
const start = Number(new URLSearchParams(window.location.hash.slice(1)).get('t') ?? 0);
resize();
applyTick(tickAt(Number.isFinite(start) ? start : 0));
followRobot(true);
seek(Number.isFinite(start) ? start : 0);
requestAnimationFrame(frame);

// For scripts driving the page (the tests): the replay's clock and what it draws.
window.servowalkReplay = {
  duration,
  ticks: times.length,
  footsteps: data.footsteps.length,
  seek,
  time: () => now,
  tick: () => tick,
  play: () => setPlaying(true),
  playing: () => playing,
  // A site's (or body's) world position as drawn (m).
  sitePosition: (name) => sites.get(name)?.getWorldPosition(new THREE.Vector3()).toArray() ?? null,
  bodyPosition: (name) => robot.getObjectByName(name)?.getWorldPosition(new THREE.Vector3()).toArray() ?? null,
  cameraFrameTime: () => (shownFrame >= 0 ? data.frames[shownFrame].time : null),
  ready: true,
};
