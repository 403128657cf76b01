// motiongen viewer: plays the clips served at /clips.json as 3D skeletons
// side by side (three.js). Exposes its state on <body data-*> for tests:
// data-clips (how many), data-frame (current frame of the first clip),
// data-advances (how many times the frame counter has moved on),
// data-nonblank ("true" once the canvas shows something besides background).
import * as THREE from './three.module.js';

const clips = await (await fetch('clips.json')).json();
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.setClearColor(0xf4f4f4);
document.body.prepend(renderer.domElement);
const scene = new THREE.Scene();

// Extent of every clip, to place them side by side and frame the camera.
const boxes = clips.map((c) => {
  const b = new THREE.Box3();
  const p = c.positions;
  for (let i = 0; i < p.length; i += 3) b.expandByPoint(new THREE.Vector3(p[i], p[i + 1], p[i + 2]));
  return b;
});
// Side by side by body size (a walk's travel would push them far apart).
const height = Math.max(...boxes.map((b) => b.max.y - b.min.y), 1);
const travel = Math.max(...boxes.map((b) => b.max.z - b.min.z), ...boxes.map((b) => b.max.x - b.min.x), 1);
const spacing = height * 1.5;
const colors = [0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd];
const skeletons = clips.map((c, k) => {
  const pairs = [];
  c.parents.forEach((p, j) => { if (p >= 0) pairs.push(p, j); });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(pairs.length * 3), 3));
  const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colors[k % colors.length] }));
  const center = boxes[k].getCenter(new THREE.Vector3());
  lines.position.set((k - (clips.length - 1) / 2) * spacing - center.x, -boxes[k].min.y, -center.z);
  scene.add(lines);
  const div = document.createElement('div');
  div.className = 'label';
  div.textContent = c.label;
  document.getElementById('labels').appendChild(div);
  return { clip: c, pairs, geometry };
});
const grid = new THREE.GridHelper(Math.max(spacing * clips.length, travel) * 1.5, 20, 0xbbbbbb, 0xdddddd);
scene.add(grid);
const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, height / 100, height * 100);
const distance = Math.max(height * 2.5, spacing * clips.length, travel * 0.9);
camera.position.set(distance * 0.7, height * 0.9, distance * 0.7);
camera.lookAt(0, height * 0.45, 0);

const frames = Math.max(...clips.map((c) => c.frames));
const scrub = document.getElementById('scrub');
scrub.max = String(frames - 1);
let playing = true, time = 0, last = null, shown = -1, advances = 0;
document.getElementById('play').onclick = (e) => { playing = !playing; e.target.textContent = playing ? 'pause' : 'play'; };
scrub.oninput = () => { time = Number(scrub.value) / clips[0].fps; };
document.body.dataset.clips = String(clips.length);

function pose(s, f) {
  const c = s.clip, pos = s.geometry.attributes.position.array, n = c.parents.length;
  const base = Math.min(f, c.frames - 1) * n * 3;
  for (let i = 0; i < s.pairs.length; ++i) {
    const j = s.pairs[i];
    pos[i * 3] = c.positions[base + j * 3];
    pos[i * 3 + 1] = c.positions[base + j * 3 + 1];
    pos[i * 3 + 2] = c.positions[base + j * 3 + 2];
  }
  s.geometry.attributes.position.needsUpdate = true;
}

function nonblank() {
  const gl = renderer.getContext();
  const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
  const px = new Uint8Array(w * h * 4);
  gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
  let other = 0;
  for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i] - 244) > 24 || Math.abs(px[i + 2] - 244) > 24) ++other;
  return other > 50;
}

// A 60 Hz timer drives playback (timers also run in headless browsers, where
// animation frames may not).
function tick() {
  const now = performance.now();
  const speed = Number(document.getElementById('speed').value);
  if (playing && last !== null) time += (Math.max(0, now - last) / 1000) * speed;
  last = now;
  const f = Math.floor(time * clips[0].fps) % frames;
  skeletons.forEach((s) => pose(s, f % s.clip.frames));
  renderer.render(scene, camera);
  scrub.value = String(f);
  document.getElementById('frame').textContent = `frame ${f + 1} / ${frames}`;
  document.body.dataset.frame = String(f);
  if (f !== shown) {
    if (shown >= 0) document.body.dataset.advances = String(++advances);
    shown = f;
  }
  if (document.body.dataset.nonblank !== 'true') document.body.dataset.nonblank = String(nonblank());
}
setInterval(tick, 1000 / 60);
