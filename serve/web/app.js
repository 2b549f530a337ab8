// benchlog serve: the page. Every widget is built from /api/info; the whole view
// lives in the page's query string (the API's STATE keys, plus `tab`), so a
// reload or a shared link shows the same plot. No framework, nothing fetched
// from anywhere but this server. Values from the database only ever reach the
// document as text (textContent, option.text, attribute values); plots and
// tables from the server are parsed and copied through an allow-list.
'use strict';
(() => {
  const TABS = [
    { id: 'performance', title: 'Overall performance', plot: true },
    { id: 'cdf', title: 'CDF', plot: true },
    { id: 'simplification', title: 'Before/after simplification', plot: true },
    { id: 'progress', title: 'Progress', plot: true },
    { id: 'regression', title: 'Regression', plot: true },
    { id: 'compare', title: 'Compare', table: true },
    { id: 'summary', title: 'Summary', table: true },
    { id: 'info', title: 'Database info' },
  ];
  const AGGREGATE = '*aggregate';
  const SEPARATE = '*separate';
  const PAGE_ONLY = new Set(['tab']);
  const PDF_KEYS = ['width', 'height', 'font'];

  const $ = (id) => document.getElementById(id);
  const el = (tag, props, ...children) => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(props || {})) {
      if (k === 'text') e.textContent = v;
      else if (k === 'class') e.className = v;
      else if (k in e && typeof v !== 'string') e[k] = v;
      else e.setAttribute(k, v);
    }
    for (const c of children) e.append(c);
    return e;
  };

  let info = null;
  let state = new URLSearchParams(location.search);
  let generation = 0;
  let pending = 0;
  let controller = null;

  // --- state <-> URL --------------------------------------------------------
  function apiQuery(extra) {
    const q = new URLSearchParams();
    for (const [k, v] of state) if (!PAGE_ONLY.has(k) && !PDF_KEYS.includes(k)) q.set(k, v);
    for (const [k, v] of Object.entries(extra || {})) if (v !== '' && v != null) q.set(k, v);
    return q.toString();
  }
  function setState(key, value, push = true) {
    if (value === null || value === undefined || value === '') state.delete(key);
    else state.set(key, value);
    if (push) writeUrl(true);
  }
  function writeUrl(push) {
    const url = location.pathname + (state.toString() ? '?' + state.toString() : '');
    if (url === location.pathname + location.search) return;
    if (push) history.pushState(null, '', url); else history.replaceState(null, '', url);
  }
  const tab = () => TABS.find((t) => t.id === state.get('tab')) || TABS[0];

  // --- busy / error markers the tests (and screen readers) can follow -------
  function busy(delta) {
    pending += delta;
    document.body.dataset.busy = String(pending);
    document.body.classList.toggle('busy', pending > 0);
    if (pending === 0) document.body.dataset.generation = String(++generation);
  }
  function showError(message) {
    const e = $('error');
    e.textContent = message || '';
    e.hidden = !message;
  }
  async function errorText(response) {
    const text = await response.text();
    try {
      const j = JSON.parse(text);
      if (j && typeof j.error === 'string') return j.error;
    } catch (_) { /* not JSON */ }
    return `HTTP ${response.status} ${response.statusText}${text ? ': ' + text.slice(0, 300) : ''}`;
  }
  async function get(url, signal) {
    const r = await fetch(url, { signal, credentials: 'same-origin' });
    if (!r.ok) throw new Error(await errorText(r));
    return r;
  }

  // --- copying server markup through an allow-list ---------------------------
  const SVG_BANNED = new Set(['script', 'foreignobject', 'iframe', 'object', 'embed', 'use', 'image', 'a', 'animate', 'set', 'animatetransform', 'animatemotion', 'handler', 'style']);
  function cleanSvg(node) {
    for (const child of [...node.children]) {
      if (SVG_BANNED.has(child.localName.toLowerCase())) child.remove();
      else cleanSvg(child);
    }
    for (const a of [...node.attributes]) {
      const n = a.name.toLowerCase();
      if (n.startsWith('on') || n.endsWith('href') || /^\s*(javascript|data):/i.test(a.value)) node.removeAttribute(a.name);
    }
  }
  function parseSvg(text) {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const root = doc.documentElement;
    if (doc.getElementsByTagName('parsererror').length || root.localName !== 'svg') throw new Error('the server sent a plot that is not valid SVG');
    cleanSvg(root);
    root.setAttribute('role', 'img');
    const title = root.querySelector('title');
    if (title && !root.getAttribute('aria-label')) root.setAttribute('aria-label', title.textContent);
    return document.importNode(root, true);
  }
  const HTML_KEEP = new Set(['table', 'thead', 'tbody', 'tfoot', 'tr', 'th', 'td', 'caption', 'p', 'h2', 'h3', 'h4', 'ul', 'ol', 'li', 'span', 'strong', 'em', 'b', 'i', 'code', 'pre', 'div', 'section', 'small', 'br', 'abbr', 'sup', 'sub']);
  const ATTR_KEEP = new Set(['class', 'colspan', 'rowspan', 'scope', 'title', 'data-planner', 'data-verdict', 'data-value']);
  function copyHtml(source, target) {
    for (const n of source.childNodes) {
      if (n.nodeType === Node.TEXT_NODE) { target.append(document.createTextNode(n.textContent)); continue; }
      if (n.nodeType !== Node.ELEMENT_NODE) continue;
      const name = n.localName.toLowerCase();
      if (name === 'h1') { const h = el('h2'); copyHtml(n, h); target.append(h); continue; }
      if (!HTML_KEEP.has(name)) { if (!['script', 'style', 'template', 'iframe', 'object', 'svg', 'math', 'head', 'title'].includes(name)) copyHtml(n, target); continue; }
      const e = document.createElement(name);
      for (const a of n.attributes) if (ATTR_KEEP.has(a.name.toLowerCase())) e.setAttribute(a.name, a.value);
      copyHtml(n, e);
      target.append(e);
    }
  }
  function htmlFragment(text) {
    const doc = new DOMParser().parseFromString(text, 'text/html');
    const box = el('div');
    copyHtml(doc.body, box);
    for (const td of box.querySelectorAll('td')) {
      if (/^\s*[-+]?[\d.,]+(e[-+]?\d+)?\s*%?\s*$/i.test(td.textContent)) td.classList.add('num');
      if (td.textContent.length <= 12) td.classList.add('short');   // "24 / 24", "3.51e+03" stay whole
    }
    return box;
  }

  // --- widgets ----------------------------------------------------------------
  const attributeKind = (name) => (info.attributes.find((a) => a.name === name) || {}).kind;
  const progressNames = () => (info.progress_attributes || []).map((p) => (typeof p === 'string' ? p : p.name));
  function attributesFor(tabId) {
    const all = info.attributes || [];
    const numeric = all.filter((a) => a.kind === 'numeric').map((a) => a.name);
    switch (tabId) {
      case 'cdf': return numeric;
      case 'simplification': {
        const names = new Set(all.map((a) => a.name));
        // OMPL's `simplified X` twins (column names may have `_` for the spaces).
        return numeric.filter((n) => !/^simplified[ _]/.test(n) && (names.has('simplified ' + n) || names.has('simplified_' + n)));
      }
      case 'progress': return progressNames();
      default: return all.filter((a) => ['numeric', 'boolean', 'enum'].includes(a.kind)).map((a) => a.name);
    }
  }
  function problemExperiments() {
    const p = (info.problems || []).find((x) => x.label === state.get('problem'));
    if (!p) return info.experiments || [];
    const ids = new Set(p.experiment_ids.map(String));
    return (info.experiments || []).filter((e) => ids.has(String(e.id)));
  }
  function problemVersions() {
    const present = new Set(problemExperiments().map((e) => e.version));
    const ordered = (info.versions || []).filter((v) => present.has(v));
    return ordered.length ? ordered : info.versions || [];
  }
  function fillSelect(select, entries, current) {
    // entries: [value, text]; returns the value that ends up selected.
    select.replaceChildren(...entries.map(([v, t]) => el('option', { value: v, text: t })));
    const values = entries.map(([v]) => v);
    const chosen = values.includes(current) ? current : values[0];
    if (chosen !== undefined) select.value = chosen;
    select.disabled = entries.length === 0;
    return chosen;
  }
  function normalize(key, value) { const cur = state.get(key); if (cur !== value) { if (value === undefined) state.delete(key); else state.set(key, value); } }

  function defaultAttribute(list) {
    for (const n of ['time', 'best cost', 'best_cost', 'solution length', 'solution_length']) if (list.includes(n)) return n;
    return list[0];
  }

  function buildWidgets() {
    const problems = (info.problems || []).map((p) => [p.label, p.label]);
    normalize('problem', fillSelect($('w-problem'), problems, state.get('problem')));

    const attrs = attributesFor(tab().id);
    const current = attrs.includes(state.get('attribute')) ? state.get('attribute') : defaultAttribute(attrs);
    normalize('attribute', fillSelect($('w-attribute'), attrs.map((a) => [a, a]), current));

    const versions = problemVersions();
    const v = versions.includes(state.get('version')) ? state.get('version') : versions[versions.length - 1];
    normalize('version', fillSelect($('w-version'), versions.map((x) => [x, x]), v));

    buildPlanners();
    buildParameters('e', $('w-eparams'), info.experiment_parameters || [], problemValues());
    buildParameters('p', $('w-pparams'), info.planner_parameters || [], null);
    $('w-outliers').checked = state.get('outliers') === '0';
    $('w-log').checked = state.get('log') === '1';
    buildTabs();
    buildTabOptions();
    writeUrl(false);
  }
  function problemValues() {
    // The values each experiment parameter takes in the chosen problem (and version).
    const out = new Map();
    for (const e of problemExperiments()) {
      if (state.get('version') && e.version !== state.get('version')) continue;
      for (const [k, val] of Object.entries(e.parameters || {})) {
        if (!out.has(k)) out.set(k, new Set());
        if (val !== null) out.get(k).add(String(val));
      }
    }
    return out;
  }
  function buildPlanners() {
    // Labels the database does not have (an old link) are dropped; none left means all.
    const known = new Set((info.planners || []).map((p) => p.label));
    const wanted = state.has('planners') ? state.get('planners').split(',').filter((x) => known.has(x)) : [];
    if (wanted.length) state.set('planners', wanted.join(',')); else state.delete('planners');
    const chosen = wanted.length ? new Set(wanted) : null;
    const list = $('w-planner-list');
    list.replaceChildren();
    (info.planners || []).forEach((p, i) => {
      const box = el('input', { type: 'checkbox', id: 'w-planner-' + i, value: p.label });
      box.checked = !chosen || chosen.has(p.label);
      box.addEventListener('change', plannersChanged);
      const label = el('label', { for: box.id }, box, ' ', p.label === '' ? '(empty name)' : p.label);
      label.dataset.planner = p.label;
      list.append(label);
    });
  }
  // Checked planners the plot does not have (no runs in this problem) are dimmed.
  function markAbsent(svg) {
    const drawn = new Set([...svg.querySelectorAll('[data-planner]')].map((e) => e.getAttribute('data-planner')));
    const present = drawn.size ? drawn : null;
    for (const label of $('w-planner-list').querySelectorAll('label')) {
      const absent = present !== null && label.querySelector('input').checked && !present.has(label.dataset.planner);
      label.classList.toggle('absent', absent);
      label.title = absent ? 'no runs in this selection' : '';
    }
  }
  function plannersChanged() {
    const boxes = [...$('w-planner-list').querySelectorAll('input')];
    const on = boxes.filter((b) => b.checked).map((b) => b.value);
    setState('planners', on.length === boxes.length ? null : on.join(','));
    refresh();
  }
  function buildParameters(prefix, fieldset, params, restrict) {
    const box = fieldset.querySelector('div');
    box.replaceChildren();
    let shown = 0;
    params.forEach((param, i) => {
      let values = (param.values || []).map(String);
      if (restrict) {
        const present = restrict.get(param.name);
        values = present ? values.filter((x) => present.has(x)) : [];
      }
      const key = prefix + '.' + param.name;
      if (!values.length) { state.delete(key); return; }
      const id = `w-${prefix}param-${i}`;
      const select = el('select', { id, name: key });
      select.dataset.key = key;
      const entries = [[AGGREGATE, 'all (aggregate)'], [SEPARATE, 'all (separate)'], ...values.map((x) => [x, x])];
      const chosen = fillSelect(select, entries, state.get(key) || AGGREGATE);
      if (chosen === AGGREGATE) state.delete(key); else state.set(key, chosen);
      select.addEventListener('change', () => { setState(key, select.value === AGGREGATE ? null : select.value); refresh(); });
      box.append(el('p', {}, el('label', { for: id, text: param.name }), select));
      shown++;
    });
    fieldset.hidden = shown === 0;
    const details = fieldset.querySelector('details');
    if (details) {
      // Planner settings are many (every key of every configuration): folded unless one is chosen.
      if ([...box.querySelectorAll('select')].some((x) => x.value !== AGGREGATE)) details.open = true;
      details.querySelector('summary').textContent = `${shown} parameter${shown === 1 ? '' : 's'}`;
    }
  }

  function buildTabs() {
    const list = $('tabs');
    list.replaceChildren();
    const current = tab().id;
    $('view').setAttribute('aria-labelledby', 'tab-' + current);
    for (const t of TABS) {
      const b = el('button', { type: 'button', role: 'tab', id: 'tab-' + t.id, text: t.title });
      b.setAttribute('aria-selected', String(t.id === current));
      b.setAttribute('aria-controls', 'view');
      b.tabIndex = t.id === current ? 0 : -1;
      b.addEventListener('click', () => { setState('tab', t.id === TABS[0].id ? null : t.id); buildWidgets(); render(); });
      b.addEventListener('keydown', (ev) => {
        const i = TABS.indexOf(t);
        const j = ev.key === 'ArrowRight' ? (i + 1) % TABS.length : ev.key === 'ArrowLeft' ? (i + TABS.length - 1) % TABS.length : -1;
        if (j >= 0) { $('tab-' + TABS[j].id).click(); $('tab-' + TABS[j].id).focus(); }
      });
      list.append(b);
    }
  }

  function buildTabOptions() {
    const box = $('tab-options');
    box.replaceChildren();
    const t = tab().id;
    if (t === 'regression') {
      const versions = problemVersions();
      const wanted = state.has('versions') ? state.get('versions').split(',').filter((v) => versions.includes(v)) : [];
      if (wanted.length) state.set('versions', wanted.join(',')); else state.delete('versions');
      const chosen = wanted.length ? new Set(wanted) : null;
      const fs = el('fieldset', { id: 'w-versions' }, el('legend', { text: 'Versions' }));
      versions.forEach((v, i) => {
        const c = el('input', { type: 'checkbox', id: 'w-rversion-' + i, value: v });
        c.checked = !chosen || chosen.has(v);
        c.addEventListener('change', () => {
          const boxes = [...fs.querySelectorAll('input')];
          const on = boxes.filter((b) => b.checked).map((b) => b.value);
          setState('versions', on.length === boxes.length ? null : on.join(','));
          render();
        });
        fs.append(el('label', { for: c.id }, c, ' ', v), ' ');
      });
      box.append(fs);
    } else if (t === 'progress') {
      // Planner Arena's individual measurements, with their opacity.
      const points = el('input', { type: 'checkbox', id: 'w-points' });
      points.checked = state.get('points') !== '0';
      points.addEventListener('change', () => { setState('points', points.checked ? null : '0'); buildTabOptions(); render(); });
      box.append(el('p', {}, points, ' ', el('label', { for: 'w-points', text: 'show measurements' })));
      const opacity = el('input', { type: 'range', id: 'w-opacity', min: '0.05', max: '1', step: '0.05' });
      opacity.value = state.get('opacity') || '0.15';
      opacity.disabled = !points.checked;
      opacity.addEventListener('change', () => { setState('opacity', opacity.value === '0.15' ? null : opacity.value); render(); });
      box.append(el('p', {}, el('label', { for: 'w-opacity', text: 'opacity ' }), opacity));
    } else if (t === 'compare') {
      const options = [];
      for (const v of problemVersions()) options.push(['version:' + v, 'version ' + v]);
      const values = problemValues();
      for (const p of info.experiment_parameters || []) {
        for (const v of (p.values || []).map(String)) if (!values.size || (values.get(p.name) || new Set()).has(v)) options.push([p.name + ':' + v, `${p.name} = ${v}`]);
      }
      const vs = problemVersions();
      const defaults = vs.length >= 2 ? ['version:' + vs[vs.length - 2], 'version:' + vs[vs.length - 1]]
        : [options[0] && options[0][0], options[1] && options[1][0]];
      ['baseline', 'candidate'].forEach((key, i) => {
        const s = el('select', { id: 'w-' + key, name: key });
        const chosen = fillSelect(s, options, state.get(key) || defaults[i]);
        normalize(key, chosen);
        s.addEventListener('change', () => { setState(key, s.value); render(); });
        box.append(el('p', {}, el('label', { for: s.id, text: key + ' ' }), s));
      });
    }
  }

  // --- rendering --------------------------------------------------------------
  function downloadLinks(kind, formats) {
    const box = $('downloads');
    box.replaceChildren(el('span', { text: 'Download:' }));
    for (const f of formats) {
      const extra = {};
      if (f === 'pdf' || f === 'png') for (const k of PDF_KEYS) extra[k] = state.get(k);
      const a = el('a', { href: `/api/plot/${kind}.${f}?${apiQuery(extra)}`, text: f.toUpperCase(), download: `${kind}.${f}`, id: 'dl-' + f });
      box.append(a);
    }
    if (formats.includes('pdf')) {
      for (const [k, label, def] of [['width', 'width (in)', '6'], ['height', 'height (in)', '4'], ['font', 'font (pt)', '10']]) {
        const i = el('input', { type: 'number', id: 'w-' + k, min: '0.5', max: k === 'font' ? '72' : '60', step: k === 'font' ? '0.5' : '0.1', placeholder: def });
        i.value = state.get(k) || '';
        i.addEventListener('change', () => { setState(k, i.value); downloadLinks(kind, formats); });
        box.append(el('label', { for: i.id, text: label + ' ' }, i));
      }
    }
  }

  async function render() {
    if (!info) return;
    if (controller) controller.abort();
    controller = new AbortController();
    const signal = controller.signal;
    const t = tab();
    showError('');
    $('plot').replaceChildren();
    $('table').replaceChildren();
    $('missing').replaceChildren();
    $('missing-title').hidden = true;
    $('downloads').replaceChildren();
    if (t.id === 'info') { renderInfo(); busy(+1); busy(-1); return; }
    const kind = t.id;
    busy(+1);
    try {
      if (t.plot) {
        downloadLinks(kind, ['svg', 'pdf', 'png', 'csv']);
        const [svg, missing] = await Promise.all([
          get(`/api/plot/${kind}.svg?${apiQuery()}`, signal).then((r) => r.text()),
          kind === 'progress' ? Promise.resolve(null)
            : get(`/api/plot/missing.html?${apiQuery()}`, signal).then((r) => r.text()).catch((e) => (e.name === 'AbortError' ? null : e)),
        ]);
        if (signal.aborted) return;
        const drawing = parseSvg(svg);
        $('plot').replaceChildren(drawing);
        markAbsent(drawing);
        if (missing instanceof Error) $('missing').textContent = missing.message;
        else if (missing !== null) $('missing').replaceChildren(htmlFragment(missing));
        $('missing-title').hidden = missing === null;
      } else {
        downloadLinks(kind, ['html', 'json', 'csv']);
        const html = await get(`/api/plot/${kind}.html?${apiQuery()}`, signal).then((r) => r.text());
        if (signal.aborted) return;
        $('table').replaceChildren(htmlFragment(html));
      }
    } catch (e) {
      if (e.name !== 'AbortError') showError(e.message);
    } finally {
      busy(-1);
    }
  }

  function table(headers, rows) {
    const t = el('table');
    t.append(el('thead', {}, el('tr', {}, ...headers.map((h) => el('th', { scope: 'col', text: h })))));
    const body = el('tbody');
    for (const r of rows) body.append(el('tr', {}, ...r.map((c) => (c instanceof Node ? el('td', {}, c) : el('td', { text: c === null || c === undefined ? '' : String(c), class: typeof c === 'number' ? 'num short' : 'short' })))));
    t.append(body);
    return t;
  }
  function renderInfo() {
    const box = $('table');
    const d = info.database || {};
    box.append(el('h2', { text: 'Database' }), el('p', { text: `${d.name || ''} (${d.kind || ''}), ${(info.experiments || []).length} experiments, ${(info.planners || []).length} planner configurations` }));
    const params = [...new Set((info.experiments || []).flatMap((e) => Object.keys(e.parameters || {})))];
    box.append(el('h2', { text: 'Experiments' }), table(
      ['id', 'name', 'version', 'time limit (s)', 'memory limit (MB)', 'runs', 'host', 'date', ...params],
      (info.experiments || []).map((e) => [e.id, e.name, e.version, e.timelimit, e.memorylimit, e.runcount, e.hostname, e.date, ...params.map((p) => (e.parameters || {})[p])])));
    const hosts = new Map();
    for (const e of info.experiments || []) {
      const key = (e.hostname || '') + '\u0000' + (e.cpuinfo || '');
      if (!hosts.has(key)) hosts.set(key, { host: e.hostname, cpu: e.cpuinfo, ids: [] });
      hosts.get(key).ids.push(e.id);
    }
    box.append(el('h2', { text: 'Hosts and CPU' }), table(['host', 'experiments', 'CPU'],
      [...hosts.values()].map((h) => [h.host, h.ids.join(', '), h.cpu ? el('pre', { text: h.cpu }) : ''])));
    box.append(el('h2', { text: 'Planner configurations and settings' }), table(['planner', 'name', 'configurations', 'settings'],
      (info.planners || []).map((p) => [p.label, p.name, (p.config_ids || []).join(', '),
        Object.keys(p.parameters || {}).length ? el('pre', { text: Object.entries(p.parameters).map(([k, v]) => `${k} = ${v}`).join('\n') }) : '']))); 
  }

  // --- upload -------------------------------------------------------------------
  function buildUpload() {
    // database.upload says whether the database shown is an upload; uploads are
    // possible whenever the server has a limit for them.
    const limit = info.limits && info.limits.upload_bytes;
    $('upload').hidden = !(limit > 0);
    $('u-limit').textContent = limit ? `Size limit: ${formatBytes(limit)} (${limit} bytes) per upload.` : '';
    $('u-reset').hidden = !state.has('db');
  }
  function formatBytes(n) {
    const units = ['bytes', 'KiB', 'MiB', 'GiB'];
    let i = 0;
    let x = Number(n);
    while (x >= 1024 && i < units.length - 1) { x /= 1024; i++; }
    return `${i ? Number(x.toFixed(x < 10 ? 1 : 0)) : x} ${units[i]}`;
  }
  async function upload(ev) {
    ev.preventDefault();
    const files = $('u-files').files;
    const status = $('u-status');
    if (!files.length) { status.textContent = 'Choose a .db file or .log files first.'; return; }
    const body = new FormData();
    for (const f of files) body.append('files', f, f.name);
    status.textContent = 'Uploading…';
    status.removeAttribute('data-error');
    busy(+1);
    try {
      const r = await fetch('/api/upload', { method: 'POST', body, credentials: 'same-origin' });
      if (!r.ok) throw new Error(await errorText(r));
      const j = await r.json();
      if (!j.db) throw new Error('the server answered without a database token');
      const tabId = state.get('tab');
      state = new URLSearchParams();
      if (tabId) state.set('tab', tabId);
      state.set('db', j.db);
      writeUrl(true);
      status.textContent = `Uploaded ${files.length} file${files.length > 1 ? 's' : ''}.`;
      await load();
    } catch (e) {
      status.textContent = 'Upload refused: ' + e.message;
      status.dataset.error = '1';
    } finally {
      busy(-1);
    }
  }

  // --- start ------------------------------------------------------------------
  async function load() {
    busy(+1);
    try {
      const q = state.has('db') ? '?db=' + encodeURIComponent(state.get('db')) : '';
      info = await (await get('/api/info' + q)).json();
      const d = info.database || {};
      $('db-name').textContent = d.name ? '— ' + d.name : '';
      $('db-kind').textContent = d.kind === 'postgresql' ? 'live PostgreSQL database' : d.kind ? 'SQLite database' : '';
      document.title = 'benchlog — ' + (d.name || 'serve');
      buildUpload();
      buildWidgets();
      await render();
    } catch (e) {
      showError('Cannot load the database: ' + e.message);
    } finally {
      busy(-1);
    }
  }
  function refresh() { buildWidgets(); render(); }

  function wire() {
    for (const [id, key] of [['w-problem', 'problem'], ['w-attribute', 'attribute'], ['w-version', 'version']]) {
      $(id).addEventListener('change', () => { setState(key, $(id).value); refresh(); });
    }
    $('w-outliers').addEventListener('change', () => { setState('outliers', $('w-outliers').checked ? '0' : null); render(); });
    $('w-log').addEventListener('change', () => { setState('log', $('w-log').checked ? '1' : null); render(); });
    $('w-planners-all').addEventListener('click', () => { state.delete('planners'); buildPlanners(); plannersChanged(); });
    $('w-planners-none').addEventListener('click', () => {
      for (const b of $('w-planner-list').querySelectorAll('input')) b.checked = false;
      plannersChanged();
    });
    $('upload').addEventListener('submit', upload);
    $('selection').addEventListener('submit', (ev) => ev.preventDefault());
    $('u-reset').addEventListener('click', () => { state = new URLSearchParams(state.has('tab') ? { tab: state.get('tab') } : {}); writeUrl(true); $('u-status').textContent = ''; load(); });
    window.addEventListener('popstate', () => {
      const before = state.get('db');
      state = new URLSearchParams(location.search);
      if (state.get('db') !== before) load(); else refresh();
    });
  }
  document.body.dataset.busy = '0';
  document.body.dataset.generation = '0';
  wire();
  load();
})();
