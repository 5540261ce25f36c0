// The Segment tab: the picked segment's probabilities, entropy, features, object and scans,
// the ground-truth editor, and the list of the map's segments.
import { mapPath } from './api.js';
import { state, on, emit, can } from './state.js';
import { el, fill, showError, showInfo, table, num } from './ui.js';
import { LABELS, labelName, fmt, fmtTime } from './labels.js';
import { probabilityBars, entropyBar } from './bars.js';
import { updateSegment, objectMembers } from './mapdata.js';

const LIST_ROWS = 300;

/** Sets up the Segment tab. */
export function initSegmentTab(api) {
  const panel = document.getElementById('segment-panel');
  const editor = document.getElementById('label-editor');
  const checks = document.getElementById('label-checks');
  const applyObject = document.getElementById('apply-object');
  let current = null;

  for (const key of LABELS) {
    checks.append(el('label', { class: 'check' },
      el('input', { type: 'checkbox', id: `label-${key}`, dataset: { label: key } }),
      labelName(key)));
  }

  async function select(id) {
    try {
      const segment = await api.get(`${mapPath(state.map)}/segments/${id}`);
      current = segment;
      state.selectedSegment = id;
      updateSegment(segment);
      renderPanel(panel, segment);
      fillEditor(segment);
      const members = applyObject.checked && segment.object !== null ? objectMembers(segment.object) : [id];
      emit('highlight', { ids: members.length ? members : [id], source: 'segment' });
      emit('show-tab', 'segment');
      markSelectedRow(id);
    } catch (err) {
      showError(err, `segment ${id}`);
    }
  }

  function fillEditor(segment) {
    editor.hidden = false;
    const truth = segment.labels;
    for (const key of LABELS) document.getElementById(`label-${key}`).checked = !!(truth && truth[key]);
    document.getElementById('label-status').textContent = truth
      ? `Labelled by ${truth.by} at ${fmtTime(truth.at)}.`
      : 'Not labelled yet: the boxes start unticked.';
    const members = segment.object !== null ? objectMembers(segment.object).length : 0;
    applyObject.disabled = segment.object === null;
    document.getElementById('apply-object-text').textContent = segment.object === null
      ? 'Label the whole object (this segment has none)'
      : `Label the whole object #${segment.object} (${members} segments)`;
  }

  document.getElementById('copy-predictions').addEventListener('click', () => {
    if (!current) return;
    for (const key of LABELS) {
      document.getElementById(`label-${key}`).checked = current.probabilities[key] >= 0.5;
    }
  });

  applyObject.addEventListener('change', () => {
    if (!current) return;
    const ids = applyObject.checked && current.object !== null ? objectMembers(current.object) : [current.id];
    emit('highlight', { ids, source: 'segment' });
  });

  editor.addEventListener('submit', async (e) => {
    e.preventDefault();
    if (!current || !can('write')) return;
    const labels = {};
    for (const key of LABELS) labels[key] = document.getElementById(`label-${key}`).checked;
    const body = { labels, apply_to: applyObject.checked ? 'object' : 'segment' };
    const button = document.getElementById('save-labels');
    button.disabled = true;
    try {
      const result = await api.put(`${mapPath(state.map)}/segments/${current.id}/labels`, body);
      for (const id of result.updated) {
        const s = state.segments.get(id);
        if (s) updateSegment({ ...s, labels: result.labels });
      }
      showInfo(`Saved the labels of ${result.updated.length} segment(s).`);
      await select(current.id);
      editor.dataset.saved = String(Date.now()); // after the fresh GET is shown
    } catch (err) {
      showError(err, 'saving labels');
    } finally {
      button.disabled = false;
    }
  });

  on('select-segment', (id) => select(id));
  on('map-loaded', () => {
    current = null;
    editor.hidden = true;
    delete panel.dataset.segment;
    fill(panel, el('p', { class: 'hint' },
      'Click a point in the 3D view or a row below to pick a segment.'));
    renderList();
  });
  document.getElementById('segment-filter').addEventListener('input', () => renderList());
  document.getElementById('segment-sort').addEventListener('change', () => renderList());
}

