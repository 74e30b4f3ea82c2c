// pvhpose viewer: shows a window.PVHPOSE_SCENE (written by the Rust CLI into data.js) in 3D.
// Bundled by esbuild into one classic IIFE script (dist/pvhpose-viewer.js) so that the page
// works opened from file:// (module scripts do not load there).
import {
  BufferAttribute, BufferGeometry, Color, CylinderGeometry, DirectionalLight, DoubleSide, DynamicDrawUsage,
  Float32BufferAttribute, HemisphereLight, LineBasicMaterial, LineSegments, Matrix4, Mesh, MeshBasicMaterial,
  MeshLambertMaterial, PerspectiveCamera, Raycaster, Scene, SphereGeometry, Vector2, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';

// ---------------------------------------------------------------------------------------
// Constants and small helpers
// ---------------------------------------------------------------------------------------

/** Track colours: colour = PALETTE[track % 8] (sRGB hex). */
const PALETTE = [0xff3b3b, 0xffd21f, 0x2ee860, 0x1fd5ff, 0x4f6bff, 0xff3fd0, 0xff8a1f, 0xa55bff];
const TRUTH_COLOR = 0xffffff;
const JOINT_R = 0.03, BONE_R = 0.015, TRUTH_JOINT_R = 0.018, TRUTH_BONE_R = 0.008;
const FRUSTUM_DEPTH = 0.4;
const FRUSTUM_COLOR = 0x8fa3bf, FRUSTUM_SEL_COLOR = 0xffd75e;
const MESH_COLOR = 0xc8cbd0;
const MESH_CACHE_MAX = 96;

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const hex = (c) => '#' + c.toString(16).padStart(6, '0');
const rgb = (c) => [(c >> 16) & 255, (c >> 8) & 255, c & 255];
const trackColor = (tr) => PALETTE[tr % PALETTE.length];
const fmt = (x, d) => (Number.isFinite(x) ? x.toFixed(d) : '–');
const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);

function fail(msg) {
  console.error('pvhpose viewer: ' + msg);
  const st = $('status');
  st.textContent = msg;
  st.className = 'bad';
}

/** Decodes a base64 little-endian typed array; checks its length when `len` is given. */
function decode(s, Type, name, len) {
  if (typeof s !== 'string') throw new Error(`${name}: expected a base64 string`);
  const bin = atob(s);
  const n = bin.length;
  if (n % Type.BYTES_PER_ELEMENT !== 0) throw new Error(`${name}: ${n} bytes is not a whole number of values`);
  const u8 = new Uint8Array(n);
  for (let i = 0; i < n; i++) u8[i] = bin.charCodeAt(i);
  const a = new Type(u8.buffer);
  if (len !== undefined && a.length !== len) throw new Error(`${name}: expected ${len} values, found ${a.length}`);
  return a;
}

// ---------------------------------------------------------------------------------------
// The scene data
// ---------------------------------------------------------------------------------------

function loadScene(S) {
  if (!S || typeof S !== 'object') throw new Error('no scene: data.js did not define window.PVHPOSE_SCENE');
  if (typeof S.format !== 'string' || !S.format.startsWith('pvhpose-view ')) throw new Error(`unknown format ${JSON.stringify(S.format)}`);
  const names = Array.isArray(S.joint_names) ? S.joint_names.map(String) : [];
  const J = names.length;
  if (J === 0) throw new Error('joint_names is empty');
  const N = S.frames | 0;
  if (!(N >= 1)) throw new Error('the scene has no frames');
  const bones = (S.bones || []).filter((b) => Array.isArray(b) && b[0] >= 0 && b[0] < J && b[1] >= 0 && b[1] < J);
  const pe = S.people || {};
  const offsets = decode(pe.offsets, Uint32Array, 'people.offsets', N + 1);
  const P = offsets[N];
  for (let i = 0; i < N; i++) if (offsets[i + 1] < offsets[i]) throw new Error('people.offsets is not monotonic');
  const d = {
    title: String(S.title || 'pvhpose'),
    source: String(S.source || ''),
    fps: Number(S.fps) > 0 ? Number(S.fps) : 30,
    up: new Vector3().fromArray(Array.isArray(S.up) && S.up.length === 3 ? S.up : [0, 0, 1]),
    names, J, N, bones,
    cameras: [],
    images: S.images || null,
    frameIds: decode(S.frame_ids, Uint32Array, 'frame_ids', N),
    seconds: S.seconds ? decode(S.seconds, Float32Array, 'seconds', N) : null,
    offsets, P,
    track: decode(pe.track, Uint32Array, 'people.track', P),
    joints: decode(pe.joints, Float32Array, 'people.joints', P * J * 3),
    quality: pe.quality ? decode(pe.quality, Float32Array, 'people.quality', P) : null,
    truth: S.truth && S.truth.joints ? decode(S.truth.joints, Float32Array, 'truth.joints', N * J * 3) : null,
    errMm: S.error_mm ? decode(S.error_mm, Float32Array, 'error_mm', N * J) : null,
    meshes: Array.isArray(S.meshes) ? S.meshes : [],
    maxPeople: 0,
  };
  if (d.up.lengthSq() < 1e-12) d.up.set(0, 0, 1);
  d.up.normalize();
  for (let i = 0; i < N; i++) d.maxPeople = Math.max(d.maxPeople, offsets[i + 1] - offsets[i]);
  for (const c of S.cameras || []) {
    const R = c.R, t = c.t;
    if (!Array.isArray(R) || R.length !== 9 || !Array.isArray(t) || t.length !== 3) throw new Error(`camera ${c.name}: R must have 9 numbers and t 3`);
    const dist = [0, 0, 0, 0, 0];
    (c.dist || []).slice(0, 5).forEach((v, k) => { dist[k] = Number(v) || 0; });
    // C = -R^T t
    const C = new Vector3(
      -(R[0] * t[0] + R[3] * t[1] + R[6] * t[2]),
      -(R[1] * t[0] + R[4] * t[1] + R[7] * t[2]),
      -(R[2] * t[0] + R[5] * t[1] + R[8] * t[2]));
    d.cameras.push({
      name: String(c.name), width: +c.width, height: +c.height, fx: +c.fx, fy: +c.fy, cx: +c.cx, cy: +c.cy,
      skew: +c.skew || 0, dist, R: R.map(Number), t: t.map(Number), C,
    });
  }
  if (d.images) {
    const im = d.images;
    d.imageFrames = im.frames === 'all' ? null : new Set((Array.isArray(im.frames) ? im.frames : []).map(Number));
    let base = String(im.base || '');
    if (location.protocol.startsWith('http') && base.startsWith('file://')) base = '/input/';
    d.imageBase = base;
  }
  return d;
}

