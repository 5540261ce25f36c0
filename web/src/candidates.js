// The Candidates tab: the entropy-ranked candidates of an affordance, optionally asked from a
// robot pose; selecting one highlights it in 3D.
import { mapPath } from './api.js';
import { state, on, emit } from './state.js';
import { el, fill, showError, table, num } from './ui.js';
import { LABELS, labelName, fmt } from './labels.js';
import { objectMembers } from './mapdata.js';

/** Sets up the Candidates tab. */
export function initCandidatesTab(api) {
  const form = document.getElementById('candidates-form');
  const affSelect = document.getElementById('cand-affordance');
  const box = document.getElementById('candidates-list');
  for (const key of LABELS) affSelect.append(el('option', { value: key }, labelName(key)));
  affSelect.value = 'liftable';

  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    if (!state.map) {
      showError(new Error('no map loaded'), 'candidates');
      return;
    }
    const params = new URLSearchParams({
      affordance: affSelect.value,
      level: document.getElementById('cand-level').value,
      limit: document.getElementById('cand-limit').value || '10',
    });
    const minP = document.getElementById('cand-min-p').value;
    if (minP !== '') params.set('min_p', minP);
    let pose = null;
    if (document.getElementById('cand-use-pose').checked) {
      pose = ['x', 'y', 'yaw'].map((k) => Number(document.getElementById(`cand-${k}`).value) || 0);
      params.set('robot_pose', pose.join(','));
    }
    try {
      const result = await api.get(`${mapPath(state.map)}/candidates?${params}`);
      emit('robot-pose', result.robot_pose);
      render(box, result);
    } catch (err) {
      showError(err, 'candidates');
    }
  });

  on('map-loaded', () => {
    fill(box);
    emit('robot-pose', null);
  });
}

function idsOf(c) {
  return c.kind === 'object' ? objectMembers(c.id) : [c.id];
}

function render(box, result) {
  const rows = result.candidates.map((c) => el('tr', {
    class: 'clickable candidate-row', dataset: { id: c.id, kind: c.kind },
    onclick: (e) => {
      for (const r of box.querySelectorAll('tr.selected')) r.classList.remove('selected');
      e.currentTarget.classList.add('selected');
      emit('highlight', { ids: idsOf(c), focus: c.centroid, source: 'candidate' });
    },
  }, num(c.rank), el('td', {}, `${c.kind} #${c.id}`), num(fmt(c.probability)), num(fmt(c.entropy)),
  num(fmt(c.score)), el('td', {}, c.kind === 'segment'
    ? el('button', { type: 'button', class: 'link', onclick: (e) => {
      e.stopPropagation();
      emit('select-segment', c.id);
    } }, 'details') : '')));
  const pose = result.robot_pose;
  fill(box,
    el('p', { class: 'muted' }, `${result.candidates.length} ${result.level} candidate(s) for ` +
      `${labelName(result.affordance)}` +
      (pose ? ` from x ${fmt(pose.x, 2)}, y ${fmt(pose.y, 2)}, yaw ${fmt(pose.yaw, 2)}` : '')),
    result.candidates.length ? table([{ text: 'rank', attrs: { class: 'num' } }, 'what',
      { text: 'p', attrs: { class: 'num' } }, { text: 'H', attrs: { class: 'num' } },
      { text: 'score', attrs: { class: 'num' } }, ''], rows) : null);
}
