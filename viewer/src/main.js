// The mission replay viewer (docs/viewer.md): reads the GRIDNBV object that data/*.js filled in
// and shows one depth image's step at a time, the attributed grid in 2D and the model in 3D.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

performance.mark('gridnbv:start');  // the data scripts are parsed
const D = window.GRIDNBV;
const $ = (id) => document.getElementById(id);

function fail(msg) {
  $('status').textContent = msg;
  $('status').className = 'error';
  throw new Error(msg);
}

if (!D || !D.mission || !Array.isArray(D.steps))
  fail('gridnbv viewer: data/mission.js or data/steps.js is missing or malformed');
const M = D.mission;
const steps = D.steps;
if (steps.length === 0) fail('gridnbv viewer: the mission has no step with a map to show');

function decodeBase64(s) {
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(s);  // native (Chromium 140+)
  const bin = atob(s);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

// ---- 2D: the attributed grid, regions, doors, candidates, beams, path and robot ----


// The world box every step fits in, so the picture does not jump from step to step.
const box = { x0: Infinity, y0: Infinity, x1: -Infinity, y1: -Infinity };
for (const s of steps) {
  box.x0 = Math.min(box.x0, s.grid.x);
  box.y0 = Math.min(box.y0, s.grid.y);
  box.x1 = Math.max(box.x1, s.grid.x + s.grid.w * M.cell_m);
  box.y1 = Math.max(box.y1, s.grid.y + s.grid.h * M.cell_m);
}

const canvas2d = $('grid');
const ctx = canvas2d.getContext('2d');
const view = { scale: 1, cx: 0.5 * (box.x0 + box.x1), cy: 0.5 * (box.y0 + box.y1), zoom: 1 };

function fitView() {
  const w = canvas2d.width, h = canvas2d.height;
  const fit = Math.min(w / (box.x1 - box.x0 + 2), h / (box.y1 - box.y0 + 2));
  view.scale = fit * view.zoom;
}
const toPx = (x, y) => [
  0.5 * canvas2d.width + (x - view.cx) * view.scale,
  0.5 * canvas2d.height - (y - view.cy) * view.scale,
];

// Decoded step layers (grid colours, region tint), kept for the last few steps visited.
const layers = new Map();
function loadImage(uri) {
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => reject(new Error('gridnbv viewer: a step image does not decode'));
    img.src = uri;
  });
}
// The step's pictures are indexed PNGs whose palettes are the legend's colours and the regions'
// tints (docs/viewer.md): drawn as they are.
async function layersOf(i) {
  if (layers.has(i)) return layers.get(i);
  const s = steps[i];
  const [cells, tint] = await Promise.all([
    loadImage(s.grid.cells),
    s.regions && s.regions.labels ? loadImage(s.regions.labels) : null,
  ]);
  const out = { cells, tint };
  layers.set(i, out);
  if (layers.size > 16) layers.delete(layers.keys().next().value);
  return out;
}

const show = {
  regions: () => $('show-regions').checked,
  candidates: () => $('show-candidates').checked,
  beams: () => $('show-beams').checked,
};

function line(pts, colour, width) {
  if (pts.length < 2) return;
  ctx.strokeStyle = colour;
  ctx.lineWidth = width;
  ctx.beginPath();
  pts.forEach(([x, y], k) => {
    const [px, py] = toPx(x, y);
    k ? ctx.lineTo(px, py) : ctx.moveTo(px, py);
  });
  ctx.stroke();
}

function drawCandidates(s) {
  const lat = s.plan && s.plan.lattice;
  if (!lat) return;
  const half = 0.5 * lat.step_m * view.scale;
  for (const [x, y, q] of lat.cells) {
    const [px, py] = toPx(x, y);
    const v = Math.round(60 + (195 * q) / 255);  // quality as brightness (Fig. 1b)
    ctx.fillStyle = `rgba(${v}, ${v}, ${v}, 0.85)`;
    ctx.fillRect(px - half, py - half, 2 * half, 2 * half);
  }
}

function drawPlan(s) {
  const p = s.plan;
  if (!p) return;
  if (show.beams() && p.beams) {
    ctx.lineWidth = 1;
    for (const [a, r, kind] of p.beams) {
      if (kind === 0) continue;
      ctx.strokeStyle = kind === 1 ? 'rgba(0, 90, 255, 0.55)' : 'rgba(255, 150, 0, 0.7)';
      const [x0, y0] = toPx(p.x, p.y);
      const [x1, y1] = toPx(p.x + r * Math.cos(a), p.y + r * Math.sin(a));
      ctx.beginPath();
      ctx.moveTo(x0, y0);
      ctx.lineTo(x1, y1);
      ctx.stroke();
    }
  }
  if (p.path) line(p.path, 'rgb(0, 170, 255)', 2);
  if (p.outcome === 'view') arrow(p.x, p.y, p.heading, 'rgb(220, 0, 220)', 0.6);
}

