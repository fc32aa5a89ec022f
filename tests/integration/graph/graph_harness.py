#!/usr/bin/env python3
"""The harness of the service-graph tests (test_graph.py, test_faults.py, test_lockstep.py, the security and console
tests; docs/design.md §14): deploy/gnc-launch starts the services of deploy/graph/default.json on a private DDS
domain, gnc-ground --json drives them, the cases assert on what the ground sees (acks, plans, alarms, attitude and
thermal telemetry, liveliness). Each driver calls run_case(CASES, ...) with its own cases and DDS domains.

Every process a case starts (the launcher, hence every service, and every gnc-ground) carries a marker in its
environment and gets SIGTERM if this driver dies (PR_SET_PDEATHSIG). Whatever happens (assertion, timeout,
SIGTERM/SIGINT, the internal watchdog that fires before the ctest TIMEOUT), the cleanup stops the launcher and
SIGKILLs anything marked that is left; on success the case also proves that the launcher stopped cleanly and that
no service process, no marked process and no /dev/shm port segment of the domain survived. On failure the temp
dir (launcher output, service logs, watch output) is kept and its path printed.
Standard library only.
"""
import argparse
import ctypes
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import uuid

SUPPORT_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "support")
sys.path.insert(0, SUPPORT_DIR)
import launcher_run  # noqa: E402  (tests/integration/support, shared with the launcher tests)
import process_probe  # noqa: E402  (what the processes of a failed case were doing)

# One DDS domain per case, so that cases can run in parallel with each other and with other tests.
DOMAINS = {"eigenaxis": 41, "frozen_sun_alarm": 42, "malformed": 43, "thermal_restart": 44, "opm": 55,
           "optimal_reject_abort": 56, "tcopm": 57, "scenario_default": 58}
MARKER_VAR = "GNC_GRAPH_TEST_MARKER"
WATCHDOG_S = 270          # below the ctest TIMEOUT (300 s), so that the cleanup still runs
WATCHDOG_OVERRIDE_S = {"eigenaxis": 420,   # 93 min of flight: ~220 s wall on a loaded machine, where the recorder paces the clock
                       "frozen_sun_alarm": 420,   # 20 min of sim time to noon + 40 min of flight: slow when loaded
                       "opm": 420,   # 45 min of sim time to noon (the solves), a 93-min flight: ctest TIMEOUT 450
                       "tcopm": 870,  # 60 min of sim time to the start (the solve), 93 min of flight: ctest TIMEOUT 900
                       "scenario_default": 570}  # 93 min + up to an orbit to noon + 40 min, the waits: ctest 600
EVERY_S = 10.0            # sim seconds between the watch's attitude/status lines
LOST_AFTER_S = 8.0        # wall seconds without any ack before a command counts as lost (see Case.command)
ATTEMPTS = 3
SERVICES = ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner")
SERVICE_LOGS = ("ephemeris", "actuator-sim", "thermal-monitor", "attitude-planner", "recorder", "console")
LIFECYCLE = ("RECEIVED", "ACCEPTED", "PLANNING", "PLAN_READY", "EXECUTING", "COMPLETED")
PR_SET_PDEATHSIG = 1

try:
    LIBC = ctypes.CDLL(None, use_errno=True)
except OSError:
    LIBC = None


def read_text(path):
    try:
        with open(path, errors="replace") as f:
            return f.read()
    except OSError:
        return ""


def log(msg):
    sys.stderr.write(f"[{time.strftime('%H:%M:%S')}] {msg}\n")
    sys.stderr.flush()


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


class Watchdog(Exception):
    pass


def die_with_parent():
    """preexec_fn: SIGTERM this child if the driver dies, even by SIGKILL (ctest's own timeout)."""
    if LIBC is not None:
        LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)


# ---------------------------------------------------------------------------------------------- processes

