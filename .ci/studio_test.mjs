// The studio in a real browser (Debian's chromium, driven by playwright-core): open the dome
// (the quad sample's shape before its edit), drag P_4 towards the axis in the 3D view as the
// seed's Fig. 3 does, see the crease pattern change and a blank region open, add a tuck, toggle
// a root, run the search, save; then the saved file's `inspect --json` must be what the page
// showed, and `plot` must accept it. Screenshots of both views go to SHOTS (argument 2).
//
//   node .ci/studio_test.mjs TUCKPLOT_BINARY SHOTS_DIR
import { chromium } from 'playwright-core';
import { spawn, execFileSync } from 'node:child_process';
import { mkdtempSync, copyFileSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';

const [bin, shots] = process.argv.slice(2);
const dir = mkdtempSync(join(tmpdir(), 'studio-'));
const design = join(dir, 'quad.toml');
copyFileSync('samples/dome.toml', design);
mkdirSync(shots, { recursive: true });

const server = spawn(bin, ['studio', design, '--no-open'], { cwd: dir, stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve, reject) => {
  server.stdout.on('data', (d) => {
    const m = String(d).match(/http:\/\/127\.0\.0\.1:\d+\/[0-9a-f]+\//);
    if (m) resolve(m[0]);
  });
  server.on('exit', (code) => reject(new Error(`studio exited ${code}`)));
});
const step = (what) => console.log(`studio: ${what}`);

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.view && window.studioApi?.view3d());
  // The Export menu is the command line's list of export formats.
  const menu = await page.evaluate(() => [...document.querySelectorAll('#export-format option')].map((o) => o.value));
  const help = execFileSync(bin, ['export', '--help'], { encoding: 'utf8' });
  const listed = [...help.matchAll(/^\s+- ([a-z0-9-]+):/gm)].map((m) => m[1]);
  assert.ok(listed.length >= 6, help);
  assert.deepEqual(menu, listed);
  step(`the export menu is the command line's: ${menu.join(' ')}`);
  const before = await page.evaluate(() => ({
    blank: window.studio.view.report.regions.filter((r) => r.kind === 'blank').length,
    lines: document.querySelectorAll('#cp line.crease').length,
    cp: JSON.stringify(window.studio.view.cp),
  }));
  assert.equal(before.blank, 0, 'the dome starts without a blank space');
  step(`loaded: ${before.lines} creases in the CP view, no blank region`);

  // Every handle lands where it is aimed: each P_k dragged by (du, dv) = (+2, -1.5) mm on the
  // screen, with the default camera and orbited 40 deg, the edit within 0.3 mm (then undone).
  // A vertex is taken by a wedge copy whose handle no other covers on the screen (wedge 0's
  // when it can); P2 of a flat centre moves along u only.
  const orbitBy = (deg) => page.evaluate((deg) => {
    const v = window.studioApi.view3d();
    const c = v.controls.target, p = v.camera.position.clone().sub(c);
    p.applyAxisAngle({ x: 0, y: 0, z: 1, isVector3: true }, (deg * Math.PI) / 180);
    v.camera.position.copy(c).add(p);
    v.controls.update();
    v.render();
  }, deg);
  const settled = () => page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  const dragEvery = async (name) => {
    const worst = { du: 0, dv: 0, copies: new Set(), rim: 0 };
    for (const orbit of [0, 40]) {
      if (orbit) await orbitBy(orbit);
      const ks = await page.evaluate(() => window.studio.view.handles.filter((h) => h.copy === 0).map((h) => h.vertex));
      for (const k of ks) {
        const aim = await page.evaluate(([k, du, dv]) => {
          const v = window.studioApi.view3d();
          const hs = window.studio.view.handles.filter((x) => x.vertex === k);
          const h = hs.find((x) => { const p = v.handleScreen(k, x.copy); const got = v.pick(p.x, p.y); return got?.vertex === k && got.copy === x.copy; });
          if (!h) return null;
          const uOnly = v.uOnly(h);
          const target = h.at.map((c, i) => c + du * h.h[i] + (i === 2 ? dv : 0));
          const doc = window.studio.doc;
          const last = doc.edit?.[doc.edit.length - 1];
          const reuse = last && last.vertex === k && (last.mode ?? 'propagate') === 'propagate' && !last.to;
          return { copy: h.copy, uOnly, from: v.handleScreen(k, h.copy), to: v.screenOf(target),
            base: reuse ? [last.du_mm ?? 0, last.dv_mm ?? 0] : [0, 0], before: JSON.stringify(doc) };
        }, [k, 2, -1.5]);
        assert.ok(aim, `${name}: some copy of P${k}'s handle can be taken`);
        await page.mouse.move(aim.from.x, aim.from.y);
        await page.mouse.down();
        for (let j = 1; j <= 10; j++) {
          await page.mouse.move(aim.from.x + ((aim.to.x - aim.from.x) * j) / 10, aim.from.y + ((aim.to.y - aim.from.y) * j) / 10);
        }
        await page.mouse.up();
        await settled();
        const e = await page.evaluate(() => window.studio.doc.edit?.[window.studio.doc.edit.length - 1]);
        assert.equal(e?.vertex, k, `${name}: the drag of P${k} took its handle (${JSON.stringify(e)})`);
        const du = e.du_mm - aim.base[0], dv = (e.dv_mm ?? 0) - aim.base[1];
        const wantDv = aim.uOnly ? 0 : -1.5;
        worst.du = Math.max(worst.du, Math.abs(du - 2));
        worst.dv = Math.max(worst.dv, Math.abs(dv - wantDv));
        worst.copies.add(aim.copy);
        if (aim.uOnly) { worst.rim += 1; assert.equal(dv, 0, `${name}: P${k} is the rim of a flat centre (u only)`); }
        assert.ok(Math.abs(du - 2) <= 0.3 && Math.abs(dv - wantDv) <= 0.3,
          `${name}: P${k} copy ${aim.copy} (orbit ${orbit}): aimed (2, ${wantDv}), got (${du}, ${dv})`);
        await page.evaluate(() => window.studioApi.undo());
        await page.waitForFunction((b) => JSON.stringify(window.studio.doc) === b && !window.studio.inflight && !window.studio.pending, aim.before);
      }
    }
    await page.evaluate(() => { const v = window.studioApi.view3d(); v.framed = false; v.show(window.studio.view); });
    step(`every handle of the ${name} lands where aimed, default camera and orbited 40 deg: off by ${worst.du.toFixed(3)} mm in u, ${worst.dv.toFixed(3)} mm in v at most (wedge copies used: ${[...worst.copies].join(', ')}${worst.rim ? `; the flat centre's rim moved along u only, ${worst.rim} drags` : ''})`);
    return worst;
  };
  await dragEvery('dome');
  // The handles: one per vertex and wedge, wedge 0's named.
  const handles = await page.evaluate(() => ({
    all: window.studio.view.handles.length, order: window.studio.view.report.order ?? window.studio.doc.shape.order,
    vertices: new Set(window.studio.view.handles.map((h) => h.vertex)).size,
    drawn: window.studioApi.view3d().handles.children.length,
    labels: [...document.querySelectorAll('.handle-labels span')].map((l) => l.textContent),
  }));
  assert.equal(handles.all, handles.vertices * handles.order);
  assert.equal(handles.drawn, handles.all);
  assert.deepEqual(handles.labels, [...Array(handles.vertices)].map((_, i) => `P${i + 2}`));
  step(`handles: ${handles.all} (${handles.vertices} vertices in ${handles.order} wedges), named ${handles.labels.join(' ')}`);

  // Drag P4 6 mm towards the z axis in its plane (u = -6), in 20 small moves.
  const { from, to } = await page.evaluate(() => {
    const v = window.studioApi.view3d();
    const h = window.studio.view.handles.find((x) => x.vertex === 4);
    const target = h.at.map((c, i) => c - 6 * h.h[i]);
    return { from: v.handleScreen(4), to: v.screenOf(target) };
  });
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let k = 1; k <= 20; k++) {
    await page.mouse.move(from.x + ((to.x - from.x) * k) / 20, from.y + ((to.y - from.y) * k) / 20);
  }
  const readout = await page.evaluate(() => document.getElementById('readout').textContent);
  assert.ok(/^P4: du -[56]\.\d\d, dv -?0\.\d\d mm$/.test(readout), readout);
  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-drag.png') });
  await page.mouse.up();
  await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  const dragged = await page.evaluate(() => ({
    edit: window.studio.doc.edit,
    blank: window.studio.view.report.regions.filter((r) => r.kind === 'blank').map((r) => r.id),
    shaded: document.querySelectorAll('#cp polygon.region.blank').length,
    cp: JSON.stringify(window.studio.view.cp),
  }));
  assert.equal(dragged.edit.length, 1);
  assert.equal(dragged.edit[0].vertex, 4);
  assert.ok(Math.abs(dragged.edit[0].du_mm + 6) < 0.5, `du ${dragged.edit[0].du_mm}`);
  assert.ok(Math.abs(dragged.edit[0].dv_mm) < 0.5, `dv ${dragged.edit[0].dv_mm}`);
  assert.notEqual(dragged.cp, before.cp, 'the crease pattern changed');
  assert.equal(dragged.blank.length, 1, 'a blank region opened');
  assert.ok(dragged.shaded >= 8, `the blank region and its copies are shaded (${dragged.shaded})`);
  const region = dragged.blank[0];
  const times = await page.evaluate(() => window.studio.renderMs.slice().sort((a, b) => a - b));
  step(`drawing a view (CP and 3D): median ${times[times.length >> 1].toFixed(1)} ms over ${times.length} views`);
  step(`dragged P4 by du = ${dragged.edit[0].du_mm} mm: blank region ${region} opened`);

  // Hover a face of the crease pattern: the 3D view marks it; hover the folded form: the CP
  // marks the face under the pointer.
  const face = page.locator('#cp polygon.face').nth(3);
  await face.hover({ force: true });
  assert.equal(await page.evaluate(() => window.studioApi.view3d().mark.children.length), 1, 'a CP face hovered is marked in 3D');
  await page.locator('#cp line.crease').first().hover({ force: true });
  assert.equal(await page.evaluate(() => window.studioApi.view3d().mark.children[0]?.type), 'Line', 'a CP crease hovered is marked in 3D');
  const centre = await page.evaluate(() => {
    const v = window.studioApi.view3d(), view = window.studio.view;
    const f = view.faces[0].v.map((i) => view.folded[i]);
    return v.screenOf([0, 1, 2].map((i) => (f[0][i] + f[1][i] + f[2][i]) / 3));
  });
  await page.mouse.move(centre.x, centre.y);
  await page.waitForFunction(() => document.querySelectorAll('#cp polygon.face.linked').length === 1);
  step('linked highlight: a CP face and crease marked in 3D, a 3D face marked in the CP');

  // The crease pattern zooms about the cursor and pans; a double click shows the sheet again.
  const box = await page.locator('#cp svg').boundingBox();
  const vb = () => page.evaluate(() => document.querySelector('#cp svg').getAttribute('viewBox').split(' ').map(Number));
  const whole = await vb();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let k = 0; k < 3; k++) await page.mouse.wheel(0, -100);
  await page.waitForFunction((w) => Number(document.querySelector('#cp svg').getAttribute('viewBox').split(' ')[2]) < w / 1.9, whole[2]);
  const zoomed = await vb();
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 100, box.y + box.height / 2);
  await page.mouse.up();
  const panned = await vb();
  assert.ok(panned[0] < zoomed[0] - 1, `pan: ${zoomed} -> ${panned}`);
  await page.mouse.dblclick(box.x + box.width / 2, box.y + box.height / 2);
  assert.deepEqual(await vb(), whole, 'a double click resets the zoom');
  step(`crease pattern zoomed ${(whole[2] / zoomed[2]).toFixed(2)}x, panned, reset`);
  await page.check('#xray');
  assert.equal(await page.evaluate(() => window.studioApi.view3d().mesh.material.opacity), 0.35);
  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-xray.png') });
  await page.uncheck('#xray');
  step('x-ray on and off');

  // Add a tuck, toggle its first root, run the search.
  const tuck = page.locator(`.tuck[data-region="${region}"]`);
  await tuck.getByText('add tuck').click();
  await page.waitForFunction((r) => window.studio.doc.tuck?.some((t) => t.region === r) && !window.studio.inflight, region);
  const roots0 = await page.evaluate(() => window.studio.doc.tuck[0].roots);
  await tuck.locator('button.root').first().click();
  await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  const roots1 = await page.evaluate(() => window.studio.doc.tuck[0].roots);
  assert.equal(roots1[0], -roots0[0], 'the root toggled');
  step(`tuck added on ${region}, root 1 toggled to ${roots1[0]}`);
  // Undo takes the toggle back, redo puts it again.
  const roots = () => page.evaluate(() => window.studio.doc.tuck[0].roots[0]);
  await page.click('#undo');
  await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  assert.equal(await roots(), roots0[0], 'undo');
  await page.click('#redo');
  await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  assert.equal(await roots(), roots1[0], 'redo');
  step('undo and redo of the toggle');
  await tuck.locator('button.search').click();
  await page.waitForSelector('#search-table:not([hidden]) table');
  // Nothing is applied until a row is picked: the chosen (best) row's button applies it.
  assert.equal(await page.evaluate(() => window.studio.doc.tuck[0].roots[0]), roots1[0], 'the search applied nothing by itself');
  const rows = await page.locator('#search-table tr').count();
  // Hovering another entry's row shows the design with it, and applies nothing.
  const tpoints = () => page.evaluate(() => [...document.querySelectorAll('#cp circle.tpoint')].map((c) => c.getAttribute('cx')).join());
  const own = await tpoints();
  const docBefore = await page.evaluate(() => JSON.stringify(window.studio.doc));
  const other = page.locator('#search-table tr.ok:not(.best)').first();
  await other.hover();
  await page.waitForFunction(() => window.studio.preview);
  const previewed = await page.evaluate(() => window.studio.preview);
  assert.notEqual(await tpoints(), own, 'the hovered entry is drawn');
  assert.equal(await page.evaluate(() => JSON.stringify(window.studio.doc)), docBefore, 'a preview applies nothing');
  await page.mouse.move(5, 5);
  await page.waitForFunction(() => !window.studio.preview);
  assert.equal(await tpoints(), own, 'leaving the row draws the document again');
  step(`search row previewed on hover (s = ${previewed.s}, roots = ${previewed.roots}), nothing applied`);
  await page.locator('#search-table tr.best button').click();
  await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  const searched = await page.evaluate(() => ({
    table: document.getElementById('search-table').textContent,
    tuck: window.studio.doc.tuck[0],
    site: window.studio.view.tucks[0],
    ok: window.studio.view.report.penetration_free && window.studio.view.report.cp_valid,
  }));
  assert.ok(searched.table.includes(`search of region ${region}`), searched.table);
  assert.ok(searched.site.class && !searched.site.penetrates, JSON.stringify(searched.site));
  assert.ok(searched.ok, 'the searched fin leaves a valid, penetration-free design');
  step(`search: ${rows - 1} rows, the best picked: s = ${searched.tuck.s}, roots = ${searched.tuck.roots}, ${searched.site.class}`);
  // prefer needs search = true (the design file's rule): the select sets both, and the build
  // takes it.
  await tuck.locator('select').selectOption('flap');
  await page.waitForFunction(() => window.studio.doc.tuck[0].prefer === 'flap' && !window.studio.inflight && !window.studio.pending);
  const preferred = await page.evaluate(() => ({ tuck: window.studio.doc.tuck[0], problem: window.studio.problem }));
  assert.equal(preferred.tuck.search, true, JSON.stringify(preferred.tuck));
  assert.equal(preferred.problem, null, JSON.stringify(preferred.problem));
  step('prefer flap sets search = true and the build searches');
  await page.evaluate(() => window.studioApi.undo());
  await page.waitForFunction(() => !window.studio.doc.tuck[0].prefer && !window.studio.inflight && !window.studio.pending);

  // The fold slider: states of the simulated path, asked of the server once, then drawn from
  // the stored states.
  const slide = (v) => page.evaluate((x) => {
    const f = document.getElementById('fold');
    f.value = x;
    return window.studioApi.showFold();
  }, v);
  await slide(40);
  const folded = await page.evaluate(() => ({
    error: window.studio.fold?.error, report: window.studio.fold?.report,
    note: document.getElementById('fold-note').textContent,
  }));
  assert.ok(!folded.error, folded.error);
  assert.ok(folded.report.states >= 11, JSON.stringify(folded.report));
  for (const v of [0, 20, 60, 80, 95, 10, 50]) await slide(v);
  const foldMs = await page.evaluate(() => window.studio.foldMs.slice().sort((a, b) => a - b));
  assert.equal(foldMs.length, 8);
  step(`fold slider: ${folded.note}; a state drawn in median ${foldMs[4].toFixed(1)} ms, at most ${foldMs[7].toFixed(1)} ms`);
  await slide(60);
  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-fold.png') });
  // Colour by strain (this state's, red at the path's largest), then by angle sum (the blank
  // space's vertices are gaps: blue), then by fin class again.
  const colours = () => page.evaluate(() => {
    const col = window.studioApi.view3d().mesh.geometry.attributes.color.array;
    const seen = { white: 0, reddish: 0, bluish: 0, green: 0 };
    for (let i = 0; i < col.length; i += 3) {
      const [r, g, b] = [col[i], col[i + 1], col[i + 2]];
      if (r > 0.99 && g > 0.99 && b > 0.99) seen.white++;
      else if (r > g + 0.1 && r > b + 0.1) seen.reddish++;
      else if (b > r + 0.1) seen.bluish++;
      else if (g > r + 0.1 && g > b + 0.1) seen.green++;
    }
    const distinct = new Set();
    for (let i = 0; i < col.length; i += 3) distinct.add([col[i], col[i + 1], col[i + 2]].map((x) => x.toFixed(2)).join());
    return { seen, distinct: distinct.size, legend: document.getElementById('legend').textContent };
  });
  await page.selectOption('#colour', 'strain');
  await page.waitForFunction(() => document.getElementById('legend').textContent.startsWith('strain of this fold state'));
  const strained = await colours();
  assert.ok(strained.seen.reddish > 0 && strained.distinct > 3, JSON.stringify(strained));
  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-strain.png') });
  await slide(100);
  await page.selectOption('#colour', 'sums');
  await page.waitForFunction(() => document.getElementById('legend').textContent.startsWith('angle sum'));
  const summed = await colours();
  assert.ok(summed.seen.bluish > 0 && summed.seen.green > 0, JSON.stringify(summed));
  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-sums.png') });
  await page.selectOption('#colour', 'class');
  await page.waitForFunction(() => document.getElementById('legend').textContent === '');
  step(`colour by strain (${strained.legend}: ${strained.distinct} shades) and by angle sum (${summed.seen.bluish} blue gap corners, ${summed.seen.green} green)`);

  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-3d.png') });
  await page.locator('#cp-box').screenshot({ path: join(shots, 'studio-cp.png') });
  await page.screenshot({ path: join(shots, 'studio.png') });

  // Save, then the command line on the saved file.
  await page.click('#save');
  await page.waitForFunction(() => !document.getElementById('status').textContent.includes('unsaved'));
  // The thick sheet's closure comes after the view (the view never waits for it), and is shown.
  await page.waitForFunction(() => window.studio.closureFor === JSON.stringify(window.studio.doc));
  const closure = await page.evaluate(() => document.getElementById('closure').textContent);
  assert.ok(!(await page.evaluate(() => document.getElementById('closure').classList.contains('stale'))), 'the closure shown is not greyed');
  assert.match(closure, /^thick sheet \(polypropylene-0\.75mm, 0\.75 mm\): worst misfit \d+\.\d\d mm with the scores on the crease lines, \d+\.\d\d mm with them shifted up to/, closure);
  const shown = await page.evaluate(() => window.studio.view.report);
  const report = JSON.parse(execFileSync(bin, ['inspect', '--json', design], { encoding: 'utf8' }));
  // The fold path is the slider's (the view itself does not wait for the simulation).
  assert.deepEqual(report.fold_path, folded.report, 'the slider folds the path inspect reports');
  delete report.fold_path;
  assert.deepEqual(report, shown, 'inspect --json of the saved file is what the page showed');
  const text = readFileSync(design, 'utf8');
  assert.ok(text.includes('[[edit]]') && text.includes('[[tuck]]'), text);
  // The round trip keeps the user's text: every comment line of the sample is still there,
  // and the new tables come after [shape].
  const comments = readFileSync('samples/dome.toml', 'utf8').split('\n').filter((l) => l.startsWith('#'));
  assert.ok(comments.length > 3 && comments.every((l) => text.includes(l)), 'the comments are kept');
  assert.ok(text.indexOf('[shape]') < text.indexOf('[[edit]]') && text.indexOf('[[edit]]') < text.indexOf('[[tuck]]'), text);
  execFileSync(bin, ['plot', design, '--out', join(dir, 'out')], { stdio: 'ignore' });
  step(`saved with the sample's ${comments.length} comment lines kept; inspect --json equals the page (its closure: ${closure}); plot accepts the file`);

  // Will it hold? The page's analysis under the default load is `tuckplot load`'s, and both
  // pictures are drawn.
  await page.click('#load');
  await page.waitForFunction(() => window.studio.load, null, { timeout: 120000 });
  const loaded = await page.evaluate(async () => {
    const img = (id) => document.getElementById(id);
    await Promise.all(['load-curve', 'load-energy'].map((id) => img(id).decode()));
    return {
      error: window.studio.load.error, report: window.studio.load.report,
      note: img('load-note').textContent,
      sizes: ['load-curve', 'load-energy'].map((id) => [img(id).naturalWidth, img(id).naturalHeight]),
    };
  });
  assert.ok(!loaded.error, loaded.error);
  const cli = JSON.parse(execFileSync(bin, ['load', design, '--json', '--out', join(dir, 'load')], { encoding: 'utf8' }));
  assert.deepEqual(loaded.report, cli, 'the page analyses the part as tuckplot load does');
  for (const [w, h] of loaded.sizes) assert.ok(w > 100 && h > 100, JSON.stringify(loaded.sizes));
  await page.locator('#load-box').screenshot({ path: join(shots, 'studio-load.png') });
  step(`load: ${loaded.note}; the same report as tuckplot load`);

  // Plot from the page: the manifest's run order and the files, each one a link that serves it.
  await page.click('#plot');
  await page.waitForFunction(() => window.studio.lastRun, null, { timeout: 60000 });
  const run = await page.evaluate(async () => {
    const links = [...document.querySelectorAll('#result a')].map((a) => a.getAttribute('href'));
    const first = await fetch(links.find((l) => l.endsWith('.hpgl')));
    return { ok: window.studio.lastRun.ok, steps: document.querySelectorAll('#result li').length, links, status: first.status, body: (await first.text()).slice(0, 3) };
  });
  assert.ok(run.ok, 'the plot ran');
  assert.equal(run.steps, 3, 'front, back and cut');
  assert.ok(run.links.length >= 13, run.links.join(' '));
  assert.equal(run.status, 200);
  assert.equal(run.body, 'IN;');
  const order = await page.evaluate(() => [...document.querySelectorAll('#result li')].map((l) => l.textContent));
  assert.ok(order[1].includes('turn the sheet over'), order.join(' | '));
  step(`plotted from the page: ${run.links.length} files, each served`);

  // The file edited elsewhere: the page loads it.
  writeFileSync(design, text.replace('phi_deg = 125.0', 'phi_deg = 124.0'));
  await page.waitForFunction(() => window.studio.doc.shape.phi_deg === 124, null, { timeout: 10000 });
  step('the file changed on disk: the page reloaded it');

  // The stool: every handle (its P2 the rim of a flat centre, its P6 the last edit, reused),
  // then a t-point dragged along its line to s = 0.2 lands within 0.005.
  writeFileSync(design, readFileSync('samples/stool.toml', 'utf8'));
  await page.waitForFunction(() => window.studio.doc?.name === 'stool' && window.studio.view?.report.name === 'stool', null, { timeout: 10000 });
  await settled();
  await page.evaluate(() => { const v = window.studioApi.view3d(); v.framed = false; v.show(window.studio.view); });
  assert.ok(await page.evaluate(() => !document.getElementById('load-stale').hidden), "the dome's load analysis is marked as of an earlier design");
  const stool = await dragEvery('stool');
  assert.ok(stool.rim >= 2, 'P2 of the stool was dragged along u only');
  const aimT = await page.evaluate((s) => {
    const t = window.studio.view.tucks[0];
    const dot = document.querySelector('#cp circle.tpoint[data-j="0"]').getBoundingClientRect();
    const g = document.querySelector('#cp svg g').getScreenCTM();
    const at = [t.a[0] + s * (t.b[0] - t.a[0]), t.a[1] + s * (t.b[1] - t.a[1])];
    return { from: { x: dot.x + dot.width / 2, y: dot.y + dot.height / 2 },
      to: { x: g.a * at[0] + g.c * at[1] + g.e, y: g.b * at[0] + g.d * at[1] + g.f } };
  }, 0.2);
  await page.mouse.move(aimT.from.x, aimT.from.y);
  await page.mouse.down();
  for (let j = 1; j <= 10; j++) await page.mouse.move(aimT.from.x + ((aimT.to.x - aimT.from.x) * j) / 10, aimT.from.y + ((aimT.to.y - aimT.from.y) * j) / 10);
  await page.mouse.up();
  await settled();
  const s1 = await page.evaluate(() => window.studio.doc.tuck[0].s[0]);
  assert.ok(Math.abs(s1 - 0.2) <= 0.005, `the t-point aimed at s = 0.2 landed at ${s1}`);
  step(`the stool's t-point aimed at s = 0.2 landed at ${s1}`);
  await page.screenshot({ path: join(shots, 'studio-stool.png') });

  // Fig. 7b, whose flap passes through the surface: the crossing pair red in both views, the
  // crossing segments drawn in the 3D view, every copy of each.
  writeFileSync(design, readFileSync('samples/gallery/fig7b-penetrating.toml', 'utf8'));
  await page.waitForFunction(() => window.studio.view?.report.penetrations?.length === 1, null, { timeout: 10000 });
  await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
  const marked = await page.evaluate(() => ({
    faces: window.studio.view.faces.filter((f) => f.penetrates).length,
    crossings: window.studio.view.crossings.length,
    cp: document.querySelectorAll('#cp polygon.penetrating').length,
    message: window.studio.view.report.penetrations[0].message,
  }));
  assert.deepEqual([marked.faces, marked.crossings, marked.cp], [24, 8, 24], JSON.stringify(marked));
  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-penetrating-3d.png') });
  await page.locator('#cp-box').screenshot({ path: join(shots, 'studio-penetrating-cp.png') });
  step(`penetration marked: ${marked.message}`);

  // A big pattern (N = 48, 50 rings; more faces than a drag draws): while a handle is dragged
  // the server sends the wedges nearest it only (the view's `near`), the 3D view draws them and
  // the CP their creases, with no face hover targets; on release the full form comes back and
  // the CP's faces become hoverable.
  const radii = [...Array(50)].map((_, i) => (20 + 1.5 * (i + 1) + ((i + 1) % 2 ? 0.6 : 0)).toFixed(3));
  writeFileSync(design, `format = 1\nname = "big"\n[shape]\norder = 48\nphi_deg = 120.0\nradii_mm = [${radii.join(', ')}]\nbranch = [${Array(49).fill(1).join(', ')}]\n[fabrication]\nsheet_mm = [150.0, 150.0]\n`);
  await page.waitForFunction(() => window.studio.view?.report.name === 'big', null, { timeout: 60000 });
  await settled();
  const drawnNow = () => page.evaluate(() => {
    const v = window.studioApi.view3d(), pos = v.mesh.geometry.attributes.position.array;
    let faces = 0;
    for (let k = 0; k < pos.length; k += 9) if (pos.subarray(k, k + 9).some((x) => x !== 0)) faces += 1;
    const segments = [...document.querySelectorAll('#cp path.crease')].reduce((n, p) => n + p.getAttribute('d').split('M').length - 1, 0);
    return { faces, of: window.studio.view.faces.length, segments, creases: window.studio.view.creases.length,
      hover: document.querySelectorAll('#cp polygon.face').length, builds: window.studio.builds, near: window.studio.view.near ?? null };
  });
  const full = await drawnNow();
  // The sheet's label sits above the sheet and the pattern (here taller than its sheet), over
  // no crease.
  const label = await page.evaluate(() => {
    const text = [...document.querySelectorAll('#cp text')].find((t) => t.textContent.startsWith('sheet '));
    const top = Math.min(...[...document.querySelectorAll('#cp path.crease')].map((p) => p.getBoundingClientRect().top));
    const r = window.studio.view.report.size_cp_mm, sheet = window.studio.view.sheet;
    return { bottom: text.getBoundingClientRect().bottom, top, over: r[1] > sheet.h };
  });
  assert.ok(label.over && label.bottom <= label.top, JSON.stringify(label));
  assert.ok(full.of > 4000 && full.faces === full.of && full.segments === full.creases, JSON.stringify(full));
  const bigAim = await page.evaluate(() => {
    const v = window.studioApi.view3d();
    const h = window.studio.view.handles.find((x) => { const p = v.handleScreen(x.vertex, x.copy); const got = v.pick(p.x, p.y); return got?.vertex === x.vertex && got.copy === x.copy; });
    return { from: v.handleScreen(h.vertex, h.copy), to: v.screenOf(h.at.map((c, i) => c + 1.5 * h.h[i])) };
  });
  await page.mouse.move(bigAim.from.x, bigAim.from.y);
  await page.mouse.down();
  for (let j = 1; j <= 3; j++) await page.mouse.move(bigAim.from.x + ((bigAim.to.x - bigAim.from.x) * j) / 3, bigAim.from.y + ((bigAim.to.y - bigAim.from.y) * j) / 3);
  await page.waitForFunction((b) => window.studio.builds > b && !window.studio.inflight, full.builds, { timeout: 60000 });
  const dragging = await drawnNow();
  await page.mouse.up();
  await settled();
  await page.waitForFunction(() => document.querySelectorAll('#cp polygon.face').length === window.studio.view.faces.length, null, { timeout: 60000 });
  const released = await drawnNow();
  // 4 704 faces, 98 a wedge: the wedges within 20 of the dragged one (copy 0, wedge 0's handles).
  assert.deepEqual(dragging.near, { copy: 0, reach: 20 }, JSON.stringify(dragging));
  assert.ok(dragging.of === 41 * full.of / 48 && dragging.faces === dragging.of && dragging.hover === 0, JSON.stringify(dragging));
  assert.ok(dragging.segments === dragging.creases && dragging.creases < full.creases, JSON.stringify(dragging));
  assert.ok(released.near === null && released.of === full.of && released.faces === released.of, JSON.stringify(released));
  assert.ok(released.segments === released.creases && released.hover === released.of, JSON.stringify(released));
  step(`a big pattern (${full.of} faces): a drag's views hold ${dragging.of} faces and ${dragging.creases} of ${full.creases} creases, all drawn; released, all of them and ${released.hover} hover targets`);
  // The server dies: the page says so, Save and the buttons are off, the edits stay. (Its
  // closure answered first: an answer that arrives after the kill rightly says it was alive.)
  await page.waitForFunction(() => window.studio.closureFor === JSON.stringify(window.studio.doc) && !window.studio.closureBusy, null, { timeout: 120000 });
  server.kill();
  await page.evaluate(() => window.studioApi.undo());
  await page.waitForFunction(() => document.getElementById('status').textContent === 'server not answering', null, { timeout: 10000 });
  assert.ok(await page.evaluate(() => document.getElementById('save').disabled), 'Save is disabled');
  assert.ok(await page.evaluate(() => !window.studio.inflight), 'no rebuild stays in flight');
  step('the server stopped: the page says so and disables Save');
  assert.deepEqual(errors, [], 'no script errors');
} finally {
  await browser.close();
  server.kill();
}
console.log('studio: 1 passed, 0 failed');
