#!/usr/bin/python3
"""Black-box hostile-input suite for `benchlog serve` (ctest label `serve`).

    hostile.py --benchlog BIN --source DIR --shared DIR --work DIR [--only NAME]

Starts one server on a database made from a fixture, with a small upload
limit, a short upload idle time and its own TMPDIR, and throws at it what a
public host gets: uploads that are not SQLite, truncated and corrupt SQLite
files, databases with triggers, views and huge declared sizes, names made of
HTML/SVG/SQL, `..` and encoded paths, huge headers and bodies, slow clients.
After each case the server must still answer another visitor at once; every
refusal must be a clear JSON error; at the end no file of an upload is left in
its temp dir and its open file descriptors have not grown. Prints one line per
check and `N passed, N failed`.
"""
import argparse
import http.client
import json
import os
import re
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET

UPLOAD_LIMIT = 4 << 20
IDLE_SECONDS = 3
HOSTILE_NAMES = ["<script>window.pwned=1</script>", '"><svg onload=alert(1)>', "'; DROP TABLE runs; --", "=HYPERLINK(\"x\")"]

results = []


def check(name, ok, detail=""):
    results.append((name, bool(ok)))
    print(f"{'ok  ' if ok else 'FAIL'} {name}" + (f": {detail}" if detail and not ok else ""), flush=True)
    return ok


# --- the server ---------------------------------------------------------------
def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, benchlog, db, tmpdir, extra=()):
        self.port = free_port()
        self.tmpdir = tmpdir
        env = dict(os.environ, TMPDIR=tmpdir)
        self.log_path = os.path.join(os.path.dirname(tmpdir), f"server-{self.port}.log")
        self.log = open(self.log_path, "w")
        self.proc = subprocess.Popen([benchlog, "serve", db, "--port", str(self.port), "--upload-limit", str(UPLOAD_LIMIT),
                                      "--idle-timeout", f"{IDLE_SECONDS}s", *extra],
                                     stdout=self.log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + 20
        while time.time() < deadline:
            if self.proc.poll() is not None:
                raise RuntimeError(f"benchlog serve exited with {self.proc.returncode}: {open(self.log.name).read()}")
            try:
                if self.get("/")[0] == 200:
                    return
            except OSError:
                time.sleep(0.05)
        raise RuntimeError("benchlog serve did not answer within 20 s")

    def connection(self, timeout=10):
        return http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)

    def request(self, method, path, body=None, headers=None, timeout=10):
        c = self.connection(timeout)
        try:
            c.request(method, path, body=body, headers=headers or {})
            r = c.getresponse()
            return r.status, r.read(), dict((k.lower(), v) for k, v in r.getheaders())
        finally:
            c.close()

    def get(self, path, headers=None, timeout=10):
        return self.request("GET", path, headers=headers, timeout=timeout)

    def fds(self):
        return len(os.listdir(f"/proc/{self.proc.pid}/fd"))

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()


def multipart(files, boundary="benchlogHostileBoundary"):
    parts = []
    for name, data in files:
        parts.append(f"--{boundary}\r\nContent-Disposition: form-data; name=\"files\"; filename=\"{name}\"\r\n"
                     "Content-Type: application/octet-stream\r\n\r\n".encode() + data + b"\r\n")
    body = b"".join(parts) + f"--{boundary}--\r\n".encode()
    return body, {"Content-Type": f"multipart/form-data; boundary={boundary}"}


def upload(server, files, cookie=None):
    body, headers = multipart(files)
    if cookie:
        headers["Cookie"] = cookie
    status, data, h = server.request("POST", "/api/upload", body=body, headers=headers, timeout=60)
    return status, data, h


def json_error(data):
    try:
        j = json.loads(data)
        return j.get("error") if isinstance(j, dict) and isinstance(j.get("error"), str) and j["error"] else None
    except ValueError:
        return None


