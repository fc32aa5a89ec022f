#!/usr/bin/env python3
"""graph_rate: lockstep rate of the GN&C service graph (issue 3, item 7; target >= 2000 ticks/s).

For each variant it starts the graph with deploy/gnc-launch on a private domain (lockstep, --time-scale 0),
waits until the launcher says the graph is up, commands the eigenaxis +XVV -> -XVV (default 93 min) with
`gnc-ground maneuver ... --wait --json`, time-stamps every ack line as it arrives, then stops the launcher
(SIGTERM; it stops the services and cleans /dev/shm) and checks that no process and no /dev/shm port segment
of the domain is left.

  ticks/s = (t_s(COMPLETED) - t_s(EXECUTING)) * rate_hz / wall(EXECUTING -> COMPLETED)

It also reports the wall time from the ground command's start (planning, screening and EXECUTING included),
each service's CPU time per tick (from /proc, over EXECUTING -> COMPLETED) and context switches per tick.

Variants (--variants): `full` is the graph file as is; `no-thermal` drops the thermal monitor (the clock then
waits for actuator and planner only, so the chain is two hops instead of three); the difference in wall time
per tick is the cost of the thermal hop (one DDS hop + the monitor's work). `no-console` and `no-observers` drop the
operator console, and the console and the flight recorder: what the observers cost the lockstep rate. Standard library only; Linux.
"""
import argparse
import ctypes
import json
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

try:
    LIBC = ctypes.CDLL(None, use_errno=True)
except OSError:
    LIBC = None
PR_SET_PDEATHSIG = 1
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
PROG = "graph_rate"
CLK_TCK = os.sysconf("SC_CLK_TCK")
VARIANTS = {
    # name: (services removed from the graph, ephemeris --wait-for)
    "full": ((), None),
    "no-thermal": (("thermal-monitor",), 2),
    # the observers' cost: the graph without the operator console, and without the console and the recorder
    "no-console": (("console",), None),
    "no-observers": (("console", "recorder"), None),
}


def log(msg, quiet=False):
    if not quiet:
        print(f"[{PROG}] {msg}", file=sys.stderr, flush=True)


def cpu_of(pid):
    """(utime + stime) in seconds of a whole process (all threads), or None."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / CLK_TCK
    except (OSError, IndexError, ValueError):
        return None


def ctxt_of(pid):
    """Voluntary + involuntary context switches summed over the threads of a process, or None."""
    total = 0
    try:
        for tid in os.listdir(f"/proc/{pid}/task"):
            try:
                with open(f"/proc/{pid}/task/{tid}/status") as f:
                    for line in f:
                        if line.startswith(("voluntary_ctxt_switches", "nonvoluntary_ctxt_switches")):
                            total += int(line.split()[1])
            except OSError:
                pass
    except OSError:
        return None
    return total


def read_pids(path):
    pids = {}
    try:
        with open(path) as f:
            for line in f:
                parts = line.split()
                if len(parts) == 2 and parts[1].isdigit():
                    pids[parts[0]] = int(parts[1])
    except OSError:
        pass
    return pids


def snapshot(pids):
    return {name: (cpu_of(pid), ctxt_of(pid)) for name, pid in pids.items()}


def domain_shm_ports(domain):
    """This domain's Fast DDS port segments in /dev/shm (RTPS ports 7400 + 250 * domain ...)."""
    ports = range(7400 + 250 * domain, 7400 + 250 * (domain + 1))
    found = []
    try:
        for name in os.listdir("/dev/shm"):
            m = re.fullmatch(r"(?:sem\.)?fastrtps_port(\d+)(?:_mutex|_el)?", name)
            if m and int(m.group(1)) in ports:
                found.append(name)
    except OSError:
        pass
    return sorted(found)


def pids_alive(pids):
    alive = []
    for name, pid in pids.items():
        try:
            os.kill(pid, 0)
            with open(f"/proc/{pid}/stat") as f:
                if f.read().rsplit(")", 1)[1].split()[0] != "Z":
                    alive.append(f"{name}({pid})")
        except OSError:
            pass
    return alive