def proc_state(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            stat = f.read()
    except OSError:
        return None
    return stat[stat.rfind(")") + 2:].split()[0]


def alive(pid):
    return proc_state(pid) not in (None, "Z", "X")


def marked_processes(marker):
    needle = f"{MARKER_VAR}={marker}".encode()
    found = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/environ", "rb") as f:
                env = f.read()
        except OSError:
            continue
        if needle in env.split(b"\0") and alive(int(entry)):
            found.append(int(entry))
    return found


def kill_group(pid, sig):
    try:
        os.killpg(pid, sig)
    except (ProcessLookupError, PermissionError):
        pass


# ---------------------------------------------------------------------------------------------- geometry

def quat_from_ypr(yaw_deg, pitch_deg, roll_deg):
    """Hamilton q_B_L (w, x, y, z) of LVLH yaw-pitch-roll, 3-2-1 sequence (docs/design.md §4): q = qz(yaw) qy(pitch) qx(roll)."""
    y, p, r = (math.radians(a) / 2 for a in (yaw_deg, pitch_deg, roll_deg))
    cy, sy, cp, sp, cr, sr = math.cos(y), math.sin(y), math.cos(p), math.sin(p), math.cos(r), math.sin(r)
    return (cy * cp * cr + sy * sp * sr,
            cy * cp * sr - sy * sp * cr,
            cy * sp * cr + sy * cp * sr,
            sy * cp * cr - cy * sp * sr)


def angle_deg(q1, q2):
    """Rotation angle between two attitudes (either sign of the quaternions)."""
    dot = abs(sum(a * b for a, b in zip(q1, q2)))
    return math.degrees(2 * math.acos(min(1.0, dot)))


class Orbit:
    """Circular-orbit timing from the mission parameters: mean motion and, at beta = 0, the sunlit arc around
    orbit noon. The ISS is in the cylindrical shadow when it is behind the Earth (cos(theta) < 0, theta the orbit
    angle from noon) and |r sin(theta)| < R, i.e. |sin(theta)| < sin(beta*) with beta* = asin(R/(R+h)) (seed eq. 6):
    at beta = 0 eclipse entry is at theta = pi - beta* and exit at pi + beta*."""

    def __init__(self, repo):
        with open(os.path.join(repo, "deploy", "config", "iss.json")) as f:
            cfg = json.load(f)
        r_e = cfg["earth"]["radius_km"] * 1e3
        a = r_e + cfg["orbit"]["altitude_km"] * 1e3
        self.n = math.sqrt(cfg["earth"]["mu_m3_per_s2"] / a ** 3)
        self.period_s = 2 * math.pi / self.n
        self.beta_star = math.asin(r_e / a)
        self.noon_to_entry_s = (math.pi - self.beta_star) / self.n   # ~28.4 min at 415 km
        self.noon_to_exit_s = (math.pi + self.beta_star) / self.n    # eclipse exit, before the next noon


# ---------------------------------------------------------------------------------------------- graph

class Case:
    """One case's sandbox: temp dir, marker, the launcher and the ground processes, and the cleanup."""

    def __init__(self, name, bin_dir, repo):
        self.name, self.bin_dir, self.repo = name, os.path.abspath(bin_dir), os.path.abspath(repo)
        self.domain = DOMAINS[name]
        self.tmp = tempfile.mkdtemp(prefix=f"gnc-graph-test-{name}-")
        self.marker = f"{name}-{uuid.uuid4().hex}"
        self.env = dict(os.environ, **{MARKER_VAR: self.marker})
        self.ground_exe = os.path.join(self.bin_dir, "gnc-ground")
        self.launcher = None
        self.launcher_out = os.path.join(self.tmp, "launcher.out")
        self.log_dir = os.path.join(self.tmp, "logs")
        self.pid_file = os.path.join(self.tmp, "pids")
        self.seen_pids = {}        # name -> set of every pid the pid file has shown
        self.watches = []
        self.children = []         # gnc-ground Popen objects
        self.seq = 0
        self.orbit = Orbit(self.repo)
        self.ground_security = []  # e.g. ["--insecure"] for a graph started with gnc-launch --insecure
        self.with_console = False  # run the operator console too (default_graph)
        self.launch_prefix = []    # e.g. ["ip", "netns", "exec", NS]: where the launcher runs (multi-host tests)
        self.ground_prefix = []    # the same for every gnc-ground
        self.ground_transport = []  # gnc-ground's transport options there (--udp-interface, --peer)
        self.resends = 0           # commands sent again by command() because no ack came
        self.lost_after_s = LOST_AFTER_S
        self.launcher_exe = os.path.join(self.repo, "deploy", "gnc-launch")   # an installed one in the package test
        self.graph_file = os.path.join(self.repo, "deploy", "graph", "default.json")

    # --- launcher ---
    def default_graph(self):
        """deploy/graph/default.json as the case runs it: without the operator console unless the case sets
        with_console. The console is an observer (nothing waits for it) that reads four per-tick streams: on the
        2-core machine it roughly halved the lockstep rate of two graphs running side by side, so only the cases that
        are about it (the console's own, the main job's scenario) carry its cost."""
        with open(self.graph_file) as f:
            graph = json.load(f)
        if not self.with_console:
            graph["services"] = [s for s in graph["services"] if s["name"] != "console"]
        return graph

    def write_graph(self, graph, file_name):
        path = os.path.join(self.tmp, file_name)
        with open(path, "w") as f:
            json.dump(graph, f)
        return path

    def graph_with_planner_args(self, *args):
        """A copy of default.json in the temp dir whose attitude planner gets extra arguments."""
        graph = self.default_graph()
        for svc in graph["services"]:
            if svc["name"] == "attitude-planner":
                svc["args"] = list(svc.get("args", [])) + list(args)
        path = os.path.join(self.tmp, "graph.json")
        with open(path, "w") as f:
            json.dump(graph, f)
        return path

    def graph_starting_at(self, t_s, beta_deg=None):
        """A copy of default.json whose clock's first tick is at sim time t_s (gnc-ephemeris --start-t-s; the
        synthetic orbit keeps noon at t = 0): a flight about an orbit event skips the orbit up to it."""
        options = {"--start-t-s": f"{t_s:.1f}"}
        if beta_deg is not None:
            options["--beta-deg"] = str(beta_deg)
        return self.graph_with_ephemeris_args(options, "graph_start.json")

    def graph_starting_before_noon(self, lead_s, beta_deg=None, orbits=1):
        """graph_starting_at `lead_s` before the synthetic orbit's noon number `orbits` (noon 0 is at t = 0)."""
        return self.graph_starting_at(orbits * self.orbit.period_s - lead_s, beta_deg)

    def graph_with_ephemeris_args(self, options, file_name):
        """A copy of default.json in the temp dir whose ephemeris has these options (set or replaced)."""
        graph = self.default_graph()
        for svc in graph["services"]:
            if svc["name"] == "ephemeris":
                a = list(svc.get("args", []))
                for option, value in options.items():
                    if option in a:
                        a[a.index(option) + 1] = value
                    else:
                        a += [option, value]
                svc["args"] = a
        path = os.path.join(self.tmp, file_name)
        with open(path, "w") as f:
            json.dump(graph, f)
        return path

    def start_graph(self, *extra, graph=None):
        argv = [*self.launch_prefix, self.launcher_exe, "--graph",
                graph or self.write_graph(self.default_graph(), "default.json"), "--domain", str(self.domain),
                "--bin-dir", self.bin_dir, "--log-dir", self.log_dir, "--pid-file", self.pid_file, "--quiet",
                "--stop-timeout", "5", *extra]
        log(f"{self.name}: domain {self.domain}, temp dir {self.tmp}")
        with open(self.launcher_out, "wb") as out:
            self.launcher = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                             env=self.env, start_new_session=True, preexec_fn=die_with_parent)
        self.wait_for("the launcher's 'graph up' line", lambda: re.search(
            r"^\[launcher\] +graph up: (\d+) of (\d+) services running$", self.launcher_output(), re.M), 90)
        pids = self.wait_for("the four services in the pid file",
                             lambda: (lambda p: p if all(n in p for n in
                                                         ("ephemeris", "actuator-sim", "thermal-monitor",
                                                          "attitude-planner")) else None)(self.pids()), 30)
        log(f"{self.name}: graph up, pids {pids}")
        return pids

    def launcher_output(self):
        """What the launcher printed, "" before it was started (and in the cases that start no launcher)."""
        try:
            return launcher_run.read_text(self.launcher_out)
        except FileNotFoundError:
            return ""

    def service_log(self, name):
        return launcher_run.read_service_log(self.log_dir, name)

    def pids(self):
        pids = launcher_run.read_pid_file(self.pid_file)
        for name, pid in pids.items():
            self.seen_pids.setdefault(name, set()).add(pid)
        return pids

    def wait_for(self, what, predicate, timeout):
        return launcher_run.wait_until(what, predicate, timeout, self.launcher)

    def stop_graph(self, lockstep_gaps_allowed=False):
        """SIGTERM the launcher as an operator's Ctrl-C would; it must stop every service cleanly (exit 0).
        Unless a case kills a service on purpose, the lockstep clock must never have timed out on a tick and no
        service may have failed a write: either means samples did not flow (the data-sharing stall of issue 3)."""
        for w in self.watches:
            w.stop()
        self.pids()
        failed_writes = [f"{n}: {l.strip()}" for n in SERVICE_LOGS for l in self.service_log(n).splitlines()
                         if "write to" in l and "failed" in l]
        check(not failed_writes, f"DDS writes failed: {failed_writes[:5]}")
        if not lockstep_gaps_allowed:
            gaps = [l.strip() for l in self.service_log("ephemeris").splitlines() if "unanswered" in l]
            check(not gaps, f"the lockstep clock timed out on {len(gaps)} tick(s): {gaps[:3]}")
        self.launcher.send_signal(signal.SIGTERM)
        try:
            rc = self.launcher.wait(30)
        except subprocess.TimeoutExpired:
            raise AssertionError("the launcher did not exit within 30 s of SIGTERM")
        check(rc == 0, f"the launcher exited with {rc} after SIGTERM, expected 0 (clean stop):\n"
              + "\n".join(self.launcher_output().splitlines()[-20:]))
        # Every graph test flies with the recorder on; what it kept is in the test's log (its losses fail only
        # test_recorder.py, which asserts on them).
        recorded = [l.strip() for l in self.service_log("recorder").splitlines() if "stopped: recording" in l]
        if recorded:
            log(f"{self.name}: {recorded[-1]}")
        self.assert_nothing_left()

    def assert_nothing_left(self):
        for name, pids in self.seen_pids.items():
            for pid in pids:
                check(not alive(pid), f"service {name} (pid {pid}) survived the launcher")
        left = self.wait_for_no_marked(5)
        check(not left, f"processes of this case still alive after the stop: {left}")
        check(not os.path.exists(self.pid_file), "the launcher left its pid file behind")
        lo = 7400 + 250 * self.domain
        try:
            shm = os.listdir("/dev/shm")
        except OSError:
            shm = []
        ports = [f for f in shm if (m := re.fullmatch(r"fastrtps_port(\d+)", f)) and lo <= int(m.group(1)) < lo + 250]
        check(not ports, f"Fast DDS port segments of domain {self.domain} left in /dev/shm: {ports}")

    def wait_for_no_marked(self, timeout):
        deadline = time.monotonic() + timeout
        while (left := marked_processes(self.marker)) and time.monotonic() < deadline:
            time.sleep(0.1)
        return left

    def process_snapshot(self):
        """Each marked process as the kernel sees it right now (state, where it sleeps, CPU ticks, threads): taken on
        a failure before anything is stopped, so a stalled graph says whether its processes were running, sleeping
        in a lock, or blocked on the disk (D)."""
        rows = []
        for pid in marked_processes(self.marker):
            try:
                with open(f"/proc/{pid}/stat") as f:
                    stat = f.read()
                with open(f"/proc/{pid}/wchan") as f:
                    wchan = f.read().strip() or "-"
                name = stat[stat.index("(") + 1:stat.rfind(")")]
                fields = stat[stat.rfind(")") + 2:].split()
                rows.append(f"{pid} {name} state {fields[0]} wchan {wchan} utime {fields[11]} stime {fields[12]} threads {fields[17]}")
                rows += [f"    {t}" for t in self.busy_threads(pid)]
            except (OSError, ValueError, IndexError):
                continue
        return rows

    @staticmethod
    def busy_threads(pid, min_ticks=500):
        """The threads of `pid` that used more than min_ticks of CPU (5 s at 100 Hz): name, state, where it sleeps."""
        out = []
        for tid in sorted(os.listdir(f"/proc/{pid}/task")):
            try:
                with open(f"/proc/{pid}/task/{tid}/stat") as f:
                    stat = f.read()
                with open(f"/proc/{pid}/task/{tid}/wchan") as f:
                    wchan = f.read().strip() or "-"
            except OSError:
                continue
            fields = stat[stat.rfind(")") + 2:].split()
            ticks = int(fields[11]) + int(fields[12])
            if ticks >= min_ticks:
                out.append(f"thread {tid} {stat[stat.index('(') + 1:stat.rfind(')')]} state {fields[0]} wchan {wchan} cpu ticks {ticks}")
        return out

    def cleanup(self, failed):
        """Always runs: stop whatever is still running, SIGKILL what is left, keep the temp dir on failure."""
        if failed:
            for row in self.process_snapshot():
                log(f"{self.name}: at the failure: {row}")
            try:
                process_probe.describe_spinning(marked_processes(self.marker), self.tmp, lambda m: log(f"{self.name}: {m}"))
            except Exception as e:  # the probe must never hide the failure it describes
                log(f"{self.name}: the process probe failed: {e!r}")
        for w in self.watches:
            w.stop()
        for p in self.children:
            if p.poll() is None:
                kill_group(p.pid, signal.SIGTERM)
        if self.launcher is not None and self.launcher.poll() is None:
            self.launcher.send_signal(signal.SIGTERM)
            try:
                self.launcher.wait(20)
            except subprocess.TimeoutExpired:
                kill_group(self.launcher.pid, signal.SIGKILL)
        left = self.wait_for_no_marked(3)
        for pid in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if left:
            log(f"{self.name}: cleanup SIGKILLed leftover processes {left}")
        if failed:
            self.dump()
            log(f"{self.name}: FAILED; logs kept in {self.tmp}")
        else:
            shutil.rmtree(self.tmp, ignore_errors=True)

    def dump(self):
        def tail(text, n):
            lines = text.splitlines()
            return "\n".join(lines[-n:])
        sys.stderr.write(f"---- launcher output (tail):\n{tail(self.launcher_output(), 40)}\n")
        for name in ("attitude-planner", "thermal-monitor", "actuator-sim", "ephemeris"):
            sys.stderr.write(f"---- {name}.log (tail):\n{tail(self.service_log(name), 15)}\n")
        for w in self.watches:
            interesting = [l for l in w.lines() if '"event":"attitude"' not in l and '"event":"thermal"' not in l]
            sys.stderr.write(f"---- watch {w.path} (acks/alarms/plans/liveliness, tail):\n"
                             + "\n".join(interesting[-40:]) + "\n")

    # --- ground ---
    def ground_argv(self, *args, timeout_s=60):
        """gnc-ground on this case's domain; --timeout-s for the subcommands that wait for acks (the others refuse it)."""
        waits = args and args[0] in ("maneuver", "hold", "abort", "ack", "time-scale", "rendezvous")
        return [*self.ground_prefix, self.ground_exe, "--domain", str(self.domain), *self.ground_security,
                *self.ground_transport, "--json",
                *(["--timeout-s", str(timeout_s)] if waits else []), *args]

    def health_samples(self, duration_s=3):
        """Every system/health sample `gnc-ground echo` receives within duration_s wall seconds, as dicts."""
        out = subprocess.run(self.ground_argv("echo", "system/health", "--duration-s", str(duration_s)),
                             capture_output=True, text=True, env=self.env, timeout=30 + duration_s).stdout
        samples = []
        for line in out.splitlines():
            try:
                samples.append(json.loads(line))
            except ValueError:
                continue      # a warning on stderr
        return [h for h in samples if "service" in h]

    def watch(self):
        w = Watch(self)
        self.watches.append(w)
        return w

    def new_id(self, prefix):
        self.seq += 1
        return f"{prefix}-{self.seq}-{uuid.uuid4().hex[:8]}"

    def start_command(self, args, cmd_id, timeout_s=600):
        """Starts `gnc-ground --json --timeout-s T ARGS --id ID` in the background (e.g. a maneuver --wait that
        lasts the whole case); returns a handle for finish_command."""
        self.seq += 1
        out_path = os.path.join(self.tmp, f"cmd-{self.seq:03d}-{cmd_id}-bg.out")
        with open(out_path, "wb") as out:
            p = subprocess.Popen(self.ground_argv(*args, "--id", cmd_id, timeout_s=timeout_s), stdin=subprocess.DEVNULL,
                                 stdout=out, stderr=subprocess.STDOUT, env=self.env, start_new_session=True,
                                 preexec_fn=die_with_parent)
        self.children.append(p)
        return p, out_path

    def finish_command(self, handle, timeout_s):
        """Waits for a start_command process; returns (exit code, its JSON lines, its other lines)."""
        p, out_path = handle
        try:
            p.wait(timeout_s)
        except subprocess.TimeoutExpired:
            kill_group(p.pid, signal.SIGKILL)
            raise AssertionError(f"background gnc-ground did not exit within {timeout_s} s")
        events, other = [], []
        with open(out_path, errors="replace") as f:
            for line in f.read().splitlines():
                try:
                    events.append(json.loads(line))
                except ValueError:
                    other.append(line)
        return p.returncode, events, other

    def command(self, watch, args, cmd_id, timeout_s=60):
        """Runs `gnc-ground --json --timeout-s T ARGS --id ID` and returns (exit code, its JSON lines).

        A volatile command written before the reader of its service matched never reaches it (under load, or
        over a lossy link). gnc-ground writes it again itself, same id, after 3 s without any ack (--resend-s;
        its "resent" lines are logged below with its output). Should that not be enough, the command is sent
        again from a new gnc-ground with the *same* id after LOST_AFTER_S wall seconds without any ack in the
        background watch, up to ATTEMPTS sends -- safe, since duplicate ids are ignored (docs/design.md §11) --
        and every such resend is logged."""
        argv = self.ground_argv(*args, "--id", cmd_id, timeout_s=timeout_s)
        for attempt in range(1, ATTEMPTS + 1):
            self.seq += 1
            out_path = os.path.join(self.tmp, f"cmd-{self.seq:03d}-{cmd_id}-{attempt}.out")
            with open(out_path, "wb") as out:
                p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                     env=self.env, start_new_session=True, preexec_fn=die_with_parent)
            self.children.append(p)
            t0 = time.monotonic()
            lost = False
            while p.poll() is None:
                waited = time.monotonic() - t0
                if attempt < ATTEMPTS and waited > self.lost_after_s and not watch.acks(cmd_id):
                    lost = True
                    kill_group(p.pid, signal.SIGTERM)
                    try:
                        p.wait(10)
                    except subprocess.TimeoutExpired:
                        kill_group(p.pid, signal.SIGKILL)
                        p.wait()
                    break
                if waited > timeout_s + 30:
                    kill_group(p.pid, signal.SIGKILL)
                    raise AssertionError(f"gnc-ground {' '.join(args)} did not exit within {timeout_s + 30} s")
                time.sleep(0.1)
            with open(out_path, errors="replace") as f:
                text = f.read()
            if lost:
                self.resends += 1
                log(f"WARNING: command {cmd_id} ({' '.join(args)}) got no ack in {self.lost_after_s:.0f} s: "
                    "lost before its reader matched; sending it again with the same id")
                continue
            events, other = [], []
            for line in text.splitlines():
                try:
                    events.append(json.loads(line))
                except ValueError:
                    other.append(line)
            if attempt > 1:
                first_arrived = any(f"duplicate command {cmd_id} ignored" in self.service_log(n)
                                    for n in ("attitude-planner", "thermal-monitor", "ephemeris"))
                log(f"resent {cmd_id}: " + ("the first send HAD arrived (a service logged the resend as a duplicate):"
                                            " its acks were lost" if first_arrived else
                                            "the first send never reached the service"))
            log(f"gnc-ground {' '.join(args)} --id {cmd_id}: exit {p.returncode}"
                + "".join(f"\n    {e.get('state')} ({e.get('service')}) {e.get('reason', '')}" for e in events
                          if e.get("event") == "ack")
                + "".join(f"\n    | {line}" for line in other))
            return p.returncode, events
        raise AssertionError("unreachable")


