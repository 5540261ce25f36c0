// The Scans tab: the map's scans with their timings, upload by drag and drop with a pose
// form, and delete.
import { mapPath } from './api.js';
import { state, on, can } from './state.js';
import { el, fill, showError, showInfo, table, num } from './ui.js';
import { fmt, fmtTime } from './labels.js';

const MAP_NAME = /^[A-Za-z0-9][A-Za-z0-9_.-]{0,63}$/;

/** Sets up the Scans tab; onChanged(mapName) runs after a successful upload or delete. */
export function initScansTab(api, onChanged) {
  const zone = document.getElementById('drop-zone');
  const input = document.getElementById('scan-file');
  const fileLabel = document.getElementById('drop-file');
  const status = document.getElementById('upload-status');
  let file = null;

  const choose = (f) => {
    file = f || null;
    fileLabel.textContent = file ? `${file.name} (${(file.size / 1e6).toFixed(2)} MB)` : 'no file chosen';
    zone.dataset.file = file ? file.name : '';
  };
  input.addEventListener('change', () => choose(input.files[0]));
  zone.addEventListener('dragover', (e) => { e.preventDefault(); zone.classList.add('over'); });
  zone.addEventListener('dragleave', () => zone.classList.remove('over'));
  zone.addEventListener('drop', (e) => {
    e.preventDefault();
    zone.classList.remove('over');
    if (e.dataTransfer.files.length) choose(e.dataTransfer.files[0]);
  });
  for (const id of ['sensor-pose', 'base-pose']) wirePastePose(document.getElementById(id));

  document.getElementById('upload-form').addEventListener('submit', async (e) => {
    e.preventDefault();
    if (!can('write')) return;
    const map = document.getElementById('upload-map').value.trim();
    if (!file) return showError(new Error('choose or drop a PCD or PLY file first'), 'upload');
    if (!MAP_NAME.test(map) || map.includes('..')) {
      return showError(new Error(`"${map}" is not a map name (letters, digits, _ . -)`), 'upload');
    }
    const meta = { sensor_pose: readPose('sensor-pose'), base_pose: readPose('base-pose') };
    const name = document.getElementById('upload-name').value.trim();
    if (name) meta.name = name;
    const form = new FormData();
    form.append('cloud', file, file.name);
    form.append('meta', new Blob([JSON.stringify(meta)], { type: 'application/json' }));
    const button = document.getElementById('upload-btn');
    button.disabled = true;
    status.textContent = `Uploading ${file.name}…`;
    try {
      const r = await api.postForm(`${mapPath(map)}/scans`, form);
      const total = Object.values(r.timings_ms).reduce((a, b) => a + b, 0);
      status.textContent = `Scan #${r.id} in ${r.map}: ${r.num_points.toLocaleString()} points, ` +
        `${r.num_segments} segments, ${fmt(total, 0)} ms in the pipeline.`;
      status.dataset.scan = String(r.id);
      showInfo(`Uploaded scan #${r.id} to ${r.map}.`);
      choose(null);
      input.value = '';
      await onChanged(r.map);
    } catch (err) {
      status.textContent = `Upload failed: ${err.message}`;
      showError(err, 'upload');
    } finally {
      button.disabled = false;
    }
  });

  on('map-loaded', (name) => {
    if (name) document.getElementById('upload-map').value = name;
    renderScans(api, onChanged);
  });
}

function readPose(id) {
  const box = document.getElementById(id);
  const v = (k) => Number(box.querySelector(`[data-k="${k}"]`).value) || 0;
  return { t: [v('t0'), v('t1'), v('t2')], q: [v('q0'), v('q1'), v('q2'), v('q3')] };
}

/** Pasting {"t": [...], "q": [...]} into any field of a pose fills all seven. */
function wirePastePose(box) {
  box.addEventListener('paste', (e) => {
    const text = e.clipboardData.getData('text');
    try {
      const pose = JSON.parse(text);
      if (!Array.isArray(pose.t) || !Array.isArray(pose.q)) return;
      e.preventDefault();
      pose.t.forEach((x, i) => { box.querySelector(`[data-k="t${i}"]`).value = x; });
      pose.q.forEach((x, i) => { box.querySelector(`[data-k="q${i}"]`).value = x; });
    } catch {
      // not JSON: a plain number pasted into one field
    }
  });
}

function timingText(t) {
  return Object.entries(t || {}).map(([k, v]) => `${k} ${fmt(v, 1)} ms`).join(', ');
}

function renderScans(api, onChanged) {
  const box = document.getElementById('scan-list');
  if (!state.scans.length) {
    fill(box, el('p', { class: 'muted' }, 'No scans.'));
    return;
  }
  const rows = state.scans.map((s) => {
    const total = Object.values(s.timings_ms || {}).reduce((a, b) => a + b, 0);
    return el('tr', { class: 'scan-row', dataset: { id: s.id } },
      num(s.id),
      el('td', {}, s.name || `${s.format} ${s.width}×${s.height}`),
      el('td', {}, fmtTime(s.captured_at || s.received_at)),
      num(s.num_points.toLocaleString()), num(s.num_segments),
      num(fmt(total, 0), { title: timingText(s.timings_ms) }),
      el('td', { class: 'needs-admin' }, el('button', {
        type: 'button', class: 'danger delete-scan', onclick: () => removeScan(api, s, onChanged),
      }, 'Delete')));
  });
  fill(box, table([{ text: 'id', attrs: { class: 'num' } }, 'scan', 'time',
    { text: 'points', attrs: { class: 'num' } }, { text: 'segments', attrs: { class: 'num' } },
    { text: 'ms', attrs: { class: 'num', title: 'pipeline time; hover a row for each stage' } },
    { text: '', attrs: { class: 'needs-admin' } }], rows),
  el('p', { class: 'muted' }, 'Hover the ms column for each stage of the pipeline.'));
}

async function removeScan(api, scan, onChanged) {
  if (!window.confirm(`Delete scan #${scan.id}? Its segments and labels go too.`)) return;
  try {
    await api.del(`${mapPath(state.map)}/scans/${scan.id}`);
    showInfo(`Deleted scan #${scan.id}.`);
    await onChanged(state.map);
  } catch (err) {
    showError(err, `deleting scan ${scan.id}`);
  }
}
