#!/usr/bin/env python3
"""Lockstep pipelining must not change the run: the clock running N ticks ahead of the last answered tick
(`gnc-ephemeris --pipeline-ticks N`) flies the same vehicle, sample for sample, as strict lockstep.

Why it can: the ephemeris depends on time only, the planner's command for tick k on ephemeris k and its plan, and the
actuator steps [t(k-1), t(k)] only once it holds ephemeris k and the command answering tick k-1; the thermal monitor
pairs attitude k with ephemeris k. Nothing reads a sample "as of now". So the same commanded maneuver (a fixed start
time, so that the ground command's wall-clock arrival does not matter) must produce bit-identical attitude states.

pipeline_same_run: the graph twice, strict lockstep then --pipeline-ticks 8, each flying the eigenaxis +XVV ->
ypr(90,0,0) in 10 min from t = 3000 s; every attitude line both watches printed (every 10 s of sim time: q as yaw,
pitch, roll, the body rate, the propellant used, each a full-precision double) at the same sim time must be equal,
and the maneuver COMPLETED in both. The watch is not part of the lockstep: on a loaded machine it falls more than the
writers' 50-sample history behind and misses samples; a line then falls on the first sample after its 10-s mark, not
on the mark (with a build running beside the test, 196 of 363 lines were at the same sim times in both runs -- and
18 before the watch put its lines on the grid of marks: one late line used to shift every line after it). A difference
anywhere persists to the end (the vehicle state never re-converges to the bit), so the lines compared are enough
when some fall inside the maneuver and one after it.

Usage: test_lockstep.py CASE --bin-dir DIR --repo DIR
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import test_graph as g  # noqa: E402

g.DOMAINS.update({"pipeline_same_run": 76})
START_T_S = 3000.0    # 30 000 ticks: the command is in long before, at any lockstep rate this machine reaches
DURATION_MIN = 10.0
PIPELINE_TICKS = 8   # below the actuator's 1-s command look-ahead at 10 Hz (gnc-ephemeris refuses 10 and more)
FIELDS = ("yaw_deg", "pitch_deg", "roll_deg", "propellant_kg", "attitude_error_deg", "mode", "command_id")


def fly(c, depth):
    graph = c.graph_with_ephemeris_args({"--pipeline-ticks": str(depth)}, f"graph_pipeline_{depth}.json")
    w = c.watch()
    c.start_graph(graph=graph)
    w.wait_sim_time(5.0, 60)
    cmd = f"pipeline-eig"  # the same id in both runs: the id is part of the attitude state (command_id)
    rc, out = c.command(w, ["maneuver", "--to", "ypr:90,0,0", "--algorithm", "eigenaxis", "--duration-min",
                            str(DURATION_MIN), "--start", f"t={START_T_S:.0f}", "--wait"], cmd, timeout_s=200)
    g.check(rc == 0, f"pipeline {depth}: maneuver --wait exited {rc}, expected 0 (COMPLETED)")
    end_t = START_T_S + 60 * DURATION_MIN + 30
    w.wait_sim_time(end_t, 60)
    lines = {e["t_s"]: tuple(e[f] for f in FIELDS) for e in w.events("attitude") if e["t_s"] <= end_t}
    c.stop_graph()
    c.watches = []
    return lines


def case_pipeline_same_run(c):
    strict, pipelined = fly(c, 0), fly(c, PIPELINE_TICKS)
    common = sorted(set(strict) & set(pipelined))
    g.log(f"{len(strict)} / {len(pipelined)} attitude lines, {len(common)} at the same sim times "
          f"(t {common[0] if common else '-'} .. {common[-1] if common else '-'} s)")
    end_s = START_T_S + 60 * DURATION_MIN
    during = sum(START_T_S < t < end_s for t in common)
    g.check(during >= 6, f"only {during} common attitude lines during the maneuver (6 needed to compare it)")
    g.check(any(end_s <= t for t in common), "no common attitude line after the maneuver")
    differ = [(t, strict[t], pipelined[t]) for t in common if strict[t] != pipelined[t]]
    g.check(not differ, f"{len(differ)} attitude line(s) differ, first: {differ[:1]}")
    last = common[-1]
    g.log(f"identical at every common line; at t={last} s: ypr ({strict[last][0]:.6f}, {strict[last][1]:.6f}, "
          f"{strict[last][2]:.6f}) deg, {strict[last][3]:.6f} kg")


CASES = {"pipeline_same_run": case_pipeline_same_run}

if __name__ == "__main__":
    g.run_case(CASES, lambda case: 270, __doc__)
