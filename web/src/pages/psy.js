// Psychophysics (ch. 4.2.3, 4.3): the experimenter's view of a pairwise, ranking or adaptive
// (staircase, QUEST) session. The server schedules the trials (psychophysics module), records
// each answer to the CSV the `bioaware psychophysics` CLI reads, and sends the results.
import { on, send, store } from '../store.js';

const SPECIMENS = ['SS1', 'SS2', 'SS3', 'SS4', 'SS5'];
const f3 = (x) => (x == null ? '–' : x.toFixed(3));
const iv = (i) => (i ? `[${f3(i[0])}, ${f3(i[1])}]` : '–');

export default function psy(root) {
  root.innerHTML = `
  <div class="cards">
    <div class="card"><h3>Session</h3>
      <div class="row">
        <label>protocol <select id="psy-mode" data-testid="psy-mode"><option value="pairwise">pairwise (vs SS3)</option><option value="ranking">ranking SS1–SS5</option><option value="staircase-1u2d">staircase 1-up-2-down (70.7 %)</option><option value="staircase-1u3d">staircase 1-up-3-down (79.4 %)</option><option value="quest">QUEST (82 %)</option></select></label>
        <label>subject <input id="psy-subject" data-testid="psy-subject" value="subject1" size="12"></label>
        <label>repetitions <input id="psy-reps" data-testid="psy-reps" type="number" min="1" max="10" value="1"></label>
        <label>seed <input id="psy-seed" type="number" min="0" placeholder="random"></label>
        <button class="primary" data-testid="psy-start">Start session</button>
      </div>
      <p class="hint">Pairwise: every comparison specimen against the standard SS3 once per repetition, in random order, each pair in random presentation order; the subject says which of the two felt softer. Ranking: the five specimens presented in a random order, sorted by the subject from softest to stiffest. Staircase and QUEST: SS3 against a stiffer comparison whose difference (N/m) the procedure chooses from the answers so far; the staircase ends after 12 reversals, QUEST after 40 trials; the file is fitted with a 2AFC Weibull (<code>bioaware psychophysics fit</code>). Each answer is written (and fsync'ed) to the session CSV at once.</p>
      <p id="psy-file" class="hint"></p>
    </div>
    <div class="card"><h3>Trial</h3><div id="psy-trial" data-testid="psy-trial">No session.</div></div>
    <div class="card"><h3>Results</h3><div id="psy-results" data-testid="psy-results">No answers yet.</div></div>
  </div>`;
  const $ = (s) => root.querySelector(s);
  let order = [];
  $('[data-testid=psy-start]').onclick = () => {
    const m = { type: 'psy_start', mode: $('#psy-mode').value, subject: $('#psy-subject').value.trim(),
      repetitions: parseInt($('#psy-reps').value, 10) || 1 };
    if ($('#psy-seed').value !== '') m.seed = parseInt($('#psy-seed').value, 10);
    send(m);
  };
  const render = () => {
    const p = store.psy;
    if (!p || !p.mode) return;
    const adaptive = p.mode !== 'pairwise' && p.mode !== 'ranking';
    const cli = adaptive ? `bioaware psychophysics fit --data ${p.csv} --sigmoid weibull --experiment 2afc --reference 118`
      : `bioaware psychophysics ${p.mode} --responses ${p.csv}`;
    $('#psy-file').innerHTML = `${p.mode} · subject ${p.subject} · seed ${p.seed} · ${p.answered}${adaptive ? '' : '/' + p.trials} answered<br>
      recorded to <code>${p.csv}</code> — re-analyse with <code>${cli}</code>`;
    const t = p.trial;
    const trial = $('#psy-trial');
    if (!t) {
      trial.innerHTML = `<b data-testid="psy-done">Session complete</b> (${p.trials} trials).`;
    } else if (p.mode === 'pairwise' || adaptive) {
      trial.innerHTML = `<p>Trial <b>${t.trial}</b>${adaptive ? ` (difference ${f3(t.stimulus)} N/m)` : ` of ${p.trials}`}: present <b>1</b> = ${t.intervals[0]}, then <b>2</b> = ${t.intervals[1]}.</p>
        <div class="row">${adaptive ? '' : t.intervals.map((s, i) => `<button data-render="${s}">render ${i + 1} (${s}) on the FYD-2</button>`).join('')}</div>
        <p>Which one felt softer?</p>
        <div class="row"><button class="primary" data-testid="psy-softer-1">1 was softer</button>
        <button class="primary" data-testid="psy-softer-2">2 was softer</button></div>`;
      for (const k of [1, 2])
        trial.querySelector(`[data-testid=psy-softer-${k}]`).onclick = () => send({ type: 'psy_answer', trial: t.trial, softer_interval: k });
    } else {
      trial.innerHTML = `<p>Trial <b>${t.trial}</b> of ${p.trials}: present in this order: <b>${t.presentation.join(', ')}</b>.</p>
        <div class="row">${t.presentation.map((s) => `<button data-render="${s}">render ${s}</button>`).join('')}</div>
        <p>The subject's order, softest first (click in order):</p>
        <div class="row">${SPECIMENS.map((s) => `<button data-testid="psy-rank-${s}" ${order.includes(s) ? 'class="selected"' : ''}>${s}</button>`).join('')}
        <button data-testid="psy-rank-clear">clear</button></div>
        <p data-testid="psy-rank-order">${order.join(' < ') || '–'}</p>
        <button class="primary" data-testid="psy-rank-submit" ${order.length === 5 ? '' : 'disabled'}>Record ranking</button>`;
      for (const s of SPECIMENS)
        trial.querySelector(`[data-testid=psy-rank-${s}]`).onclick = () => { if (!order.includes(s)) order.push(s); render(); };
      trial.querySelector('[data-testid=psy-rank-clear]').onclick = () => { order = []; render(); };
      trial.querySelector('[data-testid=psy-rank-submit]').onclick = () => send({ type: 'psy_answer', trial: t.trial, ranking: order });
    }
    for (const b of trial.querySelectorAll('[data-render]')) b.onclick = () => send({ type: 'configure', specimen: b.dataset.render });
    const r = p.results;
    const res = $('#psy-results');
    if (!r || !r.total_accuracy_estimate) { res.textContent = 'No answers yet.'; return; }
    const tot = r.total_accuracy_estimate;
    let html = `<p>total accuracy <b data-testid="psy-total">${f3(tot.mean_correct)}</b> (${tot.correct}/${tot.n}),
      Wald 95 % (4.7) ${iv(tot.wald_95)}, Wilson 95 % ${iv(tot.wilson_95)}</p>`;
    if (adaptive) {
      const pr = r.procedure;
      html += `<table data-testid="psy-adaptive"><tr><th>procedure</th><td>${pr.procedure}</td></tr>
        <tr><th>trials</th><td class="num">${pr.trials}</td></tr>
        <tr><th>target P(correct)</th><td class="num">${f3(pr.target_p)}</td></tr>
        <tr><th>procedure's threshold (N/m)</th><td class="num" data-testid="psy-threshold">${f3(pr.threshold)}</td></tr>
        ${pr.reversals ? `<tr><th>reversals</th><td>${pr.reversals.length}: ${pr.reversals.map(f3).join(', ')}</td></tr>` : ''}
        ${pr.threshold_ci95 ? `<tr><th>QUEST 95 % credible interval</th><td class="num">${iv(pr.threshold_ci95)}</td></tr>` : ''}</table>`;
      const fit = r.fit;
      html += fit ? `<h4>2AFC Weibull fit of the file (psignifit parameterisation${fit.gof_p == null ? ', point estimate while the session runs' : ', 999 bootstrap samples'})</h4>
        <table data-testid="psy-fit"><tr><th>JND at 75 % (N/m)</th><td class="num">${f3(fit.jnd)}</td><td class="num">${iv(fit.jnd_ci95)}</td></tr>
        <tr><th>Weber fraction (JND / 118 N/m)</th><td class="num">${f3(fit.weber_fraction)}</td><td class="num">${iv(fit.weber_fraction_ci95)}</td></tr>
        <tr><th>threshold (ln N/m)</th><td class="num">${f3(fit.threshold)}</td><td class="num">${iv(fit.ci95.threshold)}</td></tr>
        <tr><th>width (ln N/m)</th><td class="num">${f3(fit.width)}</td><td class="num">${iv(fit.ci95.width)}</td></tr>
        <tr><th>lapse</th><td class="num">${f3(fit.lapse)}</td><td class="num">${iv(fit.ci95.lapse)}</td></tr>
        <tr><th>deviance, gof p</th><td class="num">${f3(fit.deviance)}</td><td class="num">${f3(fit.gof_p)}</td></tr></table>`
        : '<p>The fit needs answers at 3 stimulus levels.</p>';
    } else if (p.mode === 'pairwise') {
      html += '<table><tr><th>comparison</th><th>n</th><th>mean correct</th><th>Wald 95 % (4.7)</th><th>Wilson 95 %</th></tr>' +
        r.comparisons.map((c) => `<tr><td>${c.comparison} vs SS3</td><td class="num">${c.n}</td><td class="num">${f3(c.mean_correct)}</td>
          <td class="num">${iv(c.wald_95)}</td><td class="num">${iv(c.wilson_95)}</td></tr>`).join('') + '</table>';
      html += `<h4>Confusion matrix (rows: comparison; columns: judged softer)</h4>
        <table data-testid="psy-confusion"><tr><th></th>${r.confusion.columns.map((c) => `<th>${c}</th>`).join('')}</tr>` +
        r.confusion.counts.map((row, i) => `<tr><th>${r.confusion.rows[i]}</th>${row.map((n) => `<td class="num">${n}</td>`).join('')}</tr>`).join('') +
        '</table>';
    } else {
      html += `<h4>Confusion matrix (rows: true specimen; columns: ranked as)</h4>
        <table data-testid="psy-confusion"><tr><th></th>${r.labels.map((c) => `<th>${c}</th>`).join('')}<th>relative accuracy</th><th>Wald 95 % (4.7)</th><th>Wilson 95 %</th></tr>` +
        r.confusion.map((row, i) => {
          const e = r.relative_accuracy_estimate[i];
          return `<tr><th>${r.labels[i]}</th>${row.map((n, j) => `<td class="num"${i === j ? ' style="font-weight:700"' : ''}>${n}</td>`).join('')}
            <td class="num">${f3(e.mean_correct)}</td><td class="num">${iv(e.wald_95)}</td><td class="num">${iv(e.wilson_95)}</td></tr>`;
        }).join('') + '</table>';
    }
    res.innerHTML = html;
  };
  const offs = [on('psy', () => { order = []; render(); }), on('hello', render)];
  render();
  return { destroy() { offs.forEach((o) => o()); } };
}
