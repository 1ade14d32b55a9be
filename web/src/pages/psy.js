// Psychophysics (ch. 4.2.3, 4.3): the experimenter's view of a pairwise or ranking session.
// The server schedules the trials (psychophysics module), records each answer to the CSV the
// `bioaware psychophysics` CLI reads, and sends the results; this page only shows them.
import { on, send, store } from '../store.js';

const SPECIMENS = ['SS1', 'SS2', 'SS3', 'SS4', 'SS5'];
const f3 = (x) => (x == null ? '–' : x.toFixed(3));
const iv = (i) => (i ? `[${f3(i[0])}, ${f3(i[1])}]` : '–');

export default function psy(root) {
  root.innerHTML = `
  <div class="cards">
    <div class="card"><h3>Session</h3>
      <div class="row">
        <label>protocol <select id="psy-mode" data-testid="psy-mode"><option value="pairwise">pairwise (vs SS3)</option><option value="ranking">ranking SS1–SS5</option></select></label>
        <label>subject <input id="psy-subject" data-testid="psy-subject" value="subject1" size="12"></label>
        <label>repetitions <input id="psy-reps" data-testid="psy-reps" type="number" min="1" max="10" value="1"></label>
        <label>seed <input id="psy-seed" type="number" min="0" placeholder="random"></label>
        <button class="primary" data-testid="psy-start">Start session</button>
      </div>
      <p class="hint">Pairwise: every comparison specimen against the standard SS3 once per repetition, in random order, each pair in random presentation order; the subject says which of the two felt softer. Ranking: the five specimens presented in a random order, sorted by the subject from softest to stiffest. Each answer is written (and fsync'ed) to the session CSV at once.</p>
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
    $('#psy-file').innerHTML = `${p.mode} · subject ${p.subject} · seed ${p.seed} · ${p.answered}/${p.trials} answered<br>
      recorded to <code>${p.csv}</code> — re-analyse with <code>bioaware psychophysics ${p.mode} --responses ${p.csv}</code>`;
    const t = p.trial;
    const trial = $('#psy-trial');
    if (!t) {
      trial.innerHTML = `<b data-testid="psy-done">Session complete</b> (${p.trials} trials).`;
    } else if (p.mode === 'pairwise') {
      trial.innerHTML = `<p>Trial <b>${t.trial}</b> of ${p.trials}: present <b>1</b> = ${t.intervals[0]}, then <b>2</b> = ${t.intervals[1]}.</p>
        <div class="row">${t.intervals.map((s, i) => `<button data-render="${s}">render ${i + 1} (${s}) on the FYD-2</button>`).join('')}</div>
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
    if (!r) { res.textContent = 'No answers yet.'; return; }
    const tot = r.total_accuracy_estimate;
    let html = `<p>total accuracy <b data-testid="psy-total">${f3(tot.mean_correct)}</b> (${tot.correct}/${tot.n}),
      Wald 95 % (4.7) ${iv(tot.wald_95)}, Wilson 95 % ${iv(tot.wilson_95)}</p>`;
    if (p.mode === 'pairwise') {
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