/** Camera point (pixel, depth) to world: X = R^T (Xc - t). */
function unproject(cam, u, v, depth, out) {
  const y = (v - cam.cy) / cam.fy;
  const x = (u - cam.cx - cam.skew * y) / cam.fx;
  const xc = x * depth - cam.t[0], yc = y * depth - cam.t[1], zc = depth - cam.t[2];
  const R = cam.R;
  return out.set(R[0] * xc + R[3] * yc + R[6] * zc, R[1] * xc + R[4] * yc + R[7] * zc, R[2] * xc + R[5] * yc + R[8] * zc);
}

/** World point to pixel with the full OpenCV model (k1 k2 p1 p2 k3); false behind the camera. */
function projectCV(cam, X, Y, Z, out) {
  const R = cam.R, t = cam.t;
  const xc = R[0] * X + R[1] * Y + R[2] * Z + t[0];
  const yc = R[3] * X + R[4] * Y + R[5] * Z + t[1];
  const zc = R[6] * X + R[7] * Y + R[8] * Z + t[2];
  if (!(zc > 1e-6)) return false;
  const x = xc / zc, y = yc / zc, r2 = x * x + y * y;
  const [k1, k2, p1, p2, k3] = cam.dist;
  const radial = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
  const xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
  const yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
  out[0] = cam.fx * xd + cam.skew * yd + cam.cx;
  out[1] = cam.fy * yd + cam.cy;
  return Number.isFinite(out[0]) && Number.isFinite(out[1]);
}

function imageUrl(d, cam, frameId) {
  if (!d.images) return null;
  if (d.imageFrames && !d.imageFrames.has(frameId)) return null;
  const pat = String(d.images.pattern || '');
  const rel = pat
    .replace(/\{camera\}/g, cam.name)
    .replace(/\{frame(?::0?(\d+))?\}/g, (m, w) => (w ? String(frameId).padStart(+w, '0') : String(frameId)));
  return d.imageBase + rel;
}

// ---------------------------------------------------------------------------------------
// The viewer
// ---------------------------------------------------------------------------------------

const view = $('view');
const probeWanted = params.get('probe') === '1' || params.get('probe') === 'true';
let D = null;
try {
  D = loadScene(window.PVHPOSE_SCENE);
} catch (e) {
  fail(e.message);
}

// ?size=WxH fixes the canvas size in CSS px (else it fills #view, and follows it unless ?probe=1).
const fixedSize = /^(\d+)x(\d+)$/.exec(params.get('size') || '');
function viewSize() {
  if (fixedSize) return [Math.max(1, +fixedSize[1]), Math.max(1, +fixedSize[2])];
  return [Math.max(1, view.clientWidth), Math.max(1, view.clientHeight)];
}
let renderer;
try {
  renderer = new WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
} catch (e) {
  fail('WebGL is not available: ' + e.message);
  if (probeWanted) {
    $('probe').textContent = JSON.stringify({ frame: 0, frame_id: null, view_projection: null, canvas: null,
      load_ms: performance.now(), people: [], errors: (window.__pvhErrors || []).slice(), warnings: (window.__pvhWarnings || []).slice() });
  }
  throw e;
}
renderer.setPixelRatio(1);
renderer.setClearColor(0x14161b, 1);
renderer.setSize(...viewSize());
view.insertBefore(renderer.domElement, view.firstChild);
const canvas = renderer.domElement;

const labelRenderer = new CSS2DRenderer();
labelRenderer.setSize(...viewSize());
labelRenderer.domElement.id = 'labels';
view.insertBefore(labelRenderer.domElement, canvas.nextSibling);

const scene = new Scene();
const camera = new PerspectiveCamera(45, canvas.width / canvas.height, 0.05, 1000);
const up = D ? D.up.clone() : new Vector3(0, 0, 1);
camera.up.copy(up);
const controls = new OrbitControls(camera, canvas);
controls.enableDamping = false;
controls.screenSpacePanning = true;

const state = { frame: 0, playing: false, selCam: -1, meshLabel: 'off', ready: false, loadMs: NaN };

// Lights (for the meshes only; skeletons are unlit MeshBasicMaterial).
{
  const hemi = new HemisphereLight(0xffffff, 0x3a3f48, 1.6);
  hemi.position.copy(up);
  scene.add(hemi);
  const sun = new DirectionalLight(0xffffff, 1.8);
  const side = Math.abs(up.x) < 0.9 ? new Vector3(1, 0, 0) : new Vector3(0, 1, 0);
  sun.position.copy(up).multiplyScalar(3).addScaledVector(side, 1.5).addScaledVector(new Vector3().crossVectors(up, side), 1);
  scene.add(sun);
}

