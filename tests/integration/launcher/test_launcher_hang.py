#!/usr/bin/env python3
"""Hang detection of deploy/gnc-launch against fake services and a fake liveliness monitor (fake_monitor.py): a
SIGSTOPped service reported LOST is SIGKILLed and restarted; the monitor itself restarted.

Usage: test_launcher_hang.py CASE   (cases: see CASES at the bottom; the harness: launcher_box.py).
"""
import os
import re
import signal
import sys
import time

from launcher_box import check, Box, write_graph, alive, HERE, run_cases


def hang_graph(box, startup_timeout_s=6, with_pid=False):
    """Fake services under their own executable names (the monitor names services by executable), a fake
    monitor turning their heartbeats into liveliness events (with the process's pid if with_pid), lease 1 s,
    lost_grace_s 1 s."""
    bin_dir = os.path.join(box.tmp, "bin")
    os.makedirs(bin_dir)
    for exe, target in (("fake-a", "fake_service.py"), ("fake-slow", "fake_service.py"),
                        ("fake-mute", "fake_service.py"), ("fake-monitor", "fake_monitor.py")):
        os.symlink(os.path.join(HERE, target), os.path.join(bin_dir, exe))
    beats = ["--heartbeat-dir", "{log_dir}/heartbeats", "--period", "0.1"]
    graph = write_graph(box, {
        "monitor": {"executable": "fake-monitor",
                    "args": ["--heartbeat-dir", "{log_dir}/heartbeats", "--lease-s", "1"] + ["--with-pid"] * with_pid,
                    "lost_grace_s": 1.0, "startup_timeout_s": startup_timeout_s, "stale_lost_s": 2.0},
        "services": [
            {"name": "a", "executable": "fake-a", "args": ["--name", "a", *beats],
             "restart": {"backoff_initial_s": 0.2, "backoff_max_s": 0.2}},   # restarted before its lease ends
            {"name": "slow", "executable": "fake-slow", "args": ["--name", "slow", *beats, "--alive-after", "3"]},
            {"name": "mute", "executable": "fake-mute", "args": ["--name", "mute", *beats, "--alive-after", "1e9"],
             "restart": {"max_restarts": 1}},
        ]})
    return graph, bin_dir


def sigstop_and_expect_restart(run, pid, restart):
    """SIGSTOP service a: reported lost one lease (1 s) later, SIGKILLed lost_grace_s (1 s) after that and
    restarted at once: a new pid within lease + lost_grace_s + 2 s."""
    t0 = time.monotonic()
    os.kill(pid, signal.SIGSTOP)
    new = run.wait_for("a new pid of a", lambda: run.pids().get("a") not in (None, pid) and run.pids()["a"], 10)
    took = time.monotonic() - t0
    check(took <= 1 + 1 + 2, f"the stopped a was restarted {took:.1f} s after SIGSTOP (limit 4 s)")
    run.wait_line(rf"^\[launcher\] +a hung: liveliness lost for 1\.\d s; sending SIGKILL to process group {pid}$")
    run.wait_line(rf"^\[launcher\] +a killed \(hung: liveliness lost for 1\.\d s\); restarting at once "
                  rf"\(restart {restart}\)$")
    out_s = float(run.wait_line(rf"^\[launcher\] +a restarted \(restart {restart}, cause: hung: liveliness lost for "
                                rf"1\.\d s\): (\d+\.\d\d) s after the fault$").group(1))
    check(1 <= out_s < 3, f"a was out {out_s} s from the loss report, expected lost_grace_s (1 s) and no backoff")
    run.wait_for("the stopped a to be gone", lambda: not alive(pid), 5)
    return new


