// The studio page: holds the design document, sends it to the server on every change (the
// server validates, rebuilds and answers with what to draw), keeps undo and redo, saves, and
// runs the commands of the buttons. Nothing here computes geometry.

import { CpView, CREASE } from './cp.js';

const $ = (id) => document.getElementById(id);
const clone = (x) => structuredClone(x);

const state = {
  doc: null,        // the design document being edited
  view: null,       // the last view the server drew
  viewDoc: null,    // the document it is the view of
  problem: null,    // why the current document is not valid, if it is not
  saved: null,      // the document as last saved or loaded
  mtime: null,      // the file's modification time as we last saw it
  undo: [], redo: [],
  inflight: false, pending: false,
  drag: null,       // { vertex, base } while a handle is dragged
  builds: 0,        // views received (for tests)
  renderMs: [],     // how long each view took to draw, ms (the benchmark figure)
  answerMs: [],     // from a rebuild's request to its view drawn, ms (the benchmark figure)
  fetchMs: [],      // ... of which the request and its JSON, ms
  closureFor: null, // the document (JSON) whose thick-sheet closure the view's report holds
  fold: null,       // { key, states, report } or { key, error }: the fold path of a document
  offline: false,   // the server stopped answering
  diskProblem: null, // the file on disk could not be read as a design (then Save asks first)
  foldMs: [],       // how long each fold-slider state took to draw, ms
};
window.studio = state;

// One request to the server. A server that does not answer (stopped, crashed) gives status 0:
// the page says so, disables Save and the buttons, and the watch keeps trying.
async function api(path, body) {
  try {
    const r = await fetch(path, body === undefined ? {} : {
      method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(body),
    });
    const json = await r.json();
    if (state.offline) { state.offline = false; render(); }
    return { status: r.status, json };
  } catch (e) {
    if (!state.offline) { state.offline = true; render(); }
    return { status: 0, json: { error: `the studio server does not answer (${e.message}); is tuckplot studio still running?` } };
  }
}

let view3d = null;
const cp = new CpView($('cp'), onTPoint);

async function start3d() {
  const status = (await api('status.json')).json;
  if (status.three_unavailable) {
    $('view3d').innerHTML = `<p class="unavailable">The 3D view is not in this build: ${status.three_unavailable}</p>`;
    return;
  }
  const { View3D, CREASE_COLOURS } = await import('./view3d.js');
  for (const [kind, hex] of Object.entries(CREASE)) CREASE_COLOURS[kind] = parseInt(hex.slice(1), 16);
  view3d = new View3D($('view3d'), onDrag);
  // Hover a face in one view, see it in the other.
  view3d.onHover = (what) => cp.highlight(what);
  cp.onHover = (what) => view3d.highlight(what);
  // P2 of a flat centre: a propagate drag grows or shrinks the centre (u only; dv is refused).
  view3d.uOnly = (h) => h.rim && $('mode').value === 'propagate';
  if (state.view) view3d.show(state.view);
}

async function load() {
  const { json } = await api('api/design');
  $('file').textContent = json.file;
  Object.assign(CREASE, json.crease_colours ?? {});
  // The export formats are the command line's own (the server lists them).
  const formats = $('export-format');
  if (formats.options.length === 0) {
    for (const name of json.exports ?? []) formats.append(new Option(name, name));
  }
  state.mtime = json.mtime;
  state.saveProblem = json.save_problem ?? null;
  if (!json.doc) {
    state.diskProblem = json.problem ?? { kind: 'invalid_field', message: 'this file is not a design file the studio can edit' };
    // The page keeps what it was editing (if anything); Save asks before replacing the file.
    if (!state.doc) state.problem = state.diskProblem;
    render();
    return;
  }
  state.diskProblem = null;
  state.doc = json.doc;
  state.saved = clone(json.doc);
  state.view = json.view ?? null;
  state.viewDoc = state.view ? clone(json.doc) : null;
  state.problem = json.problem ?? null;
  state.builds += 1;
  render();
  if (state.view) askClosure();
}

// A new document: remembered for undo (unless it continues a drag), then rebuilt.
function change(doc, record = true) {
  if (record) {
    state.undo.push(clone(state.doc));
    state.redo = [];
  }
  state.doc = doc;
  rebuild();
  renderPanel();
}

