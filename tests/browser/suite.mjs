// Browser suite for `benchlog serve` (ctest label `browser`): Debian's chromium
// driven by puppeteer-core (pinned in package-lock.json; it never downloads a
// browser). One browser for every check, one server per database:
//   - a generated campaign (5 problems, 2 versions, experiment and planner
//     parameters, progress): every widget changes the plot it should, checked
//     on the SVG's data- markers; every download valid; the state survives a
//     reload; uploads of logs are shown; an oversized upload is refused with the
//     server's message; hostile names stay text;
//   - the public corpus merged into one database, and fixtures/db's databases:
//     every tab renders without an error;
//   - a PostgreSQL cluster of its own (skipped with a message without server
//     binaries): the page works, and runs merged while it serves appear.
// Prints one line per check and `N passed, N failed`.
//
//   node suite.mjs --benchlog BIN --source DIR --shared DIR --work DIR
import { execFileSync, spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []));
for (const k of ['benchlog', 'source', 'shared', 'work']) if (!args[k]) { console.error(`usage: suite.mjs --benchlog BIN --source DIR --shared DIR --work DIR (missing --${k})`); process.exit(2); }
const only = args.only || '';
const UPLOAD_LIMIT = 1 << 20;
fs.rmSync(args.work, { recursive: true, force: true });
fs.mkdirSync(args.work, { recursive: true });
const work = (...p) => path.join(args.work, ...p);

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${!ok && detail ? ': ' + String(detail).slice(0, 400) : ''}`);
  return ok;
}
const run = (cmd, argv, opts = {}) => spawnSync(cmd, argv, { encoding: 'utf8', maxBuffer: 1 << 28, ...opts });

// --- databases ----------------------------------------------------------------
function merge(db, logs) {
  const r = run(args.benchlog, ['merge', '-q', '-d', db, ...logs]);
  if (r.status !== 0 && r.status !== 1) throw new Error(`benchlog merge exit ${r.status}: ${r.stderr}`);
  return db;
}
function campaign() {
  const dir = work('campaign-logs');
  execFileSync('/usr/bin/python3', [path.join(args.source, 'bench', 'make_campaign_logs.py'), dir, '--runs', '12', '--planners', '4']);
  return merge(work('campaign.db'), fs.readdirSync(dir).map((f) => path.join(dir, f)));
}
function corpus() {
  const dir = path.join(args.shared, 'corpus', 'public');
  return merge(work('corpus.db'), fs.readdirSync(dir).filter((f) => f.endsWith('.log')).map((f) => path.join(dir, f)));
}
function fixtures() {
  const dir = path.join(args.source, 'fixtures', 'db');
  return fs.readdirSync(dir).filter((f) => f.endsWith('.sql')).map((f) => {
    const db = work(f.replace(/\.sql$/, '.db'));
    // No journal, no fsync: a scratch copy (with them, loading takes seconds on a busy disk).
    execFileSync('sqlite3', [db], { input: Buffer.concat([Buffer.from('PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF;\n'), fs.readFileSync(path.join(dir, f))]) });
    return db;
  });
}
function sqlite(db, sql) {
  return run('sqlite3', ['-readonly', '-csv', db, sql]).stdout;
}

// --- servers --------------------------------------------------------------------
function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
  });
}
// SIGTERM, without waiting: the server ends when the browser's idle keep-alive connections time
// out (5 s); main() waits for every server before it reports.
const exits = [];
function stopping(proc) {
  exits.push(new Promise((r) => { if (proc.exitCode !== null) r(); else proc.once('exit', r); }));
  proc.kill('SIGTERM');
}
async function serve(db, extra = []) {
  const port = await freePort();
  const log = fs.openSync(work(`server-${port}.log`), 'w');
  const proc = spawn(args.benchlog, ['serve', db, '--port', String(port), '--upload-limit', String(UPLOAD_LIMIT), ...extra], { stdio: ['ignore', log, log] });
  const url = `http://127.0.0.1:${port}/`;
  const deadline = Date.now() + 20000;
  while (Date.now() < deadline) {
    if (proc.exitCode !== null) throw new Error(`benchlog serve exited ${proc.exitCode}: ${fs.readFileSync(work(`server-${port}.log`), 'utf8')}`);
    try { if ((await fetch(url)).ok) return { url, proc, port, stop: () => stopping(proc) }; } catch (_) { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 50));
  }
  proc.kill('SIGKILL');
  throw new Error('benchlog serve did not answer within 20 s');
}

