// The crease pattern as SVG: the sheet and its margins, regions (blank spaces shaded and
// named, overlaps and crossings red), creases by kind, the vertices p_i coloured by their angle
// sums (the value on hover), and a handle on every t-point that drags along its segment.

const NS = 'http://www.w3.org/2000/svg';
// The crease kinds' colours: the server's table (`crease_colours` of api/design), set at load.
export const CREASE = {};
const FIN = { flap: '#f4a261', tuck: '#2a9d8f', on_surface: '#e9c46a', mixed: '#e63946' };
const REGION = {
  blank: ['#fff3b0', '#b8860b'], open_blank: ['#e8e8e8', '#888'],
  overlap: ['#ff000055', '#c00'], crossing: ['#ff000055', '#c00'],
};

// Past this many creases they are drawn as one path per kind, not anti-aliased, with no crease
// hover: thousands of SVG elements take longer to build than a view may, and anti-aliased
// strokes longer to paint (an N = 48 x 200 design has 28 704 creases).
export const CREASE_ELEMENTS = 4000;
// The faces' hover targets are added this many per frame after the drawing, so a big pattern
// shows at once and becomes hoverable over the next frames (a new view cancels the rest).
export const FACES_PER_FRAME = 3000;

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// A vertex by its angle sum, as the library classifies it: 360 deg (developable), less (a gap:
// a blank space opens) or more (excess: faces overlap).
const SUM_COLOUR = { developable: '#2ca02c', gap: '#1f77b4', excess: '#d62728', boundary: '#777' };

export class CpView {
  // `onTPoint(region, j, s, done)`: the j-th t-point of a region dragged to parameter s.
  constructor(box, onTPoint) {
    this.box = box;
    this.onTPoint = onTPoint;
    // Set by the page: `onHover({ face } | { crease: [a, b] } | { vertex } | null)` (mesh
    // indices) as the pointer crosses a face, crease or vertex, for the 3D view's highlight.
    this.onHover = () => {};
    this.svg = el('svg', { xmlns: NS }, box);
    this.drag = null;
    // Zoom (the wheel, about the cursor) and pan (drag the background); a double click resets.
    this.zoom = { k: 1, dx: 0, dy: 0 };
    this.pan = null;
    this.svg.addEventListener('pointermove', (e) => this.move(e));
    this.svg.addEventListener('pointerup', () => this.up());
    this.svg.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    this.svg.addEventListener('pointerdown', (e) => {
      if (this.drag || e.target.classList.contains('tpoint')) return;
      this.pan = { x: e.clientX, y: e.clientY, dx: this.zoom.dx, dy: this.zoom.dy };
      this.svg.setPointerCapture(e.pointerId);
    });
    this.svg.addEventListener('dblclick', () => { this.zoom = { k: 1, dx: 0, dy: 0 }; this.applyZoom(); });
  }

  // The viewBox: the whole sheet at zoom 1, else a window k times smaller moved by (dx, dy).
  applyZoom() {
    const b = this.base;
    if (!b) return;
    const { k, dx, dy } = this.zoom;
    const w = b.w / k, h = b.h / k;
    const cx = b.x + b.w / 2 + dx, cy = b.y + b.h / 2 + dy;
    this.svg.setAttribute('viewBox', `${cx - w / 2} ${cy - h / 2} ${w} ${h}`);
  }

  // Model units per screen pixel at the current zoom.
  perPixel() {
    const r = this.svg.getBoundingClientRect();
    const b = this.base;
    return Math.max(b.w / this.zoom.k / r.width, b.h / this.zoom.k / r.height);
  }

  wheel(e) {
    if (!this.base) return;
    e.preventDefault();
    const r = this.svg.getBoundingClientRect();
    const per = this.perPixel();
    // The point under the cursor, relative to the window's centre, stays under it.
    const px = (e.clientX - (r.left + r.width / 2)) * per;
    const py = (e.clientY - (r.top + r.height / 2)) * per;
    const k = Math.min(64, Math.max(1, this.zoom.k * (e.deltaY < 0 ? 1.25 : 0.8)));
    const f = this.zoom.k / k;
    this.zoom.dx += px * (1 - f);
    this.zoom.dy += py * (1 - f);
    this.zoom.k = k;
    if (k === 1) { this.zoom.dx = 0; this.zoom.dy = 0; }
    this.applyZoom();
  }

