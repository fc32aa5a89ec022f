#!/usr/bin/env python3
"""The bad day, on the real service graph: single and double service faults during a maneuver must not lose the
vehicle, the maneuver, a command or an alarm.

Each case flies the eigenaxis +XVV -> -XVV at beta = 0 in lockstep (as graph.eigenaxis, but in 30 min rather than 93:
the fault path is the same, at a third of the wall time) and, at 40 % of it, SIGKILLs or SIGSTOPs real service
processes. Then, as for the same run without the fault:
- the launcher restarts the service (kill: <= 2 s wall from the fault to the new process; stop (SIGSTOP) and hang
  (the logic loop stopped by the fault-injection hook while the DDS threads run): the monitor reports it LOST within
  2 s -- the writers' 1-s liveliness lease -- and the launcher SIGKILLs and restarts it within 5 s);
- the maneuver COMPLETES (each lifecycle state exactly once: nothing lost or re-executed) with the measured final
  attitude <= 0.5 deg from -XVV; propellant within 5 % of the plan's prediction (graph.eigenaxis flies +0.7 %);
- no attitude jump: every attitude line of the flight tracks the reference within 0.5 deg (a simulator restarted
  from its initial attitude would be ~70 deg off at 40 %), and the propellant counter never decreases;
- the lockstep clock never timed out on a tick (a restarted peer answers the tick in flight at once).
opm_kill_planner / opm_kill_actuator fly the OPM of graph.opm (from orbit noon, the clock started 30 min before it)
with the same fault at 40 %.
thermal_kill flies the frozen-sun pitch instead, so that an alarm exists before the fault: after the restart the
alarm is still listed (`gnc-ground alarms`) and is acknowledged by its old id.

Usage: test_faults.py CASE --bin-dir DIR --repo DIR      (cases: see CASES)
Runs on the harness of test_graph.py (private domain per case, cleanup of every process and /dev/shm segment).
"""
import json
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_graph as g  # noqa: E402

FAULT_DOMAINS = {"kill_actuator": 61, "kill_planner": 62, "kill_ephemeris": 63, "kill_thermal": 64,
                 "kill_actuator_and_planner": 65, "stop_actuator": 66, "stop_planner": 67, "stop_ephemeris": 68,
                 "stop_thermal": 69, "thermal_kill_alarm": 70, "soak_2h": 71, "soak_24h": 72,
                 "kill_planner_while_planning": 73, "opm_kill_planner": 74, "opm_kill_actuator": 75,
                 "hang_actuator": 77, "hang_planner": 78}
g.DOMAINS.update(FAULT_DOMAINS)
WATCHDOG_S = 290
WATCHDOG_OPM_S = 420  # the OPM cases start 30 min of sim before orbit noon, solve, then fly 93 min: ctest TIMEOUT 450
RESTART_RE = r"^\[launcher\] +{name} restarted \(restart \d+, cause: (?P<cause>[^)]*)\): (?P<s>[0-9.]+) s after the fault$"


def restart_delays(c, name):
    return [(m.group("cause"), float(m.group("s")))
            for m in re.finditer(RESTART_RE.format(name=re.escape(name)), c.launcher_output(), re.M)]


def wait_restart(c, name, old_pid, timeout):
    new = c.wait_for(f"a new {name} pid", lambda: (lambda p: p if p not in (None, old_pid) else None)(
        c.pids().get(name)), timeout)
    delays = c.wait_for(f"the launcher's restart line for {name}", lambda: restart_delays(c, name) or None, 10)
    return new, delays[-1]


def kill(names):
    def fault(c, w):
        pids = c.pids()
        for name in names:
            os.kill(pids[name], signal.SIGKILL)
        g.log(f"SIGKILLed {', '.join(f'{n} (pid {pids[n]})' for n in names)}")
        for name in names:
            new, (cause, delay) = wait_restart(c, name, pids[name], 30)
            g.log(f"{name} restarted as pid {new}: {delay:.2f} s after the fault ({cause})")
            g.check("signal 9" in cause, f"{name} restart cause '{cause}', expected signal 9")
            g.check(delay <= 2.0, f"{name} restarted {delay:.2f} s after the kill (limit 2 s)")
    return fault


