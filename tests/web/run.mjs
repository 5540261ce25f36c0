#!/usr/bin/env node
// Browser tests of the affmap dashboard: starts affmapd on a temp data dir with three tokens
// (read, write, admin) and the built dashboard, drives Debian's headless Chromium through
// playwright-core, and checks what a person would see. Prints PASS/FAIL per check and a
// closing "N passed, N failed" line; exits 1 on any failure, 77 when the test data is absent.
//
// Environment:
//   AFFMAPD_BIN              the server (default <repo>/build/bin/affmapd)
//   CHROMIUM                 the browser (default /usr/bin/chromium)
//   WEB_DIR                  the built dashboard (default: web/build.sh into a temp folder)
//   AFFMAP_SHARED_DATA_DIR   the shared data (default <repo>/../shared/data)
//   SCREENSHOT_DIR           where the screenshots go (default <repo>/docs/screenshots)
import { spawn, execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { decodePng, pixelStats, histogramDistance } from './png.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../..');
const AFFMAPD = process.env.AFFMAPD_BIN || path.join(repo, 'build/bin/affmapd');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const SHARED = process.env.AFFMAP_SHARED_DATA_DIR || path.resolve(repo, '../shared/data');
const SHOTS = process.env.SCREENSHOT_DIR || path.join(repo, 'docs/screenshots');
const SCENE = path.join(SHARED, 'synthetic-office/scene_0001');
const TIMEOUT_MS = 20000;
const TRAIN_TIMEOUT_MS = 180000;
const TOKENS = {
  read: 'web-test-read-token-0001',
  write: 'web-test-write-token-0002',
  admin: 'web-test-admin-token-0003',
};
const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic',
  '--no-first-run', '--disable-background-networking', '--disable-component-update',
  '--disable-sync'];

// ---------------------------------------------------------------- checks and their report

const results = [];

async function check(name, fn) {
  const t0 = Date.now();
  try {
    const detail = await fn();
    results.push({ name, ok: true });
    console.log(`PASS ${name}${detail ? ` — ${detail}` : ''} (${Date.now() - t0} ms)`);
    return true;
  } catch (err) {
    results.push({ name, ok: false });
    console.log(`FAIL ${name}: ${err && err.message ? err.message.split('\n')[0] : err}`);
    return false;
  }
}

function assert(condition, message) {
  if (!condition) throw new Error(message);
}

// ---------------------------------------------------------------- the server

function tmpdir(prefix) {
  return fs.mkdtempSync(path.join(os.tmpdir(), prefix));
}

function buildWeb() {
  if (process.env.WEB_DIR) return process.env.WEB_DIR;
  const out = tmpdir('affmap-web-dist-');
  execFileSync('sh', [path.join(repo, 'web/build.sh'), out], { stdio: 'inherit' });
  return out;
}

/** Starts affmapd; resolves to { url, child } once it prints where it serves. */
function startServer(webDir, dataDir) {
  const config = {
    web_dir: webDir,
    tokens: Object.entries(TOKENS).map(([role, token]) => ({ token, role, name: `${role}-user` })),
  };
  const configPath = path.join(dataDir, '..', 'affmapd-web-test.json');
  fs.writeFileSync(configPath, JSON.stringify(config));
  const child = spawn(AFFMAPD, ['--listen', '127.0.0.1:0', '--data-dir', dataDir, '--config', configPath],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  return new Promise((resolve, reject) => {
    let log = '';
    const timer = setTimeout(() => reject(new Error(`affmapd did not start: ${log}`)), TIMEOUT_MS);
    child.on('error', (err) => { clearTimeout(timer); reject(err); });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`affmapd exited ${code}: ${log}`)); });
    child.stderr.on('data', (chunk) => {
      log += chunk;
      const m = /serving (http:\/\/[0-9.:]+)/.exec(log);
      if (m) {
        clearTimeout(timer);
        resolve({ url: m[1], child });
      }
    });
  });
}

function makeApi(base) {
  return async (method, p, role = 'admin', body) => {
    const r = await fetch(base + p, {
      method,
      headers: { Authorization: `Bearer ${TOKENS[role]}`, ...(body ? { 'Content-Type': 'application/json' } : {}) },
      body: body ? JSON.stringify(body) : undefined,
    });
    const json = await r.json();
    if (!r.ok) throw new Error(`${method} ${p}: ${r.status} ${JSON.stringify(json)}`);
    return json;
  };
}

