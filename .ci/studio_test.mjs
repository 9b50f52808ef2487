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
  const aimAt = async (k, du, dv) => page.evaluate(([k, du, dv]) => {
    const v = window.studioApi.view3d();
    const h = window.studio.view.handles.find((x) => x.vertex === k);
    const target = h.at.map((c, i) => c + du * h.h[i] + (i === 2 ? dv : 0));
    return { from: v.handleScreen(k), to: v.screenOf(target) };
  }, [k, du, dv]);
  const worst = { du: 0, dv: 0 };
  for (const orbit of [0, 40]) {
    if (orbit) {
      await page.evaluate((deg) => {
        const v = window.studioApi.view3d();
        const c = v.controls.target, p = v.camera.position.clone().sub(c);
        p.applyAxisAngle({ x: 0, y: 0, z: 1, isVector3: true }, (deg * Math.PI) / 180);
        v.camera.position.copy(c).add(p);
        v.controls.update();
        v.render();
      }, orbit);
    }
    const ks = await page.evaluate(() => window.studio.view.handles.map((h) => h.vertex));
    for (const k of ks) {
      const { from, to } = await aimAt(k, 2, -1.5);
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      for (let j = 1; j <= 10; j++) {
        await page.mouse.move(from.x + ((to.x - from.x) * j) / 10, from.y + ((to.y - from.y) * j) / 10);
      }
      await page.mouse.up();
      await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending);
      const e = await page.evaluate(() => window.studio.doc.edit?.[window.studio.doc.edit.length - 1]);
      assert.equal(e?.vertex, k, `the drag of P${k} took its handle (${JSON.stringify(e)})`);
      worst.du = Math.max(worst.du, Math.abs(e.du_mm - 2));
      worst.dv = Math.max(worst.dv, Math.abs(e.dv_mm + 1.5));
      assert.ok(Math.abs(e.du_mm - 2) <= 0.3 && Math.abs(e.dv_mm + 1.5) <= 0.3,
        `P${k} (orbit ${orbit}): aimed (2, -1.5), got (${e.du_mm}, ${e.dv_mm})`);
      await page.evaluate(() => window.studioApi.undo());
      await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending && !(window.studio.doc.edit ?? []).length);
    }
  }
  await page.evaluate(() => { const v = window.studioApi.view3d(); v.framed = false; v.show(window.studio.view); });
  step(`every handle of the dome lands where aimed, default camera and orbited 40 deg: off by ${worst.du.toFixed(3)} mm in u, ${worst.dv.toFixed(3)} mm in v at most`);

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
  await slide(100);

  await page.locator('#view3d-box').screenshot({ path: join(shots, 'studio-3d.png') });
  await page.locator('#cp-box').screenshot({ path: join(shots, 'studio-cp.png') });
  await page.screenshot({ path: join(shots, 'studio.png') });

  // Save, then the command line on the saved file.
  await page.click('#save');
  await page.waitForFunction(() => !document.getElementById('status').textContent.includes('unsaved'));
  const shown = await page.evaluate(() => window.studio.view.report);
  const report = JSON.parse(execFileSync(bin, ['inspect', '--json', design], { encoding: 'utf8' }));
  // The fold path is the slider's (the view itself does not wait for the simulation).
  assert.deepEqual(report.fold_path, folded.report, 'the slider folds the path inspect reports');
  delete report.fold_path;
  assert.deepEqual(report, shown, 'inspect --json of the saved file is what the page showed');
  const text = readFileSync(design, 'utf8');
  assert.ok(text.includes('[[edit]]') && text.includes('[[tuck]]'), text);
  execFileSync(bin, ['plot', design, '--out', join(dir, 'out')], { stdio: 'ignore' });
  step('saved; inspect --json equals the page; plot accepts the file');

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
  // The server dies: the page says so, Save and the buttons are off, the edits stay.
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