function arrow(x, y, yaw, colour, len_m) {
  const [px, py] = toPx(x, y);
  const l = Math.max(10, len_m * view.scale);
  ctx.strokeStyle = colour;
  ctx.fillStyle = colour;
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(px, py, Math.max(3, 0.15 * view.scale), 0, 2 * Math.PI);
  ctx.fill();
  ctx.beginPath();
  ctx.moveTo(px, py);
  ctx.lineTo(px + l * Math.cos(yaw), py - l * Math.sin(yaw));
  ctx.stroke();
}

function drawDoorsAndRegions(s) {
  for (const d of s.doors || []) {
    const ax = -d.ny, ay = d.nx, h = 0.5 * d.width_m;
    line([[d.x - ax * h, d.y - ay * h], [d.x + ax * h, d.y + ay * h]],
      d.open ? 'rgb(0, 200, 0)' : 'rgb(0, 120, 0)', Math.max(2, 0.1 * view.scale));
  }
  if (!show.regions() || !s.regions) return;
  ctx.font = `${Math.max(11, Math.min(16, 0.4 * view.scale))}px sans-serif`;
  ctx.textAlign = 'center';
  for (const r of s.regions.list) {
    if (!r.label) continue;
    const [px, py] = toPx(r.x, r.y);
    ctx.fillStyle = 'rgba(255, 255, 255, 0.75)';
    const w = ctx.measureText(r.label).width + 6;
    ctx.fillRect(px - 0.5 * w, py - 9, w, 16);
    ctx.fillStyle = r.type === 'floor' ? 'rgb(120, 0, 120)' : 'rgb(0, 0, 120)';
    ctx.fillText(r.label, px, py + 3);
  }
}

function drawScaleBar() {
  const target = 0.2 * canvas2d.width / view.scale;
  const m = [0.5, 1, 2, 5, 10, 20, 50, 100].find((v) => v >= target) || 100;
  const x = 14, y = canvas2d.height - 16, l = m * view.scale;
  ctx.fillStyle = 'rgb(255, 255, 255)';
  ctx.fillRect(x, y - 3, l, 6);
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'left';
  ctx.fillText(`${m} m`, x + l + 6, y + 4);
}

let current = 0;
async function draw2d(i) {
  const s = steps[i];
  const L = await layersOf(i);
  if (i !== current) return;  // a later step was asked for meanwhile
  fitView();
  ctx.fillStyle = 'rgb(40, 40, 40)';
  ctx.fillRect(0, 0, canvas2d.width, canvas2d.height);
  ctx.imageSmoothingEnabled = false;
  const [gx, gy] = toPx(s.grid.x, s.grid.y + s.grid.h * M.cell_m);
  const gw = s.grid.w * M.cell_m * view.scale, gh = s.grid.h * M.cell_m * view.scale;
  ctx.drawImage(L.cells, gx, gy, gw, gh);
  if (L.tint && show.regions()) ctx.drawImage(L.tint, gx, gy, gw, gh);
  if (show.candidates()) drawCandidates(s);
  drawDoorsAndRegions(s);
  const path = [];
  for (let k = 0; k <= i; ++k) path.push([steps[k].pose[0], steps[k].pose[1]]);
  line(path, 'rgb(255, 60, 60)', 2);
  drawPlan(s);
  arrow(s.pose[0], s.pose[1], s.pose[2], 'rgb(255, 0, 0)', 0.5);
  drawScaleBar();
  window.gridnbvViewer.drawn2d = i;
}

// ---- 3D: the model up to the step, the path, the robot and sensor frames ----

const canvas3d = $('model');
const renderer = new THREE.WebGLRenderer({ canvas: canvas3d, antialias: true,
  preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x202428);
const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 2000);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, canvas3d);