// --- the page ---------------------------------------------------------------------
let browser;
const pageErrors = [];
async function open(url) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  page.on('pageerror', (e) => pageErrors.push(e.message));
  // A 4xx of the API is an answer the page shows (checked where it matters); a 5xx is a server fault.
  page.on('console', (m) => { if (m.type() === 'error' && !/^Failed to load resource: the server responded with a status of 4\d\d/.test(m.text())) pageErrors.push(m.text()); });
  page.on('response', (r) => { if (r.status() >= 500) pageErrors.push(`HTTP ${r.status()} for ${r.url()}`); });
  if (url === 'about:blank') return page;
  await page.goto(url, { waitUntil: 'load' });
  await settled(page, 0);
  return page;
}
async function generation(page) { return Number(await page.evaluate(() => document.body.dataset.generation || 0)); }
async function settled(page, before) {
  await page.waitForFunction((b) => Number(document.body.dataset.generation) > b && document.body.dataset.busy === '0', { timeout: 20000, polling: 'mutation' }, before);
}
// Runs an action in the page and waits for the plot (or table) it causes.
async function act(page, fn) {
  const before = await generation(page);
  await fn();
  await settled(page, before);
  return snapshot(page);
}
async function snapshot(page) {
  return page.evaluate(() => {
    const svg = document.querySelector('#plot svg');
    const count = (sel) => (svg ? svg.querySelectorAll(sel).length : 0);
    const values = (sel, attr) => (svg ? [...new Set([...svg.querySelectorAll(sel)].map((e) => e.getAttribute(attr)))].sort() : []);
    return {
      svg: svg ? svg.outerHTML : '',
      kind: svg && svg.getAttribute('data-kind'),
      attribute: svg && svg.getAttribute('data-attribute'),
      planners: svg && (svg.getAttribute('data-planners') || '').split(',').filter(Boolean).sort(),
      boxes: values('g.box', 'data-planner'),
      cdf: values('path.cdf', 'data-planner'),
      bars: count('rect.bar'), barLabels: values('rect.bar', 'data-label'), versions: values('rect.bar[data-version]', 'data-version'),
      ci: count('line.ci'), mean: count('path.mean'), band: count('path.band'), points: count('circle.point'), counts: count('rect.count'),
      panels: values('g.panel', 'data-value'),
      error: document.getElementById('error').hidden ? '' : document.getElementById('error').textContent,
      table: document.getElementById('table').textContent,
      tableCells: document.querySelectorAll('#table td').length,
      missingCells: document.querySelectorAll('#missing td').length,
      url: location.search,
    };
  });
}
async function select(page, id, value) {
  if ((await page.$eval('#' + id, (e) => e.value)) === value) return snapshot(page);
  return act(page, () => page.select('#' + id, value));
}
async function reloaded(page) {
  await page.reload({ waitUntil: 'load' });
  await settled(page, 0);
  return snapshot(page);
}
const click = (page, selector) => act(page, () => page.click(selector));
async function options(page, id) { return page.$$eval(`#${id} option`, (os) => os.map((o) => o.value)); }
const differs = (a, b) => a.svg !== b.svg;

