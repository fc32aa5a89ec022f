#!/usr/bin/env python3
"""The authenticated bus on the real service graph: only the project's identities take part, and each only as its
permissions (generated from deploy/graph/topology.json) allow.

The graph runs secured (the launcher's default) holding +XVV in lockstep. Then, from separate processes:
- unauthenticated participants (`--insecure`, i.e. no credentials at all): a ground command gets no ack and
  gnc-ground finds no service listening; a reader of attitude/state receives nothing; writers of attitude/command
  and attitude/state (bench_bus_latency as a rogue) match no reader;
- a participant whose identity and permissions come from another CA (a second PKI made by the same script, same
  subject names): the same -- authentication fails;
- the `viewer` identity: may read (receives attitude/state) but its ground/command writer is refused by the access
  control plugin, so it cannot command;
- the vehicle is unaffected throughout (tracking error within 0.5 deg, the hold command of the operator still
  COMPLETES afterwards, and no command of a rogue ever appears in the acks).

Usage: test_bus_security.py CASE --bin-dir DIR --repo DIR     (cases: see CASES)
Runs on the harness of tests/integration/graph/test_graph.py (private domain, cleanup of processes and /dev/shm).
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "graph"))
import test_graph as g  # noqa: E402

g.DOMAINS.update({"outsiders": 87})
WATCHDOG_S = 280


def run(c, argv, timeout_s=60):
    p = subprocess.run(argv, capture_output=True, text=True, env=c.env, timeout=timeout_s)
    return p.returncode, p.stdout + p.stderr


def samples(out):
    n = 0
    for line in out.splitlines():
        try:
            json.loads(line)
            n += 1
        except ValueError:
            pass
    return n


def case_outsiders(c):
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(20.0, 90)
    ground = c.ground_exe
    bench = os.path.join(c.bin_dir, "bench_bus_latency")
    dom = ["--domain", str(c.domain)]

    # no credentials at all
    rc, out = run(c, [ground, *dom, "--insecure", "--json", "--timeout-s", "10", "hold", "--id", "rogue-hold"])
    g.log(f"unauthenticated hold: exit {rc}: {out.strip()[-200:]}")
    g.check(rc != 0 and "no service is listening" in out, "an unauthenticated ground command found a listener")
    rc, out = run(c, [ground, *dom, "--insecure", "--json", "echo", "attitude/state", "--duration-s", "4"])
    g.check(samples(out) == 0, f"an unauthenticated reader received {samples(out)} attitude/state samples")
    for kind, topic in (("command", "attitude/command"), ("state", "attitude/state")):
        rc, out = run(c, [bench, "--role", "ping", "--insecure", *dom, "--type", kind, "--ping-topic", topic,
                          "--pong-topic", "ephemeris/state", "--match-timeout-s", "5", "--quiet"])
        g.log(f"unauthenticated {topic} writer: exit {rc}: {out.strip()[-160:]}")
        g.check(rc == 3 and "no pong matched" in out, f"an unauthenticated {topic} writer matched (exit {rc})")

    # an identity from another CA, with the very same subject names
    with tempfile.TemporaryDirectory(prefix="rogue-pki-") as rogue:
        subprocess.run([os.path.join(c.repo, "deploy", "security", "make-pki.sh"), rogue], check=True,
                       capture_output=True, env=c.env, timeout=120)
        rc, out = run(c, [ground, *dom, "--pki-dir", rogue, "--json", "--timeout-s", "10", "hold", "--id", "foreign-hold"])
        g.log(f"other-CA hold: exit {rc}: {out.strip()[-200:]}")
        g.check(rc != 0 and "no service is listening" in out, "a ground command from another CA found a listener")
        rc, out = run(c, [ground, *dom, "--pki-dir", rogue, "--json", "echo", "attitude/state", "--duration-s", "4"])
        g.check(samples(out) == 0, f"a reader from another CA received {samples(out)} attitude/state samples")

    # the viewer watches but cannot command
    rc, out = run(c, [ground, *dom, "--identity", "viewer", "--json", "--timeout-s", "10", "hold", "--id", "viewer-hold"])
    g.log(f"viewer hold: exit {rc}: {out.strip()[-200:]}")
    g.check(rc == 2 and "cannot create writer for ground/command" in out, "the viewer could create a command writer")
    rc, out = run(c, [ground, *dom, "--identity", "viewer", "--json", "echo", "attitude/state", "--count", "5"])
    g.check(rc == 0 and samples(out) == 5, f"the viewer could not read attitude/state (exit {rc}, {samples(out)} samples)")

    # the operator still commands, nothing of the outsiders reached a service, the vehicle never moved
    rc, out = c.command(w, ["hold", "--wait"], c.new_id("hold"), timeout_s=60)
    g.check(rc == 0, f"the operator's hold exited {rc}: {out}")
    for rogue_id in ("rogue-hold", "foreign-hold", "viewer-hold"):
        g.check(not w.acks(rogue_id), f"{rogue_id} was acknowledged by a service")
    worst = max(e["attitude_error_deg"] for e in w.events("attitude"))
    g.log(f"worst tracking error while the outsiders tried: {worst:.3f} deg")
    g.check(worst <= 0.5, f"the vehicle left its hold: tracking error {worst:.3f} deg")
    c.stop_graph()


CASES = {"outsiders": case_outsiders}


if __name__ == "__main__":
    g.run_case(CASES, lambda case: WATCHDOG_S, __doc__)