class Watch:
    """`gnc-ground watch --json` in the background (all events: acks, alarms, plans, liveliness, gaps, and
    attitude/thermal lines every EVERY_S sim seconds), its output kept in a file and parsed on demand.

    The cases start it before the graph, as an operator's console would be: it then sees every service come up,
    and it does not join a running lockstep graph -- which, with Fast DDS 2.9 here, intermittently stops
    thermal/status from reaching anyone (the clock then limps on at one tick per 3 s: a service/bus bug,
    reported with its reproduction). Short-lived gnc-ground commands still join the running graph."""

    def __init__(self, case):
        self.case = case
        self.path = os.path.join(case.tmp, f"watch-{len(case.watches) + 1}.jsonl")
        argv = case.ground_argv("watch", "--every-s", str(EVERY_S))
        with open(self.path, "wb") as out:
            self.proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT,
                                         env=case.env, start_new_session=True, preexec_fn=die_with_parent)

    def lines(self):
        with open(self.path, errors="replace") as f:
            return f.read().splitlines()

    def events(self, kind=None):
        out = []
        for line in self.lines():
            try:
                e = json.loads(line)
            except ValueError:
                continue      # a line being written, or a warning on stderr
            if kind is None or e.get("event") == kind:
                out.append(e)
        return out

    def acks(self, cmd_id, state=None):
        return [e for e in self.events("ack") if e.get("command_id") == cmd_id and (state is None or
                                                                                      e.get("state") == state)]

    def wait(self, what, predicate, timeout):
        """Waits until predicate(events) is truthy and returns it."""
        def probe():
            check(self.proc.poll() is None, f"the watch exited ({self.proc.returncode}) while waiting for {what}")
            return predicate(self.events())
        return self.case.wait_for(what, probe, timeout)

    def wait_ack(self, cmd_id, state, timeout):
        return self.wait(f"ack {state} of {cmd_id}", lambda ev: next(
            (e for e in ev if e.get("event") == "ack" and e.get("command_id") == cmd_id and e.get("state") == state),
            None), timeout)

    def wait_verdict(self, cmd_id, timeout):
        """The planner's verdict on a maneuver: its PLAN_READY or REJECTED ack, whichever comes."""
        return self.wait(f"PLAN_READY or REJECTED of {cmd_id}", lambda ev: next(
            (e for e in ev if e.get("event") == "ack" and e.get("command_id") == cmd_id
             and e.get("state") in ("PLAN_READY", "REJECTED")), None), timeout)

    def wait_end(self, cmd_id, timeout):
        """A maneuver's last ack: COMPLETED, FAILED or ABORTED, whichever comes."""
        return self.wait(f"COMPLETED or FAILED of {cmd_id}", lambda ev: next(
            (e for e in ev if e.get("event") == "ack" and e.get("command_id") == cmd_id
             and e.get("state") in ("COMPLETED", "FAILED", "ABORTED")), None), timeout)

    def wait_plan(self, plan_id, timeout):
        return self.wait(f"the plan {plan_id}", lambda ev: next(
            (e for e in ev if e.get("event") == "plan" and e["plan_id"] == plan_id), None), timeout)

    def wait_sim_time(self, t_s, timeout):
        return self.wait(f"sim time {t_s:.0f} s", lambda ev: next(
            (e for e in ev if e.get("event") == "attitude" and e["t_s"] >= t_s), None), timeout)

    def stop(self):
        if self.proc.poll() is None:
            kill_group(self.proc.pid, signal.SIGINT)   # gnc-ground deletes its participant on SIGINT
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                kill_group(self.proc.pid, signal.SIGKILL)
                self.proc.wait()


