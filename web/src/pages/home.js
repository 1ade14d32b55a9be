// Home (fig. 4.8): the devices, their state, the loop's measured rate and worst period, start/stop.
import { on, send, store } from '../store.js';

export default function home(root) {
  root.innerHTML = `
  <div class="cards">
    <div class="card"><h3>Devices</h3>
      <table id="devices"><tr><th>device</th><th>kind</th><th>controller</th><th>state</th><th>safety</th><th>mode</th></tr></table>
      <div class="row">
        <button class="primary" data-testid="start">Start</button>
        <button data-testid="stop-home" class="stop">Stop</button>
        <button data-testid="reset">Reset fault</button>
      </div>
      <p class="hint">Start runs the controller; Stop relaxes the fabric and withdraws the finger (it needs no token and always works).</p>
    </div>
    <div class="card"><h3>Control loop</h3>
      <table>
        <tr><td>measured rate</td><td class="num" data-testid="rate">–</td></tr>
        <tr><td>worst period (since start)</td><td class="num" data-testid="worst">–</td></tr>
        <tr><td>worst period (last second)</td><td class="num" id="worst-recent">–</td></tr>
        <tr><td>ticks</td><td class="num" id="ticks">–</td></tr>
        <tr><td>recorded samples</td><td class="num" id="recorded">–</td></tr>
        <tr><td>dropped (record / stream)</td><td class="num" id="dropped">–</td></tr>
        <tr><td>clients</td><td class="num" id="clients">–</td></tr>
      </table>
    </div>
  </div>`;
  root.querySelector('[data-testid=start]').onclick = () => send({ type: 'start' });
  root.querySelector('[data-testid=stop-home]').onclick = () => send({ type: 'stop' });
  root.querySelector('[data-testid=reset]').onclick = () => send({ type: 'reset' });
  const $ = (sel) => root.querySelector(sel);
  const render = () => {
    const h = store.hello, s = store.status;
    if (!h) return;
    const label = (d) => `${d.name} (${d.simulated ? 'simulated' : 'real'}${d.link ? ', ' + d.link : ''})`;
    const rows = h.devices.map((d, k) => k === 0
      ? `<tr><td data-testid="device">${label(d)}</td><td>${d.kind}</td>
      <td>${d.controller}</td><td data-testid="state">${s ? s.state : '–'}</td>
      <td data-testid="safety" class="${s && s.safety !== 'ok' ? 'fault' : ''}">${s ? s.safety : '–'}</td>
      <td>${s ? s.mode : '–'}</td></tr>`
      : d.kind === 'vsa'
        ? `<tr><td>${label(d)}</td><td>${d.kind}</td><td>${d.controller}</td>
      <td>replaying</td><td>–</td><td>observer (see Impedance)</td></tr>`
        : `<tr><td>${label(d)}</td><td>${d.kind}</td><td>${d.controller}</td>
      <td>streaming</td><td>–</td><td>see Contact</td></tr>`).join('');
    $('#devices').innerHTML = '<tr><th>device</th><th>kind</th><th>controller</th><th>state</th><th>safety</th><th>mode</th></tr>' + rows;
    if (!s) return;
    $('[data-testid=rate]').textContent = `${s.loop_rate_Hz.toFixed(1)} Hz`;
    $('[data-testid=worst]').textContent = `${s.worst_period_ms.toFixed(3)} ms`;
    $('#worst-recent').textContent = `${s.worst_period_recent_ms.toFixed(3)} ms`;
    $('#ticks').textContent = s.ticks;
    $('#recorded').textContent = s.recorded_samples;
    $('#dropped').textContent = `${s.record_dropped} / ${s.stream_dropped}`;
    $('#clients').textContent = s.clients;
  };
  let last = 0;
  const offS = on('status', () => { const n = performance.now(); if (n - last > 200) { last = n; render(); } });
  const offH = on('hello', render);
  render();
  return { destroy() { offS(); offH(); } };
}
