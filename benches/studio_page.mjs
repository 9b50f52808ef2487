// The studio's drag as a user sees it (figures go in the README, never in tests): Debian's
// chromium driven by playwright-core, a handle of each design dragged continuously (a mouse
// move every 16 ms, as a 60 Hz pointer gives them, 40 moves), and for every view the page drew
// while dragging: the time from its request to its view drawn (server, transfer, parse and
// drawing), the request with its JSON, and the drawing alone. Then the drag's last view, the
// time until its closure (the thickness solve) is shown, and the page's first view.
//
//   node benches/studio_page.mjs TUCKPLOT_BINARY DESIGN.toml[:VERTEX] ...
// with playwright-core installed (npm install playwright-core), from the repository's top.
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';
import { mkdtempSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, basename } from 'node:path';

const [bin, ...designs] = process.argv.slice(2);
const median = (v) => { const s = v.slice().sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
const max = (v) => Math.max(...v);

async function bench(browser, spec) {
  const [file, vertexText] = spec.split(':');
  const dir = mkdtempSync(join(tmpdir(), 'studio-bench-'));
  const design = join(dir, basename(file));
  copyFileSync(file, design);
  const server = spawn(bin, ['studio', design, '--no-open'], { cwd: dir, stdio: ['ignore', 'pipe', 'inherit'] });
  const url = await new Promise((resolve, reject) => {
    server.stdout.on('data', (d) => {
      const m = String(d).match(/http:\/\/127\.0\.0\.1:\d+\/[0-9a-f]+\//);
      if (m) resolve(m[0]);
    });
    server.on('exit', (code) => reject(new Error(`studio exited ${code}`)));
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
    const opened = Date.now();
    await page.goto(url);
    await page.waitForFunction(() => window.studio?.view && window.studioApi?.view3d(), null, { timeout: 600_000 });
    const first = Date.now() - opened;
    // The first view's closure is solved before the drag, so the drag has the machine.
    await page.waitForFunction(() => window.studio.closureFor === JSON.stringify(window.studio.doc), null, { timeout: 600_000 });
    const faces = await page.evaluate(() => window.studio.view.faces.length);
    const vertex = Number(vertexText ?? 4);
    const aim = await page.evaluate((k) => {
      const v = window.studioApi.view3d();
      const hs = window.studio.view.handles.filter((x) => x.vertex === k);
      const h = hs.find((x) => { const p = v.handleScreen(k, x.copy); const got = v.pick(p.x, p.y); return got?.vertex === k && got.copy === x.copy; });
      if (!h) return null;
      const target = h.at.map((c, i) => c + 2 * h.h[i]);
      return { from: v.handleScreen(k, h.copy), to: v.screenOf(target) };
    }, vertex);
    if (!aim) throw new Error(`${file}: no handle of P${vertex} can be taken`);
    await page.evaluate(() => { window.studio.answerMs = []; window.studio.renderMs = []; window.studio.fetchMs = []; });
    await page.mouse.move(aim.from.x, aim.from.y);
    await page.mouse.down();
    const began = Date.now();
    const moves = 40;
    for (let j = 1; j <= moves; j++) {
      await page.mouse.move(aim.from.x + ((aim.to.x - aim.from.x) * j) / moves, aim.from.y + ((aim.to.y - aim.from.y) * j) / moves);
      await page.waitForTimeout(16);
    }
    const wall = Date.now() - began;
    const during = await page.evaluate(() => ({ answer: window.studio.answerMs.slice(), render: window.studio.renderMs.slice(), fetch: window.studio.fetchMs.slice() }));
    const released = Date.now();
    await page.mouse.up();
    await page.waitForFunction(() => !window.studio.inflight && !window.studio.pending, null, { timeout: 600_000 });
    const last = await page.evaluate(() => window.studio.answerMs[window.studio.answerMs.length - 1]);
    await page.waitForFunction(() => window.studio.closureFor === JSON.stringify(window.studio.doc), null, { timeout: 600_000 });
    const closure = Date.now() - released;
    const n = during.answer.length;
    if (process.env.STUDIO_BENCH_ALL) console.log(JSON.stringify(during));
    console.log(`${basename(file)} (${faces} faces), P${vertex} dragged by ${moves} moves 16 ms apart: ${n} views drawn in ${wall} ms (${((1000 * n) / wall).toFixed(1)} a second); `
      + `request to view drawn median ${median(during.answer).toFixed(1)} ms, at most ${max(during.answer).toFixed(1)} ms; `
      + `of which the request and its JSON median ${median(during.fetch).toFixed(1)} ms and the drawing median ${median(during.render).toFixed(1)} ms (at most ${max(during.render).toFixed(1)} ms); `
      + `the drag's last view ${last.toFixed(0)} ms, its closure (the thickness solve) shown ${closure} ms after the release; the page's first view ${first} ms`);
    await page.close();
  } finally {
    server.kill();
  }
}

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  for (const d of designs) await bench(browser, d);
} finally {
  await browser.close();
}