// One rebuild in flight at a time; the latest document goes next, so a drag's view is never
// more than one answer behind. A view settled (no drag, nothing pending) asks for its closure.
// A drag of a big pattern asks for the wedges near its handle only (the view's `near`); once
// it ends, a document that does not build leaves the last valid document's whole form shown.
async function rebuild() {
  if (state.inflight) { state.pending = true; return; }
  state.inflight = true;
  const doc = clone(state.doc);
  const near = state.drag && view3d && state.view ? view3d.dragNear(state.view) : null;
  const asked = performance.now();
  let status, json;
  try {
    ({ status, json } = await api('api/build', near ? { doc, near } : { doc }));
    if (status !== 200 && status !== 0 && !state.drag && state.view?.near && state.viewDoc) {
      const whole = await api('api/build', { doc: state.viewDoc });
      if (whole.status === 200) state.view = whole.json.view;
    }
  } finally {
    state.inflight = false;
  }
  state.fetchMs.push(performance.now() - asked);
  if (status === 200) {
    state.view = json.view;
    state.viewDoc = doc;
    state.problem = null;
  } else if (status !== 0) {
    state.problem = json.problem ?? { kind: 'error', message: json.error };
  }
  state.builds += 1;
  render();
  state.answerMs.push(performance.now() - asked);
  if (state.pending) { state.pending = false; rebuild(); return; }
  if (status === 200 && !state.drag && !state.tdrag) askClosure();
}

// The thick sheet's closure of the document shown (the thickness solve: milliseconds for the
// samples, seconds for a big pattern), asked once its view has settled so that no view waits
// for it; dropped if the document changed meanwhile. One at a time: asked again while one is
// out, it asks for the latest document when that one is back.
async function askClosure() {
  if (state.closureBusy) { state.closureAgain = true; return; }
  state.closureBusy = true;
  const doc = clone(state.doc);
  const key = JSON.stringify(doc);
  $('closure').textContent = 'thick sheet: solving the score shifts...';
  let status, json;
  try {
    ({ status, json } = await api('api/closure', { doc }));
  } finally {
    state.closureBusy = false;
  }
  if (state.closureAgain) { state.closureAgain = false; askClosure(); }
  if (JSON.stringify(state.doc) !== key || !state.view) return;
  const t = status === 200 ? json.thickness : null;
  if (t) state.view.report.thickness = t;
  state.closureFor = key;
  $('closure').textContent = t ? closureLine(t) : '';
  $('closure').classList.toggle('stale', !!state.problem);
}

function closureLine(t) {
  const bend = t.after.bending ? `; ${t.after.bending} of ${t.vertices.length} vertices bend (over ${t.bend_above_mm} mm)` : '';
  return `thick sheet (${t.profile}, ${t.thickness_mm} mm): worst misfit ${t.before.worst_mm.toFixed(2)} mm with the scores on the crease lines, `
    + `${t.after.worst_mm.toFixed(2)} mm with them shifted up to ${t.max_shift_mm.toFixed(2)} mm${bend}`
    + `${t.optimal ? '' : ' (the solve stopped at its work budget: shifted as far as it got)'}`;
}

// Valid means what plot takes: a valid pattern, no penetration, every blank space tucked.
// Both views of `view`; a new view shows the designed form, so the slider goes back to 100 %.
function drawViews(view) {
  // While a handle is dragged the CP's faces take no pointer (their hover targets wait for the
  // drag's last view), and a big pattern draws the wedges the 3D view draws.
  cp.show(view, { hover: !(state.drag || state.tdrag), wedges: view3d?.dragWedges(view) ?? null });
  $('fold').value = 100;
  $('fold-value').textContent = '100 %';
  $('fold-note').textContent = '';
  if (view3d) { view3d.strain = null; view3d.show(view); }
}

function verdict(r) {
  const untucked = r.regions.filter((g) => g.kind === 'blank' && !r.fins.some((f) => f.region === g.id));
  return r.cp_valid && r.penetration_free && untucked.length === 0;
}