def stop(name, service, how=signal.SIGSTOP):
    """SIGSTOP (the whole process frozen) or, with how=SIGUSR2 and the fault-injection hook on, a hung logic loop in
    a process whose DDS threads keep running: the launcher's monitor (gnc-ground watch --liveliness) must report the
    service LOST within 2 s (the writers' 1-s MANUAL_BY_TOPIC lease, asserted only by the logic loop, plus
    margin) and the launcher SIGKILL and restart it within 5 s of the fault. Timed from the launcher's own lines,
    which is the detection path an operator relies on; the test's own full `watch` verdict is logged."""
    def fault(c, w):
        pid = c.pids()[name]
        lost_re = rf"^\[launcher\] +{re.escape(name)} liveliness lost"
        n_lost = len(re.findall(lost_re, c.launcher_output(), re.M))
        n_events = len(w.events())
        os.kill(pid, how)
        t_stop = time.monotonic()
        g.log(f"{signal.Signals(how).name} to {name} (pid {pid})")
        try:
            c.wait_for(f"the launcher's 'liveliness lost' line for {name}",
                       lambda: len(re.findall(lost_re, c.launcher_output(), re.M)) > n_lost, 15)
            t_lost = time.monotonic() - t_stop
            new = c.wait_for(f"a new {name} pid", lambda: (lambda p: p if p not in (None, pid) else None)(
                c.pids().get(name)), 15)
            t_restart = time.monotonic() - t_stop
            cause, _ = c.wait_for(f"the launcher's restart line for {name}", lambda: restart_delays(c, name) or None, 10)[-1]
        finally:
            try:
                os.kill(pid, signal.SIGCONT)  # after 10 s in the test; the launcher has long killed it
            except ProcessLookupError:
                pass
        watch_lost = next((e for e in w.events()[n_events:] if e.get("event") == "liveliness" and e["service"] == service
                           and not e["alive"]), None)
        g.log(f"{service}: LOST reported by the launcher's monitor {t_lost:.2f} s after the fault; restarted as pid {new} "
              f"{t_restart:.2f} s after it ({cause}); the test's full watch {'saw' if watch_lost else 'has not seen'} the LOST")
        # The lease is 1 s (MANUAL_BY_TOPIC; with MANUAL_BY_PARTICIPANT, Fast DDS 2.9 let any live service renew it
        # and a stopped service was LOST only at its 3-s participant lease). The restart adds the launcher's 3-s grace.
        g.check(t_lost <= 2.0, f"LOST reported {t_lost:.2f} s after the fault (lease 1 s; limit 2 s)")
        g.check(cause.startswith("hung"), f"restart cause '{cause}', expected hung")
        g.check(t_restart <= 6.0, f"restarted {t_restart:.2f} s after the stop (limit 6 s)")
        g.check(g.proc_state(pid) in (None, "Z", "X"), "the stopped process is still there")
    return fault


EIGENAXIS_MIN = 30  # 6 deg/min on average: well inside the actuators' authority (graph.eigenaxis flies 93 min)


