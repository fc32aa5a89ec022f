#!/usr/bin/env python3
"""Integration tests of the real GN&C service graph (docs/design.md §14) on the harness of graph_harness.py: the
eigenaxis and optimal maneuvers, the frozen-sun alarm and its severities, malformed commands, the monitor's restart.

Usage: test_graph.py CASE --bin-dir DIR --repo DIR     (cases: see CASES at the bottom)
Standard library only.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from graph_harness import *  # noqa: E402,F401,F403  (the harness; test_faults and others reach it as test_graph.X)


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
                            "--start", "now", "--wait"], cmd, timeout_s=380)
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
    measured = [a for a in w.events("alarm") if not a["predicted"] and start <= a["raised_t_s"] <= done_t]
    critical = [a for a in measured if a["severity"] == "CRITICAL"]
    check(not critical, f"actual SSV alarms during the maneuver at beta = 0: {critical}")
    # The early band: the plan's predicted longest cone dwell tells whether the flight must cross 75 % of the limit.
    first_of = {}
    for a in measured:
        first_of.setdefault(a["alarm_id"], a)  # an open alarm is published again as its worst grows
    dwell_warnings = [a for a in first_of.values() if a["severity"] == "WARNING" and a["kind"] == "dwell"]
    band = 0.75 * 20.0
    log(f"predicted max cone dwell {plan['max_cone_dwell_min']:.2f} min; dwell warnings {dwell_warnings}")
    if plan["max_cone_dwell_min"] >= band + 0.5:
        check(len(dwell_warnings) == 1 and abs(dwell_warnings[0]["value"] - band) < 0.1,
              f"the plan predicts {plan['max_cone_dwell_min']:.1f} min of dwell: expected one dwell WARNING at 15 min")
    elif plan["max_cone_dwell_min"] <= band - 0.5:
        check(not dwell_warnings, f"a dwell WARNING although the plan predicts {plan['max_cone_dwell_min']:.1f} min")
    flagged = [s for s in w.events("thermal") if s["maneuver_id"] == cmd and (s["rate_ssv"] or s["dwell_ssv"])]
    check(not flagged, f"thermal status flags an SSV during the maneuver: {flagged[:3]}")
    check(any(s["maneuver_id"] == cmd for s in w.events("thermal")), "no thermal status for the maneuver")
    c.stop_graph()


def wait_actual_rate_alarm(w, cmd, after_t, timeout):
    return w.wait(f"an actual rate alarm of {cmd} raised after t={after_t:.0f} s", lambda ev: next(
        (e for e in ev if e.get("event") == "alarm" and not e["predicted"] and e["kind"] == "rate"
         and e["severity"] == "CRITICAL" and e["state"] == "RAISED" and e["maneuver_id"] == cmd
         and e["raised_t_s"] > after_t), None), timeout)


def check_sunlit_alarm(alarm, lit_from, entry_t):
    check(lit_from <= alarm["raised_t_s"] <= entry_t,
          f"rate alarm raised at t={alarm['raised_t_s']} s, outside the sunlit part [{lit_from:.0f}, {entry_t:.0f}] s")
    check(lit_from - 1 <= alarm["window_start_t_s"] and alarm["window_end_t_s"] <= entry_t + 1,
          f"rate alarm window [{alarm['window_start_t_s']}, {alarm['window_end_t_s']}] s not inside the sunlit part "
          f"[{lit_from:.0f}, {entry_t:.0f}] s")
    check(alarm["value"] < alarm["threshold"], f"rate alarm value {alarm['value']} >= threshold {alarm['threshold']}")


def check_early_warning(w, cmd, critical):
    """The early band: a rate WARNING of the same maneuver RAISED before the CRITICAL alarm, from the projection of
    the window completing 10 min ahead; CLEARED as escalated exactly when the CRITICAL one is raised."""
    warnings = [a for a in w.events("alarm") if a["maneuver_id"] == cmd and not a["predicted"]
                and a["severity"] == "WARNING" and a["kind"] == "rate"]
    check(warnings, f"no rate WARNING of {cmd} before its CRITICAL alarm")
    first = min(warnings, key=lambda a: a["raised_t_s"])
    lead_min = (critical["raised_t_s"] - first["raised_t_s"]) / 60.0
    log(f"WARNING {first['alarm_id']} raised at t={first['raised_t_s']} s, {lead_min:.1f} min before the CRITICAL "
        f"alarm: {first['message']}")
    # The projected window completes 10 min after the warning; a sun nearly at rest makes the SSV window's average
    # fall below the threshold within those 10 min, so the lead is positive and at most about 10 min.
    check(0.0 < lead_min <= 10.5, f"the warning led the CRITICAL alarm by {lead_min:.1f} min, expected (0, 10.5]")
    check(first["value"] < first["threshold"], f"warning value {first['value']} >= threshold {first['threshold']}")
    escalated = w.wait(f"{first['alarm_id']} CLEARED as escalated", lambda ev: next(
        (e for e in ev if e.get("event") == "alarm" and e["alarm_id"] == first["alarm_id"] and e["state"] == "CLEARED"),
        None), 30)
    check(escalated["clear_reason"] == "escalated" and escalated["cleared_t_s"] == critical["raised_t_s"],
          f"the warning cleared at t={escalated['cleared_t_s']} s ({escalated['clear_reason']}), the CRITICAL alarm "
          f"was raised at t={critical['raised_t_s']} s")


def check_waited_flight(c, flight, cmd, critical):
    """`maneuver --wait` of a flight that raised an actual alarm: exit 4, the CRITICAL alarm among its lines, and a
    progress line at each tenth of the maneuver (10 % ... 90 %) with the sim time matching the percent."""
    rc, out, other = c.finish_command(flight, 60)
    log(f"maneuver --wait exited {rc}; stderr/text: {other}")
    check(rc == 4, f"maneuver --wait exited {rc} after a flight with an actual SSV alarm, expected 4")
    check(any(e.get("event") == "alarm" and e["alarm_id"] == critical["alarm_id"] for e in out),
          "maneuver --wait did not show the actual alarm")
    progress = [e for e in out if e.get("event") == "progress"]
    tenths = [int(e["percent"] // 10) for e in progress]
    check(tenths == list(range(1, 10)), f"progress lines at tenths {tenths}, expected 1..9")
    for e in progress:
        check(abs(e["elapsed_min"] + e["remaining_min"] - 40.0) < 1e-6 and abs(e["percent"] - 2.5 * e["elapsed_min"]) < 1e-6,
              f"inconsistent progress line {e}")
        check(e["propellant_used_kg"] >= 0.0, f"negative propellant used in {e}")


# The clock starts this long before the first eclipse exit for a flight from it. The command is sent at once, but a new
# gnc-ground may wait up to 8 s wall for the services' readers (more with a resend), i.e. ~400-800 s of sim at this
# machine's 50-100 sim s per wall s: 20 min leaves room for that.
EXIT_LEAD_S = 1200.0
# The clock starts this long before the second noon for a flight from it that plans at once (a refused command, then
# the accepted one: two new gnc-grounds; an eigenaxis plan and its screening take a few s of sim), instead of flying
# the first orbit up to it.
FROZEN_SUN_LEAD_S = 1200.0


def case_frozen_sun_alarm(c):
    """(b) ypr:0,160,0 in 40 min from orbit noon at beta = 0: the LVLH frame turns at n = 3.87 deg/min about the
    orbit normal, which at +XVV is body -Y; the pitch, 4.4 deg/min about +Y while coasting, cancels most of it, so
    the sun nearly stands still in the body (~0.6 deg/min) and an actual rate SSV alarm is RAISED in the sunlit part
    after noon, seen by the background watch; `gnc-ground ack ID` -> COMPLETED and the watch shows ACKNOWLEDGED."""
    o = c.orbit
    w = c.watch()
    c.start_graph(graph=c.graph_starting_before_noon(FROZEN_SUN_LEAD_S))
    w.wait_sim_time(5.0, 60)
    frozen = ["maneuver", "--to", "ypr:0,160,0", "--algorithm", "eigenaxis", "--duration-min", "40", "--start",
              "orbit-noon"]
    # Without --accept-ssv the planner refuses a plan whose screening predicts an SSV, and says which and why.
    refused = c.new_id("fs-refused")
    rc, out = c.command(w, frozen + ["--wait"], refused, timeout_s=60)
    check(rc == 1, f"maneuver predicted to violate the SSV exited {rc} without --accept-ssv, expected 1 (REJECTED)")
    reason = next((a["reason"] for a in acks_of(out, refused) if a["state"] == "REJECTED"), "")
    check("screening predicts an SSV: rate" in reason and "--accept-ssv" in reason,
          f"the refusal does not name the predicted rate SSV and the way to accept it: {reason!r}")
    check(not [p for p in w.events("plan") if p["plan_id"] == refused], "the refused plan was published")
    log(f"refused without --accept-ssv: {reason}")
    # Accepted knowingly, and waited for: progress lines along the way, and exit 4 (completed with actual alarms).
    cmd = c.new_id("fs")
    flight = c.start_command(frozen + ["--accept-ssv", "--wait"], cmd)
    w.wait_ack(cmd, "PLAN_READY", 60)
    plan = w.wait_plan(cmd, 30)
    noon = plan["start_t_s"]
    k = round(noon / o.period_s)
    check(k >= 1 and abs(noon - k * o.period_s) < 30,
          f"orbit-noon start at t={noon} s is not a noon (t=0 is one; period {o.period_s:.1f} s)")
    check(noon < o.period_s + 30, f"the next noon after the clock's start (t={o.period_s - FROZEN_SUN_LEAD_S:.0f} s) is at "
          f"t={o.period_s:.0f} s, the plan starts at t={noon}")
    check(plan["rate_ssv"], f"the plan's screening does not predict the frozen-sun rate SSV: {plan['screening']}")
    ready = w.wait_ack(cmd, "PLAN_READY", 10)
    # One notation for one start time (it was "start t=5580" in the plan line and "start t=5.58e+03" in PLAN_READY).
    check(f"start t={noon:.1f} s" in ready["reason"], f"PLAN_READY does not give the start as t={noon:.1f} s: "
          f"{ready['reason']!r}")
    check("predicted SSV accepted by the command" in ready["reason"], f"PLAN_READY hides the accepted SSV: {ready['reason']!r}")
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
    check_early_warning(w, cmd, alarm)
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
    check_waited_flight(c, flight, cmd, alarm)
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
    exit_t = math.ceil(o.noon_to_exit_s * 10) / 10 + 0.1       # eclipse exit of the first orbit (t=0 is noon)
    pids0 = c.start_graph(graph=c.graph_starting_at(exit_t - EXIT_LEAD_S))
    w.wait(f"liveliness of {SERVICES}", lambda ev: all(any(e.get("event") == "liveliness" and e["service"] == s
                                                           and e["alive"] for e in ev) for s in SERVICES), 60)
    w.wait_sim_time(5.0, 60)
    entry = o.period_s + o.noon_to_entry_s                       # the next eclipse entry
    cmd = c.new_id("tr")
    rc, out = c.command(w, ["maneuver", "--to", "ypr:0,160,0", "--accept-ssv", "--algorithm", "eigenaxis", "--duration-min", "40",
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


# Sim time from the clock's start to the noon of an OPM flight: the cold solve, the abort and the warm re-plan must be
# done before it. The clock runs on while the planner solves (measured on a loaded 2-core machine: 252 s of sim for the
# cold solve, 15 s for the warm one), and each of the three commands is a new gnc-ground that may wait up to 8 s wall
# for the readers (~400-800 s of sim). OPM_ONE_COMMAND_LEAD_S is for a flight commanded once (test_faults.py).
OPM_LEAD_S = 2700.0
OPM_ONE_COMMAND_LEAD_S = 1800.0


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
      0.10 plan), so 0.25 still demands a four-fold saving over the eigenaxis while tolerating that overhead.
    The clock starts OPM_LEAD_S before the second noon (gnc-ephemeris --start-t-s): the first attitude line is there,
    and the flight is the one from that noon."""
    o = c.orbit
    w = c.watch()
    c.start_graph(graph=c.graph_starting_before_noon(OPM_LEAD_S))
    first_line = w.wait_sim_time(0.0, 60)
    t_first = o.period_s - OPM_LEAD_S
    # (a watch that matched a little late sees its first line later; a clock started at 0 would show t < 120)
    check(t_first - 0.2 <= first_line["t_s"] <= t_first + 120,
          f"the first attitude line is at t={first_line['t_s']} s; the clock was to start at t={t_first:.1f} s")
    args = ["maneuver", "--to", "-XVV", "--algorithm", "opm", "--duration-min", "93", "--start", "orbit-noon",
            "--accept-ssv"]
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


