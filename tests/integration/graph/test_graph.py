#!/usr/bin/env python3
"""Integration tests of the real GN&C service graph (docs/design.md §14): deploy/gnc-launch starts the services of
deploy/graph/default.json on a private DDS domain, gnc-ground --json drives them, the tests assert on what the
ground sees (acks, plans, alarms, attitude and thermal telemetry, liveliness).

Usage: test_graph.py CASE --bin-dir DIR --repo DIR     (cases: see CASES at the bottom)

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

# One DDS domain per case, so that cases can run in parallel with each other and with other tests.
DOMAINS = {"eigenaxis": 41, "frozen_sun_alarm": 42, "malformed": 43, "thermal_restart": 44, "opm": 55,
           "optimal_reject_abort": 56, "tcopm": 57}
MARKER_VAR = "GNC_GRAPH_TEST_MARKER"
WATCHDOG_S = 270          # below the ctest TIMEOUT (300 s), so that the cleanup still runs
WATCHDOG_OVERRIDE_S = {"frozen_sun_alarm": 420,   # 93 min of sim time to noon + 20 min to the alarm: slow when loaded
                       "opm": 420,   # two 93-min spans of sim time (wait for noon, fly): ctest TIMEOUT 450
                       "tcopm": 870}  # 118 min of sim time to the start, 93 min of flight: ctest TIMEOUT 900
EVERY_S = 10.0            # sim seconds between the watch's attitude/status lines
LOST_AFTER_S = 8.0        # wall seconds without any ack before a command counts as lost (see Case.command)
ATTEMPTS = 3
SERVICES = ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner")
SERVICE_LOGS = ("ephemeris", "actuator-sim", "thermal-monitor", "attitude-planner")
LIFECYCLE = ("RECEIVED", "ACCEPTED", "PLANNING", "PLAN_READY", "EXECUTING", "COMPLETED")
PR_SET_PDEATHSIG = 1

try:
    LIBC = ctypes.CDLL(None, use_errno=True)
except OSError:
    LIBC = None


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

    # --- launcher ---
    def graph_with_planner_args(self, *args):
        """A copy of default.json in the temp dir whose attitude planner gets extra arguments."""
        with open(os.path.join(self.repo, "deploy", "graph", "default.json")) as f:
            graph = json.load(f)
        for svc in graph["services"]:
            if svc["name"] == "attitude-planner":
                svc["args"] = list(svc.get("args", [])) + list(args)
        path = os.path.join(self.tmp, "graph.json")
        with open(path, "w") as f:
            json.dump(graph, f)
        return path

    def graph_with_ephemeris_beta(self, beta_deg):
        """A copy of default.json in the temp dir whose ephemeris builds the synthetic geometry at beta_deg."""
        return self.graph_with_ephemeris_args({"--beta-deg": str(beta_deg)}, "graph_beta.json")

    def graph_with_ephemeris_args(self, options, file_name):
        """A copy of default.json in the temp dir whose ephemeris has these options (set or replaced)."""
        with open(os.path.join(self.repo, "deploy", "graph", "default.json")) as f:
            graph = json.load(f)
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
        argv = [os.path.join(self.repo, "deploy", "gnc-launch"), "--graph",
                graph or os.path.join(self.repo, "deploy", "graph", "default.json"), "--domain", str(self.domain),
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
        return launcher_run.read_text(self.launcher_out)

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

    def cleanup(self, failed):
        """Always runs: stop whatever is still running, SIGKILL what is left, keep the temp dir on failure."""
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
        return [self.ground_exe, "--domain", str(self.domain), *self.ground_security, "--json", "--timeout-s",
                str(timeout_s), *args]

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

    def command(self, watch, args, cmd_id, timeout_s=60):
        """Runs `gnc-ground --json --timeout-s T ARGS --id ID` and returns (exit code, its JSON lines).

        gnc-ground sends once the first ground/command reader has matched; under load the reader of the
        service the command is for may not have matched yet and the (volatile) command is lost: no ack ever
        comes (a gnc-ground bug, reported). Such a command is sent again with the *same* id after LOST_AFTER_S
        wall seconds without any ack in the background watch, up to ATTEMPTS sends -- safe, since duplicate ids
        are ignored (docs/design.md §11) -- and every resend is logged."""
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
                if attempt < ATTEMPTS and waited > LOST_AFTER_S and not watch.acks(cmd_id):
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
                log(f"WARNING: command {cmd_id} ({' '.join(args)}) got no ack in {LOST_AFTER_S:.0f} s: "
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

def case_eigenaxis(c):
    """(a) eigenaxis +XVV -> -XVV in 93 min, lockstep, beta = 0: COMPLETED, final attitude within 0.5 deg of -XVV,
    propellant within 5 % of the plan's predicted figure, no actual SSV alarm during the maneuver.

    Why alarms before the start do not count: in the +XVV hold at beta = 0 the sun circles the body in the X-Z
    plane at n cos(beta) = 3.87 deg/min, well above the 1.67 deg/min rate limit, so a hold raises no rate alarm;
    but it crosses the same 16.7-deg cones every orbit (~8.6 min of each sunlit pass: 33.4 deg / 3.87 deg/min),
    and the cone dwell is accumulated from the start of the hold (docs/design.md §6 item 3), so a hold of more than about
    two orbits raises an actual *dwell* alarm of its own. The graph holds +XVV for well under a minute of sim time
    here, but any alarm raised before the maneuver starts (or attributed to the hold) is the hold's, not the
    maneuver's."""
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id("eig")
    t0 = time.monotonic()
    rc, out = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", "eigenaxis", "--duration-min", "93",
                            "--start", "now", "--wait"], cmd, timeout_s=220)
    wall = time.monotonic() - t0
    check(rc == 0, f"maneuver --wait exited {rc}, expected 0 (COMPLETED)")
    check_lifecycle(acks_of(out, cmd), cmd)
    plan = w.wait_plan(cmd, 20)
    start, duration = plan["start_t_s"], plan["duration_s"]
    done_t = acks_of(out, cmd)[-1]["t_s"]
    check(abs(duration - 93 * 60) < 1e-6, f"plan duration {duration} s, expected 5580")
    check(start + duration - 1 <= done_t <= start + duration + 5,
          f"COMPLETED at t={done_t} s, the plan ends at {start + duration} s")
    check(not plan["rate_ssv"] and not plan["dwell_ssv"], f"the plan predicts an SSV at beta = 0: {plan['screening']}")
    end = w.wait("attitude after the end", lambda ev: next(
        (e for e in ev if e.get("event") == "attitude" and e["t_s"] >= start + duration), None), 30)
    check(end["t_s"] <= start + duration + EVERY_S + 1, f"no attitude line near the end (first at t={end['t_s']})")
    err = angle_deg(quat_from_ypr(end["yaw_deg"], end["pitch_deg"], end["roll_deg"]), quat_from_ypr(180, 0, 0))
    log(f"final attitude at t={end['t_s']}: ypr ({end['yaw_deg']:.3f}, {end['pitch_deg']:.3f}, {end['roll_deg']:.3f})"
        f" deg, {err:.3f} deg from -XVV (actuator's own attitude error {end['attitude_error_deg']:.3f} deg)")
    check(err <= 0.5, f"final attitude {err:.3f} deg from -XVV (limit 0.5)")
    before = attitude_at_or_before(w, start)
    check(before is not None and before["t_s"] >= start - EVERY_S - 1, "no attitude line at the maneuver start")
    used = end["propellant_kg"] - before["propellant_kg"]
    predicted = plan["predicted_propellant_kg"]
    log(f"propellant: {used:.3f} kg used from t={before['t_s']} to {end['t_s']}, plan predicted {predicted:.3f} kg"
        f" ({100 * (used / predicted - 1):+.1f} %); maneuver wall time {wall:.1f} s")
    check(predicted > 0 and abs(used - predicted) <= 0.05 * predicted,
          f"propellant used {used:.3f} kg is not within 5 % of the predicted {predicted:.3f} kg")
    actual = [a for a in w.events("alarm") if not a["predicted"] and start <= a["raised_t_s"] <= done_t]
    check(not actual, f"actual SSV alarms during the maneuver at beta = 0: {actual}")
    flagged = [s for s in w.events("thermal") if s["maneuver_id"] == cmd and (s["rate_ssv"] or s["dwell_ssv"])]
    check(not flagged, f"thermal status flags an SSV during the maneuver: {flagged[:3]}")
    check(any(s["maneuver_id"] == cmd for s in w.events("thermal")), "no thermal status for the maneuver")
    c.stop_graph()


