#!/usr/bin/env python3
"""The operator tools' command lines on the bad day of a newcomer (no service graph needed):

  typo        a mistyped subcommand is named, with the closest real one (gnc-ground, gnc-analyze): exit 2
  empty       on a domain where nothing runs, `watch` says nothing was heard (exit 3) and `alarms` / `plans`
              say the owning service was not heard (exit 3), never "no alarms"
  usage       every tool's usage line names the tool, not the path it was started from
  options     --timeout-s is offered only where acks are waited for; --accept-ssv on maneuver
  offline     gnc-analyze reads recordings without DDS (not linked to Fast DDS) and refuses a file that is not one
  resend      a command nobody acks is written again with the same id every --resend-s, --max-resends times
  transports  the short-lived participants (gnc-ground, gnc-replay, the test forger) map no Fast DDS shared memory,
              while a service beside them does (why: common/bus/security.hpp)

Usage: test_ground_cli.py CASE --bin-dir DIR      Standard library only.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

EMPTY_DOMAIN = 91  # no test starts services on it
TRANSPORT_DOMAIN = 92  # the transports case's own domain
TRANSPORT_REPLAY_DOMAIN = 199  # a replay domain of the topology, used by the transports case only
RESEND_DOMAIN = 113  # the resend case's own domain
TOOLS = ("gnc-ground", "gnc-analyze", "gnc-ephemeris", "gnc-actuator-sim", "gnc-thermal-monitor",
         "gnc-attitude-planner", "gnc-rendezvous-planner", "gnc-record", "gnc-test-forger")


def run(argv, timeout=60):
    p = subprocess.run(argv, capture_output=True, text=True, timeout=timeout, stdin=subprocess.DEVNULL)
    return p.returncode, p.stdout, p.stderr


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


def case_typo(b):
    for tool, typo, meant in (("gnc-ground", "manuever", "maneuver"), ("gnc-ground", "wach", "watch"),
                              ("gnc-analyze", "beta-yaer", "beta-year")):
        rc, out, err = run([b(tool), typo])
        print(f"{tool} {typo}: exit {rc}: {err.strip()}")
        check(rc == 2, f"{tool} {typo} exited {rc}, expected 2")
        check(f"unknown subcommand '{typo}'" in err and f"did you mean '{meant}'?" in err,
              f"{tool} {typo} does not name the typo and the subcommand meant: {err!r}")
    # An option's value is not taken for a subcommand.
    rc, _, err = run([b("gnc-ground"), "--domain", "7", "manuever"])
    check(rc == 2 and "'manuever'" in err and "'7'" not in err, f"--domain 7 manuever: {err!r}")


def case_empty(b):
    ground = [b("gnc-ground"), "--domain", str(EMPTY_DOMAIN)]
    t0 = time.monotonic()
    rc, out, err = run(ground + ["watch", "--duration-s", "6"])
    print(f"watch on an empty domain: exit {rc} after {time.monotonic() - t0:.1f} s: {err.strip()}")
    check(rc == 3, f"watch on an empty domain exited {rc}, expected 3")
    check(f"nothing heard on domain {EMPTY_DOMAIN}" in err and "still listening" in err,
          f"watch did not say, while it listened, that nothing was heard: {err!r}")
    check(out == "", f"watch printed events on an empty domain: {out!r}")
    for what, owner in (("alarms", "gnc-thermal-monitor"), ("plans", "gnc-attitude-planner")):
        rc, out, err = run(ground + [what, "--listen-s", "1"])
        print(f"{what} on an empty domain: exit {rc}: {err.strip()}")
        check(rc == 3, f"{what} on an empty domain exited {rc}, expected 3")
        check(f"{owner} not heard on domain {EMPTY_DOMAIN}" in err, f"{what}: {err!r}")
        check("no alarms" not in out and "no plan" not in out, f"{what} claimed an empty list: {out!r}")


def case_usage(b):
    for tool in TOOLS:
        rc, out, _ = run([b(tool), "--help"])
        usage = next((line for line in out.splitlines() if line.startswith("Usage:")), "")
        print(f"{tool}: {usage}")
        check(rc == 0, f"{tool} --help exited {rc}")
        check(usage.startswith(f"Usage: {tool} "), f"{tool}'s usage line does not name the tool: {usage!r}")


def case_options(b):
    ground = b("gnc-ground")
    waits = {"maneuver", "hold", "abort", "ack", "time-scale", "rendezvous"}
    for sub in sorted(waits | {"watch", "plans", "alarms", "echo"}):
        rc, out, _ = run([ground, sub, "--help"])
        check(rc == 0, f"gnc-ground {sub} --help exited {rc}")
        offered = "--timeout-s" in out
        print(f"gnc-ground {sub}: --timeout-s {'offered' if offered else 'not offered'}")
        check(offered == (sub in waits), f"gnc-ground {sub} {'lacks' if sub in waits else 'offers'} --timeout-s")
    # Before the subcommand it is accepted for the commands that wait, refused with the others (with the reason).
    for sub in ("watch", "plans", "alarms", "echo"):
        rc, _, err = run([ground, sub, "--timeout-s", "5"])
        check(rc == 2, f"{sub} --timeout-s exited {rc}, expected 2 (not an option of {sub})")
        rc, _, err = run([ground, "--domain", "91", "--timeout-s", "5", sub, *(["attitude/state"] if sub == "echo" else [])])
        check(rc == 2 and "waits for none" in err, f"--timeout-s 5 {sub}: exit {rc}, {err!r}")
    rc, out, _ = run([ground, "maneuver", "--help"])
    check("--accept-ssv" in out and "4 if actual SSV alarms" in out, "maneuver --help lacks --accept-ssv or exit code 4")


def case_offline(b):
    analyze = b("gnc-analyze")
    rc, out, _ = run(["ldd", analyze])
    check(rc == 0 and "libfastcdr" in out, f"ldd gnc-analyze: exit {rc}, no Fast CDR:\n{out}")
    check("libfastrtps" not in out, f"gnc-analyze links Fast DDS (it must read recordings offline):\n{out}")
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "flown.csv")
        with open(csv, "w") as f:
            f.write("t_s,q_w\n0,1\n")
        for path, why in ((csv, "not an iss-gnc recording (not an SQLite database)"), (os.path.join(tmp, "none.db3"), "cannot open")):
            rc, _, err = run([analyze, "export", "--recording", path, "--list"])
            print(f"export --recording {os.path.basename(path)}: exit {rc}: {err.strip()}")
            check(rc == 2 and why in err, f"export of {path}: exit {rc}, {err!r}; expected 2 and {why!r}")
        check(not os.path.exists(os.path.join(tmp, "none.db3")), "a refused export created the recording it was asked to read")


def shm_mappings(pid):
    """The Fast DDS shared-memory files (segments and ports) process `pid` has mapped."""
    with open(f"/proc/{pid}/maps") as f:
        return sorted({line.split()[-1] for line in f if "/dev/shm/fastrtps_" in line})


def wait_for(cond, what, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if cond():
            return
        time.sleep(0.2)
    raise AssertionError(f"timed out after {timeout_s:.0f} s waiting for {what}")


def stop(procs):
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=15)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


def case_transports(b):
    # Fast DDS 2.9.1 wedges a shared-memory port when it holds a message from a segment that is gone, so a process
    # that exits must never have sent over shared memory. Each short-lived tool runs beside a service on a domain of
    # its own; the service's mappings show the check can fail.
    domain = ["--domain", str(TRANSPORT_DOMAIN)]
    procs = []
    with tempfile.TemporaryDirectory() as tmp:
        try:
            service = subprocess.Popen([b("gnc-rendezvous-planner"), *domain, "--state-dir", tmp],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            procs.append(service)
            wait_for(lambda: shm_mappings(service.pid), "the rendezvous planner to map its shared memory")
            recording = os.path.join(tmp, "health.db3")
            tools = {
                "gnc-ground watch": [b("gnc-ground"), *domain, "watch", "--duration-s", "30"],
                # its identity is made by the security tests only; the transports do not depend on security
                "gnc-test-forger": [b("gnc-test-forger"), "commands", *domain, "--insecure", "--count", "1",
                                    "--match-timeout-s", "30"],
            }
            record = subprocess.Popen([b("gnc-record"), *domain, "--out", recording, "--state-dir", tmp],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            procs.append(record)
            tool_procs = {name: subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                          for name, argv in tools.items()}
            procs.extend(tool_procs.values())
            time.sleep(4.0)  # every participant created, its transports opened
            for name, p in tool_procs.items():
                check(p.poll() is None, f"{name} exited early (code {p.returncode})")
                maps = shm_mappings(p.pid)
                print(f"{name}: {len(maps)} shared-memory mappings")
                check(not maps, f"{name} maps Fast DDS shared memory: {maps}")
            for name, p in (("gnc-rendezvous-planner", service), ("gnc-record", record)):
                maps = shm_mappings(p.pid)
                print(f"{name} (a service): {len(maps)} shared-memory mappings")
                check(maps, f"{name} maps no shared memory: the check above cannot tell")
            stop([record])
            replay = subprocess.Popen([b("gnc-replay"), recording, "--domain", str(TRANSPORT_REPLAY_DOMAIN),
                                       "--wait-readers-s", "30"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            procs.append(replay)
            time.sleep(4.0)
            check(replay.poll() is None, f"gnc-replay exited early (code {replay.returncode})")
            maps = shm_mappings(replay.pid)
            print(f"gnc-replay: {len(maps)} shared-memory mappings")
            check(not maps, f"gnc-replay maps Fast DDS shared memory: {maps}")
        finally:
            stop(procs)


def case_resend(b):
    """A command nobody acks -- only the recorder, which reads ground/command and answers nothing, is on the domain --
    is written again with the same id every --resend-s, --max-resends times, each copy said on stderr, and then
    gnc-ground times out (exit 3). Counted independently of gnc-ground: the copies the recorder stored, spaced by at
    least the resend interval."""
    import sqlite3
    domain = ["--domain", str(RESEND_DOMAIN)]
    resend_s, copies = 0.5, 3
    with tempfile.TemporaryDirectory() as tmp:
        recording = os.path.join(tmp, "commands.db3")
        record = subprocess.Popen([b("gnc-record"), *domain, "--out", recording, "--state-dir", tmp],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            time.sleep(2.0)  # the recorder's participant up (gnc-ground then waits for its reader to match)
            code, _, err = run([b("gnc-ground"), *domain, "hold", "--id", "resend-cli-1", "--timeout-s", "4",
                                "--resend-s", str(resend_s), "--max-resends", str(copies)], timeout=60)
            print(err.strip())
            check(code == 3, f"gnc-ground exited {code} without any ack, expected 3 (timeout)")
            said = [l for l in err.splitlines() if "resent" in l and "resend-cli-1" in l]
            check(len(said) == copies, f"{len(said)} 'resent' lines, expected {copies}: {err!r}")
        finally:
            stop([record])
        with sqlite3.connect(recording) as db:
            rows = db.execute("SELECT m.receive_time_ns FROM messages m JOIN topics t ON t.id = m.topic_id "
                              "WHERE t.name = 'ground/command' ORDER BY m.id").fetchall()
    times = [r[0] / 1e9 for r in rows]
    print(f"the recorder stored {len(times)} copies of the command, "
          f"{[round(b2 - a2, 2) for a2, b2 in zip(times, times[1:])]} s apart")
    check(len(times) == 1 + copies, f"the recorder stored {len(times)} ground/command samples, expected {1 + copies}")
    check(all(b2 - a2 >= resend_s - 0.05 for a2, b2 in zip(times, times[1:])),
          f"copies closer than the resend interval {resend_s} s: {times}")


CASES = {"resend": case_resend, "typo": case_typo, "empty": case_empty, "usage": case_usage, "options": case_options, "offline": case_offline,
         "transports": case_transports}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--bin-dir", required=True)
    a = ap.parse_args()
    CASES[a.case](lambda tool: os.path.join(a.bin_dir, tool))
    print(f"{a.case}: PASSED")


if __name__ == "__main__":
    sys.exit(main())
