#!/usr/bin/env python3
"""Integration tests of deploy/gnc-launch against fake services (fake_service.py): no DDS, nothing to build.

Usage: test_launcher.py CASE   (cases: see CASES at the bottom). Each case works in its own temp dir and tags
every process it starts (launcher, services, grandchildren, scenario) with a marker in the environment, so
that whatever happens, the cleanup finds and SIGKILLs them all, and the assertions can prove none is left.
"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import uuid

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "support"))
import launcher_run  # noqa: E402  (tests/integration/support, shared with the graph tests)

REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
LAUNCHER = os.path.join(REPO, "deploy", "gnc-launch")
GRAPH = os.path.join(HERE, "test_graph.json")
MARKER_VAR = "GNC_LAUNCHER_TEST_MARKER"
TAGGED = re.compile(r"^(\[([a-z-]+)\] +)(.*)$")


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


def proc_stat(pid):
    """(state, pgrp) of a process, or None if it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
    except OSError:
        return None
    fields = stat[stat.rfind(")") + 2:].split()
    return fields[0], int(fields[2])


def alive(pid):
    st = proc_stat(pid)
    return st is not None and st[0] not in ("Z", "X")


def all_processes():
    """(pid, state, pgrp, environ bytes) of every process we can see."""
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            st = proc_stat(int(entry))
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    env = f.read()
            except OSError:
                env = b""
            if st:
                yield int(entry), st[0], st[1], env


class Box:
    """One case's sandbox: a temp dir, a process marker, launchers started in it, and a cleanup that always runs."""

    def __init__(self, case):
        self.case = case
        self.tmp = tempfile.mkdtemp(prefix=f"gnc-launch-test-{case}-")
        self.marker = f"{case}-{uuid.uuid4().hex}".encode()
        self.runs = []

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is not None:
            for run in self.runs:
                lines = run.output().splitlines()
                if len(lines) > 120:   # the launcher's own lines in full, the services' last ones
                    ours = [line for line in lines[:-40] if line.startswith(("[launcher]", "[monitor]"))]
                    lines = ours + [f"... (other lines left out; the last 40:)"] + lines[-40:]
                sys.stderr.write(f"---- launcher output ({' '.join(run.argv[1:])}):\n" + "\n".join(lines) + "\n")
        left = self.kill_marked()
        shutil.rmtree(self.tmp, ignore_errors=True)
        if exc_type is None and left:
            raise AssertionError(f"processes were left running and had to be killed by the test: {left}")

    def marked(self):
        """Live processes carrying this case's marker (anything a launcher of this case started)."""
        needle = f"{MARKER_VAR}={self.marker.decode()}".encode()
        return [pid for pid, state, _, env in all_processes()
                if state not in ("Z", "X") and needle in env.split(b"\0")]

    def kill_marked(self):
        left = self.marked()
        for pid in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + 5
        while self.marked() and time.monotonic() < deadline:
            time.sleep(0.05)
        return left

    def launch(self, *args, graph=GRAPH, bin_dir=HERE, name="run"):
        run = Run(self, name, graph, bin_dir, args)
        self.runs.append(run)
        return run

    def assert_nothing_left(self, pids=(), pgids=()):
        """No recorded pid, no process in a recorded process group, no marked process is alive."""
        for pid in pids:
            check(not alive(pid), f"pid {pid} is still alive")
        for pid, state, pgrp, _ in all_processes():
            check(state in ("Z", "X") or pgrp not in pgids, f"pid {pid} is still alive in process group {pgrp}")
        check(not self.marked(), f"marked processes still alive: {self.marked()}")


class Run:
    """One launcher under test: output to a file, helpers to wait on it and read its pid file and logs."""

    def __init__(self, box, name, graph, bin_dir, args):
        self.dir = os.path.join(box.tmp, name)
        os.makedirs(self.dir)
        self.out_path = os.path.join(self.dir, "launcher.out")
        self.pid_file = os.path.join(self.dir, "pids")
        self.log_dir = os.path.join(self.dir, "logs")
        self.argv = [LAUNCHER, "--graph", graph, "--bin-dir", bin_dir, "--domain", "97",
                     "--log-dir", self.log_dir, "--pid-file", self.pid_file,
                     "--ready-timeout", "0.5", "--stop-timeout", "3", *args]
        env = dict(os.environ, **{MARKER_VAR: box.marker.decode()})
        with open(self.out_path, "wb") as out:
            self.proc = subprocess.Popen(self.argv, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                         env=env, start_new_session=True)

    def output(self):
        return launcher_run.read_text(self.out_path)

    def log(self, name):
        return launcher_run.read_service_log(self.log_dir, name)

    def pids(self):
        return launcher_run.read_pid_file(self.pid_file)

    def wait_for(self, what, predicate, timeout=20):
        return launcher_run.wait_until(what, predicate, timeout, self.proc, poll_s=0.05)

    def wait_line(self, pattern, timeout=20):
        return self.wait_for(f"output matching {pattern!r}",
                             lambda: re.search(pattern, self.output(), re.M), timeout)

    def wait_up(self, *names):
        return self.wait_for(f"pid file with {names}", lambda: (lambda p: p if all(n in p for n in names) else None)
                             (self.pids()))

    def signal(self, sig):
        os.kill(self.proc.pid, sig)

    def wait(self, timeout=30):
        try:
            return self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            raise AssertionError(f"launcher did not exit within {timeout} s")


