// The API token (kept in localStorage) and the detection of what it may do.
//
// Role detection, in order:
//   1. GET /v1/plugins needs admin: 200 -> admin (also when the server has no tokens at all).
//   2. 401 -> the token is missing or unknown: role "none".
//   3. 403 -> read or write. A harmless write probe tells them apart: PUT /v1/maps/role-probe
//      with an out-of-range resolution. The server checks the role first, so a read token gets
//      403 and a write token gets 400 (invalid value), and nothing is ever created.
import { ApiError } from './api.js';

const KEY = 'affmap.token';

/** The stored token, or "" when none. */
export function loadToken() {
  try {
    return localStorage.getItem(KEY) || '';
  } catch {
    return '';
  }
}

/** Stores the token (an empty one removes it). */
export function saveToken(token) {
  try {
    if (token) localStorage.setItem(KEY, token);
    else localStorage.removeItem(KEY);
  } catch {
    // storage may be disabled: the token then lasts for this page only
  }
}

async function statusOf(promise) {
  try {
    await promise;
    return 200;
  } catch (err) {
    if (err instanceof ApiError) return err.status;
    throw err;
  }
}

/** Resolves to { role, open }: open is true when the server needs no token at all. */
export async function detectRole(api) {
  const plugins = await statusOf(api.get('/v1/plugins'));
  if (plugins === 200) {
    // Without a token, a 200 means the server has no tokens configured at all.
    return { role: 'admin', open: !api.getToken() };
  }
  if (plugins === 401) return { role: 'none', open: false };
  if (plugins !== 403) throw new ApiError(plugins, 'role_check', 'could not check the token', '/v1/plugins');
  const probe = await statusOf(api.put('/v1/maps/role-probe', { resolution_m: 1000 }));
  if (probe === 401) return { role: 'none', open: false };
  return { role: probe === 403 ? 'read' : 'write', open: false };
}
