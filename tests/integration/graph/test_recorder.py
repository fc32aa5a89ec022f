#!/usr/bin/env python3
"""The flight recorder in the real graph (docs/recording.md): gnc-record, started by the launcher with the default
graph, keeps every sample of every topic; a flown maneuver exported from the recording and re-screened offline
(`gnc-analyze export`, then `gnc-analyze ssv`) gives the SSV metrics the thermal monitor computed live; a kill -9 of
the recorder loses nothing it had committed, the restarted recorder appends to the same file without duplicates,
and every sample it did not receive is counted (metadata, health) exactly as the file's own sequence holes say;
gnc-replay puts a span of the recording back on a replay domain, where a viewer sees the recorded alarm.

The recording is read here with Python's sqlite3 (the schema of docs/recording.md), independently of the C++ reader.
paced: a recorder slowed by fault injection (alive, slower than the graph) paces the lockstep clock: the clock stays
within the topology's bound of what it has stored, slows to its rate, runs fast again once it recovers, and the
recording has no hole.

Usage: test_recorder.py CASE --bin-dir DIR --repo DIR      (case: record_export, paced)
"""
import json
import os
import signal
import sqlite3
import subprocess
import sys
import time

import graph_harness as g
from graph_harness import check, log

RECORDER_DOMAINS = {"record_export": 59, "paced": 79}
PACED_BY_TICKS = 1000     # deploy/graph/topology.json: lockstep.paced_by of gnc-record
REPLAY_DOMAIN = 190       # a replay domain of the topology, used by this test only
g.DOMAINS.update(RECORDER_DOMAINS)
PER_TICK = ("ephemeris/state", "attitude/command", "attitude/state", "thermal/status")


def recording_path(c):
    return os.path.join(c.log_dir, "state", "recording.db3")


def query(path, sql, *args):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        return db.execute(sql, args).fetchall()
    finally:
        db.close()


def counts_by_topic(path):
    return dict(query(path, "SELECT t.name, count(*) FROM messages m JOIN topics t ON t.id = m.topic_id GROUP BY t.name"))


def sequence_holes(path):
    """Sequence numbers absent between each writer's first and last recorded sample (system/health, KEEP_LAST 1 by
    design, left out), computed from the file alone."""
    rows = query(path, "SELECT m.writer_id, max(m.writer_sequence) - min(m.writer_sequence) + 1 - count(*) FROM messages m "
                       "JOIN topics t ON t.id = m.topic_id WHERE t.name != 'system/health' GROUP BY m.writer_id")
    return sum(r[1] for r in rows)


def analyze(c, *args):
    res = subprocess.run([os.path.join(c.bin_dir, "gnc-analyze"), *args, "--json"], capture_output=True, text=True,
                         timeout=120)
    check(res.returncode == 0, f"gnc-analyze {' '.join(args)} exited {res.returncode}: {res.stderr}")
    return json.loads(res.stdout)


def final_alarm_value(w, cmd):
    """The worst 20-min average of the maneuver's actual CRITICAL rate alarm, from its last state on the bus."""
    events = [e for e in w.events("alarm") if e["maneuver_id"] == cmd and not e["predicted"] and e["kind"] == "rate"
              and e["severity"] == "CRITICAL"]
    check(events, f"no actual CRITICAL rate alarm of {cmd}")
    return events[-1]