/** Every segment of the map "office": all pages of its listing. */
async function allSegments(api) {
  const segments = [];
  for (let offset = 0; ; offset += 1000) {
    const listed = await api('GET', `/v1/maps/office/segments?limit=1000&offset=${offset}`);
    segments.push(...listed.segments);
    if (listed.segments.length < 1000) return segments;
  }
}

/** Labels one segment (graspable only) of each scan of "office" that has no label; says so. */
async function labelEveryScan(api) {
  const byScan = new Map();
  for (const s of await allSegments(api)) {
    const seen = byScan.get(s.scan);
    if (!seen || (!seen.labels && s.labels)) byScan.set(s.scan, s);
  }
  const unlabelled = [...byScan.values()].filter((s) => !s.labels);
  const labels = { pushable_forward: false, pushable_backward: false, pushable_left: false,
    pushable_right: false, liftable: false, graspable: true };
  for (const s of unlabelled) await api('PUT', `/v1/maps/office/segments/${s.id}/labels`, 'admin', { labels });
  return `${byScan.size - unlabelled.length} of ${byScan.size} scans labelled on the page`;
}

// ---------------------------------------------------------------- page helpers

async function canvasStats(page, file) {
  const png = await page.locator('#canvas-host canvas').screenshot();
  if (file) fs.writeFileSync(path.join(SHOTS, file), png);
  return pixelStats(decodePng(png));
}

/** Waits until the view has drawn at least one frame after `after` frames. */
async function waitFrame(page, after) {
  await page.waitForFunction((n) => Number(document.getElementById('canvas-host').dataset.frames || 0) > n,
    after, { timeout: TIMEOUT_MS });
  await page.waitForTimeout(150);
}

async function frames(page) {
  return Number(await page.locator('#canvas-host').getAttribute('data-frames') || 0);
}

async function fillPose(page, fieldset, pose) {
  for (let i = 0; i < 3; i += 1) await page.fill(`#${fieldset} [data-k="t${i}"]`, String(pose.t[i]));
  for (let i = 0; i < 4; i += 1) await page.fill(`#${fieldset} [data-k="q${i}"]`, String(pose.q[i]));
}

async function waitMapReady(page, minPoints = 1) {
  await page.waitForFunction((n) => {
    const h = document.getElementById('canvas-host');
    return h.dataset.ready === 'true' && Number(h.dataset.points) >= n;
  }, minPoints, { timeout: TIMEOUT_MS });
  await page.waitForTimeout(200);
}

async function shot(page, file) {
  // Notices would cover the panels: dismiss them first.
  await page.evaluate(() => document.getElementById('messages').replaceChildren());
  await page.screenshot({ path: path.join(SHOTS, file) });
}

async function useToken(page, token, role) {
  await page.fill('#token-input', token);
  await page.click('#token-form button[type="submit"]');
  await page.waitForFunction((r) => document.body.dataset.role === r, role, { timeout: TIMEOUT_MS });
}

// ---------------------------------------------------------------- the run