// --- checks on the generated campaign -------------------------------------------------
async function widgets(page, server, db) {
  const info = await (await fetch(server.url + 'api/info')).json();
  let s = await snapshot(page);
  check('campaign: first view is the performance box plot of time', s.kind === 'performance' && s.attribute === 'time' && s.boxes.length === info.planners.length, JSON.stringify([s.kind, s.attribute, s.boxes, s.error]));
  check('campaign: one option per problem', (await options(page, 'w-problem')).length === info.problems.length);
  check('campaign: one checkbox per planner', (await page.$$('#w-planner-list input')).length === info.planners.length);
  check('campaign: a missing-data table under the plot', s.missingCells > 0);
  const unlabelled = await page.evaluate(() => [...document.querySelectorAll('select, input, button')]
    .filter((e) => !(e.labels && e.labels.length) && !e.getAttribute('aria-label') && !e.textContent.trim()).map((e) => e.id || e.outerHTML.slice(0, 60)));
  check('accessibility: every control has a label', unlabelled.length === 0, unlabelled.join(', '));
  const wide = await page.evaluate(() => document.documentElement.scrollWidth);
  check('readable at 1280 px: no horizontal scrolling', wide <= 1280, `${wide} px wide`);

  // Planners: unchecking one removes its box.
  const first = info.planners[0].label;
  let t = await click(page, '#w-planner-0');
  check('planners: unchecking one removes its box', !t.boxes.includes(first) && t.boxes.length === info.planners.length - 1 && !t.planners.includes(first), JSON.stringify(t.boxes));
  check('planners: the URL holds them', /planners=/.test(t.url), t.url);
  t = await click(page, '#w-planner-0');

  // Attributes: an enum gives labelled stacked bars, a boolean its shares, each attribute its own plot.
  const enumAttr = info.attributes.find((a) => a.kind === 'enum');
  t = await select(page, 'w-attribute', enumAttr.name);
  check(`attribute: ${enumAttr.name} (enum) is stacked bars with its labels`, t.attribute === enumAttr.name && t.bars > 0 && t.barLabels.some((l) => Object.values(enumAttr.labels || {}).includes(l)), JSON.stringify([t.attribute, t.barLabels, t.error]));
  const boolAttr = info.attributes.find((a) => a.kind === 'boolean');
  t = await select(page, 'w-attribute', boolAttr.name);
  check(`attribute: ${boolAttr.name} (boolean) is drawn as shares`, t.attribute === boolAttr.name && differs(t, s) && !t.error, t.error);
  t = await select(page, 'w-attribute', 'time');

  // Problem and version.
  const problems = await options(page, 'w-problem');
  let u = await select(page, 'w-problem', problems[1]);
  check('problem: another problem, another plot', differs(u, t) && u.url.includes('problem='), u.error);
  const versions = await options(page, 'w-version');
  check('version: one option per version of the problem', versions.length === 2, versions.join());
  let v = await select(page, 'w-version', versions[0]);
  check('version: another version, another plot', differs(v, u), v.error);

  // Experiment parameter: a value, "all (separate)" as panels, back to aggregate.
  const eid = await page.$eval('#w-eparams select', (e) => e.id);
  const evalues = (await options(page, eid)).filter((x) => !x.startsWith('*'));
  let w = await select(page, eid, evalues[0]);
  check('experiment parameter: one value changes the plot', differs(w, v) && !w.error, w.error);
  w = await select(page, eid, '*separate');
  check('experiment parameter: "all (separate)" draws one panel per value', w.panels.length === evalues.length, JSON.stringify([w.panels, w.error]));
  for (const tab of ['cdf', 'progress']) {
    const x = await click(page, '#tab-' + tab);
    check(`experiment parameter: "all (separate)" drawn in ${tab} too`, x.panels.length === evalues.length, JSON.stringify([x.panels, x.error]));
  }
  await click(page, '#tab-performance');
  w = await select(page, eid, '*aggregate');

  // Planner parameter.
  const pid = await page.$eval('#w-pparams select', (e) => e.id);
  const pvalues = (await options(page, pid)).filter((x) => !x.startsWith('*'));
  let x = await select(page, pid, pvalues[1]);
  check('planner parameter: one value keeps only its planners', x.boxes.length >= 1 && x.boxes.length < info.planners.length, JSON.stringify([x.boxes, x.error]));
  x = await select(page, pid, '*separate');
  check('planner parameter: "all (separate)" draws panels', x.panels.length === pvalues.length, JSON.stringify(x.panels));
  x = await select(page, pid, '*aggregate');

  // Options (on time: other attributes of this campaign have no outliers).
  x = await select(page, 'w-attribute', 'time');
  let y = await click(page, '#w-log');
  check('log scale changes the plot', differs(y, x) && /log=1/.test(y.url), y.error);
  y = await click(page, '#w-log');
  y = await click(page, '#w-outliers');
  check('hide outliers changes the plot', differs(y, x) && /outliers=0/.test(y.url), JSON.stringify([x.url, y.url, y.error]));
  y = await click(page, '#w-outliers');

  // Tabs.
  let z = await click(page, '#tab-cdf');
  check('CDF: one curve per planner', z.kind === 'cdf' && z.cdf.length === info.planners.length, JSON.stringify([z.kind, z.cdf, z.error]));
  z = await click(page, '#tab-simplification');
  check('simplification: before and after in one plot', z.kind === 'simplification' && !z.error && z.svg.length > 500, z.error);
  z = await click(page, '#tab-progress');
  check('progress: mean, 95 % band, points, counts', z.kind === 'progress' && z.mean > 0 && z.band > 0 && z.points > 0 && z.counts > 0, JSON.stringify([z.mean, z.band, z.points, z.counts, z.error]));
  const opaque = await act(page, () => page.$eval('#w-opacity', (e) => { e.value = '0.6'; e.dispatchEvent(new Event('change')); }));
  check('progress: the opacity of the measurements is settable', /opacity=0.6/.test(opaque.url) && differs(opaque, z) && opaque.points === z.points, opaque.url);
  const nopoints = await click(page, '#w-points');
  check('progress: measurements can be hidden', nopoints.points === 0 && nopoints.mean > 0 && /points=0/.test(nopoints.url), JSON.stringify([nopoints.points, nopoints.url]));
  await click(page, '#w-points');
  z = await click(page, '#tab-regression');
  check('regression: bars per version with intervals', z.kind === 'regression' && z.versions.length === 2 && z.ci > 0, JSON.stringify([z.versions, z.ci, z.error]));
  z = await click(page, '#w-rversion-0');
  check('regression: unchecking a version removes its bars', z.versions.length === 1 && /versions=/.test(z.url), JSON.stringify(z.versions));
  z = await click(page, '#w-rversion-0');
  z = await click(page, '#tab-compare');
  check('compare: the verdict table is shown', z.tableCells > 0 && !z.error, z.error || z.table.slice(0, 200));
  const base = await options(page, 'w-baseline');
  const byParam = base.find((o) => o.startsWith('density:'));
  const z2 = await select(page, 'w-baseline', byParam);
  const z3 = await select(page, 'w-candidate', base.filter((o) => o.startsWith('density:') && o !== byParam)[0]);
  check('compare: by a parameter value instead of a version', z3.tableCells > 0 && z3.table !== z.table && !z3.error, z3.error || z2.error);
  z = await click(page, '#tab-summary');
  check('summary: the report\'s summary table', z.tableCells > 0 && !z.error, z.error);
  z = await click(page, '#tab-info');
  check('database info: experiments, hosts, CPU, planners', info.experiments.every((e) => z.table.includes(e.hostname)) && info.planners.every((p) => z.table.includes(p.label)) && z.table.includes('Architecture'), z.table.slice(0, 200));
  await click(page, '#tab-performance');
  return info;
}

