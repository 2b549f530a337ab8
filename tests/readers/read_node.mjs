// Loads every file of a batch with polars (readCSV, readJSON lines) and DuckDB
// (read_csv_auto, read_json_auto), default options, in one process, and writes
// what each reader made of it: per column the reader's type and every value.
//   node read_node.mjs MANIFEST.json OUT.json
// The manifest is {"files": [{"path", "format": "csv"|"jsonl", "readers": [...]}]};
// suite.py compares the output with the database.
import fs from 'node:fs';
import { createRequire } from 'node:module';
import { DuckDBInstance } from '@duckdb/node-api';
import pl from 'nodejs-polars';

const require = createRequire(import.meta.url);

// Values as JSON: finite numbers as numbers (JavaScript prints the shortest text
// that reads back to the same double), the rest tagged so that nothing is lost.
function encode(v) {
  if (v === null || v === undefined) return null;
  if (typeof v === 'number') {
    if (Number.isNaN(v)) return { f: 'nan' };
    if (!Number.isFinite(v)) return { f: v > 0 ? 'inf' : '-inf' };
    return v;
  }
  if (typeof v === 'bigint') return { i: v.toString() };
  if (typeof v === 'string' || typeof v === 'boolean') return v;
  return { o: String(v) };
}

function polarsTable(df) {
  return df.getColumns().map((s) => {
    let type;
    try {
      type = String(s.dtype).replace(/^DataType\((.*)\)$/, '$1');
    } catch {
      type = 'Int128';  // a 20-digit seed: its dtype has no JavaScript form, its cast to text works
    }
    // Int64 to text first: toArray() gives doubles, which lose digits past 2^53.
    const exact = /^U?Int/.test(type) ? s.cast(pl.String).toArray().map((x) => (x === null ? null : { i: x })) : s.toArray().map(encode);
    return [s.name, type, exact];
  });
}

async function duckdbTable(con, fn, path) {
  const reader = await con.runAndReadAll(`SELECT * FROM ${fn}('${path.replaceAll("'", "''")}')`);
  const names = reader.columnNames();
  const types = reader.columnTypes().map(String);
  const rows = reader.getRows();
  return names.map((name, c) => [name, types[c], rows.map((r) => encode(r[c]))]);
}

const [manifestPath, outPath] = process.argv.slice(2);
const manifest = JSON.parse(fs.readFileSync(manifestPath, 'utf8'));
const instance = await DuckDBInstance.create(':memory:');
const con = await instance.connect();
const versions = {
  polars: require('nodejs-polars/package.json').version,
  duckdb: (await con.runAndReadAll('SELECT version()')).getRows()[0][0],
};
const results = [];
for (const file of manifest.files) {
  for (const reader of file.readers) {
    let entry;
    try {
      let table;
      if (reader === 'polars' || reader === 'polars-default') {
        // "polars": types from the whole file (Python's infer_schema_length=None,
        // as Planner Arena reads), since by default a column empty in the first
        // 100 rows (CSV; 50 lines of JSON) comes out String or fails.
        const options = reader === 'polars' ? { inferSchemaLength: 1e9 } : {};
        // readJSON(path, {format: 'lines'}) calls a binding that 0.25.2 lacks
        // (readJsonLines); the file's bytes take the path that works.
        table = polarsTable(file.format === 'csv' ? pl.readCSV(file.path, options) : pl.readJSON(fs.readFileSync(file.path), { format: 'lines', ...options }));
      } else if (reader === 'duckdb') {
        table = await duckdbTable(con, file.format === 'csv' ? 'read_csv_auto' : 'read_json_auto', file.path);
      } else {
        throw new Error(`unknown reader ${reader}`);
      }
      entry = { path: file.path, reader, columns: table };
    } catch (e) {
      entry = { path: file.path, reader, error: String(e.message || e).split('\n')[0] };
    }
    results.push(entry);
  }
}
fs.writeFileSync(outPath, JSON.stringify({ versions, results }));