async function main() {
  if (!fs.existsSync(path.join(SCENE, 'view0.pcd'))) {
    console.log(`SKIP: no test scans in ${SCENE} (set AFFMAP_SHARED_DATA_DIR)`);
    process.exit(77);
  }
  for (const [what, file] of [['affmapd', AFFMAPD], ['chromium', CHROMIUM]]) {
    if (!fs.existsSync(file)) {
      console.log(`FAIL setup: ${what} not found at ${file}`);
      process.exit(1);
    }
  }
  const require = createRequire(path.join(repo, 'web/package.json'));
  let chromium;
  try {
    ({ chromium } = require('playwright-core'));
  } catch {
    console.log('FAIL setup: playwright-core is not installed: run web/build.sh (npm ci) first');
    process.exit(1);
  }
  fs.mkdirSync(SHOTS, { recursive: true });
  const scene = JSON.parse(fs.readFileSync(path.join(SCENE, 'scene.json'), 'utf8'));
  const webDir = buildWeb();
  const work = tmpdir('affmap-web-test-');
  const dataDir = path.join(work, 'data');
  fs.mkdirSync(dataDir);
  const server = await startServer(webDir, dataDir);
  const api = makeApi(server.url);
  console.log(`affmapd at ${server.url}, dashboard from ${webDir}`);

  const context = await chromium.launchPersistentContext(path.join(work, 'chromium-profile'), {
    executablePath: CHROMIUM,
    args: CHROMIUM_ARGS,
    headless: true,
    viewport: { width: 1280, height: 800 },
  });
  const stopAll = async () => {
    await context.close().catch(() => {});
    server.child.removeAllListeners('exit');
    const exited = new Promise((resolve) => server.child.once('exit', resolve));
    server.child.kill('SIGTERM');
    const timer = setTimeout(() => server.child.kill('SIGKILL'), 10000);
    await exited;
    clearTimeout(timer);
    fs.rmSync(work, { recursive: true, force: true });
  };
  try {
    await runChecks(context, server.url, api, scene);
  } finally {
    await stopAll();
  }
  const passed = results.filter((r) => r.ok).length;
  const failed = results.length - passed;
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

async function runChecks(context, url, api, scene) {
  const page = context.pages()[0] || await context.newPage();
  const consoleErrors = [];
  let watchConsole = true;
  page.on('console', (m) => { if (watchConsole && m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => { if (watchConsole) consoleErrors.push(`page error: ${e.message}`); });
  page.on('requestfailed', (r) => { if (watchConsole) consoleErrors.push(`request failed: ${r.url()}`); });
  page.on('response', (r) => { if (watchConsole && r.status() >= 400) consoleErrors.push(`${r.status()} ${r.url()}`); });
  page.on('dialog', (d) => d.accept());

  // The first load of the app already has the admin token (as if typed in an earlier visit).
  await page.addInitScript((t) => {
    if (!localStorage.getItem('affmap.token')) localStorage.setItem('affmap.token', t);
  }, TOKENS.admin);

  await check('page loads with no console errors', async () => {
    await page.goto(`${url}/`);
    await page.waitForSelector('body[data-app="ready"]', { timeout: TIMEOUT_MS });
    assert(await page.getAttribute('body', 'data-role') === 'admin', 'the admin token was not detected');
    await page.waitForTimeout(500);
    assert(!consoleErrors.length, `console errors: ${consoleErrors.join(' | ')}`);
    return `role badge "${await page.textContent('#role-badge')}"`;
  });

  const views = scene.views;
  await check('a scan uploaded through the file chooser renders', async () => {
    await page.click('.tabs button[data-tab="scans"]');
    await fillPose(page, 'sensor-pose', views[0].sensor_pose);
    await page.fill('#upload-name', 'view0');
    const chooser = page.waitForEvent('filechooser');
    await page.click('.file-label');
    await (await chooser).setFiles(path.join(SCENE, views[0].file));
    await page.click('#upload-btn');
    await page.waitForSelector('#upload-status[data-scan]', { timeout: TIMEOUT_MS });
    await waitMapReady(page);
    const stats = await canvasStats(page, null);
    assert(stats.drawnFraction > 0.03, `only ${(stats.drawnFraction * 100).toFixed(2)}% of the canvas is drawn`);
    const scans = await api('GET', '/v1/maps/office/scans');
    assert(scans.total === 1 && scans.scans[0].name === 'view0', 'the server does not list the scan');
    return `${await page.getAttribute('#canvas-host', 'data-points')} points, ` +
      `${(stats.drawnFraction * 100).toFixed(1)}% of the canvas drawn`;
  });

  await check('a second scan uploaded by drag and drop joins the map', async () => {
    await fillPose(page, 'sensor-pose', views[1].sensor_pose);
    await page.fill('#upload-name', 'view1');
    const bytes = fs.readFileSync(path.join(SCENE, views[1].file)).toString('base64');
    await page.evaluate(({ b64, name }) => {
      const raw = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
      const dt = new DataTransfer();
      dt.items.add(new File([raw], name, { type: 'application/octet-stream' }));
      const zone = document.getElementById('drop-zone');
      zone.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
      zone.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    }, { b64: bytes, name: views[1].file });
    assert(await page.getAttribute('#drop-zone', 'data-file') === views[1].file, 'the drop was not taken');
    await page.click('#upload-btn');
    await page.waitForFunction(() => document.querySelectorAll('.scan-row').length === 2, null, { timeout: TIMEOUT_MS });
    await waitMapReady(page);
    await shot(page, 'scans.png');
    const rows = await page.locator('.scan-row').count();
    return `${rows} scans listed`;
  });

  await page.click('.tabs button[data-tab="segment"]');
  await page.click('#fit-btn');
  await page.waitForTimeout(300);
  await shot(page, 'map-segments.png');

  let picked = null;
  await check('picking a segment in 3D shows its probabilities', async () => {
    const box = await page.locator('#canvas-host canvas').boundingBox();
    for (const [fx, fy] of [[0.5, 0.5], [0.45, 0.6], [0.55, 0.4], [0.4, 0.45], [0.6, 0.6], [0.5, 0.7]]) {
      await page.mouse.click(box.x + box.width * fx, box.y + box.height * fy);
      try {
        await page.waitForSelector('#segment-panel[data-segment]', { timeout: 3000 });
        break;
      } catch {
        // nothing under that pixel: try the next one
      }
    }
    picked = Number(await page.getAttribute('#segment-panel', 'data-segment'));
    assert(picked > 0, 'no segment was picked');
    const segment = await api('GET', `/v1/maps/office/segments/${picked}`);
    const shown = await page.$$eval('#segment-panel .prob', (els) =>
      Object.fromEntries(els.map((e) => [e.dataset.label, Number(e.textContent)])));
    assert(Object.keys(shown).length === 6, `${Object.keys(shown).length} probability bars, not 6`);
    for (const [k, p] of Object.entries(segment.probabilities)) {
      assert(Math.abs(shown[k] - p) < 0.006, `${k}: page ${shown[k]}, API ${p}`);
    }
    const entropy = Number(await page.textContent('#entropy-value'));
    assert(Math.abs(entropy - segment.entropy) < 0.001, 'the entropy differs from the API');
    return `segment #${picked}: ${Object.entries(shown).map(([k, v]) => `${k} ${v}`).join(', ')}`;
  });

  await check('picking a segment in the list shows it, highlighted in 3D', async () => {
    const n = await frames(page);
    await page.click('.segment-row >> nth=0');
    const id = Number(await page.getAttribute('.segment-row >> nth=0', 'data-id'));
    await page.waitForSelector(`#segment-panel[data-segment="${id}"] .prob`, { timeout: TIMEOUT_MS });
    await waitFrame(page, n);
    assert(await page.locator('.segment-row.selected').count() === 1, 'the row is not marked');
    await shot(page, 'segment-panel.png');
    picked = id;
    return `segment #${id} (the most uncertain)`;
  });

  await check('a label edit round-trips through the API', async () => {
    assert(picked, 'no segment picked');
    const want = { pushable_forward: false, pushable_backward: true, pushable_left: false,
      pushable_right: true, liftable: false, graspable: true };
    if (await page.isChecked('#apply-object')) await page.uncheck('#apply-object');
    for (const [k, v] of Object.entries(want)) await page.setChecked(`#label-${k}`, v);
    const before = await page.getAttribute('#label-editor', 'data-saved');
    await page.click('#save-labels');
    await page.waitForFunction((b) => document.getElementById('label-editor').getAttribute('data-saved') !== b,
      before, { timeout: TIMEOUT_MS });
    const segment = await api('GET', `/v1/maps/office/segments/${picked}`);
    assert(segment.labels, 'the segment has no labels on the server');
    for (const [k, v] of Object.entries(want)) assert(segment.labels[k] === v, `${k} is ${segment.labels[k]}`);
    assert(segment.labels.by === 'admin-user', `labelled by ${segment.labels.by}`);
    const status = await page.textContent('#label-status');
    assert(status.includes('admin-user'), `the page says "${status}"`);
    return `segment #${picked} labels ${JSON.stringify(want)} by ${segment.labels.by}`;
  });

  await check('"whole object" labels every segment of the object', async () => {
    const segment = await api('GET', `/v1/maps/office/segments/${picked}`);
    assert(segment.object !== null, 'the picked segment has no object');
    const object = await api('GET', `/v1/maps/office/objects/${segment.object}`);
    await page.check('#apply-object');
    for (const k of ['pushable_forward', 'pushable_backward', 'pushable_left', 'pushable_right']) {
      await page.setChecked(`#label-${k}`, false);
    }
    await page.setChecked('#label-liftable', true);
    await page.setChecked('#label-graspable', false);
    const before = await page.getAttribute('#label-editor', 'data-saved');
    await page.click('#save-labels');
    await page.waitForFunction((b) => document.getElementById('label-editor').getAttribute('data-saved') !== b,
      before, { timeout: TIMEOUT_MS });
    await page.uncheck('#apply-object');
    const all = new Map((await allSegments(api)).map((s) => [s.id, s]));
    for (const id of object.members) {
      const s = all.get(id);
      assert(s && s.labels && s.labels.liftable && !s.labels.graspable, `member ${id} was not labelled`);
    }
    return `object #${object.id}: ${object.members.length} segments labelled`;
  });

  await check('heat-map mode changes the canvas colours', async () => {
    await page.click('#clear-selection');
    await page.selectOption('#color-mode', 'segment');
    let n = await frames(page);
    await page.waitForTimeout(200);
    const bySegment = await canvasStats(page, null);
    n = await frames(page);
    await page.selectOption('#affordance-select', 'graspable');
    await waitFrame(page, n);
    assert(await page.inputValue('#color-mode') === 'affordance', 'choosing an affordance did not switch to the heat map');
    const heat = await canvasStats(page, null);
    await shot(page, 'map-heatmap.png');
    const d = histogramDistance(bySegment.hist, heat.hist);
    assert(d > 0.25, `colour histograms differ by only ${d.toFixed(3)}`);
    n = await frames(page);
    await page.selectOption('#color-mode', 'entropy');
    await waitFrame(page, n);
    const entropy = await canvasStats(page, null);
    await shot(page, 'map-entropy.png');
    const d2 = histogramDistance(heat.hist, entropy.hist);
    assert(d2 > 0.25, `entropy colours differ from the heat map by only ${d2.toFixed(3)}`);
    return `histogram distance segment→heat ${d.toFixed(2)}, heat→entropy ${d2.toFixed(2)}`;
  });

  await check('OctoMap voxels toggle on and off', async () => {
    await page.selectOption('#color-mode', 'segment');
    const without = await canvasStats(page, null);
    await page.check('#voxels-toggle');
    await page.waitForFunction(() => Number(document.getElementById('canvas-host').dataset.voxels) > 0,
      null, { timeout: TIMEOUT_MS });
    await page.waitForTimeout(300);
    const withVoxels = await canvasStats(page, null);
    await shot(page, 'map-voxels.png');
    const d = histogramDistance(without.hist, withVoxels.hist);
    const count = await page.getAttribute('#canvas-host', 'data-voxels');
    await page.uncheck('#voxels-toggle');
    await page.waitForFunction(() => document.getElementById('canvas-host').dataset.voxels === '0');
    assert(d > 0.05 || withVoxels.drawnFraction > without.drawnFraction * 1.05,
      `the voxels did not change the picture (distance ${d.toFixed(3)})`);
    return `${count} voxels, histogram distance ${d.toFixed(2)}`;
  });

  await check('candidates list and highlight', async () => {
    await page.click('.tabs button[data-tab="candidates"]');
    await page.selectOption('#cand-affordance', 'graspable');
    await page.check('#cand-use-pose');
    await page.fill('#cand-x', '0');
    await page.fill('#cand-y', '0');
    await page.fill('#cand-yaw', '0.3');
    await page.click('#candidates-form button[type="submit"]');
    await page.waitForSelector('.candidate-row', { timeout: TIMEOUT_MS });
    const rows = await page.locator('.candidate-row').count();
    const want = await api('GET', '/v1/maps/office/candidates?affordance=graspable&level=segment&limit=10&robot_pose=0,0,0.3');
    assert(rows === want.candidates.length, `${rows} rows, the API has ${want.candidates.length}`);
    const first = await page.getAttribute('.candidate-row >> nth=0', 'data-id');
    assert(Number(first) === want.candidates[0].id, 'the first candidate differs from the API');
    const n = await frames(page);
    await page.click('.candidate-row >> nth=0');
    await waitFrame(page, n);
    await shot(page, 'candidates.png');
    return `${rows} candidates, first segment #${first}`;
  });

  await check('objects and the Algorithm 1 tree with entropy per depth', async () => {
    await page.click('.tabs button[data-tab="objects"]');
    const tree = await api('GET', '/v1/maps/office/tree');
    await page.waitForSelector('#entropy-svg', { timeout: TIMEOUT_MS });
    const nodes = await page.locator('#tree-view .tree-node').count();
    assert(nodes === tree.nodes.length, `${nodes} nodes shown, the API has ${tree.nodes.length}`);
    const dots = await page.locator('#entropy-svg circle').count();
    assert(dots === tree.mean_entropy_per_depth.length, `${dots} plot points for ${tree.mean_entropy_per_depth.length} depths`);
    const objects = await page.locator('.object-row').count();
    assert(objects > 0, 'no objects listed');
    await page.click('.object-row >> nth=0');
    await page.waitForSelector('#object-detail .bars');
    await shot(page, 'tree.png');
    return `${nodes} nodes, depth ${tree.depth}, ${objects} objects`;
  });

  await check('a deeper tree renders collapsible with its entropy plot (tree answer mocked)', async () => {
    // The server keeps a split only when both children lower the entropy, so a one-scan map's
    // tree may be just its root. This feeds the page a three-level tree over the real segments.
    const { segments } = await api('GET', '/v1/maps/office/segments?limit=8');
    const ids = segments.map((s) => s.id);
    const node = (id, parent, depth, members, children, entropy) => ({ id, parent, depth, entropy,
      members, children, leaf: children.length === 0, centroid: segments[0].probabilities });
    const nodes = [node(0, -1, 0, ids, [1, 2], 3.2), node(1, 0, 1, ids.slice(0, 4), [3, 4], 2.5),
      node(2, 0, 1, ids.slice(4), [5, 6], 2.1), node(3, 1, 2, ids.slice(0, 2), [], 1.4),
      node(4, 1, 2, ids.slice(2, 4), [], 1.1), node(5, 2, 2, ids.slice(4, 6), [], 0.9),
      node(6, 2, 2, ids.slice(6), [], 0.7)];
    const fake = { map: 'office', entropy_form: 'bernoulli', depth: 2,
      mean_entropy_per_depth: [3.2, 2.3, 1.025], nodes };
    await page.route('**/v1/maps/office/tree', (route) => route.fulfill({ json: fake }));
    try {
      await page.click('#reload-btn');
      await waitMapReady(page);
      await page.waitForFunction(() => document.querySelectorAll('#tree-view .tree-node').length === 7,
        null, { timeout: TIMEOUT_MS });
      assert(await page.locator('#tree-view details').count() === 3, 'not 3 inner nodes');
      assert(await page.locator('#entropy-svg circle').count() === 3, 'not 3 plot points');
      await page.click('#tree-collapse');
      assert(await page.locator('#tree-view details[open]').count() === 0, 'collapse all left nodes open');
      await page.click('#tree-expand');
      assert(await page.locator('#tree-view details[open]').count() === 3, 'expand all did not open all');
      const n = await frames(page);
      await page.click('#tree-view .tree-node[data-id="5"] .link');
      await waitFrame(page, n);
    } finally {
      await page.unroute('**/v1/maps/office/tree');
    }
    await page.click('#reload-btn');
    await waitMapReady(page);
    return '7 nodes, 3 depths, collapse and expand';
  });

  let trainedId = null;
  await check('training shows progress and ends with a Table II', async () => {
    // The generated scenes only train, and the prior can move, only when the map has as many
    // labelled scans as folds (2): the labels set above may all lie in one scan (the merged
    // object need not span both), so each scan still without a label gets one here, through
    // the API.
    const labelledScans = await labelEveryScan(api);
    await page.click('.tabs button[data-tab="models"]');
    await page.waitForSelector('.model-card', { timeout: TIMEOUT_MS });
    await page.fill('#train-name', 'web test');
    await page.fill('#train-seeds', '1-2');
    await page.fill('#train-folds', '2');
    await page.fill('#train-options', '{"positive_weight": 0.9}');
    // The prior of the labels needs the map's labels: without them the box is off.
    await page.uncheck('#train-use-map');
    assert(await page.isDisabled('#train-prior-scored'), 'the prior box is enabled without map labels');
    const dimmed = await page.$eval('#train-prior-scored', (e) => getComputedStyle(e.closest('label')).opacity);
    assert(Number(dimmed) < 1, `the disabled prior box's label is not dimmed (opacity ${dimmed})`);
    await page.check('#train-use-map');
    await page.check('#train-prior-scored');
    const posted = page.waitForRequest((r) => r.method() === 'POST' && r.url().endsWith('/v1/models'));
    await page.click('#train-btn');
    const sent = (await posted).postDataJSON();
    assert(sent.prior === 'scored' && JSON.stringify(sent.maps) === '["office"]',
      `the request's prior is ${sent.prior}, its maps ${JSON.stringify(sent.maps)}`);
    await page.waitForSelector('#train-job:not([hidden]) #train-progress', { timeout: TIMEOUT_MS });
    await page.waitForFunction(() => ['succeeded', 'failed'].includes(document.getElementById('train-job').dataset.state),
      null, { timeout: TRAIN_TIMEOUT_MS, polling: 250 });
    const job = await page.$eval('#train-job', (e) => ({ ...e.dataset }));
    assert(job.state === 'succeeded', `the job ${job.state}`);
    assert(/queued|running/.test(job.seen), `no progress was shown before the end (${job.seen})`);
    assert(Number(job.progress) === 1, `progress ends at ${job.progress}`);
    const labelRows = await page.locator('#train-result .label-row').count();
    const avg = await page.locator('#train-result tr.avg').count();
    assert(labelRows === 6 && avg === 1, `Table II has ${labelRows} label rows and ${avg} average rows`);
    const models = await api('GET', '/v1/models');
    trainedId = models.models.find((m) => m.name === 'web test')?.id;
    assert(trainedId, 'the server has no model "web test"');
    const detail = await api('GET', `/v1/models/${trainedId}`);
    assert(detail.training_options?.positive_weight === 0.9,
      `the options were not trained with: ${JSON.stringify(detail.training_options)}`);
    // The map's two labelled scans are the scored rows and the generated scenes only train:
    // the prior moves to the scans' label frequencies.
    const offsets = detail.log_odds_offsets;
    assert(offsets.length === 6 && offsets.every(Number.isFinite) && offsets.some((x) => x !== 0),
      `offsets: ${JSON.stringify(offsets)}`);
    await page.waitForSelector(`.model-card[data-id="${trainedId}"]`);
    await page.waitForFunction(() => document.querySelectorAll('#compare-view .compare-table tr.label-row').length === 6);
    await shot(page, 'models.png');
    return `job states seen: ${job.seen}; model #${trainedId} trained with positive_weight 0.9; ${labelledScans}`;
  });

  await check('activating a model through the page', async () => {
    assert(trainedId, 'no trained model');
    await page.click(`.model-card[data-id="${trainedId}"] .activate-btn`);
    await page.waitForSelector(`.model-card.active[data-id="${trainedId}"]`, { timeout: TIMEOUT_MS });
    const models = await api('GET', '/v1/models');
    assert(models.active === trainedId, `the active model is ${models.active}`);
    await waitMapReady(page);
    return `model #${trainedId} active`;
  });

  await check('deleting a scan (admin)', async () => {
    await page.click('.tabs button[data-tab="scans"]');
    await page.click('.scan-row >> nth=1 >> .delete-scan');
    await page.waitForFunction(() => document.querySelectorAll('.scan-row').length === 1, null, { timeout: TIMEOUT_MS });
    const scans = await api('GET', '/v1/maps/office/scans');
    assert(scans.total === 1, `the server still has ${scans.total} scans`);
    await waitMapReady(page);
    return 'scan list and server agree: 1 scan';
  });

  await check('the admin session logged no console errors', async () => {
    assert(!consoleErrors.length, consoleErrors.join(' | '));
  });
  // From here on, the role probes answer 403 by design: the browser logs those.
  watchConsole = false;

  await check('training options the page or the server refuses are named (the 422 is logged by design)', async () => {
    await page.click('.tabs button[data-tab="models"]');
    await page.waitForSelector('.model-card', { timeout: TIMEOUT_MS });
    const lastError = (pattern) => page.waitForFunction((source) => {
      const errors = document.querySelectorAll('.message.error');
      return errors.length > 0 && new RegExp(source).test(errors[errors.length - 1].textContent);
    }, pattern, { timeout: TIMEOUT_MS });
    await page.fill('#train-seeds', '1-2');
    await page.fill('#train-options', '{"positive_weight": ');
    await page.click('#train-btn');
    await lastError('training: options are not JSON');
    await page.fill('#train-options', '{"positive_weight": 0}');
    await page.click('#train-btn');
    await lastError('422.*positive_weight');
    await page.fill('#train-options', '');
    // Ranges separated by commas train one member each, and need the map's labels.
    await page.fill('#train-seeds', '1-2, 3');
    await page.uncheck('#train-use-map');
    await page.click('#train-btn');
    await lastError("one member per seed range trains on this map's labels too");
    await page.check('#train-use-map');
    const answered = page.waitForResponse((r) => r.request().method() === 'POST' && r.url().endsWith('/v1/models'));
    await page.click('#train-btn');
    const response = await answered;
    const sent = response.request().postDataJSON();
    assert(JSON.stringify(sent.member_seeds) === '["1-2","3"]' && !('synthetic_seeds' in sent),
      `the request's seeds: ${JSON.stringify(sent)}`);
    const jobId = String((await response.json()).job.id);
    await page.waitForFunction((id) => {
      const box = document.getElementById('train-job');
      return box.dataset.job === id && ['succeeded', 'failed'].includes(box.dataset.state);
    }, jobId, { timeout: TRAIN_TIMEOUT_MS, polling: 250 });
    // One labelled scan is left (one was deleted above), fewer than the two folds: the job
    // fails and the page shows why.
    const jobState = await page.$eval('#train-job', (e) => e.dataset.state);
    assert(jobState === 'failed', `the job of members on one labelled scan ${jobState}`);
    await lastError('member_seeds: each member.s generated scenes train only');
    await page.fill('#train-seeds', '1-2');
    return `bad JSON named on the page; positive_weight 0 refused by the server (422); member seeds sent, job #${jobId} ${jobState}`;
  });

  await check('a read-only token hides the editing controls', async () => {
    await useToken(page, TOKENS.read, 'read');
    await waitMapReady(page);
    await page.click('.tabs button[data-tab="segment"]');
    await page.click('.segment-row >> nth=0');
    await page.waitForSelector('#segment-panel[data-segment] .prob', { timeout: TIMEOUT_MS });
    assert(await page.isVisible('#readonly-banner'), 'no read-only banner');
    const hidden = ['#label-editor', '#upload-form', '#train-form', '.delete-scan', '.activate-btn'];
    for (const sel of hidden) {
      const visible = await page.locator(sel).evaluateAll((els) => els.some((e) => e.offsetParent !== null));
      assert(!visible, `${sel} is visible to a read token`);
    }
    assert(await page.locator('#segment-panel .prob').count() === 6, 'the probabilities are not shown');
    await shot(page, 'read-only.png');
    return `badge "${await page.textContent('#role-badge')}"`;
  });

  await check('a write token may label and upload but not train', async () => {
    await useToken(page, TOKENS.write, 'write');
    await waitMapReady(page);
    await page.click('.segment-row >> nth=0');
    await page.waitForSelector('#label-editor:not([hidden])', { timeout: TIMEOUT_MS });
    assert(await page.isVisible('#label-editor'), 'the label editor is hidden');
    await page.click('.tabs button[data-tab="scans"]');
    assert(await page.isVisible('#upload-form'), 'the upload form is hidden');
    await page.click('.tabs button[data-tab="models"]');
    assert(!(await page.isVisible('#train-form')), 'the train form is shown to a write token');
  });

  await check('an unknown token gives a clear error message', async () => {
    await useToken(page, 'not-a-token-of-this-server', 'none');
    const text = await page.locator('.message.error').last().textContent();
    assert(/unauthorized/.test(text) && /token/.test(text), `message "${text}"`);
    return `"${text.replace('×', '').trim()}"`;
  });

  await check('tablet layout: one column, nothing wider than the screen', async () => {
    await useToken(page, TOKENS.admin, 'admin');
    await page.setViewportSize({ width: 820, height: 1180 });
    await waitMapReady(page);
    await page.click('.tabs button[data-tab="segment"]');
    await page.waitForTimeout(300);
    const layout = await page.evaluate(() => {
      const v = document.querySelector('.viewer').getBoundingClientRect();
      const s = document.querySelector('.side').getBoundingClientRect();
      return { stacked: s.top >= v.bottom - 1, overflow: document.documentElement.scrollWidth - window.innerWidth };
    });
    assert(layout.stacked, 'the side panel is not below the 3D view');
    assert(layout.overflow <= 0, `the page is ${layout.overflow} px wider than the screen`);
    const stats = await canvasStats(page, null);
    assert(stats.drawnFraction > 0.03, 'the 3D view is blank at tablet width');
    await shot(page, 'tablet.png');
  });
}

main().catch((err) => {
  console.log(`FAIL setup: ${err && err.stack ? err.stack : err}`);
  const passed = results.filter((r) => r.ok).length;
  console.log(`${passed} passed, ${results.length - passed + 1} failed`);
  process.exit(1);
});