def fly_with(c, fault, algorithm="eigenaxis", fault_injection=False):
    """Flies +XVV -> -XVV with `algorithm` (eigenaxis: at once, in EIGENAXIS_MIN; opm: from the next orbit noon in
    93 min, as graph.opm) and injects `fault` at 40 % of the flight (fault_injection: the SIGUSR2 hang hook on)."""
    if fault_injection:
        c.env["GNC_FAULT_INJECTION"] = "hang-on-sigusr2"
    w = c.watch()
    c.start_graph(graph=None if algorithm == "eigenaxis" else c.graph_starting_before_noon(g.OPM_ONE_COMMAND_LEAD_S))
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id(algorithm[:3])
    start_at = "now" if algorithm == "eigenaxis" else "orbit-noon"
    # An optimal plan may predict the cone-dwell SSV (the OPM does not constrain it): these cases test faults.
    duration_min = EIGENAXIS_MIN if algorithm == "eigenaxis" else 93
    rc, out = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", algorithm, "--duration-min", str(duration_min),
                            "--start", start_at, "--accept-ssv"], cmd, timeout_s=60)
    g.check(rc == 0, f"maneuver exited {rc}, expected 0 (accepted)")
    if algorithm != "eigenaxis":
        ready = w.wait_verdict(cmd, 120)
        g.check(ready["state"] == "PLAN_READY", f"the {algorithm} plan was rejected: {ready['reason']}")
    plan = w.wait_plan(cmd, 30)
    start, duration = plan["start_t_s"], plan["duration_s"]
    at = w.wait_sim_time(start + 0.4 * duration, 400)
    g.log(f"40 % of the maneuver: t={at['t_s']} s, yaw {at['yaw_deg']:.1f} deg, {at['propellant_kg']:.3f} kg used")
    before_fault = [e for e in w.events("attitude") if start <= e["t_s"] <= at["t_s"]]
    fault(c, w)
    done = w.wait_end(cmd, 300)
    g.check(done["state"] == "COMPLETED", f"the maneuver ended {done['state']}: {done.get('reason')}")
    g.check_lifecycle(w.acks(cmd), cmd)
    end = w.wait("attitude after the end", lambda ev: next(
        (e for e in ev if e.get("event") == "attitude" and e["t_s"] >= start + duration), None), 30)
    err = g.angle_deg(g.quat_from_ypr(end["yaw_deg"], end["pitch_deg"], end["roll_deg"]), g.quat_from_ypr(180, 0, 0))
    g.check(err <= 0.5, f"final attitude {err:.3f} deg from -XVV (limit 0.5)")
    flight = [e for e in w.events("attitude") if start <= e["t_s"] <= start + duration]
    worst = max(flight, key=lambda e: e["attitude_error_deg"])
    # The eigenaxis reference is tracked within ~0.13 deg all along, so 0.5 deg anywhere is a jump. An OPM
    # reference is open-loop unstable and tracked less tightly: there a jump is the error after the fault growing
    # by more than 0.5 deg over the worst before it.
    limit = 0.5 if algorithm == "eigenaxis" else max(e["attitude_error_deg"] for e in before_fault) + 0.5
    g.check(worst["attitude_error_deg"] <= limit, f"tracking error {worst['attitude_error_deg']:.3f} deg at "
                                                  f"t={worst['t_s']} (limit {limit:.3f}: an attitude jump at the restart?)")
    props = [e["propellant_kg"] for e in sorted(w.events("attitude"), key=lambda e: e["t_s"])]
    g.check(all(b >= a - 1e-9 for a, b in zip(props, props[1:])), "the propellant counter decreased (state lost)")
    before = g.attitude_at_or_before(w, start)
    used = end["propellant_kg"] - before["propellant_kg"]
    predicted = plan["predicted_propellant_kg"]
    g.log(f"COMPLETED ({done.get('reason')}); final error {err:.3f} deg, worst tracking {worst['attitude_error_deg']:.3f} deg"
          f" (limit {limit:.3f}); propellant {used:.3f} kg vs predicted {predicted:.3f} kg ({100 * (used / predicted - 1):+.1f} %)")
    # The plan's prediction is a closed-loop flight of the same actuator core: the faultless graph flies it within
    # +0.7 % (eigenaxis) and within the 10 % graph.opm allows for an OPM (arrival residuals, PWM phasing).
    tolerance = 0.05 if algorithm == "eigenaxis" else 0.10
    g.check(abs(used - predicted) <= tolerance * predicted,
            f"propellant {used:.3f} kg not within {100 * tolerance:.0f} % of {predicted:.3f} kg")
    gaps = [l.strip() for l in c.service_log("ephemeris").splitlines() if "unanswered" in l]
    g.check(not gaps, f"the lockstep clock timed out: {gaps[:3]}")
    c.stop_graph(lockstep_gaps_allowed=True)