def wait_actual_rate_alarm(w, cmd, after_t, timeout):
    return w.wait(f"an actual rate alarm of {cmd} raised after t={after_t:.0f} s", lambda ev: next(
        (e for e in ev if e.get("event") == "alarm" and not e["predicted"] and e["kind"] == "rate"
         and e["state"] == "RAISED" and e["maneuver_id"] == cmd and e["raised_t_s"] > after_t), None), timeout)


def check_sunlit_alarm(alarm, lit_from, entry_t):
    check(lit_from <= alarm["raised_t_s"] <= entry_t,
          f"rate alarm raised at t={alarm['raised_t_s']} s, outside the sunlit part [{lit_from:.0f}, {entry_t:.0f}] s")
    check(lit_from - 1 <= alarm["window_start_t_s"] and alarm["window_end_t_s"] <= entry_t + 1,
          f"rate alarm window [{alarm['window_start_t_s']}, {alarm['window_end_t_s']}] s not inside the sunlit part "
          f"[{lit_from:.0f}, {entry_t:.0f}] s")
    check(alarm["value"] < alarm["threshold"], f"rate alarm value {alarm['value']} >= threshold {alarm['threshold']}")


def case_frozen_sun_alarm(c):
    """(b) ypr:0,160,0 in 40 min from orbit noon at beta = 0: the LVLH frame turns at n = 3.87 deg/min about the
    orbit normal, which at +XVV is body -Y; the pitch, 4.4 deg/min about +Y while coasting, cancels most of it, so
    the sun nearly stands still in the body (~0.6 deg/min) and an actual rate SSV alarm is RAISED in the sunlit part
    after noon, seen by the background watch; `gnc-ground ack ID` -> COMPLETED and the watch shows ACKNOWLEDGED."""
    o = c.orbit
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id("fs")
    rc, out = c.command(w, ["maneuver", "--to", "ypr:0,160,0", "--algorithm", "eigenaxis", "--duration-min", "40",
                            "--start", "orbit-noon"], cmd, timeout_s=60)
    check(rc == 0, f"maneuver exited {rc}, expected 0 (accepted)")
    check(not [a for a in acks_of(out, cmd) if a["state"] in ("REJECTED", "FAILED")], f"{cmd} refused: {out}")
    plan = w.wait_plan(cmd, 30)
    noon = plan["start_t_s"]
    k = round(noon / o.period_s)
    check(k >= 1 and abs(noon - k * o.period_s) < 30,
          f"orbit-noon start at t={noon} s is not a noon (t=0 is one; period {o.period_s:.1f} s)")
    check(plan["rate_ssv"], f"the plan's screening does not predict the frozen-sun rate SSV: {plan['screening']}")
    w.wait("the plan's predicted rate alarm", lambda ev: next(
        (e for e in ev if e.get("event") == "alarm" and e["predicted"] and e["kind"] == "rate"
         and e["maneuver_id"] == cmd and e["state"] == "RAISED"), None), 30)
    predicted = [a for a in w.events("alarm") if a["predicted"] and a["maneuver_id"] == cmd]
    log(f"plan: start t={noon} s, predicted {plan['predicted_propellant_kg']:.2f} kg, {plan['screening']}; "
        f"predicted alarms {[a['kind'] for a in predicted]}")
    entry = noon + o.noon_to_entry_s
    t0 = time.monotonic()
    alarm = wait_actual_rate_alarm(w, cmd, noon, 330)
    log(f"actual rate alarm {alarm['alarm_id']} RAISED at t={alarm['raised_t_s']} s (noon + "
        f"{(alarm['raised_t_s'] - noon) / 60:.1f} min, {time.monotonic() - t0:.0f} s wall after the plan): "
        f"{alarm['message']}")
    check_sunlit_alarm(alarm, noon, entry)
    rc, out = c.command(w, ["ack", alarm["alarm_id"]], c.new_id("ack"), timeout_s=30)
    check(rc == 0, f"ack exited {rc}, expected 0 (COMPLETED)")
    ack_states = states(acks_of(out))
    check(ack_states and ack_states[-1] == "COMPLETED" and "REJECTED" not in ack_states,
          f"ack lifecycle {ack_states}")
    check(all(a["service"] == "gnc-thermal-monitor" for a in acks_of(out)), "the ack was not answered by the monitor")
    acked = w.wait(f"ACKNOWLEDGED of {alarm['alarm_id']}", lambda ev: next(
        (e for e in ev if e.get("event") == "alarm" and e["alarm_id"] == alarm["alarm_id"]
         and e["state"] == "ACKNOWLEDGED"), None), 30)
    log(f"watch: {alarm['alarm_id']} ACKNOWLEDGED at t={acked['t_s']} s")
    done = w.wait_ack(cmd, "COMPLETED", 200)
    check_lifecycle(w.acks(cmd), cmd)
    check(abs(done["t_s"] - (noon + 2400)) <= 5, f"COMPLETED at t={done['t_s']} s, the plan ends at {noon + 2400}")
    check_sunlit_edges(w, o, noon, entry)
    c.stop_graph()


