// The safe-mra viewer: the scene, the route's safe sets and the recorded motion of one run,
// from the JSON that `view.html` carries (crates/safe-mra/src/viewer.rs writes it).
// Built into crates/safe-mra/assets/viewer.js by `npm run build` in viewer/.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { ConvexGeometry } from "three/examples/jsm/geometries/ConvexGeometry.js";

const status = document.getElementById("status");
let errors = 0;
function countError() {
  errors += 1;
  status.dataset.errors = String(errors);
}
window.addEventListener("error", countError);
window.addEventListener("unhandledrejection", countError);
const consoleError = console.error.bind(console);
console.error = (...args) => {
  countError();
  consoleError(...args);
};

const data = JSON.parse(document.getElementById("data").textContent);
const is2d = data.dim === 2;
const frames = data.t.length;
const nEp = frames > 0 ? data.points[0].length : 0;

// colours: obstacles one flat colour (the browser test looks for it), the arm another
const OBSTACLE = 0x8c5a3c;
const ARM = 0x1f5fd0;
const PALETTE = [0xd62728, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x17becf, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x1f77b4];
const hex = (c) => "#" + c.toString(16).padStart(6, "0");

const lower = new THREE.Vector3(...data.lower);
const upper = new THREE.Vector3(...data.upper);
const size = upper.clone().sub(lower);
const extent = Math.max(size.x, size.y, size.z, 1e-6);
const centre = lower.clone().add(upper).multiplyScalar(0.5);
// 2D scenes are drawn in the plane z = 0; obstacles as thin slabs below it
const slab = 0.02 * extent;

document.getElementById("title").textContent = `${data.name} (${data.dim}D, ${data.safe_set} safe sets)`;

const view = document.getElementById("view");
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setClearColor(0xffffff, 1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.add(new THREE.AmbientLight(0xffffff, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(0.4, -0.6, 1.0);
scene.add(sun);

let camera;
if (is2d) {
  camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -10 * extent, 10 * extent);
  camera.position.set(centre.x, centre.y, extent);
  camera.up.set(0, 1, 0);
} else {
  camera = new THREE.PerspectiveCamera(40, 1, extent * 1e-3, extent * 100);
  camera.up.set(0, 0, 1);
}
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(centre);
if (is2d) {
  controls.enableRotate = false;
  controls.screenSpacePanning = true;
}
function obliqueView() {
  camera.position.set(centre.x - 0.75 * extent, centre.y - 1.0 * extent, centre.z + 0.8 * extent);
  controls.target.copy(centre);
  controls.update();
}
function topView() {
  if (is2d) return;
  camera.position.set(centre.x, centre.y - 1e-3 * extent, centre.z + 2.2 * extent);
  controls.target.copy(centre);
  controls.update();
}
if (!is2d) obliqueView();

// the workspace box
{
  const lo = is2d ? new THREE.Vector3(lower.x, lower.y, 0) : lower;
  const hi = is2d ? new THREE.Vector3(upper.x, upper.y, 0) : upper;
  const box = new THREE.Box3(lo, hi);
  scene.add(new THREE.Box3Helper(box, 0x999999));
}

// obstacles: boxes (instanced, so that 100,000 stay fast) and convex hulls
const obstacles = new THREE.Group();
scene.add(obstacles);
{
  const material = new THREE.MeshBasicMaterial({ color: OBSTACLE });
  const edges = new THREE.LineBasicMaterial({ color: 0x3a2414 });
  if (data.boxes.length > 0) {
    const geometry = new THREE.BoxGeometry(1, 1, 1);
    const mesh = new THREE.InstancedMesh(geometry, material, data.boxes.length);
    const m = new THREE.Matrix4();
    data.boxes.forEach((b, i) => {
      const z0 = is2d ? -slab : b[2];
      const z1 = is2d ? 0 : b[5];
      m.makeScale(b[3] - b[0], b[4] - b[1], z1 - z0);
      m.setPosition((b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (z0 + z1) / 2);
      mesh.setMatrixAt(i, m);
    });
    obstacles.add(mesh);
    if (data.boxes.length <= 5000) {
      const boxEdges = new THREE.EdgesGeometry(geometry);
      data.boxes.forEach((b, i) => {
        const line = new THREE.LineSegments(boxEdges, edges);
        mesh.getMatrixAt(i, m);
        line.applyMatrix4(m);
        obstacles.add(line);
      });
    }
  }
  for (const hull of data.hulls) {
    let pts = hull.map((v) => new THREE.Vector3(v[0], v[1], is2d ? 0 : v[2]));
    if (is2d) pts = pts.concat(hull.map((v) => new THREE.Vector3(v[0], v[1], -slab)));
    const g = new ConvexGeometry(pts);
    obstacles.add(new THREE.Mesh(g, material));
    obstacles.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), edges));
  }
}

