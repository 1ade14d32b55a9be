// Initialization (ch. 4.1.4): a specimen of table 4.1 (SS1-SS5), a stiffness coefficient or a
// silicone F(A) curve, and where it lands on the characterization curves: the FYD crown
// position P_ref and the FYD-2 motor position theta_s over the indentation.
import { on, send, store } from '../store.js';
import { pointsOnly, xyPlot } from '../plots.js';

export default function init(root) {
  root.innerHTML = `
  <div class="cards">
    <div class="card"><h3>Specimen</h3>
      <div class="row" id="specimens"></div>
      <div class="row">stiffness <input type="number" step="0.001" id="k"> N/mm
        <button id="apply-k">Apply</button></div>
      <div class="row">silicone F = &xi; A&sup2;, &xi; <input type="number" step="0.000001" id="xi"> N/mm⁴
        <button id="apply-xi">Apply</button> <span id="silicones"></span></div>
      <p class="hint" id="limits"></p>
      <table>
        <tr><td>selected</td><td data-testid="selected">–</td></tr>
        <tr><td>FYD crown position P<sub>ref</sub></td><td class="num" data-testid="crown">–</td></tr>
        <tr><td>FYD F(A) slope</td><td class="num" id="faslope">–</td></tr>
        <tr><td>FYD-2 motor position at 3 / 6 / 9 mm</td><td class="num" id="motors">–</td></tr>
      </table>
    </div>
    <div class="card"><h3>FYD characterization: stiffness vs crown position</h3><div id="p-fyd"></div></div>
    <div class="card"><h3>FYD-2: motor position &theta;<sub>s</sub> vs indentation</h3><div id="p-fyd2"></div></div>
    <div class="card"><h3>FYD-2 characterization &lambda;(&theta;<sub>s</sub>) (5.1)</h3><div id="p-lambda"></div></div>
  </div>`;
  const $ = (s) => root.querySelector(s);
  const pFyd = xyPlot($('#p-fyd'), '', 'crown [mm]', 'k [N/mm]',
    [{ label: 'characterization', stroke: '#1d4ed8', width: 2 }, { label: 'table 4.1', ...pointsOnly('#6b7280', 6) },
     { label: 'selected', ...pointsOnly('#dc2626', 11) }]);
  const pFyd2 = xyPlot($('#p-fyd2'), '', 'indentation [mm]', 'θs [deg]', [{ label: 'θs(δ)', stroke: '#15803d', width: 2 }]);
  const pLam = xyPlot($('#p-lambda'), '', 'θs [deg]', 'λ [N/mm²]',
    [{ label: 'characterization', stroke: '#1d4ed8', width: 2 }, { label: 'operating points', ...pointsOnly('#dc2626', 7) }]);

  const configure = (msg) => send({ type: 'configure', ...msg });
  $('#apply-k').onclick = () => configure({ stiffness_N_per_mm: Number($('#k').value) });
  $('#apply-xi').onclick = () => configure({ xi_N_per_mm4: Number($('#xi').value) });

  const renderHello = () => {
    const h = store.hello;
    if (!h) return;
    $('#specimens').innerHTML = h.fyd.specimens.map((s) =>
      `<button data-testid="specimen-${s.name}" data-name="${s.name}">${s.name} · ${fmt(s.stiffness_N_per_mm)} N/mm</button>`).join('');
    for (const b of $('#specimens').querySelectorAll('button')) b.onclick = () => configure({ specimen: b.dataset.name });
    $('#silicones').innerHTML = h.fyd2.xi_specimens_N_per_mm4.map((x, i) =>
      `<button data-xi="${x}">silicone ${i + 1}</button>`).join(' ');
    for (const b of $('#silicones').querySelectorAll('button')) b.onclick = () => configure({ xi_N_per_mm4: Number(b.dataset.xi) });
    if ($('#xi').value === '' && h.fyd2.xi_specimens_N_per_mm4.length) $('#xi').value = fmt(h.fyd2.xi_specimens_N_per_mm4[0]);
    const l = h.limits;
    $('#limits').textContent = `Device limits: stiffness ${l.stiffness_N_per_mm.map((v) => v.toFixed(3)).join('–')} N/mm ` +
      `(at ${l.reference_depth_mm} mm), ξ ${l.xi_N_per_mm4.map((v) => v.toExponential(2)).join('–')} N/mm⁴; ` +
      `the control loop refuses anything beyond.`;
  };
  const renderInit = () => {
    const h = store.hello, i = store.init;
    if (!h) return;
    // FYD curve with the table 4.1 points and the selected crown position.
    const xs = [...new Set([...h.fyd.crown_mm, ...h.fyd.specimens.map((s) => s.crown_mm), ...(i && i.crown_mm != null ? [i.crown_mm] : [])])].sort((a, b) => a - b);
    const curve = xs.map((x) => interp(h.fyd.crown_mm, h.fyd.stiffness_N_per_mm, x));
    const spec = xs.map((x) => { const s = h.fyd.specimens.find((s) => s.crown_mm === x); return s ? s.stiffness_N_per_mm : null; });
    const sel = xs.map((x) => (i && i.crown_mm === x ? i.stiffness_N_per_mm : null));
    pFyd.setData([xs, curve, spec, sel]);
    const lamX = h.fyd2.stretch_deg;
    if (i) {
      pFyd2.setData([i.depth_mm, i.stretch_deg]);
      const lx = [...new Set([...lamX, ...i.stretch_deg])].sort((a, b) => a - b);
      pLam.setData([lx, lx.map((x) => interp(lamX, h.fyd2.lambda_N_per_mm2, x)),
        lx.map((x) => { const k = i.stretch_deg.indexOf(x); return k >= 0 ? i.lambda_N_per_mm2[k] : null; })]);
      $('[data-testid=selected]').textContent = i.specimen ? `${i.specimen} (${fmt(i.stiffness_N_per_mm)} N/mm)`
        : i.mode === 'stiffness' ? `stiffness ${fmt(i.stiffness_N_per_mm)} N/mm` : `F(A): ξ = ${fmt(i.xi_N_per_mm4)} N/mm⁴`;
      $('[data-testid=crown]').textContent = i.crown_mm != null ? `${i.crown_mm.toFixed(2)} mm`
        : i.mode === 'stiffness' ? `– (${i.fyd_note || 'beyond the FYD crown'})` : '– (F(A) mode: FYD-2 only)';
      $('#faslope').textContent = i.fa_slope_N_per_mm2 != null ? `${i.fa_slope_N_per_mm2.toFixed(5)} N/mm²` : '–';
      // The boxes show what the device runs (not a fixed SS3), unless the user is typing.
      const box = (id, v) => { const el = $(id); if (v != null && document.activeElement !== el) el.value = fmt(v); };
      if (i.mode === 'stiffness') box('#k', i.stiffness_N_per_mm);
      else box('#xi', i.xi_N_per_mm4);
      $('#motors').textContent = [2, 5, 8].map((k) => `${i.stretch_deg[k].toFixed(1)}°`).join(' / ');
      for (const b of root.querySelectorAll('#specimens button')) b.classList.toggle('selected', b.dataset.name === i.specimen);
    } else {
      pLam.setData([lamX, h.fyd2.lambda_N_per_mm2, lamX.map(() => null)]);
    }
  };
  const offs = [on('hello', () => { renderHello(); renderInit(); }), on('init', renderInit)];
  renderHello();
  renderInit();
  return { destroy() { offs.forEach((f) => f()); pFyd.destroy(); pFyd2.destroy(); pLam.destroy(); } };
}

const fmt = (x) => String(+x.toPrecision(6));

function interp(x, y, q) {
  if (q <= x[0]) return y[0] + (y[1] - y[0]) * (q - x[0]) / (x[1] - x[0]);
  for (let k = 1; k < x.length; k++) if (q <= x[k]) return y[k - 1] + (y[k] - y[k - 1]) * (q - x[k - 1]) / (x[k] - x[k - 1]);
  const n = x.length - 1;
  return y[n] + (y[n] - y[n - 1]) * (q - x[n]) / (x[n] - x[n - 1]);
}
