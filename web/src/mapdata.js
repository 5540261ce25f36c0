// Loads a map's scans, segments and objects into the shared state and tells the panels.
import { mapPath } from './api.js';
import { state, emit } from './state.js';
import { showError } from './ui.js';

/** Fetches the list of maps; resolves to the names. */
export async function loadMaps(api) {
  const { maps } = await api.get('/v1/maps');
  state.maps = maps;
  emit('maps', maps);
  return maps.map((m) => m.name);
}

/** Loads one map (or clears the page when name is null), then emits 'map-loaded'. */
export async function loadMap(api, name) {
  state.map = name;
  state.scans = [];
  state.segments = new Map();
  state.objects = new Map();
  state.selectedSegment = null;
  emit('map-loading', name);
  if (!name) {
    emit('map-loaded', null);
    return;
  }
  try {
    const base = mapPath(name);
    const [scans, segments, objects] = await Promise.all([
      api.all(`${base}/scans`, 'scans'),
      api.all(`${base}/segments`, 'segments'),
      api.all(`${base}/objects`, 'objects'),
    ]);
    if (state.map !== name) return; // another map was chosen meanwhile
    state.scans = scans;
    for (const s of segments) state.segments.set(s.id, s);
    for (const o of objects) state.objects.set(o.id, o);
    emit('map-loaded', name);
  } catch (err) {
    showError(err, `loading map ${name}`);
    emit('map-loaded', null);
  }
}

/** Replaces one segment in the state (after a label edit) and tells the panels. */
export function updateSegment(segment) {
  const old = state.segments.get(segment.id) || {};
  const merged = { ...old, ...segment };
  delete merged.features;
  state.segments.set(segment.id, merged);
  emit('segment-updated', merged);
}

/** Segment ids of an object, or [] when the object is unknown. */
export function objectMembers(objectId) {
  const o = state.objects.get(objectId);
  return o ? o.members : [];
}
