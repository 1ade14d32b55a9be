// End-to-end test of the dashboard in Debian's chromium (playwright-core from web/'s npm
// packages): Home -> Start -> Initialization SS3 -> Measurement press (plots and F(A) pairs
// update) -> Virtual Reality canvas draws -> Impedance -> Contact -> Psychophysics sessions -> STOP. A screenshot of each page goes to the
// artifacts directory. Usage: node e2e.mjs <bioaware binary> <web root> <artifacts dir>
import fs from 'node:fs';
import path from 'node:path';
import { check, finishServer, launchBrowser, startServer } from './e2e_common.mjs';

const [bin, webRoot, artifacts] = process.argv.slice(2);
if (!bin || !webRoot || !artifacts) {
  console.error('usage: node e2e.mjs <bioaware> <web root> <artifacts dir>');
  process.exit(2);
}
fs.mkdirSync(artifacts, { recursive: true });
fs.rmSync(path.join(artifacts, 'failure.png'), { force: true });

const server = await startServer(bin, webRoot);
const browser = await launchBrowser();
const context = browser.context;
let failed = false;
const pageErrors = [];
const page = context.pages()[0] || (await context.newPage());
try {
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  const base = `http://127.0.0.1:${server.port}/`;
  // Generous: under load a WebGL page renders in software slowly, and the shot waits for a frame.
  const shot = (name) => page.screenshot({ path: path.join(artifacts, name + '.png'), fullPage: true, timeout: 120000 });
  const store = (expr) => page.evaluate(`(() => { const s = window.__bioaware; return ${expr}; })()`);

  // Home: the device, its state and the measured loop rate.
  await page.goto(base + '#/home');
  await page.waitForFunction(() => /Hz/.test(document.querySelector('[data-testid=rate]')?.textContent || ''));
  await page.waitForFunction(() => window.__bioaware.status && window.__bioaware.status.loop_rate_Hz > 0, null, { timeout: 15000 });
  check((await page.textContent('#devices')).includes('FYD-2'), 'Home lists the simulated FYD-2');
  await page.click('[data-testid=start]');
  await page.waitForFunction(() => document.querySelector('[data-testid=state]')?.textContent === 'running');
  check(true, 'Start: the device runs');
  await shot('home');

  // Initialization: SS3 and where it maps on the characterization curves.
  await page.click('#nav a[data-page=init]');
  await page.waitForSelector('[data-testid=specimen-SS3]');
  await page.click('[data-testid=specimen-SS3]');
  await page.waitForFunction(() => (document.querySelector('[data-testid=selected]')?.textContent || '').includes('SS3'));
  const crown = await page.textContent('[data-testid=crown]');
  check(/\d+\.\d+ mm/.test(crown), `SS3 maps to the FYD crown position ${crown}`);
  await page.waitForFunction(() => {
    const s = window.__bioaware;
    return s.init.specimen === 'SS3' && Math.abs(s.status.reference.stiffness_N_per_mm - 0.118) < 1e-9;
  });
  check(true, 'the loop runs with SS3\'s 0.118 N/mm');
  await shot('initialization');

  // Measurement: a simulated press; the plots and the F(A) pairs update.
  await page.click('#nav a[data-page=measure]');
  await page.waitForSelector('[data-testid=press]');
  const batches0 = await store('s.batches');
  const pairs0 = await store('s.pairsTotal');
  await page.fill('#pf', '3.5');
  await page.fill('#pc', '3');
  await page.click('[data-testid=press]');
  await page.waitForFunction(() => window.__bioaware.pairsTotal >= 5, null, { timeout: 30000 });
  await page.waitForFunction(() => Math.max(...window.__bioaware.hist.force) > 1.0, null, { timeout: 20000 });
  check((await store('s.batches')) > batches0 + 10, 'samples stream in');
  check((await store('s.pairsTotal')) > pairs0, 'F(A) pairs arrive during the press');
  await page.waitForFunction(() => /[1-9]\d* F\(A\) pairs/.test(document.querySelector('[data-testid=pairs-count]').textContent));
  check(await page.evaluate(() => document.querySelectorAll('#p-force canvas, #p-fa canvas').length >= 2), 'uPlot plots are drawn');
  await page.waitForFunction(() => document.querySelector('#frame').naturalWidth > 0 && document.querySelector('#mask').naturalWidth > 0);
  check(true, 'camera frame and binarization shown');
  await page.waitForTimeout(500);
  await shot('measurement');

  // Virtual Reality: the nested cones drawn while the presses go on.
  await page.click('#nav a[data-page=vr]');
  await page.click('[data-testid=vr-press]');
  await page.waitForFunction(() => window.__vr && window.__vr.frames > 20 && window.__vr.cones > 2 && window.__bioaware.cone,
    null, { timeout: 30000 });
  const drawn = await page.evaluate(() => {
    const c = document.querySelector('[data-testid=vr-canvas]');
    const t = document.createElement('canvas');
    t.width = c.width; t.height = c.height;
    const g = t.getContext('2d');
    g.drawImage(c, 0, 0);
    const d = g.getImageData(0, 0, t.width, t.height).data;
    let n = 0;
    // The cone's lateral surface and contact disc are the only warm (orange, red) pixels.
    for (let i = 0; i < d.length; i += 4) if (d[i] > d[i + 2] + 40) n++;
    return n / (d.length / 4);
  });
  check(drawn > 0.005, `the VR canvas draws the indentation cone (${(100 * drawn).toFixed(1)} % of its pixels)`);
  await shot('virtual-reality');

  // Impedance: the simulated VSA's estimates against the truth, live.
  await page.click('#nav a[data-page=impedance]');
  await page.waitForFunction(() => window.__bioaware.imp.t.length > 100, null, { timeout: 30000 });
  await page.waitForFunction(() => document.querySelectorAll('#imp-table tr').length === 4);
  check(await page.evaluate(() => document.querySelectorAll('#p-k canvas').length > 0), 'Impedance: estimated vs true stiffness plotted');
  await shot('impedance');

  // Contact: the patch, the detected point and the force arrow.
  await page.click('#nav a[data-page=contact]');
  await page.waitForFunction(() => window.__contact && window.__contact.drawn && window.__contact.frames > 10 &&
    window.__bioaware.contact && window.__bioaware.contact.contact, null, { timeout: 30000 });
  check((await page.textContent('#ct-info')).includes('error'), 'Contact: the detected point and its error are shown');
  await shot('contact');

  // Psychophysics: a pairwise session (4 trials) answered by clicks, results with intervals and
  // the confusion matrix; then a one-trial ranking with its 5x5 confusion matrix.
  await page.click('#nav a[data-page=psy]');
  await page.selectOption('[data-testid=psy-mode]', 'pairwise');
  await page.fill('[data-testid=psy-reps]', '1');
  await page.click('[data-testid=psy-start]');
  await page.waitForFunction(() => window.__bioaware.psy && window.__bioaware.psy.mode === 'pairwise' && window.__bioaware.psy.trials === 4);
  for (let k = 0; k < 4; k++) {
    await page.waitForFunction((n) => window.__bioaware.psy.answered === n, k);
    await page.click(`[data-testid=psy-softer-${1 + (k % 2)}]`);
  }
  await page.waitForSelector('[data-testid=psy-done]');
  const pw = await page.evaluate(() => window.__bioaware.psy);
  const cells = await page.$$eval('[data-testid=psy-confusion] td', (tds) => tds.map((td) => Number(td.textContent)));
  check(cells.length === 8 && cells.reduce((a, b) => a + b, 0) === 4, 'Psychophysics: pairwise confusion matrix counts the 4 answers');
  check(pw.results.comparisons.length === 4 && (await page.textContent('[data-testid=psy-results]')).includes('Wald 95 %'),
    `Psychophysics: accuracies with (4.7) intervals shown (total ${pw.results.total_accuracy_estimate.mean_correct}); CSV ${pw.csv}`);
  await shot('psychophysics-pairwise');
  await page.selectOption('[data-testid=psy-mode]', 'ranking');
  await page.click('[data-testid=psy-start]');
  await page.waitForFunction(() => window.__bioaware.psy.mode === 'ranking' && window.__bioaware.psy.trial);
  for (const s of ['SS1', 'SS2', 'SS4', 'SS3', 'SS5']) await page.click(`[data-testid=psy-rank-${s}]`);
  await page.click('[data-testid=psy-rank-submit]');
  await page.waitForSelector('[data-testid=psy-done]');
  const rk = await page.evaluate(() => window.__bioaware.psy.results);
  const rcells = await page.$$eval('[data-testid=psy-confusion] tr', (trs) => trs.length);
  check(rk.confusion[2][3] === 1 && rk.confusion[3][2] === 1 && rk.total_accuracy === 0.6 && rcells === 6,
    'Psychophysics: ranking confusion matrix (SS3/SS4 swapped) and total accuracy 0.6 shown');
  await shot('psychophysics');
  // A QUEST session (40 trials) answered by clicks, always naming SS3 softer: the threshold
  // falls, and the 2AFC Weibull fit of the recorded file is shown with its intervals.
  await page.selectOption('[data-testid=psy-mode]', 'quest');
  await page.click('[data-testid=psy-start]');
  await page.waitForFunction(() => window.__bioaware.psy.mode === 'quest' && window.__bioaware.psy.trial);
  for (let k = 0; k < 40; k++) {
    await page.waitForFunction((n) => window.__bioaware.psy.answered === n && window.__bioaware.psy.trial, k);
    const iv = await page.evaluate(() => window.__bioaware.psy.trial.intervals);
    await page.click(`[data-testid=psy-softer-${1 + iv.indexOf('SS3')}]`);
  }
  await page.waitForSelector('[data-testid=psy-done]');
  const qu = await page.evaluate(() => window.__bioaware.psy.results);
  check(qu.procedure.trials === 40 && qu.procedure.threshold < 20 && qu.fit && qu.fit.gof_p !== null &&
    (await page.textContent('[data-testid=psy-fit]')).includes('Weber fraction'),
    `Psychophysics: QUEST ran 40 trials (threshold ${qu.procedure.threshold.toFixed(2)} N/m), fit of its file shown`);
  await shot('psychophysics-quest');

  // STOP: from any page, the device goes idle and the finger withdraws.
  await page.click('[data-testid=stop]');
  await page.waitForFunction(() => window.__bioaware.status.state === 'idle');
  await page.click('#nav a[data-page=home]');
  await page.waitForFunction(() => document.querySelector('[data-testid=state]')?.textContent === 'idle');
  check(true, 'STOP: the device is idle');
  check(pageErrors.length === 0, 'no page errors ' + pageErrors.join('; '));
} catch (e) {
  failed = true;
  console.error('FAIL:', e.message);
  console.error('page errors:', pageErrors.join('; ') || 'none');
  try {
    console.error('vr:', await page.evaluate(() => JSON.stringify(window.__vr || null)));
    await page.screenshot({ path: path.join(artifacts, 'failure.png'), fullPage: true });
  } catch { /* the page is gone */ }
} finally {
  await browser.close();
  if (!(await finishServer(server))) failed = true;
}
process.exit(failed ? 1 : 0);
