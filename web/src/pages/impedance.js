// Impedance (ch. 3): the simulated VSA's link stiffness, damping and inertia estimated live
// by the impedance observer, against the simulator's truth.
import { on, store } from '../store.js';
import { timePlot } from '../plots.js';

export default function impedance(root) {
  root.innerHTML = `
  <p class="hint" id="imp-info">The simulated VSA's experiment (models/vsa/awas.yaml) replayed at 1 kHz through the decoupled impedance observer with the improved settings (ch. 3); it restarts with a fresh observer at the end of the run.</p>
  <div class="cards">
    <div class="card"><h3>Link stiffness</h3><div id="p-k"></div></div>
    <div class="card"><h3>Damping</h3><div id="p-d"></div></div>
    <div class="card"><h3>Inertia</h3><div id="p-i"></div></div>
    <div class="card"><h3>Latest</h3><table id="imp-table"></table></div>
  </div>`;
  const $ = (s) => root.querySelector(s);
  const pk = timePlot($('#p-k'), '', 'σ [N m/rad]', ['estimated', 'true']);
  const pd = timePlot($('#p-d'), '', 'D [N m s/rad]', ['estimated', 'true']);
  const pi = timePlot($('#p-i'), '', 'I [kg m²]', ['estimated', 'true']);
  let dirty = false, raf = 0;
  const draw = () => {
    raf = requestAnimationFrame(draw);
    if (!dirty) return;
    dirty = false;
    const h = store.imp;
    pk.setData([h.t, h.kEst, h.kTrue]);
    pd.setData([h.t, h.dEst, h.dTrue]);
    pi.setData([h.t, h.iEst, h.iTrue]);
    const n = h.t.length - 1;
    if (n >= 0) {
      const row = (name, e, t, unit) => `<tr><td>${name}</td><td class="num">${e == null ? '–' : e.toPrecision(4)}</td>
        <td class="num">${t.toPrecision(4)}</td><td>${unit}</td></tr>`;
      $('#imp-table').innerHTML = '<tr><th></th><th>estimated</th><th>true</th><th></th></tr>' +
        row('stiffness', h.kEst[n], h.kTrue[n], 'N m/rad') + row('damping', h.dEst[n], h.dTrue[n], 'N m s/rad') +
        row('inertia', h.iEst[n], h.iTrue[n], 'kg m²');
    }
  };
  const off = on('impedance', () => { dirty = true; });
  raf = requestAnimationFrame(draw);
  return { destroy() { cancelAnimationFrame(raf); off(); [pk, pd, pi].forEach((p) => p.destroy()); } };
}