// Lines: the floor grid (through the origin, perpendicular to up), the world axes (1 m: x red,
// y green, z blue) and every camera's frustum, all in ONE LineSegments draw (vertex colours;
// SwiftShader, the software WebGL of headless Chromium, pays dearly per draw call).
const linePos = [], lineCol = [];
const tmpColor = new Color();
function addLine(a, b, hexColor) {
  tmpColor.setHex(hexColor);
  linePos.push(a.x, a.y, a.z, b.x, b.y, b.z);
  lineCol.push(tmpColor.r, tmpColor.g, tmpColor.b, tmpColor.r, tmpColor.g, tmpColor.b);
}
if (D) {
  let ext = 2;
  const h = new Vector3();
  for (const c of D.cameras) {
    h.copy(c.C).addScaledVector(up, -c.C.dot(up));
    ext = Math.max(ext, h.length());
  }
  const half = Math.ceil(ext + 1);
  // the grid's in-plane axes: world x (or y) projected onto the floor, and up × that
  const g1 = Math.abs(up.x) < 0.9 ? new Vector3(1, 0, 0) : new Vector3(0, 1, 0);
  g1.addScaledVector(up, -g1.dot(up)).normalize();
  const g2 = new Vector3().crossVectors(up, g1);
  const pa = new Vector3(), pb = new Vector3();
  // a line at offset k along `across`, running along `along` from -half to half; the centre
  // lines leave out the metre that a world axis covers (no z-fighting with the axes)
  const gridLine = (across, along, k) => {
    let cut = null;
    if (k === 0) {
      for (const e of [new Vector3(1, 0, 0), new Vector3(0, 1, 0), new Vector3(0, 0, 1)]) {
        const d = e.dot(along);
        if (Math.abs(d) > 0.999) cut = [Math.min(0, Math.sign(d)), Math.max(0, Math.sign(d))];
      }
    }
    const pieces = cut ? [[-half, cut[0]], [cut[1], half]] : [[-half, half]];
    for (const [s0, s1] of pieces) {
      addLine(pa.copy(across).multiplyScalar(k).addScaledVector(along, s0), pb.copy(across).multiplyScalar(k).addScaledVector(along, s1),
        k === 0 ? 0x5a6270 : 0x30353e);
    }
  };
  for (let k = -half; k <= half; k++) {
    gridLine(g1, g2, k);
    gridLine(g2, g1, k);
  }
}
{
  const o = new Vector3();
  addLine(o, new Vector3(1, 0, 0), 0xff0000);
  addLine(o, new Vector3(0, 1, 0), 0x00ff00);
  addLine(o, new Vector3(0, 0, 1), 0x0000ff);
}

// Cameras: frusta (in the line buffer), labels, picking meshes.
const frusta = []; // per camera: [first, count] vertices in the line buffer
const pickMeshes = [];
if (D) {
  const v = new Vector3();
  const pickMat = new MeshBasicMaterial({ visible: false, side: DoubleSide });
  D.cameras.forEach((cam, ci) => {
    const w = cam.width, h = cam.height;
    const pts = [cam.C.clone()];
    for (const [u, vv] of [[0, 0], [w, 0], [w, h], [0, h], [0.38 * w, 0], [0.62 * w, 0], [0.5 * w, -0.16 * h]]) {
      pts.push(unproject(cam, u, vv, FRUSTUM_DEPTH, v).clone());
    }
    // 0 = centre, 1..4 = corners (tl, tr, br, bl), 5..7 = the "up" triangle over the top edge
    const seg = [0, 1, 0, 2, 0, 3, 0, 4, 1, 2, 2, 3, 3, 4, 4, 1, 5, 7, 7, 6];
    const first = linePos.length / 3;
    for (let k = 0; k < seg.length; k += 2) addLine(pts[seg[k]], pts[seg[k + 1]], FRUSTUM_COLOR);
    frusta.push([first, seg.length]);
    const pg = new BufferGeometry();
    const pp = [];
    for (let k = 0; k < 5; k++) pp.push(pts[k].x, pts[k].y, pts[k].z);
    pg.setAttribute('position', new Float32BufferAttribute(pp, 3));
    pg.setIndex([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1, 1, 2, 3, 1, 3, 4]);
    const pick = new Mesh(pg, pickMat);
    pick.userData.cam = ci;
    scene.add(pick);
    pickMeshes.push(pick);
    const el = document.createElement('div');
    el.className = 'camlabel';
    el.textContent = cam.name;
    el.title = `${cam.name}: ${w}×${h}, fx ${fmt(cam.fx, 1)}`;
    el.addEventListener('click', (e) => { e.stopPropagation(); openPanel(ci); });
    const label = new CSS2DObject(el);
    label.position.copy(cam.C);
    label.center.set(0.5, 1.25);
    scene.add(label);
    cam.labelEl = el;
  });
}
const lineGeo = new BufferGeometry();
lineGeo.setAttribute('position', new Float32BufferAttribute(linePos, 3));
lineGeo.setAttribute('color', new Float32BufferAttribute(lineCol, 3));
const lines = new LineSegments(lineGeo, new LineBasicMaterial({ vertexColors: true }));
scene.add(lines);
function setFrustumColor(ci, hexColor) {
  const [first, count] = frusta[ci];
  const col = lineGeo.getAttribute('color');
  tmpColor.setHex(hexColor);
  for (let k = first; k < first + count; k++) col.setXYZ(k, tmpColor.r, tmpColor.g, tmpColor.b);
  col.needsUpdate = true;
}

// Skeletons: ONE mesh (one draw) holding the joint spheres and the bone cylinders of every
// skeleton shown, with room for the largest frame's people (+ the truth), filled every frame
// by transforming two templates on the CPU into pre-allocated buffers: no per-frame
// allocation. The vertex buffer has a sphere region and a cylinder region; the index buffer
// lists the used spheres, then the used cylinders, and the draw range covers just those.
// (InstancedMesh would be the natural choice on a GPU, but SwiftShader, the software WebGL of
// headless Chromium, draws every instance as a draw of its own, and pays dearly per draw.)
const J = D ? D.J : 0;
const nBones = D ? D.bones.length : 0;
const maxPeople = D ? D.maxPeople : 0;

function makeSkeletonMesh(skeletons, renderOrder, depthWrite) {
  const sph = new SphereGeometry(1, 8, 6), cyl = new CylinderGeometry(1, 1, 1, 6, 1, true);
  const part = (g, slots, firstVertex) => ({
    tp: g.getAttribute('position').array, ti: g.getIndex().array,
    nv: g.getAttribute('position').count, slots: Math.max(0, slots), firstVertex, used: 0,
  });
  const S = part(sph, skeletons * J, 0);
  const C = part(cyl, skeletons * nBones, S.slots * S.nv);
  const nv = Math.max(1, S.slots * S.nv + C.slots * C.nv);
  const ni = Math.max(3, S.slots * S.ti.length + C.slots * C.ti.length);
  const pos = new Float32Array(nv * 3), col = new Float32Array(nv * 3);
  const idx = nv > 65535 ? new Uint32Array(ni) : new Uint16Array(ni);
  const g = new BufferGeometry();
  const pa = new BufferAttribute(pos, 3).setUsage(DynamicDrawUsage);
  const ca = new BufferAttribute(col, 3).setUsage(DynamicDrawUsage);
  const ia = new BufferAttribute(idx, 1).setUsage(DynamicDrawUsage);
  g.setAttribute('position', pa);
  g.setAttribute('color', ca);
  g.setIndex(ia);
  g.setDrawRange(0, 0);
  const mesh = new Mesh(g, new MeshBasicMaterial({ vertexColors: true, depthWrite }));
  mesh.frustumCulled = false;
  mesh.visible = false;
  mesh.renderOrder = renderOrder;
  scene.add(mesh);
  return { S, C, g, pa, ca, ia, pos, col, idx, mesh };
}
// The truth is drawn first and writes no depth, so that the estimated skeletons, drawn after
// it, always show over it (a joint's pixel shows its track colour; the truth shows around it).
// Its parts are all one colour, so their order among themselves does not matter.
const skel = makeSkeletonMesh(maxPeople, 2, true);
const truthSkel = makeSkeletonMesh(D && D.truth ? 1 : 0, 1, false);

