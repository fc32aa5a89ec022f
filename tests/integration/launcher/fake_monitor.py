#!/usr/bin/env python3
"""A stand-in for `gnc-ground watch --alarms --json`, the launcher's liveliness monitor, without DDS.

Fake services started with --heartbeat-dir touch DIR/<executable>.<pid>.alive at every tick; each such file is
one "writer". Like the real monitor, this prints {"event":"liveliness","service":...,"alive":true} when a writer
is first seen fresh (or fresh again), and "alive":false once its file is older than --lease-s (a stopped or dead
process stops touching it: a dead one is reported lost too, one lease after its death, as DDS does). Other
arguments (--domain N watch --alarms --json) are accepted and ignored. --with-pid adds the writer's "pid". It also prints lines the launcher must
ignore: after every "alive": true, a line that is not JSON and an "alarm" event that would read as a loss.
"""
import argparse
import json
import os
import re
import sys
import time

WRITER_RE = re.compile(r"(.+)\.(\d+)\.alive")


def emit(obj):
    os.write(sys.stdout.fileno(), (json.dumps(obj) + "\n").encode())


def scan(directory, lease_s, with_pid, writers):
    """Report every writer whose freshness changed since the last scan."""
    try:
        names = os.listdir(directory)
    except OSError:
        return
    now = time.time()
    for name in names:
        m = WRITER_RE.fullmatch(name)
        if not m:
            continue
        try:
            fresh = now - os.stat(os.path.join(directory, name)).st_mtime < lease_s
        except OSError:
            continue
        if name not in writers and not fresh:
            continue   # a writer that died before this monitor started: never seen, never reported
        if writers.get(name) != fresh:
            writers[name] = fresh
            event = {"event": "liveliness", "service": m.group(1), "alive": fresh}
            emit(dict(event, pid=int(m.group(2))) if with_pid else event)
            if fresh:
                os.write(sys.stdout.fileno(), b"{not json\n")
                emit({"event": "alarm", "service": m.group(1), "alive": False})


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--heartbeat-dir")
    p.add_argument("--lease-s", type=float, default=1.0)
    p.add_argument("--period", type=float, default=0.1)
    p.add_argument("--with-pid", action="store_true")
    opts, _ = p.parse_known_args()
    os.write(sys.stdout.fileno(), f"fake monitor up pid={os.getpid()}\n".encode())
    writers = {}
    while True:
        if opts.heartbeat_dir:
            scan(opts.heartbeat_dir, opts.lease_s, opts.with_pid, writers)
        time.sleep(opts.period)


if __name__ == "__main__":
    sys.exit(main())