class Lines(threading.Thread):
    """Reads a child's stdout line by line, stamping each line with time.monotonic() on arrival."""

    def __init__(self, stream, sink=None):
        super().__init__(daemon=True)
        self.stream, self.sink = stream, sink
        self.lines = []          # (monotonic, text)
        self.cond = threading.Condition()

    def run(self):
        for raw in iter(self.stream.readline, b""):
            t = time.monotonic()
            text = raw.decode(errors="replace").rstrip("\n")
            with self.cond:
                self.lines.append((t, text))
                self.cond.notify_all()
            if self.sink:
                self.sink.write(text + "\n")
                self.sink.flush()
        with self.cond:
            self.cond.notify_all()

    def wait_for(self, pattern, timeout):
        rx = re.compile(pattern)
        return self.wait_until(lambda text: rx.search(text), timeout)

    def wait_ack(self, states, timeout, service=None):
        """The first `gnc-ground --json` ack line in one of `states` (from `service` if given): (t, dict)."""
        def match(text):
            try:
                j = json.loads(text)
            except ValueError:
                return False
            return (isinstance(j, dict) and j.get("event") == "ack" and j.get("state") in states
                    and (service is None or j.get("service") == service))
        hit = self.wait_until(match, timeout)
        return (hit[0], json.loads(hit[1])) if hit else None

    def wait_until(self, match, timeout):
        deadline = time.monotonic() + timeout
        with self.cond:
            while True:
                for t, text in self.lines:
                    if match(text):
                        return t, text
                left = deadline - time.monotonic()
                if left <= 0 or not self.is_alive():
                    return None
                self.cond.wait(min(left, 0.2))


def make_graph(src, remove, workdir):
    with open(src) as f:
        graph = json.load(f)
    if not remove:
        return src, [(s["name"], s["executable"]) for s in graph["services"]]
    kept = [s for s in graph["services"] if s["name"] not in remove]
    for s in kept:
        if "depends_on" in s:
            s["depends_on"] = [d for d in s["depends_on"] if d not in remove]
    graph["services"] = kept
    graph["description"] = f"{graph.get('description', '')} [graph_rate: without {', '.join(remove)}]"
    path = os.path.join(workdir, "graph.json")
    with open(path, "w") as f:
        json.dump(graph, f, indent=1)
    return path, [(s["name"], s["executable"]) for s in kept]