def case_record_export(c):
    """ypr:0,160,0 in 40 min from t = 5 s (just after orbit noon at beta = 0): the sun nearly stands still in the body,
    so a CRITICAL rate alarm is raised; the recording of that flight, exported and screened offline, must give the
    live alarm's minimum 20-min average and the live dwell."""
    w = c.watch()
    c.start_graph()
    path = recording_path(c)
    w.wait_sim_time(5.0, 60)
    cmd = c.new_id("rec-fs")
    rc, _ = c.command(w, ["maneuver", "--to", "ypr:0,160,0", "--algorithm", "eigenaxis", "--duration-min", "40",
                          "--start", "now", "--accept-ssv", "--wait"], cmd, timeout_s=300)
    check(rc == 4, f"the frozen-sun pitch exited {rc}, expected 4 (completed with actual SSV alarms)")
    # A new command ends the maneuver's context (the planner holds its target under its id until then).
    hold = c.new_id("rec-hold")
    rc, _ = c.command(w, ["hold", "--attitude", "ypr:0,160,0", "--wait"], hold, timeout_s=120)
    check(rc == 0, f"the hold after the maneuver exited {rc}, expected 0")
    w.wait(f"the first thermal status of {hold}", lambda ev: next(
        (e for e in ev if e.get("event") == "thermal" and e["maneuver_id"] == hold), None), 60)
    # The recorder commits every 200 ms, so the bus runs ahead of the file. The actuator's attitude stream reaches the
    # recorder in order: once a sample flown under the hold is in the file, the whole maneuver is.
    c.wait_for(f"a sample of {hold} in the recording",
               lambda: hold in analyze(c, "export", "--recording", path, "--list")["maneuvers"], 30)
    alarm = final_alarm_value(w, cmd)
    last_status = [e for e in w.events("thermal") if e["maneuver_id"] == cmd][-1]

    # Offline: export what was flown under the maneuver's id and screen it.
    csv = os.path.join(c.tmp, "flown.csv")
    exported = analyze(c, "export", "--recording", path, "--maneuver", cmd, "--out", csv)
    log(f"export: {exported}")
    check(exported["missing_ticks"] == 0, f"the recording misses {exported['missing_ticks']} ticks of {cmd}")
    screened = analyze(c, "ssv", "--trajectory", csv)
    offline_min = screened["min_forward_avg_rate_deg_per_min"]
    # Same samples, same arithmetic (the monitor and gnc-analyze share common/thermal): equal to rounding.
    check(abs(offline_min - alarm["value"]) <= 1e-9 * alarm["value"],
          f"offline minimum 20-min average {offline_min!r} vs the live alarm's {alarm['value']!r}")
    # The watch's last status line of the maneuver is at most one --every-s grid step before its last tick; the dwell
    # grows by at most the sim time between them.
    slack_min = (exported["t_end_s"] - last_status["t_s"]) / 60.0
    check(last_status["max_cone_dwell_min"] - 1e-9 <= screened["max_cone_dwell_min"]
          <= last_status["max_cone_dwell_min"] + slack_min + 1e-9,
          f"offline max dwell {screened['max_cone_dwell_min']} min vs live {last_status['max_cone_dwell_min']} min at "
          f"t={last_status['t_s']} s (slack {slack_min:.3f} min)")
    log(f"offline min 20-min average {offline_min!r} vs live alarm {alarm['value']!r}; dwell "
        f"{screened['max_cone_dwell_min']:.3f} vs {last_status['max_cone_dwell_min']:.3f} min (t={last_status['t_s']} s)")

    # Every tick of the per-tick streams was recorded while the recorder ran: no writer has a hole.
    holes = sequence_holes(path)
    check(holes == 0, f"{holes} samples missing from the recording before any fault")
    # The clock waited for the recorder's reader (--wait-for-observers): ephemeris/state is recorded from tick 0. The
    # other streams' writers match the recorder on their own handshakes and may be heard a few hundred ticks later:
    # what they wrote before is not a loss, but it must be counted (samples_before_start), exactly.
    starts = query(path, "SELECT t.name, min(m.writer_sequence) FROM messages m JOIN topics t ON t.id = m.topic_id "
                         "WHERE t.name != 'system/health' GROUP BY m.writer_id")
    check(dict(starts)["ephemeris/state"] == 1, f"ephemeris/state first heard at sequence {dict(starts)['ephemeris/state']}")
    before_start = sum(first - 1 for _, first in starts)
    meta = dict(query(path, "SELECT key, value FROM metadata"))
    check(int(meta.get("samples_before_start", "0")) == before_start,
          f"the recording counts {meta.get('samples_before_start', '0')} samples before its writers were heard, its "
          f"first sequence numbers say {before_start}: {starts}")
    log(f"first sequence heard per writer: {starts}")
    before = counts_by_topic(path)
    listed = analyze(c, "export", "--recording", path, "--list")
    check(cmd in listed["maneuvers"] and hold in listed["maneuvers"], f"maneuvers listed: {listed['maneuvers']}")
    writers = dict(query(path, "SELECT t.name, group_concat(DISTINCT w.participant) FROM messages m JOIN topics t ON "
                               "t.id = m.topic_id JOIN writers w ON w.id = m.writer_id GROUP BY t.name"))
    check(writers.get("ground/command") == "gnc-ground", f"ground/command writers: {writers.get('ground/command')}")
    check(writers.get("attitude/state") == "gnc-actuator-sim", f"attitude/state writers: {writers.get('attitude/state')}")

    check_topics(c)

    # The bad day: kill -9 the recorder; the launcher restarts it with --append on the same file.
    old = c.pids()["recorder"]
    os.kill(old, signal.SIGKILL)
    c.wait_for("the restarted recorder", lambda: (lambda p: p if p.get("recorder", old) != old else None)(c.pids()), 30)
    c.wait_for("the restarted recorder appending", lambda: "appending to" in c.service_log("recorder"), 30)
    second = c.new_id("rec-yaw")
    rc, _ = c.command(w, ["maneuver", "--to", "ypr:10,160,0", "--algorithm", "eigenaxis", "--duration-min", "5",
                          "--start", "now", "--wait"], second, timeout_s=200)
    check(rc in (0, 4), f"the maneuver after the recorder's restart exited {rc}")
    c.stop_graph()

    after = counts_by_topic(path)
    for topic in PER_TICK:
        check(after[topic] > before[topic], f"{topic}: nothing recorded after the restart ({before[topic]} -> {after[topic]})")
    again = analyze(c, "export", "--recording", path, "--maneuver", cmd, "--out", os.path.join(c.tmp, "again.csv"))
    check(again["samples"] == exported["samples"] and again["missing_ticks"] == 0,
          f"the first maneuver changed in the file after the recorder's kill: {exported} -> {again}")
    dupes = query(path, "SELECT count(*) FROM (SELECT writer_id, writer_sequence FROM messages GROUP BY 1, 2 "
                        "HAVING count(*) > 1)")[0][0]
    check(dupes == 0, f"{dupes} samples recorded twice (a restarted recorder must skip what its writers resend)")
    holes = sequence_holes(path)
    meta = dict(query(path, "SELECT key, value FROM metadata"))
    check(int(meta.get("samples_missed", "0")) == holes,
          f"the recording says {meta.get('samples_missed', '0')} samples were missed, its sequence holes say {holes}")
    summary = [l for l in c.service_log("recorder").splitlines() if "stopped: recording" in l]
    check(summary and f"{holes} missed" in summary[-1], f"the recorder's last words do not count {holes} missed: {summary}")
    log(f"after the kill -9: {holes} samples never received while the recorder was down, counted; no duplicates; "
        f"recorded {sum(after.values())} samples in all ({after})")
    check_history(c, path, w, [cmd, hold, second])
    check_replay(c, path, alarm)
    c.assert_nothing_left()


