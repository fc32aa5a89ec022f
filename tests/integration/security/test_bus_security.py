#!/usr/bin/env python3
"""The authenticated bus on the real service graph: only the project's identities take part, and each only as its
permissions (generated from deploy/graph/topology.json) allow.

The graph runs secured (the launcher's default) holding +XVV in lockstep. Then, from separate processes:
- unauthenticated participants (`--insecure`, i.e. no credentials at all): gnc-test-forger writes 1000 samples on
  each of ephemeris/state, attitude/command, attitude/state, thermal/status, plan/maneuver and 1000 ground
  commands: no reader matches, no command is acked, no service refuses (i.e. sees) anything; a ground command gets no ack and
  gnc-ground finds no service listening; a reader of attitude/state receives nothing; writers of attitude/command
  and attitude/state (bench_bus_latency as a rogue) match no reader; every service counts the rogues it refused at
  authentication (`peers_refused` on system/health);
- a foreign DDS implementation without credentials (Cyclone DDS's ddsperf, three times): refused by every service,
  and nothing fails when it leaves or at the graph's stop;
- a participant whose identity and permissions come from another CA (a second PKI made by the same script, same
  subject names): the same -- authentication fails;
- the `viewer` identity: may read (receives attitude/state) but its ground/command writer is refused by the access
  control plugin, so it cannot command;
- the `replay` identity (gnc-replay's, which writes every topic on the replay domains): gnc-replay refuses a flight
  domain, and forced onto one anyway its writers match no reader (every service refuses its grant there);
- the vehicle is unaffected throughout (tracking error within 0.5 deg, the hold command of the operator still
  COMPLETES afterwards, and no command of a rogue ever appears in the acks).

restarts: authentication survives the bad day: the secured graph started from scratch twice and, each time, every
flight service SIGKILLed in turn; after each restart (a new participant that must authenticate with every peer
again, while they still hold the dead one) the lockstep clock -- which holds while a required peer is LOST --
advances 60 s of sim time within 30 s wall (ephemeris, actuator, thermal monitor and planner all exchange ticks
and commands with the newcomer), and the new process's health reaches the viewer with its ticks counting. The
first sim second after each start is timed: discovery plus authentication of the whole graph.

fuzz: an authorised but hostile peer (a test-only identity, tests/tools/forger_identity.json, in a test PKI of its
own, permitted to write the services' input topics) sends --count forged samples (default 10 000) on each of
ephemeris/state, attitude/command, attitude/state, thermal/status and plan/maneuver (NaN and infinite fields, tick
2^63, ticks going backwards or jumping ahead, non-unit and NaN quaternions, non-UTF-8 strings, time off its tick by
1e6 s, negative time), then 2000 malformed ground commands through the wire type. Every forged sample is counted
on the health of every service that reads its topic, exactly (the forger starts a topic only once every reading
service has matched, and paces itself by acknowledgments: none is overwritten before it is taken; one more would
be a real sample refused), no
service exits or restarts, the lockstep clock times out on at most one tick, the vehicle holds within 0.5 deg;
every ground command with an id is answered by a terminal ack within 2 s wall (REJECTED with a reason, none
ACCEPTED), every empty-id command is answered REJECTED, and `watch --json` survives the non-UTF-8 ids and shows them
escaped.

insecure: `gnc-launch --insecure` runs the whole graph (services and the liveliness monitor) without DDS-Security:
it flies, every service says "INSECURE bus" in its health, and a secured viewer cannot see it (the two worlds do
not mix).

Usage: test_bus_security.py CASE --bin-dir DIR --repo DIR     (cases: see CASES)
Runs on the harness of tests/integration/graph/test_graph.py (private domain, cleanup of processes and /dev/shm).
"""
import json
import os
import re
import signal
import sqlite3
import time
import urllib.request
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "graph"))
import test_graph as g  # noqa: E402

g.DOMAINS.update({"outsiders": 87, "restarts": 88, "insecure": 89, "fuzz": 90})
FLIGHT_SERVICES = ("ephemeris", "actuator-sim", "thermal-monitor", "attitude-planner")
WATCHDOG_S = 280


def run(c, argv, timeout_s=60):
    p = subprocess.run(argv, capture_output=True, text=True, env=c.env, timeout=timeout_s)
    return p.returncode, p.stdout + p.stderr


def samples(out):
    n = 0
    for line in out.splitlines():
        try:
            json.loads(line)
            n += 1
        except ValueError:
            pass
    return n