// moving obstacles (issue 24): their shape at time 0, moved by each frame's offset
const MOVING = 0xc03060;
const moving = new THREE.Group();
obstacles.add(moving); // shown and hidden with the static ones
const movers = (data.moving || []).map((ob) => {
  const material = new THREE.MeshLambertMaterial({ color: MOVING, transparent: true, opacity: 0.85 });
  const group = new THREE.Group();
  const a = new THREE.Vector3(ob.a[0], ob.a[1], is2d ? 0 : ob.a[2]);
  const b = new THREE.Vector3(ob.b[0], ob.b[1], is2d ? 0 : ob.b[2]);
  if (ob.kind === "box") {
    const g = new THREE.BoxGeometry(b.x - a.x, b.y - a.y, is2d ? slab : b.z - a.z);
    const mesh = new THREE.Mesh(g, material);
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    group.add(mesh, new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color: 0x601830 })));
    group.children[1].position.copy(mesh.position);
  } else {
    const d = b.clone().sub(a);
    const len = d.length();
    const g = len > 1e-9 ? new THREE.CapsuleGeometry(ob.radius, len, 6, 20) : new THREE.SphereGeometry(ob.radius, 20, 12);
    const mesh = new THREE.Mesh(g, material);
    mesh.position.copy(a).addScaledVector(d, 0.5);
    if (len > 1e-9) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.divideScalar(len));
    group.add(mesh);
  }
  moving.add(group);
  return { group, offsets: ob.offsets };
});
function poseMoving(f) {
  for (const m of movers) {
    const o = m.offsets[Math.min(f, m.offsets.length - 1)];
    if (o) m.group.position.set(o[0], o[1], is2d ? 0 : o[2]);
  }
}

// the route's safe sets
const polytopes = new THREE.Group();
const ellipsoids = new THREE.Group();
scene.add(polytopes, ellipsoids);
data.regions.forEach((r, k) => {
  const colour = PALETTE[k % PALETTE.length];
  if (r.vertices.length >= (is2d ? 3 : 4)) {
    let pts = r.vertices.map((v) => new THREE.Vector3(v[0], v[1], v[2]));
    if (is2d) pts = pts.concat(r.vertices.map((v) => new THREE.Vector3(v[0], v[1], 1e-3 * extent)));
    try {
      const g = new ConvexGeometry(pts);
      polytopes.add(
        new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.08, depthWrite: false })),
      );
      polytopes.add(new THREE.LineSegments(new THREE.EdgesGeometry(g), new THREE.LineBasicMaterial({ color: colour })));
    } catch (e) {
      // a degenerate polytope (all vertices in a plane) is not drawn
    }
  }
  const L = r.shape;
  const m = new THREE.Matrix4().set(
    L[0][0], L[0][1], L[0][2], r.center[0],
    L[1][0], L[1][1], L[1][2], r.center[1],
    L[2][0], L[2][1], is2d ? 1e-3 : L[2][2], is2d ? 0 : r.center[2],
    0, 0, 0, 1,
  );
  const sphere = new THREE.Mesh(
    new THREE.SphereGeometry(1, 48, 24),
    new THREE.MeshLambertMaterial({ color: colour, transparent: true, opacity: is2d ? 0.15 : 0.12, depthWrite: false }),
  );
  sphere.applyMatrix4(m);
  ellipsoids.add(sphere);
  if (is2d) {
    const ring = [];
    for (let i = 0; i <= 96; i++) {
      const a = (i / 96) * 2 * Math.PI;
      ring.push(new THREE.Vector3(Math.cos(a), Math.sin(a), 0).applyMatrix4(m));
    }
    ellipsoids.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(ring), new THREE.LineBasicMaterial({ color: colour })));
  }
});

const toVec = (p) => new THREE.Vector3(p[0], p[1], is2d ? 2e-3 * extent : p[2]);

