// The affmapd v1 API client: fetch with the bearer token, JSON in and out, and one error type
// that carries the server's {"error": {"code", "message"}} body.

/** An API call that failed: HTTP status (0 for a network failure), error code and message. */
export class ApiError extends Error {
  constructor(status, code, message, path) {
    super(message);
    this.status = status;
    this.code = code;
    this.path = path;
  }

  /** A one-line text for people, e.g. "403 forbidden: this needs the admin role". */
  describe() {
    const where = this.path ? ` (${this.path})` : '';
    if (this.status === 0) return `network error: ${this.message}${where}`;
    return `${this.status} ${this.code}: ${this.message}${where}`;
  }
}

/** Reads the error body of a failed response, whatever shape it has. */
async function errorFrom(response, path) {
  let code = 'http_' + response.status;
  let message = response.statusText || 'request failed';
  const text = await response.text().catch(() => '');
  try {
    const body = JSON.parse(text);
    if (body && body.error) {
      code = body.error.code || code;
      message = body.error.message || message;
    }
  } catch {
    if (text) message = text.slice(0, 200);
  }
  if (response.status === 503 && response.headers.get('Retry-After')) {
    message += ` (retry after ${response.headers.get('Retry-After')} s)`;
  }
  return new ApiError(response.status, code, message, path);
}

/** The client. getToken() is asked before every call so a new token applies at once. */
export class Api {
  constructor(getToken, base = '') {
    this.getToken = getToken;
    this.base = base;
  }

  headers(extra = {}, token = this.getToken()) {
    const h = { ...extra };
    if (token) h.Authorization = `Bearer ${token}`;
    return h;
  }

  /** Sends one request; resolves to the Response when 2xx, else rejects with ApiError. */
  async request(method, path, { body, headers = {}, token } = {}) {
    let response;
    try {
      response = await fetch(this.base + path, {
        method,
        body,
        headers: this.headers(headers, token === undefined ? this.getToken() : token),
      });
    } catch (err) {
      throw new ApiError(0, 'network', err.message || String(err), path);
    }
    if (!response.ok) throw await errorFrom(response, path);
    return response;
  }

  async json(method, path, value, options = {}) {
    const init = { ...options };
    if (value !== undefined) {
      init.body = JSON.stringify(value);
      init.headers = { 'Content-Type': 'application/json' };
    }
    const response = await this.request(method, path, init);
    return response.json();
  }

  get(path, options) { return this.json('GET', path, undefined, options); }
  put(path, value) { return this.json('PUT', path, value); }
  post(path, value) { return this.json('POST', path, value); }
  del(path) { return this.json('DELETE', path); }

  /** GET of a binary body, as an ArrayBuffer. */
  async binary(path) {
    const response = await this.request('GET', path, {
      headers: { Accept: 'application/octet-stream' },
    });
    return response.arrayBuffer();
  }

  /** POST of a multipart form (the browser sets its boundary). */
  async postForm(path, formData) {
    const response = await this.request('POST', path, { body: formData });
    return response.json();
  }

  /** Every item of a paged list endpoint, following limit/offset. */
  async all(path, key, pageSize = 1000) {
    const items = [];
    const sep = path.includes('?') ? '&' : '?';
    for (let offset = 0; ; offset += pageSize) {
      const page = await this.get(`${path}${sep}limit=${pageSize}&offset=${offset}`);
      items.push(...page[key]);
      if (page[key].length < pageSize || items.length >= page.total) return items;
    }
  }
}

/** The map path prefix, with the name escaped. */
export function mapPath(map) {
  return `/v1/maps/${encodeURIComponent(map)}`;
}