def case_outsiders(c):
    w = c.watch()
    c.start_graph()
    w.wait_sim_time(20.0, 90)
    ground = c.ground_exe
    bench = os.path.join(c.bin_dir, "bench_bus_latency")
    dom = ["--domain", str(c.domain)]

    # no credentials at all
    rc, out = run(c, [ground, *dom, "--insecure", "--json", "--timeout-s", "10", "hold", "--id", "rogue-hold"])
    g.log(f"unauthenticated hold: exit {rc}: {out.strip()[-200:]}")
    g.check(rc != 0 and "no service is listening" in out, "an unauthenticated ground command found a listener")
    rc, out = run(c, [ground, *dom, "--insecure", "--json", "echo", "attitude/state", "--duration-s", "4"])
    g.check(samples(out) == 0, f"an unauthenticated reader received {samples(out)} attitude/state samples")
    for kind, topic in (("command", "attitude/command"), ("state", "attitude/state")):
        rc, out = run(c, [bench, "--role", "ping", "--insecure", *dom, "--type", kind, "--ping-topic", topic,
                          "--pong-topic", "ephemeris/state", "--match-timeout-s", "5", "--quiet"])
        g.log(f"unauthenticated {topic} writer: exit {rc}: {out.strip()[-160:]}")
        g.check(rc == 3 and "no pong matched" in out, f"an unauthenticated {topic} writer matched (exit {rc})")

    # a rogue with no credentials writing every input topic: forged samples and commands reach nobody
    forger = os.path.join(c.bin_dir, "gnc-test-forger")
    health0 = {h["service"]: h for h in c.health_samples()}
    for mode, count in (("samples", 1000), ("commands", 1000)):
        p = subprocess.run([forger, mode, *dom, "--insecure", "--count", str(count), "--match-timeout-s", "3",
                            "--ack-wait-s", "2"], capture_output=True, text=True, env=c.env, timeout=120)
        g.check(p.returncode == 0, f"the rogue forger ({mode}) failed: {p.stderr[-300:]}")
        s = json.loads(p.stdout.strip().splitlines()[-1])
        if mode == "samples":
            g.log("unauthenticated forger: " + ", ".join(f"{t['topic']} {t['written']} written, {t['readers']} readers"
                                                      for t in s["topics"]))
            g.check(all(t["readers"] == 0 and not t["matched"] for t in s["topics"]), f"a rogue writer matched: {s}")
        else:
            g.log(f"unauthenticated commands: {s['sent']} sent, {s['readers']} readers, {s['terminal']} acked")
            g.check(s["readers"] == 0 and s["terminal"] == 0 and s["empty_id_rejections"] == 0,
                    f"a rogue command reached a service: {s}")
    health1 = {h["service"]: h for h in c.health_samples()}
    for svc, h in health1.items():
        before = health0.get(svc, {})
        g.check(h.get("samples_refused", 0) == before.get("samples_refused", 0),
                f"{svc} saw rogue samples: {before.get('refusals')} -> {h.get('refusals')}")
        g.check(h.get("commands_rejected", 0) == before.get("commands_rejected", 0),
                f"{svc} rejected commands while only the rogue sent some")
        # the two forger participants were seen and refused at authentication, and said so on health
        g.check(h["peers_refused"] >= before["peers_refused"] + 2,
                f"{svc} counted {h['peers_refused'] - before['peers_refused']} refused peers for the 2 rogue forgers")

    # a foreign DDS implementation without credentials (Cyclone DDS's ddsperf) joins and leaves three times, reaching
    # every participant id by unicast as the graph's own discovery does: refused by every service, none of which
    # may later fail on its departure (Fast DDS once aborted at shutdown after a Cyclone participant had left)
    peers = "".join(f'<Peer address="127.0.0.1:{7400 + 250 * c.domain + 10 + 2 * pid}"/>' for pid in range(120))
    cyclone = dict(c.env, CYCLONEDDS_URI=(
        '<CycloneDDS><Domain><General><Interfaces><NetworkInterface name="lo"/></Interfaces>'
        '<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>'
        f'<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers>{peers}</Peers></Discovery></Domain></CycloneDDS>'))
    for _ in range(3):
        p = subprocess.run(["ddsperf", "-D", "4", "-i", str(c.domain), "pub", "10Hz"], capture_output=True,
                           text=True, env=cyclone, timeout=30)
        g.check(p.returncode == 0, f"ddsperf failed (exit {p.returncode}): {p.stderr[-300:]}")
    health2 = {h["service"]: h for h in c.health_samples()}
    g.log("peers refused (rogue forgers, then Cyclone DDS): " + ", ".join(
        f"{svc} {health0[svc]['peers_refused']} -> {health1[svc]['peers_refused']} -> {h['peers_refused']}"
        for svc, h in sorted(health2.items()) if svc in health0 and svc in health1))
    for svc, h in health2.items():
        g.check(h["peers_refused"] >= health1[svc]["peers_refused"] + 3,
                f"{svc} refused {h['peers_refused'] - health1[svc]['peers_refused']} of 3 Cyclone DDS participants")
        g.check(h.get("samples_refused", 0) == health1[svc].get("samples_refused", 0), f"{svc} saw Cyclone samples")

    # an identity from another CA, with the very same subject names
    with tempfile.TemporaryDirectory(prefix="rogue-pki-") as rogue:
        subprocess.run([os.path.join(c.repo, "deploy", "security", "make-pki.sh"), rogue], check=True,
                       capture_output=True, env=c.env, timeout=120)
        rc, out = run(c, [ground, *dom, "--pki-dir", rogue, "--json", "--timeout-s", "10", "hold", "--id", "foreign-hold"])
        g.log(f"other-CA hold: exit {rc}: {out.strip()[-200:]}")
        g.check(rc != 0 and "no service is listening" in out, "a ground command from another CA found a listener")
        rc, out = run(c, [ground, *dom, "--pki-dir", rogue, "--json", "echo", "attitude/state", "--duration-s", "4"])
        g.check(samples(out) == 0, f"a reader from another CA received {samples(out)} attitude/state samples")

    # the viewer watches but cannot command
    rc, out = run(c, [ground, *dom, "--identity", "viewer", "--json", "--timeout-s", "10", "hold", "--id", "viewer-hold"])
    g.log(f"viewer hold: exit {rc}: {out.strip()[-200:]}")
    g.check(rc == 2 and "cannot create writer for ground/command" in out, "the viewer could create a command writer")
    rc, out = run(c, [ground, *dom, "--identity", "viewer", "--json", "echo", "attitude/state", "--count", "5"])
    g.check(rc == 0 and samples(out) == 5, f"the viewer could not read attitude/state (exit {rc}, {samples(out)} samples)")

    # the replay identity (gnc-replay's) may write every topic, but only on the replay domains. gnc-replay refuses a
    # flight domain itself; made to try anyway (a topology copy whose replay range covers this domain: the signed
    # permissions still say 180-200), its participant and writers are created -- Fast DDS 2.9.1's local checks
    # ignore the domain -- but every service checks the remote grant's domains and refuses it: no reader matches.
    replay = os.path.join(c.bin_dir, "gnc-replay")
    recording = os.path.join(c.log_dir, "state", "recording.db3")
    rc, out = run(c, [replay, recording, *dom])
    g.check(rc == 2 and "not a replay domain" in out, f"gnc-replay accepted the flight domain: exit {rc}: {out[-240:]}")
    with open(os.path.join(c.repo, "deploy", "graph", "topology.json")) as f:
        topo = json.load(f)
    topo["replay"]["domains"] = {"min": 0, "max": 200}
    forced = os.path.join(c.tmp, "topology-replay-everywhere.json")
    with open(forced, "w") as f:
        json.dump(topo, f)
    p = subprocess.run([replay, recording, *dom, "--topics", "attitude/command", "--to-sim-s", "5", "--speed", "1000",
                        "--wait-readers-s", "8", "--json"], capture_output=True, text=True, timeout=120,
                       env=dict(c.env, GNC_TOPOLOGY=forced))
    g.log(f"replay identity forced onto the flight domain: exit {p.returncode}: {p.stdout.strip()[-200:]} "
          f"{p.stderr.strip()[-160:]}")
    g.check(p.returncode == 0 and "no reader on domain" in p.stderr,
            "a reader of the flight domain matched the replay identity's writer")

    # the operator still commands, nothing of the outsiders reached a service, the vehicle never moved
    rc, out = c.command(w, ["hold", "--wait"], c.new_id("hold"), timeout_s=60)
    g.check(rc == 0, f"the operator's hold exited {rc}: {out}")
    for rogue_id in ("rogue-hold", "foreign-hold", "viewer-hold"):
        g.check(not w.acks(rogue_id), f"{rogue_id} was acknowledged by a service")
    worst = max(e["attitude_error_deg"] for e in w.events("attitude"))
    g.log(f"worst tracking error while the outsiders tried: {worst:.3f} deg")
    g.check(worst <= 0.5, f"the vehicle left its hold: tracking error {worst:.3f} deg")
    c.stop_graph()