async function downloads(page, server, db, info) {
  // Fixed, known state: time of the first problem, two planners.
  const planners = info.planners.slice(0, 2).map((p) => p.label);
  const problem = info.problems[0].label;
  const q = new URLSearchParams({ problem, attribute: 'time', planners: planners.join(','), width: '5', height: '3', font: '9' });
  await page.goto(server.url + '?' + q, { waitUntil: 'load' });
  await settled(page, 0);
  const links = await page.$$eval('#downloads a', (as) => Object.fromEntries(as.map((a) => [a.textContent.toLowerCase(), a.href])));
  check('downloads: SVG, PDF, PNG and CSV links', ['svg', 'pdf', 'png', 'csv'].every((f) => links[f]), JSON.stringify(links));
  const svg = await page.evaluate(async (href) => {
    const text = await (await fetch(href)).text();
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    return { ok: !doc.querySelector('parsererror') && doc.documentElement.localName === 'svg', kind: doc.documentElement.getAttribute('data-kind') };
  }, links.svg);
  check('downloads: the SVG parses', svg.ok && svg.kind === 'performance', JSON.stringify(svg));
  const pdf = work('plot.pdf');
  fs.writeFileSync(pdf, Buffer.from(await (await fetch(links.pdf)).arrayBuffer()));
  const pinfo = run('pdfinfo', [pdf]);
  const size = /Page size:\s+([\d.]+) x ([\d.]+) pts/.exec(pinfo.stdout);
  check('downloads: pdfinfo reads the PDF', pinfo.status === 0 && size, pinfo.stderr);
  check('downloads: the PDF is 5 x 3 inches as asked', size && Math.abs(size[1] - 360) < 1 && Math.abs(size[2] - 216) < 1, size && size[0]);
  const fonts = run('pdffonts', [pdf]).stdout.split('\n').slice(2).filter(Boolean);
  check('downloads: the PDF has fonts, all embedded', fonts.length > 0 && fonts.every((l) => / yes +(yes|no) +(yes|no) /.test(l.slice(l.indexOf(' ')))), fonts.join(' | '));
  const png = await page.evaluate(async (href) => {
    const b = await (await fetch(href)).blob();
    const img = await createImageBitmap(b);
    return { type: b.type, width: img.width, height: img.height };
  }, links.png).catch((e) => ({ error: String(e) }));
  check('downloads: the PNG decodes', png.width > 100 && png.height > 50, JSON.stringify(png));
  // CSV: exactly the runs of the plot, as the database has them (run id, planner, value).
  const csv = await (await fetch(links.csv)).text();
  const lines = csv.trim().split(/\r?\n/);
  const header = lines[0].split(',');
  const [pi, ri, vi] = [header.findIndex((h) => /planner/i.test(h)), header.indexOf('runid'), header.indexOf('time')];
  const got = lines.slice(1).map((l) => l.split(',')).map((c) => [Number(c[ri]), c[pi].replace(/"/g, ''), Number(c[vi])]).sort((a, b) => a[0] - b[0]);
  const version = info.versions[info.versions.length - 1];
  const ids = info.problems[0].experiment_ids.filter((id) => info.experiments.find((e) => e.id === id).version === version);
  const configs = new Map(info.planners.slice(0, 2).flatMap((p) => p.config_ids.map((c) => [String(c), p.label])));
  const want = sqlite(db, `SELECT id, plannerid, time FROM runs WHERE experimentid IN (${ids.join(',')}) AND plannerid IN (${[...configs.keys()].join(',')}) AND time IS NOT NULL ORDER BY id`)
    .trim().split('\n').map((l) => l.split(',')).map(([id, p, t]) => [Number(id), configs.get(p), Number(t)]);
  const same = (a, b) => a[0] === b[0] && a[1] === b[1] && Math.abs(a[2] - b[2]) <= 1e-12 * Math.max(1, Math.abs(b[2]));
  const firstDiff = got.findIndex((g, i) => !want[i] || !same(g, want[i]));
  check('downloads: the CSV is the database\'s runs of the plot (id, planner, value)', pi >= 0 && ri >= 0 && vi >= 0 && got.length === want.length && want.length > 0 && firstDiff < 0,
    `header ${lines[0]}; ${got.length} rows vs ${want.length} in the database; first difference ${JSON.stringify(got[firstDiff])} vs ${JSON.stringify(want[firstDiff])}`);
}

async function reload(page, server) {
  await page.goto(server.url, { waitUntil: 'load' });
  await settled(page, 0);
  const problems = await options(page, 'w-problem');
  await select(page, 'w-problem', problems[2]);
  await click(page, '#tab-cdf');
  await click(page, '#w-planner-1');
  const eid = await page.$eval('#w-eparams select', (e) => e.id);
  await select(page, eid, '*separate');
  const before = await click(page, '#w-log');
  const url = page.url();
  await page.reload({ waitUntil: 'load' });
  await settled(page, 0);
  const after = await snapshot(page);
  check('reload: the same plot from the URL', after.svg === before.svg && after.kind === 'cdf', `${url} -> ${page.url()}`);
  const widgetsNow = await page.evaluate(() => [document.getElementById('w-problem').value, document.getElementById('w-log').checked,
    document.getElementById('w-planner-1').checked, document.querySelector('#w-eparams select').value, document.querySelector('[role=tab][aria-selected=true]').id]);
  check('reload: the widgets show the state', JSON.stringify(widgetsNow) === JSON.stringify([problems[2], true, false, '*separate', 'tab-cdf']), JSON.stringify(widgetsNow));
  const stale = await open(server.url + '?problem=no+such+problem&attribute=no_such_attribute&planners=nobody&e.density=42');
  const st = await snapshot(stale);
  check('a link with values the database does not have: defaults, no error', st.kind === 'performance' && st.attribute === 'time' && !st.error && /problem=bookshelf/.test(st.url), JSON.stringify([st.url, st.error]));
  await stale.close();
  const other = await open(url);
  const shared = await snapshot(other);
  check('a shared link shows the same view in a new tab', shared.svg === before.svg);
  await other.close();
}

function hostileLog(file, experiment, planner, runs) {
  const lines = ['OMPL version 1.6.0', `Experiment ${experiment}`, '0 experiment properties', 'Running on uploader', 'Starting at 2026-12-01 10:00:00',
    '<<<|', 'setup', '|>>>', '<<<|', 'cpu', '|>>>', '1 is the random seed', '5 seconds per run', '4096 MB per run', `${runs} runs per planner`,
    '1.0 seconds spent to collect the data', '0 enum types', '1 planners', planner, '0 common properties', '2 properties for each run', 'solved BOOLEAN', 'time REAL', `${runs} runs`];
  for (let i = 0; i < runs; i++) lines.push(`1; ${(0.1 + i / 10).toFixed(2)}; `);
  lines.push('.');
  fs.writeFileSync(file, lines.join('\n') + '\n');
  return file;
}

async function uploads(page, server) {
  await page.goto(server.url, { waitUntil: 'load' });
  await settled(page, 0);
  const a = hostileLog(work('up-a.log'), 'uploaded <script>window.pwned=1</script>', 'geometric_"><svg onload=window.pwned=2>', 5);
  const b = hostileLog(work('up-b.log'), "uploaded '; DROP TABLE runs; --", 'geometric_RRT', 7);
  const input = await page.$('#u-files');
  await input.uploadFile(a, b);
  const s = await act(page, () => page.click('#u-submit'));
  const opts = await page.$$eval('#w-problem option', (os) => os.map((o) => o.textContent));
  check('upload: two logs, their problems in the page', opts.some((o) => o.includes('<script>window.pwned=1</script>')) && opts.some((o) => o.includes('DROP TABLE')), opts.join(' | '));
  check('upload: the URL holds the upload', /[?&]db=/.test(s.url), s.url);
  check('upload: its plot is drawn', s.kind === 'performance' && !s.error, s.error);
  check('upload: hostile names stay text', (await page.evaluate(() => window.pwned)) === undefined && (await page.$$eval('#w-planner-list label', (ls) => ls.some((l) => l.textContent.includes('<svg onload')))));
  const again = await reloaded(page);
  check('upload: a reload shows it again', again.svg === s.svg);
  // Oversized: the server's own 413 message is shown.
  const big = work('big.log');
  fs.writeFileSync(big, Buffer.alloc(UPLOAD_LIMIT + 4096, 'x'));
  const direct = await fetch(server.url + 'api/upload', { method: 'POST', body: (() => { const f = new FormData(); f.append('files', new Blob([fs.readFileSync(big)]), 'big.log'); return f; })() });
  const message = (await direct.json().catch(() => ({}))).error || '';
  check('oversized upload: HTTP 413 with a message naming the limit', direct.status === 413 && /\d/.test(message), `${direct.status} ${message}`);
  await (await page.$('#u-files')).uploadFile(big);   // a new handle: the page was reloaded
  await act(page, () => page.click('#u-submit'));
  const status = await page.$eval('#u-status', (e) => [e.textContent, e.dataset.error]);
  check('oversized upload: the page shows the server\'s message', status[1] === '1' && message && status[0].includes(message), JSON.stringify(status));
  const back = await click(page, '#u-reset');
  const backOpts = await page.$$eval('#w-problem option', (os) => os.map((o) => o.textContent));
  check('upload: "back to the served database" leaves the upload', !/[?&]db=/.test(back.url) && !backOpts.some((o) => o.includes('uploaded')) && back.kind === 'performance', back.url);
  const limitText = await page.$eval('#u-limit', (e) => e.textContent);
  check('upload: the page shows the size limit', limitText.includes(String(UPLOAD_LIMIT)), limitText);
}

// Every tab of a database renders without an error.
async function everyTab(name, server, reuse) {
  // A page of its own, or one navigated from database to database (a new page costs seconds
  // of renderer start on a loaded machine).
  const page = reuse || await open(server.url);
  if (reuse) { await page.goto(server.url, { waitUntil: 'load' }); await settled(page, 0); }
  const bad = [];
  const notes = [];
  for (const tab of ['performance', 'cdf', 'simplification', 'progress', 'regression', 'compare', 'summary', 'info']) {
    const s = await click(page, '#tab-' + tab);
    const empty = ['performance', 'cdf', 'regression'].includes(tab) ? !s.svg : false;
    if ((s.error && !/no |not |nothing|needs|only/i.test(s.error)) || empty) bad.push(`${tab}: ${s.error || 'no plot'}`);
    else if (s.error) notes.push(`${tab}: ${s.error}`);
  }
  check(`${name}: every tab renders`, bad.length === 0, bad.join('; '));
  if (notes.length) console.log(`     ${name}: tabs that explain why they draw nothing: ${notes.join('; ')}`);
  if (!reuse) await page.close();
}

async function postgres(server0) {
  const state = work('pg.state');
  const cluster = path.join(args.source, 'tests', 'database', 'postgres', 'cluster.sh');
  const r = run('sh', [cluster, 'start', state]);
  if (r.status === 77) { console.log('skip postgres: no PostgreSQL server binaries (' + r.stderr.trim() + ')'); return; }
  if (!check('postgres: cluster started', r.status === 0, r.stderr)) return;
  try {
    const [dir, user] = fs.readFileSync(state, 'utf8').trim().split('\n');
    const uri = `postgresql:///postgres?host=${dir}&port=5432&user=${user}`;
    const logs = work('campaign-logs');
    const files = fs.readdirSync(logs).map((f) => path.join(logs, f));
    merge(uri, files.slice(0, 4));
    const server = await serve(uri);
    try {
      const page = await open(server.url);
      const s = await snapshot(page);
      check('postgres: the page draws the live database', s.kind === 'performance' && s.boxes.length > 0 && !s.error, s.error);
      const before = (await page.$$('#w-problem option')).length;
      const merged = run(args.benchlog, ['merge', '-d', uri, ...files.slice(4, 12)]);
      // The server looks for new rows at most once a second (docs/serve-api.md): reload
      // until they show, for up to 5 s.
      let after = before;
      for (const started = Date.now(); after <= before && Date.now() - started < 5000;) {
        await new Promise((resolve) => setTimeout(resolve, 300));
        await reloaded(page);
        after = (await page.$$('#w-problem option')).length;
      }
      check('postgres: runs merged while serving appear without a restart', after > before, `${before} -> ${after} problems; merge exit ${merged.status}: ${merged.stderr.trim()}`);
      await page.close();
      await everyTab('postgres', server);
    } finally { await server.stop(); }
  } finally { run('sh', [cluster, 'stop', state]); }
}

async function main() {
  const chromium = process.env.BENCHLOG_CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(chromium)) {
    console.log(`skip: no ${chromium} (apt-get install chromium, or set BENCHLOG_CHROMIUM)`);
    process.exit(77);
  }
  browser = await puppeteer.launch({
    executablePath: chromium, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', `--user-data-dir=${work('profile')}`],
  });
  // Each part on its own: one that throws is a failure, the others still run.
  const part = async (name, fn) => {
    if (only && only !== name) return;
    const t = Date.now();
    try { await fn(); } catch (e) { check(`${name}: ran to the end`, false, e.stack); }
    console.log(`     (${name}: ${((Date.now() - t) / 1000).toFixed(1)} s)`);
  };
  try {
    const db = campaign();
    const server = await serve(db);
    const page = async (fn) => { const p = await open(server.url); try { await fn(p); } finally { await p.close(); } };
    const info = await (await fetch(server.url + 'api/info')).json();
    try {
      await part('widgets', () => page((p) => widgets(p, server, db)));
      await part('downloads', () => page((p) => downloads(p, server, db, info)));
      await part('reload', () => page((p) => reload(p, server)));
      await part('uploads', () => page((p) => uploads(p, server)));
    } finally { await server.stop(); }
    await part('corpus', async () => { const s = await serve(corpus()); try { await everyTab('corpus', s); } finally { await s.stop(); } });
    await part('fixtures', async () => {
      const shared = await open('about:blank');
      for (const f of fixtures()) {
        // A database of a layout benchlog serve does not read must be refused at start with a clear message.
        let s;
        try { s = await serve(f); } catch (e) {
          check(`${path.basename(f)}: served, or refused at start with a clear message`, /exited 1: .*error: .{10,}/.test(e.message), e.message);
          continue;
        }
        try { await everyTab(path.basename(f), s, shared); } finally { await s.stop(); }
      }
      await shared.close();
    });
    await part('postgres', () => postgres());
  } catch (e) {
    check('suite ran to the end', false, e.stack);
  } finally {
    await browser.close();
    await Promise.all(exits);
  }
  check('no JavaScript error in any page', pageErrors.length === 0, [...new Set(pageErrors)].join(' | '));
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}
main();
