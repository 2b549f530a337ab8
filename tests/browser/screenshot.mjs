// Makes docs/serve-screenshot.png: the corpus database in `benchlog serve`, 1280 px wide, taken
// by headless chromium, then reduced to a 64-colour palette (Debian's python3-pil) to keep it small.
//   node tests/browser/screenshot.mjs BENCHLOG SHARED_DIR OUT.png   (from a folder with node_modules)
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const [benchlog, shared, out] = process.argv.slice(2);
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'benchlog-shot-'));
const corpus = path.join(shared, 'corpus', 'public');
const db = path.join(dir, 'corpus.db');
execFileSync(benchlog, ['merge', '-q', '-d', db, ...fs.readdirSync(corpus).filter((f) => f.endsWith('.log')).map((f) => path.join(corpus, f))]);
const server = spawn(benchlog, ['serve', db, '--port', '0'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => server.stdout.on('data', (d) => { const m = /http:\/\/\S+/.exec(String(d)); if (m) resolve(m[0]); }));
const browser = await puppeteer.launch({ executablePath: '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run', `--user-data-dir=${path.join(dir, 'profile')}`] });
const page = await browser.newPage();
await page.setViewport({ width: 1280, height: 820 });
await page.goto(new URL('?problem=Start1_Pick1&attribute=time', url).href, { waitUntil: 'networkidle0' });
await page.screenshot({ path: path.join(dir, 'full.png') });
await browser.close();
server.kill('SIGTERM');
execFileSync('/usr/bin/python3', ['-c', `from PIL import Image
Image.open(${JSON.stringify(path.join(dir, 'full.png'))}).convert('RGB').quantize(colors=64, method=Image.Quantize.MEDIANCUT).save(${JSON.stringify(out)}, optimize=True)`]);
fs.rmSync(dir, { recursive: true, force: true });
console.log(`${out}: ${fs.statSync(out).size} bytes`);