def terminate(proc, timeout=10):
    """SIGTERM a child (gnc-ground, the watch), SIGKILL if it has not exited within timeout s; reaped either way."""
    proc.terminate()
    try:
        proc.wait(timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def stop_launcher(proc, timeout):
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    try:
        return proc.wait(timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        return proc.wait()


def run_once(opts, variant, domain):
    remove, wait_for = VARIANTS[variant]
    workdir = tempfile.mkdtemp(prefix=f"graph-rate-{variant}-")
    graph, names = make_graph(opts.graph, remove, workdir)
    pid_file = os.path.join(workdir, "pids")
    log_dir = os.path.join(workdir, "logs")
    cmd = [sys.executable, opts.launcher, "--graph", graph, "--domain", str(domain), "--bin-dir", opts.bin_dir,
           "--log-dir", log_dir, "--pid-file", pid_file, "--quiet", "--no-restart",
           "--set", f"ephemeris.rate-hz={opts.rate_hz:g}"]
    if wait_for is not None:
        cmd += ["--set", f"ephemeris.wait-for={wait_for}"]
    if opts.insecure:
        cmd.append("--insecure")
    ground_security = ["--insecure"] if opts.insecure else []
    for s in opts.set:
        cmd += ["--set", s]
    env = dict(os.environ)
    if opts.dds_profiles:
        env["GNC_DDS_PROFILES"] = os.path.abspath(opts.dds_profiles)
    result = {"variant": variant, "domain": domain, "services": [n for n, exe in names if os.path.exists(os.path.join(opts.bin_dir, exe))],
              "workdir": workdir, "loadavg_before": round(os.getloadavg()[0], 2), "ok": False}
    t_launch = time.monotonic()
    def nice():   # inherited by the launcher's services and the ground
        if opts.nice:
            os.nice(opts.nice)
        if opts.rt_priority:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(opts.rt_priority))

    def launcher_setup():
        if LIBC is not None:
            LIBC.prctl(PR_SET_PDEATHSIG, signal.SIGTERM)   # the launcher (and so the graph) stops if we die
        nice()
    launcher = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                env=env, start_new_session=True, preexec_fn=launcher_setup)
    llog = open(os.path.join(workdir, "launcher.out"), "w")
    lines = Lines(launcher.stdout, llog)
    lines.start()
    ground = watcher = None
    try:
        up = lines.wait_for(r"graph up:", opts.up_timeout_s)
        if not up:
            result["error"] = "graph did not come up (see " + os.path.join(workdir, "launcher.out") + ")"
            return result
        result["graph_up_s"] = round(up[0] - t_launch, 3)
        if "failed" in up[1]:
            result["error"] = up[1]
            return result
        pids = read_pids(pid_file)
        if opts.watch:
            # Liveliness watcher: under heavy CPU load a service can miss its 1-s liveliness lease; the clock then
            # stops waiting for it (and lockstep is no longer complete), so such a run is flagged.
            wcmd = [os.path.join(opts.bin_dir, "gnc-ground"), "--domain", str(domain), *ground_security, "--json",
                    "watch", "--alarms"]
            watcher = subprocess.Popen(wcmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                       env=env, start_new_session=True, preexec_fn=nice)
            wlines = Lines(watcher.stdout, open(os.path.join(workdir, "watch.out"), "w"))
            wlines.start()
        gcmd = [os.path.join(opts.bin_dir, "gnc-ground"), "--domain", str(domain), *ground_security, "--json", "--timeout-s",
                f"{opts.timeout_s:g}", "maneuver", "--to", opts.to, "--algorithm", "eigenaxis", "--duration-min",
                f"{opts.duration_min:g}", "--start", "now", "--wait"]
        # gnc-ground sends once, when every service reading ground/command has matched (at most 8 s); the topic is
        # volatile, so a planner that matches later still never sees it. Resend (new command id) when it does not ack.
        terminal = ("REJECTED", "FAILED", "ABORTED")
        for attempt in range(1, opts.send_attempts + 1):
            tag = "" if attempt == 1 else f".{attempt}"
            gerr = open(os.path.join(workdir, f"ground{tag}.err"), "w")
            t_start = time.monotonic()
            ground = subprocess.Popen(gcmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=gerr,
                                      env=env, start_new_session=True, preexec_fn=nice)
            glog = open(os.path.join(workdir, f"ground{tag}.out"), "w")
            glines = Lines(ground.stdout, glog)
            glines.start()
            if glines.wait_ack(("RECEIVED",) + terminal, opts.ack_timeout_s, "gnc-attitude-planner"):
                break
            log(f"attempt {attempt}: no ack from the planner within {opts.ack_timeout_s:g} s; resending", opts.quiet)
            terminate(ground)
            glines.join(5)
        result["ground_cmd"] = " ".join(gcmd)
        result["send_attempts"] = attempt
        executing = glines.wait_ack(("EXECUTING",) + terminal, opts.timeout_s)
        snap0 = snapshot(pids)
        if not executing or executing[1]["state"] != "EXECUTING":
            result["error"] = "no EXECUTING ack: " + (json.dumps(executing[1]) if executing else "ground gave up (see ground.err)")
            return result
        done = glines.wait_ack(("COMPLETED",) + terminal, opts.timeout_s)
        snap1 = snapshot(pids)
        rc = ground.wait(30)
        glines.join(5)
        result["ground_exit"] = rc
        if not done or done[1]["state"] != "COMPLETED":
            result["error"] = "maneuver did not complete: " + (json.dumps(done[1]) if done else "timeout")
            return result
        e, c = executing[1], done[1]
        sim_s = c["t_s"] - e["t_s"]
        wall = done[0] - executing[0]
        ticks = sim_s * opts.rate_hz
        result.update({
            "sim_s": round(sim_s, 3), "ticks": round(ticks), "wall_exec_s": round(wall, 3),
            "wall_from_start_s": round(done[0] - t_start, 3), "ticks_per_s": round(ticks / wall, 1),
            "us_per_tick": round(wall / ticks * 1e6, 1), "t_executing_s": e["t_s"], "t_completed_s": c["t_s"],
            "loadavg_after": round(os.getloadavg()[0], 2),
        })
        cpu = {}
        for name in pids:
            (c0, x0), (c1, x1) = snap0.get(name, (None, None)), snap1.get(name, (None, None))
            if None not in (c0, c1, x0, x1):
                cpu[name] = {"cpu_s": round(c1 - c0, 2), "cpu_us_per_tick": round((c1 - c0) / ticks * 1e6, 1),
                             "ctxt_per_tick": round((x1 - x0) / ticks, 2)}
        result["cpu"] = cpu
        total = sum(v["cpu_s"] for v in cpu.values())
        result["graph_cpu_util"] = round(total / wall / (os.cpu_count() or 1), 3)   # share of all cores
        result["cpu_us_per_tick"] = round(total / ticks * 1e6, 1)
        result["ctxt_per_tick"] = round(sum(v["ctxt_per_tick"] for v in cpu.values()), 2)
        if watcher:
            lost = []
            for t, text in list(wlines.lines):
                try:
                    j = json.loads(text)
                except ValueError:
                    continue
                if j.get("event") == "liveliness" and not j.get("alive") and executing[0] <= t <= done[0]:
                    lost.append(j.get("service"))
            result["liveliness_lost"] = lost
        result["ok"] = True
        return result
    finally:
        for proc in (watcher, ground):
            if proc and proc.poll() is None:
                terminate(proc)
        pids = read_pids(pid_file) if os.path.exists(pid_file) else {}
        result["launcher_exit"] = stop_launcher(launcher, opts.stop_timeout_s)
        lines.join(5)
        llog.close()
        left = pids_alive(pids)
        shm = domain_shm_ports(domain)
        result["leftover_processes"] = left
        result["leftover_shm"] = shm
        if left or shm:
            result["ok"] = False
            result.setdefault("error", f"left behind: processes {left}, /dev/shm {shm}")