  // Draw `view`; `hover`: with the faces' hover targets (added over the next frames);
  // `wedges(copy)`: the wedges whose creases are drawn (a drag of a big pattern), else all.
  show(view, { hover = true, wedges = null } = {}) {
    const svg = this.svg;
    if (this.detail) cancelAnimationFrame(this.detail);
    this.detail = null;
    svg.replaceChildren();
    const [w, h] = view.report.size_cp_mm;
    const [lo] = view.report.bbox_cp_mm;
    const sheet = view.sheet;
    // The pattern centred on the sheet, as a plot places it (when it fits).
    const cx = lo[0] + w / 2, cy = lo[1] + h / 2;
    const sw = Math.max(sheet.w, w), sh = Math.max(sheet.h, h);
    const pad = 0.04 * Math.max(sw, sh);
    this.base = { x: cx - sw / 2 - pad, y: -(cy + sh / 2) - pad, w: sw + 2 * pad, h: sh + 2 * pad };
    this.applyZoom();
    this.scale = Math.max(sw, sh) / 600;
    const g = el('g', { transform: 'scale(1,-1)' }, svg);
    this.g = g;
    const stroke = (k) => `${k * this.scale}`;
    el('rect', { x: cx - sheet.w / 2, y: cy - sheet.h / 2, width: sheet.w, height: sheet.h,
      fill: '#fbfaf7', stroke: '#999', 'stroke-width': stroke(1) }, g);
    el('rect', { x: cx - sheet.w / 2 + sheet.margin, y: cy - sheet.h / 2 + sheet.margin,
      width: sheet.w - 2 * sheet.margin, height: sheet.h - 2 * sheet.margin, fill: 'none',
      stroke: '#bbb', 'stroke-dasharray': `${4 * this.scale} ${3 * this.scale}`, 'stroke-width': stroke(0.8) }, g);
    // Every face, clear, to take the pointer for the linked highlight; under the regions, so a
    // blank space keeps its own name on hover. Added FACES_PER_FRAME at a time.
    this.faces = [];
    const under = el('g', { class: 'faces' }, g);
    const addFaces = (from) => {
      const to = Math.min(view.faces.length, from + FACES_PER_FRAME);
      for (let k = from; k < to; k += 1) {
        const p = el('polygon', { points: view.faces[k].v.map((v) => view.cp[v].join(',')).join(' '), class: 'face' }, under);
        p.addEventListener('pointerenter', () => this.onHover({ face: k }));
        p.addEventListener('pointerleave', () => this.onHover(null));
        this.faces.push(p);
      }
      this.detail = to < view.faces.length ? requestAnimationFrame(() => addFaces(to)) : null;
    };
    if (hover) addFaces(0);
    const tucked = Object.fromEntries(view.tucks.filter((t) => t.class).map((t) => [t.region, t]));
    for (const r of view.regions) {
      let [fill, line] = REGION[r.kind] ?? ['#eee', '#999'];
      // A tucked blank space takes its fin's colour (red if the fin penetrates).
      const fin = tucked[r.id];
      if (fin) fill = fin.penetrates ? '#ff000055' : `${FIN[fin.class] ?? '#cccccc'}66`;
      for (const poly of r.copies) {
        const p = el('polygon', { points: poly.map((q) => q.join(',')).join(' '), fill,
          stroke: line, 'stroke-width': stroke(0.6), class: `region ${r.kind}` }, g);
        el('title', {}, p).textContent = `${r.id}: ${r.kind.replace('_', ' ')}${fin ? `, tucked as a ${fin.class}` : ''}`;
      }
    }
    // The faces of a crossing pair (inspect's penetrations, every copy), red under the creases.
    for (const f of view.faces.filter((x) => x.penetrates)) {
      const p = el('polygon', { points: f.v.map((v) => view.cp[v].join(',')).join(' '),
        fill: '#e6394688', stroke: 'none', class: 'penetrating' }, g);
      el('title', {}, p).textContent = 'this face crosses another in the folded form';
    }
    const width = (kind) => stroke(kind === 'boundary' ? 1.2 : 0.9);
    // The vertices of the faces in the wedges drawn: a crease is drawn when both its ends are.
    let held = null;
    if (wedges) {
      held = new Uint8Array(view.cp.length);
      for (const f of view.faces) if (wedges(f.copy)) for (const v of f.v) held[v] = 1;
    }
    if (view.creases.length > CREASE_ELEMENTS) {
      const paths = {};
      for (const [a, b, kind] of view.creases) {
        if (held && !(held[a] && held[b])) continue;
        const [p, q] = [view.cp[a], view.cp[b]];
        (paths[kind] ??= []).push(`M${p[0]} ${p[1]}L${q[0]} ${q[1]}`);
      }
      for (const [kind, d] of Object.entries(paths)) {
        el('path', { d: d.join(''), stroke: CREASE[kind] ?? '#777', fill: 'none',
          'stroke-width': width(kind), 'shape-rendering': 'optimizeSpeed', class: `crease ${kind}` }, g);
      }
    } else {
      for (const [a, b, kind] of view.creases) {
        const [p, q] = [view.cp[a], view.cp[b]];
        const line = el('line', { x1: p[0], y1: p[1], x2: q[0], y2: q[1], stroke: CREASE[kind] ?? '#777',
          'stroke-width': width(kind), class: `crease ${kind}` }, g);
        line.addEventListener('pointerenter', () => this.onHover({ crease: [a, b] }));
        line.addEventListener('pointerleave', () => this.onHover(null));
      }
    }
    for (const r of view.regions) {
      const c = centroid(r.copies[0]);
      this.text(c, r.id, r.kind === 'blank' ? '#8a6d00' : '#900');
    }
    for (const v of view.report.vertices) {
      const k = v.class;
      const dot = el('circle', { cx: v.p[0], cy: v.p[1], r: 3.2 * this.scale,
        fill: SUM_COLOUR[k], stroke: '#fff', 'stroke-width': stroke(0.8), class: `vertex ${k}`,
        'data-vertex': v.index }, g);
      const sum = v.angle_sum_deg === null ? 'on the boundary' : `angle sum ${v.angle_sum_deg.toFixed(6)} deg`;
      el('title', {}, dot).textContent = `p${v.index}: ${sum} (${v.class})`;
      // The mesh vertex at p_i, for the 3D view's highlight.
      dot.addEventListener('pointerenter', () => this.onHover({ vertex: nearest(view.cp, v.p) }));
      dot.addEventListener('pointerleave', () => this.onHover(null));
    }
    for (const t of view.tucks) {
      el('line', { x1: t.a[0], y1: t.a[1], x2: t.b[0], y2: t.b[1], stroke: '#6a0dad',
        'stroke-width': stroke(0.8), 'stroke-dasharray': `${2 * this.scale} ${2 * this.scale}` }, g);
      t.t.forEach((p, j) => {
        const dot = el('circle', { cx: p[0], cy: p[1], r: 4.5 * this.scale, fill: '#6a0dad',
          class: 'tpoint', 'data-region': t.region, 'data-j': j, style: 'cursor: grab' }, g);
        el('title', {}, dot).textContent = `${t.region} t${j + 1}: s = ${t.s[j].toFixed(3)}`;
        dot.addEventListener('pointerdown', (e) => {
          this.drag = { site: t, j };
          this.svg.setPointerCapture(e.pointerId);
        });
      });
    }
    const fit = sheet.fits ? 'fits one sheet' : `${sheet.tiles[0]} x ${sheet.tiles[1]} tiles`;
    // Above the sheet or the pattern, whichever reaches higher (never over the creases).
    this.label(`sheet ${sheet.w} x ${sheet.h} mm, margin ${sheet.margin} mm: ${fit}`,
      cx - sw / 2, cy + sh / 2 + pad * 0.3);
  }