def case_malformed(c):
    """(c) malformed maneuvers are REJECTED by the planner with a non-empty reason (exit 1) and never accepted; a
    duplicate command id is ignored (no second lifecycle, no second plan); every service is still alive
    afterwards (same pids, liveliness never lost) and a final valid hold is COMPLETED."""
    w = c.watch()
    pids0 = c.start_graph()
    w.wait(f"liveliness of {SERVICES}", lambda ev: all(any(e.get("event") == "liveliness" and e["service"] == s
                                                           and e["alive"] for e in ev) for s in SERVICES), 60)
    w.wait_sim_time(60.0, 60)

    # The duplicate first: a small valid maneuver, then the very same command (same id) once more.
    dup = c.new_id("dup")
    args = ["maneuver", "--to", "ypr:0,10,0", "--algorithm", "eigenaxis", "--duration-min", "5", "--start", "now",
            "--wait"]
    rc, out = c.command(w, args, dup, timeout_s=90)
    check(rc == 0, f"the valid maneuver {dup} exited {rc}, expected 0")
    check_lifecycle(acks_of(out, dup), dup)
    rc2, _ = c.command(w, args, dup, timeout_s=20)
    time.sleep(3.0)   # room for a second lifecycle, were the duplicate not ignored
    check(rc2 == 0, f"resending {dup}: exit {rc2}; expected 0 (its recorded lifecycle ends COMPLETED)")
    check_lifecycle(w.acks(dup), dup)   # exactly one RECEIVED ... COMPLETED in the watch
    plans = [p for p in w.events("plan") if p["plan_id"] == dup]
    check(len({(p["t_s"], p["start_t_s"]) for p in plans}) == 1, f"the duplicate was planned again: {plans}")

    malformed = [
        ("NaN duration", ["--to", "-XVV", "--duration-min", "nan"]),
        ("infinite duration", ["--to", "-XVV", "--duration-min", "inf"]),
        ("unknown attitude", ["--to", "+ZVV"]),
        ("ypr with two angles", ["--to", "ypr:10,20"]),
        ("NaN yaw", ["--to", "ypr:nan,0,0"]),
        ("negative duration", ["--to", "-XVV", "--duration-min=-5"]),
        ("zero duration", ["--to", "-XVV", "--duration-min", "0"]),
        ("unknown algorithm", ["--to", "-XVV", "--algorithm", "warp"]),
        ("start in the past", ["--to", "-XVV", "--start", "t=0"]),
        ("unparsable start", ["--to", "-XVV", "--start", "t=soon"]),
    ]
    problems = []    # gathered, so that one failure does not hide the others
    for what, extra in malformed:
        cmd = c.new_id("bad")
        rc, out = c.command(w, ["maneuver", *extra, "--wait"], cmd, timeout_s=20)
        acks = acks_of(out, cmd)
        rejected = [a for a in acks if a["state"] == "REJECTED"]
        reason = rejected[0]["reason"] if rejected else None
        if rc == 1 and states(acks) == ["RECEIVED", "REJECTED"] and reason and \
                all(a["service"] == "gnc-attitude-planner" for a in acks):
            log(f"  {what}: REJECTED: {reason}")
        else:
            seen = [l.strip() for l in c.service_log("attitude-planner").splitlines() if cmd in l]
            problems.append(f"{what} ({' '.join(extra)}, id {cmd}): exit {rc}, acks {states(acks)}, reason {reason!r};"
                            f" the planner's log about it: {seen}")
    if [p for p in w.events("plan") if p["plan_id"].startswith("bad-")]:
        problems.append("a malformed maneuver was planned")

    # Everyone still alive: same pids, no liveliness lost, no restart, and a valid hold completes.
    pids1 = c.pids()
    if pids1 != pids0 or not all(alive(p) for p in pids1.values()):
        problems.append(f"services restarted or gone: pids {pids0} -> {pids1}")
    lost = [e for e in w.events("liveliness") if not e["alive"]]
    if lost:
        problems.append(f"liveliness lost: {lost}")
    if re.search(r"^\[launcher\] .* exited", c.launcher_output(), re.M):
        problems.append("a service exited:\n" + c.launcher_output())
    hold = c.new_id("hold")
    # the vehicle holds where the duplicate maneuver left it (a hold elsewhere is rightly rejected)
    rc, out = c.command(w, ["hold", "--attitude", "ypr:0,10,0", "--wait"], hold, timeout_s=20)
    if not (rc == 0 and "COMPLETED" in states(acks_of(out, hold))):
        problems.append(f"the final valid hold {hold}: exit {rc}, acks {states(acks_of(out, hold))}")
    check(not problems, f"{len(problems)} problem(s):\n  " + "\n  ".join(problems))
    c.stop_graph()