const P = D.points;
let cloud = null, heights = null, errors = null;
if (P && P.count > 0) {
  const q = new Uint16Array(decodeBase64(P.xyz).buffer);
  
  const pos = new Float32Array(3 * P.count);
  for (let k = 0; k < 3 * P.count; ++k) pos[k] = P.min[k % 3] + q[k] * P.scale[k % 3];
  const geo = new THREE.BufferGeometry();
  geo.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geo.setAttribute('color', new THREE.BufferAttribute(new Float32Array(3 * P.count), 3));
  heights = pos;
  performance.mark('gridnbv:points-decoded');
  
  if (P.error_mm) errors = new Int8Array(decodeBase64(P.error_mm).buffer);
  cloud = new THREE.Points(geo, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false,
    vertexColors: true }));
  scene.add(cloud);
}
if (!errors) $('colour-error').disabled = true;

// Height: a rainbow from violet (low) to red (high) through HSL, written straight into the buffer.
function hue(t, out, k) {
  const h = 0.7 * (1 - Math.min(1, Math.max(0, t))) * 6, x = 1 - Math.abs((h % 2) - 1);
  const i = Math.floor(h) % 6;
  const rgb = [[1, x, 0], [x, 1, 0], [0, 1, x], [0, x, 1], [x, 0, 1], [1, 0, x]][i];
  out[k] = 0.1 + 0.85 * rgb[0], out[k + 1] = 0.1 + 0.85 * rgb[1], out[k + 2] = 0.1 + 0.85 * rgb[2];
}
function colourPoints() {
  if (!cloud) return;
  const col = cloud.geometry.getAttribute('color');
  const c = col.array;
  const byError = $('colour-error').checked && errors;
  const z0 = P.min[2], span = Math.max(0.1, Math.min(zTop - z0, 4));
  for (let k = 0; k < P.count; ++k) {
    if (byError) {
      const e = errors[k];
      if (e === -128) c[3 * k] = c[3 * k + 1] = c[3 * k + 2] = 0.5;  // no surface near
      else {
        const t = Math.max(-1, Math.min(1, e / 100));  // -10 .. +10 cm
        c[3 * k] = t < 0 ? 1 + t : 1, c[3 * k + 1] = 1 - Math.abs(t), c[3 * k + 2] = t > 0 ? 1 - t : 1;
      }
    } else hue((heights[3 * k + 2] - z0) / span, c, 3 * k);
  }
  col.needsUpdate = true;
  $('colour-note').textContent = byError ?
    'signed error: blue -10 cm, white 0, red +10 cm, grey: no surface near' :
    'height: violet low, red high';
}

// Points above the cut are hidden (the ceiling would hide the rooms from above).
const zTop = P && P.count > 0 ? P.min[2] + 65535 * P.scale[2] : 3;
const cutPlane = new THREE.Plane(new THREE.Vector3(0, 0, -1), 0);
if (cloud) cloud.material.clippingPlanes = [cutPlane];
renderer.localClippingEnabled = true;
function setCut() {
  const z0 = P && P.count > 0 ? P.min[2] : 0;
  const f = Number($('cut').value) / 100;
  cutPlane.constant = z0 + f * (zTop - z0) + 1e-3;
  $('cut-note').textContent = `${cutPlane.constant.toFixed(1)} m`;
  render3d();
}
colourPoints();
performance.mark('gridnbv:points-coloured');

const pathGeo = new THREE.BufferGeometry();
const pathLine = new THREE.Line(pathGeo, new THREE.LineBasicMaterial({ color: 0xff4040 }));
scene.add(pathLine);
const robot = new THREE.Group();
const body = new THREE.Mesh(new THREE.CylinderGeometry(M.robot_radius_m, M.robot_radius_m, 0.3, 24),
  new THREE.MeshBasicMaterial({ color: 0xcc3333, transparent: true, opacity: 0.6 }));
body.rotation.x = Math.PI / 2;
body.position.z = 0.15;
robot.add(body);
robot.add(new THREE.AxesHelper(0.6));  // base_link: x red, y green, z blue
const sensor = new THREE.AxesHelper(0.35);  // the sensor frame
const Ts = M.T_base_sensor;  // row-major 4x4
sensor.matrixAutoUpdate = false;
sensor.matrix.set(...Ts);
robot.add(sensor);
scene.add(robot);

function draw3d(i) {
  const s = steps[i];
  if (cloud) cloud.geometry.setDrawRange(0, P.per_image[Math.min(s.image, P.per_image.length) - 1]);
  const pts = [];
  for (let k = 0; k <= i; ++k) pts.push(steps[k].pose[0], steps[k].pose[1], 0.03);
  pathGeo.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
  robot.position.set(s.pose[0], s.pose[1], 0);
  robot.rotation.z = s.pose[2];
  render3d();
}
let renderQueued = false;
function render3d() {  // at most one frame per animation frame
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => {
    renderQueued = false;
    renderer.render(scene, camera);
    window.gridnbvViewer.frames3d += 1;
  });
}
controls.addEventListener('change', render3d);