def latest_sim_time(w):
    return max((e["t_s"] for e in w.events("attitude")), default=0.0)


def health_of(c, pid):
    """The system/health samples of process `pid` seen by a new viewer: at least two (health is 1 Hz) if it is
    counting. The viewer authenticates with every service first, which can take seconds on a loaded machine (seen:
    one sample in a 3-s window under two busy loops), so up to three 4-s windows."""
    samples = []
    for _ in range(3):
        samples = [h for h in c.health_samples(duration_s=4) if h.get("pid") == pid]
        if len(samples) >= 2:
            break
    return samples


def case_restarts(c):
    for start in (1, 2):
        w = c.watch()
        t0 = time.monotonic()
        c.start_graph()
        up = time.monotonic()
        w.wait_sim_time(1.0, 60)
        g.log(f"start {start}: graph up {up - t0:.1f} s after launch; first sim second {time.monotonic() - up:.1f} s later")
        for name in FLIGHT_SERVICES:
            old = c.pids()[name]
            os.kill(old, signal.SIGKILL)
            killed = time.monotonic()
            new = wait_restart(c, name, old)
            since = latest_sim_time(w)
            w.wait_sim_time(since + 60.0, 30)
            g.log(f"start {start}: {name} pid {old} -> {new}; the clock ran 60 s past t={since:.0f} s "
                  f"{time.monotonic() - killed:.1f} s after the kill")
            ticks = [h["ticks"] for h in health_of(c, new)]
            g.check(len(ticks) >= 2 and ticks[-1] > ticks[0],
                    f"start {start}: the restarted {name} (pid {new}) has no counting health at the viewer: {ticks}")
        c.stop_graph(lockstep_gaps_allowed=True)
        c.watches = []


