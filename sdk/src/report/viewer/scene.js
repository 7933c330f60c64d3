// The 3D view of the HTML report: two characters (raw input, cleaned output) on a ground grid,
// drawn as the rig's boxes or as the source character's mesh, contact force arrows at the
// output's foot corners, and marks where the input's corners sink or float.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const SIDE_BY_SIDE = 0.6;  // metres each character stands off the middle, along x
const PENETRATION_MM = 1.0;
const FLOAT_MM = 5.0;
const GRID_CELL = 0.5;  // metres
const GRID_HALF_SIZE = 15;
const ARROW_M_PER_BW = 2.0;  // a corner carries a fraction of the body weight: make it visible

function decodeBase64(text) {
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

function linkGeometry(link) {
  const [x, y, z] = link.size;
  if (link.shape === 'capsule') {
    // The rig's capsule lies along its shape x axis; three's along y.
    const g = new THREE.CapsuleGeometry(y, Math.max(x - 2 * y, 1e-3), 4, 10);
    g.rotateZ(-Math.PI / 2);
    return g;
  }
  return new THREE.BoxGeometry(x, y, z);
}

// A ground grid of one-cell segments. Not three's GridHelper: its lines span the whole grid,
// and software WebGL (SwiftShader, headless Chromium) drops every line with an end behind
// the camera instead of clipping it, which leaves the ground near the character bare.
function groundGrid(half, cell) {
  const points = [];
  const n = Math.round(half / cell);
  for (let i = -n; i <= n; ++i)
    for (let j = -n; j < n; ++j) {
      points.push(i * cell, 0, j * cell, i * cell, 0, (j + 1) * cell);
      points.push(j * cell, 0, i * cell, (j + 1) * cell, 0, i * cell);
    }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x8a97a4 }));
}

// A force as a solid arrow (a shaft and a cone), thick enough to see at any length: three's
// ArrowHelper draws its shaft as a one-pixel line.
class ForceArrow {
  constructor(color) {
    const material = new THREE.MeshBasicMaterial({ color });
    this.shaft = new THREE.Mesh(new THREE.CylinderGeometry(0.006, 0.006, 1, 8).translate(0, 0.5, 0), material);
    this.head = new THREE.Mesh(new THREE.ConeGeometry(0.018, 0.05, 10).translate(0, 0.025, 0), material);
    this.group = new THREE.Group();
    this.group.add(this.shaft, this.head);
  }

  // length in metres; the arrow starts at `at` and points along `force`.
  show(visible, at, force, length) {
    this.group.visible = visible;
    if (!visible) return;
    this.group.position.set(...at);
    this.group.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), force.clone().normalize());
    const shaft = Math.max(length, 0.02);
    this.shaft.scale.set(1, shaft, 1);
    this.head.position.y = shaft;
  }
}

// One motion: poses(frame) gives 20 [px, py, pz, qw, qx, qy, qz].
class Character {
  constructor(data, poses, color) {
    this.poses = poses;
    this.root = new THREE.Group();
    this.boxes = new THREE.Group();
    this.root.add(this.boxes);
    const material = new THREE.MeshStandardMaterial({ color, roughness: 0.7, transparent: true, opacity: 0.92 });
    this.links = data.links.map((link) => {
      const body = new THREE.Group();
      const mesh = new THREE.Mesh(linkGeometry(link), material);
      const [w, qx, qy, qz] = link.orientation;
      mesh.quaternion.set(qx, qy, qz, w);
      body.add(mesh);
      this.boxes.add(body);
      return body;
    });
    this.mixer = null;
  }

  async loadMesh(glbBase64, color) {
    const gltf = await new GLTFLoader().parseAsync(decodeBase64(glbBase64), '');
    gltf.scene.traverse((o) => {
      if (o.isMesh && o.material) {
        o.material = o.material.clone();
        if (o.material.color) o.material.color.lerp(new THREE.Color(color), 0.45);
      }
    });
    this.mesh = gltf.scene;
    this.root.add(this.mesh);
    this.mixer = new THREE.AnimationMixer(this.mesh);
    if (gltf.animations.length) this.mixer.clipAction(gltf.animations[0]).play();
  }

  showMesh(on) {
    if (!this.mesh) return;
    this.mesh.visible = on;
    this.boxes.visible = !on;
  }

  pose(frame, seconds) {
    const p = this.poses(frame);
    this.links.forEach((body, l) => {
      const [x, y, z, w, qx, qy, qz] = p[l];
      body.position.set(x, y, z);
      body.quaternion.set(qx, qy, qz, w);
    });
    if (this.mixer) this.mixer.setTime(seconds);
  }

  pelvis(frame) {
    const [x, y, z] = this.poses(frame)[0];
    return new THREE.Vector3(x, y, z).add(this.root.position);
  }
}