def case_thermal_restart(c):
    """(d) The thermal monitor SIGKILLed mid-maneuver: the launcher restarts it (new pid), the watch shows its
    liveliness LOST then UP again, thermal status resumes, and the restarted monitor raises the frozen-sun alarm.

    The frozen-sun pitch ypr:0,160,0 (40 min) starts at eclipse exit, so that the whole maneuver is sunlit (at
    beta = 0 sunlight lasts 2(pi - beta*)/n = 56.8 min). The restarted monitor restores its window and alarms from its
    checkpoint (at most a wall second old) and says `rebuilt` with the number of ticks it never saw."""
    o = c.orbit
    w = c.watch()
    pids0 = c.start_graph()
    w.wait(f"liveliness of {SERVICES}", lambda ev: all(any(e.get("event") == "liveliness" and e["service"] == s
                                                           and e["alive"] for e in ev) for s in SERVICES), 60)
    w.wait_sim_time(5.0, 60)
    exit_t = math.ceil(o.noon_to_exit_s * 10) / 10 + 0.1       # eclipse exit of the first orbit (t=0 is noon)
    entry = o.period_s + o.noon_to_entry_s                       # the next eclipse entry
    cmd = c.new_id("tr")
    rc, out = c.command(w, ["maneuver", "--to", "ypr:0,160,0", "--algorithm", "eigenaxis", "--duration-min", "40",
                            "--start", f"t={exit_t:.1f}"], cmd, timeout_s=60)
    check(rc == 0, f"maneuver exited {rc}, expected 0 (accepted)")
    w.wait_ack(cmd, "EXECUTING", 200)
    at = w.wait_sim_time(exit_t + 240, 120)     # 4 min into the maneuver
    old = c.pids()["thermal-monitor"]
    last_status = max(e["t_s"] for e in w.events("thermal"))
    os.kill(old, signal.SIGKILL)
    t_kill = time.monotonic()
    log(f"SIGKILLed gnc-thermal-monitor (pid {old}) at about t={at['t_s']} s (last status t={last_status} s)")
    new = c.wait_for("a new thermal-monitor pid", lambda: (lambda p: p if p not in (None, old) else None)(
        c.pids().get("thermal-monitor")), 30)
    log(f"restarted as pid {new} after {time.monotonic() - t_kill:.1f} s wall")
    check(alive(new) and not alive(old), "the old monitor is alive or the new one is not")
    check(re.search(r"^\[launcher\] +thermal-monitor exited \(signal 9\); restarting in [0-9.]+ s \(restart 1\)$",
                    c.launcher_output(), re.M), "the launcher did not report the restart")
    n_before = len(w.lines())

    # The killed writer's liveliness is LOST and the restarted one's is UP: the restart (0.5 s backoff) can come up
    # before the old writer's 1-s lease expires, so the two may arrive in either order.
    def lost_and_up_again(ev):
        mine = [(i, e["alive"]) for i, e in enumerate(ev)
                if e.get("event") == "liveliness" and e["service"] == "gnc-thermal-monitor"]
        lost = [i for i, alive in mine if not alive]
        ups = [i for i, alive in mine if alive]
        return (lost[0], ups[1]) if lost and len(ups) >= 2 else None
    w.wait("liveliness LOST of the killed gnc-thermal-monitor and UP of the restarted one", lost_and_up_again, 60)
    resumed = w.wait("thermal status after the restart", lambda ev: next(
        (e for i, e in enumerate(ev) if e.get("event") == "thermal" and i >= lost_and_up_again(ev)[1]
         and e["t_s"] > last_status), None), 60)
    log(f"thermal status resumed at t={resumed['t_s']} s (maneuver {resumed['maneuver_id']})")
    check(resumed["maneuver_id"] == cmd, f"the restarted monitor follows {resumed['maneuver_id']}, not {cmd}")
    alarm = wait_actual_rate_alarm(w, cmd, last_status, 200)
    log(f"after the restart: actual rate alarm {alarm['alarm_id']} RAISED at t={alarm['raised_t_s']} s: "
        f"{alarm['message']}")
    # The restarted monitor restored its window from its checkpoint, so the alarm's window may begin before the
    # restart; it must still be a sunlit, frozen-sun window of this maneuver.
    check_sunlit_alarm(alarm, exit_t, entry)
    after = [e for e in w.events("thermal") if e["t_s"] > last_status]
    missed = max((e["missed_ticks"] for e in after), default=0)
    check(all(e["rebuilt"] == (e["missed_ticks"] > 0) for e in after), "status says rebuilt without missed ticks or v.v.")
    log(f"after the restart: {missed} ticks missed, status rebuilt={any(e['rebuilt'] for e in after)}")
    # The ground shows the gap: a 'gap' report must be followed by 'resumed'.
    ev = w.events()
    gaps = [i for i, e in enumerate(ev) if e.get("event") == "gap" and "last_t_s" in e]
    for i in gaps:
        check(any(e.get("event") == "resumed" for e in ev[i + 1:]), f"gap {ev[i]} never RESUMED")
    log(f"gap reports: {[ev[i] for i in gaps]}, resumed: {[e for e in ev if e.get('event') == 'resumed']}")
    done = w.wait_ack(cmd, "COMPLETED", 200)
    check_lifecycle(w.acks(cmd), cmd)
    # Other services may be reported LOST for a moment right after the restart (measured: 0.1 s, the new
    # participant's discovery delays the liveliness assertions); each must be reported UP again at once and never
    # restarted (the launcher's 3-s grace), which the pid check below proves.
    ev = w.events("liveliness")
    for i, e in enumerate(ev):
        if not e["alive"] and e["service"] not in ("gnc-thermal-monitor", "unknown service"):
            check(any(f["alive"] and f["service"] == e["service"] for f in ev[i + 1:]),
                  f"{e['service']} lost liveliness and never came back")
    pids1 = c.pids()
    check({k: v for k, v in pids1.items() if k != "thermal-monitor"} ==
          {k: v for k, v in pids0.items() if k != "thermal-monitor"}, f"other services restarted: {pids0} -> {pids1}")
    log(f"maneuver COMPLETED at t={done['t_s']} s despite the monitor's restart; watch lines after the kill: "
        f"{len(w.lines()) - n_before}")
    c.stop_graph(lockstep_gaps_allowed=True)  # the clock waits for the killed monitor until it times out