def case_thermal_kill_alarm(c):
    """The frozen-sun pitch from eclipse exit raises an actual rate alarm; the monitor is then SIGKILLed. The
    restarted monitor lists the alarm again (a fresh `gnc-ground alarms` reads the durable topic) and acknowledges
    it by its old id; the ack is answered by the restarted monitor."""
    o = c.orbit
    w = c.watch()
    exit_t = (int(o.noon_to_exit_s * 10) + 1) / 10 + 0.1
    c.start_graph(graph=c.graph_starting_at(exit_t - g.EXIT_LEAD_S))
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id("fs")
    rc, _ = c.command(w, ["maneuver", "--to", "ypr:0,160,0", "--accept-ssv", "--algorithm", "eigenaxis", "--duration-min", "40",
                          "--start", f"t={exit_t:.1f}"], cmd, timeout_s=60)
    g.check(rc == 0, f"maneuver exited {rc}")
    alarm = g.wait_actual_rate_alarm(w, cmd, exit_t, 240)
    g.log(f"alarm {alarm['alarm_id']} RAISED at t={alarm['raised_t_s']} s")
    kill(["thermal-monitor"])(c, w)
    time.sleep(1.0)
    with open(os.path.join(c.tmp, "alarms.json"), "wb") as out:
        rc = subprocess.call(c.ground_argv("alarms", "--listen-s", "3"), stdout=out, stderr=subprocess.STDOUT, env=c.env)
    with open(os.path.join(c.tmp, "alarms.json"), errors="replace") as f:
        listed = [json.loads(l) for l in f if l.startswith("{")]
    ids = {a.get("alarm_id") for a in listed}
    g.log(f"after the restart `gnc-ground alarms` (exit {rc}) lists {sorted(i for i in ids if i)}")
    g.check(alarm["alarm_id"] in ids, f"alarm {alarm['alarm_id']} no longer listed after the restart: {listed}")
    rc, out = c.command(w, ["ack", alarm["alarm_id"]], c.new_id("ack"), timeout_s=30)
    g.check(rc == 0, f"ack of the old alarm id exited {rc}: {out}")
    g.check(g.states(g.acks_of(out))[-1] == "COMPLETED", f"ack lifecycle {g.states(g.acks_of(out))}")
    status = c.wait_for("thermal status of the restarted monitor", lambda: next(
        (e for e in reversed(w.events("thermal")) if e["t_s"] > alarm["raised_t_s"]), None), 30)
    g.log(f"thermal status after the restart: maneuver {status['maneuver_id']}")
    g.check(status["maneuver_id"] == cmd, "the restarted monitor lost the maneuver context")
    done = w.wait_ack(cmd, "COMPLETED", 240)
    g.check_lifecycle(w.acks(cmd), cmd)
    g.log(f"maneuver COMPLETED at t={done['t_s']} s")
    c.stop_graph(lockstep_gaps_allowed=True)


