// The dashboard's shared state and a tiny event bus between the panels and the 3D view.

const listeners = new Map();

/** Calls fn(detail) whenever emit(name, detail) runs. */
export function on(name, fn) {
  if (!listeners.has(name)) listeners.set(name, []);
  listeners.get(name).push(fn);
}

/** Tells every listener of name. A failing listener does not stop the others. */
export function emit(name, detail) {
  for (const fn of listeners.get(name) || []) {
    try {
      fn(detail);
    } catch (err) {
      console.warn(`listener of ${name} failed`, err);
    }
  }
}

/**
 * What the page knows. role: 'unknown' | 'none' | 'read' | 'write' | 'admin'.
 * segments and objects are Maps from id to the API's Segment and Object.
 */
export const state = {
  role: 'unknown',
  open: false,
  maps: [],
  map: null,
  scans: [],
  segments: new Map(),
  objects: new Map(),
  selectedSegment: null,
  colorMode: 'segment',
  affordance: 'liftable',
};

/** True when the role may do what needs `needed` ('read' < 'write' < 'admin'). */
export function can(needed) {
  const order = { none: -1, unknown: -1, read: 0, write: 1, admin: 2 };
  return (order[state.role] ?? -1) >= order[needed];
}