def wait_restart(c, name, old_pid):
    return c.wait_for(f"a new {name} pid", lambda: (lambda p: p if p not in (None, old_pid) else None)(
        c.pids().get(name)), 30)


def case_insecure(c):
    c.ground_security = ["--insecure"]
    w = c.watch()
    c.start_graph("--insecure")
    w.wait_sim_time(30.0, 60)
    g.check("configuration error" not in c.launcher_output(), "the insecure graph stopped on a configuration error")
    dom = ["--domain", str(c.domain)]
    details = {h["service"]: h["detail"] for h in c.health_samples()}
    g.log(f"insecure health details: {details}")
    g.check(set(g.SERVICES) <= set(details), f"health of {sorted(set(g.SERVICES) - set(details))} missing")
    g.check(all(d.startswith("INSECURE bus") for d in details.values()), f"a service hides that it is insecure: {details}")
    rc, out = run(c, [c.ground_exe, *dom, "--identity", "viewer", "--json", "echo", "attitude/state", "--duration-s", "3"])
    g.check(samples(out) == 0, f"a secured viewer received {samples(out)} samples from the insecure graph")
    c.stop_graph()


# Who reads each forged topic (deploy/graph/topology.json) and must count every forged sample: the services and the
# operator console, which judges what it shows. Not the flight recorder: it keeps every sample unjudged (checked on
# the recording below), nor the ground tool, which the graph does not run.
def readers_of(repo, topic):
    with open(os.path.join(repo, "deploy", "graph", "topology.json")) as f:
        topo = json.load(f)
    return sorted(name for name, p in topo["participants"].items()
                  if topic in p["reads"] and name not in ("gnc-ground", "gnc-record"))


def refusals_by_topic(health):
    """{service: {topic: refused}} from one round of health samples (the newest sample of each service)."""
    out = {}
    for h in health:
        per_topic = {}
        for r in h.get("refusals", []):
            per_topic[r["topic"]] = per_topic.get(r["topic"], 0) + r["count"]
        out[h["service"]] = per_topic
    return out


