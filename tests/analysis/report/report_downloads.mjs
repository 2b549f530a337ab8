// The static report's downloads in a real browser (ctest report_downloads, label browser):
// Debian's chromium driven by puppeteer-core (tests/browser's pinned package, run from its
// node folder). For a real OMPL 1.5.2 log and a small campaign (bench/make_campaign_logs.py:
// two versions, progress, every kind of plot), the first three links of each kind and those
// whose numbers are checked are clicked, and the file each downloads is read:
//   - the SVG parses, stands alone (SVG namespace, a <title>, a font), opened as a file of its
//     own it renders with the page's font sizes, and it has the same marks as the figure's
//     inline SVG (every element and its geometry, colours and text);
//   - the CSV parses and its numbers are the report's and the database's: box plots against
//     the summary table (median, n) and SQL (runs), bars and regression bars against SQL
//     (counts of true, means per version), the CDF's last step against the solved share.
// Prints one line per check and `N passed, N failed`; exit 77 (skip) without chromium.
//
//   node report_downloads.mjs --benchlog BIN --shared DIR --source DIR --work DIR
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => (a.startsWith('--') ? [...acc, [a.slice(2), all[i + 1]]] : acc), []));
for (const k of ['benchlog', 'shared', 'source', 'work']) if (!args[k]) { console.error(`usage: report_downloads.mjs --benchlog BIN --shared DIR --source DIR --work DIR (missing --${k})`); process.exit(2); }
fs.rmSync(args.work, { recursive: true, force: true });
fs.mkdirSync(args.work, { recursive: true });
const work = (...p) => path.join(args.work, ...p);

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed++; else failed++;
  if (!ok || process.env.VERBOSE) console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${!ok && detail ? ': ' + String(detail).slice(0, 400) : ''}`);
  return ok;
}
const run = (cmd, argv, opts = {}) => spawnSync(cmd, argv, { encoding: 'utf8', maxBuffer: 1 << 28, ...opts });
function sql(db, query) {
  const r = run('sqlite3', ['-readonly', '-csv', db, query]);
  if (r.status !== 0) throw new Error(`sqlite3: ${r.stderr}`);
  return parseCsv(r.stdout).filter((row) => row.length > 1 || row[0]);
}
const close = (a, b) => Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(a), Math.abs(b));
const label = (name) => name.replace(/^(geometric_|control_)/, '');

// RFC 4180 rows (the report's CSVs quote , " and newlines).
function parseCsv(text) {
  const rows = [];
  let row = [];
  let cell = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { cell += '"'; i++; } else if (c === '"') quoted = false; else cell += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(cell); cell = ''; } else if (c === '\n') { row.push(cell); rows.push(row); row = []; cell = ''; } else cell += c;
  }
  if (cell || row.length) { row.push(cell); rows.push(row); }
  return rows;
}
const records = (rows) => rows.slice(1).map((r) => Object.fromEntries(rows[0].map((h, i) => [h, r[i]])));

// The marks of an SVG: every element but <svg> and <style> (and the download's own <title>),
// with its geometry, colours and text.
const marksSource = `(root) => {
  const keys = ['d', 'x', 'y', 'x1', 'x2', 'y1', 'y2', 'width', 'height', 'cx', 'cy', 'r', 'fill', 'stroke', 'transform', 'stroke-dasharray'];
  const out = [];
  const walk = (e, top) => {
    for (const c of e.children) {
      const tag = c.localName;
      if (tag === 'svg') { walk(c, false); continue; }
      if (tag === 'style' || (tag === 'title' && top && e === root)) continue;
      const leaf = c.children.length === 0;
      out.push(tag + '|' + keys.map((k) => c.getAttribute(k) ?? '').join('|') + (leaf ? '|' + c.textContent : ''));
      walk(c, false);
    }
  };
  walk(root, true);
  return out;
}`;

async function downloadAll(browser, page, dir, wanted) {
  const session = await browser.target().createCDPSession();
  await session.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: dir, eventsEnabled: true });
  const names = new Map();
  const done = new Map();
  session.on('Browser.downloadWillBegin', (e) => names.set(e.guid, e.suggestedFilename));
  session.on('Browser.downloadProgress', (e) => { if (e.state === 'completed' || e.state === 'canceled') { const r = done.get(e.guid); done.set(e.guid, e.state); if (typeof r === 'function') r(e.state); } });
  const files = [];
  const links = await page.$$('a[download]');
  const taken = {};
  for (let i = 0; i < links.length; i++) {
    const name = await links[i].evaluate((a) => a.getAttribute('download'));
    const kind = name.replace(/.*-/, '');
    if (!wanted(name) && (taken[kind] ?? 0) >= 3) continue;  // the first three of each kind, and those wanted
    taken[kind] = (taken[kind] ?? 0) + 1;
    const before = new Set(names.keys());
    await links[i].click();
    const start = Date.now();
    let guid;
    while (!guid && Date.now() - start < 10000) {
      guid = [...names.keys()].find((g) => !before.has(g));
      if (!guid) await new Promise((r) => setTimeout(r, 20));
    }
    if (!guid) { files.push({ index: i, error: 'no download began' }); continue; }
    const state = done.has(guid) ? done.get(guid) : await Promise.race([new Promise((r) => done.set(guid, r)), new Promise((r) => setTimeout(() => r('timeout'), 10000))]);
    files.push({ index: i, name: names.get(guid), state, file: path.join(dir, names.get(guid)) });
  }
  await session.detach();
  return files;
}

async function checkReport(browser, name, db, html, options) {
  const dir = work(`${name}-downloads`);
  fs.mkdirSync(dir, { recursive: true });
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push('request failed: ' + r.url().slice(0, 80)));
  await page.goto('file://' + html, { waitUntil: 'load' });
  // The figure of each link: its inline SVG marks, the kind from its name, the summary table.
  const info = await page.evaluate(`(() => {
    const marks = ${marksSource};
    const links = [...document.querySelectorAll('a[download]')];
    return {
      links: links.map((a) => {
        const figure = a.closest('figure');
        return { name: a.getAttribute('download'), marks: [...figure.querySelectorAll(':scope > svg')].flatMap((s) => marks(s)) };
      }),
      summary: [...document.querySelectorAll('table.summary tr[data-planner]')].map((tr) => Object.fromEntries([...tr.attributes].map((a) => [a.name, a.value]))),
      axis: (() => { const t = document.querySelector('figure svg .axis text'); const s = t && getComputedStyle(t); return s ? [s.fontSize, s.fill, s.fontFamily] : null; })(),
    };
  })()`);
  check(`${name}: the page loads without errors or requests`, errors.length === 0, errors.join('; '));
  check(`${name}: every figure has an SVG and a CSV link`, info.links.length > 10 && info.links.length % 2 === 0, info.links.length);
  const files = await downloadAll(browser, page, dir, options.wanted);
  check(`${name}: every click downloads its file`, files.length > 0 && files.every((f) => f.state === 'completed' && f.name === info.links[f.index].name && fs.existsSync(f.file)),
    JSON.stringify(files.filter((f) => f.state !== 'completed' || f.name !== info.links[f.index].name).slice(0, 3)));
  const kinds = new Set();
  const csvs = {};
  const viewer = await browser.newPage();
  for (const f of files.filter((x) => x.state === 'completed')) {
    const link = info.links[f.index];
    const content = fs.readFileSync(f.file, 'utf8');
    kinds.add(link.name.replace(/.*-/, ''));
    if (link.name.endsWith('.svg')) {
      await viewer.goto('file://' + f.file, { waitUntil: 'load' });
      const got = await viewer.evaluate(`(() => {
        const root = document.documentElement;
        const t = document.querySelector('.axis text');
        const s = t && getComputedStyle(t);
        const box = root.getBoundingClientRect();
        return { tag: root.localName, ns: root.namespaceURI, title: root.querySelector(':scope > title')?.textContent ?? '', font: root.getAttribute('font-family') ?? '',
                 marks: (${marksSource})(root), width: box.width, height: box.height, axis: s ? [s.fontSize, s.fill, s.fontFamily] : null,
                 error: document.querySelector('parsererror')?.textContent ?? '' };
      })()`);
      check(`${link.name}: parses as a standalone SVG`, !got.error && got.tag === 'svg' && got.ns === 'http://www.w3.org/2000/svg' && got.title.length > 0 && got.font.includes('sans-serif') && got.width > 100 && got.height > 50, JSON.stringify({ ...got, marks: got.marks.length }));
      check(`${link.name}: the same marks as the page's figure`, got.marks.length > 5 && JSON.stringify(got.marks) === JSON.stringify(link.marks),
        `${got.marks.length} vs ${link.marks.length}; first difference: ${got.marks.find((m, i) => m !== link.marks[i])} | ${link.marks.find((m, i) => m !== got.marks[i])}`);
      if (got.axis && info.axis) check(`${link.name}: axis text as in the page (${got.axis[0]}, ${got.axis[1]})`, got.axis[0] === info.axis[0] && got.axis[1] === info.axis[1], JSON.stringify([got.axis, info.axis]));
    } else {
      const rows = parseCsv(content);
      check(`${link.name}: parses, every row as long as its header`, rows.length >= 2 && rows.every((r) => r.length === rows[0].length), JSON.stringify(rows.slice(0, 3)));
      csvs[link.name] = records(rows);
    }
  }
  await viewer.close();
  await page.close();
  options.numbers(csvs, info.summary);
  return kinds;
}

