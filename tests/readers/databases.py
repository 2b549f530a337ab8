#!/usr/bin/python3
"""Builds one database per fixture, corpus and dialect log with `benchlog merge`
(the databases tests/readers checks the readers and the Planner Arena loader
against), and lists them in OUT/list.txt. Logs that benchlog refuses (invalid
corpus samples) are listed as skipped; there must be none among the fixtures.

  databases.py --benchlog EXE --source DIR --shared DIR --out DIR
"""
import argparse
import concurrent.futures
import os
import shutil
import subprocess
import sys


def logs(source, shared):
    groups = [("fixture", os.path.join(source, "fixtures", "valid")),
              ("public", os.path.join(shared, "corpus", "public")),
              ("dialect", os.path.join(shared, "corpus", "dialects"))]
    for prefix, folder in groups:
        for f in sorted(os.listdir(folder)):
            if f.endswith(".log"):
                yield f"{prefix}-{f[:-4]}", os.path.join(folder, f)


def main():
    ap = argparse.ArgumentParser()
    for a in ("--benchlog", "--source", "--shared", "--out"):
        ap.add_argument(a, required=True)
    args = ap.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    os.makedirs(args.out)

    def merge(item):
        name, log = item
        db = os.path.join(args.out, name + ".sqlite")
        r = subprocess.run([args.benchlog, "merge", "-q", "-d", db, log], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        return name, db, r.returncode, r.stderr

    built, failed = [], []
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for name, db, status, err in pool.map(merge, logs(args.source, args.shared)):
            if status == 0:
                built.append(db)
            elif status == 1 and not name.startswith("fixture-"):
                print(f"databases: skipped {name}: not a valid log")
            else:
                failed.append(f"{name}: merge exit {status}: {err.strip()}")
    with open(os.path.join(args.out, "list.txt"), "w") as f:
        f.write("".join(db + "\n" for db in built))
    print(f"databases: {len(built)} built in {args.out}")
    for f in failed:
        print("FAIL " + f)
    return 1 if failed or not built else 0


if __name__ == "__main__":
    sys.exit(main())
