// Small DOM helpers and the message area for API errors and notices.

/** Creates an element: el('td', {class: 'num'}, 'text', child). */
export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attrs)) {
    if (value === undefined || value === null || value === false) continue;
    if (key === 'class') node.className = value;
    else if (key === 'dataset') Object.assign(node.dataset, value);
    else if (key.startsWith('on')) node.addEventListener(key.slice(2), value);
    else if (key === 'style' && typeof value === 'object') Object.assign(node.style, value);
    else node.setAttribute(key, value === true ? '' : value);
  }
  for (const child of children.flat(Infinity)) {
    if (child === undefined || child === null || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}

/** Empties a node and fills it with new children. */
export function fill(node, ...children) {
  node.replaceChildren();
  for (const child of children.flat(Infinity)) {
    if (child !== undefined && child !== null && child !== false) node.append(child);
  }
  return node;
}

const MAX_MESSAGES = 5;

function post(kind, text, code) {
  // code: the API's error code, shown in bold before the text (e.g. "403 forbidden")
  const box = document.getElementById('messages');
  const close = el('button', { type: 'button', 'aria-label': 'Dismiss', onclick: () => msg.remove() },
    '×');
  const msg = el('div', { class: `message ${kind}`, dataset: { code: code || '' } },
    code ? el('span', { class: 'code' }, code + ' ') : null, text, close);
  box.append(msg);
  while (box.children.length > MAX_MESSAGES) box.firstChild.remove();
  if (kind !== 'error') setTimeout(() => msg.remove(), 6000);
  return msg;
}

/** Shows an error: an ApiError's status, code and server message, or any other error's text. */
export function showError(err, context = '') {
  const prefix = context ? `${context}: ` : '';
  if (err && typeof err.describe === 'function') {
    const code = err.status ? `${err.status} ${err.code}` : err.code;
    return post('error', `${prefix}${err.message}${err.path ? ` — ${err.path}` : ''}`, code);
  }
  return post('error', prefix + (err && err.message ? err.message : String(err)), 'error');
}

/** Shows a short notice that fades after a few seconds. */
export function showInfo(text) {
  return post('info', text);
}

/** A small table from a header row and body rows (arrays of cells or ready <tr>s). */
export function table(head, rows, attrs = {}) {
  const thead = el('thead', {}, el('tr', {}, head.map((h) =>
    typeof h === 'string' ? el('th', {}, h) : el('th', h.attrs || {}, h.text))));
  const tbody = el('tbody', {}, rows.map((r) => (r instanceof Node ? r : el('tr', {},
    r.map((c) => (c instanceof Node && c.tagName === 'TD' ? c : el('td', {}, c)))))));
  return el('table', attrs, thead, tbody);
}

/** A right-aligned numeric cell. */
export function num(value, attrs = {}) {
  return el('td', { class: 'num', ...attrs }, value);
}