function render() {
  const s = $('status');
  const dirty = state.doc && JSON.stringify(state.doc) !== JSON.stringify(state.saved);
  const note = state.note ? ` (${state.note})` : '';
  if (state.offline) {
    s.textContent = 'server not answering';
    s.className = 'status bad';
    $('message').textContent = 'the studio server does not answer: is tuckplot studio still running? The page retries every 1.5 s; your edits are kept.';
    $('message').className = 'bad';
  } else if (state.problem) {
    s.textContent = `invalid: ${state.problem.kind}`;
    s.className = 'status bad';
    $('message').textContent = state.problem.message + note;
    $('message').className = 'bad';
  } else if (state.view) {
    const r = state.view.report;
    const ok = verdict(r);
    const size = r.size_3d_mm.map((x) => x.toFixed(1)).join(' x ');
    s.textContent = `${ok ? 'valid' : 'not plottable'}${dirty ? ' (unsaved)' : ''}`;
    s.className = `status ${ok ? 'ok' : 'bad'}`;
    $('message').textContent = (ok ? `folded ${size} mm` : explain(r)) + note;
    $('message').className = ok ? '' : 'bad';
  }
  if (state.saveProblem) $('message').textContent += ` ${state.saveProblem}.`;
  if (state.diskProblem && state.doc) {
    $('message').textContent += ` The file on disk cannot be read (${state.diskProblem.message}): Save asks before replacing it.`;
  }
  // A failed build keeps the last drawing, greyed: it is not what the document gives.
  $('views').classList.toggle('stale', !!(state.problem || state.offline));
  // So is a closure of an earlier document (until the new one's arrives).
  $('closure').classList.toggle('stale', state.closureFor !== JSON.stringify(state.doc) || !!state.problem);
  markLoad();
  for (const id of ['save', 'plot', 'guide', 'export', 'load']) $(id).disabled = state.offline;
  if (state.saveProblem) $('save').disabled = true;
  if (state.view) {
    const t0 = performance.now();
    state.preview = null;
    $('views').classList.remove('preview');
    drawViews(state.view);
    state.renderMs.push(performance.now() - t0);
  }
  $('undo').disabled = !state.undo.length;
  $('redo').disabled = !state.redo.length;
  renderPanel();
}

function explain(r) {
  const open = r.regions.filter((g) => g.kind === 'blank').map((g) => g.id);
  const bad = r.regions.filter((g) => g.kind === 'overlap' || g.kind === 'crossing').map((g) => g.id);
  const parts = [];
  if (bad.length) parts.push(`crease lines intersect at ${bad.join(', ')}`);
  const untucked = open.filter((id) => !r.fins.some((f) => f.region === id));
  if (untucked.length) parts.push(`blank space ${untucked.join(', ')} is not tucked`);
  if (!r.penetration_free) {
    const first = r.penetrations?.[0];
    parts.push(first ? `a fin penetrates: ${first.message}` : 'a fin penetrates');
  }
  return parts.join('; ');
}

// ---- the panel: shape, edits, tucks ---------------------------------------------------

function numberInput(value, onValue, attrs = {}) {
  const i = document.createElement('input');
  i.type = 'number';
  i.value = value;
  Object.assign(i, attrs);
  i.addEventListener('change', () => {
    const v = Number(i.value);
    if (i.value.trim() === '' || !Number.isFinite(v)) { i.classList.add('field-error'); return; }
    i.classList.remove('field-error');
    onValue(v);
  });
  return i;
}

function labelled(text, input) {
  const l = document.createElement('label');
  l.append(text, input);
  return l;
}

function button(text, onClick, title = '') {
  const b = document.createElement('button');
  b.textContent = text;
  b.title = title;
  b.addEventListener('click', onClick);
  return b;
}

function withDoc(edit) {
  const doc = clone(state.doc);
  edit(doc);
  change(doc);
}

// The panel is drawn anew on every change; the control that had the focus gets it back (the
// same place in the panel), so arrow keys and Tab keep working.
function renderPanel() {
  if (!state.doc) return;
  const controls = () => [...$('panel').querySelectorAll('input, select, button')];
  const before = controls();
  const focused = before.indexOf(document.activeElement);
  drawPanel();
  const after = controls();
  if (focused >= 0 && after.length === before.length) after[focused].focus();
}

// The shape's controls as last drawn (JSON of the shape): a drag changes only the edits, and a
// big design's hundreds of ring controls are not drawn again for it.
let drawnShape = null;

function drawPanel() {
  const d = state.doc, sh = d.shape;
  const shapeKey = JSON.stringify(sh);
  if (shapeKey !== drawnShape) {
    drawnShape = shapeKey;
    drawShape(sh);
  }
  renderEdits();
  renderTucks();
}