const paletteColors = PALETTE.map((c) => new Color(c));
const truthColor = new Color(TRUTH_COLOR);

function putSphere(B, x, y, z, r, color) {
  const P = B.S;
  if (P.used >= P.slots) return;
  const tp = P.tp, pos = B.pos, col = B.col;
  let o = (P.firstVertex + P.used * P.nv) * 3;
  for (let k = 0; k < tp.length; k += 3, o += 3) {
    pos[o] = x + r * tp[k];
    pos[o + 1] = y + r * tp[k + 1];
    pos[o + 2] = z + r * tp[k + 2];
    col[o] = color.r;
    col[o + 1] = color.g;
    col[o + 2] = color.b;
  }
  P.used++;
}

// A cylinder of radius r from a to b: template (x, y, z), y in [-0.5, 0.5], maps to
// mid + r x e1 + (y len) d + r z e2 with d the unit axis and e1, e2 perpendicular to it.
function putCylinder(B, ax, ay, az, bx, by, bz, r, color) {
  const P = B.C;
  if (P.used >= P.slots) return;
  let dx = bx - ax, dy = by - ay, dz = bz - az;
  const len = Math.hypot(dx, dy, dz);
  if (!(len > 1e-6)) return;
  dx /= len; dy /= len; dz /= len;
  // e1 = normalize(d × h) with h the world axis least aligned with d; e2 = e1 × d
  let hx = 0, hy = 0, hz = 0;
  if (Math.abs(dx) <= Math.abs(dy) && Math.abs(dx) <= Math.abs(dz)) hx = 1;
  else if (Math.abs(dy) <= Math.abs(dz)) hy = 1;
  else hz = 1;
  let e1x = dy * hz - dz * hy, e1y = dz * hx - dx * hz, e1z = dx * hy - dy * hx;
  const n1 = Math.hypot(e1x, e1y, e1z);
  e1x /= n1; e1y /= n1; e1z /= n1;
  const e2x = e1y * dz - e1z * dy, e2y = e1z * dx - e1x * dz, e2z = e1x * dy - e1y * dx;
  const mx = (ax + bx) / 2, my = (ay + by) / 2, mz = (az + bz) / 2;
  const tp = P.tp, pos = B.pos, col = B.col;
  let o = (P.firstVertex + P.used * P.nv) * 3;
  for (let k = 0; k < tp.length; k += 3, o += 3) {
    const u = r * tp[k], w = len * tp[k + 1], v = r * tp[k + 2];
    pos[o] = mx + u * e1x + w * dx + v * e2x;
    pos[o + 1] = my + u * e1y + w * dy + v * e2y;
    pos[o + 2] = mz + u * e1z + w * dz + v * e2z;
    col[o] = color.r;
    col[o + 1] = color.g;
    col[o + 2] = color.b;
  }
  P.used++;
}

/** Adds one skeleton (J joints at arr[base..]) to the skeleton mesh B. */
function addSkeleton(B, arr, base, color, jr, br) {
  for (let j = 0; j < J; j++) {
    const o = base + 3 * j;
    const x = arr[o], y = arr[o + 1], z = arr[o + 2];
    if (Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z)) putSphere(B, x, y, z, jr, color);
  }
  for (const [pa, ch] of D.bones) {
    const oa = base + 3 * pa, ob = base + 3 * ch;
    const ax = arr[oa], ay = arr[oa + 1], az = arr[oa + 2], bx = arr[ob], by = arr[ob + 1], bz = arr[ob + 2];
    if (Number.isFinite(ax + ay + az + bx + by + bz)) putCylinder(B, ax, ay, az, bx, by, bz, br, color);
  }
}

function finishSkeletons(B) {
  let n = 0;
  const idx = B.idx;
  for (const P of [B.S, B.C]) {
    const ti = P.ti, m = ti.length;
    for (let s = 0; s < P.used; s++) {
      const base = P.firstVertex + s * P.nv;
      for (let k = 0; k < m; k++) idx[n++] = base + ti[k];
    }
  }
  B.g.setDrawRange(0, n);
  B.mesh.visible = n > 0;
  // upload only the used parts: the used spheres, the used cylinders, the used indices
  const s1 = B.S.used * B.S.nv * 3, c0 = B.C.firstVertex * 3, c1 = B.C.used * B.C.nv * 3;
  for (const a of [B.pa, B.ca, B.ia]) {
    a.clearUpdateRanges();
    if (a === B.ia) {
      if (n > 0) a.addUpdateRange(0, n);
    } else {
      if (s1 > 0) a.addUpdateRange(0, s1);
      if (c1 > 0) a.addUpdateRange(c0, c1);
    }
    // (no range: nothing to draw; needsUpdate without a range would upload everything)
    if (a.updateRanges.length) a.needsUpdate = true;
  }
}

function truthOk(i) {
  if (!D.truth) return false;
  const base = i * J * 3;
  for (let k = 0; k < J * 3; k++) if (Number.isFinite(D.truth[base + k])) return true;
  return false;
}

function updateSkeletons(i) {
  for (const B of [skel, truthSkel]) {
    B.S.used = 0;
    B.C.used = 0;
  }
  for (let p = D.offsets[i]; p < D.offsets[i + 1]; p++) {
    addSkeleton(skel, D.joints, p * J * 3, paletteColors[D.track[p] % PALETTE.length], JOINT_R, BONE_R);
  }
  if (truthOk(i)) addSkeleton(truthSkel, D.truth, i * J * 3, truthColor, TRUTH_JOINT_R, TRUTH_BONE_R);
  finishSkeletons(skel);
  finishSkeletons(truthSkel);
}

