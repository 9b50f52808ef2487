// CI: Rabbit Ear's own SVG import (`convert.svgToFold`, in rabbit-ear 0.9.4; later npm
// releases dropped it) reads every sample's SVG export and must give the same edge
// assignments, edge by edge, as our SVG's lines (and the same counts as the FOLD).
// Usage: node check_svg_import.mjs DIR...  (each DIR holds NAME.svg and NAME.fold)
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
for (const dir of process.argv.slice(2)) {
  const name = path.basename(dir);
  const text = fs.readFileSync(path.join(dir, name + '.svg'), 'utf8');
  const fold = JSON.parse(fs.readFileSync(path.join(dir, name + '.fold'), 'utf8'));
  // Our lines, by end points.
  const ours = new Map();
  for (const m of text.matchAll(/<line x1="([^"]+)" y1="([^"]+)" x2="([^"]+)" y2="([^"]+)"[^>]*data-assignment="(\w)"/g)) {
    ours.set(key(+m[1], +m[2], +m[3], +m[4]), m[5]);
  }
  let imported;
  try {
    imported = ear.convert.svgToFold(text);
  } catch (e) {
    check(false, `${name}: Rabbit Ear svgToFold: ${e.message}`);
    continue;
  }
  check(imported.edges_vertices.length === fold.edges_vertices.length, `${name}: ${imported.edges_vertices.length} edges imported, ${fold.edges_vertices.length} exported`);
  let same = 0, missing = 0;
  imported.edges_vertices.forEach(([u, v], e) => {
    const [p, q] = [imported.vertices_coords[u], imported.vertices_coords[v]];
    const a = ours.get(key(p[0], p[1], q[0], q[1]));
    if (a === undefined) missing++;
    else if (a === imported.edges_assignment[e].toUpperCase()) same++;
  });
  check(missing === 0 && same === imported.edges_vertices.length, `${name}: every imported edge matches a line with the same assignment (${same} same, ${missing} unmatched)`);
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
