#!/usr/bin/env node
// Writes a FAKE pvhpose-view scene (window.PVHPOSE_SCENE) for developing and testing
// the viewer without the Rust side.
//
//   node dev/make_fake.js                       -> dev/data.js, dev/meshes/, dev/mattes/
//   node dev/make_fake.js --frames 10000 --people 4 --out /tmp/big
//                                               -> /tmp/big/data.js (no meshes, no images)
//
// The default scene: 4 cameras on a 4 m ring at 2.5 m height looking at (0,0,1), z up,
// 120 frames at 30 fps (frame numbers 100..219), 2 people walking in circles (person 2
// leaves for indices 50..59), a truth for person 1 (absent for indices 30..34), per-joint
// errors, engine seconds (NaN for a few frames), mattes for indices 10 and 11, and one
// mesh (an ellipsoid, labels "x4" and "pvh") for index 10, track 1.
'use strict';
const fs = require('fs');
const path = require('path');
const { PNG } = require('pngjs');

const args = process.argv.slice(2);
function arg(name, def) {
  const i = args.indexOf('--' + name);
  return i >= 0 && i + 1 < args.length ? args[i + 1] : def;
}
const big = args.includes('--frames') || args.includes('--people');
const N = parseInt(arg('frames', '120'), 10);
const NP = parseInt(arg('people', '2'), 10);
const OUT = path.resolve(arg('out', path.join(__dirname)));
const WITH_EXTRAS = !big || args.includes('--extras');

// Deterministic RNG (mulberry32) and a normal deviate.
let seed = 12345;
function rand() {
  seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}
function gauss() {
  const u = Math.max(rand(), 1e-12), v = rand();
  return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
}

const JOINTS = [
  'pelvis', 'spine', 'chest', 'neck', 'head', 'head_top',
  'l_clavicle', 'l_shoulder', 'l_elbow', 'l_wrist', 'l_hand', 'l_hand_tip',
  'r_clavicle', 'r_shoulder', 'r_elbow', 'r_wrist', 'r_hand', 'r_hand_tip',
  'l_hip', 'l_knee', 'l_ankle', 'l_toe', 'r_hip', 'r_knee', 'r_ankle', 'r_toe',
];
const PARENTS = [-1, 0, 1, 2, 3, 4, 2, 6, 7, 8, 9, 10, 2, 12, 13, 14, 15, 16, 0, 18, 19, 20, 0, 22, 23, 24];
const BONES = [];
for (let j = 1; j < PARENTS.length; j++) BONES.push([PARENTS[j], j]);
const J = JOINTS.length;

// Rest pose in a body frame: x forward, y left, z up (metres).
const REST = [
  [0, 0, 0.95], [0, 0, 1.10], [0, 0, 1.30], [0, 0, 1.50], [0.02, 0, 1.60], [0.01, 0, 1.77],
  [0, 0.05, 1.45], [0, 0.18, 1.45], [0, 0.21, 1.17], [0, 0.23, 0.93], [0.01, 0.235, 0.86], [0.02, 0.235, 0.78],
  [0, -0.05, 1.45], [0, -0.18, 1.45], [0, -0.21, 1.17], [0, -0.23, 0.93], [0.01, -0.235, 0.86], [0.02, -0.235, 0.78],
  [0, 0.10, 0.92], [0.02, 0.11, 0.50], [0, 0.11, 0.09], [0.15, 0.11, 0.02],
  [0, -0.10, 0.92], [0.02, -0.11, 0.50], [0, -0.11, 0.09], [0.15, -0.11, 0.02],
];

// Rotates point p about the body-frame y axis through pivot by angle a (swing forward/back).
function swing(p, pivot, a) {
  const dx = p[0] - pivot[0], dz = p[2] - pivot[2];
  const c = Math.cos(a), s = Math.sin(a);
  return [pivot[0] + c * dx - s * dz, p[1], pivot[2] + s * dx + c * dz];
}