  // The linked highlight from the 3D view: `{ face }` or null.
  highlight(what) {
    for (const p of this.svg.querySelectorAll('.linked')) p.classList.remove('linked');
    if (what?.face !== undefined) this.faces?.[what.face]?.classList.add('linked');
  }

  text(at, s, colour) {
    const t = el('text', { x: at[0], y: -at[1], 'font-size': 11 * this.scale, fill: colour,
      'text-anchor': 'middle', transform: 'scale(1,-1)' }, this.g);
    t.textContent = s;
  }

  label(s, x, y) {
    const t = el('text', { x, y: -y, 'font-size': 12 * this.scale, fill: '#555', transform: 'scale(1,-1)' }, this.g);
    t.textContent = s;
  }

  move(e) {
    if (this.pan) {
      const per = this.perPixel();
      this.zoom.dx = this.pan.dx - (e.clientX - this.pan.x) * per;
      this.zoom.dy = this.pan.dy - (e.clientY - this.pan.y) * per;
      this.applyZoom();
      return;
    }
    if (!this.drag) return;
    const pt = this.svg.createSVGPoint();
    pt.x = e.clientX; pt.y = e.clientY;
    const p = pt.matrixTransform(this.g.getScreenCTM().inverse());
    const { a, b } = this.drag.site;
    const d = [b[0] - a[0], b[1] - a[1]];
    const s = ((p.x - a[0]) * d[0] + (p.y - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]);
    this.onTPoint(this.drag.site.region, this.drag.j, Math.min(0.98, Math.max(0.02, s)), false);
  }

  up() {
    this.pan = null;
    if (!this.drag) return;
    const { site, j } = this.drag;
    this.drag = null;
    this.onTPoint(site.region, j, null, true);
  }
}

// The index of the point of `points` nearest to `p`.
function nearest(points, p) {
  let best = 0, d = Infinity;
  points.forEach((q, k) => {
    const e = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
    if (e < d) { d = e; best = k; }
  });
  return best;
}

function centroid(poly) {
  const n = poly.length || 1;
  return [poly.reduce((a, p) => a + p[0], 0) / n, poly.reduce((a, p) => a + p[1], 0) / n];
}