def fmt_table(opts, runs, summary):
    out = [f"graph rate: eigenaxis +XVV -> {opts.to}, {opts.duration_min:g} min at {opts.rate_hz:g} Hz, lockstep; "
           f"{os.cpu_count()} CPUs; profiles {opts.dds_profiles or 'default'}"
           + (f"; nice {opts.nice:+d}" if opts.nice else "") + (f"; SCHED_FIFO {opts.rt_priority}" if opts.rt_priority else ""),
           f"{'variant':<11} {'run':>3} {'hops':>4} {'wall_exec_s':>11} {'from_start_s':>12} {'sim_s':>7} {'ticks':>6} "
           f"{'ticks/s':>8} {'us/tick':>8} {'cpu%':>5} {'load':>5}  cpu us/tick per service"]
    for r in runs:
        if not r["ok"]:
            out.append(f"{r['variant']:<11} {r['run']:>3}  FAILED: {r.get('error', '?')}")
            continue
        per = ", ".join(f"{k} {v['cpu_us_per_tick']:.0f}" for k, v in r["cpu"].items())
        if r.get("liveliness_lost"):
            per += f"  [SUSPECT: liveliness lost by {', '.join(r['liveliness_lost'])}; not in the median]"
        out.append(f"{r['variant']:<11} {r['run']:>3} {r['hops']:>4} {r['wall_exec_s']:>11.2f} {r['wall_from_start_s']:>12.2f} "
                   f"{r['sim_s']:>7.0f} {r['ticks']:>6} {r['ticks_per_s']:>8.0f} {r['us_per_tick']:>8.0f} "
                   f"{100 * r['graph_cpu_util']:>5.0f} {r['loadavg_before']:>5.1f}  {per}")
    for v, s in summary.items():
        if v == "per_hop":
            continue
        out.append(f"{v:<11} median of {s['runs']}: {s['ticks_per_s']:.0f} ticks/s, {s['wall_exec_s']:.2f} s wall "
                   f"({s['wall_from_start_s']:.2f} s from the command), {s['us_per_tick']:.0f} us/tick; "
                   f"target 2000 ticks/s: {'PASS' if s['ticks_per_s'] >= 2000 else 'FAIL'}")
    if "per_hop" in summary:
        h = summary["per_hop"]
        out.append(f"thermal hop (full - no-thermal): {h['thermal_hop_us']:.0f} us/tick; "
                   f"two-hop chain (no-thermal): {h['two_hop_us_per_tick']:.0f} us/tick = ~{h['two_hop_us_per_tick'] / 2:.0f} us/hop")
    return "\n".join(out)


