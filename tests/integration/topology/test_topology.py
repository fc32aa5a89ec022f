#!/usr/bin/env python3
"""deploy/graph/topology.json is the one place that says who talks to whom. This test checks the other two
places against it: the services' code (each service refuses to start, exit 2, when the endpoints it creates
differ from its topology entry -- proven here both ways: every real service starts with the real file, and each
one exits 2 naming the topic when one of its reads or writes is removed from a copy), and the service table of
docs/architecture.md.

Usage: test_topology.py CASE --bin-dir DIR --repo DIR     (cases: docs, code)
Standard library only. Services run on private domain 99 for at most a few seconds each.
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time

DOMAIN = 99
SERVICES = ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner", "gnc-rendezvous-planner",
            "gnc-record")


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


def load(repo):
    with open(os.path.join(repo, "deploy", "graph", "topology.json"), encoding="utf-8") as f:
        return json.load(f)


def docs_table(repo):
    """{service: (reads, writes)} from the service table of docs/architecture.md."""
    rows = {}
    with open(os.path.join(repo, "docs", "architecture.md"), encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^\|\s*`(gnc-[a-z-]+)`\s*\|([^|]*)\|([^|]*)\|", line)
            if m:
                topics = lambda cell: set(re.findall(r"`([a-z]+/[a-z]+)`", cell))
                rows.setdefault(m.group(1), (topics(m.group(2)), topics(m.group(3))))  # the first table: services and topics
    return rows


def case_docs(args):
    topo = load(args.repo)
    rows = docs_table(args.repo)
    for name in SERVICES:
        entry = topo["participants"][name]
        check(name in rows, f"docs/architecture.md has no row for {name}")
        reads, writes = rows[name]
        check(reads == set(entry["reads"]), f"{name} reads: docs {sorted(reads)} vs topology {sorted(entry['reads'])}")
        check(writes == set(entry["writes"]), f"{name} writes: docs {sorted(writes)} vs topology {sorted(entry['writes'])}")
    print("docs/architecture.md agrees with topology.json for", len(SERVICES), "services")


def start(binary, topology, tmp):
    env = dict(os.environ, GNC_TOPOLOGY=topology)
    os.makedirs(tmp, exist_ok=True)
    # The recorder needs a file to record into; --append lets the broken-topology runs reuse it.
    extra = ["--out", os.path.join(tmp, "recording.db3"), "--append"] if binary.endswith("gnc-record") else []
    return subprocess.Popen([binary, "--domain", str(DOMAIN), "--state-dir", tmp, *extra], env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, start_new_session=True)


def settle(proc, seconds):
    """Exit code if the process ended within `seconds`, else None (then it is stopped)."""
    try:
        proc.wait(timeout=seconds)
        return proc.returncode
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait(timeout=10)
        return None


def case_code(args):
    topo = load(args.repo)
    with tempfile.TemporaryDirectory() as tmp:
        real = os.path.join(args.repo, "deploy", "graph", "topology.json")
        for name in SERVICES:
            proc = start(os.path.join(args.bin_dir, name), real, os.path.join(tmp, name))
            code = settle(proc, 3.0)
            out = proc.stdout.read()
            check(code is None, f"{name} with the real topology exited {code}:\n{out}")
            check("topology error" not in out, f"{name}: {out}")
        for name in SERVICES:
            for direction in ("reads", "writes"):
                entry = topo["participants"][name][direction]
                removable = [t for t in entry if t != "system/health"]
                if not removable:
                    continue      # the recorder writes only its health, which the runtime itself creates
                removed = removable[0]
                broken = json.loads(json.dumps(topo))
                broken["participants"][name][direction] = [t for t in entry if t != removed]
                path = os.path.join(tmp, f"{name}-{direction}.json")
                with open(path, "w", encoding="utf-8") as f:
                    json.dump(broken, f)
                proc = start(os.path.join(args.bin_dir, name), path, os.path.join(tmp, name + "-broken"))
                code = settle(proc, 10.0)
                out = proc.stdout.read()
                check(code == 2, f"{name} without '{removed}' in its {direction}: exit {code}, expected 2:\n{out}")
                check("topology error" in out and removed in out, f"{name}: the refusal does not name {removed}:\n{out}")
    print("every service starts with the topology and refuses a topology that omits one of its endpoints")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("case", choices=("docs", "code"))
    parser.add_argument("--bin-dir", default="build/bin")
    parser.add_argument("--repo", default=".")
    args = parser.parse_args()
    {"docs": case_docs, "code": case_code}[args.case](args)


if __name__ == "__main__":
    sys.exit(main())
