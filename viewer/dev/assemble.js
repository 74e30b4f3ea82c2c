#!/usr/bin/env node
// Copies the page (index.html, dist/pvhpose-viewer.js) next to a scene folder's data so
// it can be opened from file://. Usage: node dev/assemble.js [OUT] [SCENE_DIR]
// (defaults: /tmp/pvhpose-viewdev and viewer/dev). Copies data.js, meshes/ and mattes/
// from SCENE_DIR when OUT is not SCENE_DIR itself.
'use strict';
const fs = require('fs');
const path = require('path');
const root = path.join(__dirname, '..');
const out = path.resolve(process.argv[2] || '/tmp/pvhpose-viewdev');
const src = path.resolve(process.argv[3] || __dirname);
fs.mkdirSync(out, { recursive: true });
fs.copyFileSync(path.join(root, 'index.html'), path.join(out, 'index.html'));
fs.copyFileSync(path.join(root, 'dist', 'pvhpose-viewer.js'), path.join(out, 'pvhpose-viewer.js'));
if (src !== out) {
  for (const f of ['data.js', 'meshes', 'mattes']) {
    const p = path.join(src, f);
    if (fs.existsSync(p)) fs.cpSync(p, path.join(out, f), { recursive: true });
  }
}
console.log('file://' + path.join(out, 'index.html'));
