// The dashboard's entry point: the token, the role, the map chooser and the tabs.
import { Api, ApiError } from './api.js';
import { loadToken, saveToken, detectRole } from './auth.js';
import { state, on, emit } from './state.js';
import { el, fill, showError } from './ui.js';
import { loadMaps, loadMap } from './mapdata.js';
import { initViewer } from './viewer.js';
import { initSegmentTab } from './segment.js';
import { initCandidatesTab } from './candidates.js';
import { initScansTab } from './scans.js';
import { initTreeTab } from './tree.js';
import { initModelsTab } from './models.js';

const MAP_KEY = 'affmap.map';
let token = loadToken();
const api = new Api(() => token);

function remember(key, value) {
  try {
    if (value) localStorage.setItem(key, value);
    else localStorage.removeItem(key);
  } catch {
    // storage disabled: nothing to remember
  }
}

function recall(key) {
  try {
    return localStorage.getItem(key);
  } catch {
    return null;
  }
}

/** Detects the token's role and shows or hides the controls that need more. */
async function applyRole() {
  try {
    const { role, open } = await detectRole(api);
    state.role = role;
    state.open = open;
  } catch (err) {
    showError(err, 'checking the token');
    state.role = 'none';
  }
  document.body.dataset.role = state.role;
  const badge = document.getElementById('role-badge');
  badge.className = `badge ${state.role}`;
  badge.textContent = state.open ? 'open server: admin' : `role: ${state.role === 'none' ? 'no access' : state.role}`;
  document.getElementById('readonly-banner').hidden = state.role !== 'read';
  if (state.role === 'none') {
    showError(new ApiError(401, 'unauthorized', token
      ? 'the server does not know this token: enter a valid one above'
      : 'this server needs a token: enter it above'));
  }
  emit('role', state.role);
}

/** Reloads the list of maps and then one map (preferred, last used, or the first). */
async function refreshMaps(preferred) {
  emit('map-loading', null);
  let names = [];
  if (state.role !== 'none') {
    try {
      names = await loadMaps(api);
    } catch (err) {
      showError(err, 'maps');
    }
  }
  const select = document.getElementById('map-select');
  fill(select, names.length ? names.map((n) => el('option', { value: n }, n))
    : el('option', { value: '' }, '(no maps)'));
  const wanted = [preferred, recall(MAP_KEY)].find((n) => n && names.includes(n)) || names[0] || null;
  select.value = wanted || '';
  await loadMap(api, wanted);
}

function initTabs() {
  const buttons = [...document.querySelectorAll('.tabs button')];
  const show = (name) => {
    for (const b of buttons) b.classList.toggle('active', b.dataset.tab === name);
    for (const b of buttons) document.getElementById(`tab-${b.dataset.tab}`).hidden = b.dataset.tab !== name;
    document.body.dataset.tab = name;
    if (name === 'models' && state.role !== 'none') emit('show-models');
  };
  for (const b of buttons) b.addEventListener('click', () => show(b.dataset.tab));
  on('show-tab', show);
}

function initHeader() {
  const input = document.getElementById('token-input');
  input.value = token;
  document.getElementById('token-form').addEventListener('submit', async (e) => {
    e.preventDefault();
    token = input.value.trim();
    saveToken(token);
    await applyRole();
    await refreshMaps(state.map);
  });
  document.getElementById('token-clear').addEventListener('click', async () => {
    token = '';
    input.value = '';
    saveToken('');
    await applyRole();
    await refreshMaps(null);
  });
  document.getElementById('map-select').addEventListener('change', (e) => {
    remember(MAP_KEY, e.target.value);
    loadMap(api, e.target.value || null);
  });
  document.getElementById('reload-btn').addEventListener('click', () => refreshMaps(state.map));
}

async function start() {
  initTabs();
  initHeader();
  initViewer(api);
  initSegmentTab(api);
  initCandidatesTab(api);
  initScansTab(api, async (map) => {
    remember(MAP_KEY, map);
    await refreshMaps(map);
  });
  initTreeTab(api);
  initModelsTab(api, () => loadMap(api, state.map));
  await applyRole();
  await refreshMaps(null);
  document.body.dataset.app = 'ready';
}

start().catch((err) => showError(err, 'starting the dashboard'));
