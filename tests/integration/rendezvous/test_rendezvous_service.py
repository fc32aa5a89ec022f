#!/usr/bin/env python3
"""gnc-rendezvous-planner end to end: gnc-ground rendezvous against gnc-analyze rendezvous (python3 stdlib).

Starts the planner on a private domain, plans ATV case 2 (coplanar) with --optimal through the bus, checks
F <= 197.5 m/s and that it equals the CLI's F to 1e-9 relative (same core), then sends a malformed case and
expects REJECTED with a reason while the planner stays alive. Always stops the planner it started.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time


def run(cmd, timeout):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--planner", required=True)
    ap.add_argument("--ground", required=True)
    ap.add_argument("--analyze", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--profiles", required=True)
    ap.add_argument("--domain", type=int, default=93)
    a = ap.parse_args()

    env = dict(os.environ, GNC_DDS_PROFILES=a.profiles)
    os.environ.update(env)
    case2 = os.path.join(a.data, "atv_case2_coplanar.json")
    ground = [a.ground, "rendezvous", "--domain", str(a.domain), "--timeout-s", "120"]
    failures = []

    planner = subprocess.Popen([a.planner, "--domain", str(a.domain)], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, env=env)
    try:
        # 1. Through the service vs the CLI, watching system/health while the worker computes.
        t0 = time.monotonic()
        req = subprocess.Popen(ground + ["--case", case2, "--optimal", "--json"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env=env)
        _, hout, _ = run([a.ground, "echo", "system/health", "--domain", str(a.domain), "--json",
                          "--count", "3", "--duration-s", "60"], 90)
        out, err = req.communicate(timeout=180)
        rc = req.returncode
        wall = time.monotonic() - t0
        health = [json.loads(line) for line in hout.splitlines() if line.startswith("{")]
        mine = [h for h in health if h.get("service") == "gnc-rendezvous-planner"]
        busy = [h for h in mine if str(h.get("detail", "")).startswith("computing")]
        print(f"system/health during the request: {len(mine)} planner samples, {len(busy)} 'computing'")
        if not mine:
            failures.append("no system/health from the planner while it computed")
        if rc != 0:
            failures.append(f"ground rendezvous case 2: exit {rc}: {err.strip()} {out.strip()}")
        else:
            svc = json.loads(out.strip().splitlines()[-1])
            rc2, out2, err2 = run([a.analyze, "rendezvous", "--case", case2, "--optimal", "--json"], 180)
            if rc2 != 0:
                failures.append(f"gnc-analyze case 2: exit {rc2}: {err2.strip()}")
            else:
                cli = json.loads(out2)
                f_svc, f_cli = svc["total_dv_mps"], cli["total_dv_mps"]
                print(f"case 2 optimum: service F {f_svc:.9f} m/s ({svc.get('compute_s', 0):.3f} s compute, "
                      f"{wall:.2f} s wall), CLI F {f_cli:.9f} m/s")
                if not f_svc <= 197.5:
                    failures.append(f"case 2 optimum F {f_svc} > 197.5 m/s")
                if abs(f_svc - f_cli) > 1e-9 * abs(f_cli):
                    failures.append(f"service F {f_svc} != CLI F {f_cli}")
                # Validation by propagation of every strategy (reference, base, optimum), same as the CLI.
                props = {q["strategy"]: q["miss_distance_m"] for q in svc.get("propagations", [])}
                cli_props = {q["strategy"]: q["miss_distance_m"] for q in cli.get("propagations", [])}
                print(f"open-loop miss (km): " + ", ".join(f"{k} {v / 1e3:.3f}" for k, v in props.items()))
                if set(props) != {"reference", "search", "optimal"} or props != cli_props:
                    failures.append(f"propagations: service {props} vs CLI {cli_props}")
                # The finite burns of the chosen strategy: the same core, so the same figures to the last bit.
                fb_svc, fb_cli = svc.get("finite_burns"), cli.get("finite_burns")
                if fb_svc is None or fb_svc != fb_cli:
                    failures.append(f"finite_burns: service {fb_svc} vs CLI {fb_cli}")
                else:
                    print(f"finite burns: {len(fb_svc['burns'])} burns, loss {fb_svc['loss_mps']:.3f} m/s, longest "
                          f"{fb_svc['longest_burn_s']:.0f} s (service = CLI)")
                if svc.get("status") != "OK" or svc.get("method") != "optimal":
                    failures.append(f"unexpected status/method: {svc.get('status')} {svc.get('method')}")

        # 1b. The options gnc-analyze has, through the service: the same JSON blocks as the CLI with the same options.
        case1 = os.path.join(a.data, "atv_case1_coplanar.json")
        for opts, blocks in ((["--split", "0.5", "--split-form", "11", "--alpha-sweep", "4"],
                              ("split", "alpha_sweep", "maneuvers", "finite_burns")),
                             (["--retarget"], ("finite_burns", "maneuvers")),
                             (["--optimal", "--min-alt-km", "-1"], ("optimum", "maneuvers", "propagation"))):
            rc, out, err = run(ground + ["--case", case1, *opts, "--json"], 180)
            rc2, out2, err2 = run([a.analyze, "rendezvous", "--case", case1, *opts, "--json"], 180)
            if rc != 0 or rc2 != 0:
                failures.append(f"case 1 {' '.join(opts)}: service exit {rc} ({err.strip()}), CLI exit {rc2} "
                                f"({err2.strip()})")
                continue
            svc, cli = json.loads(out.strip().splitlines()[-1]), json.loads(out2)
            differ = [b for b in blocks if svc.get(b) is None or svc.get(b) != cli.get(b)]
            print(f"case 1 {' '.join(opts)}: F {svc['total_dv_mps']:.6f} m/s, blocks {', '.join(blocks)} "
                  f"{'differ: ' + str(differ) if differ else 'equal to the CLI'}")
            if differ:
                failures.append(f"case 1 {' '.join(opts)}: {differ} differ from the CLI")
            if "--retarget" in opts:
                rt = (svc.get("finite_burns") or {}).get("retargeted") or {}
                print(f"case 1 re-targeted through the service: miss {rt.get('miss_distance_m')} m, relative speed "
                      f"{rt.get('relative_speed_mps')} m/s (open loop: "
                      f"{svc['finite_burns']['flown_corrected']['miss_distance_m'] / 1e3:.1f} km)")
                if not rt or rt["miss_distance_m"] > 1000.0 or rt["relative_speed_mps"] > 1.0:
                    failures.append(f"case 1 re-targeted through the service misses the goal: {rt}")
        if not (svc.get("optimum") or {}).get("min_altitude_km") is None:
            failures.append(f"--min-alt-km -1 through the service kept a floor: {svc.get('optimum')}")
        # A split form that does not fit the case: REJECTED with the reason.
        rc, out, err = run(ground + ["--case", case1, "--split", "0.5", "--split-form", "16", "--json"], 60)
        reply = json.loads(out.strip().splitlines()[-1]) if out.strip() else {}
        print(f"form 16 on a coplanar case: exit {rc}, {reply.get('status')}: {reply.get('reason')}")
        if rc != 1 or reply.get("status") != "REJECTED" or "split-form" not in str(reply.get("reason")):
            failures.append(f"form 16 on a coplanar case: expected REJECTED naming --split-form, got {rc}: {out} {err}")

        # 2. A malformed case: REJECTED with a reason, exit 1, the planner still alive.
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as bad:
            bad.write('{"name": "broken", "orbit": ')
        try:
            rc, out, err = run(ground + ["--case", bad.name, "--json"], 60)
        finally:
            os.unlink(bad.name)
        reply = json.loads(out.strip().splitlines()[-1]) if out.strip() else {}
        print(f"malformed case: exit {rc}, {reply.get('status')}: {reply.get('reason')}")
        if rc != 1 or reply.get("status") != "REJECTED" or not reply.get("reason"):
            failures.append(f"malformed case: expected REJECTED with a reason (exit 1), got exit {rc}: {out} {err}")
        # A bad field (valid JSON).
        with open(case2) as f:
            case = json.load(f)
        case["B"] = [1.0, 2.0]
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as bad:
            json.dump(case, bad)
        try:
            rc, out, err = run(ground + ["--case", bad.name], 60)
        finally:
            os.unlink(bad.name)
        print(f"bad field: exit {rc}: {out.strip().splitlines()[-1] if out.strip() else err.strip()}")
        if rc != 1 or "REJECTED" not in out:
            failures.append(f"bad field: expected REJECTED (exit 1), got exit {rc}: {out} {err}")
        # An unreadable file: exit 2, one line.
        rc, out, err = run(ground + ["--case", "/nonexistent/case.json"], 30)
        if rc != 2 or len(err.strip().splitlines()) != 1:
            failures.append(f"unreadable file: expected exit 2 and one line, got {rc}: {err}")
        if planner.poll() is not None:
            failures.append(f"the planner died (exit {planner.returncode})")
        else:
            # Still answering after the bad requests.
            rc, out, err = run(ground + ["--case", case2, "--json"], 120)
            if rc != 0:
                failures.append(f"planner not answering after bad requests: exit {rc}: {err}")
    finally:
        if planner.poll() is None:
            planner.send_signal(signal.SIGTERM)
            try:
                planner.wait(timeout=10)
            except subprocess.TimeoutExpired:
                planner.kill()
                planner.wait()
                failures.append("the planner did not stop on SIGTERM within 10 s")
            else:
                if planner.returncode != 0:
                    failures.append(f"the planner exited {planner.returncode} on SIGTERM")
        log = planner.stdout.read() if planner.stdout else ""
        print("planner log:\n" + log)
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
