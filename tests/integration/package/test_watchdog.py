#!/usr/bin/env python3
"""The services' side of the installed units' systemd protocol (deploy/systemd/iss-gnc@.service: Type=notify,
WatchdogSec=; common/runtime/systemd_notify.hpp), with this test in systemd's place: it binds the notification socket
($NOTIFY_SOCKET) and sets $WATCHDOG_USEC as systemd does for a unit, runs a real gnc-thermal-monitor on a private
domain, and reads what the service sends:
  - READY=1 once it runs its loop; WATCHDOG=1 at least every half interval, which is what systemd requires;
  - SIGSTOP: the pings stop (systemd would kill it after WatchdogSec); SIGCONT: they resume;
  - a hung logic loop (GNC_FAULT_INJECTION=hang-on-sigusr2, SIGUSR2) while the process and its DDS threads live on:
    the pings stop -- the hang the watchdog is there to catch;
  - without $WATCHDOG_USEC (a unit without WatchdogSec=): READY=1 and no ping;
  - SIGTERM: STOPPING=1 and exit 0.

Run by ctest: test_watchdog.py --bin-dir DIR --domain N      Standard library only.
"""
import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "support"))
import dds_shm  # noqa: E402  (tests/integration/support)

WATCHDOG_S = 4.0          # the unit's WatchdogSec here: pings are due every 1 s (a quarter), at most 2 s apart
SILENCE_S = 2 * WATCHDOG_S


def log(msg):
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", flush=True)


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


class FakeSystemd:
    """The notification socket of one unit, and the service it runs."""

    def __init__(self, args, tmp, name, watchdog=True, fault_injection=False):
        self.path = os.path.join(tmp, f"notify-{name}")
        self.sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
        self.sock.bind(self.path)
        env = {k: v for k, v in os.environ.items() if k not in ("WATCHDOG_USEC", "WATCHDOG_PID", "NOTIFY_SOCKET")}
        env["NOTIFY_SOCKET"] = self.path
        if watchdog:
            env["WATCHDOG_USEC"] = str(int(WATCHDOG_S * 1e6))
        if fault_injection:
            env["GNC_FAULT_INJECTION"] = "hang-on-sigusr2"
        self.log_path = os.path.join(tmp, f"{name}.log")
        with open(self.log_path, "wb") as out:
            self.proc = subprocess.Popen([os.path.join(args.bin_dir, "gnc-thermal-monitor"), "--domain", str(args.domain),
                                          "--state-dir", os.path.join(tmp, f"state-{name}")],
                                         env=env, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT)

    def __enter__(self):
        self.wait_for("READY=1", 30)
        return self

    def __exit__(self, *exc):
        self.close()

    def messages(self, duration_s):
        """(arrival time, message) of everything the service sends within duration_s."""
        got, deadline = [], time.monotonic() + duration_s
        while (left := deadline - time.monotonic()) > 0:
            self.sock.settimeout(left)
            try:
                data = self.sock.recv(4096)
            except socket.timeout:
                break
            got.append((time.monotonic(), data.decode(errors="replace").strip()))
        return got

    def wait_for(self, message, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            for _, m in self.messages(min(1.0, deadline - time.monotonic())):
                if message in m.split("\n"):
                    return
            check(self.proc.poll() is None, f"the service exited ({self.proc.returncode}) before {message}:\n{self.tail()}")
        raise AssertionError(f"no {message} within {timeout_s} s:\n{self.tail()}")

    def pings(self, duration_s):
        t0 = time.monotonic()
        times = [t for t, m in self.messages(duration_s) if "WATCHDOG=1" in m.split("\n")]
        gaps = [b - a for a, b in zip([t0] + times, times + [time.monotonic()])]
        return times, max(gaps)

    def stop_cleanly(self):
        """SIGTERM, as systemd stops a unit: STOPPING=1, then exit 0."""
        self.proc.send_signal(signal.SIGTERM)
        self.wait_for("STOPPING=1", 10)
        rc = self.proc.wait(10)
        check(rc == 0, f"exit {rc} after SIGTERM, expected 0")

    def tail(self):
        with open(self.log_path, errors="replace") as f:
            return "\n".join(f.read().splitlines()[-15:])

    def close(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.sock.close()


def run(args, tmp):
    with FakeSystemd(args, tmp, "watchdog") as unit:
        times, worst = unit.pings(5.0)
        log(f"READY=1; {len(times)} WATCHDOG=1 in 5 s, longest gap {worst:.2f} s (due every {WATCHDOG_S / 4:.1f} s)")
        check(worst <= WATCHDOG_S / 2, f"a gap of {worst:.2f} s between pings: systemd wants one per {WATCHDOG_S / 2} s")
        unit.proc.send_signal(signal.SIGSTOP)
        times, _ = unit.pings(SILENCE_S)
        check(not times, f"{len(times)} pings from a stopped process")
        unit.proc.send_signal(signal.SIGCONT)
        times, worst = unit.pings(4.0)
        check(times and worst <= WATCHDOG_S / 2, f"after SIGCONT: {len(times)} pings, longest gap {worst:.2f} s")
        log(f"SIGSTOP: no ping in {SILENCE_S:.0f} s; SIGCONT: pinging again")
        unit.stop_cleanly()
        log("SIGTERM: STOPPING=1, exit 0")

    with FakeSystemd(args, tmp, "hung", fault_injection=True) as hung:
        check(hung.pings(3.0)[0], "no ping before the hang")
        hung.proc.send_signal(signal.SIGUSR2)
        times = [t for t, m in hung.messages(SILENCE_S) if "WATCHDOG=1" in m.split("\n")]
        # A ping already on its way when the loop hung may still arrive in the first moment.
        late = [t for t in times if t > times[0] + 0.5] if times else []
        alive = hung.proc.poll() is None
        check(not late and alive, f"hung loop: {len(times)} pings in {SILENCE_S:.0f} s, process {'alive' if alive else 'gone'}")
        log(f"hung logic loop (process alive): no ping in {SILENCE_S:.0f} s: systemd's watchdog fires")

    with FakeSystemd(args, tmp, "no-watchdog", watchdog=False) as plain:
        check(not plain.pings(3.0)[0], "pings without $WATCHDOG_USEC")
        plain.stop_cleanly()
        log("without WatchdogSec: READY=1, no ping, STOPPING=1")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain", type=int, required=True)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="gnc-watchdog-test-")
    ok = False
    try:
        run(args, tmp)
        ok = True
    finally:
        dds_shm.sweep_domain(args.domain)
        if ok:
            shutil.rmtree(tmp, ignore_errors=True)
        else:
            log(f"FAILED; logs kept in {tmp}")
    log("PASSED")


if __name__ == "__main__":
    sys.exit(main())
