// The folded form in three.js: shaded faces (fins by class), creases by kind, and a handle on
// every editable vertex P_k that drags in P_k's own symmetry plane only (u radial, v along z).
// The geometry comes from the server; this file only draws it and turns drags into (du, dv).

import * as THREE from 'three';
import { OrbitControls } from './OrbitControls.js';

export const FACE_COLOURS = {
  surface: 0xd9d3c3, flap: 0xf4a261, tuck: 0x2a9d8f, on_surface: 0xe9c46a, mixed: 0xe63946,
};
// A face of a crossing pair, and the segments where fins cross (drawn through the surface).
export const PENETRATION = 0xe63946;
// The crease kinds' colours: the server's table, set by the page before the first view.
export const CREASE_COLOURS = {};
// Past this many faces, a drag's views draw only the wedges nearest the dragged handle, about
// this many faces, and the whole form comes back on release (each view of an N = 48 x 200
// design would otherwise draw 19 104 faces).
export const DRAG_FACES = 4000;

export class View3D {
  // `onDrag(vertex, du, dv, done)`: a handle moved by (du, dv) mm from where the drag began;
  // `done` (with du, dv null) when it is let go.
  constructor(box, onDrag) {
    this.box = box;
    this.onDrag = onDrag;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0xf4f2ec);
    box.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, 1, 1, 100000);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -2, 3);
    this.camera.add(sun);
    this.scene.add(this.camera);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());
    this.mesh = null;
    this.lines = null;
    this.handles = new THREE.Group();
    this.scene.add(this.handles);
    // The handles' names, kept over the canvas where their handles are drawn.
    this.labels = document.createElement('div');
    this.labels.className = 'handle-labels';
    box.appendChild(this.labels);
    // The linked highlight: a face, crease or vertex the pointer is on here or in the CP.
    this.mark = new THREE.Group();
    this.mark.renderOrder = 8;
    this.scene.add(this.mark);
    this.selected = null;
    this.hovered = null;
    // Set by the page: `onHover({ face } | null)` as the pointer crosses the form, and
    // `uOnly(handle)`: whether this handle's drag keeps dv = 0.
    this.onHover = () => {};
    this.uOnly = () => false;
    // What the faces are coloured by (`class`, `sums`, `strain`) and, for `strain`, each face's
    // strain in the state shown and the path's largest (set by the page).
    this.colourBy = 'class';
    this.strain = null;
    this.framed = false;
    this.drag = null;
    this.raycaster = new THREE.Raycaster();
    const el = this.renderer.domElement;
    el.addEventListener('pointerdown', (e) => this.pointerDown(e));
    el.addEventListener('pointermove', (e) => this.pointerMove(e));
    el.addEventListener('pointerup', () => this.pointerUp());
    new ResizeObserver(() => this.resize()).observe(box);
    this.resize();
  }

  // X-ray: the faces see-through, so tucks inside the form show.
  setXray(on) {
    this.xray = on;
    this.applyXray();
    this.render();
  }

  // The faces' material as x-ray says, changed (and its shader rebuilt) only when it differs.
  applyXray() {
    if (!this.mesh) return;
    const m = this.mesh.material, on = !!this.xray;
    if (m.userData.xray === on) return;
    m.userData.xray = on;
    m.transparent = on;
    m.opacity = on ? 0.35 : 1;
    m.depthWrite = !on;
    m.needsUpdate = true;
  }

  resize() {
    const w = this.box.clientWidth || 400, h = this.box.clientHeight || 300;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (this.soon) { cancelAnimationFrame(this.soon); this.soon = null; }
    this.renderer.render(this.scene, this.camera);
    this.placeLabels();
  }

  // A render at the next frame (pointer moves come faster than a big form draws): one however
  // many are asked for before it.
  renderSoon() {
    if (!this.soon) this.soon = requestAnimationFrame(() => { this.soon = null; this.render(); });
  }

  // Each label beside its vertex's handle nearest the camera (the front wedge's, where the
  // names do not crowd), hidden when that is behind the camera.
  placeLabels() {
    const r = this.renderer.domElement.getBoundingClientRect();
    const eye = this.camera.position;
    for (const label of this.labels.children) {
      const vertex = Number(label.dataset.vertex);
      let s = null;
      for (const c of this.handles.children) {
        if (c.userData.vertex === vertex && (!s || c.position.distanceTo(eye) < s.position.distanceTo(eye))) s = c;
      }
      const v = s ? s.position.clone().project(this.camera) : null;
      label.hidden = !v || v.z > 1;
      if (label.hidden) continue;
      label.style.left = `${((v.x + 1) / 2) * r.width + 7}px`;
      label.style.top = `${((1 - v.y) / 2) * r.height - 18}px`;
    }
  }

  // Draw a view (`folded`, `faces`, `creases`, `handles` of the server's view), or its mesh at
  // `positions` (a state of the fold path, without handles). The buffers and materials are
  // kept and written in place while the mesh keeps its size (a drag, the fold slider).
  show(view, positions = null) {
    const at = positions ?? view.folded;
    this.view = positions ? null : view;
    this.mark.clear();
    const c = new THREE.Color();
    const faces = this.buffers('mesh', view.faces.length * 9, () => new THREE.Mesh(
      new THREE.BufferGeometry(),
      new THREE.MeshLambertMaterial({
        vertexColors: true, side: THREE.DoubleSide, flatShading: true,
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
      }),
    ));
    const paint = this.painter(view);
    // Faces left out (by the drag's budget) are written degenerate, so the buffers keep their
    // size; so are the creases whose ends no drawn face holds.
    const drawn = this.dragWedges(view);
    const held = drawn ? new Uint8Array(at.length) : null;
    view.faces.forEach((f, k) => {
      const on = !drawn || drawn(f.copy);
      f.v.forEach((v, j) => {
        paint(f, k, j, c);
        if (on) faces.pos.set(at[v], k * 9 + j * 3);
        else faces.pos.fill(0, k * 9 + j * 3, k * 9 + j * 3 + 3);
        faces.col.set([c.r, c.g, c.b], k * 9 + j * 3);
        if (on && held) held[v] = 1;
      });
    });
    const lines = this.buffers('lines', view.creases.length * 6, () => new THREE.LineSegments(
      new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true }),
    ));
    view.creases.forEach(([a, b, kind], k) => {
      if (held && !(held[a] && held[b])) {
        lines.pos.fill(0, k * 6, k * 6 + 6);
      } else {
        lines.pos.set(at[a], k * 6);
        lines.pos.set(at[b], k * 6 + 3);
      }
      c.setHex(CREASE_COLOURS[kind] ?? 0x777777);
      lines.col.set([c.r, c.g, c.b, c.r, c.g, c.b], k * 6);
    });
    this.applyXray();
    // The crossings belong to the folded form: none on a state of the fold path.
    const crossings = positions ? [] : (view.crossings ?? []);
    const marks = this.buffers('crossings', crossings.length * 6, () => {
      const m = new THREE.LineSegments(new THREE.BufferGeometry(),
        new THREE.LineBasicMaterial({ color: PENETRATION, depthTest: false }));
      m.renderOrder = 5;
      return m;
    });
    crossings.forEach(([a, b], k) => {
      marks.pos.set(a, k * 6);
      marks.pos.set(b, k * 6 + 3);
    });
    for (const g of [faces.geometry, lines.geometry, marks.geometry]) {
      g.attributes.position.needsUpdate = true;
      g.attributes.color.needsUpdate = true;
      g.computeBoundingSphere();
    }
    const sphere = faces.geometry.boundingSphere;
    // The handles' size is the whole form's (a drag's view holds only some wedges).
    if (!view.near || !this.handleSize) this.handleSize = (sphere.radius || 100) * 0.025;
    if (!this.drag) this.showHandles(positions ? [] : view.handles);
    if (!this.framed) this.frame(sphere);
    this.render();
  }

  // While a handle of a big form is dragged: the wedges its views hold, `{ copy, reach }` (those
  // within reach of the dragged copy, about DRAG_FACES faces in all), asked of the server so a
  // view sends and draws only them; null for the whole form.
  dragNear(view) {
    if (!this.drag || view.order * view.wedge_faces <= DRAG_FACES) return null;
    return { copy: this.drag.handle.userData.copy, reach: Math.max(1, Math.floor(DRAG_FACES / view.wedge_faces / 2)) };
  }

  // Which of a view's wedges to draw (by a face's `copy`): during a drag, a whole view (one
  // asked before the drag began) draws those dragNear holds; null draws every face.
  dragWedges(view) {
    const near = view.near ? null : this.dragNear(view);
    if (!near) return null;
    return (copy) => {
      const d = Math.abs(copy - near.copy) % view.order;
      return Math.min(d, view.order - d) <= near.reach;
    };
  }

  // How corner j of face k is coloured (into `c`), by `colourBy`: the fin class; the angle sum
  // at its vertex less 360 deg (green developable, blue a gap, red an excess, full at 5 deg;
  // grey on the boundary and at t-points); or the largest edge strain of the fold state shown
  // (white none, red the path's largest, by the square root so small strains show). The
  // legend says which.
  painter(view) {
    const legend = this.box.querySelector('#legend');
    const say = (text) => { if (legend) legend.textContent = text; };
    const blend = (from, to, t, c) => c.setHex(from).lerp(new THREE.Color(to), Math.min(1, Math.max(0, t)));
    if (this.colourBy === 'sums') {
      const offs = view.faces.flatMap((f) => f.sum_off_deg).filter((d) => d !== null);
      const worst = offs.reduce((a, d) => Math.max(a, Math.abs(d)), 0);
      say(`angle sum - 360 deg: green 0, blue a gap, red an excess (full at 5 deg; largest ${worst.toFixed(2)} deg)`);
      return (f, k, j, c) => {
        const d = f.sum_off_deg[j];
        if (d === null) c.setHex(0xcfcfcf);
        else if (Math.abs(d) < 1e-6) c.setHex(0x2ca02c);
        else blend(0xe8e8e8, d < 0 ? 0x1f77b4 : 0xd62728, 0.25 + Math.abs(d) / 5, c);
      };
    }
    if (this.colourBy === 'strain') {
      const max = Math.max(this.strainMax ?? 0, 1e-6);
      say(this.strain
        ? `strain of this fold state: white 0, red ${(100 * max).toFixed(2)} % (the path's largest; shaded by its square root)`
        : 'strain: the designed form is not stretched (0 %); move the fold slider to see a state');
      return (f, k, j, c) => (this.strain ? blend(0xffffff, 0xd62728, Math.sqrt(this.strain[k] / max), c) : c.setHex(0xffffff));
    }
    say('');
    return (f, k, j, c) => c.setHex(f.penetrates ? PENETRATION : (FACE_COLOURS[f.class] ?? 0x999999));
  }

  // The object `key` with position and colour buffers of `n` floats: the old one if it has
  // that size; else the old object and material with new buffers (a material made again is a
  // shader compiled again: seconds in software GL, at every drag of a big form), or a new one
  // from `make`. (Flat shading needs no normals.)
  buffers(key, n, make) {
    let object = this[key];
    if (!object || object.geometry.attributes.position.count * 3 !== n) {
      if (object) {
        object.geometry.dispose();
        object.geometry = new THREE.BufferGeometry();
      } else {
        object = make();
        this[key] = object;
        this.scene.add(object);
      }
      object.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n), 3));
      object.geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n), 3));
    }
    const g = object.geometry;
    return { geometry: g, pos: g.attributes.position.array, col: g.attributes.color.array };
  }

  // A handle on every wedge copy of each vertex: a faint sphere drawn through the surface (so a
  // handle behind it can still be taken) holding a solid one that the surface hides (the depth
  // cue). Wedge 0's are larger; each vertex is named at its handle nearest the camera; an
  // edited vertex is orange; the selected one is
  // larger and blue, in every wedge.
  showHandles(handles) {
    for (const s of this.handles.children) { s.material.dispose(); s.children[0].material.dispose(); }
    this.handles.clear();
    this.labels.replaceChildren();
    // One sphere for all of them.
    this.sphere?.dispose();
    this.sphere = new THREE.SphereGeometry(this.handleSize, 16, 12);
    for (const h of handles) {
      const colour = this.handleColour(h);
      const ghost = new THREE.Mesh(
        this.sphere,
        new THREE.MeshBasicMaterial({ color: colour, depthTest: false, transparent: true, opacity: 0.3 }),
      );
      ghost.renderOrder = 10;
      const solid = new THREE.Mesh(ghost.geometry, new THREE.MeshBasicMaterial({ color: colour }));
      solid.renderOrder = 11;
      ghost.add(solid);
      ghost.position.set(...h.at);
      ghost.userData = h;
      this.scaleHandle(ghost);
      this.handles.add(ghost);
      if (h.copy === 0) {
        const label = document.createElement('span');
        label.dataset.vertex = h.vertex;
        label.textContent = `P${h.vertex}${h.edited ? ' (edited)' : ''}`;
        label.className = h.edited ? 'edited' : '';
        this.labels.append(label);
      }
    }
  }

  handleColour(h) {
    if (h.vertex === this.selected) return 0x1f6feb;
    return h.edited ? 0xe8590c : 0x6a0dad;
  }

  scaleHandle(s) {
    const h = s.userData;
    const k = (h.copy === 0 ? 1 : 0.7) * (h.vertex === this.selected || h.vertex === this.hovered ? 1.5 : 1);
    s.scale.setScalar(k);
  }

  // Select (or hover) a vertex: its handles in every wedge grow, the selected one turns blue.
  restyleHandles() {
    for (const s of this.handles.children) {
      const c = this.handleColour(s.userData);
      s.material.color.setHex(c);
      s.children[0].material.color.setHex(c);
      this.scaleHandle(s);
    }
    for (const label of this.labels.children) {
      label.classList.toggle('selected', Number(label.dataset.vertex) === this.selected);
    }
  }

  // The linked highlight from the crease pattern: `{ face }`, `{ crease: [a, b] }` or
  // `{ vertex }` (mesh indices), or null to clear it.
  highlight(what) {
    this.mark.clear();
    const view = this.view;
    if (what && view) {
      const at = (v) => new THREE.Vector3(...view.folded[v]);
      const material = { color: 0xffd400, depthTest: false, transparent: true, opacity: 0.75 };
      let object = null;
      if (what.face !== undefined) {
        const g = new THREE.BufferGeometry().setFromPoints(view.faces[what.face].v.map(at));
        object = new THREE.Mesh(g, new THREE.MeshBasicMaterial({ ...material, side: THREE.DoubleSide }));
      } else if (what.crease) {
        const g = new THREE.BufferGeometry().setFromPoints(what.crease.map(at));
        object = new THREE.Line(g, new THREE.LineBasicMaterial({ ...material, opacity: 1, linewidth: 3 }));
      } else if (what.vertex !== undefined) {
        object = new THREE.Mesh(new THREE.SphereGeometry(this.handleSize * 0.8, 12, 8),
          new THREE.MeshBasicMaterial(material));
        object.position.copy(at(what.vertex));
      }
      if (object) { object.renderOrder = 8; this.mark.add(object); }
    }
    this.render();
  }

  frame(sphere) {
    // Far enough that the sphere fits the narrower of the two fields of view.
    const vertical = (this.camera.fov * Math.PI) / 360;
    const horizontal = Math.atan(Math.tan(vertical) * this.camera.aspect);
    const d = (sphere.radius / Math.sin(Math.min(vertical, horizontal))) * 1.05;
    const c = sphere.center;
    this.controls.target.copy(c);
    this.camera.position.set(c.x + d * 0.55, c.y - d * 0.65, c.z + d * 0.52);
    this.camera.near = d / 100;
    this.camera.far = d * 10;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.framed = true;
  }

  ray(e) {
    const r = this.renderer.domElement.getBoundingClientRect();
    const p = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
    this.raycaster.setFromCamera(p, this.camera);
    return this.raycaster;
  }

  pointerDown(e) {
    const hit = this.ray(e).intersectObjects(this.handles.children, false)[0];
    if (!hit) return;
    const h = hit.object.userData;
    this.selected = h.vertex;
    this.restyleHandles();
    // The symmetry plane of P_k: through the z axis, normal n.
    const plane = new THREE.Plane(new THREE.Vector3(...h.n), 0);
    const start = new THREE.Vector3();
    if (!this.ray(e).ray.intersectPlane(plane, start)) return;
    this.drag = { handle: hit.object, h: new THREE.Vector3(...h.h), plane, start, from: hit.object.position.clone() };
    this.controls.enabled = false;
    this.renderer.domElement.setPointerCapture(e.pointerId);
  }

  pointerMove(e) {
    if (!this.drag) { this.hover(e); return; }
    const p = new THREE.Vector3();
    if (!this.ray(e).ray.intersectPlane(this.drag.plane, p)) return;
    const d = p.sub(this.drag.start);
    const du = d.dot(this.drag.h), dv = this.uOnly(this.drag.handle.userData) ? 0 : d.z;
    this.drag.handle.position.copy(this.drag.from).addScaledVector(this.drag.h, du).add(new THREE.Vector3(0, 0, dv));
    this.renderSoon();
    this.onDrag(this.drag.handle.userData.vertex, du, dv, false);
  }

  // Over a handle: its vertex grows in every wedge; over a face: the page hears which.
  hover(e) {
    if (e.buttons) return;
    const ray = this.ray(e);
    const handle = ray.intersectObjects(this.handles.children, false)[0];
    const vertex = handle ? handle.object.userData.vertex : null;
    if (vertex !== this.hovered) { this.hovered = vertex; this.restyleHandles(); this.render(); }
    const face = this.view && this.mesh ? ray.intersectObject(this.mesh, false)[0] : null;
    const index = face ? face.faceIndex : null;
    if (index !== this.hoveredFace) { this.hoveredFace = index; this.onHover(index === null ? null : { face: index }); }
  }

  pointerUp() {
    if (!this.drag) return;
    this.controls.enabled = true;
    const vertex = this.drag.handle.userData.vertex;
    this.drag = null;
    this.onDrag(vertex, null, null, true);
  }

  // Where a point (mm) is on the screen, in page pixels.
  screenOf(point) {
    const v = new THREE.Vector3(...point).project(this.camera);
    const r = this.renderer.domElement.getBoundingClientRect();
    return { x: r.left + ((v.x + 1) / 2) * r.width, y: r.top + ((1 - v.y) / 2) * r.height };
  }

  // The handle a press at (x, y) page pixels would take (for tests): its view entry, or null.
  pick(x, y) {
    const hit = this.ray({ clientX: x, clientY: y }).intersectObjects(this.handles.children, false)[0];
    return hit ? hit.object.userData : null;
  }

  // Where a vertex's handle (in wedge `copy`) is on the screen (for tests and tooltips).
  handleScreen(vertex, copy = 0) {
    const s = this.handles.children.find((c) => c.userData.vertex === vertex && c.userData.copy === copy);
    return s ? this.screenOf(s.position.toArray()) : null;
  }
}