def ack_index(events, cmd_id, state):
    return next((i for i, e in enumerate(events) if e.get("event") == "ack" and e.get("command_id") == cmd_id
                 and e.get("state") == state), None)


def case_opm(c):
    """(e) OPM +XVV -> -XVV in 93 min from orbit noon at beta = 0, lockstep.

    The solve runs in the planner's worker thread: the clock keeps ticking between PLANNING and PLAN_READY and no
    service loses liveliness. The plan (predicted = closed-loop propellant of the planner's screening, the
    eigenaxis figure beside it) is published before EXECUTING, and any predicted alarm of it too. The pending plan is
    then aborted and the same maneuver commanded again: that re-plan is warm-started (its PLANNING detail says so).
    The re-planned maneuver flies to COMPLETED:
    - final attitude within 0.5 deg of -XVV: the planner's screening already rejects plans whose closed-loop end
      error (the same actuator-simulator core, same model) exceeds 0.5 deg, the issue 5 re-integration limit;
    - propellant used within 10 % of the plan's closed-loop prediction: the graph flies that same core at the same
      rate; what differs is the state at the start (the vehicle arrives from a hold with its residual error, not
      exactly on the reference) and PWM phasing;
    - propellant used <= 0.25 x the eigenaxis figure: the issue's target is <= 0.10 x eigenaxis for the *plan*;
      closed loop, minimum on-times and the controller's corrections of the open-loop-unstable motion add to the
      planned L1 cost (the library measured 1.87 kg flown for 1.16 kg planned, x1.6, i.e. ~0.16 x eigenaxis for a
      0.10 plan), so 0.25 still demands a four-fold saving over the eigenaxis while tolerating that overhead."""
    o = c.orbit
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(5.0, 60)
    args = ["maneuver", "--to", "-XVV", "--algorithm", "opm", "--duration-min", "93", "--start", "orbit-noon"]
    first = c.new_id("opm")
    rc, out = c.command(w, args, first, timeout_s=60)
    check(rc == 0, f"opm maneuver exited {rc}, expected 0 (accepted)")
    planning = w.wait_ack(first, "PLANNING", 30)
    check("cold" in planning["reason"], f"first OPM PLANNING detail does not say cold: {planning['reason']}")
    ready = w.wait_verdict(first, 120)
    check(ready["state"] == "PLAN_READY", f"the OPM was rejected: {ready['reason']}")
    check(ready["t_s"] > planning["t_s"], f"the sim clock stood still while solving: PLANNING at t={planning['t_s']}, "
          f"PLAN_READY at t={ready['t_s']}")
    log(f"cold OPM: PLANNING t={planning['t_s']} -> PLAN_READY t={ready['t_s']} (sim clock ran "
        f"{ready['t_s'] - planning['t_s']:.1f} s during solve + screening): {ready['reason']}")
    plan1 = w.wait_plan(first, 20)
    # abort the pending plan (it waits for noon) and command the same maneuver again: a warm re-plan
    rc, _ = c.command(w, ["abort"], c.new_id("abort"), timeout_s=30)
    check(rc == 0, f"abort of the pending OPM exited {rc}")
    w.wait_ack(first, "ABORTED", 30)
    cmd = c.new_id("opm")
    rc, out = c.command(w, args, cmd, timeout_s=60)
    check(rc == 0, f"opm re-plan exited {rc}, expected 0 (accepted)")
    planning2 = w.wait_ack(cmd, "PLANNING", 30)
    check("warm" in planning2["reason"] and first in planning2["reason"],
          f"the re-plan of the same maneuver is not warm-started from {first}: {planning2['reason']}")
    ready2 = w.wait_verdict(cmd, 120)
    check(ready2["state"] == "PLAN_READY", f"the warm OPM re-plan was rejected: {ready2['reason']}")
    log(f"warm OPM: PLANNING t={planning2['t_s']} -> PLAN_READY t={ready2['t_s']}: {ready2['reason']}")
    plan = w.wait_plan(cmd, 20)
    noon, duration = plan["start_t_s"], plan["duration_s"]
    k = round(noon / o.period_s)
    check(k >= 1 and abs(noon - k * o.period_s) < 30, f"orbit-noon start at t={noon} s is not a noon")
    check(noon == plan1["start_t_s"], f"the re-plan starts at t={noon}, the first plan at {plan1['start_t_s']}")
    check(abs(duration - 93 * 60) < 1e-6, f"plan duration {duration} s, expected 5580")
    check(plan["algorithm"] == "opm", f"plan algorithm {plan['algorithm']}")
    predicted, eig = plan["predicted_propellant_kg"], plan["eigenaxis_propellant_kg"]
    check(0 < predicted < eig, f"predicted {predicted} kg is not below the eigenaxis {eig} kg")
    log(f"plan: start t={noon} s, predicted (closed loop) {predicted:.3f} kg, eigenaxis {eig:.3f} kg "
        f"(ratio {predicted / eig:.3f}); {plan['screening']}")
    done = w.wait_ack(cmd, "COMPLETED", 380)
    ev = w.events()
    i_plan = next(i for i, e in enumerate(ev) if e.get("event") == "plan" and e["plan_id"] == cmd)
    i_exec = ack_index(ev, cmd, "EXECUTING")
    check(i_exec is not None and i_plan < i_exec, "the plan was not published before EXECUTING")
    if plan["rate_ssv"] or plan["dwell_ssv"]:
        i_pred = next((i for i, e in enumerate(ev) if e.get("event") == "alarm" and e["predicted"]
                       and e["maneuver_id"] == cmd), None)
        check(i_pred is not None and i_pred < i_exec, "the plan predicts an SSV but no predicted alarm came before EXECUTING")
        log(f"predicted alarms before EXECUTING: {[(e['kind'], e['state']) for e in ev if e.get('event') == 'alarm' and e['predicted'] and e['maneuver_id'] == cmd]}")
    check_lifecycle(w.acks(cmd), cmd)
    check(abs(done["t_s"] - (noon + duration)) <= 5, f"COMPLETED at t={done['t_s']} s, the plan ends at {noon + duration}")
    end = w.wait("attitude after the end", lambda ev: next(
        (e for e in ev if e.get("event") == "attitude" and e["t_s"] >= noon + duration), None), 30)
    check(end["t_s"] <= noon + duration + EVERY_S + 1, f"no attitude line near the end (first at t={end['t_s']})")
    err = angle_deg(quat_from_ypr(end["yaw_deg"], end["pitch_deg"], end["roll_deg"]), quat_from_ypr(180, 0, 0))
    before = attitude_at_or_before(w, noon)
    check(before is not None and before["t_s"] >= noon - EVERY_S - 1, "no attitude line at the maneuver start")
    used = end["propellant_kg"] - before["propellant_kg"]
    log(f"flown: final attitude {err:.3f} deg from -XVV; propellant {used:.3f} kg (predicted {predicted:.3f} kg, "
        f"{100 * (used / predicted - 1):+.1f} %; eigenaxis {eig:.3f} kg, ratio {used / eig:.3f})")
    check(err <= 0.5, f"final attitude {err:.3f} deg from -XVV (limit 0.5)")
    check(abs(used - predicted) <= 0.10 * predicted, f"propellant used {used:.3f} kg is not within 10 % of the "
          f"predicted {predicted:.3f} kg")
    check(used <= 0.25 * eig, f"propellant used {used:.3f} kg is above 0.25 x the eigenaxis {eig:.3f} kg")
    lost = [e for e in w.events("liveliness") if not e["alive"]]
    check(not lost, f"liveliness lost during the OPM: {lost}")
    c.stop_graph()


