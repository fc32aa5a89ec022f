#!/usr/bin/env python3
"""Configuration of deploy/gnc-launch against fake services: a service's configuration error stops the graph, real-time
priorities, bad graph and monitor files refused with the key named, and the repository's default graph.

Usage: test_launcher_config.py CASE   (cases: see CASES at the bottom; the harness: launcher_box.py).
"""
import json
import os
import re
import subprocess
import sys

from launcher_box import check, Box, service_lines, REPO, LAUNCHER, MARKER_VAR, HERE, run_cases


def case_config_error():
    """A service exiting with code 2 is not restarted: the graph is stopped cleanly, one line names the service,
    its code and its last output, and the launcher exits 3."""
    with Box("config-error") as box:
        run = box.launch("--set", "oneshot.exit-code=2", "--set", "oneshot.exit-message=error: no such option --frob")
        check(run.wait() == 3, f"exit code {run.proc.returncode}, expected 3")
        out = run.output()
        lines = [l for l in out.splitlines() if "configuration error: " in l]
        check(len(lines) == 1 and re.fullmatch(
            r"\[launcher\] +configuration error: oneshot exited with code 2, not restarted; its last output: "
            r".*oneshot exiting with code 2 \| error: no such option --frob", lines[0]), f"error line: {lines}")
        check(re.search(r"^\[launcher\] +configuration error in oneshot: stopping \d+ process group\(s\)$", out, re.M),
              "the graph was not stopped")
        check(run.log("oneshot").count("oneshot up ") == 1, "oneshot (exit 2) was restarted")
        for name in ("alpha", "beta"):
            check(re.search(rf"^\[launcher\] +{name} stopped \(", out, re.M), f"{name} was not stopped")
        check("SIGKILL" not in out, "the stop was not clean")
        box.assert_nothing_left()


def rt_permitted(priority):
    """Whether this process may use SCHED_FIFO (root without CAP_SYS_NICE in a container may not)."""
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
        os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
        return True
    except OSError:
        return False


def case_rt_priority():
    """--rt-priority P: every service runs at SCHED_FIFO P (children reset to normal), the scenario at normal
    priority; where real-time scheduling is not permitted, a warning and every service still starts."""
    with Box("rt-priority") as box:
        script = 'cat "$GNC_PID_FILE"; chrt -p $$'
        run = box.launch("--rt-priority", "7", "--run-after", script)
        check(run.wait() == 0, f"exit code {run.proc.returncode}:\n{run.output()}")
        out = run.output()
        scenario = service_lines(out, "scenario")
        listed = dict(line.split() for line in scenario if len(line.split()) == 2 and line.split()[1].isdigit())
        check(set(listed) == {"alpha", "beta"}, f"the scenario did not list the services: {scenario}")
        check(any("SCHED_OTHER" in line for line in scenario), f"the scenario is not at normal priority: {scenario}")
        if rt_permitted(7):
            check("services run at SCHED_FIFO priority 7" in out, f"no SCHED_FIFO line:\n{out}")
            # the launcher wrote each service's scheduling policy before the scenario ran: read it from /proc
            for name, pid in listed.items():
                check(f"{name} policy=FIFO priority=7" in out, f"{name} (pid {pid}) was not at SCHED_FIFO 7:\n{out}")
        else:
            check("not permitted" in out and "services run at normal priority" in out, f"no warning:\n{out}")
        box.assert_nothing_left(pids=[int(p) for p in listed.values()])