function renderPanel(panel, s) {
  const scan = state.scans.find((x) => x.id === s.scan);
  const object = s.object !== null ? state.objects.get(s.object) : null;
  const size = s.bbox.max.map((v, i) => v - s.bbox.min[i]);
  const objectCell = object
    ? el('span', {}, el('button', { type: 'button', class: 'link', onclick: () => emit('highlight', {
      ids: object.members, focus: object.centroid, source: 'object' }) }, `#${object.id}`),
    ` · ${object.members.length} segments · seen in scan(s) ${object.scans.join(', ')}`)
    : 'none';
  const features = s.features || {};
  const featureRows = Object.keys(features).sort().map((k) => [k, num(fmt(features[k], 4))]);
  fill(panel,
    el('h2', { id: 'segment-title', dataset: { id: s.id } }, `Segment #${s.id}`),
    probabilityBars(s.probabilities, s.labels),
    entropyBar(s.entropy),
    el('dl', { class: 'kv' },
      el('dt', {}, 'object'), el('dd', {}, objectCell),
      el('dt', {}, 'scan'), el('dd', {}, scan
        ? `#${scan.id}${scan.name ? ' ' + scan.name : ''} · ${fmtTime(scan.captured_at || scan.received_at)}`
        : `#${s.scan}`),
      el('dt', {}, 'points'), el('dd', {}, s.num_points.toLocaleString()),
      el('dt', {}, 'centroid'), el('dd', {}, s.centroid.map((v) => fmt(v, 2)).join(', ') + ' m'),
      el('dt', {}, 'size'), el('dd', {}, size.map((v) => fmt(v, 2)).join(' × ') + ' m')),
    el('details', { class: 'features' },
      el('summary', {}, `features (${featureRows.length})`),
      table(['name', { text: 'value', attrs: { class: 'num' } }], featureRows)));
  panel.dataset.segment = String(s.id);
}

function matches(s, filter) {
  if (!filter) return true;
  if (/^\d+$/.test(filter)) return String(s.id) === filter || String(s.object) === filter;
  return true;
}

function renderList() {
  const box = document.getElementById('segment-list');
  const filter = document.getElementById('segment-filter').value.trim().toLowerCase();
  const sort = document.getElementById('segment-sort').value;
  const affordance = LABELS.find((k) => filter && (k.includes(filter) || labelName(k).includes(filter)));
  let list = [...state.segments.values()].filter((s) => affordance || matches(s, filter));
  if (affordance) list.sort((a, b) => b.probabilities[affordance] - a.probabilities[affordance]);
  else if (sort === 'entropy') list.sort((a, b) => b.entropy - a.entropy);
  else if (sort === 'points') list.sort((a, b) => b.num_points - a.num_points);
  else list.sort((a, b) => a.id - b.id);
  const shown = list.slice(0, LIST_ROWS);
  const top = (s) => {
    const key = affordance || LABELS.reduce((a, b) => (s.probabilities[a] >= s.probabilities[b] ? a : b));
    return `${labelName(key)} ${fmt(s.probabilities[key], 2)}`;
  };
  const rows = shown.map((s) => el('tr', {
    class: 'clickable segment-row', dataset: { id: s.id },
    onclick: () => emit('select-segment', s.id),
  }, num(s.id), num(s.object ?? '–'), num(s.num_points), num(fmt(s.entropy, 2)), el('td', {}, top(s)),
  el('td', {}, s.labels ? '✓' : '')));
  fill(box, state.segments.size ? table(['id', 'object', 'points', 'H',
    affordance ? labelName(affordance) : 'most likely', 'gt'].map((h, i) =>
    (i < 4 ? { text: h, attrs: { class: 'num' } } : h)), rows) : el('p', { class: 'muted' }, 'No segments.'),
  list.length > LIST_ROWS ? el('p', { class: 'muted' }, `${LIST_ROWS} of ${list.length} shown.`) : null);
  if (state.selectedSegment !== null) markSelectedRow(state.selectedSegment);
}

function markSelectedRow(id) {
  for (const row of document.querySelectorAll('.segment-row.selected')) row.classList.remove('selected');
  const row = document.querySelector(`.segment-row[data-id="${id}"]`);
  if (row) row.classList.add('selected');
}
