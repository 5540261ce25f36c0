// The Objects & tree tab: the Algorithm 1 tree (flat nodes with parent and children) as a
// collapsible view with each node's entropy, the mean entropy per depth as an SVG plot
// (the paper's Fig. 8b), and the merged objects.
import { mapPath } from './api.js';
import { state, on, emit } from './state.js';
import { el, fill, showError, table, num } from './ui.js';
import { LABELS, labelName, fmt, H_MAX_NATS } from './labels.js';
import { probabilityBars } from './bars.js';

const OPEN_DEPTH = 2;

/** Sets up the tab; the tree is fetched again on every map load. */
export function initTreeTab(api) {
  const treeBox = document.getElementById('tree-view');
  document.getElementById('tree-expand').addEventListener('click', () => {
    for (const d of treeBox.querySelectorAll('details')) d.open = true;
  });
  document.getElementById('tree-collapse').addEventListener('click', () => {
    for (const d of treeBox.querySelectorAll('details')) d.open = false;
  });
  on('map-loaded', async (name) => {
    renderObjects();
    fill(treeBox);
    fill(document.getElementById('entropy-plot'));
    document.getElementById('tree-info').textContent = '';
    if (!name) return;
    try {
      const tree = await api.get(`${mapPath(name)}/tree`);
      if (state.map !== name) return;
      renderTree(treeBox, tree);
      fill(document.getElementById('entropy-plot'), entropyPlot(tree.mean_entropy_per_depth));
    } catch (err) {
      showError(err, 'tree');
    }
  });
}

function highlightNode(node, e) {
  e.preventDefault();
  e.stopPropagation();
  emit('highlight', { ids: node.members, source: 'tree' });
}

function nodeLine(node) {
  const f = Math.min(1, node.entropy / H_MAX_NATS);
  return [
    el('span', {}, `#${node.id} `),
    el('span', { class: 'muted' }, `depth ${node.depth} · `),
    `H ${fmt(node.entropy, 3)}`,
    el('span', { class: 'hbar', title: 'entropy / max' }, el('i', { style: { width: `${f * 100}%` } })),
    el('span', { class: 'muted' }, `${node.members.length} segment(s) `),
    el('button', { type: 'button', class: 'link', onclick: (e) => highlightNode(node, e) }, 'show'),
  ];
}

function renderTree(box, tree) {
  const byId = new Map(tree.nodes.map((n) => [n.id, n]));
  const build = (node) => {
    if (node.leaf || !node.children.length) {
      return el('div', { class: 'leafnode tree-node', dataset: { id: node.id } }, '• ', nodeLine(node));
    }
    return el('details', { class: 'tree-node', dataset: { id: node.id }, open: node.depth < OPEN_DEPTH },
      el('summary', {}, nodeLine(node)),
      node.children.map((c) => byId.get(c)).filter(Boolean).map(build));
  };
  const root = tree.nodes.find((n) => n.parent === -1) || tree.nodes[0];
  fill(box, root ? build(root) : el('p', { class: 'muted' }, 'Empty tree.'));
  document.getElementById('tree-info').textContent =
    `${tree.nodes.length} node(s), depth ${tree.depth}, ${tree.entropy_form} entropy.`;
}

/** An SVG line plot of the mean node entropy at each depth. */
export function entropyPlot(values) {
  const ns = 'http://www.w3.org/2000/svg';
  const W = 400;
  const H = 180;
  const pad = { l: 40, r: 12, t: 12, b: 30 };
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
  svg.setAttribute('id', 'entropy-svg');
  const add = (tag, attrs, text) => {
    const n = document.createElementNS(ns, tag);
    for (const [k, v] of Object.entries(attrs)) n.setAttribute(k, v);
    if (text !== undefined) n.textContent = text;
    svg.append(n);
    return n;
  };
  if (!values || !values.length) {
    add('text', { x: W / 2, y: H / 2, 'text-anchor': 'middle' }, 'no tree');
    return svg;
  }
  const yMax = Math.max(...values, 0.1) * 1.1;
  const n = values.length;
  const x = (i) => pad.l + (n === 1 ? (W - pad.l - pad.r) / 2 : (i * (W - pad.l - pad.r)) / (n - 1));
  const y = (v) => H - pad.b - (v / yMax) * (H - pad.t - pad.b);
  add('line', { x1: pad.l, y1: H - pad.b, x2: W - pad.r, y2: H - pad.b, stroke: '#5a6a85' });
  add('line', { x1: pad.l, y1: pad.t, x2: pad.l, y2: H - pad.b, stroke: '#5a6a85' });
  for (let k = 0; k <= 4; k += 1) {
    const v = (yMax * k) / 4;
    add('text', { x: pad.l - 4, y: y(v) + 4, 'text-anchor': 'end' }, v.toFixed(2));
  }
  values.forEach((_, i) => add('text', { x: x(i), y: H - pad.b + 14, 'text-anchor': 'middle' }, i));
  add('text', { x: (W + pad.l) / 2, y: H - 2, 'text-anchor': 'middle' }, 'depth');
  add('polyline', {
    points: values.map((v, i) => `${x(i)},${y(v)}`).join(' '), fill: 'none', stroke: '#ffb347',
    'stroke-width': 2,
  });
  values.forEach((v, i) => {
    const dot = add('circle', { cx: x(i), cy: y(v), r: 3.5, fill: '#ffb347' });
    const tip = document.createElementNS(ns, 'title');
    tip.textContent = `depth ${i}: mean entropy ${v.toFixed(3)} nats`;
    dot.append(tip);
  });
  return svg;
}

function renderObjects() {
  const box = document.getElementById('object-list');
  const objects = [...state.objects.values()].sort((a, b) => b.num_points - a.num_points);
  if (!objects.length) {
    fill(box, el('p', { class: 'muted' }, 'No objects.'));
    return;
  }
  const detail = el('div', { id: 'object-detail' });
  const best = (o) => LABELS.reduce((a, b) => (o.probabilities[a] >= o.probabilities[b] ? a : b));
  const rows = objects.map((o) => el('tr', {
    class: 'clickable object-row', dataset: { id: o.id },
    onclick: (e) => {
      for (const r of box.querySelectorAll('tr.selected')) r.classList.remove('selected');
      e.currentTarget.classList.add('selected');
      emit('highlight', { ids: o.members, focus: o.centroid, source: 'object' });
      fill(detail, el('h3', {}, `Object #${o.id}: ${o.members.length} segments, scans ${o.scans.join(', ')}`),
        probabilityBars(o.probabilities));
    },
  }, num(o.id), num(o.members.length), num(o.num_points.toLocaleString()), num(fmt(o.entropy, 2)),
  el('td', {}, `${labelName(best(o))} ${fmt(o.probabilities[best(o)], 2)}`)));
  fill(box, detail, table([{ text: 'id', attrs: { class: 'num' } },
    { text: 'segments', attrs: { class: 'num' } }, { text: 'points', attrs: { class: 'num' } },
    { text: 'H', attrs: { class: 'num' } }, 'most likely'], rows));
}