function drawShape(sh) {
  const shape = $('shape');
  shape.replaceChildren(
    labelled('order N', numberInput(sh.order, (v) => withDoc((x) => { x.shape.order = v; }), { step: 1, min: 3, id: 'order' })),
    labelled('phi (deg)', numberInput(sh.phi_deg, (v) => withDoc((x) => { x.shape.phi_deg = v; }), { step: 0.5, id: 'phi' })),
  );
  sh.radii_mm.forEach((r, k) => {
    const row = document.createElement('div');
    row.className = 'row';
    row.append(`rho_${k + 1}`, numberInput(r, (v) => withDoc((x) => { x.shape.radii_mm[k] = v; }), { step: 0.5 }),
      button('-', () => withDoc((x) => { x.shape.radii_mm.splice(k, 1); if (x.shape.branch) x.shape.branch.splice(Math.max(0, k - 1), 1); }), 'remove this ring'));
    if (sh.branch && k >= 1) {
      const b = document.createElement('select');
      b.innerHTML = '<option value="1">+1</option><option value="-1">-1</option>';
      b.value = String(sh.branch[k - 1]);
      b.title = `branch of step ${k + 1}`;
      b.addEventListener('change', () => withDoc((x) => { x.shape.branch[k - 1] = Number(b.value); }));
      row.append(b);
    }
    shape.append(row);
  });
  shape.append(button('add ring', () => withDoc((x) => {
    const r = x.shape.radii_mm;
    r.push(r[r.length - 1] + (r.length > 1 ? r[r.length - 1] - r[r.length - 2] : 10));
    if (x.shape.branch) x.shape.branch.push(1);
  }), 'a ring of radius one step past the last'));
  const branches = document.createElement('input');
  branches.type = 'checkbox';
  branches.checked = !!sh.branch;
  branches.addEventListener('change', () => withDoc((x) => {
    if (branches.checked) x.shape.branch = x.shape.radii_mm.slice(1).map(() => 1); else delete x.shape.branch;
  }));
  const flat = document.createElement('input');
  flat.type = 'checkbox';
  flat.checked = !!sh.flat_centre;
  flat.addEventListener('change', () => withDoc((x) => { if (flat.checked) x.shape.flat_centre = true; else delete x.shape.flat_centre; }));
  const outside = document.createElement('select');
  outside.innerHTML = '<option>auto</option><option>front</option><option>back</option>';
  outside.value = sh.outside ?? 'auto';
  outside.addEventListener('change', () => withDoc((x) => { if (outside.value === 'auto') delete x.shape.outside; else x.shape.outside = outside.value; }));
  shape.append(labelled('choose branches', branches), labelled('flat centre', flat), labelled('outside', outside));
  const free = document.createElement('div');
  for (const [k, a] of Object.entries(sh.free_angles_deg ?? {})) {
    const row = document.createElement('div');
    row.className = 'row';
    row.append(`free angle at step ${k}`, numberInput(a, (v) => withDoc((x) => { x.shape.free_angles_deg[k] = v; })),
      button('-', () => withDoc((x) => { delete x.shape.free_angles_deg[k]; if (!Object.keys(x.shape.free_angles_deg).length) delete x.shape.free_angles_deg; })));
    free.append(row);
  }
  const step = numberInput('', () => {}, { step: 1, min: 2, placeholder: 'step', title: 'the step vertex i of a degenerate step' });
  const angle = numberInput('', () => {}, { step: 1, placeholder: 'deg', title: 'the free angle, degrees' });
  const addFree = document.createElement('div');
  addFree.className = 'row';
  addFree.append('free angle', step, angle, button('add', () => {
    if (step.value === '' || angle.value === '') return;
    withDoc((x) => { x.shape.free_angles_deg = { ...(x.shape.free_angles_deg ?? {}), [String(Number(step.value))]: Number(angle.value) }; });
  }, 'an angle for a degenerate step (geometry S3)'));
  shape.append(free, addFree);
}

