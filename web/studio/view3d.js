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
    if (this.mesh) {
      const m = this.mesh.material;
      m.transparent = on;
      m.opacity = on ? 0.35 : 1;
      m.depthWrite = !on;
      m.needsUpdate = true;
    }
    this.render();
  }

  resize() {
    const w = this.box.clientWidth || 400, h = this.box.clientHeight || 300;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }

  // Draw a view (`folded`, `faces`, `creases`, `handles` of the server's view), or its mesh at
  // `positions` (a state of the fold path, without handles). The buffers and materials are
  // kept and written in place while the mesh keeps its size (a drag, the fold slider).
  show(view, positions = null) {
    const at = positions ?? view.folded;
    const c = new THREE.Color();
    const faces = this.buffers('mesh', view.faces.length * 9, () => new THREE.Mesh(
      new THREE.BufferGeometry(),
      new THREE.MeshLambertMaterial({
        vertexColors: true, side: THREE.DoubleSide, flatShading: true,
        polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
      }),
    ));
    view.faces.forEach((f, k) => {
      c.setHex(f.penetrates ? PENETRATION : (FACE_COLOURS[f.class] ?? 0x999999));
      f.v.forEach((v, j) => {
        faces.pos.set(at[v], k * 9 + j * 3);
        faces.col.set([c.r, c.g, c.b], k * 9 + j * 3);
      });
    });
    const lines = this.buffers('lines', view.creases.length * 6, () => new THREE.LineSegments(
      new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ vertexColors: true }),
    ));
    view.creases.forEach(([a, b, kind], k) => {
      lines.pos.set(at[a], k * 6);
      lines.pos.set(at[b], k * 6 + 3);
      c.setHex(CREASE_COLOURS[kind] ?? 0x777777);
      lines.col.set([c.r, c.g, c.b, c.r, c.g, c.b], k * 6);
    });
    if (this.xray !== undefined) this.setXray(this.xray);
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
    this.handleSize = (sphere.radius || 100) * 0.025;
    if (!this.drag) this.showHandles(positions ? [] : view.handles);
    if (!this.framed) this.frame(sphere);
    this.render();
  }

  // The object `key` with position and colour buffers of `n` floats: the old one if it has
  // that size, else a new one from `make`. (Flat shading needs no normals.)
  buffers(key, n, make) {
    let object = this[key];
    if (!object || object.geometry.attributes.position.count * 3 !== n) {
      if (object) {
        this.scene.remove(object);
        object.geometry.dispose();
        object.material.dispose();
      }
      object = make();
      object.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(n), 3));
      object.geometry.setAttribute('color', new THREE.BufferAttribute(new Float32Array(n), 3));
      this[key] = object;
      this.scene.add(object);
    }
    const g = object.geometry;
    return { geometry: g, pos: g.attributes.position.array, col: g.attributes.color.array };
  }

  showHandles(handles) {
    this.handles.clear();
    for (const h of handles) {
      // Drawn over the surface, so a handle behind it can still be taken.
      const s = new THREE.Mesh(
        new THREE.SphereGeometry(this.handleSize, 16, 12),
        new THREE.MeshBasicMaterial({ color: 0x6a0dad, depthTest: false, transparent: true, opacity: 0.85 }),
      );
      s.renderOrder = 10;
      s.position.set(...h.at);
      s.userData = h;
      this.handles.add(s);
    }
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
    const hit = this.ray(e).intersectObjects(this.handles.children)[0];
    if (!hit) return;
    const h = hit.object.userData;
    // The symmetry plane of P_k: through the z axis, normal n.
    const plane = new THREE.Plane(new THREE.Vector3(...h.n), 0);
    const start = new THREE.Vector3();
    if (!this.ray(e).ray.intersectPlane(plane, start)) return;
    this.drag = { handle: hit.object, h: new THREE.Vector3(...h.h), plane, start, from: hit.object.position.clone() };
    this.controls.enabled = false;
    this.renderer.domElement.setPointerCapture(e.pointerId);
  }

  pointerMove(e) {
    if (!this.drag) return;
    const p = new THREE.Vector3();
    if (!this.ray(e).ray.intersectPlane(this.drag.plane, p)) return;
    const d = p.sub(this.drag.start);
    const du = d.dot(this.drag.h), dv = d.z;
    this.drag.handle.position.copy(this.drag.from).addScaledVector(this.drag.h, du).add(new THREE.Vector3(0, 0, dv));
    this.render();
    this.onDrag(this.drag.handle.userData.vertex, du, dv, false);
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

  // Where a vertex's handle is on the screen (for tests and tooltips).
  handleScreen(vertex) {
    const s = this.handles.children.find((c) => c.userData.vertex === vertex);
    return s ? this.screenOf(s.position.toArray()) : null;
  }
}
