#!/usr/bin/env node
// Checks a headless-Chromium screenshot against the page's probe: every joint of every
// person of the probed frame, projected with the probe's view_projection, should show its
// track colour in the screenshot. Usage:
//   node dev/check_pixels.js SCENE_DIR/data.js DUMP.html SHOT.png
'use strict';
const fs = require('fs');
const vm = require('vm');
const { PNG } = require('pngjs');
const [dataJs, dumpHtml, shotPng] = process.argv.slice(2);
const win = {};
vm.runInNewContext(fs.readFileSync(dataJs, 'utf8'), { window: win });
const S = win.PVHPOSE_SCENE;
const dec = (s, T) => { const b = Buffer.from(s, 'base64'); return new T(b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength)); };
const m = /<pre id="probe">([^<]*)<\/pre>/.exec(fs.readFileSync(dumpHtml, 'utf8'));
if (!m) { console.error('no probe in the dump'); process.exit(2); }
const probe = JSON.parse(m[1].replace(/&quot;/g, '"').replace(/&amp;/g, '&'));
const png = PNG.sync.read(fs.readFileSync(shotPng));
const J = S.joint_names.length;
const offsets = dec(S.people.offsets, Uint32Array), track = dec(S.people.track, Uint32Array), joints = dec(S.people.joints, Float32Array);
const vp = probe.view_projection, cv = probe.canvas;
const i = probe.frame;
let ok = 0, total = 0, bad = [];
for (let p = offsets[i], k = 0; p < offsets[i + 1]; p++, k++) {
  const want = probe.people[k].color;
  for (let j = 0; j < J; j++) {
    const X = [joints[(p * J + j) * 3], joints[(p * J + j) * 3 + 1], joints[(p * J + j) * 3 + 2], 1];
    const c = [0, 1, 2, 3].map((r) => vp[r] * X[0] + vp[4 + r] * X[1] + vp[8 + r] * X[2] + vp[12 + r] * X[3]);
    const nx = c[0] / c[3], ny = c[1] / c[3];
    const px = Math.floor(cv.left + ((nx + 1) / 2) * cv.width), py = Math.floor(cv.top + ((1 - ny) / 2) * cv.height);
    if (px < 0 || py < 0 || px >= png.width || py >= png.height) continue;
    const o = (py * png.width + px) * 4;
    const got = [png.data[o], png.data[o + 1], png.data[o + 2]];
    total++;
    if (got.every((v, q) => Math.abs(v - want[q]) <= 2)) ok++;
    else bad.push(`track ${track[p]} ${S.joint_names[j]} at (${px},${py}): got ${got} want ${want}`);
  }
}
console.log(`frame ${i}: ${ok}/${total} joints show their track colour`);
for (const b of bad.slice(0, 10)) console.log('  ' + b);
process.exit(total > 0 && ok >= 0.8 * total ? 0 : 1);
