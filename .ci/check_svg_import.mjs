// CI: Rabbit Ear's own SVG import (rabbit-ear 0.9.4; later npm releases dropped it) reads every
// sample's SVG export.
//
// 1. `convert.svgEdgeGraph` (Rabbit Ear's SVG reader: <line> parsing, stroke colour or
//    data-assignment to assignment, data-foldAngle) on every sample: each imported edge is one of
//    our lines with the same assignment and fold angle, and the counts per assignment equal the
//    FOLD export's.
// 2. `convert.svgToFold` (the reader followed by Rabbit Ear's planarization) on the samples named
//    with --planar: the same edges, edge by edge. Its planarization (getEdgesLine) clusters edge
//    directions with clusterParallelVectors(vectors, 0.001), i.e. 1 - |cos(angle)| < 0.001:
//    lines less than 2.56 degrees apart are one line, whatever epsilon is passed. The stool's M
//    creases p8-p9-p8' meet at p9 at 1.47 degrees, so it merges them and adds vertices about a
//    millimetre off p9 (hexagon-tuck has such a pair too); on the untucked pattern with holes it throws "bad algorithm".
//    Those samples are not given --planar (see the notes).
//
// Usage: node check_svg_import.mjs DIR... [--planar DIR...]  (each DIR holds NAME.svg, NAME.fold)
import ear from 're094';
import xmldom from '@xmldom/xmldom';
import fs from 'fs';
import path from 'path';

try { ear.window = xmldom; } catch (e) { /* set where supported */ }
let passed = 0, failed = 0;
const check = (ok, what) => { if (ok) passed++; else { failed++; console.log('FAIL:', what); } };
const key = (x1, y1, x2, y2) => {
  const a = `${x1.toFixed(3)},${y1.toFixed(3)}`, b = `${x2.toFixed(3)},${y2.toFixed(3)}`;
  return a < b ? `${a}|${b}` : `${b}|${a}`;
};
const countBy = (list) => {
  const counts = {};
  for (const a of list) counts[a.toUpperCase()] = (counts[a.toUpperCase()] || 0) + 1;
  return JSON.stringify(Object.keys(counts).sort().map((k) => [k, counts[k]]));
};

// Compares an imported graph with our lines, edge by edge.
const compare = (name, how, imported, ours, fold, withAngles) => {
  check(imported.edges_vertices.length === fold.edges_vertices.length,
    `${name} (${how}): ${imported.edges_vertices.length} edges imported, ${fold.edges_vertices.length} exported`);
  check(countBy(imported.edges_assignment) === countBy(fold.edges_assignment),
    `${name} (${how}): assignments ${countBy(imported.edges_assignment)} vs FOLD ${countBy(fold.edges_assignment)}`);
  let same = 0, unmatched = 0, angle = 0;
  imported.edges_vertices.forEach(([u, v], e) => {
    const [p, q] = [imported.vertices_coords[u], imported.vertices_coords[v]];
    const line = ours.get(key(p[0], p[1], q[0], q[1]));
    if (line === undefined) { unmatched++; return; }
    if (line.assignment === imported.edges_assignment[e].toUpperCase()) same++;
    if (withAngles && Math.abs(line.foldAngle - imported.edges_foldAngle[e]) > 1e-6) angle++;
  });
  check(unmatched === 0 && same === imported.edges_vertices.length,
    `${name} (${how}): every imported edge matches a line with the same assignment (${same} same, ${unmatched} unmatched)`);
  if (withAngles) check(angle === 0, `${name} (${how}): ${angle} fold angles differ`);
};

const args = process.argv.slice(2);
const planarAt = args.indexOf('--planar');
const all = [...new Set(args.filter((a) => a !== '--planar'))];
const planar = new Set(planarAt < 0 ? [] : args.slice(planarAt + 1));
for (const dir of all) {
  const name = path.basename(dir);
  const text = fs.readFileSync(path.join(dir, name + '.svg'), 'utf8');
  const fold = JSON.parse(fs.readFileSync(path.join(dir, name + '.fold'), 'utf8'));
  // Our lines, by end points.
  const ours = new Map();
  for (const m of text.matchAll(/<line x1="([^"]+)" y1="([^"]+)" x2="([^"]+)" y2="([^"]+)"[^>]*data-assignment="(\w)" data-foldAngle="([^"]+)"/g)) {
    ours.set(key(+m[1], +m[2], +m[3], +m[4]), { assignment: m[5], foldAngle: +m[6] });
  }
  check(ours.size === fold.edges_vertices.length, `${name}: ${ours.size} distinct <line>s, ${fold.edges_vertices.length} FOLD edges`);
  compare(name, 'svgEdgeGraph', ear.convert.svgEdgeGraph(text), ours, fold, true);
  if (!planar.has(dir)) continue;
  let imported;
  try {
    imported = ear.convert.svgToFold(text);
  } catch (e) {
    check(false, `${name}: Rabbit Ear svgToFold: ${e.message}`);
    continue;
  }
  compare(name, 'svgToFold', imported, ours, fold, false);
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