def service_lines(text, tag):
    """The text of the console lines tagged [tag]."""
    return [m.group(3) for m in map(TAGGED.match, text.splitlines()) if m and m.group(2) == tag]


def log_lines(text):
    """A service log without the launcher's own marker lines."""
    return [line for line in text.splitlines() if not line.startswith("[launcher] ")]


# ---------------------------------------------------------------------------------------------- cases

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


def write_graph(box, doc, name="graph.json"):
    path = os.path.join(box.tmp, name)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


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


def hang_graph(box, startup_timeout_s=6, with_pid=False):
    """Fake services under their own executable names (the monitor names services by executable), a fake
    monitor turning their heartbeats into liveliness events (with the process's pid if with_pid), lease 1 s,
    lost_grace_s 1 s."""
    bin_dir = os.path.join(box.tmp, "bin")
    os.makedirs(bin_dir)
    for exe, target in (("fake-a", "fake_service.py"), ("fake-slow", "fake_service.py"),
                        ("fake-mute", "fake_service.py"), ("fake-monitor", "fake_monitor.py")):
        os.symlink(os.path.join(HERE, target), os.path.join(bin_dir, exe))
    beats = ["--heartbeat-dir", "{log_dir}/heartbeats", "--period", "0.1"]
    graph = write_graph(box, {
        "monitor": {"executable": "fake-monitor",
                    "args": ["--heartbeat-dir", "{log_dir}/heartbeats", "--lease-s", "1"] + ["--with-pid"] * with_pid,
                    "lost_grace_s": 1.0, "startup_timeout_s": startup_timeout_s, "stale_lost_s": 2.0},
        "services": [
            {"name": "a", "executable": "fake-a", "args": ["--name", "a", *beats],
             "restart": {"backoff_initial_s": 0.2, "backoff_max_s": 0.2}},   # restarted before its lease ends
            {"name": "slow", "executable": "fake-slow", "args": ["--name", "slow", *beats, "--alive-after", "3"]},
            {"name": "mute", "executable": "fake-mute", "args": ["--name", "mute", *beats, "--alive-after", "1e9"],
             "restart": {"max_restarts": 1}},
        ]})
    return graph, bin_dir


def sigstop_and_expect_restart(run, pid, restart):
    """SIGSTOP service a: reported lost one lease (1 s) later, SIGKILLed lost_grace_s (1 s) after that and
    restarted at once: a new pid within lease + lost_grace_s + 2 s."""
    t0 = time.monotonic()
    os.kill(pid, signal.SIGSTOP)
    new = run.wait_for("a new pid of a", lambda: run.pids().get("a") not in (None, pid) and run.pids()["a"], 10)
    took = time.monotonic() - t0
    check(took <= 1 + 1 + 2, f"the stopped a was restarted {took:.1f} s after SIGSTOP (limit 4 s)")
    run.wait_line(rf"^\[launcher\] +a hung: liveliness lost for 1\.\d s; sending SIGKILL to process group {pid}$")
    run.wait_line(rf"^\[launcher\] +a killed \(hung: liveliness lost for 1\.\d s\); restarting at once "
                  rf"\(restart {restart}\)$")
    out_s = float(run.wait_line(rf"^\[launcher\] +a restarted \(restart {restart}, cause: hung: liveliness lost for "
                                rf"1\.\d s\): (\d+\.\d\d) s after the fault$").group(1))
    check(1 <= out_s < 3, f"a was out {out_s} s from the loss report, expected lost_grace_s (1 s) and no backoff")
    run.wait_for("the stopped a to be gone", lambda: not alive(pid), 5)
    return new


