// Binds the 3D view to the page: loads each scan's cloud, colour modes, legend, voxels,
// highlights and picking.
import { MapView } from './view3d.js';
import { parseCloud } from './cloud.js';
import { mapPath } from './api.js';
import { state, on, emit } from './state.js';
import { el, fill, showError } from './ui.js';
import { idColor, heatColor, entropyColor, gradientCss, NONE_RGB } from './colors.js';
import { LABELS, labelName, H_MAX_NATS } from './labels.js';

const VOXEL_LIMIT = 60000;

/** Sets up the viewer; returns the MapView. */
export function initViewer(api) {
  const host = document.getElementById('canvas-host');
  const view = new MapView(host, {
    onPick: (hit) => {
      if (hit) emit('select-segment', hit.segment);
    },
  });
  const modeSelect = document.getElementById('color-mode');
  const affSelect = document.getElementById('affordance-select');
  const pointsSelect = document.getElementById('max-points');
  const voxelsToggle = document.getElementById('voxels-toggle');
  const statusBox = document.getElementById('view-status');
  let loadToken = 0;

  const recolor = () => {
    view.setColoring(coloringFor(state.colorMode, state.affordance));
    drawLegend(state.colorMode, state.affordance);
    host.dataset.colorMode = state.colorMode;
  };

  modeSelect.addEventListener('change', () => {
    state.colorMode = modeSelect.value;
    recolor();
  });
  affSelect.addEventListener('change', () => {
    state.affordance = affSelect.value;
    if (state.colorMode !== 'affordance') {
      state.colorMode = 'affordance';
      modeSelect.value = 'affordance';
    }
    recolor();
  });
  pointsSelect.addEventListener('change', () => loadClouds());
  voxelsToggle.addEventListener('change', () => loadVoxels());
  document.getElementById('fit-btn').addEventListener('click', () => view.fit());
  document.getElementById('clear-selection').addEventListener('click', () => emit('highlight', null));

  async function loadClouds() {
    const token = ++loadToken;
    view.clear();
    host.dataset.ready = 'false';
    const empty = document.getElementById('viewer-empty');
    empty.hidden = state.scans.length > 0;
    empty.textContent = state.map ? 'This map has no scans yet: upload one in the Scans tab.'
      : 'No map yet: upload a scan in the Scans tab.';
    if (!state.map || !state.scans.length) {
      statusBox.textContent = '';
      host.dataset.ready = 'true';
      return;
    }
    const budget = Number(pointsSelect.value);
    const perScan = budget > 0 ? Math.max(1, Math.floor(budget / state.scans.length)) : 0;
    const total = state.scans.reduce((n, s) => n + (s.num_points || 0), 0);
    let first = true;
    for (const scan of state.scans) {
      statusBox.textContent = `loading scan ${scan.id}…`;
      try {
        const q = perScan ? `?max_points=${perScan}` : '';
        const buffer = await api.binary(`${mapPath(state.map)}/scans/${scan.id}/cloud${q}`);
        if (token !== loadToken) return;
        view.addCloud(scan.id, parseCloud(buffer));
        if (first) { view.fit(); first = false; }
      } catch (err) {
        if (token !== loadToken) return;
        showError(err, `cloud of scan ${scan.id}`);
      }
    }
    recolor();
    statusBox.textContent = `${state.scans.length} scan(s) · ${view.pointCount().toLocaleString()}` +
      ` of ${total.toLocaleString()} points drawn · ${state.segments.size} segments`;
    host.dataset.ready = 'true';
    if (voxelsToggle.checked) loadVoxels();
  }

  async function loadVoxels() {
    if (!voxelsToggle.checked || !state.map) {
      view.setVoxels(null);
      host.dataset.voxels = '0';
      return;
    }
    try {
      const v = await api.get(`${mapPath(state.map)}/voxels?limit=${VOXEL_LIMIT}`);
      if (!voxelsToggle.checked) return;
      view.setVoxels(v.voxels, v.resolution_m);
      host.dataset.voxels = String(v.voxels.length);
    } catch (err) {
      showError(err, 'occupancy voxels');
    }
  }

  on('map-loading', () => {
    loadToken += 1;
    host.dataset.ready = 'false';
    view.setHighlight(null); // a reload forgets the selection
  });
  on('map-loaded', () => loadClouds());
  on('segment-updated', () => recolor());
  on('highlight', (h) => {
    view.setHighlight(h ? new Set(h.ids) : null);
    if (h && h.focus) view.focus(h.focus);
  });
  on('robot-pose', (pose) => view.setRobotPose(pose));
  for (const key of LABELS) affSelect.append(el('option', { value: key }, labelName(key)));
  affSelect.value = state.affordance;
  recolor();
  return view;
}

/** The MapView colouring of a mode: by segment, object, affordance probability or entropy. */
export function coloringFor(mode, affordance) {
  if (mode === 'rgb') return { mode: 'rgb' };
  const seg = (id) => state.segments.get(id);
  const pick = {
    segment: (id) => idColor(id),
    object: (id) => {
      const s = seg(id);
      return s && s.object !== null ? idColor(s.object * 7919) : NONE_RGB;
    },
    affordance: (id) => {
      const s = seg(id);
      return s ? heatColor(s.probabilities[affordance]) : NONE_RGB;
    },
    entropy: (id) => {
      const s = seg(id);
      return s ? entropyColor(s.entropy / H_MAX_NATS) : NONE_RGB;
    },
  }[mode];
  return { mode, colorOf: pick };
}

function drawLegend(mode, affordance) {
  const box = document.getElementById('legend');
  const ramp = (fn) => el('div', { class: 'ramp', style: { background: gradientCss(fn) } });
  if (mode === 'affordance') {
    fill(box, el('span', {}, `p(${labelName(affordance)})`), el('span', {}, '0 impossible'),
      ramp(heatColor), el('span', {}, '1 possible'));
  } else if (mode === 'entropy') {
    fill(box, el('span', {}, 'entropy'), el('span', {}, '0'), ramp(entropyColor),
      el('span', {}, `${H_MAX_NATS.toFixed(2)} nats`));
  } else {
    const text = { segment: 'one colour per segment', object: 'one colour per merged object',
      rgb: "the camera's colours" }[mode];
    fill(box, el('span', {}, text), el('span', {}, '· grey: no segment'));
  }
}