async function main() {
  const chromium = process.env.BENCHLOG_CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(chromium)) {
    console.log(`skip: no ${chromium} (apt-get install chromium, or set BENCHLOG_CHROMIUM)`);
    process.exit(77);
  }
  const log = path.join(args.shared, 'corpus', 'dialects', 'ompl-1.5.2.log');
  if (!fs.existsSync(log)) {
    console.log(`skip: no ${log}`);
    process.exit(77);
  }
  const merge = (db, logs) => {
    const r = run(args.benchlog, ['merge', '-q', '-d', db, ...logs]);
    if (r.status !== 0) throw new Error(`benchlog merge exit ${r.status}: ${r.stderr}`);
    return db;
  };
  const report = (db, html) => {
    const r = run(args.benchlog, ['report', db, '-o', html]);
    if (r.status !== 0) throw new Error(`benchlog report exit ${r.status}: ${r.stderr}`);
    return html;
  };
  const ompl = merge(work('ompl.db'), [log]);
  const logs = work('campaign-logs');
  run('/usr/bin/python3', [path.join(args.source, 'bench', 'make_campaign_logs.py'), logs, '--runs', '6', '--planners', '3']);
  const campaign = merge(work('campaign.db'), fs.readdirSync(logs).map((f) => path.join(logs, f)));

  const browser = await puppeteer.launch({
    executablePath: chromium, headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', `--user-data-dir=${work('profile')}`],
  });
  try {
    const kinds = new Set();
    // OMPL 1.5.2: every link.
    const k1 = await checkReport(browser, 'ompl-1.5.2', ompl, report(ompl, work('ompl.html')), {
      wanted: (n) => /-(time-box|time-cdf|solved-bars)\.csv$/.test(n),
      numbers: (csvs, summary) => {
        const runs = Object.fromEntries(sql(ompl, 'SELECT p.name, count(*), sum(r.solved) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id GROUP BY p.name').map(([n, c, s]) => [label(n), [Number(c), Number(s)]]));
        const box = Object.entries(csvs).find(([n]) => n.endsWith('-time-box.csv'))?.[1] ?? [];
        for (const s of summary) {
          const rows = box.filter((r) => r.planner === s['data-planner']);
          const stat = (k) => Number(rows.find((r) => r.statistic === k)?.value);
          check(`time box CSV of ${s['data-planner']}: runs as SQL, values and median as the summary table`, stat('runs') === runs[s['data-planner']][0] && stat('values') === Number(s['data-time-n']) && close(stat('median'), Number(s['data-time-median'])),
            JSON.stringify([rows, s]));
        }
        const cdf = Object.entries(csvs).find(([n]) => n.endsWith('-time-cdf.csv'))?.[1] ?? [];
        for (const s of summary) {
          const last = cdf.filter((r) => r.planner === s['data-planner']).at(-1);
          check(`CDF CSV of ${s['data-planner']}: its last step is the solved share`, last && close(Number(last['share of runs']), Number(s['data-solved']) / Number(s['data-runs'])), JSON.stringify([last, s['data-solved']]));
        }
        const bars = Object.entries(csvs).find(([n]) => n.endsWith('-solved-bars.csv'))?.[1] ?? [];
        check('solved bars CSV: true and values per planner as SQL', bars.length === Object.keys(runs).length && bars.every((r) => Number(r.true) === runs[r.planner][1] && Number(r.values) === runs[r.planner][0]), JSON.stringify([bars, runs]));
        const progress = Object.entries(csvs).filter(([n]) => n.endsWith('-progress.csv'));
        check('progress CSVs have bins with runs and means', progress.length > 0 && progress.every(([, rows]) => rows.length > 0 && rows.every((r) => Number(r.runs) > 0 && Number.isFinite(Number(r[Object.keys(r)[4]])))), progress.length);
      },
    });
    k1.forEach((k) => kinds.add(k));
    // The campaign: every time regression CSV.
    const k2 = await checkReport(browser, 'campaign', campaign, report(campaign, work('campaign.html')), {
      wanted: (n) => n.endsWith('-time-regression.csv'),
      numbers: (csvs) => {
        const sqlMeans = Object.fromEntries(sql(campaign, "SELECT e.name || ' ' || e.density, p.name, e.version, count(r.time), printf('%.17g', avg(r.time)) FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id GROUP BY 1, 2, 3")
          .map(([x, p, v, n, m]) => [`${x}|${label(p)}|${v}`, [Number(n), Number(m)]]));
        const regressions = Object.entries(csvs).filter(([n]) => n.endsWith('-time-regression.csv'));
        check('campaign: time regression CSVs downloaded', regressions.length > 0, regressions.length);
        for (const [n, rows] of regressions) {
          const m = n.match(/^(.*)_density_([0-9.]+)_-time-regression\.csv$/);
          const bad = rows.filter((r) => { const want = m && sqlMeans[`${m[1]} ${m[2]}|${r.planner}|${r.version}`]; return !want || want[0] !== Number(r['runs with a value']) || !close(want[1], Number(r['mean time'])); });
          check(`${n}: mean time per planner and version as SQL`, m && rows.length > 0 && bad.length === 0, JSON.stringify(bad.slice(0, 2)));
        }
      },
    });
    k2.forEach((k) => kinds.add(k));
    for (const k of ['cdf.svg', 'cdf.csv', 'box.svg', 'box.csv', 'bars.svg', 'bars.csv', 'progress.svg', 'progress.csv', 'regression.svg', 'regression.csv']) {
      check(`a ${k} download was checked`, kinds.has(k), [...kinds].join(' '));
    }
  } finally {
    await browser.close();
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => { console.error(e.stack); process.exit(1); });
