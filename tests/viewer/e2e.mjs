// The viewer end to end in headless Chromium (docs/viewer.md, ctest label `browser`): starts
// `slender view` on a free loopback port with a short plan, moves a section's slider, reads the
// page's tension table back and compares it with `slender statics inverse --json` for the same
// shape to 1e-6 N, hovers over a cable for its tension; plays the plan to its end; takes a screenshot and samples its pixels at the
// projected first, middle and last disk (the arm is there) and at a corner (the background), and
// beside the repair patch's projected centre (the patch is there); then plays a short closed-loop
// log (control insert --out DIR/closed-loop-steps.json) to its end.
//
// Usage: node tests/viewer/e2e.mjs --slender PATH [--work DIR] [--plan FILE] [--screenshots DIR]
//   --screenshots DIR also writes the docs' screenshots there (the C-c shape, the plan at three
//   feeds); the test itself does not need them.
import { spawn, execFileSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../apps/viewer/package.json'));
const { chromium } = require('playwright-core');

const args = process.argv.slice(2);
const option = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const slender = option('--slender');
const work = option('--work', path.join(process.cwd(), 'viewer-e2e'));
const shots = option('--screenshots', null);
if (!slender) { console.error('e2e: --slender PATH is needed'); process.exit(2); }
mkdirSync(work, { recursive: true });

let failures = 0, passes = 0;
function check(ok, what) {
  if (ok) { passes += 1; console.log(`ok: ${what}`); } else { failures += 1; console.log(`FAILED: ${what}`); }
}

// A short plan (the first 60 mm of the insertion), as `navigate --out` writes it.
// --plan FILE plays that one instead (the docs' screenshots play the mission's).
let planFile = option('--plan', null);
if (!planFile) {
  const planDir = path.join(work, 'plan');
  const t0 = Date.now();
  execFileSync(slender, ['navigate', '--to-feed-mm', '60', '--quiet', '--out', planDir], { stdio: ['ignore', 'ignore', 'inherit'] });
  console.log(`e2e: planned in ${((Date.now() - t0) / 1000).toFixed(1)} s`);
  planFile = path.join(planDir, 'insertion.json');
}

const server = spawn(slender, ['view', '--listen', '127.0.0.1:0', '--plan', planFile],
  { stdio: ['ignore', 'pipe', 'inherit'] });
const exited = new Promise((resolve) => server.on('exit', (c, s) => resolve(c ?? s)));
const url = await new Promise((resolve, reject) => {
  let out = '';
  server.stdout.on('data', (d) => { out += d; const m = out.match(/serving (http:\/\/\S+)/); if (m) resolve(m[1]); });
  server.on('exit', (code) => reject(new Error(`slender view exited ${code}`)));
  setTimeout(() => reject(new Error('slender view did not start in 20 s')), 20000);
});
console.log(`e2e: ${url}`);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 700 } });
  page.on('pageerror', (e) => check(false, `no error in the page: ${e.message}`));
  await page.goto(url);
  await page.waitForFunction(() => window.slenderViewer && window.slenderViewer.ready, null, { timeout: 20000 });
  check(await page.evaluate(() => !!document.querySelector('canvas')), 'the page draws into a WebGL canvas');

  // Move section 1's slider; the page asks the server; its table against the CLI's statics.
  const before = await page.evaluate(() => window.slenderViewer.requests());
  await page.locator('#theta-1').fill('25');
  await page.waitForFunction((n) => window.slenderViewer.requests() > n, before, { timeout: 20000 });
  await page.evaluate(() => window.slenderViewer.idle());
  const table = await page.$$eval('#tensions tbody tr', (rows) =>
    rows.map((r) => ({ name: r.dataset.cable, tension: Number(r.querySelector('.tension').dataset.value) })));
  const robot = JSON.parse(execFileSync(slender, ['robot', 'show', '--json']).toString());
  const sections = robot.sections.map((s, i) => (i === 0 ? '25' : s.dof === 2 ? '0:0' : '0')).join(',');
  const cli = JSON.parse(execFileSync(slender, ['statics', 'inverse', '--sections-deg', sections, '--json']).toString());
  check(table.length === cli.cables.length && table.length > 0, `the tension table has every cable (${table.length})`);
  let worst = 0;
  for (const c of cli.cables) {
    const row = table.find((r) => r.name === c.name);
    worst = Math.max(worst, row ? Math.abs(row.tension - c.tension_n) : Infinity);
  }
  check(worst <= 1e-6, `the page's tensions are the CLI's to 1e-6 N (worst ${worst.toExponential(2)} N)`);
  check(!(await page.locator('#status.bad').count()), 'the status is not red at θ1 = 25°');

  // Hovering over a cable gives its name and tension, the table's.
  // A tip cable, which runs the whole arm, with the camera fitted to the arm: its middle is on the screen.
  const at = await page.evaluate((name) => { window.slenderViewer.fit(); return window.slenderViewer.projectCable(name); },
    table[table.length - 1].name);
  await page.mouse.move(at.x, at.y);
  const tip = (await page.locator('#tip').textContent()) || '';
  const hovered = tip.match(/^cable (\S+) \(section \d+\): ([\d.]+) N/);
  const row = hovered && table.find((r) => r.name === hovered[1]);
  check(!!row && Math.abs(Number(hovered[2]) - row.tension) < 5e-4, `hovering over a cable shows its tension: "${tip}" at (${at.x.toFixed(0)}, ${at.y.toFixed(0)})`);

  // A shape beyond an interlock: the red state with the CLI's message.
  await page.locator('#theta-1-value').fill('170');
  await page.locator('#theta-1-value').dispatchEvent('change');
  await page.evaluate(() => window.slenderViewer.idle());
  const status = await page.locator('#status').textContent();
  check((await page.locator('#status.bad').count()) === 1 && status.includes('interlock'), `red beyond the interlock: "${status.slice(0, 90)}…"`);

  if (shots) {
    mkdirSync(shots, { recursive: true });
    await page.locator('#cc').click();
    await page.evaluate(() => window.slenderViewer.idle());
    await page.evaluate(() => window.slenderViewer.fit());
    await page.screenshot({ path: path.join(shots, 'viewer-cc.png') });
  }

  // Play the plan to its end.
  await page.locator('#play').click();
  await page.waitForFunction(() => window.slenderViewer.playbackDone(), null, { timeout: 30000 });
  const last = await page.locator('#step-label').textContent();
  const max = await page.locator('#step').getAttribute('max');
  check(Number(await page.locator('#step').inputValue()) === Number(max), `the plan played to its last step (${last})`);

  // A screenshot, and its pixels at the first, middle and last disk and at a corner.
  const png = await page.screenshot({ path: path.join(work, 'e2e-end-of-plan.png') });
  const samples = await page.evaluate(async (b64) => {
    const v = window.slenderViewer, n = v.diskCount();
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const rect = document.querySelector('#view canvas').getBoundingClientRect();
    // The darkest pixel within 2 px of a point: the disk's rim and the backbone are a few pixels wide.
    const at = (p) => {
      let best = [255, 255, 255];
      for (let dx = -2; dx <= 2; dx++) for (let dy = -2; dy <= 2; dy++) {
        const d = g.getImageData(Math.round(p.x) + dx, Math.round(p.y) + dy, 1, 1).data;
        if (d[0] + d[1] + d[2] < best[0] + best[1] + best[2]) best = [d[0], d[1], d[2]];
      }
      return best;
    };
    return { first: at(v.project(0)), middle: at(v.project(Math.floor(n / 2))), last: at(v.project(n - 1)),
             background: at({ x: rect.left + 12, y: rect.top + 12 }) };
  }, png.toString('base64'));
  const far = (a, b) => Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
  check(samples.background.every((x) => x > 200), `the background is light (${samples.background})`);
  for (const k of ['first', 'middle', 'last'])
    check(far(samples[k], samples.background) > 120, `the arm is at the ${k} disk's projection (${samples[k]} vs ${samples.background})`);

  // The repair patch on the outer liner, with the camera fitted to it: the page draws something
  // at its projected centre (the server's patch points, planning::patch_targets).
  const patchAt = await page.evaluate(() => { window.slenderViewer.fitPatch(); return window.slenderViewer.projectPatch(); });
  check(!!patchAt, 'the scene has the repair patch placed (GET /api/scene repair_patch.placed)');
  if (patchAt) {
    const shot = await page.screenshot({ path: path.join(work, 'e2e-patch.png') });
    const patch = await page.evaluate(async ([b64, p]) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      // 6 px beside the centre's grid dot: the patch's surface.
      return Array.from(g.getImageData(Math.round(p.x) + 6, Math.round(p.y) + 6, 1, 1).data.slice(0, 3));
    }, [shot.toString('base64'), patchAt]);
    check(patch[0] - patch[2] > 100, `the patch is drawn (orange) at its centre's projection (${patch})`);
    if (shots) {
      await page.evaluate(() => { document.getElementById('tip').style.display = 'none'; });  // the hover's, long ago
      await page.screenshot({ path: path.join(shots, 'viewer-patch.png') });
    }
  }

  if (shots) {
    for (const [name, fraction] of [['viewer-plan-start.png', 0], ['viewer-plan-middle.png', 0.5], ['viewer-plan-end.png', 1]]) {
      await page.evaluate((f) => {
        const s = document.getElementById('step');
        s.value = Math.round(f * Number(s.max));
        s.dispatchEvent(new Event('input'));
      }, fraction);
      await page.screenshot({ path: path.join(shots, name) });
    }
  }

  // A closed-loop log plays the same way: `control insert --out DIR`'s closed-loop-steps.json,
  // loaded through the page's file picker (POST /api/plan), one frame per step.
  const loopDir = path.join(work, 'loop');
  execFileSync(slender, ['control', 'insert', '--to-feed-mm', '30', '--out', loopDir], { stdio: ['ignore', 'ignore', 'inherit'] });
  await page.locator('#plan-file').setInputFiles(path.join(loopDir, 'closed-loop-steps.json'));
  await page.waitForFunction(() => document.querySelector('#playback h2').textContent.startsWith('Closed loop'), null,
    { timeout: 20000 });
  check(Number(await page.locator('#step').getAttribute('max')) === 30, 'a closed-loop log loads with its 31 steps');
  await page.locator('#play').click();
  await page.waitForFunction(() => window.slenderViewer.playbackDone(), null, { timeout: 30000 });
  const loopLast = await page.locator('#step-label').textContent();
  check(loopLast.startsWith('step 30, feed 30.0 mm'), `the closed-loop log played to its last step (${loopLast})`);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
const code = await exited;
check(code === 0, `slender view stops on SIGTERM with exit 0 (${code})`);
console.log(`${passes} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
