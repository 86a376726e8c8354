// Browser test of the replay viewer page: Debian's chromium, headless, driven by playwright-core
// (reports/viewer/node_modules, installed by scripts/setup). Run by tests/reports/
// viewer_browser_test.cpp with a cases file it wrote:
//   node tests/reports/viewer_browser.mjs CASES.json
// Each case: {page, frames, at: {time, frame, robots: [[[x,y,z] x 23] ...], ball}, goal?:
// {frame_time, clock}, bad?: [{file, message}], screenshot?}. Prints one line per check and
// "N passed, M failed"; exits 1 on any failure.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '..', '..', 'reports', 'viewer', 'package.json'));
const { chromium } = require('playwright-core');

const cases = JSON.parse(readFileSync(process.argv[2], 'utf8'));
let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) passed++;
  else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

// SwiftShader gives headless chromium WebGL without a GPU.
const browser = await chromium.launch({
  executablePath: process.env.HOLOWALK_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader'],
});

async function pixelStats(page, png) {
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let green = 0;
    let white = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
      if (g > r + 30 && g > b + 30) green++;
      if (r > 220 && g > 220 && b > 220) white++;
      colours.add((r >> 4) * 256 + (g >> 4) * 16 + (b >> 4));
    }
    const n = d.length / 4;
    return { green: green / n, white: white / n, colours: colours.size };
  }, png.toString('base64'));
}

for (const c of cases) {
  const name = path.basename(c.page);
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, offline: true });
  const page = await context.newPage();
  const external = [];
  page.on('request', (r) => {
    if (!/^(file|data|blob):/.test(r.url())) external.push(r.url());
  });
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  const started = Date.now();
  await page.goto(pathToFileURL(c.page).href);
  await page.waitForFunction(() => window.holowalk && window.holowalk.ready, null, { timeout: 120000 });
  const loadMs = Date.now() - started;
  const inPage = await page.evaluate(() => window.holowalk.loadMs);
  console.log(`${name}: loaded in ${loadMs} ms (${Math.round(inPage)} ms decoding and drawing in the page)`);
  check((await page.evaluate(() => window.holowalk.error)) === null, `${name}: no error shown`);
  check((await page.evaluate(() => window.holowalk.webgl())) === true, `${name}: 3D view has WebGL`);
  const frames = await page.evaluate(() => window.holowalk.frameCount());
  check(frames === c.frames, `${name}: ${frames} frames, replay has ${c.frames}`);

  await page.evaluate((t) => window.holowalk.seekTime(t), c.at.time);
  const s = await page.evaluate(() => window.holowalk.state());
  check(s.frame === c.at.frame, `${name}: time ${c.at.time} s shows frame ${s.frame}, expected ${c.at.frame}`);
  let worst = 0;
  c.at.robots.forEach((parts, i) =>
    parts.forEach((p, k) => {
      const q = s.robots[i].parts[k];
      worst = Math.max(worst, Math.abs(q[0] - p[0]), Math.abs(q[1] - p[1]), Math.abs(q[2] - p[2]));
    }));
  check(worst < 1e-6, `${name}: the ${c.at.robots.length} x 23 bodies drawn at ${c.at.time} s are the replay's (worst ${worst.toExponential(2)} m)`);
  const ballError = Math.max(...s.ball.map((v, k) => Math.abs(v - c.at.ball[k])));
  check(ballError < 1e-9, `${name}: the ball drawn is the replay's (${ballError.toExponential(2)} m)`);

  if (c.goal) {
    await page.evaluate(() => window.holowalk.seekFrame(0));
    await page.locator('#markers button.goal').first().click();
    const g = await page.evaluate(() => window.holowalk.state());
    check(Math.abs(g.time - c.goal.frame_time) < 1e-9, `${name}: the goal marker moves to ${g.time} s (goal frame ${c.goal.frame_time} s)`);
    check(g.clock === c.goal.clock, `${name}: the clock shows ${g.clock} at the goal (expected ${c.goal.clock})`);
    check((await page.textContent('#clock')) === c.goal.clock, `${name}: the page's clock element shows it`);
  }

  if (c.screenshot) {
    await page.evaluate(() => window.holowalk.seekFrame(Math.floor(window.holowalk.frameCount() / 2)));
    await page.waitForTimeout(200);
    const png = await page.screenshot({ path: c.screenshot });
    const stats = await pixelStats(page, png);
    check(stats.green > 0.1 && stats.white > 0.001 && stats.colours > 50,
      `${name}: the screenshot shows the field (${(100 * stats.green).toFixed(1)}% grass, ${(100 * stats.white).toFixed(2)}% white lines, ${stats.colours} colours)`);
  }

  for (const b of c.bad || []) {
    await page.setInputFiles('#file', b.file);
    await page.waitForFunction((n) => (window.holowalk.error || '').includes(n), path.basename(b.file), { timeout: 20000 });
    const text = await page.textContent('#error');
    check(text.includes(b.message) && (await page.isVisible('#error')),
      `${name}: ${path.basename(b.file)} shows "${text}"`);
    // The replay shown before stays.
    check((await page.evaluate(() => window.holowalk.frameCount())) === c.frames, `${name}: still shows its replay`);
  }
  check(external.length === 0, `${name}: no network requests (${external.join(', ')})`);
  check(pageErrors.length === 0, `${name}: no script errors (${pageErrors.join('; ')})`);
  await context.close();
}
await browser.close();
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