function renderEdits() {
  const box = $('edits');
  box.replaceChildren();
  (state.doc.edit ?? []).forEach((e, k) => {
    const row = document.createElement('div');
    row.className = 'row edit';
    const mode = document.createElement('select');
    mode.innerHTML = '<option>propagate</option><option>freeze</option>';
    mode.value = e.mode ?? 'propagate';
    mode.addEventListener('change', () => withDoc((x) => { x.edit[k].mode = mode.value; }));
    row.append(`P${e.vertex}`,
      numberInput(e.du_mm ?? 0, (v) => withDoc((x) => { x.edit[k].du_mm = v; }), { step: 0.1, title: 'du (mm, radial)' }),
      numberInput(e.dv_mm ?? 0, (v) => withDoc((x) => { x.edit[k].dv_mm = v; }), { step: 0.1, title: 'dv (mm, along z)' }),
      mode, button('x', () => withDoc((x) => { x.edit.splice(k, 1); }), 'remove this edit'));
    box.append(row);
  });
  if (!(state.doc.edit ?? []).length) box.textContent = 'none: drag a handle in the 3D view';
}

function renderTucks() {
  const box = $('tucks');
  box.replaceChildren();
  const sites = state.view?.tucks ?? [];
  if (!sites.length) box.textContent = 'no closed blank region';
  for (const site of sites) {
    const div = document.createElement('div');
    div.className = 'tuck';
    div.dataset.region = site.region;
    const k = (state.doc.tuck ?? []).findIndex((t) => t.region === site.region);
    const spec = k >= 0 ? state.doc.tuck[k] : null;
    const head = document.createElement('div');
    head.append(`${site.region} (m = ${site.m}) `);
    if (site.class) {
      const c = document.createElement('span');
      c.className = site.penetrates ? 'penetrates' : 'class';
      c.textContent = site.penetrates ? `${site.class}, PENETRATES` : site.class;
      head.append(c);
    }
    div.append(head);
    if (!spec) {
      div.append(button('add tuck', () => withDoc((x) => {
        x.tuck = x.tuck ?? [];
        x.tuck.push({ region: site.region, s: Array.from({ length: site.m }, (_, j) => +((j + 1) / (site.m + 1)).toFixed(4)), roots: Array(site.m).fill(1) });
      }), 'fold this blank space into a fin'));
    } else {
      const s = spec.s ?? site.s;
      const roots = spec.roots ?? site.roots;
      s.forEach((v, j) => {
        const row = document.createElement('div');
        row.className = 'row';
        const root = button(`root ${roots[j] > 0 ? '+1' : '-1'}`, () => withDoc((x) => {
          const t = x.tuck[k];
          t.roots = (t.roots ?? roots).slice();
          t.roots[j] = -t.roots[j];
        }), 'the other trilateration root for this t-point');
        root.className = 'root';
        row.append(`t${j + 1}: s`, numberInput(v, (nv) => withDoc((x) => { x.tuck[k].s = (x.tuck[k].s ?? s).slice(); x.tuck[k].s[j] = nv; }), { step: 0.01, min: 0, max: 1 }), root);
        div.append(row);
      });
      // search = true: the build itself searches (prefer needs it, as the design file does).
      const searching = document.createElement('input');
      searching.type = 'checkbox';
      searching.checked = !!spec.search;
      searching.addEventListener('change', () => withDoc((x) => {
        if (searching.checked) x.tuck[k].search = true; else { delete x.tuck[k].search; delete x.tuck[k].prefer; }
      }));
      div.append(labelled('search = true', searching));
      const prefer = document.createElement('select');
      prefer.innerHTML = '<option value="">prefer: any</option><option value="tuck">prefer tuck</option><option value="flap">prefer flap</option><option value="strong">prefer strong</option>';
      prefer.value = spec.prefer ?? '';
      prefer.addEventListener('change', () => withDoc((x) => {
        if (prefer.value) { x.tuck[k].prefer = prefer.value; x.tuck[k].search = true; } else delete x.tuck[k].prefer;
      }));
      const search = button('search', () => runSearch(site.region, prefer.value || null, k), 'try the t-point and root grid (inspect --search) and apply the best');
      search.className = 'search';
      div.append(prefer, search, button('remove', () => withDoc((x) => { x.tuck.splice(k, 1); })));
    }
    box.append(div);
  }
}

// ---- drags -----------------------------------------------------------------------------