def still_serving(server, case):
    """Another visitor gets the page and /api/info at once."""
    t = time.time()
    try:
        status, _, _ = server.get("/api/info", timeout=5)
        check(f"{case}: another visitor still served", status == 200 and time.time() - t < 2, f"HTTP {status} after {time.time() - t:.2f} s")
    except OSError as e:
        check(f"{case}: another visitor still served", False, repr(e))


def refused_clearly(server, case, files, codes=(400, 413, 415, 422)):
    status, data, _ = upload(server, files)
    message = json_error(data)
    check(f"{case}: refused with a JSON error", status in codes and message, f"HTTP {status} {data[:200]!r}")
    if message:
        check(f"{case}: the message says what is wrong", len(message) > 10 and "Traceback" not in message, message)
    still_serving(server, case)
    return message


# --- hostile databases ----------------------------------------------------------
def make_database(path, names=None):
    """A small database in benchlog's schema, made by `benchlog merge` from a generated log."""
    names = names or {}
    log = path + ".log"
    with open(log, "w") as f:
        f.write(f"OMPL version 1.6.0\nExperiment {names.get('experiment', 'hostile')}\n1 experiment properties\n"
                f"{names.get('parameter', 'density')} REAL = 0.5\nRunning on {names.get('host', 'h')}\n"
                "Starting at 2026-12-01 10:00:00\n<<<|\nsetup\n|>>>\n<<<|\ncpu\n|>>>\n1 is the random seed\n"
                "5 seconds per run\n4096 MB per run\n2 runs per planner\n1.0 seconds spent to collect the data\n1 enum type\n"
                "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|Approximate solution|"
                "Exact solution|Crash|Unknown status|Unknown status\n2 planners\n")
        for planner in (names.get("planner", "geometric_RRT"), "geometric_PRM"):
            f.write(f"{planner}\n1 common properties\nrange = 0\n3 properties for each run\nsolved BOOLEAN\nstatus ENUM\ntime REAL\n"
                    "2 runs\n1; 6; 0.5; \n0; 4; 5; \n.\n")
    subprocess.run([ARGS.benchlog, "merge", "-d", path, log], check=True, stdout=subprocess.DEVNULL)
    os.remove(log)
    return path


