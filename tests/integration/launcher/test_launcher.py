#!/usr/bin/env python3
"""Lifecycle of deploy/gnc-launch against fake services (fake_service.py): logs, restarts with backoff, SIGTERM, a
restart in flight, the launcher itself killed, /dev/shm sweeps, stragglers, a scenario run after the graph, the
state directory.

Usage: test_launcher.py CASE   (cases: see CASES at the bottom; the harness: launcher_box.py).
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

from launcher_box import check, Box, service_lines, log_lines, proc_stat, alive, REPO, LAUNCHER, GRAPH, MARKER_VAR, TAGGED, HERE, run_cases


def case_logs():
    """Output is tagged with a fixed-width [name] on the console and kept in full, untagged, per service."""
    with Box("logs") as box:
        run = box.launch()
        run.wait_line(r"^\[launcher\] +graph up: [23] of 3 services running$")
        run.wait_line(r"^\[alpha\] +alpha tick 5$")
        run.wait_line(r"^\[beta\] +beta tick 2$")
        run.wait_line(r"^\[beta\] +beta grandchild pid=\d+")
        run.wait_line(r"^\[launcher\] +oneshot exited \(code 0\); not restarting \(policy on-failure\)$")
        time.sleep(0.5)   # oneshot's restart would be due by now (backoff 0.2 s), were it restarted
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        out = run.output()
        widths = set()
        for line in out.splitlines():
            m = TAGGED.match(line)
            check(m and m.group(2) in ("launcher", "alpha", "beta", "oneshot"), f"untagged console line: {line!r}")
            widths.add(len(m.group(1)))
        check(widths == {len("[launcher] ")}, f"tags are not fixed-width: prefix widths {sorted(widths)}")
        for name in ("alpha", "beta", "oneshot"):
            console, log = service_lines(out, name), log_lines(run.log(name))
            check(console and console == log, f"{name}: console lines and {name}.log differ:\n{console}\n{log}")
            check(all(line.startswith(name + " ") for line in log), f"{name}.log holds another service's lines")
            check(f"{name} to stderr" in log, f"{name}: stderr not captured")
        check(f"extra=--log-dir {run.log_dir}\n" in run.log("alpha"), "{log_dir} not substituted in args")
        check("domain=97 config=" + os.path.join(REPO, "deploy", "config", "iss.json") in run.log("alpha"),
              "--domain/--config not passed to the service")
        check(re.search(r"^beta grandchild pid=\d+", run.log("beta"), re.M), "grandchild output not in beta.log")
        check(run.log("oneshot").count("oneshot up ") == 1, "oneshot (exit 0, on-failure) was restarted")
        check(re.search(r"^\[launcher\] +ghost skipped: optional, .*no-such-service not found$", out, re.M),
              "missing optional service not reported")
        check(not os.path.exists(run.pid_file), "pid file left behind")

        quiet = box.launch("--quiet", "--run-after", "sleep 0.3", name="quiet")
        check(quiet.wait() == 0, f"--quiet run: exit code {quiet.proc.returncode}")
        check(not service_lines(quiet.output(), "alpha") and "alpha tick 0" in quiet.log("alpha"),
              "--quiet must keep service lines off the console but in the logs")


def case_restart():
    """A SIGKILLed service comes back with a new pid after an exponentially growing backoff."""
    with Box("restart") as box:
        run = box.launch("--set", "oneshot.exit-code=3")
        pids = run.wait_up("alpha", "beta")
        first, beta = pids["alpha"], pids["beta"]
        run.wait_line(rf"^\[alpha\] +alpha up pid={first} ")
        t0 = time.monotonic()
        os.kill(first, signal.SIGKILL)
        second = run.wait_for("a new alpha pid", lambda: run.pids().get("alpha") not in (None, first) and
                              run.pids()["alpha"])
        check(time.monotonic() - t0 >= 0.45, "alpha restarted before its 0.5 s backoff")
        run.wait_line(r"^\[launcher\] +alpha exited \(signal 9\); restarting in 0\.5 s \(restart 1\)$")
        out_s = float(run.wait_line(r"^\[launcher\] +alpha restarted \(restart 1, cause: signal 9\): "
                                    r"(\d+\.\d\d) s after the fault$").group(1))
        check(0.5 <= out_s < 3, f"alpha was out {out_s} s (fault to restart), expected its 0.5 s backoff")
        run.wait_line(rf"^\[alpha\] +alpha up pid={second} ")
        check(not alive(first), "the killed alpha is still alive")
        os.kill(second, signal.SIGKILL)
        third = run.wait_for("a third alpha pid", lambda: run.pids().get("alpha") not in (None, first, second) and
                             run.pids()["alpha"])
        run.wait_line(r"^\[launcher\] +alpha exited \(signal 9\); restarting in 1 s \(restart 2\)$")
        check("[launcher] alpha exited (signal 9); restarting in 1 s (restart 2)" in run.log("alpha"),
              "restart not recorded in alpha.log")
        check(run.pids()["beta"] == beta, "beta was restarted although it never exited")

        # policy always: a clean exit is restarted too, and what beta left in its group is killed
        grandchild = int(run.wait_line(r"^\[beta\] +beta grandchild pid=(\d+)").group(1))
        os.kill(beta, signal.SIGTERM)
        run.wait_line(r"^\[launcher\] +beta exited \(code 0\); restarting in 0\.5 s \(restart 1\)$")
        run.wait_for("a new beta pid", lambda: run.pids().get("beta") not in (None, beta))
        run.wait_for("beta's old grandchild to be killed", lambda: not alive(grandchild), timeout=5)

        # on-failure with exit code 3: 0.2, 0.4, 0.8 s, then max_restarts 3 stops it
        for n, delay in ((1, "0.2"), (2, "0.4"), (3, "0.8")):
            run.wait_line(rf"^\[launcher\] +oneshot exited \(code 3\); restarting in {delay} s \(restart {n}\)$")
        run.wait_line(r"^\[launcher\] +oneshot exited \(code 3\); not restarting \(max_restarts 3 reached\)$")
        check(run.log("oneshot").count("oneshot up ") == 4, "oneshot should have run 4 times")
        check(alive(third), "alpha's third process died")

        # a crash after a stable run (>= 10 s) is a new fault, not a crash loop: the backoff starts again at 0.5 s
        third_up = run.wait_line(rf"^\[alpha\] +alpha up pid={third} ") and time.monotonic()
        time.sleep(max(0.0, 10.5 - (time.monotonic() - third_up)))
        os.kill(third, signal.SIGKILL)
        run.wait_line(r"^\[launcher\] +alpha exited \(signal 9\); restarting in 0\.5 s \(restart 3\)$")
        fourth = run.wait_for("a fourth alpha pid", lambda: run.pids().get("alpha") not in (None, first, second, third)
                              and run.pids()["alpha"])
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        box.assert_nothing_left(pids=[first, second, third, fourth, beta, grandchild])


def case_sigterm():
    """SIGTERM, SIGINT and SIGHUP each stop the whole graph: no pid, no process group, nothing marked is left."""
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        with Box(f"sigterm-{sig.name}") as box:
            run = box.launch()
            pids = {name: pid for name, pid in run.wait_up("alpha", "beta").items() if name != "oneshot"}
            grandchild = int(run.wait_line(r"^\[beta\] +beta grandchild pid=(\d+)").group(1))
            run.wait_line(r"^\[launcher\] +graph up")
            pgids = set()
            for name, pid in pids.items():
                st = proc_stat(pid)
                check(st and st[1] == pid, f"{name} (pid {pid}) is not the leader of its own process group")
                check(st[1] != os.getpgid(run.proc.pid), f"{name} shares the launcher's process group")
                pgids.add(st[1])
            check(proc_stat(grandchild)[1] == pids["beta"], "grandchild is not in beta's process group")
            run.signal(sig)
            check(run.wait() == 0, f"{sig.name}: exit code {run.proc.returncode}, expected 0")
            out = run.output()
            check(re.search(rf"^\[launcher\] +got {sig.name}: stopping [23] process group\(s\)$", out, re.M),
                  f"{sig.name}: no stop line")
            if shutil.which("fastdds"):
                check(re.search(r"^\[launcher\] +fastdds shm clean: ", out, re.M), "fastdds shm clean not run")
            box.assert_nothing_left(pids=list(pids.values()) + [grandchild], pgids=pgids)


def case_mid_restart():
    """SIGTERM to the launcher while a service waits for (or is in) its restart still leaves nothing behind."""
    for variant, backoff, pause in (("backoff", 5, 0.0), ("respawn", 0.5, 0.5)):
        with Box(f"mid-restart-{variant}") as box:
            with open(GRAPH) as f:
                graph = json.load(f)
            graph["services"][0]["restart"].update(backoff_initial_s=backoff, backoff_max_s=max(backoff, 4))
            path = os.path.join(box.tmp, "graph.json")
            with open(path, "w") as f:
                json.dump(graph, f)
            run = box.launch(graph=path)
            pids = run.wait_up("alpha", "beta")
            run.wait_line(rf"^\[alpha\] +alpha up pid={pids['alpha']} ")
            os.kill(pids["alpha"], signal.SIGKILL)
            run.wait_line(rf"^\[launcher\] +alpha exited \(signal 9\); restarting in {backoff:g} s \(restart 1\)$")
            time.sleep(pause)
            recorded = set(pids.values()) | set(run.pids().values())
            run.signal(signal.SIGTERM)
            check(run.wait() == 0, f"{variant}: exit code {run.proc.returncode}, expected 0")
            if variant == "backoff":
                check(run.log("alpha").count("[launcher] alpha started") == 1, "alpha restarted after SIGTERM")
            box.assert_nothing_left(pids=recorded, pgids=recorded)


def case_launcher_killed():
    """Even a SIGKILLed launcher (no cleanup possible) takes its services with it: they get SIGTERM (pdeathsig)."""
    with Box("launcher-killed") as box:
        # long tick periods: the services do not write, so a broken pipe cannot be what ends them
        run = box.launch("--set", "beta.grandchild=0", "--set", "alpha.period=1000", "--set", "beta.period=1000")
        pids = {name: pid for name, pid in run.wait_up("alpha", "beta").items() if name != "oneshot"}
        run.wait_line(r"^\[alpha\] +alpha tick 0$")
        run.wait_line(r"^\[beta\] +beta tick 0$")
        run.signal(signal.SIGKILL)
        run.wait()
        deadline = time.monotonic() + 10
        while any(alive(pid) for pid in pids.values()) and time.monotonic() < deadline:
            time.sleep(0.05)
        box.assert_nothing_left(pids=pids.values(), pgids=set(pids.values()))


def case_shm_sweep():
    """At shutdown the launcher removes what `fastdds shm clean` misses after a SIGKILL, and nothing in use."""
    domain, shm = 98, "/dev/shm"            # only this case uses domain 98, so no other launcher sweeps its files
    base = 7400 + 250 * domain
    made = []

    def make(name):
        path = os.path.join(shm, name)
        with open(path, "w") as f:
            f.write("test\n")
        made.append(path)
        return path

    def pool(pid):
        return f"fast_datasharing_01.0f.aa.bb.{pid & 0xff:02x}.{(pid >> 8) & 0xff:02x}.cc.dd.00.00.00.00_0.0.2.3"

    with Box("shm-sweep") as box:
        try:
            run = box.launch("--domain", str(domain))
            pids = run.wait_up("alpha", "beta")
            run.wait_line(rf"^\[alpha\] +alpha up pid={pids['alpha']} ")
            os.kill(pids["alpha"], signal.SIGKILL)
            run.wait_for("a new alpha pid", lambda: run.pids().get("alpha") not in (None, pids["alpha"]))
            check(all(p & 0xFFFF != 0xFFFF for p in pids.values()), "pid collides with the foreign pool's pid")
            stale = [make(f"fastrtps_port{base + 10}"), make(f"sem.fastrtps_port{base + 10}_mutex"),
                     make(pool(pids["alpha"]))]
            kept = [make(f"fastrtps_port{base + 12}"), make(f"sem.fastrtps_port{base + 12}_mutex"),
                    make(f"fastrtps_port{7400 + 250 * 210 + 10}"), make(pool(0xFFFF))]
            with open(kept[0]) as held:         # a port somebody still has open is in use
                run.signal(signal.SIGTERM)
                check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
            out = run.output()
            check(re.search(rf"^\[launcher\] +/dev/shm: removed 3 stale Fast DDS file\(s\) of domain {domain}$",
                            out, re.M), "no sweep line (or a wrong count)")
            check(not any(os.path.exists(p) for p in stale),
                  f"stale files left: {[p for p in stale if os.path.exists(p)]}")
            check(all(os.path.exists(p) for p in kept), f"files in use or not ours removed: "
                  f"{[p for p in kept if not os.path.exists(p)]}")
            box.assert_nothing_left()
        finally:
            for path in made:
                if os.path.exists(path):
                    os.remove(path)


def case_straggler():
    """A service ignoring SIGTERM is SIGKILLed after --stop-timeout (or at a second signal); exit code 1."""
    with Box("straggler") as box:
        run = box.launch("--set", "beta.ignore-term=1", "--stop-timeout", "1")
        pids = run.wait_up("alpha", "beta")
        run.wait_line(r"^\[launcher\] +graph up")
        run.wait_line(r"^\[beta\] +beta up ")   # its SIGTERM handler is in place
        run.signal(signal.SIGTERM)
        check(run.wait() == 1, f"exit code {run.proc.returncode}, expected 1")
        out = run.output()
        check(re.search(r"^\[beta\] +beta ignoring SIGTERM$", out, re.M), "beta did not get SIGTERM")
        check(re.search(rf"^\[launcher\] +beta \(process group {pids['beta']}\) did not stop within 1 s; "
                        r"sending SIGKILL$", out, re.M), "no SIGKILL line for beta")
        box.assert_nothing_left(pids=pids.values(), pgids=set(pids.values()))

        again = box.launch("--set", "beta.ignore-term=1", "--stop-timeout", "60", name="again")
        pids = again.wait_up("alpha", "beta")
        again.wait_line(r"^\[launcher\] +graph up")
        again.wait_line(r"^\[beta\] +beta up ")
        again.signal(signal.SIGTERM)
        again.wait_line(r"^\[beta\] +beta ignoring SIGTERM$")
        again.signal(signal.SIGINT)
        check(again.wait(timeout=20) == 1, f"second signal: exit code {again.proc.returncode}, expected 1")
        check(re.search(r"^\[launcher\] +beta \(process group \d+\) second stop signal \(SIGINT\); sending SIGKILL$",
                        again.output(), re.M), "second signal did not escalate to SIGKILL")
        box.assert_nothing_left(pids=pids.values(), pgids=set(pids.values()))


def case_run_after():
    """--run-after runs once the graph is up, is tagged [scenario], and its exit code becomes ours."""
    with Box("run-after") as box:
        script = 'echo "domain=$GNC_DOMAIN"; cat "$GNC_PID_FILE"; (sleep 300 &); echo "to stderr" >&2; exit 3'
        run = box.launch("--run-after", script)
        check(run.wait() == 3, f"exit code {run.proc.returncode}, expected the scenario's 3")
        out = run.output()
        lines = out.splitlines()
        up = next(i for i, line in enumerate(lines) if re.match(r"\[launcher\] +graph up", line))
        first = next(i for i, line in enumerate(lines) if line.startswith("[scenario]"))
        check(up < first, "the scenario ran before the graph was up")
        scenario = service_lines(out, "scenario")
        check(scenario[0] == "domain=97" and "to stderr" in scenario, f"scenario output: {scenario}")
        listed = dict(line.split() for line in scenario[1:3])
        check(set(listed) == {"alpha", "beta"}, f"the scenario did not see the services running: {scenario}")
        check(log_lines(run.log("scenario")) == scenario, "scenario.log differs from the console")
        check(re.search(r"^\[launcher\] +scenario finished \(code 3\); stopping the graph$", out, re.M),
              "no scenario-finished line")
        box.assert_nothing_left(pids=[int(p) for p in listed.values()])

        ok = box.launch("--run-after", "true", name="ok")
        check(ok.wait() == 0, f"exit code {ok.proc.returncode}, expected 0")
        killed = box.launch("--run-after", "kill -9 $$", name="killed")
        check(killed.wait() == 137, f"scenario killed by SIGKILL: exit code {killed.proc.returncode}, expected 137")

        bad = box.launch("--no-restart", "--set", "oneshot.exit-code=3", "--set", "oneshot.exit-after=0",
                         "--ready-timeout", "3", "--run-after", "echo SHOULD-NOT-RUN", name="not-ready")
        check(bad.wait() == 1, f"graph not ready: exit code {bad.proc.returncode}, expected 1")
        check("graph not ready; not running the scenario" in bad.output() and "SHOULD-NOT-RUN" not in bad.output(),
              "a graph with a failed service must not run the scenario")
        box.assert_nothing_left()


def case_state_dir():
    """{state_dir} is <log-dir>/state by default, emptied at every launch, kept across a restart within one,
    and kept with --resume; a foreign non-empty --state-dir is refused rather than emptied."""
    with Box("state-dir") as box:
        run = box.launch()
        state = os.path.join(run.log_dir, "state")
        run.wait_line(rf"^\[launcher\] +state in {re.escape(state)} \(fresh: emptied\)$")
        first = run.wait_up("alpha")["alpha"]
        run.wait_line(r"^\[alpha\] +alpha restored count=0$")
        check(os.path.isfile(os.path.join(state, "alpha.count")), "alpha's state file is not in <log-dir>/state")
        os.kill(first, signal.SIGKILL)
        run.wait_line(r"^\[alpha\] +alpha restored count=1$")   # the restarted alpha found its state
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")

        again = box.launch("--log-dir", run.log_dir, name="again")
        again.wait_line(r"^\[alpha\] +alpha restored count=0$")   # a new launch never restores an old run's state
        again.signal(signal.SIGTERM)
        check(again.wait() == 0, f"second launch: exit code {again.proc.returncode}, expected 0")

        resumed = box.launch("--log-dir", run.log_dir, "--resume", name="resumed")
        resumed.wait_line(r"^\[launcher\] +state in .* \(resumed: 1 entry kept\)$")
        resumed.wait_line(r"^\[alpha\] +alpha restored count=1$")
        resumed.signal(signal.SIGTERM)
        check(resumed.wait() == 0, f"--resume launch: exit code {resumed.proc.returncode}, expected 0")

        foreign = os.path.join(box.tmp, "foreign")
        os.makedirs(foreign)
        with open(os.path.join(foreign, "precious"), "w") as f:
            f.write("not the launcher's\n")
        for args, fragment in ((["--state-dir", foreign], "not a gnc-launch state directory"),
                               (["--resume"], "--resume needs the --state-dir")):
            res = subprocess.run([LAUNCHER, "--graph", GRAPH, "--bin-dir", HERE, *args], capture_output=True,
                                 text=True, timeout=30, stdin=subprocess.DEVNULL,
                                 env=dict(os.environ, **{MARKER_VAR: box.marker.decode()}))
            check(res.returncode == 2 and fragment in res.stderr and not res.stdout,
                  f"{args}: rc={res.returncode} stdout={res.stdout!r} stderr={res.stderr!r}")
        check(os.path.exists(os.path.join(foreign, "precious")), "a foreign state dir was emptied")
        box.assert_nothing_left()


CASES = {name[len("case_"):]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(run_cases(CASES, "test_launcher.py"))