def acks_of(events, cmd_id=None):
    return [e for e in events if e.get("event") == "ack" and (cmd_id is None or e.get("command_id") == cmd_id)]


def states(acks):
    return [a["state"] for a in acks]


def attitude_at_or_after(watch, t_s):
    return next((e for e in watch.events("attitude") if e["t_s"] >= t_s), None)


def attitude_at_or_before(watch, t_s):
    return next((e for e in reversed(watch.events("attitude")) if e["t_s"] <= t_s), None)


def check_sunlit_edges(watch, orbit, noon_t, entry_t):
    """The thermal status' sunlit flag (from gnc-ephemeris) must switch to eclipse at the computed entry time."""
    status = [e for e in watch.events("thermal") if noon_t <= e["t_s"] <= entry_t + 600]
    lit = [e["t_s"] for e in status if e["sunlit"] and e["t_s"] <= entry_t + 600]
    dark = [e["t_s"] for e in status if not e["sunlit"]]
    check(lit and dark, f"no thermal status around the eclipse entry at t={entry_t:.0f} s")
    first_dark = dark[0]
    last_lit = max(t for t in lit if t < first_dark)
    tol = EVERY_S + 5
    check(last_lit <= entry_t + tol and first_dark >= entry_t - tol,
          f"sunlit flag changes between t={last_lit} and {first_dark} s, but the eclipse entry computed from "
          f"beta* = {math.degrees(orbit.beta_star):.2f} deg is at t={entry_t:.1f} s")
    log(f"eclipse entry: computed t={entry_t:.1f} s (noon + {(entry_t - noon_t) / 60:.2f} min, "
        f"beta* {math.degrees(orbit.beta_star):.2f} deg), status sunlit -> eclipse between {last_lit} and {first_dark}")


