// The first screen of a Monte Carlo study (summary.json with "study": "montecarlo"): the pass
// rates of the limited metrics with their Wilson 95 % intervals, a histogram per metric, then the
// dispersed fields and the failed runs. Links to runs.csv and the figures folder.
import { COLORS, el, fmt } from './util.js';
import { table, xyPlot } from './analyses.js';

const pct = (x) => (x === undefined || x === null ? '—' : (100 * x).toFixed(1) + ' %');

function limitText(m) {
  const parts = [];
  if (m.limit_min !== undefined) parts.push('≥ ' + fmt(m.limit_min));
  if (m.limit_max !== undefined) parts.push('≤ ' + fmt(m.limit_max));
  return parts.join(', ') || '—';
}

function histogram(grid, name, m) {
  const h = m.histogram;
  if (!h || !h.edges || h.edges.length < 2) return;
  const e = h.edges, c = h.counts;
  // step outline of the bars: (e0,0) (e0,c0) (e1,c0) (e1,c1) ... (en,0)
  const x = [e[0]], y = [0];
  for (let i = 0; i < c.length; i++) { x.push(e[i], e[i + 1]); y.push(c[i], c[i]); }
  x.push(e[e.length - 1]); y.push(0);
  const ymax = Math.max(1, ...c) * 1.12;
  let x0 = e[0], x1 = e[e.length - 1];
  for (const k of ['limit_min', 'limit_max']) if (m[k] !== undefined) { x0 = Math.min(x0, m[k]); x1 = Math.max(x1, m[k]); }
  if (!(x1 > x0)) { x0 -= 0.5 * Math.abs(x0 || 1); x1 += 0.5 * Math.abs(x1 || 1); }
  const pad = 0.04 * (x1 - x0);
  const layers = [{ x, y, color: COLORS[0], width: 1.5, label: `${m.n} runs` }];
  for (const k of ['limit_min', 'limit_max'])
    if (m[k] !== undefined) layers.push({ x: [m[k], m[k]], y: [0, ymax], color: COLORS[1], dash: [6, 4], label: k.replace('_', ' ') + ' ' + fmt(m[k]) });
  const title = `${name}` + (m.limit ? ` — within limit ${pct(m.limit.rate)} (95 %: ${pct(m.limit.ci95[0])}–${pct(m.limit.ci95[1])})` : '');
  xyPlot(grid, {
    title, xLabel: m.unit ? `${name} (${m.unit})` : name, yLabel: 'runs', layers, xRange: [x0 - pad, x1 + pad], yRange: [0, ymax],
    background: (ctx, { X, Y }) => {
      ctx.fillStyle = '#c9d8ef';
      for (let i = 0; i < c.length; i++) ctx.fillRect(X(e[i]), Y(c[i]), Math.max(1, X(e[i + 1]) - X(e[i])), Y(0) - Y(c[i]));
    },
  });
}

export function buildMonteCarlo(app, s, toc) {
  const sec = el('section', { class: 'group', id: 'montecarlo' });
  sec.append(el('h2', { text: 'Monte Carlo: pass rates' }));
  const all = s.all_limits || {};
  sec.append(el('p', { class: 'headline', text:
    `Every limit met in ${all.pass ?? '—'} of ${all.of ?? '—'} runs: ${pct(all.rate)} (95 % interval ${all.ci95 ? pct(all.ci95[0]) + '–' + pct(all.ci95[1]) : '—'}); ` +
    `${s.failed ?? 0} run(s) failed to complete. Seed ${s.seed}, scenario ${s.scenario || ''}.` }));
  const metrics = Object.entries(s.metrics || {});
  const limited = metrics.filter(([, m]) => m.limit), free = metrics.filter(([, m]) => !m.limit);
  const row = ([name, m]) => [name, limitText(m), m.limit ? `${m.limit.pass} / ${m.limit.of}` : '—', m.limit ? pct(m.limit.rate) : '—',
    m.limit ? `${pct(m.limit.ci95[0])} – ${pct(m.limit.ci95[1])}` : '—', m.mean, m.std, m.p1, m.p5, m.p50, m.p95, m.p99, m.unit || ''];
  const cols = ['metric', 'limit', 'within', 'pass rate', '95 % interval (Wilson)', 'mean', 'std', 'p1', 'p5', 'p50', 'p95', 'p99', 'unit'];
  // The figures `fdyn plot` draws for each metric (tools/plot/fdyn_plot.py names them so).
  const safe = (n) => n.replace(/[^A-Za-z0-9_.-]+/g, '_');
  const withFigures = (title, list) => {
    const t = table(title, [...cols, 'figures'], list.map(row));
    const trs = t.querySelectorAll('tbody tr');
    list.forEach(([name], i) => {
      const td = el('td');
      td.append(el('a', { href: `figures/mc_hist_${safe(name)}.png`, text: 'histogram' }), ' · ',
        el('a', { href: `figures/mc_scatter_${safe(name)}.png`, text: 'vs drawn values' }));
      if (trs[i]) trs[i].append(td);
    });
    return t;
  };
  if (limited.length) sec.append(withFigures('Metrics with limits', limited));
  if (free.length) sec.append(withFigures('Other metrics', free));
  sec.append(el('p', { class: 'note' }, 'Files: ', el('a', { href: 'runs.csv', text: 'runs.csv' }), ' (one row per run) · ',
    el('a', { href: 'summary.json', text: 'summary.json' }), ' · ', el('a', { href: 'figures/', text: 'figures/' }),
    ' (histograms, metric vs drawn value; fdyn plot)'));
  app.append(sec);
  toc.push({ id: sec.id, title: 'Pass rates' });

  const hs = el('section', { class: 'group', id: 'mc-histograms' });
  hs.append(el('h2', { text: 'Histograms' }));
  const grid = el('div', { class: 'plot-grid' });
  hs.append(grid);
  app.append(hs);
  for (const [name, m] of [...limited, ...free]) histogram(grid, name, m);
  toc.push({ id: hs.id, title: 'Histograms' });

  const ds = el('section', { class: 'group', id: 'mc-dispersions' });
  ds.append(el('h2', { text: 'Dispersed fields' }));
  ds.append(table(null, ['field', 'file', 'distribution', 'nominal', 'parameters', 'drawn mean', 'drawn std', 'min', 'max', 'unit'],
    (s.dispersions || []).map((d) => [d.name, d.file, d.distribution, d.nominal,
      ['mean', 'sigma', 'min', 'max'].filter((k) => d[k] !== undefined).map((k) => `${k} ${fmt(d[k])}`).join(', ') ||
        (d.values ? `${d.values.length} values` : ''),
      d.drawn && d.drawn.mean, d.drawn && d.drawn.std, d.drawn && d.drawn.min, d.drawn && d.drawn.max, d.unit || ''])));
  if ((s.failures || []).length)
    ds.append(table(`Failed runs (${s.failures.length})`, ['run', 'reason'], s.failures.slice(0, 200).map((f) => [String(f.run), f.reason])));
  app.append(ds);
  toc.push({ id: ds.id, title: 'Dispersions' });
}
