#!/usr/bin/env python3
"""The systemd side of the installed graph, generated from the graph file the launcher runs (graph/default.json), so
that both say the same services with the same arguments:

  iss-gnc.target                          wants iss-gnc@<instance>.service for every service of the graph
  iss-gnc@<instance>.service.d/order.conf  After= its depends_on (the clock master starts after its lockstep peers)
  <instance>.env                          GNC_ARGS: the service's arguments ({state_dir}: the units' StateDirectory)
  conffiles                               the package's conffiles: these and graph.env in /etc/iss-gnc

<instance> is the executable's name without its 'gnc-' prefix (gnc-actuator-sim: actuator-sim), which the template
unit iss-gnc@.service runs as @BINDIR@/gnc-%i. @BINDIR@, @SYSCONFDIR@ and @DOCDIR@ are replaced by the install
prefix's directories at install time, when the prefix is known (cmake/GncInstallUnits.cmake).

usage: make_units.py --graph FILE --out DIR [--set SERVICE.ARG=VALUE ...]
"""
import argparse
import json
import os
import re
import sys

# deploy/launch in the source tree: the launcher's own rule for --set
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "launch"))
from graph_args import set_arg  # noqa: E402

STATE_DIR = "/var/lib/iss-gnc"   # StateDirectory=iss-gnc in iss-gnc@.service


def fail(msg):
    print(f"make_units.py: {msg}", file=sys.stderr)
    sys.exit(2)


def instance_of(executable):
    if not executable.startswith("gnc-"):
        fail(f"executable {executable!r}: the template unit runs gnc-<instance>, this name has no gnc- prefix")
    return executable[len("gnc-"):]


def service_args(service):
    out = []
    for arg in service.get("args", []):
        arg = arg.replace("{state_dir}", STATE_DIR)
        if "{" in arg:
            fail(f"{service['name']}: argument {arg!r}: only {{state_dir}} has a meaning under systemd")
        if re.search(r"\s", arg) or '"' in arg or "$" in arg:
            fail(f"{service['name']}: argument {arg!r}: an environment file's GNC_ARGS cannot carry it")
        out.append(arg)
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description="Generate the graph's systemd target, ordering drop-ins and "
                                            "per-service environment files from a graph file.")
    p.add_argument("--graph", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--set", action="append", default=[], metavar="SERVICE.ARG=VALUE")
    o = p.parse_args(argv)
    with open(o.graph) as f:
        services = json.load(f)["services"]
    by_name = {s["name"]: s for s in services}
    for item in o.set:
        m = re.fullmatch(r"([A-Za-z0-9_-]+)\.([A-Za-z0-9][A-Za-z0-9_-]*)=(\S+)", item)
        if not m or m.group(1) not in by_name:
            fail(f"--set {item!r}: expected SERVICE.ARG=VALUE for a service of the graph")
        set_arg(by_name[m.group(1)].setdefault("args", []), "--" + m.group(2), m.group(3))
    os.makedirs(o.out, exist_ok=True)
    units, envs = [], ["graph.env"]
    for s in services:
        instance = instance_of(s["executable"])
        unit = f"iss-gnc@{instance}.service"
        units.append(unit)
        envs.append(f"{instance}.env")
        with open(os.path.join(o.out, f"{instance}.env"), "w") as f:
            f.write(f"# gnc-{instance}'s arguments in the installed graph (made from {os.path.basename(o.graph)}); "
                    f"its unit is {unit}.\n"
                    f"# The DDS domain, the PKI and the mission file are set for every service in graph.env.\n"
                    f"GNC_ARGS=\"{' '.join(service_args(s))}\"\n")
        after = [f"iss-gnc@{instance_of(by_name[d]['executable'])}.service" for d in s.get("depends_on", [])]
        if after:
            drop_in = os.path.join(o.out, f"{unit}.d")
            os.makedirs(drop_in, exist_ok=True)
            with open(os.path.join(drop_in, "order.conf"), "w") as f:
                f.write(f"# {s['name']} starts after the services it depends on in the graph file.\n"
                        f"[Unit]\nAfter={' '.join(after)}\n")
    with open(os.path.join(o.out, "conffiles"), "w") as f:   # an operator's edits survive an upgrade
        f.write("".join(f"/etc/iss-gnc/{e}\n" for e in envs))
    with open(os.path.join(o.out, "iss-gnc.target"), "w") as f:
        f.write("[Unit]\n"
                "Description=iss-gnc GN&C service graph (ephemeris, actuators, thermal monitor, planners, recorder, "
                "console)\n"
                "Documentation=file:@DOCDIR@/deployment.md\n"
                f"Wants={' '.join(units)}\n"
                "After=network-online.target\n\n"
                "[Install]\nWantedBy=multi-user.target\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
