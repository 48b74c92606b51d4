// fdyn report viewer: reads the report JSON embedded in the page (script#fdyn-data) and builds
// the summary table, the grouped time-history plots, the 3D view and the analysis sections.
// Everything is inside the one HTML file; nothing is fetched.
import { el, fmt, rendered } from './util.js';
import { buildTimeHistories, setTimeCursor, setPickHandler } from './plots.js';
import { build3D } from './view3d.js';
import { buildAnalyses, table } from './analyses.js';
import { buildResult, buildFinalValues } from './result.js';
import { buildMonteCarlo } from './montecarlo.js';
import { selfTest } from './selftest.js';

// A run: columns [{name, unit}] and column-major data (one array per column, column 0 is t).
function makeRun(r, i) {
  const idx = new Map(r.columns.map((c, k) => [c.name, k]));
  const data = r.data.map((col) => col.map((v) => (v === null ? null : v)));
  return {
    name: r.name || `run ${i + 1}`,
    columns: r.columns,
    t: data[0] || [],
    has: (n) => idx.has(n),
    col: (n) => data[idx.get(n)],
    unit: (n) => (idx.has(n) ? r.columns[idx.get(n)].unit : ''),
  };
}

function flatten(obj, prefix = '', out = []) {
  if (obj && typeof obj === 'object' && !Array.isArray(obj)) {
    for (const [k, v] of Object.entries(obj)) flatten(v, prefix ? `${prefix}.${k}` : k, out);
  } else if (Array.isArray(obj) && obj.length > 8) {
    out.push([prefix, `[${obj.length} values] ` + obj.slice(0, 4).map((x) => fmt(x)).join(', ') + ', …']);
  } else if (Array.isArray(obj)) {
    out.push([prefix, obj.map((x) => (typeof x === 'object' ? JSON.stringify(x) : fmt(x))).join(', ')]);
  } else out.push([prefix, typeof obj === 'number' ? fmt(obj, 6) : String(obj)]);
  return out;
}

function main() {
  const raw = document.getElementById('fdyn-data').textContent;
  const data = JSON.parse(raw);
  const runs = (data.runs || []).map(makeRun);
  document.title = data.title ? `${data.title} — fdyn report` : 'fdyn report';
  document.getElementById('title').textContent = data.title || 'fdyn report';
  document.getElementById('subtitle').textContent = [data.subtitle, runs.length > 1 ? `${runs.length} runs` : null,
    runs.length ? `${runs.map((r) => r.t.length).reduce((a, b) => a + b, 0)} samples` : null].filter(Boolean).join(' · ');
  document.getElementById('footer').textContent = `${data.generator || 'fdyn'}${data.created ? ' · ' + data.created : ''} · self-contained report (uPlot, three.js embedded)`;

  const app = document.getElementById('app');
  const toc = [];
  // First screen: a Monte Carlo study's pass rates and histograms, or a run's metrics with their
  // limits and its key figures; the full list of values comes collapsed at the end.
  const summary = data.summary || {};
  if (summary.study === 'montecarlo') buildMonteCarlo(app, summary, toc);
  else if (Object.keys(summary).length) buildResult(app, summary, toc);
  let view = null;
  const viewBox = el('div');
  app.append(viewBox);
  const plotsBox = el('div');
  app.append(plotsBox);
  const analysesBox = el('div');
  app.append(analysesBox);

  let pending = null;
  const onTime = (t) => {  // redraw the time cursor on the plots at most once per frame
    if (pending === null) requestAnimationFrame(() => { setTimeCursor(pending); pending = null; });
    pending = t;
  };
  if (runs.length) view = build3D(viewBox, runs, data, toc, onTime);
  if (runs.length) buildTimeHistories(plotsBox, runs, toc);
  setPickHandler((t) => view && view.setTime(t));
  buildAnalyses(analysesBox, data.analyses, runs, toc);
  if (Object.keys(summary).length) buildFinalValues(app, flatten(summary), toc);

  const nav = document.getElementById('toc');
  for (const t of toc) nav.append(el('a', { href: '#' + t.id, text: t.title }));

  if (/selftest/.test(location.hash)) {
    // after uPlot's first (microtask-deferred) draw; the 3D view is rendered synchronously here
    setTimeout(() => { if (view) { view.setTime(Infinity); view.renderNow(); } selfTest(rendered, data); }, 0);
  }
}

try {
  main();
} catch (e) {
  console.error('fdyn report: ' + (e && e.stack ? e.stack : e));
  const app = document.getElementById('app');
  app.append(el('pre', { class: 'error', text: 'The report could not be built: ' + e }));
  if (/selftest/.test(location.hash)) selfTest(rendered, null);
}