TCOPM_LEAD_S = 3600.0


def case_tcopm(c):
    """(g) TCOPM +XVV -> -XVV in 93 min at beta = -75 deg, starting one orbit + 25 min after the orbit noon at t = 0
    (the clock starts TCOPM_LEAD_S before that), lockstep: the documented case of issue 5 where every OPM optimum fails the SSV rate test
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
    start_t = round(o.period_s + 25 * 60.0)
    # The clock starts TCOPM_LEAD_S before the maneuver rather than at the noon of t = 0: the cold solve runs while
    # the clock ticks (~1100 s of sim measured on a loaded 2-core machine), and must end before the start.
    c.start_graph(graph=c.graph_starting_at(start_t - TCOPM_LEAD_S, beta_deg=-75))
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id("tcopm")
    # At beta = -75 deg the sun re-visits one body cone for more than 20 min: the dwell SSV is predicted and accepted
    # (the TCOPM constrains the rate test only).
    args = ["maneuver", "--to", "-XVV", "--algorithm", "tcopm", "--duration-min", "93", "--start", f"t={start_t}",
            "--accept-ssv"]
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
                   and a["severity"] == "CRITICAL" and a["state"] == "RAISED" and a["maneuver_id"] == cmd
                   and a["raised_t_s"] <= done["t_s"]]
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


def case_scenario_default(c):
    """(h) The main job's scenario, deploy/scenarios/default.sh, run by the launcher as `./deploy/run.sh` does (on
    this case's domain, normal priority): it must end with exit 0 (both maneuvers COMPLETED, an actual CRITICAL
    alarm raised and acknowledged), and its summary must name the frozen-sun pitch's refusal-free acceptance, the
    CRITICAL alarm with its worst value, and every alarm acknowledged. The graph is the shipped one, operator
    console included: the scenario prints the console's address (with its token) first."""
    script = os.path.join(c.repo, "deploy", "scenarios", "default.sh")
    c.with_console = True
    c.start_graph("--run-after", script)
    rc = c.launcher.wait(WATCHDOG_OVERRIDE_S["scenario_default"] - 30)
    scenario = read_text(os.path.join(c.log_dir, "scenario.log"))
    log("scenario output (tail):\n" + "\n".join(scenario.splitlines()[-16:]))
    check(rc == 0, f"the default scenario ended with exit {rc}, expected 0")
    check(re.search(r"ACTUAL\s+CRITICAL rate .*worst \d\.\d\d deg/min", scenario),
          "the summary lists no actual CRITICAL rate alarm with its worst value")
    check(re.search(r"\d+ raised, \d+ cleared, \d+ acknowledged; [1-9]\d* actual CRITICAL", scenario),
          "the summary does not count the actual CRITICAL alarms")
    check("not acknowledged:" not in scenario, "the scenario left alarms unacknowledged")
    check("COMPLETED; propellant" in scenario, "the summary shows no completed maneuver with its propellant")
    check(re.search(rf"operator console \(open it in a browser on this machine\): http://127\.0\.0\.1:{8000 + c.domain}/#token=[0-9a-f]{{32}}",
                    scenario), "the scenario did not print the console's address with its token")
    c.assert_nothing_left()


CASES = {"eigenaxis": case_eigenaxis, "frozen_sun_alarm": case_frozen_sun_alarm, "malformed": case_malformed,
         "thermal_restart": case_thermal_restart, "opm": case_opm, "optimal_reject_abort": case_optimal_reject_abort,
         "tcopm": case_tcopm, "scenario_default": case_scenario_default}


def main():
    run_case(CASES, lambda case: WATCHDOG_OVERRIDE_S.get(case, WATCHDOG_S), __doc__)


if __name__ == "__main__":
    main()