// ---------------------------------------------------------------------------------------
// Meshes (lazy: a mesh script is injected when its frame is shown and the mesh select is on)
// ---------------------------------------------------------------------------------------

const meshIndex = new Map(); // "frame|track" -> {label: script}
const meshLabels = [];
const meshCache = new Map(); // script -> {state: 'loading'|'ok'|'failed', geometry}
const meshPool = [];
const meshMat = new MeshLambertMaterial({ color: MESH_COLOR, side: DoubleSide });
if (D) {
  for (const m of D.meshes) {
    if (!m || typeof m.script !== 'string') continue;
    const key = `${m.frame | 0}|${m.track >>> 0}`;
    const label = String(m.label || 'mesh');
    if (!meshIndex.has(key)) meshIndex.set(key, {});
    meshIndex.get(key)[label] = m.script;
    if (!meshLabels.includes(label)) meshLabels.push(label);
  }
  const order = ['x1', 'x2', 'x4', 'pvh'];
  meshLabels.sort((a, b) => (order.indexOf(a) + 1 || 99) - (order.indexOf(b) + 1 || 99));
  for (let k = 0; k < maxPeople; k++) {
    const m = new Mesh(new BufferGeometry(), meshMat);
    m.visible = false;
    m.frustumCulled = false;
    scene.add(m);
    meshPool.push(m);
  }
}

window.PVHPOSE_MESH = function (scriptPath, data) {
  let key = String(scriptPath);
  if (!meshCache.has(key)) {
    for (const k of meshCache.keys()) if (k.endsWith(key) || key.endsWith(k)) { key = k; break; }
  }
  const entry = meshCache.get(key) || { state: 'loading' };
  meshCache.set(key, entry);
  try {
    const pos = decode(data.positions, Float32Array, 'mesh positions');
    const idx = decode(data.indices, Uint32Array, 'mesh indices');
    if (pos.length % 3 || idx.length % 3) throw new Error('mesh arrays are not whole triples');
    const nv = pos.length / 3;
    for (let k = 0; k < idx.length; k++) if (idx[k] >= nv) throw new Error('mesh index out of range');
    const g = new BufferGeometry();
    g.setAttribute('position', new BufferAttribute(pos, 3));
    g.setIndex(new BufferAttribute(idx, 1));
    g.computeVertexNormals();
    g.computeBoundingSphere();
    entry.geometry = g;
    entry.state = 'ok';
  } catch (e) {
    entry.state = 'failed';
    console.error(`pvhpose viewer: mesh ${key}: ${e.message}`);
  }
  trimMeshCache();
  if (state.ready) refreshMeshes();
};

function trimMeshCache() {
  if (meshCache.size <= MESH_CACHE_MAX) return;
  const shown = new Set(meshPool.filter((m) => m.visible).map((m) => m.geometry));
  for (const [k, e] of meshCache) {
    if (meshCache.size <= MESH_CACHE_MAX) break;
    if (e.state === 'loading' || shown.has(e.geometry)) continue;
    if (e.geometry) e.geometry.dispose();
    meshCache.delete(k);
  }
}

function requestMesh(script) {
  const entry = { state: 'loading' };
  meshCache.set(script, entry);
  const s = document.createElement('script');
  s.src = script;
  s.async = true;
  s.onload = () => {
    s.remove();
    if (entry.state === 'loading') entry.state = 'failed';
    if (state.ready) refreshMeshes();
  };
  s.onerror = () => {
    s.remove();
    entry.state = 'failed';
    if (state.ready) refreshMeshes();
  };
  document.head.appendChild(s);
}

function refreshMeshes() {
  updateMeshes(state.frame);
  updateFigures(state.frame);
  requestRender();
}

let meshStatus = '';
function updateMeshes(i, allowLoad = true) {
  for (const m of meshPool) m.visible = false;
  meshStatus = '';
  if (!D || state.meshLabel === 'off' || meshIndex.size === 0) return;
  let k = 0, loading = 0, failed = 0, shown = 0;
  for (let p = D.offsets[i]; p < D.offsets[i + 1]; p++) {
    const scripts = meshIndex.get(`${i}|${D.track[p]}`);
    const script = scripts && scripts[state.meshLabel];
    if (!script) continue;
    let e = meshCache.get(script);
    if (!e) {
      if (!allowLoad) continue;
      requestMesh(script);
      e = meshCache.get(script);
    }
    if (e.state === 'ok' && k < meshPool.length) {
      meshPool[k].geometry = e.geometry;
      meshPool[k].visible = true;
      // refresh LRU order
      meshCache.delete(script);
      meshCache.set(script, e);
      k++;
      shown++;
    } else if (e.state === 'loading') loading++;
    else if (e.state === 'failed') failed++;
  }
  const parts = [];
  if (shown) parts.push(`${shown} mesh${shown > 1 ? 'es' : ''}`);
  if (loading) parts.push('loading…');
  if (failed) parts.push(`${failed} failed`);
  meshStatus = parts.join(', ');
}

// ---------------------------------------------------------------------------------------
// Default view
// ---------------------------------------------------------------------------------------