function cornerPosition(pose, point) {
  const [x, y, z, w, qx, qy, qz] = pose;
  return new THREE.Vector3(...point).applyQuaternion(new THREE.Quaternion(qx, qy, qz, w)).add(new THREE.Vector3(x, y, z));
}

export class ReportScene {
  constructor(container, data) {
    this.data = data;
    const report = data.report;
    this.frames = report.trajectory.frames.length;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(this.renderer.domElement);
    this.container = container;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe4ea);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 6, 4);
    this.scene.add(sun);
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(2 * GRID_HALF_SIZE, 2 * GRID_HALF_SIZE),
      new THREE.MeshStandardMaterial({ color: 0xc9d1d9, roughness: 1 }));
    ground.rotation.x = -Math.PI / 2;
    const grid = groundGrid(GRID_HALF_SIZE, GRID_CELL);
    grid.position.y = 0.001;  // above the ground plane, so its lines never flicker into it
    // Clips stand anywhere in their own coordinates: the ground moves with the character, by
    // whole grid cells, so its lines stay fixed in the world.
    this.ground = new THREE.Group();
    this.ground.add(ground, grid);
    this.scene.add(this.ground);

    const outputPoses = (t) => report.trajectory.frames[t].links.map((l) => [...l.p, ...l.q]);
    this.input = new Character(data, (t) => data.input[t], 0xe0803a);
    this.output = new Character(data, outputPoses, 0x3a7be0);
    this.scene.add(this.input.root, this.output.root);

    // Contact forces of the output, one arrow per foot corner (ARROW_M_PER_BW metres per body weight).
    this.arrows = data.contacts.map(() => {
      const a = new ForceArrow(0x22aa22);
      this.output.root.add(a.group);
      return a;
    });
    // The input's corners: red where they sink into the ground, yellow where they float while
    // the cleaned motion stands on that corner.
    const dot = new THREE.SphereGeometry(0.018, 10, 8);
    this.marks = data.contacts.map(() => {
      const s = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: 0xdd2222 }));
      this.input.root.add(s);
      return s;
    });
    this.layout('side');
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  async loadMeshes() {
    const mesh = this.data.mesh;
    if (!mesh) return false;
    await this.input.loadMesh(mesh.input_glb, 0xe0803a);
    await this.output.loadMesh(mesh.output_glb, 0x3a7be0);
    this.showMesh(true);
    return true;
  }

  showMesh(on) {
    this.input.showMesh(on);
    this.output.showMesh(on);
  }

  layout(kind) {
    this.sideBySide = kind === 'side';
    this.input.root.position.x = this.sideBySide ? -SIDE_BY_SIDE : 0;
    this.output.root.position.x = this.sideBySide ? SIDE_BY_SIDE : 0;
  }

  resize() {
    const w = this.container.clientWidth || 640, h = this.container.clientHeight || 480;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // Classifies input corner k at frame t: 'penetrates', 'floats' or ''.
  inputCornerState(k, t) {
    const c = this.data.report.contacts[k].frames[t];
    if (c.reference_gap_mm < -PENETRATION_MM) return 'penetrates';
    const standing = c.gap_mm < PENETRATION_MM && c.force[1] > 0.01 * this.data.body_weight_n;
    return standing && c.reference_gap_mm > FLOAT_MM ? 'floats' : '';
  }

  show(frame, seconds, arrowsOn) {
    this.input.pose(frame, seconds);
    this.output.pose(frame, seconds);
    const bw = this.data.body_weight_n;
    this.data.contacts.forEach((corner, k) => {
      const c = this.data.report.contacts[k].frames[frame];
      const f = new THREE.Vector3(...c.force);
      const n = f.length();
      this.arrows[k].show(arrowsOn && n > 0.005 * bw, c.position, f, ARROW_M_PER_BW * n / bw);
      const state = this.inputCornerState(k, frame);
      const mark = this.marks[k];
      mark.visible = state !== '';
      mark.material.color.set(state === 'penetrates' ? 0xdd2222 : 0xe6c229);
      mark.position.copy(cornerPosition(this.data.input[frame][corner.link], corner.point));
    });
    // The camera follows the root: the output's pelvis (or the middle of the two).
    const target = this.output.pelvis(frame);
    if (this.sideBySide) target.add(this.input.pelvis(frame)).multiplyScalar(0.5);
    this.ground.position.set(Math.round(target.x / GRID_CELL) * GRID_CELL, 0, Math.round(target.z / GRID_CELL) * GRID_CELL);
    target.y = Math.max(0.8, target.y * 0.8);
    this.camera.position.copy(target).add(new THREE.Vector3(1.2, 0.7, 3.8));
    this.camera.lookAt(target);
    this.renderer.render(this.scene, this.camera);
  }
}