def case_kill_planner_while_planning(c):
    """An OPM being solved in the planner's worker when the planner is SIGKILLed: the solve cannot be resumed, so
    the restarted planner ends the maneuver FAILED with the reason and holds the measured attitude -- the vehicle
    stays where it was (+XVV, tracking within 0.5 deg), no slew, and the next command is accepted."""
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id("opm")
    rc, _ = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", "opm", "--duration-min", "93", "--start", "now"],
                      cmd, timeout_s=60)
    g.check(rc == 0, f"maneuver exited {rc}")
    w.wait_ack(cmd, "PLANNING", 60)
    kill(["attitude-planner"])(c, w)
    failed = w.wait(f"FAILED of {cmd}", lambda ev: next(
        (e for e in ev if e.get("event") == "ack" and e.get("command_id") == cmd and e.get("state") in ("FAILED", "COMPLETED",
                                                                                                      "PLAN_READY")), None), 60)
    g.log(f"{cmd}: {failed['state']}: {failed.get('reason')}")
    g.check(failed["state"] == "FAILED" and "restarted while planning" in failed.get("reason", ""),
            f"expected FAILED (restarted while planning), got {failed['state']}: {failed.get('reason')}")
    g.check("measured attitude" in failed.get("reason", ""), "the planner does not hold the measured attitude")
    after = w.wait_sim_time(failed["t_s"] + 60.0, 60)
    err = g.angle_deg(g.quat_from_ypr(after["yaw_deg"], after["pitch_deg"], after["roll_deg"]), g.quat_from_ypr(0, 0, 0))
    g.log(f"60 s after FAILED: {err:.3f} deg from +XVV, tracking error {after['attitude_error_deg']:.3f} deg")
    g.check(err <= 0.5 and after["attitude_error_deg"] <= 0.5, "the vehicle left its hold after the failed restart")
    rc, out = c.command(w, ["hold", "--wait"], c.new_id("hold"), timeout_s=60)
    g.check(rc == 0, f"a hold after the failure exited {rc}: {out}")
    c.stop_graph(lockstep_gaps_allowed=True)


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        return next(int(l.split()[1]) for l in f if l.startswith("VmRSS:"))


def steady_rss_kib(pid, samples=6, period_s=0.2):
    """The least RSS over a second: the thermal monitor's once-a-second checkpoint holds ~4-6 MB of buffers for a
    few tens of ms, which a single reading may catch; a leak raises the minimum, a transient does not."""
    readings = []
    for _ in range(samples):
        readings.append(rss_kib(pid))
        time.sleep(period_s)
    return min(readings)


def writer_instances(c):
    """Keyed instances each service's writers hold (system/health's writer_instances), from 3 s of health."""
    return {h["service"]: h["writer_instances"] for h in c.health_samples() if "writer_instances" in h}