def db_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def hostile_databases(work):
    base = make_database(os.path.join(work, "base.db"))
    good = db_bytes(base)
    out = {}
    out["not SQLite (text)"] = b"this is not a database\n" * 100
    out["not SQLite (PNG)"] = b"\x89PNG\r\n\x1a\n" + os.urandom(2000)
    out["empty file"] = b""
    out["truncated SQLite (header only)"] = good[:100]
    out["truncated SQLite (half)"] = good[: len(good) // 2]
    corrupt = bytearray(good)
    for i in range(len(corrupt) // 3, len(corrupt), 97):
        corrupt[i] ^= 0x5A
    out["corrupt SQLite (pages scrambled)"] = bytes(corrupt)
    huge = bytearray(good)
    huge[28:32] = (0x7FFFFFFF).to_bytes(4, "big")      # in-header database size, in pages
    huge[16:18] = (1).to_bytes(2, "big")                # page size 65536
    out["huge declared size (header)"] = bytes(huge)

    def variant(name, sql):
        p = os.path.join(work, name + ".db")
        shutil.copy(base, p)
        c = sqlite3.connect(p)
        c.executescript(sql)
        c.commit()
        c.close()
        return db_bytes(p)

    out["trigger"] = variant("trigger", "CREATE TABLE pwned(x); CREATE TRIGGER t AFTER INSERT ON runs BEGIN INSERT INTO pwned VALUES (1); END;"
                             "CREATE TRIGGER t2 BEFORE UPDATE ON experiments BEGIN SELECT RAISE(ABORT, 'x'); END;")
    # `runs` replaced by a view that never ends (a recursive CTE): whoever reads it hangs.
    out["view in place of runs"] = variant("view", "ALTER TABLE runs RENAME TO runs_real;"
                                           "CREATE VIEW runs AS WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n) "
                                           "SELECT i AS id, 1 AS experimentid, 1 AS plannerid, 0.5 AS time FROM n;")
    out["huge declared column and blob"] = variant("bigdecl", "CREATE TABLE big(x VARCHAR(2147483647));"
                                                   "INSERT INTO big VALUES (zeroblob(3000000));"
                                                   "UPDATE experiments SET name = printf('%.*c', 2000000, 'x');")
    out["schema with function calls"] = variant("defaults", "CREATE TABLE f(x DEFAULT (load_extension('/tmp/x')));"
                                                "CREATE INDEX ix ON runs(abs(time));")
    return base, out


# --- cases --------------------------------------------------------------------
def case_uploads(server, work):
    _, dbs = hostile_databases(work)
    accepted = {"trigger", "schema with function calls", "huge declared column and blob", "view in place of runs"}
    for name, data in dbs.items():
        if name in accepted:
            # May be served (read-only, no schema code run) or refused, but never hang, crash or run the trigger/view.
            t = time.time()
            status, body, h = upload(server, [(name.replace(" ", "_") + ".db", data)])
            took = time.time() - t
            if status == 200:
                token = json.loads(body)["db"]
                cookie = h.get("set-cookie", "").split(";")[0]
                s, b, _ = server.get("/api/info?db=" + token, headers={"Cookie": cookie}, timeout=30)
                check(f"{name}: served or refused, never stuck", s in (200, 400, 422) and (s == 200 or json_error(b)), f"HTTP {s} {b[:200]!r}")
                s, b, _ = server.get("/api/plot/performance.svg?db=" + token, headers={"Cookie": cookie}, timeout=30)
                check(f"{name}: a plot answers within the query limit", s in (200, 400, 422, 500) and time.time() - t < 20, f"HTTP {s} after {time.time() - t:.1f} s")
            else:
                check(f"{name}: refused with a JSON error", json_error(body) and status in (400, 413, 415, 422), f"HTTP {status} {body[:200]!r}")
            check(f"{name}: answered within 20 s", took < 20, f"{took:.1f} s")
            still_serving(server, name)
        else:
            refused_clearly(server, name, [(name.replace(" ", "_") + ".db", data)])
    # A .db and .log together, and a file of another kind.
    refused_clearly(server, "mixed .db and .log", [("a.db", dbs["trigger"]), ("b.log", b"OMPL version 1.6.0\n")])
    refused_clearly(server, "a .exe", [("x.exe", b"MZ" + os.urandom(100))])
    refused_clearly(server, "a log that is not a log", [("x.log", b"\x00\x01garbage\n" * 50)])
    refused_clearly(server, "no file", [])
    status, body, _ = server.request("POST", "/api/upload", body=b"plain", headers={"Content-Type": "text/plain"})
    check("upload that is not multipart: a JSON error", status in (400, 415) and json_error(body), f"HTTP {status} {body[:200]!r}")


def case_names(server, work):
    db = make_database(os.path.join(work, "names.db"), {"experiment": HOSTILE_NAMES[0], "planner": 'geometric_"><svg onload=alert(1)>',
                                                         "host": HOSTILE_NAMES[2], "parameter": "x<b>y"})
    status, body, h = upload(server, [("names.db", db_bytes(db))])
    if not check("hostile names: the upload is accepted", status == 200, f"HTTP {status} {body[:300]!r}"):
        return
    token = json.loads(body)["db"]
    cookie = {"Cookie": h.get("set-cookie", "").split(";")[0]}
    s, b, _ = server.get("/api/info?db=" + token, headers=cookie)
    info = json.loads(b)
    check("hostile names: /api/info keeps them as data", any(HOSTILE_NAMES[0] in p["label"] for p in info["problems"]), b[:300])
    problem = [p["label"] for p in info["problems"]][0]
    from urllib.parse import urlencode
    for kind in ("performance", "cdf", "regression", "summary", "missing", "compare"):
        for fmt in ("svg", "html", "csv"):
            s, b, hh = server.get(f"/api/plot/{kind}.{fmt}?" + urlencode({"db": token, "problem": problem, "attribute": "time"}), headers=cookie)
            if s != 200:
                check(f"hostile names: {kind}.{fmt} answers or says why", json_error(b) and s in (400, 404), f"HTTP {s} {b[:200]!r}")
                continue
            text = b.decode("utf-8", "replace")
            raw = ["<script", "<svg", "<b>"]
            if fmt == "svg":
                try:
                    root = ET.fromstring(b)
                    bad = [e.tag for e in root.iter() if e.tag.split("}")[-1].lower() in ("script", "foreignobject")
                           or any(a.lower().startswith("on") for a in e.attrib)]
                    check(f"hostile names: {kind}.svg parses, no script or handler", not bad, str(bad))
                except ET.ParseError as e:
                    check(f"hostile names: {kind}.svg parses, no script or handler", False, str(e))
            elif fmt == "html":
                check(f"hostile names: {kind}.html escapes them", not any(r in text for r in raw), text[:300])
            else:
                check(f"hostile names: {kind}.csv has no formula cell", not re.search(r'(^|,)"?[=+@]', text, re.M), text[:300])
    s, b, _ = server.get("/?problem=" + "%3Cscript%3Ewindow.pwned%3D1%3C%2Fscript%3E")
    check("page with a hostile query: not reflected", b"window.pwned" not in b, b[:200])


def case_isolation(server, work):
    db = make_database(os.path.join(work, "mine.db"))
    status, body, h = upload(server, [("mine.db", db_bytes(db))])
    if not check("isolation: upload accepted", status == 200, f"HTTP {status} {body[:200]!r}"):
        return
    token = json.loads(body)["db"]
    cookie = h.get("set-cookie", "").split(";")[0]
    s, b, _ = server.get("/api/info?db=" + token)
    check("isolation: no cookie, no access to another's upload", s in (403, 404) and json_error(b), f"HTTP {s} {b[:200]!r}")
    s, b, _ = server.get("/api/info?db=" + token, headers={"Cookie": "benchlog_session=0123456789abcdef"})
    check("isolation: another cookie, no access", s in (403, 404), f"HTTP {s}")
    s, b, _ = server.get("/api/info?db=" + token, headers={"Cookie": cookie})
    check("isolation: its owner sees it", s == 200, f"HTTP {s} {b[:200]!r}")
    for t in ("../../etc/passwd", "%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/etc/passwd", "x" * 5000, "\x00"):
        s, b, _ = server.get("/api/info?db=" + t.replace("\x00", "%00"), headers={"Cookie": cookie})
        check(f"isolation: forged token {t[:20]!r} refused", s in (400, 403, 404) and b"root:" not in b, f"HTTP {s}")


def case_paths(server):
    for path in ["/static/../../../../etc/passwd", "/static/%2e%2e/%2e%2e/%2e%2e/etc/passwd", "/%2e%2e/%2e%2e/etc/passwd",
                 "/static/..%2f..%2f..%2fetc%2fpasswd", "/static/%252e%252e/etc/passwd", "/static/....//....//etc/passwd",
                 "/static/app.js%00.png", "/static//etc/passwd", "/api/plot/..%2f..%2fetc%2fpasswd.svg", "/api/plot/../../etc/passwd",
                 "/static/" + "a" * 5000, "/api/plot/performance.svg?attribute=" + "%2e%2e%2f" * 50 + "etc/passwd"]:
        try:
            s, b, _ = server.get(path)
        except (OSError, http.client.HTTPException) as e:
            check(f"path {path[:50]}: no file", True)
            continue
        check(f"path {path[:50]}: refused, no file", s in (400, 404, 414) and b"root:" not in b and b"#!/" not in b, f"HTTP {s} {b[:100]!r}")
    s, b, h = server.get("/static/app.js")
    check("/static/app.js is served", s == 200 and b"use strict" in b, f"HTTP {s}")
    still_serving(server, "paths")


def complete(reply):
    """A whole response (head and Content-Length bytes) is in."""
    head, sep, body = reply.partition(b"\r\n\r\n")
    if not sep:
        return False
    m = re.search(rb"\r\ncontent-length: *(\d+)", head, re.I)
    return len(body) >= (int(m.group(1)) if m else 0)


def raw_exchange(server, data, read_timeout=10):
    """Sends data (as far as the server takes it) and returns the response, or what came before the server closed."""
    s = socket.create_connection(("127.0.0.1", server.port), timeout=read_timeout)
    chunks = []
    try:
        try:
            s.sendall(data)
        except (BrokenPipeError, ConnectionResetError):
            pass
        while not complete(b"".join(chunks)):
            try:
                c = s.recv(65536)
            except (socket.timeout, ConnectionResetError):
                break
            if not c:
                break
            chunks.append(c)
        return b"".join(chunks) or b"(connection closed by the server)"
    except (BrokenPipeError, ConnectionResetError):
        return b"(connection closed by the server)"
    finally:
        s.close()


def body_of(reply):
    return reply.partition(b"\r\n\r\n")[2]


def status_of(reply):
    m = re.match(rb"HTTP/1\.[01] (\d{3})", reply)
    return int(m.group(1)) if m else None


def case_huge(server):
    reply = raw_exchange(server, b"GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + b"a" * (1 << 20) + b"\r\n\r\n")
    check("huge header (1 MiB): refused or cut", status_of(reply) in (400, 413, 431, None) and b"<html" not in reply[:2000].lower(), reply[:100])
    reply = raw_exchange(server, b"GET / HTTP/1.1\r\nHost: x\r\n" + b"".join(b"X-%d: y\r\n" % i for i in range(20000)) + b"\r\n")
    check("20000 headers: refused or cut", status_of(reply) in (400, 413, 431, None), reply[:100])
    reply = raw_exchange(server, b"GET /" + b"a" * (1 << 20) + b" HTTP/1.1\r\nHost: x\r\n\r\n")
    check("1 MiB request line: refused or cut", status_of(reply) in (400, 404, 414, None), reply[:100])
    still_serving(server, "huge headers")
    # A body announced far larger than the limit: refused from the header, without reading it.
    body, headers = multipart([("big.db", b"")])
    head = (f"POST /api/upload HTTP/1.1\r\nHost: x\r\nContent-Type: {headers['Content-Type']}\r\n"
            f"Content-Length: {50 << 30}\r\n\r\n").encode()
    t = time.time()
    reply = raw_exchange(server, head + b"x" * 65536, read_timeout=15)
    check("50 GiB Content-Length: 413 at once", status_of(reply) == 413 and time.time() - t < 10, f"{reply[:15]!r}... {body_of(reply)[:200]!r} after {time.time() - t:.1f} s")
    if status_of(reply) == 413:
        text = reply.split(b"\r\n\r\n", 1)[-1]
        check("50 GiB Content-Length: the message names the limit", json_error(text) and re.search(rb"\d", text), text[:200])
    # A real body just over the limit.
    data = os.urandom(UPLOAD_LIMIT + 1024)
    status, b, _ = upload(server, [("big.db", data)])
    check("upload over the limit: 413 naming the limit", status == 413 and json_error(b) and (str(UPLOAD_LIMIT).encode() in b or b"MB" in b or b"MiB" in b or b"bytes" in b), f"HTTP {status} {b[:200]!r}")
    # Chunked body without end.
    reply = raw_exchange(server, b"POST /api/upload HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\nContent-Type: multipart/form-data; boundary=b\r\n\r\n"
                         + (b"100000\r\n" + b"z" * 0x100000 + b"\r\n") * 6, read_timeout=15)
    check("endless chunked body over the limit: refused", status_of(reply) in (400, 413, None), reply[:100])
    still_serving(server, "huge bodies")


def case_slow(server, clients=12, seconds=8):
    """Slowloris: clients that send a byte a second; others must be served meanwhile."""
    stop = threading.Event()
    closed = []

    def slow():
        s = socket.create_connection(("127.0.0.1", server.port), timeout=2)
        message = b"GET /api/info HTTP/1.1\r\nHost: x\r\nX-Slow: " + b"a" * 100
        try:
            for byte in message:
                if stop.is_set():
                    break
                s.sendall(bytes([byte]))
                time.sleep(1)
            closed.append(False)
        except OSError:
            closed.append(True)
        finally:
            s.close()

    threads = [threading.Thread(target=slow, daemon=True) for _ in range(clients)]
    for t in threads:
        t.start()
    time.sleep(1.5)
    worst = 0
    failures = 0
    for _ in range(seconds * 2):
        t = time.time()
        try:
            s, _, _ = server.get("/api/info", timeout=5)
            failures += s != 200
        except OSError:
            failures += 1
        worst = max(worst, time.time() - t)
        time.sleep(0.5)
    check(f"slowloris ({clients} clients, a byte a second): others served", failures == 0 and worst < 2, f"{failures} failures, worst {worst:.2f} s")
    stop.set()
    for t in threads:
        t.join(5)


def case_leaks(server, fds_before):
    time.sleep(IDLE_SECONDS + 2)
    # The idle sweep may run on a timer: give it a few more seconds, then look.
    deadline = time.time() + 15
    left = None
    while time.time() < deadline:
        # The server's own folder (TMPDIR/benchlog-serve-XXXXXX) stays while it runs; nothing in it.
        left = [os.path.join(d, f) for d, ds, fs in os.walk(server.tmpdir) for f in fs + [x for x in ds if not x.startswith("benchlog-serve-")]]
        if not left:
            break
        time.sleep(1)
    check("temp dir empty after the idle time", not left, str(left[:5]))
    fds = server.fds()
    check("no fd growth", fds <= fds_before + 2, f"{fds_before} fds before, {fds} after")
    s, _, _ = server.get("/")
    check("the server still serves at the end", s == 200, f"HTTP {s}")
    check("the server did not exit", server.proc.poll() is None, str(server.proc.returncode))


def main():
    global ARGS
    p = argparse.ArgumentParser()
    p.add_argument("--benchlog", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--shared", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--only", default="")
    ARGS = p.parse_args()
    shutil.rmtree(ARGS.work, ignore_errors=True)
    os.makedirs(ARGS.work)
    tmpdir = os.path.join(ARGS.work, "tmp")
    os.makedirs(tmpdir)
    served = make_database(os.path.join(ARGS.work, "served.db"))
    server = Server(ARGS.benchlog, served, tmpdir)
    try:
        server.get("/api/info")
        fds_before = server.fds()
        cases = [("uploads", lambda: case_uploads(server, ARGS.work)), ("names", lambda: case_names(server, ARGS.work)),
                 ("isolation", lambda: case_isolation(server, ARGS.work)), ("paths", lambda: case_paths(server)),
                 ("huge", lambda: case_huge(server)), ("slow", lambda: case_slow(server))]
        for name, run in cases:
            if ARGS.only and name != ARGS.only:
                continue
            try:
                run()
            except Exception as e:  # a case that throws is a failure, the others still run
                check(f"{name}: ran to the end", False, repr(e))
        case_leaks(server, fds_before)
        with open(server.log_path) as f:
            log = f.read()
        check("the server logged no crash", not re.search(r"terminate called|Segmentation|AddressSanitizer|runtime error", log), log[-500:])
    finally:
        server.stop()
    left = os.listdir(tmpdir)
    check("temp dir removed when the server stops", not left, str(left))
    failed = sum(1 for _, ok in results if not ok)
    print(f"{len(results) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
