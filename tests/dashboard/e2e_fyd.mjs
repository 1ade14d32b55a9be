// The dashboard in chromium on the simulated FYD (`device: fyd-sim`): Home names it, Start,
// Initialization SS5, Measurement shows the crown instead of the FYD-2's motors and a press's
// F(A) pairs on the line F = k/(2 pi R) A, STOP. Screenshots home-fyd.png, measurement-fyd.png.
// Usage: node e2e_fyd.mjs <bioaware binary> <web root> <artifacts dir>
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { check, finishServer, launchBrowser, startServer } from './e2e_common.mjs';

const [bin, webRoot, artifacts] = process.argv.slice(2);
if (!bin || !webRoot || !artifacts) {
  console.error('usage: node e2e_fyd.mjs <bioaware> <web root> <artifacts dir>');
  process.exit(2);
}
fs.mkdirSync(artifacts, { recursive: true });
const config = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'bioaware-e2e-fyd-')), 'serve.yaml');
fs.writeFileSync(config, 'device: fyd-sim\n');

const server = await startServer(bin, webRoot, ['--config', config]);
const browser = await launchBrowser();
let failed = false;
const pageErrors = [];
const page = browser.context.pages()[0] || (await browser.context.newPage());
try {
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  // Generous: under load a WebGL page renders in software slowly, and the shot waits for a frame.
  const shot = (name) => page.screenshot({ path: path.join(artifacts, name + '.png'), fullPage: true, timeout: 120000 });
  await page.goto(`http://127.0.0.1:${server.port}/#/home`);
  await page.waitForFunction(() => window.__bioaware.status && window.__bioaware.status.loop_rate_Hz > 0, null, { timeout: 15000 });
  check((await page.textContent('[data-testid=device]')).includes('FYD (simulated'), 'Home names the simulated FYD');
  await page.click('[data-testid=start]');
  await page.waitForFunction(() => document.querySelector('[data-testid=state]')?.textContent === 'running');
  await shot('home-fyd');

  await page.click('#nav a[data-page=init]');
  await page.click('[data-testid=specimen-SS5]');
  await page.waitForFunction(() => window.__bioaware.init.specimen === 'SS5' &&
    Math.abs(window.__bioaware.status.reference.stiffness_N_per_mm - 0.171) < 1e-9);
  check(true, 'the FYD runs with SS5\'s 0.171 N/mm');

  await page.click('#nav a[data-page=measure]');
  await page.waitForSelector('[data-testid=press]');
  check(await page.evaluate(() => !document.querySelector('#c-crown').hidden && document.querySelector('#c-motors').hidden),
    'Measurement shows the crown, not the FYD-2 motors');
  // The crown travels from SS3 to SS5's P_ref (~5 s at ~3 mm/s) before pressing.
  await page.waitForFunction(() => {
    const h = window.__bioaware.hist, n = h.crown.length;
    return n > 0 && Math.abs(h.crown[n - 1] - h.crownRef[n - 1]) < 0.4;
  }, null, { timeout: 20000 });
  check(true, 'the crown reached its reference');
  await page.fill('#pf', '1.0');
  await page.fill('#pc', '3');
  await page.click('[data-testid=press]');
  await page.waitForFunction(() => window.__bioaware.pairsTotal >= 8, null, { timeout: 30000 });
  const within = await page.textContent('#within');
  const m = within.match(/(\d+) of (\d+) pairs within/);
  check(m && m[1] === m[2], `every F(A) pair on the FYD's line k/(2 pi R) A ±25 %: ${within}`);
  await page.waitForTimeout(300);
  await shot('measurement-fyd');

  await page.click('[data-testid=stop]');
  await page.waitForFunction(() => window.__bioaware.status.state === 'idle');
  check(true, 'STOP: the FYD is idle');
  check(pageErrors.length === 0, 'no page errors ' + pageErrors.join('; '));
} catch (e) {
  failed = true;
  console.error('FAIL:', e.message);
  console.error('page errors:', pageErrors.join('; ') || 'none');
  try { await page.screenshot({ path: path.join(artifacts, 'failure-fyd.png'), fullPage: true }); } catch { /* gone */ }
} finally {
  await browser.close();
  if (!(await finishServer(server))) failed = true;
}
process.exit(failed ? 1 : 0);