const home = { target: new Vector3(), position: new Vector3() };
// onPeople: frame the people of frame `at` (the "people" button, ?focus=people) instead of
// the whole rig.
function computeHome(onPeople = false, at = 0) {
  const pts = [];
  const f0 = onPeople && D ? Math.min(Math.max(at, 0), D.N - 1) : 0;
  if (onPeople && D && D.offsets[f0 + 1] > D.offsets[f0]) {
    for (let p = D.offsets[f0]; p < D.offsets[f0 + 1]; p++) {
      for (let j = 0; j < J; j++) {
        const o = (p * J + j) * 3;
        const v = new Vector3(D.joints[o], D.joints[o + 1], D.joints[o + 2]);
        if (Number.isFinite(v.x + v.y + v.z)) pts.push(v);
      }
    }
    onPeople = pts.length > 0;
  } else onPeople = false;
  if (onPeople) { /* the people's joints only */ }
  else if (D && D.cameras.length) for (const c of D.cameras) pts.push(c.C);
  else if (D) {
    for (let p = D.offsets[0]; p < D.offsets[1]; p++) {
      for (let j = 0; j < J; j++) {
        const o = (p * J + j) * 3;
        const v = new Vector3(D.joints[o], D.joints[o + 1], D.joints[o + 2]);
        if (Number.isFinite(v.x + v.y + v.z)) pts.push(v);
      }
    }
  }
  const target = new Vector3();
  for (const p of pts) target.add(p);
  if (pts.length) target.divideScalar(pts.length);
  let e1 = Math.abs(up.x) < 0.9 ? new Vector3(1, 0, 0) : new Vector3(0, 1, 0);
  e1.addScaledVector(up, -e1.dot(up)).normalize();
  const e2 = new Vector3().crossVectors(up, e1);
  const az = (30 * Math.PI) / 180, el = (35 * Math.PI) / 180;
  const dir = new Vector3()
    .addScaledVector(e1, Math.cos(el) * Math.cos(az))
    .addScaledVector(e2, Math.cos(el) * Math.sin(az))
    .addScaledVector(up, Math.sin(el));
  // The nearest distance along dir at which every point lies inside the view (with a margin
  // for the labels): for a point at (x, y, z) in the view basis (z towards the eye),
  // |x| <= (dist - z) tan(hfov/2) and |y| <= (dist - z) tan(vfov/2).
  const right = new Vector3().crossVectors(up, dir).normalize();
  const upv = new Vector3().crossVectors(dir, right);
  const tv = Math.tan((camera.fov * Math.PI) / 360) * 0.85;
  const th = tv * camera.aspect;
  let dist = 1.5;
  const fit = (p, pad) => {
    const d = new Vector3().subVectors(p, target);
    const x = Math.abs(d.dot(right)) + pad, y = Math.abs(d.dot(upv)) + pad, z = d.dot(dir) + pad;
    dist = Math.max(dist, z + x / th, z + y / tv, z + 0.5);
  };
  for (const p of pts) fit(p, onPeople ? 0.25 : D && D.cameras.length ? 0.3 : 0.2);
  if (D && !onPeople) {
    for (let p = D.offsets[0]; p < D.offsets[1]; p++) {
      for (let j = 0; j < J; j++) {
        const o = (p * J + j) * 3;
        const v = new Vector3(D.joints[o], D.joints[o + 1], D.joints[o + 2]);
        if (Number.isFinite(v.x + v.y + v.z)) fit(v, 0.1);
      }
    }
  }
  home.target.copy(target);
  home.position.copy(target).addScaledVector(dir, dist);
  camera.near = Math.max(0.01, dist / 500);
  camera.far = dist * 20 + 100;
  camera.updateProjectionMatrix();
}
function goHome() {
  camera.position.copy(home.position);
  controls.target.copy(home.target);
  camera.up.copy(up);
  controls.update();
}

// ---------------------------------------------------------------------------------------
// Side panel: a camera's image with the skeletons projected through its full model
// ---------------------------------------------------------------------------------------

const panel = $('panel'), pimg = $('pimg'), pcanvas = $('pcanvas'), pnone = $('pnone');
let panelUrl = null;
pimg.addEventListener('load', () => { pimg.hidden = false; pnone.hidden = true; });
pimg.addEventListener('error', () => { pimg.hidden = true; pnone.hidden = false; pnone.textContent = 'the image did not load'; });

function openPanel(ci) {
  if (!D || ci < 0 || ci >= D.cameras.length) return;
  if (state.selCam >= 0) setCamSelected(state.selCam, false);
  state.selCam = ci;
  setCamSelected(ci, true);
  const cam = D.cameras[ci];
  $('pname').textContent = cam.name;
  $('pimgwrap').style.aspectRatio = `${cam.width} / ${cam.height}`;
  pcanvas.width = Math.max(1, Math.round(cam.width));
  pcanvas.height = Math.max(1, Math.round(cam.height));
  panelUrl = null;
  panel.hidden = false;
  updatePanel();
  requestRender();
}
function closePanel() {
  if (state.selCam >= 0) setCamSelected(state.selCam, false);
  state.selCam = -1;
  panel.hidden = true;
  panelUrl = null;
  pimg.removeAttribute('src');
  pimg.hidden = true;
  requestRender();
}
function setCamSelected(ci, on) {
  setFrustumColor(ci, on ? FRUSTUM_SEL_COLOR : FRUSTUM_COLOR);
  D.cameras[ci].labelEl.classList.toggle('sel', on);
}

function updatePanel() {
  if (state.selCam < 0 || !D) return;
  const cam = D.cameras[state.selCam];
  const i = state.frame, fid = D.frameIds[i];
  const url = imageUrl(D, cam, fid);
  $('pinfo').textContent = `${cam.width}×${cam.height} · frame ${fid}` + (D.images ? ` · ${D.images.kind || 'image'}` : '');
  if (!url) {
    panelUrl = null;
    pimg.hidden = true;
    pimg.removeAttribute('src');
    pnone.textContent = 'no image for this frame';
    pnone.hidden = false;
  } else if (url !== panelUrl) {
    panelUrl = url;
    pnone.hidden = true;
    pimg.src = url; // the old image stays until the new one has loaded
  }
  drawPanelSkeletons(cam, i);
}

function drawPanelSkeletons(cam, i) {
  const ctx = pcanvas.getContext('2d');
  const W = pcanvas.width, H = pcanvas.height;
  ctx.clearRect(0, 0, W, H);
  const lw = Math.max(2, W / 300);
  const uv = new Float64Array(J * 2), ok = new Uint8Array(J), tmp = [0, 0];
  const draw = (arr, base, color, w, r) => {
    for (let j = 0; j < J; j++) {
      const o = base + 3 * j;
      ok[j] = projectCV(cam, arr[o], arr[o + 1], arr[o + 2], tmp) ? 1 : 0;
      uv[2 * j] = tmp[0];
      uv[2 * j + 1] = tmp[1];
    }
    ctx.strokeStyle = color;
    ctx.fillStyle = color;
    ctx.lineWidth = w;
    ctx.lineCap = 'round';
    ctx.beginPath();
    for (const [a, b] of D.bones) {
      if (!ok[a] || !ok[b]) continue;
      ctx.moveTo(uv[2 * a], uv[2 * a + 1]);
      ctx.lineTo(uv[2 * b], uv[2 * b + 1]);
    }
    ctx.stroke();
    ctx.beginPath();
    for (let j = 0; j < J; j++) {
      if (!ok[j]) continue;
      ctx.moveTo(uv[2 * j] + r, uv[2 * j + 1]);
      ctx.arc(uv[2 * j], uv[2 * j + 1], r, 0, 2 * Math.PI);
    }
    ctx.fill();
  };
  // the truth first, the estimates over it (as in 3D)
  if (truthOk(i)) draw(D.truth, i * J * 3, hex(TRUTH_COLOR), lw * 0.55, lw * 0.9);
  for (let p = D.offsets[i]; p < D.offsets[i + 1]; p++) draw(D.joints, p * J * 3, hex(trackColor(D.track[p])), lw, lw * 1.4);
}