// transition states: the arm's edge points and bodies' axes at each waypoint
const transitions = new THREE.Group();
scene.add(transitions);
{
  const dot = new THREE.SphereGeometry(0.006 * extent, 12, 8);
  const mat = new THREE.MeshBasicMaterial({ color: 0x222222 });
  const line = new THREE.LineBasicMaterial({ color: 0x555555 });
  for (const pose of data.transitions) {
    for (const p of pose) {
      const s = new THREE.Mesh(dot, mat);
      s.position.copy(toVec(p));
      transitions.add(s);
    }
    const seg = [];
    for (const [a, b] of data.bodies) {
      if (a !== b) seg.push(toVec(pose[a]), toVec(pose[b]));
    }
    if (seg.length) transitions.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(seg), line));
  }
}

// edge-point paths
const paths = new THREE.Group();
scene.add(paths);
for (let i = 0; i < nEp; i++) {
  const pts = data.points.map((f) => toVec(f[i]));
  paths.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: PALETTE[i % PALETTE.length] })));
}

// the arm: every collision body as a capsule of its radius (a sphere when both ends are one
// point); a radius-0 body (the paper's segments) is drawn thin
const arm = new THREE.Group();
scene.add(arm);
const armMaterial = new THREE.MeshLambertMaterial({ color: ARM });
const minRadius = 0.004 * extent;
const bodies = data.bodies.map(([a, b, r]) => {
  const radius = Math.max(r, minRadius);
  const cyl = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, 1, 20, 1, true), armMaterial);
  const capA = new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 12), armMaterial);
  const capB = new THREE.Mesh(new THREE.SphereGeometry(radius, 20, 12), armMaterial);
  arm.add(cyl, capA, capB);
  return { a, b, cyl, capA, capB };
});
const yAxis = new THREE.Vector3(0, 1, 0);
function poseArm(f) {
  if (frames === 0) return;
  const pts = data.points[f];
  for (const body of bodies) {
    const pa = toVec(pts[body.a]);
    const pb = toVec(pts[body.b]);
    body.capA.position.copy(pa);
    body.capB.position.copy(pb);
    const d = pb.clone().sub(pa);
    const len = d.length();
    body.cyl.visible = len > 1e-9;
    if (body.cyl.visible) {
      body.cyl.position.copy(pa).addScaledVector(d, 0.5);
      body.cyl.quaternion.setFromUnitVectors(yAxis, d.divideScalar(len));
      body.cyl.scale.set(1, len, 1);
    }
  }
}

