#!/usr/bin/env python3
"""gnc-rendezvous-planner killed with requests in hand (docs/architecture.md, "Fault model").

The planner runs with --state-dir on a private domain, secured. Each kill is a kill -9 of the planner alone, caught
while a request computes (its sandboxed child exists):
1. two requests at once (one computing, one queued), kill -9, restart on the same state directory: both are
   answered OK after the restart, each with the F gnc-analyze gives for the same case (same core, 1e-9 relative);
2. a third restart answers nothing again: answered requests are not held any more;
3. a request whose computation is killed three times is answered FAILED at the next start, with the reason, and
   the planner goes on serving (a request after it is answered OK).
The heavy case is ATV case 2 with its search at a 0.8-deg grid: ~3 s of CPU here, long enough to be caught computing.
Usage: test_rendezvous_restart.py --planner EXE --ground EXE --analyze EXE --data DIR --domain N
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from planner_replies import children_of, reply


class Planner:
    """One planner process on the test's state directory; its log is collected into `logs`."""

    def __init__(self, a, state_dir, logs):
        self.logs = logs
        self.p = subprocess.Popen([a.planner, "--domain", str(a.domain), "--state-dir", state_dir],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                  start_new_session=True)

    def wait_computing(self, timeout_s=30):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if children_of(self.p.pid):
                return True
            if self.p.poll() is not None:
                return False
            time.sleep(0.02)
        return False

    def kill9(self):
        os.kill(self.p.pid, signal.SIGKILL)   # the planner alone: its computation must die with it
        self.close()

    def stop(self):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGTERM)
            try:
                self.p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass
        self.close()

    def close(self):
        try:
            os.killpg(self.p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.p.wait()
        self.logs.append(self.p.stdout.read())
        self.p.stdout.close()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--planner", required=True)
    ap.add_argument("--ground", required=True)
    ap.add_argument("--analyze", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--domain", type=int, default=118)
    a = ap.parse_args()
    failures = []
    tmp = tempfile.mkdtemp(prefix="gnc-rdv-restart-")
    state_dir = os.path.join(tmp, "state")
    os.makedirs(state_dir)
    with open(os.path.join(a.data, "atv_case2_coplanar.json")) as f:
        case2 = json.load(f)
    heavy = {k: v for k, v in case2.items() if k not in ("optimum", "propagation", "split")}
    heavy["search"] = dict(case2["search"], grid_step_deg=0.8)
    heavy_path = os.path.join(tmp, "heavy.json")
    with open(heavy_path, "w") as f:
        json.dump(heavy, f)
    ground = [a.ground, "rendezvous", "--domain", str(a.domain), "--timeout-s", "150", "--json", "--case", heavy_path]
    logs = []
    planner = None
    asks = []
    try:
        cli = subprocess.run([a.analyze, "rendezvous", "--case", heavy_path, "--json"], capture_output=True, text=True,
                             timeout=120)
        f_cli = json.loads(cli.stdout)["total_dv_mps"]

        # 1. one computing, one queued: kill -9, restart, both answered
        planner = Planner(a, state_dir, logs)
        for rid in ("held-1", "held-2"):
            asks.append(subprocess.Popen(ground + ["--id", rid], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                         text=True))
            time.sleep(0.2)
        if not planner.wait_computing():
            failures.append("the first request never started computing")
        time.sleep(0.3)   # the second request reaches the queue
        planner.kill9()
        t_kill = time.monotonic()
        planner = Planner(a, state_dir, logs)
        for rid, ask in zip(("held-1", "held-2"), asks):
            out, err = ask.communicate(timeout=200)
            r = reply(out)
            print(f"{rid} after kill -9 + restart: exit {ask.returncode}, {r.get('status')}, F {r.get('total_dv_mps')} "
                  f"m/s (CLI {f_cli:.9f}), answered {time.monotonic() - t_kill:.1f} s after the kill")
            if ask.returncode != 0 or r.get("status") != "OK":
                failures.append(f"{rid} was not answered OK after the restart: {out} {err}")
            elif abs(r["total_dv_mps"] - f_cli) > 1e-9 * f_cli:
                failures.append(f"{rid}: F {r['total_dv_mps']} after the restart != CLI F {f_cli}")
        asks = []

        # 2. a restart with nothing in hand recomputes nothing
        planner.stop()
        planner = Planner(a, state_dir, logs)
        time.sleep(3.0)
        if children_of(planner.p.pid):
            failures.append("the planner computes again after a restart with every request answered")
        planner.stop()
        resumed = [l for l in logs[-1].splitlines() if "resumed" in l]
        if resumed:
            failures.append(f"answered requests resumed again: {resumed}")
        planner = Planner(a, state_dir, logs)

        # 3. killed three times while computing the same request: FAILED at the next start, then served again
        asks.append(subprocess.Popen(ground + ["--id", "poison"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True))
        for k in range(3):
            if not planner.wait_computing():
                failures.append(f"the request did not compute before kill {k + 1}")
                break
            time.sleep(0.2)   # the start is checkpointed by the logic thread
            planner.kill9()
            planner = Planner(a, state_dir, logs)
        out, err = asks[0].communicate(timeout=200)
        rc = asks[0].returncode
        asks = []
        r = reply(out)
        print(f"killed 3 times while computing: exit {rc}, {r.get('status')}: {r.get('reason')}")
        if r.get("status") != "FAILED" or "restarted 3 times" not in r.get("reason", ""):
            failures.append(f"the thrice-killed request was not answered FAILED with the reason: {out} {err}")
        p = subprocess.run(ground + ["--id", "after-poison"], capture_output=True, text=True, timeout=200)
        if reply(p.stdout).get("status") != "OK":
            failures.append(f"the planner did not serve a request after giving one up: {p.stdout} {p.stderr}")
    finally:
        for ask in asks:
            ask.kill()
            ask.wait()
        if planner:
            planner.stop()
        shutil.rmtree(tmp, ignore_errors=True)
    text = "\n".join(logs)
    print("planner logs (resumes and answers):\n" + "\n".join(
        l for l in text.splitlines() if "resumed" in l or ": OK" in l or "FAILED" in l or "checkpoint" in l))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
