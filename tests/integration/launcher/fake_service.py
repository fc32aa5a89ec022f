#!/usr/bin/env python3
"""A stand-in for a GN&C service, so the launcher can be tested without DDS.

It takes the service contract (--domain N --config FILE), echoes every other argument it got, prints a
tick line every --period seconds, and on demand exits after a while (with a message on stderr), ignores SIGTERM,
leaves a grandchild process in its process group (to prove the launcher cleans whole groups), keeps a start
counter in --state-dir (to prove the state survives a restart), or touches a heartbeat file per tick that
fake_monitor.py turns into liveliness events (to prove hangs are detected).
"""
import argparse
import os
import signal
import subprocess
import sys
import time


def say(name, text):
    # One write(2) per line: the grandchild shares this stdout pipe, and print() may write the text and its
    # newline separately, letting the other process's line land in between.
    sys.stdout.flush()
    os.write(sys.stdout.fileno(), f"{name} {text}\n".encode())


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--domain", required=True)
    p.add_argument("--config", required=True)
    p.add_argument("--name", default=os.path.basename(sys.argv[0]))
    p.add_argument("--period", type=float, default=0.2)
    p.add_argument("--exit-after", type=float, default=-1.0, help="exit after this many seconds (< 0: never)")
    p.add_argument("--exit-code", type=int, default=0)
    p.add_argument("--ignore-term", type=int, default=0)
    p.add_argument("--grandchild", type=int, default=0)
    p.add_argument("--exit-message", default="", help="print this on stderr before exiting")
    p.add_argument("--state-dir", help="count the starts in <state-dir>/<name>.count")
    p.add_argument("--heartbeat-dir", help="touch <heartbeat-dir>/<executable>.<pid>.alive at every tick")
    p.add_argument("--alive-after", type=float, default=0.0, help="first heartbeat after this many seconds")
    p.add_argument("--role", default="service")
    opts, extra = p.parse_known_args()

    if opts.role == "grandchild":
        signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
        say(opts.name, f"grandchild pid={os.getpid()} pgid={os.getpgrp()}")
        while True:
            time.sleep(1)

    def on_term(*_):
        if opts.ignore_term:
            say(opts.name, "ignoring SIGTERM")
        else:
            say(opts.name, "got SIGTERM, exiting")
            sys.exit(0)

    signal.signal(signal.SIGTERM, on_term)
    say(opts.name, f"up pid={os.getpid()} domain={opts.domain} config={opts.config} extra={' '.join(extra)}")
    policy_id = os.sched_getscheduler(0) & ~getattr(os, "SCHED_RESET_ON_FORK", 0)
    policy = {os.SCHED_OTHER: "OTHER", os.SCHED_FIFO: "FIFO", os.SCHED_RR: "RR"}.get(policy_id, "?")
    say(opts.name, f"policy={policy} priority={os.sched_getparam(0).sched_priority}")
    if opts.grandchild:
        subprocess.Popen([sys.executable, os.path.realpath(__file__), "--role", "grandchild", "--name", opts.name,
                          "--domain", opts.domain, "--config", opts.config])
    print(f"{opts.name} to stderr", file=sys.stderr, flush=True)
    if opts.state_dir:
        say(opts.name, f"restored count={count_start(opts.state_dir, opts.name)}")
    start, tick = time.monotonic(), 0
    while opts.exit_after < 0 or time.monotonic() - start < opts.exit_after:
        say(opts.name, f"tick {tick}")
        if opts.heartbeat_dir and time.monotonic() - start >= opts.alive_after:
            heartbeat(opts.heartbeat_dir)
        tick += 1
        time.sleep(opts.period)
    say(opts.name, f"exiting with code {opts.exit_code}")
    if opts.exit_message:
        print(opts.exit_message, file=sys.stderr, flush=True)
    return opts.exit_code


def count_start(state_dir, name):
    """The starts counted before this one (0 in a fresh state dir); this start is counted atomically."""
    path = os.path.join(state_dir, name + ".count")
    try:
        with open(path) as f:
            before = int(f.read())
    except FileNotFoundError:
        before = 0
    with open(path + ".tmp", "w") as f:
        f.write(f"{before + 1}\n")
    os.replace(path + ".tmp", path)
    return before


def heartbeat(directory):
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, f"{os.path.basename(sys.argv[0])}.{os.getpid()}.alive")
    with open(path, "a"):
        os.utime(path)


if __name__ == "__main__":
    sys.exit(main())
