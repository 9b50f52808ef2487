// CI: the reference FOLD library (npm `fold`) and Rabbit Ear (npm `rabbit-ear`) load our FOLD
// files; counts of vertices, faces and edges per assignment match `inspect --json`; every
// interior vertex of the crease-pattern frame sums to 360 deg (Rabbit Ear's sector angles).
// The npm rabbit-ear (0.9.32) has no SVG import, so the SVG is read with @xmldom/xmldom (the
// DOM Rabbit Ear itself uses in node) and its assignments compared with the FOLD's.
// Usage: node check_interchange.cjs DIR...  (each DIR holds NAME.fold, NAME.svg, NAME.json)
const FOLD = require('fold');
const ear = require('rabbit-ear');
const { DOMParser } = require('@xmldom/xmldom');
const fs = require('fs');
const path = require('path');

let passed = 0, failed = 0;
const check = (ok, what) => { if (ok) passed++; else { failed++; console.log('FAIL:', what); } };

for (const dir of process.argv.slice(2)) {
  const name = path.basename(dir);
  const fold = JSON.parse(fs.readFileSync(path.join(dir, name + '.fold'), 'utf8'));
  const report = JSON.parse(fs.readFileSync(path.join(dir, name + '.json'), 'utf8'));
  check(fold.file_spec === 1.2 && fold.frame_unit === 'mm', `${name}: FOLD 1.2 in mm`);
  check(fold.vertices_coords.length === report.mesh.vertices, `${name}: vertices ${fold.vertices_coords.length} vs ${report.mesh.vertices}`);
  check(fold.faces_vertices.length === report.mesh.faces, `${name}: faces`);
  check(FOLD.filter.numEdges(fold) === report.mesh.edges, `${name}: edges`);
  const c = report.creases;
  check(FOLD.filter.mountainEdges(fold).length === c.M, `${name}: M edges`);
  check(FOLD.filter.valleyEdges(fold).length === c.V, `${name}: V edges`);
  check(FOLD.filter.flatEdges(fold).length === c.F, `${name}: F edges`);
  check(FOLD.filter.boundaryEdges(fold).length === c.boundary + c.blank_edge, `${name}: B edges`);
  check(fold.edges_foldAngle.length === fold.edges_vertices.length, `${name}: a fold angle per edge`);
  const frame = fold.file_frames[0];
  check(frame.frame_classes.includes('foldedForm') && frame.vertices_coords.length === fold.vertices_coords.length && frame.vertices_coords[0].length === 3, `${name}: folded 3D frame`);
  // The fold path's frames, read back here: each a foldedForm with every vertex, the percents
  // rising from 0 to 100, every edge within the strain inspect reports of its flat length, and
  // (where inspect says the path gets there) the last frame within 0.1 mm of the folded form.
  const frames = fold.file_frames.slice(1);
  if (report.fold_path) {
    check(frames.length === report.fold_path.states, `${name}: ${frames.length} fold path frames`);
    const percents = frames.map((f) => f['tuckplot:fold_percent']);
    check(percents[0] === 0 && percents[percents.length - 1] === 100 && percents.every((p, k) => k === 0 || p > percents[k - 1]), `${name}: fold percents ${percents.join(' ')}`);
    const dist = (a, b) => Math.hypot(...a.map((x, i) => x - (b[i] ?? 0)));
    let strain = 0;
    for (const f of frames) {
      check(f.frame_classes.includes('foldedForm') && f.vertices_coords.length === fold.vertices_coords.length, `${name}: frame ${f.frame_title}`);
      for (const [a, b] of fold.edges_vertices) {
        const flat = dist(fold.vertices_coords[a], fold.vertices_coords[b]);
        strain = Math.max(strain, Math.abs(dist(f.vertices_coords[a], f.vertices_coords[b]) / flat - 1));
      }
    }
    check(Math.abs(strain * 100 - report.fold_path.max_strain_percent) < 1e-3, `${name}: largest edge strain ${(strain * 100).toFixed(4)} % (inspect: ${report.fold_path.max_strain_percent})`);
    if (report.fold_path.reaches_folded_form) {
      const last = frames[frames.length - 1].vertices_coords;
      const off = Math.max(...last.map((p, v) => dist(p, frame.vertices_coords[v])));
      check(off <= 0.1, `${name}: the last frame is ${off.toExponential(2)} mm from the folded form`);
    }
  } else {
    check(frames.length === 0, `${name}: no fold path frames without a fold path`);
  }
  // Interior vertex sums, with Rabbit Ear.
  const g = structuredClone(fold);
  delete g.file_frames;
  g.vertices_vertices = ear.graph.makeVerticesVertices(g);
  const sectors = ear.graph.makeVerticesSectors(g);
  const boundary = new Set(ear.graph.getBoundaryVertices(g));
  let worst = 0, interior = 0;
  sectors.forEach((s, v) => {
    if (boundary.has(v)) return;
    interior++;
    worst = Math.max(worst, Math.abs(s.reduce((a, b) => a + b, 0) * 180 / Math.PI - 360));
  });
  check(interior > 0 && worst < 1e-6, `${name}: ${interior} interior vertices sum to 360 (worst ${worst})`);
  // SVG.
  const doc = new DOMParser().parseFromString(fs.readFileSync(path.join(dir, name + '.svg'), 'utf8'), 'image/svg+xml');
  const svg = doc.documentElement;
  check(/mm$/.test(svg.getAttribute('width')) && svg.getAttribute('viewBox').split(' ').length === 4, `${name}: SVG in mm with a viewBox`);
  const lines = Array.from(doc.getElementsByTagName('line'));
  check(lines.length === fold.edges_vertices.length, `${name}: a <line> per edge`);
  const colour = { M: '#ff0000', V: '#0000ff', B: '#000000', F: '#00ff00' };
  const count = (arr) => arr.reduce((m, a) => (m[a] = (m[a] || 0) + 1, m), {});
  const svgAssign = lines.map(l => l.getAttribute('data-assignment'));
  check(JSON.stringify(count(svgAssign)) === JSON.stringify(count(fold.edges_assignment)), `${name}: SVG assignments match the FOLD`);
  check(lines.every(l => colour[l.getAttribute('data-assignment')] === l.getAttribute('stroke')), `${name}: stroke colour per assignment`);
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