def case_paced(c):
    """A recorder slower than the graph slows the graph instead of losing samples. SIGUSR1 (fault injection) slows the
    recorder's logic loop to 20 events per 100 ms, liveliness and health on time: ~40 ticks/s of the four per-tick
    streams, far below the graph's lockstep rate. For 12 s the clock must then stay within PACED_BY_TICKS of what the
    recorder has stored (each ephemeris health sample against the recorder's next one: the clock waits on the
    recorder's reported progress, which only grows), the clock's rate must fall to the recorder's, and after SIGUSR1
    again the clock must run fast once more; the recording then has no hole at all (nothing missed, nothing dropped
    from the recorder's queue)."""
    c.env["GNC_FAULT_INJECTION"] = "slow-on-sigusr1"
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(60.0, 60)

    def rate_and_lag(samples):
        """The clock's ticks per wall second (1-Hz health: one sample per second) and the worst lead of the clock
        over the recorder's next progress report."""
        eph = [(i, round(h["t_s"] * 10)) for i, h in enumerate(samples) if h["service"] == "gnc-ephemeris"]
        rec = [(i, round(h["t_s"] * 10)) for i, h in enumerate(samples) if h["service"] == "gnc-record" and h["ticks"] > 0]
        leads = [tick - next(r for j, r in rec if j > i) for i, tick in eph if any(j > i for j, _ in rec)]
        rate = (eph[-1][1] - eph[0][1]) / max(1, len(eph) - 1) if len(eph) > 1 else 0.0
        rec_rate = (rec[-1][1] - rec[0][1]) / ((len(rec) - 1) * 0.2) if len(rec) > 1 else 0.0
        return rate, rec_rate, max(leads) if leads else None

    fast, _, _ = rate_and_lag(c.health_samples(6))
    rec_pid = c.pids()["recorder"]
    os.kill(rec_pid, signal.SIGUSR1)
    time.sleep(3.0)   # the backlog it had builds up to the bound
    slow, rec_slow, lead = rate_and_lag(c.health_samples(12))
    os.kill(rec_pid, signal.SIGUSR1)
    log(f"clock {fast:.0f} ticks/s; recorder slowed: its progress {rec_slow:.0f} ticks/s, the clock {slow:.0f} ticks/s, "
        f"at most {lead} ticks ahead of the recorder (bound {PACED_BY_TICKS})")
    check(c.pids()["recorder"] == rec_pid, "the slowed recorder was restarted: it was not alive and slow but LOST")
    check(lead is not None and lead <= PACED_BY_TICKS + 10, f"the clock ran {lead} ticks ahead of the slowed recorder")
    check(slow < 0.5 * fast, f"the clock ran {slow:.0f} ticks/s with the recorder slowed, {fast:.0f} before: not paced")
    again, _, _ = rate_and_lag(c.health_samples(6))
    log(f"recorder at full speed again: the clock {again:.0f} ticks/s")
    check(again > 2 * slow, f"the clock stayed at {again:.0f} ticks/s after the recorder recovered ({slow:.0f} while slow)")
    c.stop_graph()
    path = recording_path(c)
    holes = sequence_holes(path)
    meta = dict(query(path, "SELECT key, value FROM metadata"))
    check(holes == 0 and int(meta.get("samples_missed", "0")) == 0,
          f"the paced recording has {holes} sequence holes, {meta.get('samples_missed')} missed")
    log(f"recording: {sum(counts_by_topic(path).values())} samples, no hole")
    c.assert_nothing_left()