def check_lifecycle(acks, cmd_id, expect=LIFECYCLE):
    got = states(acks)
    check(got == list(expect), f"{cmd_id}: ack lifecycle {got}, expected {list(expect)}")
    check(all(a["service"] == "gnc-attitude-planner" for a in acks), f"{cmd_id}: acks from {set(a['service'] for a in acks)}")


# ---------------------------------------------------------------------------------------------- cases


def run_case(cases, watchdog_s, doc, case_class=None):
    """The command line of a graph test driver: CASE --bin-dir DIR --repo DIR; runs cases[CASE] on its Case under a
    watchdog of watchdog_s(case) wall seconds (below the ctest TIMEOUT, so that the cleanup still runs)."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("case", choices=sorted(cases))
    ap.add_argument("--bin-dir", required=True, help="where gnc-ground and the services are")
    ap.add_argument("--repo", required=True, help="the source tree (deploy/gnc-launch, deploy/graph, deploy/config)")
    args = ap.parse_args()
    limit = watchdog_s(args.case)

    def on_signal(signum, _frame):
        raise Watchdog(f"signal {signum}" if signum != signal.SIGALRM else f"watchdog: {limit} s wall")
    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGALRM):
        signal.signal(s, on_signal)
    signal.alarm(limit)
    c = (case_class or Case)(args.case, args.bin_dir, args.repo)
    t0 = time.monotonic()
    failed = True
    try:
        cases[args.case](c)
        failed = False
    except BaseException as e:
        # The reason first, before the dumps of the cleanup: a CI excerpt of a long output keeps its beginning.
        sys.stderr.write(f"[{time.strftime('%H:%M:%S')}] {args.case}: FAILED: {type(e).__name__}: {str(e)[:800]}\n")
        sys.stderr.flush()
        raise
    finally:
        signal.alarm(0)
        c.cleanup(failed)
    log(f"{args.case}: PASSED in {time.monotonic() - t0:.1f} s wall")
