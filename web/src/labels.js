// The six affordance labels, in the API's order, and their display names.

/** Label keys in the order the API uses everywhere. */
export const LABELS = [
  'pushable_forward',
  'pushable_backward',
  'pushable_left',
  'pushable_right',
  'liftable',
  'graspable',
];

/** "pushable_forward" -> "pushable forward". */
export function labelName(key) {
  return key.replace(/_/g, ' ');
}

/** The largest entropy a segment can have: six Bernoulli variables, in nats. */
export const H_MAX_NATS = 6 * Math.LN2;

/** Formats a number with a fixed number of decimals, or a dash when missing. */
export function fmt(value, digits = 3) {
  if (value === null || value === undefined || Number.isNaN(value)) return '–';
  return Number(value).toFixed(digits);
}

/** Formats an RFC 3339 time as the browser's local date and time. */
export function fmtTime(text) {
  if (!text) return '–';
  const d = new Date(text);
  return Number.isNaN(d.getTime()) ? text : d.toLocaleString();
}