def check_topics(c):
    """`gnc-ground topics` on the live graph: each per-tick stream has its one owner writing at the lockstep rate."""
    res = subprocess.run([c.ground_exe, "--domain", str(c.domain), "--json", "topics", "--listen-s", "3"], capture_output=True,
                         text=True, env=c.env, timeout=60)
    check(res.returncode == 0, f"gnc-ground topics exited {res.returncode}: {res.stderr[-300:]}")
    # Fast DDS writes its own error log lines to stdout (e.g. at a participant's shutdown): the summary is the JSON line.
    summary = [l for l in res.stdout.splitlines() if l.startswith('{"domain"')]
    check(summary, f"gnc-ground topics printed no summary: {res.stdout[-300:]}")
    listed = {t["topic"]: t for t in json.loads(summary[-1])["topics"]}
    owners = {"ephemeris/state": "gnc-ephemeris", "attitude/state": "gnc-actuator-sim",
              "attitude/command": "gnc-attitude-planner", "thermal/status": "gnc-thermal-monitor"}
    for topic, owner in owners.items():
        t = listed[topic]
        check(t["writers"] == [owner] and t["samples_per_s"] > 10, f"topics: {topic} {t}")
    health = listed["system/health"]
    check({"gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor", "gnc-attitude-planner", "gnc-record"} <= set(health["writers"]),
          f"topics: system/health writers {health['writers']}")
    rates = {k: round(v["samples_per_s"]) for k, v in listed.items()}
    log(f"gnc-ground topics: {rates}")