def case_bad_graph():
    """Malformed graphs and arguments: exit code 2, exactly one 'gnc-launch: error:' line, nothing started."""
    ok = {"name": "a", "executable": "fake_service.py"}

    def graph(**changes):
        return {"services": [dict(ok, **changes)]}

    cases = [
        ("not json", '{"services": [', [], "invalid JSON at line 1 column 15"),
        ("top level list", [ok], [], "top level must be an object"),
        ("unknown top key", {"services": [ok], "servics": []}, [], "unknown top-level key 'servics'"),
        ("empty services", {"services": []}, [], "'services' must be a non-empty list"),
        ("unknown key", graph(restrat={}), [], "services[0] (a): unknown key 'restrat'"),
        ("no executable", {"services": [{"name": "a"}]}, [], "missing required key 'executable'"),
        ("args string", graph(args="--x 1"), [], "'args' must be a list of strings"),
        ("args number", graph(args=["--rate", 10]), [], "'args' must be a list of strings"),
        ("bad policy", graph(restart={"policy": "sometimes"}), [], "restart.policy must be one of always, on-failure"),
        ("bad backoff", graph(restart={"backoff_initial_s": -1}), [], "restart.backoff_initial_s must be a number"),
        ("max below initial", graph(restart={"backoff_initial_s": 2, "backoff_max_s": 1}), [], "is below"),
        ("bad max_restarts", graph(restart={"max_restarts": 1.5}), [], "restart.max_restarts must be an integer"),
        ("unknown restart key", graph(restart={"delay": 1}), [], "unknown key 'restart.delay'"),
        ("duplicate", {"services": [ok, ok]}, [], "name 'a' is used twice"),
        ("reserved", graph(name="launcher"), [], "name 'launcher' is reserved"),
        ("bad name", graph(name="a.b"), [], "name must be 1-32 letters"),
        ("unknown dep", graph(depends_on=["nope"]), [], "depends_on names unknown service 'nope'"),
        ("cycle", {"services": [dict(ok, depends_on=["b"]), dict(ok, name="b", depends_on=["a"])]}, [],
         "depends_on has a cycle among a, b"),
        ("optional string", graph(optional="yes"), [], "'optional' must be true or false"),
        ("missing exe", graph(executable="missing-exe"), [], "executable " + os.path.join(HERE, "missing-exe") +
         " not found"),
        ("placeholder", graph(args=["--d", "{domian}"]), [], "unknown placeholder '{domian}'"),
        ("set service", graph(), ["--set", "nosuch.rate-hz=1"], "no service 'nosuch' in the graph"),
        ("set syntax", graph(), ["--set", "a=1"], "expected service.arg=value"),
        ("set domain", graph(), ["--set", "a.domain=3"], "use --domain"),
        ("domain", graph(), ["--domain", "999"], "not a DDS domain id"),
        ("no graph", None, [], "cannot read graph file"),
        ("not executable", graph(executable="plain.txt"), ["--bin-dir", "{tmp}"], "plain.txt is not executable"),
        ("unknown host", graph(), ["--host", "moon", "--address", "flight=10.0.0.1"], "--host 'moon': not a host of"),
        ("host address missing", graph(), ["--host", "flight", "--address", "flight=10.0.0.1"], "missing: ground"),
        ("address without host", graph(), ["--address", "flight=10.0.0.1"], "--address needs --host"),
        ("address syntax", graph(), ["--host", "flight", "--address", "10.0.0.1"], "expected HOST=IPv4"),
        ("address not IPv4", graph(), ["--host", "flight", "--address", "flight=10.0.0", "--address", "ground=10.0.0.2"],
         "'10.0.0' is not an IPv4 address"),
        ("address of a non-host", graph(), ["--host", "flight", "--address", "flight=10.0.0.1", "--address",
                                            "ground=10.0.0.2", "--address", "moon=10.0.0.3"], "--address moon=...: not a host"),
        ("one address, two hosts", graph(), ["--host", "flight", "--address", "flight=10.0.0.1", "--address",
                                             "ground=10.0.0.1"], "10.0.0.1 given for two hosts"),
        ("nothing placed here", graph(), ["--host", "flight", "--address", "flight=10.0.0.1", "--address",
                                          "ground=10.0.0.2"], "--host flight: no service of"),
        ("topology without hosts", graph(), ["--host", "flight", "--address", "flight=10.0.0.1", "--topology",
                                             "{tmp}/plain.txt"], "cannot read the topology"),
    ]
    with Box("bad-graph") as box:
        expect_usage_errors(box, cases)


def expect_usage_errors(box, cases):
    """Each (what, graph content, extra args, fragment) must give exit code 2 and exactly one
    'gnc-launch: error:' line containing fragment, with nothing started and no log dir or pid file made."""
    with open(os.path.join(box.tmp, "plain.txt"), "w") as f:
        f.write("not a program\n")
    failures = []
    for i, (what, content, args, fragment) in enumerate(cases):
        path = os.path.join(box.tmp, f"graph{i}.json")
        if content is not None:
            with open(path, "w") as f:
                f.write(content if isinstance(content, str) else json.dumps(content))
        log_dir, pid_file = os.path.join(box.tmp, f"logs{i}"), os.path.join(box.tmp, f"pids{i}")
        argv = [LAUNCHER, "--graph", path, "--bin-dir", HERE, "--log-dir", log_dir, "--pid-file", pid_file]
        argv += [a.replace("{tmp}", box.tmp) for a in args]
        res = subprocess.run(argv, capture_output=True, text=True, timeout=30, stdin=subprocess.DEVNULL,
                             env=dict(os.environ, **{MARKER_VAR: box.marker.decode()}))
        err = res.stderr.splitlines()
        if not (res.returncode == 2 and len(err) == 1 and err[0].startswith("gnc-launch: error: ")
                and fragment in err[0] and not res.stdout and not os.path.exists(log_dir)
                and not os.path.exists(pid_file)):
            failures.append(f"{what}: rc={res.returncode} stdout={res.stdout!r} stderr={res.stderr!r} "
                            f"(expected rc 2 and one line containing {fragment!r})")
    check(not failures, "\n".join(failures))
    box.assert_nothing_left()


