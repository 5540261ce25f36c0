// The Models tab: each model's Table II, training with a progress bar from the job endpoint,
// activation, and a side-by-side comparison of two models.
import { ApiError } from './api.js';
import { state, on, can } from './state.js';
import { el, fill, showError, showInfo } from './ui.js';
import { fmtTime } from './labels.js';
import { renderTable2, renderComparison } from './table2.js';

const POLL_MS = 500;

/** Sets up the Models tab. onActivated() runs after a model is activated (segments rescored). */
export function initModelsTab(api, onActivated) {
  let models = [];
  const listBox = document.getElementById('model-list');
  const selA = document.getElementById('compare-a');
  const selB = document.getElementById('compare-b');

  async function load() {
    try {
      const r = await api.get('/v1/models');
      models = r.models;
      renderList();
      fillCompare();
    } catch (err) {
      showError(err, 'models');
    }
  }

  function renderList() {
    fill(listBox, models.length ? models.map((m) => modelCard(m)) : el('p', { class: 'muted' }, 'No models.'));
  }

  function modelCard(m) {
    return el('div', { class: `model-card${m.active ? ' active' : ''}`, dataset: { id: m.id } },
      el('header', {},
        el('strong', {}, `#${m.id} ${m.name || '(unnamed)'}`),
        m.active ? el('span', { class: 'badge admin' }, 'active')
          : el('button', { type: 'button', class: 'needs-admin activate-btn', onclick: () => activate(m) },
            'Activate'),
        el('span', { class: 'muted' }, `${m.classifier}${m.num_members > 1 ? ` × ${m.num_members} members` : ''} · ` +
          `${m.source} · ${m.num_features} features · ${fmtTime(m.created_at)}`)),
      el('details', { open: m.active }, el('summary', {}, 'Table II'), renderTable2(m.metrics)));
  }

  async function activate(m) {
    try {
      const r = await api.post(`/v1/models/${m.id}/activate`);
      showInfo(`Model #${m.id} is active; ${r.rescored_segments} segment(s) rescored.`);
      await load();
      await onActivated();
    } catch (err) {
      showError(err, `activating model ${m.id}`);
    }
  }

  function fillCompare() {
    const keepA = selA.value;
    const keepB = selB.value;
    for (const sel of [selA, selB]) {
      fill(sel, models.map((m) => el('option', { value: m.id }, `#${m.id} ${m.name || ''}`)));
    }
    const active = models.find((m) => m.active);
    selA.value = keepA && models.some((m) => String(m.id) === keepA) ? keepA : String(active ? active.id : models[0]?.id ?? '');
    const newest = models[models.length - 1];
    selB.value = keepB && models.some((m) => String(m.id) === keepB) ? keepB : String(newest ? newest.id : '');
    renderCompare();
  }

  function renderCompare() {
    const a = models.find((m) => String(m.id) === selA.value);
    const b = models.find((m) => String(m.id) === selB.value);
    const box = document.getElementById('compare-view');
    if (!a || !b) return fill(box);
    fill(box, renderComparison(a, b));
    return box;
  }
  selA.addEventListener('change', renderCompare);
  selB.addEventListener('change', renderCompare);

  // The prior of the labels is that of the map's labelled scans: without them there is none.
  const useMap = document.getElementById('train-use-map');
  const priorScored = document.getElementById('train-prior-scored');
  function syncPriorBox() {
    priorScored.disabled = !useMap.checked;
    if (priorScored.disabled) priorScored.checked = false;
  }
  useMap.addEventListener('change', syncPriorBox);
  syncPriorBox();

  document.getElementById('train-form').addEventListener('submit', async (e) => {
    e.preventDefault();
    if (!can('admin')) return;
    const body = {};
    const name = document.getElementById('train-name').value.trim();
    const seeds = document.getElementById('train-seeds').value.trim();
    const folds = document.getElementById('train-folds').value;
    const l2 = document.getElementById('train-l2').value;
    if (name) body.name = name;
    const ranges = seeds.split(',').map((r) => r.trim()).filter((r) => r);
    if (ranges.length === 1) body.synthetic_seeds = ranges[0];
    if (ranges.length > 1) body.member_seeds = ranges;
    if (folds) body.folds = Number(folds);
    if (l2 !== '') body.l2 = Number(l2);
    const options = parseOptions(document.getElementById('train-options').value);
    if (options instanceof Error) return showError(options, 'training');
    if (options) body.options = options;
    body.classifier = document.getElementById('train-classifier').value;
    if (useMap.checked && state.map) body.maps = [state.map];
    if (priorScored.checked && body.maps) body.prior = 'scored';
    if (document.getElementById('train-activate').checked) body.activate = true;
    if (!body.synthetic_seeds && !body.member_seeds && !body.maps) {
      return showError(new Error('give synthetic seeds or tick "This map\'s labels"'), 'training');
    }
    if (body.member_seeds && !body.maps) {
      return showError(new Error('one member per seed range trains on this map\'s labels too: tick "This map\'s labels"'), 'training');
    }
    const button = document.getElementById('train-btn');
    button.disabled = true;
    fill(document.getElementById('train-result'));
    try {
      const { job } = await api.post('/v1/models', body);
      const done = await follow(api, job);
      if (done.state === 'succeeded') {
        const id = done.result.model_id;
        showInfo(`Model #${id} trained.`);
        fill(document.getElementById('train-result'),
          el('h3', {}, `New model #${id}: Table II`), renderTable2(done.result.table2));
        selB.value = '';
        await load();
        selB.value = String(id);
        renderCompare();
        if (body.activate) await onActivated();
      } else {
        showError(new ApiError(0, done.error ? done.error.code : 'failed',
          done.error ? done.error.message : done.message, `/v1/jobs/${done.id}`), 'training');
      }
    } catch (err) {
      showError(err, 'training');
    } finally {
      button.disabled = false;
    }
  });

  on('role', (role) => {
    if (role === 'none') {
      models = [];
      renderList();
      fillCompare();
    } else {
      load();
    }
  });
  on('show-models', () => load());
}

/** Polls a job until it ends, showing its progress; resolves to the final Job. */
async function follow(api, job) {
  const box = document.getElementById('train-job');
  const bar = document.getElementById('train-progress');
  const text = document.getElementById('train-message');
  box.hidden = false;
  const seen = new Set();
  const show = (j) => {
    bar.value = j.progress;
    text.textContent = `job #${j.id} ${j.state} · ${Math.round(j.progress * 100)}% · ${j.message || ''}`;
    seen.add(j.state);
    box.dataset.job = String(j.id);
    box.dataset.state = j.state;
    box.dataset.progress = String(j.progress);
    box.dataset.seen = [...seen].join(',');
  };
  show(job);
  let current = job;
  while (current.state === 'queued' || current.state === 'running') {
    await new Promise((r) => setTimeout(r, POLL_MS));
    current = await api.get(`/v1/jobs/${job.id}`);
    show(current);
  }
  return current;
}

/**
 * The training form's options text as an object: null when blank, an Error naming the problem
 * when it is not a JSON object (the server judges the keys and values).
 */
function parseOptions(text) {
  if (text.trim() === '') return null;
  let value;
  try {
    value = JSON.parse(text);
  } catch (err) {
    return new Error(`options are not JSON: ${err.message}`);
  }
  if (value === null || typeof value !== 'object' || Array.isArray(value)) {
    return new Error('options must be a JSON object, e.g. {"positive_weight": 0.7}');
  }
  return value;
}
