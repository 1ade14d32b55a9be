// Impedance (ch. 3): the session's VSA (the simulated one, or a qbmove on its serial port)
// with its link stiffness, damping and inertia estimated live by the impedance observer,
// against the simulator's truth when there is one.
import { on, store } from '../store.js';
import { timePlot } from '../plots.js';

export default function impedance(root) {
  root.innerHTML = `
  <p class="hint" id="imp-info"></p>
  <div class="cards">
    <div class="card"><h3>Link stiffness</h3><div id="p-k"></div></div>
    <div class="card"><h3>Damping</h3><div id="p-d"></div></div>
    <div class="card"><h3>Inertia</h3><div id="p-i"></div></div>
    <div class="card"><h3>Latest</h3><table id="imp-table"></table></div>
  </div>`;
  const $ = (s) => root.querySelector(s);
  const describe = () => {
    const vsa = ((store.hello && store.hello.devices) || []).find((d) => d.kind === 'vsa');
    $('#imp-info').textContent = !vsa ? 'No VSA in this session (vsa: none).'
      : vsa.simulated ? `${vsa.name}: the model's simulated experiment replayed at ${vsa.loop_rate_target_Hz} Hz through the ${vsa.controller}; it restarts with a fresh observer at the end of the run.`
        : `${vsa.name} on ${vsa.link}: read at ${vsa.loop_rate_target_Hz} Hz through the ${vsa.controller}. A real device has no truth: only the estimates are drawn.`;
  };
  describe();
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
      const num = (x) => (x == null ? '–' : x.toPrecision(4));
      const row = (name, e, t, unit) => `<tr><td>${name}</td><td class="num">${num(e)}</td>
        <td class="num">${num(t)}</td><td>${unit}</td></tr>`;
      $('#imp-table').innerHTML = '<tr><th></th><th>estimated</th><th>true</th><th></th></tr>' +
        row('stiffness', h.kEst[n], h.kTrue[n], 'N m/rad') + row('damping', h.dEst[n], h.dTrue[n], 'N m s/rad') +
        row('inertia', h.iEst[n], h.iTrue[n], 'kg m²');
    }
  };
  const off = on('impedance', () => { dirty = true; });
  const offHello = on('hello', describe);
  raf = requestAnimationFrame(draw);
  return { destroy() { cancelAnimationFrame(raf); off(); offHello(); [pk, pd, pi].forEach((p) => p.destroy()); } };
}
