#!/usr/bin/env python3
"""Recovery time per flight service: SIGKILL -> the restarted process answering again, median of N kills each.

Starts the real graph (deploy/gnc-launch, default graph) on a private domain, flies the 93-min eigenaxis maneuver in
lockstep, and SIGKILLs each flight service N times in turn (3 s apart). Per kill it reads from the launcher's output
the time from the fault to the new process ("restarted ... X s after the fault") and from its start to its first
health sample ("alive (Y s after its start)": the runtime restores the checkpoint before its loop runs, so this is
the first moment it answers). Prints the median and range of X + Y per service. The maneuver is not judged here
(tests/integration/graph/test_faults.py does that).

Usage: python3 bench/recovery/recovery.py [--kills 5] [--bin-dir build/bin] [--domain 80]
"""
import argparse
import os
import re
import signal
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "tests", "integration", "graph"))
import test_graph as g  # noqa: E402  (the graph tests' harness: launcher, watch, cleanup)

FLIGHT = ("actuator-sim", "attitude-planner", "thermal-monitor", "ephemeris")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--kills", type=int, default=5)
    ap.add_argument("--bin-dir", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--domain", type=int, default=80)
    args = ap.parse_args()
    g.DOMAINS["recovery"] = args.domain
    c = g.Case("recovery", args.bin_dir, REPO)
    failed = True
    try:
        w = c.watch()
        c.start_graph()
        w.wait_sim_time(5.0, 60)
        rc, _ = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", "eigenaxis", "--duration-min", "93",
                              "--start", "now"], c.new_id("eig"), timeout_s=60)
        g.check(rc == 0, f"maneuver exited {rc}")
        results = {n: [] for n in FLIGHT}
        for round_ in range(args.kills):
            for name in FLIGHT:
                old = c.pids()[name]
                n_restarts = len(re.findall(rf"^\[launcher\] +{name} restarted", c.launcher_output(), re.M))
                n_alive = len(re.findall(rf"^\[launcher\] +{name} alive \(", c.launcher_output(), re.M))
                os.kill(old, signal.SIGKILL)
                c.wait_for(f"{name} alive again", lambda: len(re.findall(
                    rf"^\[launcher\] +{name} alive \(", c.launcher_output(), re.M)) > n_alive and len(re.findall(
                    rf"^\[launcher\] +{name} restarted", c.launcher_output(), re.M)) > n_restarts, 30)
                out = c.launcher_output()
                x = float(re.findall(rf"^\[launcher\] +{name} restarted \([^)]*\): ([0-9.]+) s after the fault", out, re.M)[-1])
                y = float(re.findall(rf"^\[launcher\] +{name} alive \(([0-9.]+) s after its start\)", out, re.M)[-1])
                results[name].append(x + y)
                print(f"round {round_ + 1} {name}: restarted {x:.2f} s after the kill, answering {y:.2f} s later", flush=True)
                time.sleep(3.0)
        print("\nrecovery (kill -> answering), seconds wall:")
        for name, r in results.items():
            print(f"  {name:17s} median {statistics.median(r):.2f}  min {min(r):.2f}  max {max(r):.2f}  (n={len(r)})")
        c.stop_graph(lockstep_gaps_allowed=True)
        failed = False
    finally:
        c.cleanup(failed)


if __name__ == "__main__":
    main()