// ---------------------------------------------------------------------------------------
// Figures overlay and timeline
// ---------------------------------------------------------------------------------------

const figures = $('figures'), scrub = $('scrub'), frameinfo = $('frameinfo'), playBtn = $('play');

function updateFigures(i) {
  const rows = [];
  const row = (k, v) => rows.push(`<div class="row"><span class="k">${k}</span><span>${v}</span></div>`);
  row('frame', `${D.frameIds[i]} <span class="k">(index ${i})</span>`);
  if (D.seconds) {
    const s = D.seconds[i];
    row('engine', Number.isFinite(s) && s > 0 ? `${fmt(1 / s, 1)} fps <span class="k">(${fmt(s * 1000, 1)} ms)</span>` : '–');
  }
  const n = D.offsets[i + 1] - D.offsets[i];
  row('people', String(n));
  for (let p = D.offsets[i]; p < D.offsets[i + 1]; p++) {
    const tr = D.track[p];
    const q = D.quality ? D.quality[p] : NaN;
    row(`<span class="sw" style="background:${hex(trackColor(tr))}"></span>track ${tr}`, D.quality ? `quality ${fmt(q, 2)}` : '');
  }
  if (D.truth) row(`<span class="sw" style="background:#fff"></span>truth`, truthOk(i) ? 'shown' : 'none this frame');
  if (D.errMm) {
    let sum = 0, cnt = 0, worst = -1, wv = -Infinity;
    for (let j = 0; j < J; j++) {
      const e = D.errMm[i * J + j];
      if (!Number.isFinite(e)) continue;
      sum += e;
      cnt++;
      if (e > wv) { wv = e; worst = j; }
    }
    rows.push('<div class="sep"></div>');
    if (cnt) {
      row('mean error', `${fmt(sum / cnt, 1)} mm`);
      row('worst joint', `${esc(D.names[worst])} <span class="k">(${fmt(wv, 1)} mm)</span>`);
    } else row('error', '–');
  }
  if (meshStatus) row('mesh', meshStatus);
  figures.innerHTML = rows.join('');
}

function updateTimeline(i) {
  scrub.value = String(i);
  frameinfo.textContent = `frame ${D.frameIds[i]} · index ${i} / ${D.N - 1}`;
}

/** Shows frame index i. ui=false skips the DOM (used by the benchmark). */
function applyFrame(i, ui = true) {
  if (!D) return;
  i = Math.max(0, Math.min(D.N - 1, Math.floor(Number(i)) || 0));
  state.frame = i;
  updateSkeletons(i);
  updateMeshes(i, ui);
  if (ui) {
    updateFigures(i);
    updateTimeline(i);
    updatePanel();
  }
}

function setFrame(i) {
  applyFrame(i);
  requestRender();
}

function setPlaying(on) {
  state.playing = !!on && !!D && D.N > 1;
  playBtn.textContent = state.playing ? '❚❚ pause' : '▶ play';
  if (state.playing) {
    play.t0 = performance.now();
    play.f0 = state.frame;
    requestAnimationFrame(tick);
  }
}
const play = { t0: 0, f0: 0 };
function tick(now) {
  if (!state.playing) return;
  const k = Math.floor(((now - play.t0) / 1000) * D.fps);
  const i = (play.f0 + k) % D.N;
  if (i !== state.frame) {
    applyFrame(i);
    renderDirty = true;
  }
  if (renderDirty) renderNow();
  requestAnimationFrame(tick);
}

// ---------------------------------------------------------------------------------------
// Rendering
// ---------------------------------------------------------------------------------------

let renderQueued = false, renderDirty = false;
function renderNow() {
  renderQueued = false;
  renderDirty = false;
  renderer.render(scene, camera);
  labelRenderer.render(scene, camera);
}
/** Renders at the next animation frame (while playing, the playback loop does). */
function requestRender() {
  renderDirty = true;
  if (renderQueued || state.playing) return;
  renderQueued = true;
  requestAnimationFrame(() => { if (renderDirty) renderNow(); else renderQueued = false; });
}

function resize() {
  // With ?probe=1 the canvas keeps its load-time size: headless Chromium lays the page out
  // smaller than --window-size at load and resizes it just before --screenshot, and the probe
  // (written at load) must stay true for the screenshot.
  if (probeWanted || fixedSize) return;
  const [w, h] = viewSize();
  if (w === canvas.width && h === canvas.height) return;
  renderer.setSize(w, h);
  labelRenderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  requestRender();
}

function viewProjection() {
  camera.updateMatrixWorld();
  return new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).toArray();
}
function canvasRect() {
  const r = canvas.getBoundingClientRect();
  return { left: r.left, top: r.top, width: r.width, height: r.height };
}

// ---------------------------------------------------------------------------------------
// Wiring
// ---------------------------------------------------------------------------------------

controls.addEventListener('change', requestRender);
window.addEventListener('resize', resize);

// Click (not drag) on a frustum opens its camera.
{
  const down = new Vector2();
  const ray = new Raycaster();
  canvas.addEventListener('pointerdown', (e) => down.set(e.clientX, e.clientY));
  canvas.addEventListener('pointerup', (e) => {
    if (e.button !== 0 || down.distanceTo(new Vector2(e.clientX, e.clientY)) > 4 || !pickMeshes.length) return;
    const r = canvas.getBoundingClientRect();
    const ndc = new Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(ndc, camera);
    const hit = ray.intersectObjects(pickMeshes, false);
    if (hit.length) openPanel(hit[0].object.userData.cam);
  });
}

