// Measurement (ch. 4.1.4, fig. 5.9b): live contact area, force, indentation and motor
// positions; the camera frame beside its binarization; the F(A) plane with the reference
// curve, its +-25 % band and the measured pairs filling it as the finger presses.
import { on, send, store } from '../store.js';
import { pointsOnly, timePlot, xyPlot } from '../plots.js';

export default function measure(root) {
  root.innerHTML = `
  <div class="row">
    <button class="primary" data-testid="press">Simulated press</button>
    <span class="hint" id="no-finger" hidden>the subject presses (no simulated finger on this device)</span>
    force <input type="number" id="pf" value="3.5" step="0.1"> N, presses <input type="number" id="pc" value="1" step="1">
    <span class="hint" id="pairs-count" data-testid="pairs-count">0 F(A) pairs</span>
    <span class="hint" id="batches" data-testid="batches"></span>
  </div>
  <div class="cards">
    <div class="card"><h3>Force</h3><div id="p-force"></div></div>
    <div class="card"><h3>Contact area</h3><div id="p-area"></div></div>
    <div class="card"><h3>Indentation</h3><div id="p-depth"></div></div>
    <div class="card" id="c-motors"><h3>Motor positions</h3><div id="p-motors"></div></div>
    <div class="card" id="c-crown" hidden><h3>FYD crown position (fig. 4.4)</h3><div id="p-crown"></div></div>
    <div class="card"><h3>F(A) plane (fig. 5.9b)</h3><div id="p-fa"></div>
      <p class="hint" id="within"></p></div>
    <div class="card"><h3>Camera and binarization (4.1)</h3>
      <div class="camera"><img id="frame" alt="camera frame"><img id="mask" alt="binarization"></div>
      <p class="hint" id="cam-area"></p></div>
  </div>`;
  const $ = (s) => root.querySelector(s);
  $('[data-testid=press]').onclick = () =>
    send({ type: 'press', force_N: Number($('#pf').value), count: Math.round(Number($('#pc').value)) });
  const pForce = timePlot($('#p-force'), '', 'F [N]', ['load cell']);
  const pArea = timePlot($('#p-area'), '', 'A [mm²]', ['camera']);
  const pDepth = timePlot($('#p-depth'), '', 'δ [mm]', ['estimated (5.3)', 'true (simulator)']);
  const pMotors = timePlot($('#p-motors'), '', 'angle [deg]', ['motor 1', 'motor 2', 'θs command', 'θs measured']);
  const pCrown = timePlot($('#p-crown'), '', 'P [mm]', ['potentiometer', 'reference P_ref']);
  // The FYD has a crown instead of the FYD-2's motors; a real board has no simulated finger.
  const device = () => (store.hello && store.hello.device) || { kind: 'fyd2', finger: true };
  const showDevice = () => {
    const d = device();
    $('#c-motors').hidden = d.kind === 'fyd';
    $('#c-crown').hidden = d.kind !== 'fyd';
    $('[data-testid=press]').disabled = !d.finger;
    $('#no-finger').hidden = d.finger;
    // The FYD's estimate is F / k(P) at the measured crown, not the FYD-2's (5.3).
    for (const l of root.querySelectorAll('#p-depth .u-label'))
      if (/^estimated/.test(l.textContent)) l.textContent = d.kind === 'fyd' ? 'estimated F / k(P)' : 'estimated (5.3)';
  };
  showDevice();
  const band = 'rgba(245, 158, 11, 0.25)';
  const pFa = xyPlot($('#p-fa'), '', 'A [mm²]', 'F [N]', [
    { label: '−25 %', stroke: '#f59e0b', width: 1, spanGaps: true },
    { label: 'reference', stroke: '#1d2330', width: 2, spanGaps: true },
    { label: '+25 %', stroke: '#f59e0b', width: 1, spanGaps: true },
    { label: 'measured pairs', ...pointsOnly('#1d4ed8', 5) },
  ], 440, 300, { bands: [{ series: [3, 1], fill: band }] });

  const faData = () => {
    const i = store.init, p = store.pairs;
    let ra = i ? i.reference_area_mm2 : [], rf = i ? i.reference_force_N : [];
    if (device().kind === 'fyd' && i && i.fa_slope_N_per_mm2) {
      // The FYD's F(A) is the indenter cap's line F = k/(2 pi R) A (ch. 4.1.3), up to the hemisphere.
      const R = store.hello.fyd.indenter_radius_mm, amax = 2 * Math.PI * R * R;
      ra = Array.from({ length: 21 }, (_, k) => (k + 1) * amax / 21);
      rf = ra.map((a) => i.fa_slope_N_per_mm2 * a);
    }
    const xs = [...ra, ...p.area];
    const order = xs.map((_, k) => k).sort((a, b) => xs[a] - xs[b]);
    const x = [], lo = [], ref = [], hi = [], pts = [];
    for (const k of order) {
      const a = xs[k];
      const f = ra.length ? interp(ra, rf, a) : null;
      x.push(a); ref.push(f); lo.push(f == null ? null : 0.75 * f); hi.push(f == null ? null : 1.25 * f);
      pts.push(k >= ra.length ? p.force[k - ra.length] : null);
    }
    let within = 0;
    for (let k = 0; k < p.area.length; k++) {
      const f = ra.length ? interp(ra, rf, p.area[k]) : null;
      if (f != null && Math.abs(p.force[k] - f) <= 0.25 * f) within++;
    }
    $('#within').textContent = p.area.length ? `${within} of ${p.area.length} pairs within ±25 % of the reference` : 'no pairs yet: press';
    return [x, lo, ref, hi, pts];
  };

  let dirty = true, raf = 0, lastCam = 0, camBusy = false;
  const draw = (now) => {
    raf = requestAnimationFrame(draw);
    if (!dirty) return;
    dirty = false;
    const h = store.hist;
    pForce.setData([h.t, h.force]);
    pArea.setData([h.t, h.area]);
    pDepth.setData([h.t, h.depthEst, h.depthTrue]);
    pMotors.setData([h.t, h.m1, h.m2, h.cmd, h.meas]);
    pCrown.setData([h.t, h.crown, h.crownRef]);
    pFa.setData(faData());
    $('#pairs-count').textContent = `${store.pairs.area.length} F(A) pairs`;
    $('#batches').textContent = `${store.batches} batches received`;
    if (now - lastCam > 250 && !camBusy) { lastCam = now; camera(); }
  };
  const camera = async () => {
    camBusy = true;
    try {
      const r = await fetch('api/frame.png?t=' + Date.now());
      const blob = await r.blob();
      const m = await fetch('api/mask.png?t=' + Date.now());
      const mblob = await m.blob();
      swap($('#frame'), blob);
      swap($('#mask'), mblob);
      $('#cam-area').textContent = `binarized area ${Number(r.headers.get('X-Area-mm2')).toFixed(1)} mm² at red threshold ${Number(r.headers.get('X-Threshold'))}`;
    } catch { /* the server went away: the next frame retries */ }
    camBusy = false;
  };
  const offs = [on('samples', () => { dirty = true; }), on('init', () => { dirty = true; }), on('hello', showDevice)];
  raf = requestAnimationFrame(draw);
  return {
    destroy() {
      cancelAnimationFrame(raf);
      offs.forEach((f) => f());
      [pForce, pArea, pDepth, pMotors, pCrown, pFa].forEach((p) => p.destroy());
    },
  };
}

function swap(img, blob) {
  const old = img.src;
  img.src = URL.createObjectURL(blob);
  if (old.startsWith('blob:')) URL.revokeObjectURL(old);
}

function interp(x, y, q) {
  if (q <= x[0]) return y[0] * (q / x[0]);
  for (let k = 1; k < x.length; k++) if (q <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (q - x[k - 1]) / (x[k] - x[k - 1]);
  return null; // beyond the load cell's range: no reference
}