// A handle drag edits one [[edit]] table: the last one when it moves the same vertex in the
// same mode, else a new one; the document before the drag is one undo step.
function onDrag(vertex, du, dv, done) {
  if (!state.doc) return;
  const mode = $('mode').value;
  if (!state.drag) {
    const base = clone(state.doc);
    const edits = base.edit ?? [];
    const last = edits[edits.length - 1];
    const reuse = last && last.vertex === vertex && (last.mode ?? 'propagate') === mode && !last.to;
    state.drag = { vertex, base, reuse, du0: reuse ? last.du_mm ?? 0 : 0, dv0: reuse ? last.dv_mm ?? 0 : 0 };
    state.undo.push(clone(state.doc));
    state.redo = [];
  }
  // The drag's last view asks for the thick sheet's closure.
  if (done) { state.drag = null; if ($('readout')) $('readout').textContent = ''; rebuild(); return; }
  const d = state.drag;
  const doc = clone(d.base);
  doc.edit = doc.edit ?? [];
  const e = { vertex, du_mm: round(d.du0 + du), dv_mm: round(d.dv0 + dv) };
  if ($('readout')) $('readout').textContent = `P${vertex}: du ${e.du_mm.toFixed(2)}, dv ${e.dv_mm.toFixed(2)} mm`;
  if (mode !== 'propagate') e.mode = mode;
  if (d.reuse) doc.edit[doc.edit.length - 1] = e; else doc.edit.push(e);
  change(doc, false);
}

function onTPoint(region, j, s, done) {
  if (done) { state.tdrag = null; rebuild(); return; }
  if (!state.tdrag) { state.undo.push(clone(state.doc)); state.redo = []; state.tdrag = true; }
  const doc = clone(state.doc);
  const t = doc.tuck.find((x) => x.region === region);
  t.s = t.s.slice();
  t.s[j] = round(s, 4);
  // Keep the t-points in order along the segment.
  for (let i = 1; i < t.s.length; i++) if (t.s[i] <= t.s[i - 1]) t.s[i] = round(t.s[i - 1] + 0.01, 4);
  change(doc, false);
}

const round = (x, digits = 3) => Number(x.toFixed(digits));

// ---- search, save, commands ------------------------------------------------------------

// The search's entries as a table: the chosen one marked, each row applied by its button (one
// undo step); nothing is applied until a row is picked.
async function runSearch(region, prefer, k) {
  const { status, json } = await api('api/search', { doc: state.doc, region, prefer });
  const box = $('search-table');
  box.hidden = false;
  box.replaceChildren();
  if (status !== 200) { box.textContent = json.problem?.message ?? json.error; return; }
  const head = document.createElement('div');
  head.textContent = json.table.split('\n')[0];
  box.append(head);
  const table = document.createElement('table');
  table.className = 'search';
  table.innerHTML = '<tr><th></th><th>s</th><th>roots</th><th>status</th><th>class</th><th>crossings</th><th></th></tr>';
  json.result.entries.forEach((entry, i) => {
    const tr = document.createElement('tr');
    tr.className = entry.status === 'ok' ? 'ok' : 'no';
    if (i === json.result.best) tr.classList.add('best');
    for (const c of [i === json.result.best ? '*' : '', entry.s.map((x) => x.toFixed(2)).join(', '),
      entry.roots.join(', '), entry.status, entry.class ?? '-', entry.hits]) {
      const td = document.createElement('td');
      td.textContent = c;
      tr.append(td);
    }
    const td = document.createElement('td');
    if (entry.status === 'ok') {
      td.append(button('apply', () => { endPreview(); withDoc((x) => useEntry(x.tuck[k], entry)); },
        'use this entry: its s and roots go into the tuck'));
      // Hovering the row shows the design with it, without applying it.
      tr.addEventListener('pointerenter', () => preview(k, entry));
      tr.addEventListener('pointerleave', endPreview);
    }
    tr.append(td);
    table.append(tr);
  });
  box.append(table);
  state.search = json.result;
}

// A search entry's s and roots in a tuck table.
function useEntry(t, entry) {
  t.s = entry.s.length ? entry.s : t.s;
  t.roots = entry.roots;
  delete t.search;
  delete t.prefer;
}