def case_optimal_reject_abort(c):
    """(f) Invalid OPM/TCOPM requests are REJECTED with the library's reason before any solve; while an OPM is
    planning (a deliberately slow solve: the planner is given 8 perturbed starts per direction on 300 segments) the
    planner keeps answering -- the clock ticks, a hold and a second maneuver are REJECTED as 'being planned' --
    and an abort during PLANNING gives ABORTED, with no plan ever published for it; the graph keeps running (same
    pids, no liveliness lost) and a later eigenaxis maneuver COMPLETES."""
    w = c.watch()
    pids0 = c.start_graph(graph=c.graph_with_planner_args("--optimal-perturbed-starts", "8", "--optimal-segments", "300"))
    w.wait(f"liveliness of {SERVICES}", lambda ev: all(any(e.get("event") == "liveliness" and e["service"] == s
                                                           and e["alive"] for e in ev) for s in SERVICES), 60)
    w.wait_sim_time(5.0, 60)
    invalid = [
        ("OPM longer than one orbit", ["--to", "-XVV", "--algorithm", "opm", "--duration-min", "120"], "longer than one orbit"),
        ("TCOPM target outside the 45-deg tilt envelope", ["--to", "ypr:0,60,0", "--algorithm", "tcopm",
                                                            "--duration-min", "93"], "envelope"),
        ("TCOPM shorter than its 20-min window", ["--to", "ypr:0,10,0", "--algorithm", "tcopm", "--duration-min", "15"],
         "window"),
    ]
    for what, extra, needle in invalid:
        cmd = c.new_id("bad")
        rc, out = c.command(w, ["maneuver", *extra, "--start", "orbit-noon", "--wait"], cmd, timeout_s=30)
        acks = acks_of(out, cmd)
        reason = next((a["reason"] for a in acks if a["state"] == "REJECTED"), "")
        check(rc == 1 and states(acks) == ["RECEIVED", "REJECTED"] and needle in reason,
              f"{what}: exit {rc}, acks {states(acks)}, reason {reason!r} (expected REJECTED mentioning {needle!r})")
        log(f"  {what}: REJECTED: {reason}")

    slow = c.new_id("opm")
    rc, _ = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", "opm", "--duration-min", "93", "--start",
                          "orbit-noon"], slow, timeout_s=60)
    check(rc == 0, f"slow OPM exited {rc}, expected 0 (accepted)")
    planning = w.wait_ack(slow, "PLANNING", 30)
    log(f"PLANNING at t={planning['t_s']}: {planning['reason']}")
    hold = c.new_id("hold")
    rc, out = c.command(w, ["hold", "--wait"], hold, timeout_s=30)
    reason = next((a["reason"] for a in acks_of(out, hold) if a["state"] == "REJECTED"), "")
    check(rc == 1 and "being planned" in reason, f"hold during planning: exit {rc}, reason {reason!r}")
    second = c.new_id("eig")
    rc, out = c.command(w, ["maneuver", "--to", "ypr:0,10,0", "--algorithm", "eigenaxis", "--duration-min", "5",
                            "--wait"], second, timeout_s=30)
    reason = next((a["reason"] for a in acks_of(out, second) if a["state"] == "REJECTED"), "")
    check(rc == 1 and "being planned" in reason, f"second maneuver during planning: exit {rc}, reason {reason!r}")
    check(not w.acks(slow, "PLAN_READY") and not w.acks(slow, "REJECTED"),
          "the slow solve finished before the abort: the test's planner settings no longer make it slow")
    now = max(e["t_s"] for e in w.events("attitude"))
    check(now > planning["t_s"], f"the sim clock did not move while planning (PLANNING t={planning['t_s']}, now {now})")
    rc, out = c.command(w, ["abort"], c.new_id("abort"), timeout_s=30)
    check(rc == 0, f"abort during planning exited {rc}")
    aborted = w.wait_ack(slow, "ABORTED", 30)
    log(f"ABORTED at t={aborted['t_s']}: {aborted['reason']}")
    check("cancelled" in aborted["reason"], f"ABORTED reason does not say the solve was cancelled: {aborted['reason']}")
    check(states(w.acks(slow)) == ["RECEIVED", "ACCEPTED", "PLANNING", "ABORTED"], f"lifecycle {states(w.acks(slow))}")

    # the graph keeps running: a small eigenaxis maneuver completes, then nothing of the aborted OPM ever appears
    after = c.new_id("eig")
    rc, out = c.command(w, ["maneuver", "--to", "ypr:0,10,0", "--algorithm", "eigenaxis", "--duration-min", "5",
                            "--wait"], after, timeout_s=120)
    check(rc == 0, f"eigenaxis maneuver after the abort exited {rc}, expected 0")
    check_lifecycle(acks_of(out, after), after)
    check(not [p for p in w.events("plan") if p["plan_id"] == slow], "a plan was published for the aborted OPM")
    check(states(w.acks(slow)) == ["RECEIVED", "ACCEPTED", "PLANNING", "ABORTED"], f"lifecycle {states(w.acks(slow))}")
    pids1 = c.pids()
    check(pids1 == pids0 and all(alive(p) for p in pids1.values()), f"services restarted or gone: {pids0} -> {pids1}")
    lost = [e for e in w.events("liveliness") if not e["alive"]]
    check(not lost, f"liveliness lost: {lost}")
    c.stop_graph()


