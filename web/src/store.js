// The one WebSocket connection and the data every page reads: the server's hello (model,
// limits), the latest status, a 10 s history of the samples, the F(A) pairs and the
// Initialization mapping. Pages subscribe to 'samples', 'status', 'init', 'hello', 'reply'.
const HISTORY_S = 10;
const DECIMATE = 4; // keep every 4th 1 kHz sample for the plots (250 Hz)

const listeners = new Map();
export function on(event, fn) {
  if (!listeners.has(event)) listeners.set(event, new Set());
  listeners.get(event).add(fn);
  return () => listeners.get(event).delete(fn);
}
function fire(event, data) {
  for (const fn of listeners.get(event) || []) fn(data);
}

export const store = {
  connected: false,
  hello: null,
  status: null,
  init: null,
  cone: null,
  cones: [],          // nested cones of the current press (4.2)-(4.6)
  token: new URLSearchParams(location.search).get('token') || '',
  hist: { t: [], force: [], area: [], depthEst: [], depthTrue: [], m1: [], m2: [], cmd: [], meas: [], stiff: [], crown: [], crownRef: [] },
  pairs: { area: [], force: [] },
  imp: { t: [], kEst: [], kTrue: [], dEst: [], dTrue: [], iEst: [], iTrue: [] },
  batches: 0,
  pairsTotal: 0,
};

let ws = null;
let nextId = 1;
let decim = 0;

export function send(msg) {
  if (!ws || ws.readyState !== WebSocket.OPEN) return false;
  const m = { ...msg, id: nextId++ };
  if (store.token && m.type !== 'stop') m.token = store.token;
  ws.send(JSON.stringify(m));
  return m.id;
}

function trim(h) {
  if (!h.t.length) return;
  const t0 = h.t[h.t.length - 1] - HISTORY_S;
  let k = 0;
  while (k < h.t.length && h.t[k] < t0) k++;
  if (k > 0) for (const key of Object.keys(h)) h[key].splice(0, k);
}

function onSamples(b) {
  const h = store.hist;
  for (let i = 0; i < b.t_s.length; i++) {
    if (decim++ % DECIMATE) continue;
    h.t.push(b.t_s[i]); h.force.push(b.force_N[i]); h.area.push(b.area_mm2[i]);
    h.depthEst.push(b.depth_est_mm[i]); h.depthTrue.push(b.depth_true_mm[i]);
    h.m1.push(b.motor1_deg[i]); h.m2.push(b.motor2_deg[i]);
    h.cmd.push(b.stretch_cmd_deg[i]); h.meas.push(b.stretch_measured_deg[i]);
    h.stiff.push(b.stiffness_true_N_per_mm[i]);
    h.crown.push(b.crown_mm[i]); h.crownRef.push(b.crown_ref_mm[i]);
  }
  trim(h);
  for (let i = 0; i < b.pair_area_mm2.length; i++) {
    store.pairs.area.push(b.pair_area_mm2[i]);
    store.pairs.force.push(b.pair_force_N[i]);
    store.pairsTotal++;
  }
  if (store.pairs.area.length > 4000) { store.pairs.area.splice(0, 1000); store.pairs.force.splice(0, 1000); }
  store.cone = b.cone;
  if (b.cone) {
    if (!store.inContact) store.cones = []; // a new press: the previous one's cones stay shown until now
    store.inContact = true;
    const last = store.cones[store.cones.length - 1];
    if (!last || Math.abs(b.cone.i_mm - last.i_mm) >= 1.0) store.cones.push(b.cone);
    if (store.cones.length > 40) store.cones.shift();
  } else {
    store.inContact = false;
  }
  store.status = b.status;
  store.batches++;
  fire('samples', b);
  fire('status', b.status);
}

function onImpedance(m) {
  const h = store.imp;
  if (h.t.length && m.t_s.length && m.t_s[0] < h.t[h.t.length - 1]) for (const k of Object.keys(h)) h[k].length = 0;
  for (let i = 0; i < m.t_s.length; i++) {
    h.t.push(m.t_s[i]);
    h.kEst.push(m.stiffness_est_Nm_per_rad[i]); h.kTrue.push(m.stiffness_true_Nm_per_rad[i]);
    h.dEst.push(m.damping_est_Nms_per_rad[i]); h.dTrue.push(m.damping_true_Nms_per_rad[i]);
    h.iEst.push(m.inertia_est_kgm2[i]); h.iTrue.push(m.inertia_true_kgm2[i]);
  }
  const t0 = h.t[h.t.length - 1] - 20;
  let k = 0;
  while (k < h.t.length && h.t[k] < t0) k++;
  if (k > 0) for (const key of Object.keys(h)) h[key].splice(0, k);
  fire('impedance', m);
}

export function connect() {
  const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws';
  ws = new WebSocket(url);
  ws.onopen = () => { store.connected = true; fire('connection', true); };
  ws.onclose = () => {
    store.connected = false;
    fire('connection', false);
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    let m;
    try { m = JSON.parse(ev.data); } catch { return; }
    if (m.type === 'samples') onSamples(m);
    else if (m.type === 'hello') { store.hello = m; store.psy = m.psychophysics; if (!store.init) store.init = m.init; fire('hello', m); if (m.init) fire('init', m.init); }
    else if (m.type === 'init') { store.init = m; store.pairs = { area: [], force: [] }; fire('init', m); }
    else if (m.type === 'reply') fire('reply', m);
    else if (m.type === 'impedance') onImpedance(m);
    else if (m.type === 'contact') { store.contact = m; fire('contact', m); }
    else if (m.type === 'psy') { store.psy = m; fire('psy', m); }
    else if (m.type === 'error') fire('error', m);
  };
}
