#!/usr/bin/env python3
"""command_latency: what a ground command costs across the two-host split, with a clean and a lossy ground link.

The flight part of the graph runs in one network namespace (gnc-launch --host flight), every gnc-ground in another
(tests/integration/multihost: netns.py, test_two_hosts.py); for each link state -- clean, then LOSS % each way (netem
with DELAY ms where the kernel has it, else nftables loss alone) -- N commands `gnc-ground hold --wait` run one after
the other, each a new participant as an operator's command is: discovery, authentication and matching over the link,
the send, RECEIVED/ACCEPTED/COMPLETED back. Per link state: median, p95, p99 and max wall seconds from start to exit,
the copies gnc-ground wrote again itself (--resend-s) and the commands the harness had to send again from a new
gnc-ground, and the lockstep rate meanwhile. Needs root.
Usage: command_latency.py [--bin-dir build/bin] [--commands 20] [--loss 20] [--delay-ms 50]
"""
import argparse
import glob
import os
import statistics
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tests", "integration", "multihost"))
sys.path.insert(0, os.path.join(REPO, "tests", "integration", "graph"))
import graph_harness  # noqa: E402
from test_two_hosts import TwoHostCase, latest_sim_t  # noqa: E402

graph_harness.DOMAINS["bench_two_hosts"] = 112


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--commands", type=int, default=20)
    ap.add_argument("--loss", type=int, default=20)
    ap.add_argument("--delay-ms", type=int, default=50)
    a = ap.parse_args()
    c = TwoHostCase("bench_two_hosts", a.bin_dir, REPO)
    failed = True
    try:
        w = c.watch()
        c.start_graph(*c.flight_args)
        w.wait_sim_time(5.0, 90)
        rows = []
        for loss in (0, a.loss):
            applied = c.hosts.impair(loss, a.delay_ms) if loss else (c.hosts.clear_impairment() or (0, 0))
            resends0, sim0, t0 = c.resends, latest_sim_t(w), time.monotonic()
            took, copies = [], 0
            for _ in range(a.commands):
                start = time.monotonic()
                cmd_id = c.new_id("hold")
                rc, _ = c.command(w, ["hold", "--wait"], cmd_id, timeout_s=60)
                graph_harness.check(rc == 0, f"hold exited {rc}")
                took.append(time.monotonic() - start)
                for path in glob.glob(os.path.join(c.tmp, f"cmd-*-{cmd_id}-*.out")):
                    with open(path, errors="replace") as f:
                        copies += sum("resent (" in line for line in f)
            rate = (latest_sim_t(w) - sim0) * 10 / (time.monotonic() - t0)
            rows.append((applied, took, copies, c.resends - resends0, rate))
        c.hosts.clear_impairment()
        c.stop_graph()
        failed = False
    finally:
        c.cleanup(failed)
    print(f"{'link':<22} {'median s':>9} {'p95 s':>7} {'p99 s':>7} {'max s':>7} {'copies':>7} {'re-sent':>8} {'ticks/s':>8}")
    for (loss, delay), took, copies, resent, rate in rows:
        link = "clean" if not loss else f"{loss} % loss, {delay} ms"
        print(f"{link:<22} {statistics.median(took):9.2f} {percentile(took, 95):7.2f} {percentile(took, 99):7.2f} "
              f"{max(took):7.2f} {copies:7d} {resent:8d} {rate:8.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