def case_fuzz(c):
    count = FUZZ_COUNT
    pki = os.path.join(c.tmp, "pki")
    env = dict(c.env, GNC_PKI_EXTRA=os.path.join(c.repo, "tests", "tools", "forger_identity.json"))
    subprocess.run([os.path.join(c.repo, "deploy", "security", "make-pki.sh"), pki], check=True, capture_output=True,
                   env=env, timeout=180)
    c.env["GNC_PKI_DIR"] = pki          # the launcher, every service, gnc-ground and the forger use the test PKI
    c.with_console = True               # the operator's view is attacked too (--with-observers waits for it)
    w = c.watch()
    pids0 = c.start_graph()
    w.wait_sim_time(20.0, 90)
    forger = os.path.join(c.bin_dir, "gnc-test-forger")
    dom = ["--domain", str(c.domain)]
    base = refusals_by_topic(c.health_samples())
    g.check(all(not v for v in base.values()), f"samples were refused before the forger started: {base}")
    gaps0 = sum("unanswered" in l for l in c.service_log("ephemeris").splitlines())
    t_fuzz = w.events("attitude")[-1]["t_s"]

    t0 = time.monotonic()
    p = subprocess.run([forger, "samples", *dom, "--count", str(count), "--rate-hz", "5000", "--with-observers"], capture_output=True,
                       text=True, env=c.env, timeout=WATCHDOG_S)
    g.log(f"forged samples: exit {p.returncode} in {time.monotonic() - t0:.0f} s; {p.stderr.strip()[-300:]}")
    g.check(p.returncode == 0, f"the forger failed: {p.stderr[-500:]}")
    summary = json.loads(p.stdout.strip().splitlines()[-1])
    g.check(summary["clock_seen"], "the forger never saw the clock")
    written = {t["topic"]: t["written"] for t in summary["topics"]}
    for t in summary["topics"]:
        g.check(t["matched"] and t["unacknowledged_batches"] == 0 and t["written"] == count,
                f"forged {t['topic']} not all delivered: {t}")

    # Every forged sample is refused and counted by every service that reads its topic: the forger waited for all
    # of them to match (a late matcher would get only the writer's last 50), so one fewer is a sample lost
    # uncounted and one more is a real sample refused.
    def counted():
        now = refusals_by_topic(c.health_samples())
        return now if all(now.get(svc, {}).get(topic, 0) >= n for topic, n in written.items()
                          for svc in readers_of(c.repo, topic)) else None
    try:
        now = c.wait_for("every forged sample counted on health", counted, 30)
    except AssertionError:
        now = refusals_by_topic(c.health_samples())
    for topic, n in written.items():
        for svc in readers_of(c.repo, topic):
            got = now.get(svc, {}).get(topic, 0)
            g.log(f"{svc}: {got} of {n} forged {topic} samples refused")
            g.check(got == n, f"{svc} counted {got} refusals of {topic}, {n} forged samples were sent")
    gaps = sum("unanswered" in l for l in c.service_log("ephemeris").splitlines()) - gaps0
    g.check(gaps <= 1, f"the lockstep clock timed out on {gaps} ticks during the fuzz (at most one allowed)")

    # Malformed ground commands through the wire type.
    t0 = time.monotonic()
    p = subprocess.run([forger, "commands", *dom, "--count", "2000", "--rate-hz", "100", "--ack-wait-s", "3"],
                       capture_output=True, text=True, env=c.env, timeout=WATCHDOG_S)
    g.check(p.returncode == 0, f"the command forger failed: {p.stderr[-500:]}")
    cmds = json.loads(p.stdout.strip().splitlines()[-1])
    g.check(cmds["matched"] and cmds["write_failures"] == 0, f"the forged commands were not all written: {cmds}")
    g.log(f"ground fuzz in {time.monotonic() - t0:.0f} s: {cmds['tracked']} tracked, {cmds['terminal']} terminal, "
          f"{cmds['terminal_within_2s']} within 2 s (worst {cmds['worst_s']:.3f} s), empty ids {cmds['empty_id_sent']} "
          f"sent / {cmds['empty_id_rejections']} rejected; reasons: {list(cmds['reasons'])[:12]}")
    g.check(cmds["terminal_within_2s"] == cmds["tracked"] == cmds["sent"] - cmds["empty_id_sent"],
            f"ground commands without a terminal ack within 2 s: {cmds['missing']}")
    g.check(cmds["empty_id_rejections"] >= cmds["empty_id_sent"] > 0,
            f"{cmds['empty_id_sent']} empty-id commands, {cmds['empty_id_rejections']} REJECTED acks")
    accepted = [e["command_id"] for e in w.events("ack") if e["command_id"].startswith("fz-") and e["state"] == "ACCEPTED"]
    g.check(not accepted, f"forged commands were ACCEPTED: {accepted[:5]}")
    g.check(w.proc.poll() is None, "the watch died during the ground fuzz")
    escaped = [e["command_id"] for e in w.events("ack") if "\\xFF" in e["command_id"]]
    g.check(escaped, "the watch shows no non-UTF-8 command id escaped (\\xFF)")

    # Hostile rendezvous requests, one at a time: each answered, every bad one REJECTED with its reason.
    p = subprocess.run([forger, "rendezvous", *dom, "--ack-wait-s", "30", "--case",
                        os.path.join(c.repo, "tests", "data", "rendezvous", "atv_case1_coplanar.json")],
                       capture_output=True, text=True, env=c.env, timeout=WATCHDOG_S)
    g.check(p.returncode == 0, f"the rendezvous forger failed: {p.stderr[-500:]}")
    rdv = json.loads(p.stdout.strip().splitlines()[-1])
    g.check(rdv["matched"] and rdv["unanswered"] == 0, f"forged rendezvous requests unanswered: {rdv}")
    for r in rdv["requests"]:
        g.log(f"forged rendezvous request {r['what']}: {r.get('status')}: {r.get('reason', '')[:90]}")
        want = "OK" if r["what"].startswith("legal_") else "REJECTED"
        g.check(r.get("status") == want and (want == "OK" or r.get("reason")),
                f"forged rendezvous request {r['what']}: {r.get('status')} ({r.get('reason')}), expected {want}")

    # Nobody died, the vehicle never moved, and the operator still commands.
    pids1 = c.pids()
    g.check(all(pids1[n] == pids0[n] for n in pids0), f"a service restarted during the fuzz: {pids0} -> {pids1}")
    g.check(not re.search(r"^\[launcher\] .* (exited|killed|restarting)", c.launcher_output(), re.M),
            "a service exited or was restarted during the fuzz:\n" + c.launcher_output()[-2000:])
    worst = max(e["attitude_error_deg"] for e in w.events("attitude"))
    g.check(worst <= 0.5, f"the vehicle left its hold during the fuzz: tracking error {worst:.3f} deg")
    rc, out = c.command(w, ["hold", "--wait"], c.new_id("hold"), timeout_s=60)
    g.check(rc == 0, f"the operator's hold after the fuzz exited {rc}: {out}")
    # ...and the console shows the bus as the services saw it: no forged value reached the view.
    with open(os.path.join(c.log_dir, "state", "console.url")) as f:
        base = f.read().strip().split("#token=")[0]
    view = json.loads(urllib.request.urlopen(base + "api/state", timeout=10).read(),
                      parse_constant=lambda name: g.check(False, f"the console's view holds {name}"))
    g.log(f"console after the fuzz: sim t {view['sim']['t_s']:.1f} s, attitude {view.get('attitude')}")
    bus_t = w.events("attitude")[-1]["t_s"]   # the forged times were NaN, negative, or 1e6 s off their tick
    g.check(t_fuzz <= view["sim"]["t_s"] <= bus_t + 600, f"the console shows t={view['sim']['t_s']} s, the bus is at {bus_t} s")
    c.stop_graph()

    # The flight recorder judges nothing: it kept every forged sample, under the participant that sent it.
    recording = os.path.join(c.log_dir, "state", "recording.db3")
    db = sqlite3.connect(f"file:{recording}?mode=ro", uri=True)
    forged = dict(db.execute("SELECT t.name, count(*) FROM messages m JOIN topics t ON t.id = m.topic_id JOIN writers w "
                             "ON w.id = m.writer_id WHERE w.participant = 'test-forger' GROUP BY t.name").fetchall())
    db.close()
    for topic, n in written.items():
        g.log(f"recording: {forged.get(topic, 0)} of {n} forged {topic} samples kept, attributed to test-forger")
        g.check(forged.get(topic, 0) == n, f"the recording kept {forged.get(topic, 0)} of the {n} forged {topic} samples")


FUZZ_COUNT = int(os.environ.get("GNC_FUZZ_COUNT", "10000"))
CASES = {"outsiders": case_outsiders, "restarts": case_restarts, "insecure": case_insecure, "fuzz": case_fuzz}


if __name__ == "__main__":
    g.run_case(CASES, lambda case: 570 if case == "fuzz" else WATCHDOG_S, __doc__)