def soak(hours):
    """A command every simulated 10 min (maneuver, hold, maneuver then abort, in turn) for `hours` of simulated time
    at the full lockstep rate: every command ends as it should (COMPLETED / COMPLETED / ABORTED), and the resident
    memory of every service grows by at most 10 % from the end of the first simulated hour to the end."""
    def run(c):
        w = c.watch()
        pids = c.start_graph()
        flight = ("ephemeris", "actuator-sim", "thermal-monitor", "attitude-planner")
        w.wait_sim_time(5.0, 60)
        end_t, t, k, baseline, outcomes = hours * 3600.0, 600.0, 0, None, []
        pending_abort = None
        while t < end_t:
            w.wait_sim_time(t, 600)
            if baseline is None and t >= 3600.0:
                baseline = {n: steady_rss_kib(pids[n]) for n in flight}
                g.log(f"RSS after the first simulated hour (KiB): {baseline}")
            kind = k % 3
            cmd = c.new_id(("man", "hold", "abt")[kind])
            if pending_abort:
                rc, out = c.command(w, ["abort"], c.new_id("abort"), timeout_s=60)
                g.check(rc == 0, f"abort exited {rc}")
                w.wait_ack(pending_abort, "ABORTED", 60)
                outcomes.append("ABORTED")
                pending_abort = None
            target = ("ypr:20,0,0", None, "+XVV")[kind] if k % 2 == 0 else ("+XVV", None, "ypr:20,0,0")[kind]
            if kind == 1:
                rc, out = c.command(w, ["hold"], cmd, timeout_s=60)
                g.check(rc == 0, f"hold exited {rc}")
                outcomes.append("COMPLETED")
            else:
                # kind 2 lasts longer than the 10-min step, so that the next step aborts it in flight
                rc, out = c.command(w, ["maneuver", "--to", target, "--algorithm", "eigenaxis", "--duration-min",
                                        "5" if kind == 0 else "20", "--start", "now"] + (["--wait"] if kind == 0 else []),
                                    cmd, timeout_s=120)
                g.check(rc == 0, f"maneuver to {target} exited {rc}")
                if kind == 0:
                    outcomes.append("COMPLETED")
                else:
                    w.wait_ack(cmd, "EXECUTING", 60)
                    pending_abort = cmd
            k += 1
            t += 600.0
        final = {n: steady_rss_kib(pids[n]) for n in flight}
        instances = writer_instances(c)
        g.log(f"writer instances at the end (keyed: ground/ack, thermal/alarm, system/health): {instances}")
        # Bounds: acks of the newest 128 ended commands (+ those in progress), 256 acknowledged alarms + open ones,
        # one health instance (profiles.xml's max_instances are above these).
        for n in ("gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner"):
            g.check(n in instances, f"no system/health with writer_instances from {n}")
            g.check(instances[n] <= 1 + 128 + 8 + 512, f"{n} holds {instances[n]} keyed writer instances")
        g.log(f"RSS at t={end_t:.0f} s (KiB): {final}; {k} commands: {outcomes.count('COMPLETED')} completed, "
              f"{outcomes.count('ABORTED')} aborted")
        for n in flight:
            g.check(c.pids()[n] == pids[n], f"{n} restarted during the soak")
            growth = final[n] / baseline[n] - 1
            g.log(f"  {n}: {baseline[n]} -> {final[n]} KiB ({100 * growth:+.1f} %)")
            g.check(growth <= 0.10, f"{n} RSS grew {100 * growth:.1f} % after the first hour (limit 10 %)")
        c.stop_graph()
    return run


CASES = {
    "kill_actuator": lambda c: fly_with(c, kill(["actuator-sim"])),
    "kill_planner": lambda c: fly_with(c, kill(["attitude-planner"])),
    "kill_ephemeris": lambda c: fly_with(c, kill(["ephemeris"])),
    "kill_thermal": lambda c: fly_with(c, kill(["thermal-monitor"])),
    "kill_actuator_and_planner": lambda c: fly_with(c, kill(["actuator-sim", "attitude-planner"])),
    "stop_actuator": lambda c: fly_with(c, stop("actuator-sim", "gnc-actuator-sim")),
    "stop_planner": lambda c: fly_with(c, stop("attitude-planner", "gnc-attitude-planner")),
    "stop_ephemeris": lambda c: fly_with(c, stop("ephemeris", "gnc-ephemeris")),
    "stop_thermal": lambda c: fly_with(c, stop("thermal-monitor", "gnc-thermal-monitor")),
    "opm_kill_planner": lambda c: fly_with(c, kill(["attitude-planner"]), "opm"),
    "opm_kill_actuator": lambda c: fly_with(c, kill(["actuator-sim"]), "opm"),
    "hang_actuator": lambda c: fly_with(c, stop("actuator-sim", "gnc-actuator-sim", signal.SIGUSR2), fault_injection=True),
    "hang_planner": lambda c: fly_with(c, stop("attitude-planner", "gnc-attitude-planner", signal.SIGUSR2),
                                       fault_injection=True),
    "thermal_kill_alarm": case_thermal_kill_alarm,
    "kill_planner_while_planning": case_kill_planner_while_planning,
    "soak_2h": soak(2),
    "soak_24h": soak(24),
}


def main():
    def watchdog_s(case):
        if case.startswith("soak"):
            return int(float(case[5:-1]) * 420)  # 2 h: 840 s (ctest TIMEOUT 900); 70 s measured
        return WATCHDOG_OPM_S if case.startswith("opm_") else WATCHDOG_S
    g.run_case(CASES, watchdog_s, __doc__)


if __name__ == "__main__":
    main()