// A walking pose at phase ph, placed at (px,py) heading along angle yaw.
function pose(ph, px, py, yaw) {
  const P = REST.map((p) => p.slice());
  const legA = 0.45 * Math.sin(ph), armA = -0.35 * Math.sin(ph);
  const groups = [
    { pivot: 18, joints: [19, 20, 21], a: -legA },
    { pivot: 22, joints: [23, 24, 25], a: legA },
    { pivot: 7, joints: [8, 9, 10, 11], a: -armA },
    { pivot: 13, joints: [14, 15, 16, 17], a: armA },
  ];
  for (const g of groups) for (const j of g.joints) P[j] = swing(REST[j], REST[g.pivot], g.a);
  // knees bend a little on the forward swing
  const bob = 0.02 * Math.cos(2 * ph);
  const c = Math.cos(yaw), s = Math.sin(yaw);
  return P.map(([x, y, z]) => [px + c * x - s * y, py + s * x + c * y, z + bob]);
}

// Cameras: a ring of radius 4 m at height 2.5 m, looking at (0,0,1); OpenCV convention.
function lookAt(C, target, up) {
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = (a) => { const n = Math.hypot(a[0], a[1], a[2]); return [a[0] / n, a[1] / n, a[2] / n]; };
  const z = norm(sub(target, C));
  const x = norm(cross(z, up));
  const y = cross(z, x);
  const R = [...x, ...y, ...z];
  const t = [0, 1, 2].map((r) => -(R[3 * r] * C[0] + R[3 * r + 1] * C[1] + R[3 * r + 2] * C[2]));
  return { R, t };
}
const NC = 4;
const cameras = [];
for (let c = 0; c < NC; c++) {
  const a = (2 * Math.PI * c) / NC + 0.3;
  const C = [4 * Math.cos(a), 4 * Math.sin(a), 2.5];
  const { R, t } = lookAt(C, [0, 0, 1], [0, 0, 1]);
  cameras.push({
    name: 'cam' + c, width: 640, height: 480, fx: 520 + 10 * c, fy: 522 + 10 * c, cx: 318 + c, cy: 242 - c, skew: 0,
    dist: [-0.12, 0.03, 0.001, -0.0008, 0.0], R, t,
  });
}

// Frames.
const frameIds = new Uint32Array(N);
for (let i = 0; i < N; i++) frameIds[i] = 100 + i;
const seconds = new Float32Array(N);
for (let i = 0; i < N; i++) seconds[i] = i % 37 === 5 ? NaN : 0.018 + 0.012 * rand();

const offsets = new Uint32Array(N + 1);
const track = [], joints = [], quality = [];
const truth = new Float32Array(N * J * 3).fill(NaN);
const errMm = new Float32Array(N * J).fill(NaN);
const truePoses = []; // truth of person 1 per frame (for mattes / mesh)
for (let i = 0; i < N; i++) {
  offsets[i] = track.length;
  const t = i / 30;
  for (let p = 0; p < NP; p++) {
    if (!big && p === 1 && i >= 50 && i < 60) continue; // person 2 leaves for a while
    if (big && p >= 2 && (Math.floor(i / 500) + p) % 7 === 0) continue; // some gaps
    const dir = p % 2 === 0 ? 1 : -1;
    const rad = 0.6 + 0.5 * p;
    const w = (dir * 0.9) / rad; // angular speed (rad/s) for ~0.9 m/s
    const ang = w * t + p * 1.7;
    const px = rad * Math.cos(ang), py = rad * Math.sin(ang);
    const yaw = ang + dir * Math.PI / 2;
    const tp = pose(t * 2 * Math.PI * 0.9 + p, px, py, yaw);
    // the track of person p: p+1, except that in big scenes person 4 changes track id
    // every 2,000 frames (re-identification)
    const tr = big && p === 3 ? 4 + 8 * Math.floor(i / 2000) : p + 1;
    track.push(tr);
    quality.push(i % 23 === 7 ? NaN : 0.6 + 0.4 * rand());
    const noise = p === 0 ? 0.02 : 0.01;
    let jj = [];
    for (let j = 0; j < J; j++) {
      const e = [tp[j][0] + noise * gauss(), tp[j][1] + noise * gauss(), tp[j][2] + noise * gauss()];
      jj.push(e);
      joints.push(e[0], e[1], e[2]);
    }
    if (p === 0) {
      truePoses[i] = tp;
      if (!(i >= 30 && i < 35)) {
        for (let j = 0; j < J; j++) {
          for (let k = 0; k < 3; k++) truth[(i * J + j) * 3 + k] = tp[j][k];
          errMm[i * J + j] = 1000 * Math.hypot(jj[j][0] - tp[j][0], jj[j][1] - tp[j][1], jj[j][2] - tp[j][2]);
        }
      }
    }
  }
}
offsets[N] = track.length;