function placeCamera() {  // the whole model (or the grid's box) in view, from the south-west
  const lo = P && P.count > 0 ? P.min : [box.x0, box.y0, 0];
  const hi = P && P.count > 0 ? [0, 1, 2].map((k) => P.min[k] + 65535 * P.scale[k]) :
    [box.x1, box.y1, 3];
  const c = new THREE.Vector3(0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), lo[2]);
  const r = 0.5 * Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const d = r / Math.sin(THREE.MathUtils.degToRad(0.5 * camera.fov)) / Math.min(1, camera.aspect);
  camera.position.copy(c).add(new THREE.Vector3(-0.35, -0.6, 0.72).normalize().multiplyScalar(d));
  camera.far = 4 * d + 10;
  camera.updateProjectionMatrix();
  controls.target.copy(c);
  controls.update();
}

// ---- the step controls ----

const slider = $('slider');
slider.max = steps.length - 1;
function setStep(i) {
  i = Math.max(0, Math.min(steps.length - 1, i | 0));
  current = i;
  slider.value = i;
  const s = steps[i];
  $('step').textContent = `image ${s.image} / ${M.images}`;
  $('mode').textContent = s.mode;
  $('header').textContent = s.header;
  $('note').textContent = s.plan && s.plan.note ? s.plan.note : '';
  window.gridnbvViewer.step = i;
  draw3d(i);
  return draw2d(i).catch((e) => fail(e.message));
}

let timer = null;
function play(on) {
  if (timer) clearInterval(timer), timer = null;
  $('play').textContent = on ? 'pause' : 'play';
  if (!on) return;
  if (current >= steps.length - 1) setStep(0);
  timer = setInterval(() => {
    if (current >= steps.length - 1) return play(false);
    setStep(current + 1);
  }, 1000 / Number($('speed').value));
}

slider.addEventListener('input', () => setStep(Number(slider.value)));
$('prev').addEventListener('click', () => setStep(current - 1));
$('next').addEventListener('click', () => setStep(current + 1));
$('last').addEventListener('click', () => setStep(steps.length - 1));
$('play').addEventListener('click', () => play(!timer));
for (const id of ['show-regions', 'show-candidates', 'show-beams'])
  $(id).addEventListener('change', () => setStep(current));
for (const id of ['colour-height', 'colour-error'])
  $(id).addEventListener('change', () => (colourPoints(), render3d()));
canvas2d.addEventListener('wheel', (e) => {
  e.preventDefault();
  view.zoom = Math.max(0.5, Math.min(20, view.zoom * (e.deltaY < 0 ? 1.2 : 1 / 1.2)));
  setStep(current);
}, { passive: false });
window.addEventListener('keydown', (e) => {
  if (e.key === 'ArrowRight') setStep(current + 1);
  else if (e.key === 'ArrowLeft') setStep(current - 1);
  else if (e.key === ' ') play(!timer), e.preventDefault();
});

function resize() {
  for (const c of [canvas2d, canvas3d]) {
    c.width = Math.max(200, c.clientWidth);
    c.height = Math.max(200, c.clientHeight);
  }
  renderer.setSize(canvas3d.width, canvas3d.height, false);
  camera.aspect = canvas3d.width / canvas3d.height;
  camera.updateProjectionMatrix();
  setStep(current);
}
window.addEventListener('resize', resize);

window.gridnbvViewer = { steps: steps.length, step: 0, drawn2d: -1, frames3d: 0, setStep,
  ready: false };
$('title').textContent = `${M.world_name}: ${M.images} images, ${M.planner}` +
  (M.finish_reason ? ` (${M.finish_reason})` : '');
$('points-note').textContent = P ? `${P.count.toLocaleString('en')} model points` +
  (P.thinned_from > P.count ? ` (of ${P.thinned_from.toLocaleString('en')} at ` +
  `${(100 * P.voxel_m).toFixed(0)} cm)` : ` (${(100 * P.voxel_m).toFixed(0)} cm)`) : 'no model';
$('cut').addEventListener('input', setCut);
resize();
placeCamera();
setCut();
setStep(0).then(() => new Promise((r) => requestAnimationFrame(r))).then(() => {
  performance.mark('gridnbv:ready');
  window.gridnbvViewer.ready = true;
  $('status').textContent = '';
});
