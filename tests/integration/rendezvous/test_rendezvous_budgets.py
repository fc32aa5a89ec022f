#!/usr/bin/env python3
"""gnc-rendezvous-planner under requests that would run away (docs/security.md, "Rendezvous requests").

The planner runs with --max-request-cpu-s 3 --max-queued-requests 2 on a private domain, secured:
1. a case whose search windows ask for 3.3 M grid points (100 windows of 46 revolutions at 0.5 deg) is REJECTED
   at once with the budget in the reason -- no grid is built;
2. a heavy search (ATV case 2 at a 0.526-deg grid: ~1.2e8 combinations, ~10 s of CPU here) is FAILED with the
   CPU-time cap in the reason, within a few seconds;
3. three heavy requests at once: the third finds one computing and one queued and is REJECTED "busy";
4. SIGTERM while a heavy request computes: the planner exits 0 within 5 s and leaves no computation behind;
   a request sent after the busy/failed ones (case 2 as given) is still answered OK before that;
5. kill -9 of a planner while a heavy request computes: the computation dies with it (within 2 s) instead of
   running on to its CPU-time cap as an orphan.
Usage: test_rendezvous_budgets.py --planner EXE --ground EXE --data DIR --domain N
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

from planner_replies import children_of, reply


def case_file(tmp, name, case):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        json.dump(case, f)
    return path


def running(pids):
    """The pids still running (a zombie waiting for its reaper has stopped computing)."""
    out = []
    for k in pids:
        try:
            with open(f"/proc/{k}/stat") as f:
                if f.read().rsplit(")", 1)[1].split()[0] != "Z":
                    out.append(k)
        except OSError:
            pass
    return out


def wait_computing(planner, timeout_s=20):
    deadline = time.monotonic() + timeout_s
    while not children_of(planner.pid) and time.monotonic() < deadline:
        time.sleep(0.05)
    return children_of(planner.pid)


def start_planner(a):
    return subprocess.Popen([a.planner, "--domain", str(a.domain), "--max-request-cpu-s", "3",
                             "--max-queued-requests", "2"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, start_new_session=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--planner", required=True)
    ap.add_argument("--ground", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--domain", type=int, default=94)
    a = ap.parse_args()
    failures = []
    with open(os.path.join(a.data, "atv_case2_coplanar.json")) as f:
        case2 = json.load(f)
    tmp = tempfile.mkdtemp(prefix="gnc-rdv-budgets-")
    # 100 windows of 46 revolutions x 721 points (0.5 deg): 3.3 M points, within the 16-KB request
    huge = {k: v for k, v in case2.items() if k not in ("seed", "optimum", "propagation", "split")}
    huge["search"] = {"grid_step_deg": 0.5, "windows": [
        {"rev_first": 1, "rev_last": 46, "u_from_deg": 0, "u_to_deg": 360, "components": "T"}] * 100}
    heavy = {k: v for k, v in case2.items() if k not in ("optimum", "propagation", "split")}
    heavy["search"] = dict(case2["search"], grid_step_deg=0.526)
    huge_path, heavy_path = case_file(tmp, "huge.json", huge), case_file(tmp, "heavy.json", heavy)
    ok_path = os.path.join(a.data, "atv_case2_coplanar.json")
    ground = [a.ground, "rendezvous", "--domain", str(a.domain), "--timeout-s", "60", "--json"]

    planner = start_planner(a)
    try:
        # 1. the point budget
        t0 = time.monotonic()
        p = subprocess.run(ground + ["--case", huge_path], capture_output=True, text=True, timeout=90)
        r = reply(p.stdout)
        print(f"3.3 M points: exit {p.returncode} in {time.monotonic() - t0:.1f} s: {r.get('status')}: {r.get('reason')}")
        if p.returncode != 1 or r.get("status") != "REJECTED" or "budget" not in r.get("reason", ""):
            failures.append(f"the point budget did not reject the huge case: {p.stdout} {p.stderr}")
        # 2. the CPU-time cap
        t0 = time.monotonic()
        p = subprocess.run(ground + ["--case", heavy_path], capture_output=True, text=True, timeout=90)
        r = reply(p.stdout)
        wall = time.monotonic() - t0
        print(f"heavy search: exit {p.returncode} in {wall:.1f} s: {r.get('status')}: {r.get('reason')}")
        if r.get("status") != "FAILED" or "CPU-time cap" not in r.get("reason", "") or wall > 30:
            failures.append(f"the CPU-time cap did not stop the heavy search: {p.stdout} {p.stderr}")
        # 3. the bounded queue
        procs = []
        for i in range(3):
            procs.append(subprocess.Popen(ground + ["--case", heavy_path, "--id", f"heavy-{i}"], stdout=subprocess.PIPE,
                                          stderr=subprocess.PIPE, text=True))
            time.sleep(0.1)
        replies = [reply(q.communicate(timeout=120)[0]) for q in procs]
        verdicts = [(r.get("status"), r.get("reason", "")[:60]) for r in replies]
        print(f"three at once: {verdicts}")
        if sum(1 for s, why in verdicts if s == "REJECTED" and why.startswith("busy")) < 1:
            failures.append(f"no request was refused as busy with 2 allowed: {verdicts}")
        p = subprocess.run(ground + ["--case", ok_path], capture_output=True, text=True, timeout=120)
        if reply(p.stdout).get("status") != "OK":
            failures.append(f"case 2 not answered OK after the refused ones: {p.stdout} {p.stderr}")
        # 4. cancel on shutdown
        q = subprocess.Popen(ground + ["--case", heavy_path, "--id", "cancelled"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        kids = wait_computing(planner)
        if not kids:
            failures.append("the heavy request never started computing")
        planner.send_signal(signal.SIGTERM)
        t0 = time.monotonic()
        try:
            rc = planner.wait(timeout=5)
            print(f"SIGTERM while computing: exit {rc} after {time.monotonic() - t0:.2f} s; computation pid(s) {kids}")
            if rc != 0:
                failures.append(f"the planner exited {rc} on SIGTERM")
        except subprocess.TimeoutExpired:
            failures.append("the planner did not stop within 5 s of SIGTERM while computing")
        if running(kids):
            failures.append(f"computations left running after shutdown: {running(kids)}")
        q.kill()
        q.wait()
        # 5. kill -9: the computation must not outlive its planner (it would hold a core until its CPU cap)
        print("first planner log (tail):\n" + "\n".join(planner.stdout.read().splitlines()[-15:]))
        planner.stdout.close()
        planner = start_planner(a)
        q = subprocess.Popen(ground + ["--case", heavy_path, "--id", "orphaned"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        kids = wait_computing(planner)
        if not kids:
            failures.append("the heavy request to the second planner never started computing")
        os.kill(planner.pid, signal.SIGKILL)   # the planner alone, not its process group
        planner.wait()
        t0 = time.monotonic()
        while running(kids) and time.monotonic() - t0 < 2.0:
            time.sleep(0.02)
        print(f"kill -9 while computing: computation pid(s) {kids} still running after "
              f"{time.monotonic() - t0:.2f} s: {running(kids)}")
        if running(kids):
            failures.append(f"computations outlived their kill -9'd planner: {running(kids)}")
        q.kill()
        q.wait()
    finally:
        try:
            os.killpg(planner.pid, signal.SIGKILL)   # the planner and anything it left in its group
        except ProcessLookupError:
            pass
        planner.wait()
        log = planner.stdout.read() if planner.stdout else ""
        print("planner log (tail):\n" + "\n".join(log.splitlines()[-15:]))
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
