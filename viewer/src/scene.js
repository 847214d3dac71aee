// three.js objects for the scene's bodies: one group per body, holding its geoms and sites in
// the body's frame (the geoms the run's scene.xml draws: docs/viewer.md).
import * as THREE from 'three';
import { mujocoQuaternion } from './kinematics.js';

function decodeBase64(text) {
  const bytes = atob(text);
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) {
    out[i] = bytes.charCodeAt(i);
  }
  return out;
}

// A MuJoCo 2D texture (rows from the image's top) as a three.js texture (rows from the bottom).
function makeTexture({ width, height, rgba }) {
  if (width === 0 || height === 0) {
    return null;
  }
  const source = decodeBase64(rgba);
  const flipped = new Uint8Array(source.length);
  const row = 4 * width;
  for (let y = 0; y < height; ++y) {
    flipped.set(source.subarray(y * row, (y + 1) * row), (height - 1 - y) * row);
  }
  const texture = new THREE.DataTexture(flipped, width, height, THREE.RGBAFormat);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.magFilter = THREE.NearestFilter;
  texture.needsUpdate = true;
  return texture;
}

function meshGeometry({ vertices, faces }) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(vertices, 3));
  geometry.setIndex(faces);
  const flat = geometry.toNonIndexed();
  flat.computeVertexNormals();
  return flat;
}

// three.js's cylinders and capsules stand along y, MuJoCo's along z.
function alongZ(geometry) {
  return geometry.rotateX(Math.PI / 2);
}

function geomGeometry(geom, meshes) {
  const [a, b, c] = geom.size;
  switch (geom.type) {
    case 'sphere':
      return new THREE.SphereGeometry(a, 24, 16);
    case 'capsule':
      return alongZ(new THREE.CapsuleGeometry(a, 2 * b, 8, 16));
    case 'ellipsoid':
      return new THREE.SphereGeometry(1, 24, 16).scale(a, b, c);
    case 'cylinder':
      return alongZ(new THREE.CylinderGeometry(a, a, 2 * b, 24));
    case 'box':
      return new THREE.BoxGeometry(2 * a, 2 * b, 2 * c);
    default:
      return meshes[geom.mesh];
  }
}

function geomMaterial(geom, textures) {
  const [r, g, b, alpha] = geom.rgba;
  const texture = geom.texture === undefined ? null : textures[geom.texture];
  return new THREE.MeshStandardMaterial({
    color: texture ? 0xffffff : new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace),
    map: texture,
    transparent: alpha < 1,
    opacity: alpha,
    roughness: 0.75,
    metalness: 0.05,
    flatShading: geom.type === 'mesh',
  });
}

// Groups per body (added to `parent`), with their geoms; sites as empty objects by name.
export function buildBodies(scene, parent) {
  const meshes = scene.meshes.map(meshGeometry);
  const textures = scene.textures.map(makeTexture);
  const groups = scene.bodies.map((body) => {
    const group = new THREE.Group();
    group.name = body.name;
    group.matrixAutoUpdate = true;
    parent.add(group);
    return group;
  });
  for (const geom of scene.geoms) {
    const mesh = new THREE.Mesh(geomGeometry(geom, meshes), geomMaterial(geom, textures));
    mesh.position.set(...geom.pos);
    mesh.quaternion.copy(mujocoQuaternion(geom.quat));
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    groups[geom.body].add(mesh);
  }
  const sites = new Map();
  for (const site of scene.sites) {
    const object = new THREE.Object3D();
    object.name = site.name;
    object.position.set(...site.pos);
    object.quaternion.copy(mujocoQuaternion(site.quat));
    object.userData.size = site.size;
    groups[site.body].add(object);
    sites.set(site.name, object);
  }
  return { groups, sites };
}