def main(argv=None):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0])
    p.add_argument("--domain", type=int, default=71, help="first DDS domain id; each run uses the next one (default 71)")
    p.add_argument("--domains", type=int, default=1, help="how many domain ids to cycle through (default 1)")
    p.add_argument("--bin-dir", default=os.path.join(REPO, "build/bin"))
    p.add_argument("--launcher", default=os.path.join(REPO, "deploy/gnc-launch"))
    p.add_argument("--graph", default=os.path.join(REPO, "deploy/graph/default.json"))
    p.add_argument("--variants", default="full,no-thermal", help=f"comma-separated: {', '.join(VARIANTS)}")
    p.add_argument("--repeat", type=int, default=1, help="runs per variant (default 1)")
    p.add_argument("--rate-hz", type=float, default=10.0)
    p.add_argument("--duration-min", type=float, default=93.0)
    p.add_argument("--to", default="-XVV")
    p.add_argument("--dds-profiles", help="Fast DDS XML profiles for every service and the ground (GNC_DDS_PROFILES)")
    p.add_argument("--insecure", action="store_true", help="run the graph and the ground without DDS-Security "
                   "(gnc-launch --insecure; for the secured vs insecure comparison, and for builds older than it)")
    p.add_argument("--set", action="append", default=[], metavar="SERVICE.ARG=VALUE", help="passed to gnc-launch")
    p.add_argument("--up-timeout-s", type=float, default=60.0)
    p.add_argument("--ack-timeout-s", type=float, default=15.0, help="resend the maneuver when the planner has not "
                   "acked it within this (wall) time (default 15)")
    p.add_argument("--send-attempts", type=int, default=3)
    p.add_argument("--timeout-s", type=float, default=900.0, help="ground wait limit per maneuver (wall)")
    p.add_argument("--stop-timeout-s", type=float, default=30.0)
    p.add_argument("--nice", type=int, default=0, help="run the graph and the ground at this nice increment "
                   "(negative needs root; for measuring on a shared machine)")
    p.add_argument("--rt-priority", type=int, default=0, metavar="P",
                   help="run the graph and the ground SCHED_FIFO at priority P (root; isolates the measurement from "
                        "other load on a shared machine: use for short runs only)")
    p.add_argument("--no-watch", dest="watch", action="store_false",
                   help="do not run the liveliness watcher (gnc-ground watch --alarms) during the maneuver")
    p.add_argument("--json", action="store_true", help="one JSON object on stdout")
    p.add_argument("--quiet", action="store_true")
    opts = p.parse_args(argv)
    variants = [v for v in opts.variants.split(",") if v]
    for v in variants:
        if v not in VARIANTS:
            p.error(f"unknown variant {v!r}")
    for exe in ("gnc-ground", "gnc-ephemeris"):
        if not os.access(os.path.join(opts.bin_dir, exe), os.X_OK):
            p.error(f"{exe} not found in {opts.bin_dir} (build the services first)")
    def interrupted(signum, _frame):
        signal.signal(signal.SIGINT, signal.SIG_IGN)    # a second signal must not cut the cleanup short
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise KeyboardInterrupt(signal.Signals(signum).name)
    signal.signal(signal.SIGINT, interrupted)    # unwinds through run_once's cleanup (graph stopped, checked)
    signal.signal(signal.SIGTERM, interrupted)
    runs, n, interrupted_by = [], 0, None
    try:
        for rep in range(opts.repeat):
            for v in variants:
                domain = opts.domain + n % max(1, opts.domains)
                n += 1
                log(f"{v} run {rep + 1}/{opts.repeat} on domain {domain} ...", opts.quiet)
                r = run_once(opts, v, domain)
                r["run"] = rep + 1
                r["hops"] = 3 if "thermal-monitor" in r["services"] else 2
                runs.append(r)
                log(f"{v}: " + (f"{r['ticks_per_s']:.0f} ticks/s, {r['wall_exec_s']:.2f} s, load {r['loadavg_before']}"
                                if r["ok"] else "FAILED: " + r.get("error", "?")), opts.quiet)
    except KeyboardInterrupt as e:
        interrupted_by = str(e) or "SIGINT"
        log(f"interrupted ({interrupted_by}); the graph of the current run was stopped", opts.quiet)
    summary = {}
    for v in variants:
        ok = [r for r in runs if r["variant"] == v and r["ok"] and not r.get("liveliness_lost")]
        if ok:
            summary[v] = {k: statistics.median(r[k] for r in ok) for k in ("ticks_per_s", "wall_exec_s", "wall_from_start_s", "us_per_tick")}
            summary[v]["runs"] = len(ok)
    if "full" in summary and "no-thermal" in summary:
        summary["per_hop"] = {"thermal_hop_us": summary["full"]["us_per_tick"] - summary["no-thermal"]["us_per_tick"],
                              "two_hop_us_per_tick": summary["no-thermal"]["us_per_tick"]}
    all_ok = bool(runs) and all(r["ok"] for r in runs) and interrupted_by is None
    if opts.json:
        print(json.dumps({"bench": "graph_rate", "rate_hz": opts.rate_hz, "nice": opts.nice, "rt_priority": opts.rt_priority, "duration_min": opts.duration_min, "to": opts.to,
                          "cpus": os.cpu_count(), "dds_profiles": opts.dds_profiles, "target_ticks_per_s": 2000,
                          "runs": runs, "summary": summary, "ok": all_ok}))
    else:
        print(fmt_table(opts, runs, summary))
    return 0 if all_ok else 1


if __name__ == "__main__":
    sys.exit(main())
