// Colour maps: categorical colours for ids, the blue -> red heat map of a probability,
// and an entropy ramp. Every function returns [r, g, b] in 0..1.

/** Unsegmented points and segments the page does not know. */
export const NONE_RGB = [0.32, 0.34, 0.38];

function hslToRgb(h, s, l) {
  const a = s * Math.min(l, 1 - l);
  const f = (n) => {
    const k = (n + h * 12) % 12;
    return l - a * Math.max(-1, Math.min(k - 3, 9 - k, 1));
  };
  return [f(0), f(8), f(4)];
}

/** A stable, well-spread colour for an integer id (golden-ratio hues). */
export function idColor(id) {
  if (id === null || id === undefined || id < 0) return NONE_RGB;
  const hue = (id * 0.618033988749895) % 1;
  const light = 0.45 + 0.15 * ((id * 7) % 3) / 2;
  return hslToRgb(hue, 0.75, light);
}

/** Probability 0 -> blue (impossible), 1 -> red (possible), through cyan, green and yellow. */
export function heatColor(p) {
  const t = Math.max(0, Math.min(1, p));
  return hslToRgb(((1 - t) * 240) / 360, 1, 0.5);
}

// A five-stop approximation of viridis: low entropy dark blue-purple, high entropy yellow.
const ENTROPY_STOPS = [
  [0.267, 0.005, 0.329],
  [0.231, 0.322, 0.545],
  [0.129, 0.569, 0.549],
  [0.369, 0.788, 0.384],
  [0.992, 0.906, 0.145],
];

/** Entropy as a fraction of its maximum (0..1) -> a viridis-like colour. */
export function entropyColor(fraction) {
  const t = Math.max(0, Math.min(1, fraction)) * (ENTROPY_STOPS.length - 1);
  const i = Math.min(Math.floor(t), ENTROPY_STOPS.length - 2);
  const f = t - i;
  return ENTROPY_STOPS[i].map((c, k) => c + (ENTROPY_STOPS[i + 1][k] - c) * f);
}

/** A CSS linear-gradient of a colour function over 0..1, for legends. */
export function gradientCss(fn, steps = 8) {
  const stops = [];
  for (let i = 0; i <= steps; i += 1) {
    const [r, g, b] = fn(i / steps);
    stops.push(`rgb(${Math.round(r * 255)},${Math.round(g * 255)},${Math.round(b * 255)})`);
  }
  return `linear-gradient(to right, ${stops.join(', ')})`;
}

/** [r, g, b] in 0..1 -> "rgb(...)". */
export function cssColor([r, g, b]) {
  return `rgb(${Math.round(r * 255)},${Math.round(g * 255)},${Math.round(b * 255)})`;
}