$('pclose').addEventListener('click', closePanel);
$('back').addEventListener('click', (e) => { e.currentTarget.blur(); setPlaying(false); setFrame(state.frame - 1); });
$('fwd').addEventListener('click', (e) => { e.currentTarget.blur(); setPlaying(false); setFrame(state.frame + 1); });
playBtn.addEventListener('click', (e) => { e.currentTarget.blur(); setPlaying(!state.playing); });
$('home').addEventListener('click', (e) => { e.currentTarget.blur(); computeHome(); goHome(); requestRender(); });
$('focus').addEventListener('click', (e) => { e.currentTarget.blur(); computeHome(true, state.frame); goHome(); requestRender(); });
scrub.addEventListener('input', () => { setPlaying(false); setFrame(+scrub.value); });
window.addEventListener('keydown', (e) => {
  if (e.ctrlKey || e.metaKey || e.altKey) return;
  const tag = e.target && e.target.tagName;
  if (tag === 'SELECT' || tag === 'TEXTAREA' || (tag === 'INPUT' && e.target.type !== 'range')) return;
  if (e.key === ' ' || e.code === 'Space') {
    e.preventDefault();
    setPlaying(!state.playing);
  } else if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
    e.preventDefault();
    setPlaying(false);
    setFrame(state.frame + (e.key === 'ArrowLeft' ? -1 : 1));
  } else if (e.key === 'Escape' && state.selCam >= 0) {
    closePanel();
  }
});

const meshSel = $('mesh');
if (meshLabels.length) {
  for (const l of ['off', ...meshLabels]) {
    const o = document.createElement('option');
    o.value = l;
    o.textContent = l;
    meshSel.appendChild(o);
  }
  const want = params.get('mesh');
  state.meshLabel = want && (want === 'off' || meshLabels.includes(want)) ? want : probeWanted ? 'off' : meshLabels[0];
  meshSel.value = state.meshLabel;
  meshSel.addEventListener('change', () => {
    state.meshLabel = meshSel.value;
    meshSel.blur();
    applyFrame(state.frame);
    requestRender();
  });
} else {
  $('meshbox').hidden = true;
}

// ---------------------------------------------------------------------------------------
// Start: first frame, synchronous first render, test hooks
// ---------------------------------------------------------------------------------------

if (D) {
  document.title = D.title;
  $('title').textContent = D.title;
  $('source').textContent = D.source;
  $('source').hidden = !D.source;
  $('summary').textContent = `${D.N} frames · ${D.cameras.length} cameras · ${D.fps} fps`;
  scrub.max = String(D.N - 1);
} else {
  const msg = document.createElement('div');
  msg.id = 'nodata';
  msg.textContent = 'No scene to show: data.js is missing or invalid.';
  $('source').hidden = true;
  view.appendChild(msg);
  figures.hidden = true;
}
camera.aspect = canvas.width / canvas.height;
const startFrame = params.has('frame') ? parseInt(params.get('frame'), 10) || 0 : 0;
// ?focus=people frames the people of the start frame, or of index ?focus_at=K (so two
// pages at different frames share one view).
computeHome(
  params.get('focus') === 'people',
  params.has('focus_at') ? parseInt(params.get('focus_at'), 10) || 0 : startFrame,
);
goHome();

applyFrame(startFrame);
if (D && params.has('camera')) {
  const ci = D.cameras.findIndex((c) => c.name === params.get('camera'));
  if (ci >= 0) openPanel(ci);
  else console.warn(`pvhpose viewer: no camera named ${params.get('camera')}`);
}
renderNow();
state.ready = true;
state.loadMs = performance.now();

window.PVHPOSE_VIEW = {
  get ready() { return state.ready; },
  get loadMs() { return state.loadMs; },
  get frame() { return state.frame; },
  get frameId() { return D ? D.frameIds[state.frame] : null; },
  setFrame(i) { applyFrame(i); renderNow(); },
  viewProjection,
  canvas,
  get canvasRect() { return canvasRect(); },
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  openCamera: (name) => openPanel(D ? D.cameras.findIndex((c) => c.name === name) : -1),
  closeCamera: closePanel,
  scene, camera, renderer,
};

if (probeWanted) {
  const out = {
    frame: state.frame,
    frame_id: D ? D.frameIds[state.frame] : null,
    view_projection: null,
    canvas: null,
    load_ms: state.loadMs,
    people: [],
    errors: [],
  };
  const M = params.has('bench') ? parseInt(params.get('bench'), 10) || 0 : 0;
  if (D && M > 0) {
    const gl = renderer.getContext();
    const px1 = new Uint8Array(4);
    const start = state.frame;
    const t0 = performance.now();
    for (let k = 1; k <= M; k++) {
      applyFrame((start + k) % D.N, false);
      renderer.render(scene, camera);
      // gl.finish() returns at once in Chromium; reading one pixel waits for the frame.
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px1);
    }
    const t1 = performance.now();
    out.bench_frames = M;
    out.bench_ms_per_frame = (t1 - t0) / M;
    // the same number of one-pixel reads alone: the part of the above that is the browser's
    // round trip to its GPU process, not the page's work
    const t2 = performance.now();
    for (let k = 0; k < M; k++) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px1);
    out.bench_readback_ms_per_frame = (performance.now() - t2) / M;
    applyFrame(start);
    renderNow();
  }
  out.frame = state.frame;
  out.frame_id = D ? D.frameIds[state.frame] : null;
  out.view_projection = viewProjection();
  out.canvas = canvasRect();
  out.viewport = { width: window.innerWidth, height: window.innerHeight, device_pixel_ratio: window.devicePixelRatio };
  if (D) {
    for (let p = D.offsets[state.frame]; p < D.offsets[state.frame + 1]; p++) {
      out.people.push({ track: D.track[p], color: rgb(trackColor(D.track[p])) });
    }
  }
  out.truth = D ? truthOk(state.frame) : false;
  out.errors = (window.__pvhErrors || []).slice();
  out.warnings = (window.__pvhWarnings || []).slice();
  $('probe').textContent = JSON.stringify(out);
}