def case_tcopm(c):
    """(g) TCOPM +XVV -> -XVV in 93 min at beta = -75 deg, starting one orbit + 25 min after the orbit noon at t = 0,
    lockstep: the documented case of issue 5 where every OPM optimum fails the SSV rate test
    (Tcopm.EveryOpmOptimumFailsTheRateTestWhereTheTcopmPassesWithEveryWindowMet asserts that on the library).

    Why this geometry: |beta| = 75 deg > beta* = 69.9 deg, so the whole orbit is sunlit and every 20-min window of the
    maneuver is constrained; in an LVLH hold the sun moves in the body at n cos(beta) = 3.87 x 0.259 = 1.0 deg/min,
    below the 1.67 deg/min limit, so only a maneuver that keeps the sun moving can pass. The hold before the start
    raises rate alarms of its own (the monitor attributes them to the hold's context and resets its windows when the
    maneuver starts, docs/design.md §6): only alarms of the maneuver count. Asserted:
    - the TCOPM is planned (PLAN_READY), its plan published before EXECUTING with a predicted rate verdict of pass
      (the planner's closed-loop screening: min sunlit 20-min average >= 1.67 deg/min) and flies to COMPLETED at the
      plan's end;
    - no actual rate alarm of the maneuver is raised between EXECUTING and COMPLETED, and every 20-min window the
      monitor completes inside the maneuver averages >= 1.67 deg/min (the threshold itself: the plan keeps 34.4 deg
      per window, a 1-deg margin over 33.4, for the closed loop's tracking error of <= 0.1-0.2 deg);
    - final attitude within 0.5 deg of -XVV (the screening's closed-loop end limit, the issue 5 re-integration limit);
    - no liveliness lost."""
    o = c.orbit
    w = c.watch()
    c.start_graph(graph=c.graph_with_ephemeris_beta(-75))
    w.wait_sim_time(5.0, 60)
    start_t = round(o.period_s + 25 * 60.0)
    cmd = c.new_id("tcopm")
    args = ["maneuver", "--to", "-XVV", "--algorithm", "tcopm", "--duration-min", "93", "--start", f"t={start_t}"]
    rc, out = c.command(w, args, cmd, timeout_s=60)
    check(rc == 0, f"tcopm maneuver exited {rc}, expected 0 (accepted)")
    planning = w.wait_ack(cmd, "PLANNING", 30)
    ready = w.wait_verdict(cmd, 400)
    check(ready["state"] == "PLAN_READY", f"the TCOPM was rejected: {ready['reason']}")
    log(f"TCOPM: PLANNING t={planning['t_s']} -> PLAN_READY t={ready['t_s']} (start t={start_t}): {ready['reason']}")
    plan = w.wait_plan(cmd, 20)
    check(plan["algorithm"] == "tcopm", f"plan algorithm {plan['algorithm']}")
    check(abs(plan["start_t_s"] - start_t) < 1e-6, f"plan starts at t={plan['start_t_s']}, asked t={start_t}")
    check(abs(plan["duration_s"] - 93 * 60) < 1e-6, f"plan duration {plan['duration_s']} s, expected 5580")
    check(not plan["rate_ssv"] and plan["min_sunlit_avg_rate_deg_per_min"] >= 1.67,
          f"the TCOPM plan's predicted rate verdict is not a pass: {plan['screening']}")
    log(f"plan: predicted (closed loop) {plan['predicted_propellant_kg']:.3f} kg, eigenaxis "
        f"{plan['eigenaxis_propellant_kg']:.3f} kg, predicted min sunlit avg {plan['min_sunlit_avg_rate_deg_per_min']:.3f}"
        f" deg/min; {plan['screening']}")
    done = w.wait_ack(cmd, "COMPLETED", 780)
    ev = w.events()
    i_plan = next(i for i, e in enumerate(ev) if e.get("event") == "plan" and e["plan_id"] == cmd)
    i_exec = ack_index(ev, cmd, "EXECUTING")
    check(i_exec is not None and i_plan < i_exec, "the plan was not published before EXECUTING")
    check_lifecycle(w.acks(cmd), cmd)
    start, end_t = plan["start_t_s"], plan["start_t_s"] + plan["duration_s"]
    check(abs(done["t_s"] - end_t) <= 5, f"COMPLETED at t={done['t_s']} s, the plan ends at {end_t}")
    rate_alarms = [a for a in w.events("alarm") if not a["predicted"] and a["kind"] == "rate"
                   and a["state"] == "RAISED" and a["maneuver_id"] == cmd and a["raised_t_s"] <= done["t_s"]]
    check(not rate_alarms, f"actual rate alarms raised during the TCOPM: {rate_alarms}")
    windows = [s for s in w.events("thermal") if s["maneuver_id"] == cmd and s["window_defined"]
               and s["t_s"] <= done["t_s"]]
    check(windows, "the monitor completed no 20-min window during the TCOPM")
    worst = min(windows, key=lambda s: s["window_avg_rate_deg_per_min"])
    log(f"flown: {len(windows)} completed sunlit windows, worst average {worst['window_avg_rate_deg_per_min']:.3f} "
        f"deg/min (window from t={worst['t_s'] - 1200:.0f} s)")
    check(worst["window_avg_rate_deg_per_min"] >= 1.67,
          f"a flown 20-min window averages {worst['window_avg_rate_deg_per_min']:.3f} deg/min < 1.67")
    flagged = [s for s in w.events("thermal") if s["maneuver_id"] == cmd and s["rate_ssv"] and s["t_s"] <= done["t_s"]]
    check(not flagged, f"thermal status flags a rate SSV during the TCOPM: {flagged[:3]}")
    end = w.wait("attitude after the end", lambda ev: next(
        (e for e in ev if e.get("event") == "attitude" and e["t_s"] >= end_t), None), 30)
    err = angle_deg(quat_from_ypr(end["yaw_deg"], end["pitch_deg"], end["roll_deg"]), quat_from_ypr(180, 0, 0))
    before = attitude_at_or_before(w, start)
    used = end["propellant_kg"] - before["propellant_kg"] if before else float("nan")
    log(f"flown: final attitude {err:.3f} deg from -XVV; propellant {used:.3f} kg (predicted "
        f"{plan['predicted_propellant_kg']:.3f} kg)")
    check(err <= 0.5, f"final attitude {err:.3f} deg from -XVV (limit 0.5)")
    lost = [e for e in w.events("liveliness") if not e["alive"]]
    check(not lost, f"liveliness lost during the TCOPM: {lost}")
    c.stop_graph()


CASES = {"eigenaxis": case_eigenaxis, "frozen_sun_alarm": case_frozen_sun_alarm, "malformed": case_malformed,
         "thermal_restart": case_thermal_restart, "opm": case_opm, "optimal_reject_abort": case_optimal_reject_abort,
         "tcopm": case_tcopm}


def run_case(cases, watchdog_s, doc):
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
    c = Case(args.case, args.bin_dir, args.repo)
    t0 = time.monotonic()
    failed = True
    try:
        cases[args.case](c)
        failed = False
    finally:
        signal.alarm(0)
        c.cleanup(failed)
    log(f"{args.case}: PASSED in {time.monotonic() - t0:.1f} s wall")


def main():
    run_case(CASES, lambda case: WATCHDOG_OVERRIDE_S.get(case, WATCHDOG_S), __doc__)


if __name__ == "__main__":
    main()