// The views of the document with a search entry in tuck k, drawn but not applied (the latest
// hover wins; leaving the row draws the document's own view again).
async function preview(k, entry) {
  const doc = clone(state.doc);
  useEntry(doc.tuck[k], entry);
  const mine = (state.previewing = (state.previewing ?? 0) + 1);
  const { status, json } = await api('api/build', { doc });
  if (mine !== state.previewing || status !== 200) return;
  drawViews(json.view);
  state.preview = { s: entry.s, roots: entry.roots };
  $('views').classList.add('preview');
}

function endPreview() {
  state.previewing = (state.previewing ?? 0) + 1;
  if (!state.preview) return;
  state.preview = null;
  $('views').classList.remove('preview');
  if (state.view) drawViews(state.view);
}

async function save() {
  if (state.offline || state.saveProblem) return false;
  if (state.diskProblem && !window.confirm(`The design file on disk cannot be read as a design (${state.diskProblem.message}). Replace it with the page's version?`)) {
    $('message').textContent = 'not saved: the file on disk was left as it is';
    return false;
  }
  const { status, json } = await api('api/save', { doc: state.doc });
  if (status !== 200) {
    $('message').textContent = `not saved: ${json.problem?.message ?? json.error}`;
    $('message').className = 'bad';
    return false;
  }
  state.saved = clone(state.doc);
  state.mtime = json.mtime;
  state.diskProblem = null;
  render();
  return true;
}

async function runCommand(action, format) {
  if (JSON.stringify(state.doc) !== JSON.stringify(state.saved) && !(await save())) return;
  $('result').textContent = `running ${action}...`;
  const { json } = await api('api/run', { action, format });
  const box = $('result');
  box.replaceChildren();
  const head = document.createElement('div');
  head.className = json.ok ? '' : 'bad';
  head.textContent = `${action}: ${json.ok ? `wrote ${json.files.length} files into ${json.folder}` : json.message}`;
  box.append(head);
  // What the command line would have printed (its notes and warnings).
  if (json.ok && json.message) {
    const notes = document.createElement('pre');
    notes.className = 'notes';
    notes.textContent = json.message;
    box.append(notes);
  }
  const m = json.manifest;
  if (m) {
    const steps = document.createElement('ol');
    for (const r of m.run_order) {
      const li = document.createElement('li');
      li.textContent = `${r.job}: ${r.what ?? r.step}`;
      steps.append(li);
    }
    box.append(steps);
  }
  const table = document.createElement('table');
  table.className = 'manifest';
  table.innerHTML = '<tr><th>file</th><th>strokes</th><th>travel mm</th><th>time s</th></tr>';
  for (const name of json.files) {
    const e = m?.files.find((f) => f.file === name) ?? {};
    const tr = document.createElement('tr');
    const a = document.createElement('a');
    a.href = `out/${encodeURIComponent(name)}`;
    a.target = '_blank';
    a.textContent = name;
    const td = document.createElement('td');
    td.append(a);
    tr.append(td);
    for (const k of ['strokes', 'travel_mm', 'estimated_s']) {
      const c = document.createElement('td');
      c.textContent = e[k] ?? '';
      tr.append(c);
    }
    table.append(tr);
  }
  box.append(table);
  state.lastRun = json;
}

function undo() {
  if (!state.undo.length) return;
  state.redo.push(clone(state.doc));
  state.doc = state.undo.pop();
  rebuild();
}

function redo() {
  if (!state.redo.length) return;
  state.undo.push(clone(state.doc));
  state.doc = state.redo.pop();
  rebuild();
}

// A file changed on disk by someone else: load it (the page's document stays one undo away).
async function watch() {
  const { json } = await api('api/changed');
  if (json.mtime && state.mtime && json.mtime !== state.mtime && !state.inflight) {
    if (state.doc) { state.undo.push(clone(state.doc)); state.redo = []; }
    await load();
    // Said beside whatever the reloaded design gives (its own error stays on screen).
    state.note = state.diskProblem ? null : 'the file changed on disk: reloaded; Undo brings your version back';
    render();
    state.note = null;
  }
}

// The fold slider: a state of the simulated fold path of the document shown, the path asked
// of the server once per document and drawn from the stored states after that.
async function foldPath() {
  const key = JSON.stringify(state.doc);
  if (state.fold && state.fold.key === key) return state.fold;
  $('fold-note').textContent = 'simulating the fold...';
  const { status, json } = await api('api/fold', { doc: clone(state.doc) });
  state.fold = status === 200
    ? { key, states: json.states, report: json.report }
    : { key, error: json.error ?? json.problem?.message ?? 'no fold path' };
  return state.fold;
}

