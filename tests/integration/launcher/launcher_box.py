"""The harness of the launcher tests (test_launcher*.py): deploy/gnc-launch against fake services (fake_service.py)
and a fake liveliness monitor (fake_monitor.py), no DDS, nothing to build. Each case works in its own temp dir (Box)
and tags every process it starts (launcher, services, grandchildren, scenario) with a marker in the environment, so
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
import launcher_run  # noqa: E402,F401  (tests/integration/support, shared with the graph tests)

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


def write_graph(box, doc, name="graph.json"):
    path = os.path.join(box.tmp, name)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def run_cases(cases, tool):
    """The command line of a launcher test file: CASE; exit 0 on PASS, 1 on FAIL, 2 on bad usage."""
    if len(sys.argv) != 2 or sys.argv[1] not in cases:
        print(f"usage: {tool} {{{'|'.join(cases)}}}", file=sys.stderr)
        return 2
    try:
        cases[sys.argv[1]]()
    except AssertionError as e:
        print(f"FAIL launcher.{sys.argv[1]}: {e}")
        return 1
    print(f"PASS launcher.{sys.argv[1]}")
    return 0