const b64 = (a) => Buffer.from(a.buffer, a.byteOffset, a.byteLength).toString('base64');

const scene = {
  format: 'pvhpose-view 1',
  title: big ? `pvhpose fake: ${N} frames, ${NP} people` : 'pvhpose demo: fake scene (4 cameras, 2 people)',
  source: 'demo',
  fps: 30,
  up: [0, 0, 1],
  joint_names: JOINTS,
  bones: BONES,
  cameras,
  images: WITH_EXTRAS ? { base: './', pattern: 'mattes/{camera}/{frame:06}.png', kind: 'matte', frames: [110, 111] } : null,
  frames: N,
  frame_ids: b64(frameIds),
  seconds: b64(seconds),
  people: {
    offsets: b64(offsets),
    track: b64(new Uint32Array(track)),
    joints: b64(new Float32Array(joints)),
    quality: b64(new Float32Array(quality)),
  },
  truth: { joints: b64(truth) },
  error_mm: b64(errMm),
  meshes: WITH_EXTRAS
    ? [
        { frame: 10, track: 1, label: 'x4', script: 'meshes/f000010_t1_x4.js' },
        { frame: 10, track: 1, label: 'pvh', script: 'meshes/f000010_t1_pvh.js' },
      ]
    : [],
};

fs.mkdirSync(OUT, { recursive: true });
const json = JSON.stringify(scene);
fs.writeFileSync(path.join(OUT, 'data.js'), '// FAKE scene written by viewer/dev/make_fake.js\nwindow.PVHPOSE_SCENE = ' + json + ';\n');
console.log(`wrote ${path.join(OUT, 'data.js')} (${json.length} bytes, ${N} frames, ${offsets[N]} people entries)`);

