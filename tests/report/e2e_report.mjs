// The reproduction report in chromium at the two widths a lab's screens have (1280 and 1920 px):
// nothing wider than the window, the regime column never broken inside a word, every "why" link
// opening a rendered page at its section. Usage: node e2e_report.mjs BIN ARTIFACTS_DIR
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { check, launchBrowser } from '../dashboard/e2e_common.mjs';

const [bin, artifacts] = process.argv.slice(2);
fs.mkdirSync(artifacts, { recursive: true });
const out = fs.mkdtempSync(path.join(os.tmpdir(), 'bioaware-e2e-report-'));
// Two quick sections with "not reproduced" rows (their "why" links) and plots beside rows.
const run = spawnSync(bin, ['reproduce', 'impedance', 'ftsense', '--quick', '--out', out], { encoding: 'utf8' });
if (run.status !== 0) {
  console.error('FAIL: reproduce exited', run.status, run.stderr.slice(-2000));
  process.exit(1);
}

let failed = false;
const browser = await launchBrowser();
try {
  const page = await browser.context.newPage();
  const index = pathToFileURL(path.join(out, 'index.html')).href;
  for (const width of [1280, 1920]) {
    await page.setViewportSize({ width, height: 900 });
    await page.goto(index);
    const layout = await page.evaluate(() => {
      const doc = document.documentElement;
      // Cells of whole words (unit, kind, regime, verdict, the numbers): none may overflow, which
      // is what a word too long for its column does where breaking inside it is not allowed.
      const words = [...document.querySelectorAll('td.w, th')].map((td) => ({ text: td.textContent, over: td.scrollWidth - td.clientWidth }));
      const tables = [...document.querySelectorAll('table')].map((t) => t.scrollWidth - t.parentElement.clientWidth);
      return { scroll: doc.scrollWidth - doc.clientWidth, words, tables, tolerance: document.querySelectorAll('th[title]').length };
    });
    check(layout.scroll <= 0, `${width} px: the report is no wider than the window (${layout.scroll} px over)`);
    check(Math.max(...layout.tables) <= 1, `${width} px: every table fits its block (worst ${Math.max(...layout.tables)} px over)`);
    check(layout.words.length > 0 && layout.words.every((r) => r.over <= 0),
      `${width} px: no unit, kind, regime, verdict or number breaks inside a word or overflows (${layout.words.filter((r) => r.over > 0).map((r) => r.text).join(', ')})`);
    check(layout.tolerance > 0, `${width} px: the rows' tables have a tolerance column`);
    await page.screenshot({ path: path.join(artifacts, `report-${width}.png`), fullPage: true, timeout: 120000 });
  }
  const links = await page.evaluate(() => [...new Set([...document.querySelectorAll('a')].map((a) => a.getAttribute('href'))
    .filter((h) => h && h.startsWith('docs/')))]);
  check(links.length > 0, `the report links its explanations (${links.length})`);
  for (const href of links) {
    const [file, anchor] = href.split('#');
    check(fs.existsSync(path.join(out, file)), `${href}: the page is in the report folder`);
    await page.goto(pathToFileURL(path.join(out, file)).href + (anchor ? '#' + anchor : ''));
    const target = await page.evaluate((id) => {
      const e = id ? document.getElementById(id) : document.querySelector('h1');
      return e ? { tag: e.tagName, text: e.textContent } : null;
    }, anchor);
    check(target && /^H[1-6]$/.test(target.tag), `${href}: opens at its heading "${target && target.text}"`);
    const raw = await page.evaluate(() => document.querySelectorAll('h1, h2').length === 0 ||
      [...document.querySelectorAll('p, li')].some((e) => /^(#{1,6} |\| )/.test(e.textContent)));
    check(!raw, `${href}: rendered, not raw Markdown`);
  }
} catch (e) {
  failed = true;
  console.error('FAIL:', e.message);
} finally {
  await browser.close();
  fs.rmSync(out, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
