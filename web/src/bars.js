// Probability bars for the six affordances (segment and object panels).
import { el } from './ui.js';
import { LABELS, labelName, fmt, H_MAX_NATS } from './labels.js';
import { heatColor, entropyColor, cssColor } from './colors.js';

/** Six rows "label | bar | value", each bar coloured on the blue -> red heat map. */
export function probabilityBars(probabilities, labels = null) {
  return el('div', { class: 'bars' }, LABELS.map((key) => {
    const p = probabilities ? probabilities[key] : null;
    const truth = labels ? (labels[key] ? ' ✓' : ' ✗') : '';
    return [
      el('span', { title: labels ? 'ground truth: ' + (labels[key] ? 'yes' : 'no') : '' },
        labelName(key) + truth),
      el('div', { class: 'bar' }, el('div', {
        style: { width: `${Math.round((p || 0) * 100)}%`, background: cssColor(heatColor(p || 0)) },
      })),
      el('span', { class: 'num prob', dataset: { label: key } }, fmt(p, 2)),
    ];
  }));
}

/** An entropy row with a bar relative to the six-label maximum. */
export function entropyBar(entropy) {
  const f = Math.min(1, (entropy || 0) / H_MAX_NATS);
  return el('div', { class: 'bars' },
    el('span', {}, 'entropy'),
    el('div', { class: 'bar', title: `max ${fmt(H_MAX_NATS)} nats` },
      el('div', { style: { width: `${Math.round(f * 100)}%`, background: cssColor(entropyColor(f)) } })),
    el('span', { class: 'num', id: 'entropy-value' }, fmt(entropy, 3)));
}
