#!/usr/bin/python3
"""Runs Debian's ompl_benchmark_statistics on many logs in one interpreter.

Its imports (matplotlib, numpy) take seconds, reading a small log milliseconds, so
the script is loaded once and each log is read in a forked child exactly as the
command does it (delete the database, readBenchmarkLog, computeViews), under a
time limit because the reader can loop forever.

stdin: lines "MOVEIT<TAB>SECONDS<TAB>DATABASE<TAB>LOG" (MOVEIT is 0 or 1, SECONDS
the time limit); stdout: lines "STATUS<TAB>LOG" with STATUS 0 (read), 1 (the
reader raised) or 124 (timed out).
Usage: reference_reader.py [SCRIPT]
"""
import importlib.machinery
import importlib.util
import os
import signal
import sys
import time

script = sys.argv[1] if len(sys.argv) > 1 else '/usr/bin/ompl_benchmark_statistics'
loader = importlib.machinery.SourceFileLoader('ompl_benchmark_statistics', script)
spec = importlib.util.spec_from_loader(loader.name, loader)
reader = importlib.util.module_from_spec(spec)
loader.exec_module(reader)

for line in sys.stdin:
    moveit, seconds, database, log = line.rstrip('\n').split('\t')
    pid = os.fork()
    if pid == 0:
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), 1)   # "Processing ..." chatter
            if os.path.exists(database):
                os.unlink(database)
            reader.readBenchmarkLog(database, [log], moveit == '1')
            reader.computeViews(database, moveit == '1')
            status = 0
        except BaseException as e:   # what the command would die of
            sys.stderr.write('%s: %s: %s\n' % (log, type(e).__name__, e))
            status = 1
        sys.stderr.flush()
        os._exit(status)
    deadline = time.monotonic() + float(seconds)
    status = None
    while status is None:
        done, code = os.waitpid(pid, os.WNOHANG)
        if done:
            status = os.WEXITSTATUS(code) if os.WIFEXITED(code) else 1
        elif time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            status = 124
        else:
            time.sleep(0.005)
    print('%d\t%s' % (status, log), flush=True)