// the distance plot under the scene, with a cursor at the current time
const plot = document.getElementById("plot");
const ctx = plot.getContext("2d");
let dMin = 0;
let dMax = 0;
for (const row of data.distance) for (const v of row) { dMin = Math.min(dMin, v); dMax = Math.max(dMax, v); }
if (dMax - dMin < 1e-9) dMax = dMin + 1;
function drawPlot(f) {
  const w = plot.clientWidth;
  const h = plot.clientHeight;
  const ratio = window.devicePixelRatio || 1;
  if (plot.width !== Math.round(w * ratio)) { plot.width = Math.round(w * ratio); plot.height = Math.round(h * ratio); }
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  ctx.clearRect(0, 0, w, h);
  const left = 60, right = 10, top = 10, bottom = 22;
  const t0 = frames ? data.t[0] : 0;
  const t1 = frames ? Math.max(data.t[frames - 1], t0 + 1e-9) : 1;
  const X = (t) => left + ((t - t0) / (t1 - t0)) * (w - left - right);
  const Y = (v) => top + (1 - (v - dMin) / (dMax - dMin)) * (h - top - bottom);
  ctx.strokeStyle = "#888";
  ctx.beginPath(); ctx.moveTo(left, top); ctx.lineTo(left, h - bottom); ctx.lineTo(w - right, h - bottom); ctx.stroke();
  ctx.fillStyle = "#444";
  ctx.font = "11px system-ui, sans-serif";
  ctx.fillText(`${dMax.toFixed(2)} m`, 4, top + 8);
  ctx.fillText(`${dMin.toFixed(2)} m`, 4, h - bottom);
  ctx.fillText("distance of each edge point to its safe set's boundary", left + 6, top + 10);
  ctx.fillText(`${t1.toFixed(1)} s`, w - right - 36, h - 6);
  if (dMin < 0) {
    ctx.strokeStyle = "#c00"; ctx.setLineDash([4, 3]);
    ctx.beginPath(); ctx.moveTo(left, Y(0)); ctx.lineTo(w - right, Y(0)); ctx.stroke(); ctx.setLineDash([]);
  }
  for (let i = 0; i < nEp; i++) {
    ctx.strokeStyle = hex(PALETTE[i % PALETTE.length]);
    ctx.beginPath();
    for (let k = 0; k < frames; k++) {
      const x = X(data.t[k]);
      const y = Y(data.distance[k][i]);
      if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }
  if (frames) {
    ctx.strokeStyle = "#000";
    ctx.beginPath(); ctx.moveTo(X(data.t[f]), top); ctx.lineTo(X(data.t[f]), h - bottom); ctx.stroke();
  }
}

// time: play/pause, slider, #t=SECONDS
const slider = document.getElementById("slider");
const playButton = document.getElementById("play");
const timeLabel = document.getElementById("time");
slider.max = String(Math.max(frames - 1, 0));
let frame = 0;
let playing = frames > 1;
let simTime = frames ? data.t[0] : 0;
function frameAt(t) {
  let lo = 0, hi = frames - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (data.t[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return Math.max(lo, 0);
}
function setPlaying(p) {
  playing = p && frames > 1;
  playButton.textContent = playing ? "pause" : "play";
}
function fromHash() {
  const m = /(?:^#|&)t=([0-9.eE+-]+)/.exec(window.location.hash);
  if (m && frames) {
    simTime = Math.min(Math.max(parseFloat(m[1]) || 0, data.t[0]), data.t[frames - 1]);
    frame = frameAt(simTime);
    setPlaying(false);
  }
}
fromHash();
window.addEventListener("hashchange", () => { fromHash(); redraw(); });
setPlaying(playing);
playButton.addEventListener("click", () => {
  if (!playing && frame >= frames - 1) { frame = 0; simTime = data.t[0]; }
  setPlaying(!playing);
});
slider.addEventListener("input", () => {
  frame = parseInt(slider.value, 10) || 0;
  simTime = data.t[frame] ?? 0;
  setPlaying(false);
  redraw();
});
document.getElementById("top").addEventListener("click", topView);
if (is2d) document.getElementById("top").style.display = "none";
// toggles; the hash can set them too: #t=5&paths=0&polytopes=1
const toggles = { obstacles, polytopes, ellipsoids, transitions, paths };
for (const [name, group] of Object.entries(toggles)) {
  const box = document.getElementById(`show-${name}`);
  const m = new RegExp(`(?:^#|&)${name}=([01])`).exec(window.location.hash);
  if (m) box.checked = m[1] === "1";
  group.visible = box.checked;
  box.addEventListener("change", () => { group.visible = box.checked; });
}

function resize() {
  const w = view.clientWidth;
  const h = view.clientHeight;
  renderer.setSize(w, h, false);
  renderer.domElement.style.width = `${w}px`;
  renderer.domElement.style.height = `${h}px`;
  const aspect = w / Math.max(h, 1);
  if (is2d) {
    const half = 0.55 * Math.max(size.x / aspect, size.y);
    camera.left = -half * aspect; camera.right = half * aspect; camera.top = half; camera.bottom = -half;
  } else {
    camera.aspect = aspect;
  }
  camera.updateProjectionMatrix();
}
window.addEventListener("resize", () => { resize(); drawPlot(frame); });
resize();

function redraw() {
  poseArm(frame);
  poseMoving(frame);
  slider.value = String(frame);
  timeLabel.textContent = `t = ${(frames ? data.t[frame] : 0).toFixed(2)} s`;
  drawPlot(frame);
}

let last = null;
let rendered = 0;
function tick(now) {
  if (last !== null && playing) {
    simTime += Math.min((now - last) / 1000, 0.1);
    if (simTime >= data.t[frames - 1]) { simTime = data.t[frames - 1]; setPlaying(false); }
    const f = frameAt(simTime);
    if (f !== frame) { frame = f; redraw(); }
  }
  last = now;
  controls.update();
  renderer.render(scene, camera);
  rendered += 1;
  status.dataset.frames = String(rendered);
  status.dataset.frame = String(frame);
  status.dataset.moving = String(movers.length);
  requestAnimationFrame(tick);
}
redraw();
requestAnimationFrame(tick);