async function showFold() {
  const percent = Number($('fold').value);
  $('fold-value').textContent = `${percent} %`;
  if (!view3d || !state.view) return;
  if (percent >= 100) {
    $('fold-note').textContent = '';
    view3d.strain = null;
    view3d.show(state.view);
    return;
  }
  const fold = await foldPath();
  if (fold.error) { $('fold-note').textContent = fold.error; return; }
  if (Number($('fold').value) !== percent) return; // the slider moved on meanwhile
  const t0 = performance.now();
  const near = (s) => Math.abs(s.percent - percent);
  const at = fold.states.reduce((a, b) => (near(b) < near(a) ? b : a));
  view3d.strain = at.face_strain;
  view3d.strainMax = Math.max(...fold.states.flatMap((x) => x.face_strain));
  view3d.show(state.view, at.positions);
  state.foldMs.push(performance.now() - t0);
  const r = fold.report;
  $('fold-note').textContent = `simulated, ${r.order}: edges stretch ${r.max_strain_percent.toFixed(2)} % at most`
    + (r.reaches_folded_form ? '' : '; it falls short of the folded form');
}

// Will it hold? The folded part of the document shown under the default load (api/load, as
// `tuckplot load`): the curve and the part shaded by strain energy, and the verdict.
async function showLoad() {
  if (!state.doc) return;
  const analysed = JSON.stringify(state.doc);
  $('load-box').hidden = false;
  $('load-note').textContent = 'analysing the folded part under 13 kg...';
  const { status, json } = await api('api/load', { doc: clone(state.doc) });
  if (status !== 200) {
    state.load = { error: json.error ?? json.problem?.message ?? 'no analysis', doc: analysed };
    $('load-note').textContent = state.load.error;
    $('load-curve').removeAttribute('src');
    $('load-energy').removeAttribute('src');
    return;
  }
  const svg = (text) => `data:image/svg+xml;charset=utf-8,${encodeURIComponent(text)}`;
  $('load-curve').src = svg(json.curve_svg);
  $('load-energy').src = svg(json.energy_svg);
  const r = json.report;
  state.load = { report: r, doc: analysed };
  $('load-note').textContent = (r.holds
    ? `holds ${r.load_n.toFixed(1)} N: it sinks ${r.deflection_mm.toFixed(2)} mm`
    : `collapses at ${r.collapse_load_n?.toFixed(1) ?? '?'} N, under the ${r.load_n.toFixed(1)} N asked for`)
    + ` (${r.feet} feet, ${r.profile}; linear ${r.linear_deflection_mm.toFixed(2)} mm)`;
  markLoad();
}

// A load analysis of an earlier document stays, greyed and said to be so.
function markLoad() {
  const stale = !!state.load && state.load.doc !== JSON.stringify(state.doc);
  $('load-box').classList.toggle('stale', stale);
  $('load-stale').hidden = !stale;
}

$('load').addEventListener('click', showLoad);
$('xray').addEventListener('change', () => view3d?.setXray($('xray').checked));
// Colour the folded form by fin class, by angle sum (the crease pattern's colours) or by the
// strain of the fold state shown.
$('colour').addEventListener('change', () => {
  if (!view3d) return;
  view3d.colourBy = $('colour').value;
  showFold();
});
$('fold').addEventListener('input', showFold);
$('undo').addEventListener('click', undo);
$('redo').addEventListener('click', redo);
$('save').addEventListener('click', save);
$('plot').addEventListener('click', () => runCommand('plot'));
$('guide').addEventListener('click', () => runCommand('guide'));
$('export').addEventListener('click', () => runCommand('export', $('export-format').value));
document.addEventListener('keydown', (e) => {
  if (!(e.ctrlKey || e.metaKey) || e.target.tagName === 'INPUT') return;
  if (e.key === 'z' && !e.shiftKey) { e.preventDefault(); undo(); }
  if ((e.key === 'z' && e.shiftKey) || e.key === 'y') { e.preventDefault(); redo(); }
  if (e.key === 's') { e.preventDefault(); save(); }
});
setInterval(watch, 1500);

state.ready = load().then(start3d);
window.studioApi = { save, runCommand, runSearch, undo, redo, showFold, showLoad, view3d: () => view3d };