def case_bad_monitor():
    """The graph file's 'monitor' object is validated like the services: exit code 2, one line naming the key."""
    ok = {"name": "a", "executable": "fake_service.py"}
    monitor = {"executable": "fake_monitor.py", "args": ["--domain", "{domain}", "watch"]}

    def graph(**changes):
        return {"services": [ok], "monitor": dict(monitor, **changes)}

    cases = [
        ("not an object", {"services": [ok], "monitor": ["fake_monitor.py"]}, [], "monitor: must be an object"),
        ("unknown key", graph(grace_s=1), [], "unknown key 'monitor.grace_s' (allowed: args, executable"),
        ("no executable", {"services": [ok], "monitor": {"args": []}}, [],
         "missing required key 'monitor.executable'"),
        ("executable number", graph(executable=3), [], "'monitor.executable' must be a non-empty string"),
        ("args string", graph(args="watch --json"), [], "'monitor.args' must be a list of strings"),
        ("placeholder", graph(args=["{bindir}/x"]), [], "unknown placeholder '{bindir}' in monitor.args"),
        ("grace string", graph(lost_grace_s="2"), [], "'monitor.lost_grace_s' must be a number of seconds > 0"),
        ("grace zero", graph(lost_grace_s=0), [], "'monitor.lost_grace_s' must be a number of seconds > 0"),
        ("grace bool", graph(lost_grace_s=True), [], "'monitor.lost_grace_s' must be a number of seconds > 0"),
        ("startup negative", graph(startup_timeout_s=-1), [],
         "'monitor.startup_timeout_s' must be a number of seconds > 0 or null (none)"),
        ("stale null", graph(stale_lost_s=None), [], "'monitor.stale_lost_s' must be a number of seconds > 0"),
        ("missing exe", graph(executable="no-such-monitor"), [],
         "monitor: executable " + os.path.join(HERE, "no-such-monitor") + " not found"),
        ("not executable", graph(executable="plain.txt"), ["--bin-dir", "{tmp}"], "plain.txt is not executable"),
    ]
    with Box("bad-monitor") as box:
        expect_usage_errors(box, cases)


def case_default_graph():
    """deploy/graph/default.json starts docs/design.md §2's services (fakes under their names) with the right args, each
    with the launch's state dir, and gnc-ground (the fake monitor) as the liveliness monitor."""
    with Box("default-graph") as box:
        bin_dir = os.path.join(box.tmp, "bin")
        os.makedirs(bin_dir)
        for exe in ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner", "gnc-record", "gnc-console"):
            os.symlink(os.path.join(HERE, "fake_service.py"), os.path.join(bin_dir, exe))
        os.symlink(os.path.join(HERE, "fake_monitor.py"), os.path.join(bin_dir, "gnc-ground"))
        default = os.path.join(REPO, "deploy", "graph", "default.json")
        # the scenario lists the running services, then waits (bounded) until the fakes have printed their args
        script = ('cat "$GNC_PID_FILE"; for i in $(seq 200); do n=0; '
                  'for s in ephemeris actuator-sim thermal-monitor attitude-planner recorder console; do '
                  'grep -qs " up pid=" "$GNC_LOG_DIR/$s.log" && n=$((n + 1)); done; '
                  '[ $n = 6 ] && exit 0; sleep 0.1; done; exit 1')
        run = box.launch("--set", "ephemeris.beta-deg=-30", "--run-after", script, graph=default, bin_dir=bin_dir)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        out = run.output()
        listed = sorted(line.split()[0] for line in service_lines(out, "scenario"))
        check(listed == ["actuator-sim", "attitude-planner", "console", "ephemeris", "recorder", "thermal-monitor"],
              f"services up during the scenario: {listed}")
        check(re.search(r"^\[launcher\] +rendezvous-planner skipped: optional, .*gnc-rendezvous-planner not found$",
                        out, re.M), "missing optional rendezvous planner not reported")
        config = os.path.join(REPO, "deploy", "config", "iss.json")
        check(f"domain=97 config={config} extra=--time-scale 0 --rate-hz 10 --beta-deg -30" in run.log("ephemeris"),
              "ephemeris args wrong: " + run.log("ephemeris")[:400])
        check("extra=--initial-attitude +XVV" in run.log("actuator-sim"), "actuator-sim args wrong")
        recording = os.path.join(run.log_dir, "state", "recording.db3")
        check(f"extra=--out {recording} --append" in run.log("recorder"), "recorder args wrong: " + run.log("recorder")[:400])
        started = [m.group(1) for m in re.finditer(r"^\[launcher\] +(\S+) started", out, re.M)]
        check(started[-1] == "ephemeris", f"the clock master must start last (after its readers): {started}")
        state = os.path.join(run.log_dir, "state")
        for name in ("ephemeris", "actuator-sim", "thermal-monitor", "attitude-planner", "recorder", "console"):
            check(f" --state-dir {state}" in run.log(name) and "restored count=0" in run.log(name),
                  f"{name} did not get --state-dir {state}: " + run.log(name)[:400])
        check(re.search(rf"^\[launcher\] +monitor started \(pid \d+\): {re.escape(bin_dir)}/gnc-ground --domain 97 "
                        r"watch --liveliness --json$", out, re.M), "the monitor is not gnc-ground watch --liveliness --json")
        with open(default) as f:
            grace = json.load(f)["monitor"]["lost_grace_s"]
        check(f"hang detection: a service lost for {grace:g} s is SIGKILLed and restarted (actuator-sim, thermal-monitor, "
              "attitude-planner, recorder, console, ephemeris)" in out,
              f"hang detection not on for the flight services, the recorder and the console (grace {grace:g} s)")

        os.symlink(os.path.join(HERE, "fake_service.py"), os.path.join(bin_dir, "gnc-rendezvous-planner"))
        # The scenario waits (bounded) for the optional service's first lines: it starts last, and a loaded machine
        # may not have run its interpreter yet when the pid file is read.
        wait_rdv = ('for i in $(seq 100); do grep -q "restored count" "$GNC_LOG_DIR/rendezvous-planner.log" 2>/dev/null'
                    ' && break; sleep 0.1; done; cat "$GNC_PID_FILE"')
        full = box.launch("--run-after", wait_rdv, graph=default, bin_dir=bin_dir, name="full")
        check(full.wait() == 0, f"exit code {full.proc.returncode}, expected 0")
        check("rendezvous-planner" in [line.split()[0] for line in service_lines(full.output(), "scenario")],
              "rendezvous-planner not started although its executable exists")
        check("restored count=0" in full.log("rendezvous-planner"), "rendezvous-planner did not get --state-dir: " + full.log("rendezvous-planner")[-600:])
        box.assert_nothing_left()


