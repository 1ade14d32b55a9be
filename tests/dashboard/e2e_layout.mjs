// The dashboard's display at the two widths a lab's screens have (1280 and 1920 px): every
// page screenshotted, the header on one line, each plot as wide as its card, no two ticks of
// an axis with the same label, the indentation 0 at rest, Initialization showing what the
// device runs, and a refusal stating the limit. Usage: node e2e_layout.mjs <bioaware> <web root> <artifacts>
import fs from 'node:fs';
import path from 'node:path';
import { check, finishServer, launchBrowser, startServer } from './e2e_common.mjs';

const [bin, webRoot, artifacts] = process.argv.slice(2);
if (!bin || !webRoot || !artifacts) {
  console.error('usage: node e2e_layout.mjs <bioaware> <web root> <artifacts dir>');
  process.exit(2);
}
fs.mkdirSync(artifacts, { recursive: true });

const server = await startServer(bin, webRoot);
const browser = await launchBrowser();
const page = browser.context.pages()[0] || (await browser.context.newPage());
const pageErrors = [];
page.on('pageerror', (e) => pageErrors.push(String(e)));
let failed = false;
const base = `http://127.0.0.1:${server.port}/`;
const store = (expr) => page.evaluate(`(() => { const s = window.__bioaware; return ${expr}; })()`);

// Per page: what must be on it before the shot.
const pages = [
  ['home', '[data-testid=state]'],
  ['init', '[data-testid=specimen-SS3]'],
  ['measure', '#p-force canvas'],
  ['vr', '[data-testid=vr-canvas]'],
  ['impedance', '#p-i canvas'],
  ['contact', '#ct-info'],
  ['psy', '[data-testid=psy-start]'],
];

/** Every live plot: its width against its card's content box, and its axes' tick labels. */
const plotReport = () => page.evaluate(() => [...(window.__plots || [])].map((p) => {
  const card = p.root.closest('.card');
  const cs = card ? getComputedStyle(card) : null;
  const inner = card ? card.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight) : p.width;
  const hidden = card ? card.hidden || card.offsetParent === null : false;
  return { id: p.root.parentElement ? p.root.parentElement.id : '?', width: p.width, inner, hidden,
           ticks: p.axes.map((a) => (a._values || []).map(String)), splits: p.axes.map((a) => a._splits || []) };
}));

try {
  await page.setViewportSize({ width: 1920, height: 1080 });
  await page.goto(base + '#/home');
  await page.waitForFunction(() => window.__bioaware.status && window.__bioaware.status.loop_rate_Hz > 0, null, { timeout: 20000 });
  await page.click('[data-testid=start]');
  await page.waitForFunction(() => window.__bioaware.status.state === 'running');

  // At rest (no press): the load cell reads noise, the shown indentation is 0.
  await page.waitForTimeout(1500);
  const rest = await store('({ f: Math.max(...s.hist.force.map(Math.abs)), d: Math.max(...s.hist.depthEst) })');
  check(rest.d === 0, `at rest the estimated indentation is 0 (load cell within ±${rest.f.toFixed(3)} N)`);

  // Initialization on start-up: the box holds what the device runs, the crown is no clamp.
  await page.click('#nav a[data-page=init]');
  await page.waitForSelector('[data-testid=specimen-SS3]');
  await page.waitForFunction(() => document.querySelector('#k').value !== '');
  const init = await store('s.init');
  const box = Number(await page.inputValue('#k'));
  const crown = await page.textContent('[data-testid=crown]');
  check(Math.abs(box - init.stiffness_N_per_mm) < 1e-9, `the stiffness box shows the running reference ${box} N/mm`);
  check(init.crown_mm == null ? /beyond/.test(crown) : /\d+\.\d+ mm/.test(crown),
    `the FYD crown beside it is consistent: "${crown}"`);

  // A refusal states the device's limit.
  await page.fill('#k', '1.5');
  await page.click('#apply-k');
  await page.waitForFunction(() => /refused/.test(document.querySelector('#message').textContent));
  const refusal = await page.textContent('#message');
  check(/stiffness 1\.5 N\/mm beyond the device's [\d.]+–[\d.]+ N\/mm/.test(refusal), `refusal names the limit: "${refusal}"`);

  for (const width of [1280, 1920]) {
    await page.setViewportSize({ width, height: 1000 });
    for (const [name, ready] of pages) {
      await page.click(`#nav a[data-page=${name}]`);
      await page.waitForSelector(ready, { state: 'attached' });
      if (name === 'impedance') await page.waitForFunction(() => window.__bioaware.imp.t.length > 200, null, { timeout: 30000 });
      await page.waitForTimeout(400);  // a few frames: the plots fit their cards, the data arrive
      const header = await page.evaluate(() => {
        const h = document.querySelector('header');
        const tops = [...h.children].map((c) => Math.round(c.getBoundingClientRect().top + c.getBoundingClientRect().height / 2));
        return { height: h.getBoundingClientRect().height, spread: Math.max(...tops) - Math.min(...tops), scroll: h.scrollWidth - h.clientWidth };
      });
      check(header.height < 56 && header.spread <= 4 && header.scroll <= 0,
        `${width} px, ${name}: the header is one line (${header.height.toFixed(0)} px high)`);
      for (const p of await plotReport()) {
        if (p.hidden) continue;
        check(p.width >= 0.9 * p.inner, `${width} px, ${name}: plot ${p.id} fills its card (${p.width} of ${p.inner.toFixed(0)} px)`);
        for (const t of p.ticks) {
          const labels = t.filter((x) => x !== '');
          check(new Set(labels).size === labels.length, `${width} px, ${name}: plot ${p.id} ticks distinct (${labels.join(' ')})`);
        }
        // Each label says its tick's value: no 0.05 shown as "0.1".
        for (const [i, vals] of p.splits.entries()) {
          const labels = p.ticks[i], step = Math.min(...vals.slice(1).map((v, k) => Math.abs(v - vals[k])));
          const off = vals.filter((v, k) => labels[k] !== '' && Number.isFinite(step) && Math.abs(Number(labels[k]) - v) > step * 1e-3);
          check(off.length === 0, `${width} px, ${name}: plot ${p.id} axis ${i} labels its ticks' values (${labels.join(' ')})`);
        }
      }
      await page.screenshot({ path: path.join(artifacts, `layout-${width}-${name}.png`), fullPage: true, timeout: 120000 });
    }
  }
  check(pageErrors.length === 0, 'no page errors ' + pageErrors.join('; '));
} catch (e) {
  failed = true;
  console.error('FAIL:', e.message);
  try { await page.screenshot({ path: path.join(artifacts, 'layout-failure.png'), fullPage: true }); } catch { /* gone */ }
} finally {
  await browser.close();
  if (!(await finishServer(server))) failed = true;
}
process.exit(failed ? 1 : 0);