if (WITH_EXTRAS) {
  // An icosphere, subdivided s times, stretched into an ellipsoid around person 1 at index 10.
  function icosphere(s) {
    const t = (1 + Math.sqrt(5)) / 2;
    let v = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t], [0, -1, -t], [0, 1, -t],
      [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]].map(([x, y, z]) => { const n = Math.hypot(x, y, z); return [x / n, y / n, z / n]; });
    let f = [[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9], [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8],
      [3, 9, 4], [3, 4, 2], [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10], [8, 6, 7], [9, 8, 1]];
    for (let k = 0; k < s; k++) {
      const cache = new Map(), nf = [];
      const mid = (a, b) => {
        const key = a < b ? a + ',' + b : b + ',' + a;
        if (cache.has(key)) return cache.get(key);
        const m = [(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2];
        const n = Math.hypot(...m);
        v.push([m[0] / n, m[1] / n, m[2] / n]);
        cache.set(key, v.length - 1);
        return v.length - 1;
      };
      for (const [a, b, c] of f) {
        const ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        nf.push([a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]);
      }
      f = nf;
    }
    return { v, f };
  }
  const tp = truePoses[10];
  const cx = (tp[0][0] + tp[3][0]) / 2, cy = (tp[0][1] + tp[3][1]) / 2;
  fs.mkdirSync(path.join(OUT, 'meshes'), { recursive: true });
  for (const [label, sub, sx] of [['x4', 2, 0.22], ['pvh', 3, 0.26]]) {
    const { v, f } = icosphere(sub);
    const pos = new Float32Array(v.length * 3);
    v.forEach(([x, y, z], k) => { pos[3 * k] = cx + sx * x; pos[3 * k + 1] = cy + sx * y; pos[3 * k + 2] = 0.9 + 0.9 * z; });
    const idx = new Uint32Array(f.flat());
    const rel = `meshes/f000010_t1_${label}.js`;
    fs.writeFileSync(path.join(OUT, rel),
      `// FAKE mesh written by viewer/dev/make_fake.js\nwindow.PVHPOSE_MESH(${JSON.stringify(rel)}, ${JSON.stringify({ positions: b64(pos), indices: b64(idx) })});\n`);
    console.log(`wrote ${rel} (${v.length} vertices, ${f.length} triangles)`);
  }

  // Mattes for indices 10 and 11: the true person 1 and person 2 drawn as fat discs.
  function project(cam, X) {
    const R = cam.R, t = cam.t;
    const xc = R[0] * X[0] + R[1] * X[1] + R[2] * X[2] + t[0];
    const yc = R[3] * X[0] + R[4] * X[1] + R[5] * X[2] + t[1];
    const zc = R[6] * X[0] + R[7] * X[1] + R[8] * X[2] + t[2];
    const x = xc / zc, y = yc / zc, r2 = x * x + y * y;
    const [k1, k2, p1, p2, k3] = cam.dist;
    const rad = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
    const xd = x * rad + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
    const yd = y * rad + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
    return [cam.fx * xd + cam.skew * yd + cam.cx, cam.fy * yd + cam.cy, zc];
  }
  for (const i of [10, 11]) {
    for (const cam of cameras) {
      const png = new PNG({ width: cam.width, height: cam.height, colorType: 0, inputColorType: 0, bitDepth: 8 });
      png.data = Buffer.alloc(cam.width * cam.height, 0);
      for (let p = 0; p < 2; p++) {
        const base = (offsets[i] + p) * J * 3;
        const pts = [];
        for (let j = 0; j < J; j++) pts.push(project(cam, [joints[base + 3 * j], joints[base + 3 * j + 1], joints[base + 3 * j + 2]]));
        const disc = (u, v, r) => {
          for (let yy = Math.max(0, Math.floor(v - r)); yy <= Math.min(cam.height - 1, Math.ceil(v + r)); yy++)
            for (let xx = Math.max(0, Math.floor(u - r)); xx <= Math.min(cam.width - 1, Math.ceil(u + r)); xx++)
              if ((xx - u) ** 2 + (yy - v) ** 2 <= r * r) png.data[yy * cam.width + xx] = 255;
        };
        for (const [a, b] of BONES) {
          const A = pts[a], B = pts[b];
          const r = 0.07 * cam.fx / ((A[2] + B[2]) / 2);
          const n = Math.ceil(Math.hypot(B[0] - A[0], B[1] - A[1]) / 2) + 1;
          for (let k = 0; k <= n; k++) disc(A[0] + (B[0] - A[0]) * k / n, A[1] + (B[1] - A[1]) * k / n, r);
        }
      }
      const dir = path.join(OUT, 'mattes', cam.name);
      fs.mkdirSync(dir, { recursive: true });
      fs.writeFileSync(path.join(dir, String(frameIds[i]).padStart(6, '0') + '.png'), PNG.sync.write(png, { colorType: 0, inputColorType: 0 }));
    }
  }
  console.log('wrote mattes for frames', frameIds[10], frameIds[11]);
}
