// Dashboard entry: hash router over the pages, the global STOP button, the header status.
import './style.css';
import 'uplot/dist/uPlot.min.css';
import { connect, on, send, store } from './store.js';
import home from './pages/home.js';
import init from './pages/init.js';
import measure from './pages/measure.js';
import vr from './pages/vr.js';
import impedance from './pages/impedance.js';
import contact from './pages/contact.js';
import psy from './pages/psy.js';
import hands from './pages/hands.js';

const pages = { home, init, measure, vr, impedance, contact, psy, hands };
const app = document.getElementById('app');
let current = null;

function route() {
  const name = (location.hash.replace(/^#\/?/, '') || 'home').split('?')[0];
  const page = pages[name] || home;
  if (current && current.destroy) current.destroy();
  app.innerHTML = '';
  current = page(app);
  for (const a of document.querySelectorAll('#nav a')) a.classList.toggle('active', a.dataset.page === name);
}

export function notify(text, ok = false) {
  const el = document.getElementById('message');
  el.textContent = text;
  el.className = 'message' + (ok ? ' info' : '');
}

document.getElementById('stop-global').addEventListener('click', () => send({ type: 'stop' }));
on('connection', (up) => {
  const el = document.getElementById('conn');
  el.textContent = up ? 'connected' : 'disconnected';
  el.className = 'badge ' + (up ? 'ok' : 'bad');
});
on('status', (s) => {
  document.getElementById('loopinfo').textContent =
    `${s.state} · loop ${s.loop_rate_Hz.toFixed(1)} Hz · worst period ${s.worst_period_ms.toFixed(2)} ms`;
});
on('reply', (r) => notify(r.accepted ? `${r.command}: accepted` : `${r.command} refused: ${r.reason}`, r.accepted));
on('error', (e) => notify(`error: ${e.error}`));
window.addEventListener('hashchange', route);
window.__bioaware = store; // for the end-to-end test
connect();
route();

// The header names the device the server runs (FYD-2, FYD; "real" for hardware, Home says the rest).
on('hello', (h) => {
  const d = h.device;
  if (d) document.querySelector('.brand').textContent = `bioaware · ${d.name}${d.simulated ? '' : ' · real'}`;
});