def check_history(c, path, w, ids):
    """`gnc-ground history` from the recording gives each command's sender and the same ack lifecycle the live watch
    saw, service by service and state by state."""
    res = subprocess.run([c.ground_exe, "history", "--recording", path, "--json"], capture_output=True, text=True, timeout=120)
    check(res.returncode == 0, f"gnc-ground history exited {res.returncode}: {res.stderr[-300:]}")
    history = {h["command_id"]: h for h in (json.loads(l) for l in res.stdout.splitlines() if l.startswith("{"))}
    for cmd_id in ids:
        h = history.get(cmd_id)
        check(h and h["sends"] >= 1 and h["sender"] == "gnc-ground", f"history of {cmd_id}: {h}")
        recorded = [(a["service"], a["state"]) for a in h["acks"]]
        live = [(a["service"], a["state"]) for a in w.acks(cmd_id)]
        check(recorded == live, f"{cmd_id}: recorded lifecycle {recorded} != the live watch's {live}")
        check(recorded and recorded[-1][1] == "COMPLETED", f"{cmd_id}: recorded lifecycle {recorded}")
        check(h["received_t_s"] == w.acks(cmd_id)[0]["t_s"],
              f"{cmd_id}: history says received at t={h['received_t_s']}, the watch's first ack is at {w.acks(cmd_id)[0]['t_s']}")
    log(f"history: {len(history)} commands; {ids[0]}: {[a['state'] for a in history[ids[0]]['acks']]}")


def check_replay(c, path, alarm):
    """gnc-replay puts two minutes of sim time around the CRITICAL alarm back on a replay domain at 40x: a viewer's
    watch there sees the same alarm (id, value) and the thermal status of those minutes; the replay cannot be
    faster than its sim span over the speed."""
    speed, t0, t1 = 40.0, alarm["raised_t_s"] - 60.0, alarm["raised_t_s"] + 60.0
    watch_out = os.path.join(c.tmp, "replay-watch.out")
    with open(watch_out, "wb") as out:
        watch = subprocess.Popen([c.ground_exe, "--domain", str(REPLAY_DOMAIN), "--json", "watch", "--duration-s", "60"],
                                 stdout=out, stderr=subprocess.STDOUT, env=c.env, start_new_session=True,
                                 preexec_fn=g.die_with_parent)
    c.children.append(watch)
    res = subprocess.run([os.path.join(c.bin_dir, "gnc-replay"), path, "--domain", str(REPLAY_DOMAIN), "--speed", str(speed),
                          "--from-sim-s", str(t0), "--to-sim-s", str(t1), "--json"], capture_output=True, text=True,
                         env=c.env, timeout=120)
    check(res.returncode == 0, f"gnc-replay exited {res.returncode}: {res.stderr[-400:]}")
    summary = json.loads(res.stdout.strip().splitlines()[-1])
    log(f"replay: {summary}")
    span = summary["sim_end_s"] - summary["sim_start_s"]
    check(span >= 119.0, f"the replay covered {span} s of sim time, asked for 120 s")
    check(summary["wall_s"] >= 0.95 * span / speed, f"replayed {span} s of sim in {summary['wall_s']} s wall at {speed}x")
    check(all(summary["published"].get(t, 0) >= 1150 for t in PER_TICK), f"per-tick samples replayed: {summary['published']}")
    time.sleep(2.0)
    g.kill_group(watch.pid, signal.SIGTERM)
    watch.wait(10)
    events = [json.loads(line) for line in g.read_text(watch_out).splitlines() if line.startswith("{")]
    replayed = [e for e in events if e.get("event") == "alarm" and e["alarm_id"] == alarm["alarm_id"]]
    check(replayed, f"the viewer on the replay domain did not see alarm {alarm['alarm_id']}")
    raised = [e for e in replayed if e["state"] == "RAISED"]
    check(raised and raised[0]["raised_t_s"] == alarm["raised_t_s"], f"replayed alarm states {replayed[:3]}")
    thermal = [e for e in events if e.get("event") == "thermal"]
    check(thermal and min(e["t_s"] for e in thermal) >= t0 - 1e-6 and max(e["t_s"] for e in thermal) <= t1 + 1e-6,
          f"replayed thermal status outside [{t0}, {t1}]: {[e['t_s'] for e in thermal][:5]}")
    log(f"replay watch: alarm {alarm['alarm_id']} {[e['state'] for e in replayed]}, {len(thermal)} thermal lines "
        f"t={thermal[0]['t_s']}..{thermal[-1]['t_s']} s")


CASES = {"record_export": case_record_export, "paced": case_paced}


def main():
    g.run_case(CASES, lambda case: 420, __doc__)


if __name__ == "__main__":
    sys.exit(main())
