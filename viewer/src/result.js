// The first screen of a run's report: the scenario's metrics with their limits and pass/fail,
// and the run's key figures (stop reason, real-time factor, ...). The full list of values
// (final values of every column and the rest of summary.json) is a collapsed section at the end.
import { el, fmt } from './util.js';
import { table } from './analyses.js';

function limitText(m) {
  const parts = [];
  if (m.limit_min !== undefined) parts.push('≥ ' + fmt(m.limit_min));
  if (m.limit_max !== undefined) parts.push('≤ ' + fmt(m.limit_max));
  return parts.join(', ') || '—';
}

export function passCell(pass) {
  if (pass === undefined || pass === null) return el('td', { text: '—' });
  return el('td', { class: pass ? 'pass' : 'fail', text: pass ? 'pass' : 'FAIL' });
}

// Top-level scalars a reader looks for first, in this order, with labels.
const KEY = [
  ['status', 'status'], ['stop_reason', 'stop reason'], ['metrics_pass', 'every metric within its limit'], ['simulated_time_s', 'simulated time (s)'],
  ['wall_time_s', 'wall time (s)'], ['real_time_factor', 'real-time factor'], ['integrator', 'integrator'],
  ['steps', 'steps'], ['rejected_steps', 'rejected steps'], ['interrupted', 'interrupted'],
];

export function buildResult(app, s, toc) {
  const sec = el('section', { class: 'group', id: 'summary' });
  sec.append(el('h2', { text: 'Result' }));
  // A metric is {value, unit, limit_min, limit_max, pass, ...} (fdyn run) or a bare number.
  const metrics = s.metrics && typeof s.metrics === 'object'
    ? Object.entries(s.metrics).map(([k, m]) => [k, m && typeof m === 'object' ? m : { value: m }]) : [];
  if (metrics.length) {
    const t = el('table', { class: 'data', id: 'metrics' });
    t.append(el('caption', { text: 'Metrics' }));
    const head = el('tr');
    for (const c of ['metric', 'value', 'unit', 'limit', 'result', 'of', 'stat']) head.append(el('th', { text: c }));
    t.append(el('thead', {}, head));
    const body = el('tbody');
    // limited metrics first (failed ones on top), then the others, each in file order
    const rank = ([, m]) => (m && m.pass === false ? 0 : m && m.pass === true ? 1 : 2);
    for (const [name, m] of metrics.slice().sort((a, b) => rank(a) - rank(b))) {
      const tr = el('tr');
      tr.append(el('td', { text: name }), el('td', { text: fmt(m && m.value, 5) }), el('td', { text: (m && m.unit) || '' }),
        el('td', { text: limitText(m || {}) }), passCell(m && m.pass), el('td', { text: (m && m.of) || '' }),
        el('td', { text: (m && m.stat) || '' }));
      body.append(tr);
    }
    t.append(body);
    sec.append(t);
  }
  const rows = [];
  for (const [k, label] of KEY) if (s[k] !== undefined && s[k] !== null) rows.push([label, typeof s[k] === 'number' ? fmt(s[k], 5) : fmt(s[k])]);
  if (s.scenario && s.scenario.file) rows.push(['scenario file', s.scenario.file]);
  if (s.vehicle && typeof s.vehicle === 'object' && s.vehicle.name) rows.push(['vehicle', `${s.vehicle.name} (${s.vehicle.type || ''})`]);
  else if (typeof s.vehicle === 'string') rows.push(['vehicle', s.vehicle]);
  if (typeof s.study === 'string') rows.push(['study', s.study]);
  if (rows.length) sec.append(table('Key figures', ['', 'value'], rows));
  if (!metrics.length && !rows.length) sec.append(el('p', { class: 'note', text: 'Every value of the summary is listed under "All values" at the end.' }));
  app.append(sec);
  toc.push({ id: sec.id, title: 'Result' });
}

export function buildFinalValues(app, rows, toc) {
  const sec = el('section', { class: 'group', id: 'all-values' });
  const det = el('details');
  det.append(el('summary', { text: `All values (${rows.length}): final values of every column and the rest of summary.json` }));
  det.append(table(null, ['value', ''], rows));
  sec.append(det);
  app.append(sec);
  toc.push({ id: sec.id, title: 'All values' });
}