def case_host_placement():
    """--host NAME --address HOST=IPv4 ...: only the services the topology places on NAME start, each (and the monitor)
    with UDP on this host's address and the other host as its discovery peer; the ground host's processes without
    shared memory; the scenario's tools get the same through the environment."""
    with Box("host-placement") as box:
        bin_dir = os.path.join(box.tmp, "bin")
        os.makedirs(bin_dir)
        for exe in ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner", "gnc-record",
                    "gnc-console"):
            os.symlink(os.path.join(HERE, "fake_service.py"), os.path.join(bin_dir, exe))
        os.symlink(os.path.join(HERE, "fake_monitor.py"), os.path.join(bin_dir, "gnc-ground"))
        default = os.path.join(REPO, "deploy", "graph", "default.json")
        addresses = ["--address", "flight=10.9.0.1", "--address", "ground=10.9.0.2"]
        expected = {"flight": (["actuator-sim", "attitude-planner", "ephemeris", "recorder", "thermal-monitor"],
                               "--udp-interface 10.9.0.1 --peer 10.9.0.2"),
                    "ground": (["console"], "--udp-interface 10.9.0.2 --peer 10.9.0.1 --no-shared-memory")}
        for host, (services, transport) in expected.items():
            script = ('cat "$GNC_PID_FILE"; echo "env $GNC_UDP_INTERFACE/$GNC_PEERS"; for i in $(seq 200); do n=0; '
                      f'for s in {" ".join(services)}; do grep -qs " up pid=" "$GNC_LOG_DIR/$s.log" && n=$((n + 1)); '
                      f'done; [ $n = {len(services)} ] && exit 0; sleep 0.1; done; exit 1')
            run = box.launch("--host", host, *addresses, "--run-after", script, graph=default, bin_dir=bin_dir, name=host)
            check(run.wait() == 0, f"{host}: exit code {run.proc.returncode}, expected 0:\n{run.output()[-2000:]}")
            out = run.output()
            listed = sorted(line.split()[0] for line in service_lines(out, "scenario") if not line.startswith("env "))
            check(listed == services, f"{host}: services up {listed}, expected {services}")
            for name in services:
                check(transport in run.log(name), f"{host}: {name} was not given '{transport}': " + run.log(name)[:500])
            check(re.search(rf"^\[launcher\] +monitor started \(pid \d+\): \S+/gnc-ground {re.escape(transport)} "
                            r"--domain 97 watch", out, re.M), f"{host}: the monitor did not get '{transport}'")
            own, peer = transport.split()[1], transport.split()[3]
            check(f"env {own}/{peer}" in out, f"{host}: the scenario's environment lacks the transport ({own}, {peer})")
        box.assert_nothing_left()


CASES = {name[len("case_"):]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(run_cases(CASES, "test_launcher_config.py"))