def case_hang():
    """A SIGSTOPped service reported lost is SIGKILLed and restarted within lost_grace_s + 2 s; a service slow
    to start is left alone; one never reported alive is killed after startup_timeout_s (bounded by
    max_restarts); the liveliness loss of a crashed service's predecessor does not kill its successor."""
    with Box("hang") as box:
        graph, bin_dir = hang_graph(box)
        run = box.launch(graph=graph, bin_dir=bin_dir)
        pids = run.wait_up("a", "slow", "mute")
        run.wait_line(r"^\[launcher\] +a alive \(\d+\.\d s after its start\)$")
        run.wait_line(r"^\[launcher\] +slow alive \([3-9]\.\d s after its start\)$")   # 3 s > lost_grace_s
        second = sigstop_and_expect_restart(run, pids["a"], 1)

        run.wait_for("the restarted a reported alive", lambda: run.output().count("[launcher] a alive (") == 2)
        os.kill(second, signal.SIGKILL)   # a crash: its heartbeat goes stale one lease later, after the restart
        run.wait_line(r"^\[launcher\] +a exited \(signal 9\); restarting in 0\.2 s \(restart 2\)$")
        # the predecessor's loss comes one lease after the crash: before or after the new a is reported alive
        run.wait_line(r"^\[launcher\] +a: liveliness lost (\d\.\d s after its previous process ended: taken to be "
                      r"about that process|before this process was reported alive: taken to be about its previous "
                      r"process) \(ignored\)$", timeout=10)

        run.wait_line(r"^\[launcher\] +mute hung: not reported alive within 6 s of its start; sending SIGKILL",
                      timeout=15)
        run.wait_line(r"^\[launcher\] +mute exited \(SIGKILLed, hung: not reported alive within 6 s of its start\); "
                      r"not restarting \(max_restarts 1 reached\)$", timeout=15)
        out = run.output()
        check(run.log("slow").count("slow up ") == 1 and "slow hung" not in out, "the slow starter was killed")
        check(out.count("a hung") == 1, "a was killed again after its crash restart:\n" + out)
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        box.assert_nothing_left(pids=pids.values(), pgids=set(pids.values()))


def case_monitor_restart():
    """The monitor is restarted when it dies, and the new one detects hangs again; events carrying a pid apply
    to that process only (a crashed predecessor's loss is ignored without any time window)."""
    with Box("monitor-restart") as box:
        graph, bin_dir = hang_graph(box, startup_timeout_s=None, with_pid=True)
        run = box.launch(graph=graph, bin_dir=bin_dir)
        pids = run.wait_up("a", "slow", "mute")
        first = int(run.wait_line(r"^\[launcher\] +monitor started \(pid (\d+)\)").group(1))
        run.wait_line(r"^\[launcher\] +a alive ")
        os.kill(first, signal.SIGKILL)
        run.wait_line(r"^\[launcher\] +monitor exited \(signal 9\); restarting in 0\.5 s \(restart 1\); "
                      r"no hang detection meanwhile$")
        m = run.wait_line(r"^\[launcher\] +monitor started \(pid (\d+)\).*\n\[launcher\] +monitor restarted "
                          r"\(restart 1, cause: signal 9\): \d+\.\d\d s after the fault$")
        check(int(m.group(1)) != first and not alive(first), "the monitor was not replaced")
        check(re.search(r"^\[monitor\] +fake monitor up", run.output(), re.M), "monitor output not on the console")
        check(re.search(r"^fake monitor up pid=\d+$", run.log("monitor"), re.M), "monitor output not in monitor.log")
        time.sleep(0.5)   # the new monitor has seen a alive
        second = sigstop_and_expect_restart(run, pids["a"], 1)
        run.wait_for("the restarted a reported alive", lambda: run.output().count("[launcher] a alive (") == 2)
        os.kill(second, signal.SIGKILL)   # its loss, one lease later, names its own pid: not the successor's
        run.wait_line(r"^\[launcher\] +a restarted \(restart 2, cause: signal 9\)")
        run.wait_line(r"^\[monitor\] +.*\"alive\": false, \"pid\": %d\}$" % second)
        time.sleep(0.3)
        out = run.output()
        check(out.count("a liveliness lost;") == 1 and "(ignored)" not in out,
              "a loss report for another pid was applied to a:\n" + out)
        check("mute hung" not in out, "startup_timeout_s null must never kill")
        run.signal(signal.SIGTERM)
        check(run.wait() == 0, f"exit code {run.proc.returncode}, expected 0")
        check(re.search(r"^\[launcher\] +monitor stopped \(", run.output(), re.M), "the monitor was not stopped")
        box.assert_nothing_left(pids=[*pids.values(), first], pgids=set(pids.values()))


CASES = {name[len("case_"):]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(run_cases(CASES, "test_launcher_hang.py"))
