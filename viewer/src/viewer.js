// The page `kinediff view OUT` writes (OUT/viewer.html): the reconstruction's parts from its
// object.glb in their preview colours, the observed points, one slider per joint and the joint
// axes. Everything it shows comes from the JSON the CLI embeds in <script id="kinediff-data">;
// the page loads nothing else, so it opens from file:// and travels with the folder.
//
// Frames (docs/design.md "Conventions"): the GLB is the kinematic tree in the canonical frame;
// every part is a node whose mesh is the part at rest and whose local matrix is its joint's
// motion T_j(q) relative to its parent. The scene's world frame is the depth camera's (OpenCV:
// x right, y down, z forward, metres): the GLB hangs under a group holding the base pose, the
// observed points are placed as they are.

import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const FOV_DEG = 40;
const AXIS_COLOR = 0xffcc00;

function bytesOf(base64) {
  const bin = atob(base64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

/** The child's motion relative to its parent at joint state `t` (geom::joint::Joint::transform). */
function jointMatrix(joint, t) {
  const axis = new THREE.Vector3().fromArray(joint.axis).normalize();
  if (joint.type === 'prismatic') {
    return new THREE.Matrix4().makeTranslation(axis.x * t, axis.y * t, axis.z * t);
  }
  const o = new THREE.Vector3().fromArray(joint.origin);
  return new THREE.Matrix4()
    .makeTranslation(o.x, o.y, o.z)
    .multiply(new THREE.Matrix4().makeRotationAxis(axis, t))
    .multiply(new THREE.Matrix4().makeTranslation(-o.x, -o.y, -o.z));
}

/** A joint value as the slider's label shows it: degrees, or millimetres (metres past 1 m). */
function formatValue(joint, v) {
  if (joint.type === 'revolute') return `${THREE.MathUtils.radToDeg(v).toFixed(1)}°`;
  const span = Math.max(Math.abs(joint.limits[0]), Math.abs(joint.limits[1]));
  return span < 1 ? `${(v * 1000).toFixed(1)} mm` : `${v.toFixed(3)} m`;
}

function el(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function showError(message) {
  const box = document.getElementById('error');
  box.textContent = `kinediff viewer: ${message}`;
  box.hidden = false;
  window.kinediff = { ready: false, error: message };
}

/** The node of part `name`: GLTFLoader keeps the glTF node name in userData.name. */
function findPart(root, name) {
  let found = null;
  root.traverse((o) => {
    if (!found && o.userData && o.userData.name === name) found = o;
  });
  return found;
}

/** The meshes that draw part `node` itself (not its children's parts). */
function ownMeshes(node, partNodes) {
  const out = [];
  const walk = (o) => {
    if (o.isMesh) out.push(o);
    for (const c of o.children) if (!partNodes.has(c)) walk(c);
  };
  walk(node);
  return out;
}

async function main() {
  const data = JSON.parse(document.getElementById('kinediff-data').textContent);
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setClearColor(0x1e1e24);
  view.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.2));
  const camera = new THREE.PerspectiveCamera(FOV_DEG, 1, 0.001, 100);
  // A headlight: the parts are lit from wherever they are looked at.
  const light = new THREE.DirectionalLight(0xffffff, 1.6);
  light.position.set(0.3, -0.5, 0);
  light.target.position.set(0, 0, -1);
  camera.add(light, light.target);
  scene.add(camera);

  // Canonical -> camera: p_cam = R p_can + t (result.json base_pose, R by rows).
  const base = new THREE.Group();
  const [r, t] = [data.base_pose.rotation, data.base_pose.translation];
  base.matrix.set(r[0][0], r[0][1], r[0][2], t[0], r[1][0], r[1][1], r[1][2], t[1], r[2][0], r[2][1], r[2][2], t[2], 0, 0, 0, 1);
  base.matrixAutoUpdate = false;
  scene.add(base);

  // The GLB's animations (one per joint) are not played: the sliders drive the joints.
  const gltf = await new GLTFLoader().parseAsync(bytesOf(data.glb).buffer, '');
  base.add(gltf.scene);

  const parts = new Map();
  for (const p of data.parts) {
    const node = findPart(gltf.scene, p.name);
    if (!node) throw new Error(`object.glb has no node named '${p.name}'`);
    parts.set(p.name, node);
  }
  const partNodes = new Set(parts.values());

  // Observed points in the camera frame, in their part's colour, darker than the part.
  const positions = new Float32Array(bytesOf(data.points.positions).buffer);
  const labels = new Uint16Array(bytesOf(data.points.labels).buffer);
  const colors = new Float32Array(positions.length);
  const c = new THREE.Color();
  for (let i = 0; i < labels.length; i++) {
    const rgb = data.parts[labels[i]]?.color ?? [200, 200, 200];
    c.setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, THREE.SRGBColorSpace).multiplyScalar(0.45);
    colors.set([c.r, c.g, c.b], 3 * i);
  }
  const cloud = new THREE.BufferGeometry();
  cloud.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  cloud.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  const points = new THREE.Points(cloud, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true }));
  scene.add(points);

  // Joints: the child's local matrix follows the slider; the axis hangs on the parent.
  const joints = data.joints.map((j) => ({ ...j, value: j.state, node: parts.get(j.child), parentNode: parts.get(j.parent) }));
  for (const j of joints) {
    if (!j.node || !j.parentNode) throw new Error(`joint '${j.name}' links parts that object.glb lacks`);
    j.node.matrixAutoUpdate = false;
    j.node.matrix.copy(jointMatrix(j, j.value));
  }

  // The object's extent over each joint's range, for the framing below (before the axes are
  // added: they reach past it).
  const box = new THREE.Box3();
  const expand = () => {
    scene.updateMatrixWorld(true);
    box.expandByObject(gltf.scene);
  };
  expand();
  for (const j of joints) {
    for (const t of j.limits) {
      j.node.matrix.copy(jointMatrix(j, t));
      expand();
    }
    j.node.matrix.copy(jointMatrix(j, j.value));
  }
  scene.updateMatrixWorld(true);

  for (const j of joints) {
    // The child at rest, in its parent's frame: where to draw the axis and how long.
    const rest = new THREE.Box3();
    for (const m of ownMeshes(j.node, partNodes)) {
      m.geometry.computeBoundingBox();
      rest.union(m.geometry.boundingBox);
    }
    const centre = rest.isEmpty() ? new THREE.Vector3() : rest.getCenter(new THREE.Vector3());
    const size = rest.isEmpty() ? 0.1 : rest.getSize(new THREE.Vector3()).length();
    const dir = new THREE.Vector3().fromArray(j.axis).normalize();
    // A revolute axis passes through its origin (drawn beside the child's centre); a prismatic
    // one has no position and is drawn through the child's centre.
    let mid = centre;
    if (j.type === 'revolute') {
      const o = new THREE.Vector3().fromArray(j.origin);
      mid = o.addScaledVector(dir, centre.clone().sub(o).dot(dir));
    }
    const len = 1.2 * size;
    const arrow = new THREE.ArrowHelper(dir, mid.clone().addScaledVector(dir, -len / 2), len, AXIS_COLOR, 0.12 * len, 0.05 * len);
    // Always on top: a hinge lies inside the object.
    arrow.traverse((o) => {
      if (o.material) Object.assign(o.material, { depthTest: false, depthWrite: false, transparent: true });
      o.renderOrder = 10;
    });
    j.parentNode.add(arrow);
    j.arrow = arrow;
  }

  // Start from the depth camera's line of sight through the object, framed on it.
  const sphere = box.isEmpty() ? new THREE.Sphere(new THREE.Vector3(0, 0, 1), 0.3) : box.getBoundingSphere(new THREE.Sphere());
  const sight = sphere.center.lengthSq() > 1e-12 ? sphere.center.clone().normalize() : new THREE.Vector3(0, 0, 1);
  camera.up.set(0, -1, 0);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);

  const render = () => renderer.render(scene, camera);
  const resize = () => {
    const w = Math.max(1, view.clientWidth);
    const h = Math.max(1, view.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  const frame = () => {
    resize();
    const half = THREE.MathUtils.degToRad(FOV_DEG) / 2;
    const fit = Math.min(half, Math.atan(Math.tan(half) * camera.aspect));
    const dist = sphere.radius / Math.sin(fit);
    camera.position.copy(sphere.center).addScaledVector(sight, -dist);
    camera.near = dist / 100;
    camera.far = dist * 100;
    camera.updateProjectionMatrix();
    controls.update();
  };
  frame();
  controls.addEventListener('change', render);
  // A resize keeps the view where the user left it.
  new ResizeObserver(() => {
    resize();
    render();
  }).observe(view);

  // The panel: one slider per joint, within its limits, starting at the estimated state.
  const panel = document.getElementById('joints');
  joints.forEach((j, i) => {
    const row = el('div', { class: 'joint' });
    const head = el('label', { for: `joint-${i}` });
    head.append(el('span', { class: 'name' }, j.name), el('span', { class: 'kind' }, ` ${j.type}`));
    const value = el('span', { class: 'value', id: `joint-${i}-value` }, formatValue(j, j.value));
    const slider = el('input', {
      type: 'range',
      id: `joint-${i}`,
      'data-joint': j.name,
      min: String(j.limits[0]),
      max: String(j.limits[1]),
      step: 'any',
      value: String(j.value),
    });
    const limits = el('div', { class: 'limits' });
    limits.append(el('span', {}, formatValue(j, j.limits[0])), el('span', {}, formatValue(j, j.limits[1])));
    slider.addEventListener('input', () => {
      j.value = Math.min(j.limits[1], Math.max(j.limits[0], Number(slider.value)));
      j.node.matrix.copy(jointMatrix(j, j.value));
      j.node.matrixWorldNeedsUpdate = true;
      value.textContent = formatValue(j, j.value);
      render();
    });
    row.append(head, value, slider, limits);
    panel.append(row);
  });
  const toggle = (id, objects) => {
    document.getElementById(id).addEventListener('change', (e) => {
      for (const o of objects) o.visible = e.target.checked;
      render();
    });
  };
  toggle('show-points', [points]);
  toggle('show-axes', joints.map((j) => j.arrow));
  document.getElementById('title').textContent = data.title;
  document.getElementById('note').textContent =
    `${data.points.shown} of ${data.points.total} observed points · drag to orbit, scroll to zoom`;

  render();
  // The test hook: where each part is on screen and the joints' values.
  window.kinediff = {
    ready: true,
    joints: joints.map((j) => ({
      name: j.name,
      type: j.type,
      parent: j.parent,
      child: j.child,
      lower: j.limits[0],
      upper: j.limits[1],
      state: j.state,
      get value() {
        return j.value;
      },
    })),
    parts: data.parts.map((p) => p.name),
    /** Screen box of part `name`'s own vertices, CSS pixels from the canvas' top-left corner. */
    partScreenBox(name) {
      const node = parts.get(name);
      if (!node) return null;
      scene.updateMatrixWorld(true);
      const rect = renderer.domElement.getBoundingClientRect();
      const v = new THREE.Vector3();
      const b = { left: Infinity, top: Infinity, right: -Infinity, bottom: -Infinity };
      for (const m of ownMeshes(node, partNodes)) {
        const pos = m.geometry.getAttribute('position');
        for (let i = 0; i < pos.count; i++) {
          v.fromBufferAttribute(pos, i).applyMatrix4(m.matrixWorld).project(camera);
          const x = ((v.x + 1) / 2) * rect.width;
          const y = ((1 - v.y) / 2) * rect.height;
          b.left = Math.min(b.left, x);
          b.right = Math.max(b.right, x);
          b.top = Math.min(b.top, y);
          b.bottom = Math.max(b.bottom, y);
        }
      }
      return b;
    },
  };
}

main().catch((e) => showError(e && e.message ? e.message : String(e)));
