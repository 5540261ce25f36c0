// Table II of a model: per-label precision and recall, and the average.
import { el, table, num } from './ui.js';
import { labelName, fmt } from './labels.js';

function deltaCell(value, base) {
  if (base === undefined || base === null || value === null || value === undefined) return num('');
  const d = value - base;
  const cls = d > 0.0005 ? 'delta up' : d < -0.0005 ? 'delta down' : 'delta';
  return num((d >= 0 ? '+' : '') + fmt(d, 3), { class: `num ${cls}` });
}

/** Renders a table2 object ({threshold, segments, labels[], average}) as Table II. */
export function renderTable2(t2) {
  if (!t2) return el('p', { class: 'muted' }, 'No metrics for this model.');
  const head = ['label', ...['precision', 'recall', 'w. prec.', 'w. recall'].map((text) =>
    ({ text, attrs: { class: 'num' } }))];
  const row = (name, m, attrs = {}) => el('tr', attrs,
    el('td', {}, name), num(fmt(m.precision)), num(fmt(m.recall)),
    num(fmt(m.weighted_precision)), num(fmt(m.weighted_recall)));
  const rows = t2.labels.map((l) => row(labelName(l.label), l, {
    title: `tp ${l.tp}, fp ${l.fp}, fn ${l.fn}, tn ${l.tn}`, class: 'label-row',
    dataset: { label: l.label },
  }));
  rows.push(row('average', t2.average, { class: 'avg' }));
  return el('div', { class: 'table2' },
    table(head, rows),
    el('p', { class: 'muted' }, `Table II: ${t2.segments} segments, threshold ${t2.threshold}. ` +
      'Hover a row for its confusion counts.'));
}

/** Two models' Table II in one table: A and B precision and recall side by side, and B − A. */
export function renderComparison(a, b) {
  if (!a.metrics || !b.metrics) {
    return el('p', { class: 'muted' }, 'Both models need metrics to be compared.');
  }
  const group = (text) => el('th', { colspan: 2, class: 'num' }, text);
  const sub = ['P', 'R', 'P', 'R', 'ΔP', 'ΔR'].map((t) => el('th', { class: 'num' }, t));
  const row = (name, ma, mb, attrs = {}) => el('tr', attrs, el('td', {}, name),
    num(fmt(ma.precision)), num(fmt(ma.recall)), num(fmt(mb.precision)), num(fmt(mb.recall)),
    deltaCell(mb.precision, ma.precision), deltaCell(mb.recall, ma.recall));
  const rows = a.metrics.labels.map((la) => {
    const lb = b.metrics.labels.find((l) => l.label === la.label);
    return lb ? row(labelName(la.label), la, lb, { class: 'label-row' }) : null;
  });
  rows.push(row('average', a.metrics.average, b.metrics.average, { class: 'avg' }));
  return el('div', { class: 'table2 compare-table' },
    el('table', {},
      el('thead', {}, el('tr', {}, el('th', {}, ''), group(`A #${a.id}`), group(`B #${b.id}`),
        group('B − A')), el('tr', {}, el('th', {}, 'label'), sub)),
      el('tbody', {}, rows)),
    el('p', { class: 'muted' }, `A: #${a.id} ${a.name || ''} (${a.metrics.segments} segments) · ` +
      `B: #${b.id} ${b.name || ''} (${b.metrics.segments} segments). P precision, R recall.`));
}