def case_hang():
    """A SIGSTOPped service reported lost is SIGKILLed and restarted within lost_grace_s + 2 s; a service slow
    to start is left alone; one never reported alive is killed after startup_timeout_s (bounded by
    max_restarts); the liveliness loss of a crashed service's predecessor does not kill its successor."""
    with Box("hang") as box:
        graph, bin_dir = hang_graph(box)
        run = box.launch(graph=graph, bin_dir=bin_dir)
        pids = run.wait_up("a", "slow", "mute")
        run.wait_line(r"^\[launcher\] +a alive \(\d+\.\d s after its start\)$")
        run.wait_line(r"^\[launcher\] +slow alive \([3-9]\.\d s after its start\)$")   # 3 s > lost_grace_s
        second = sigstop_and_expect_restart(run, pids["a"], 1)

        run.wait_for("the restarted a reported alive", lambda: run.output().count("[launcher] a alive (") == 2)
        os.kill(second, signal.SIGKILL)   # a crash: its heartbeat goes stale one lease later, after the restart
        run.wait_line(r"^\[launcher\] +a exited \(signal 9\); restarting in 0\.2 s \(restart 2\)$")
        # the predecessor's loss comes one lease after the crash: before or after the new a is reported alive
        run.wait_line(r"^\[launcher\] +a: liveliness lost (\d\.\d s after its previous process ended: taken to be "
                      r"about that process|before this process was reported alive: taken to be about its previous "
                      r"process) \(ignored\)$", timeout=10)

        run.wait_line(r"^\[launcher\] +mute hung: not reported alive within 6 s of its start; sending SIGKILL",
                      timeout=15)
        run.wait_line(r"^\[launcher\] +mute exited \(SIGKILLed, hung: not reported alive within 6 s of its start\); "
                      r"not restarting \(max_restarts 1 reached\)$", timeout=15)
        out = run.output()
        check(run.log("slow").count("slow up ") == 1 and "slow hung" not in out, "the slow starter was killed")
        check(out.count("a hung") == 1, "a was killed again after its crash restart:\n" + out)
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        box.assert_nothing_left(pids=pids.values(), pgids=set(pids.values()))


def case_monitor_restart():
    """The monitor is restarted when it dies, and the new one detects hangs again; events carrying a pid apply
    to that process only (a crashed predecessor's loss is ignored without any time window)."""
    with Box("monitor-restart") as box:
        graph, bin_dir = hang_graph(box, startup_timeout_s=None, with_pid=True)
        run = box.launch(graph=graph, bin_dir=bin_dir)
        pids = run.wait_up("a", "slow", "mute")
        first = int(run.wait_line(r"^\[launcher\] +monitor started \(pid (\d+)\)").group(1))
        run.wait_line(r"^\[launcher\] +a alive ")
        os.kill(first, signal.SIGKILL)
        run.wait_line(r"^\[launcher\] +monitor exited \(signal 9\); restarting in 0\.5 s \(restart 1\); "
                      r"no hang detection meanwhile$")
        m = run.wait_line(r"^\[launcher\] +monitor started \(pid (\d+)\).*\n\[launcher\] +monitor restarted "
                          r"\(restart 1, cause: signal 9\): \d+\.\d\d s after the fault$")
        check(int(m.group(1)) != first and not alive(first), "the monitor was not replaced")
        check(re.search(r"^\[monitor\] +fake monitor up", run.output(), re.M), "monitor output not on the console")
        check(re.search(r"^fake monitor up pid=\d+$", run.log("monitor"), re.M), "monitor output not in monitor.log")
        time.sleep(0.5)   # the new monitor has seen a alive
        second = sigstop_and_expect_restart(run, pids["a"], 1)
        run.wait_for("the restarted a reported alive", lambda: run.output().count("[launcher] a alive (") == 2)
        os.kill(second, signal.SIGKILL)   # its loss, one lease later, names its own pid: not the successor's
        run.wait_line(r"^\[launcher\] +a restarted \(restart 2, cause: signal 9\)")
        run.wait_line(r"^\[monitor\] +.*\"alive\": false, \"pid\": %d\}$" % second)
        time.sleep(0.3)
        out = run.output()
        check(out.count("a liveliness lost;") == 1 and "(ignored)" not in out,
              "a loss report for another pid was applied to a:\n" + out)
        check("mute hung" not in out, "startup_timeout_s null must never kill")
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        check(re.search(r"^\[launcher\] +monitor stopped \(", run.output(), re.M), "the monitor was not stopped")
        box.assert_nothing_left(pids=[*pids.values(), first], pgids=set(pids.values()))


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


CASES = {name[len("case_"):]: fn for name, fn in globals().items() if name.startswith("case_")}


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in CASES:
        print(f"usage: test_launcher.py {{{'|'.join(CASES)}}}", file=sys.stderr)
        return 2
    try:
        CASES[sys.argv[1]]()
    except AssertionError as e:
        print(f"FAIL launcher.{sys.argv[1]}: {e}")
        return 1
    print(f"PASS launcher.{sys.argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
