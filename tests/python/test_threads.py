"""Several Python threads validating, reading and merging at once (the GIL is released
inside): every result equals the one a single thread gets."""

import threading

import benchlog
from conftest import CORPUS, INVALID, VALID, tables

LOGS = VALID + INVALID[:30] + CORPUS


def test_threads_validate_read_and_merge_at_once(tmp):
    expected = {p: [d.to_dict() for d in benchlog.validate(p).diagnostics] for p in LOGS}
    valid = [p for p in VALID if benchlog.validate(p).valid][:16]
    alone = tmp / "alone.db"
    benchlog.merge(alone, valid)
    failures = []

    def validating(offset):
        for p in LOGS[offset:] + LOGS[:offset]:
            if [d.to_dict() for d in benchlog.validate(p).diagnostics] != expected[p]:
                failures.append(f"validate {p}")

    def reading():
        for p in valid:
            benchlog.read(p).runs()

    def merging(database, logs):
        try:
            benchlog.merge(database, logs)
        except Exception as e:   # reported below
            failures.append(f"merge {database}: {e}")

    shared = tmp / "shared.db"
    threads = [threading.Thread(target=validating, args=(k * 7,)) for k in range(3)]
    threads += [threading.Thread(target=reading)]
    # Two threads into one database (each log once, in two halves), two into their own.
    threads += [threading.Thread(target=merging, args=(shared, valid[0::2])), threading.Thread(target=merging, args=(shared, valid[1::2]))]
    threads += [threading.Thread(target=merging, args=(tmp / f"own{k}.db", valid)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert failures == []
    for k in range(2):
        assert tables(tmp / f"own{k}.db")["runs"] == tables(alone)["runs"]
    columns, rows = tables(shared)["benchlog_logs"]
    assert len(rows) == len(valid)
    runs = tables(shared)["runs"][1]
    assert len(runs) == len(tables(alone)["runs"][1])
