#!/usr/bin/env python3
"""gnc-analyze's batch analyses spread over MPI ranks (`--mpi`, docs/deployment.md), on the bad day too:

  montecarlo_opm        `mpirun -np 3 ... montecarlo --mpi` of an OPM plan gives the same runs and statistics, to
                        the last bit, as the threaded run with the same seed (rank 0 solves; the others fly its
                        broadcast solution)
  montecarlo_eigenaxis  the same for the eigenaxis maneuver (every rank builds the closed form itself), with 2 ranks
  beta_sweep            `beta-sweep --mpi` on 3 ranks gives the serial sweep's rows
  rank_killed           a rank SIGKILLed mid-job: mpirun ends the job, non-zero, naming the rank, with no rank left
  rank_failed           a failure on rank 0 alone (a plan that does not converge) ends the whole job with exit 2
                        and the reason, while the other ranks wait for rank 0's plan

Usage: test_mpi.py CASE --analyze PATH --mpirun PATH      Standard library only.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

# Run as root in CI; oversubscribed on a 2-core machine; shared memory between ranks of one host. Single-copy
# (CMA) transfers need ptrace rights a container may lack, and the records are small: off.
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_btl_vader_single_copy_mechanism": "none", "OMPI_MCA_rmaps_base_oversubscribe": "1"}
# Keys that say how the job ran, not what it found.
HOW_IT_RAN = {"wall_time_s", "solve_time_s", "mpi_ranks"}
OPM = ["--algorithm", "opm", "--nodes", "24"]


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


def run(argv, timeout_s=400):
    """Runs argv in its own process group, killed with all its children on timeout."""
    env = dict(os.environ, **MPI_ENV)
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
                         start_new_session=True, stdin=subprocess.DEVNULL)
    try:
        out, err = p.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        raise AssertionError(f"{' '.join(argv)} still running after {timeout_s} s (a hang):\n{err[-3000:]}")
    return p.returncode, out, err


def mpirun(a, ranks):
    return [a.mpirun, "-np", str(ranks), "--bind-to", "none", "--mca", "btl", "self,vader", a.analyze]


def result_of(rc, out, err, what):
    check(rc == 0, f"{what}: exit {rc}:\n{err[-3000:]}")
    return {k: v for k, v in json.loads(out).items() if k not in HOW_IT_RAN}


def same_montecarlo(a, plan_args, ranks):
    args = ["--json", "montecarlo", *plan_args, "--runs", "7", "--seed", "20261224"]
    t0 = time.monotonic()
    threaded = result_of(*run([a.analyze, *args, "--threads", "2"]), "threaded run")
    t1 = time.monotonic()
    rc, out, err = run([*mpirun(a, ranks), *args, "--mpi"])
    t2 = time.monotonic()
    ranked = result_of(rc, out, err, f"{ranks}-rank run")
    print(f"threaded (2 threads) {t1 - t0:.1f} s, {ranks} ranks {t2 - t1:.1f} s; "
          f"propellant p50 {threaded['statistics']['propellant_kg']['p50']!r} kg")
    check(json.loads(out)["mpi_ranks"] == ranks, f"the JSON says {json.loads(out)['mpi_ranks']} ranks")
    progress = [line for line in err.splitlines() if "runs," in line]
    check(progress and progress[-1].startswith("montecarlo: 7/7 runs"), f"rank 0 did not report the last run: {progress}")
    check(len([line for line in err.splitlines() if "dispersed runs" in line]) == 1 and
          len([line for line in err.splitlines() if line.startswith("montecarlo: 7/7")]) == 1,
          f"progress is not rank 0's alone:\n{err}")
    check(len(threaded["per_run"]) == 7, "the threaded run did not give 7 runs")
    for t, r in zip(threaded["per_run"], ranked["per_run"]):
        check(t == r, f"run {t['run']} differs:\n threaded {t}\n ranks    {r}")
    check(threaded == ranked, "the statistics differ: " +
          str({k: (threaded[k], ranked.get(k)) for k in threaded if threaded[k] != ranked.get(k)}))


def case_montecarlo_opm(a):
    same_montecarlo(a, OPM, 3)


def case_montecarlo_eigenaxis(a):
    same_montecarlo(a, ["--algorithm", "eigenaxis", "--duration-min", "30"], 2)


def case_beta_sweep(a):
    args = ["--json", "beta-sweep", *OPM, "--beta-min", "-75", "--beta-max", "75", "--step", "7.5"]
    serial = result_of(*run([a.analyze, *args]), "serial sweep")
    ranked = result_of(*run([*mpirun(a, 3), *args, "--mpi"]), "3-rank sweep")
    check(len(serial["betas"]) == 21, f"{len(serial['betas'])} betas, expected 21")
    check(serial == ranked, "the sweeps differ:\n" + "\n".join(
        f" {s}\n {r}" for s, r in zip(serial["betas"], ranked["betas"]) if s != r))
    print(f"21 betas identical; min 20-min average at beta -75: {serial['betas'][0]['min_sunlit_avg_rate_deg_per_min']}")


def ranks_of(mpirun_pid):
    """{rank: pid} of the gnc-analyze processes under mpirun."""
    found = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                stat = f.read()
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = dict(kv.split(b"=", 1) for kv in f.read().split(b"\0") if b"=" in kv)
        except OSError:
            continue
        ppid = int(stat.rsplit(")", 1)[1].split()[1])
        if "gnc-analyze" in stat and b"OMPI_COMM_WORLD_RANK" in env and (ppid == mpirun_pid or ppid in found.values()):
            found[int(env[b"OMPI_COMM_WORLD_RANK"])] = int(pid)
    return found


def cpu_s(pid):
    """User + system CPU seconds of a live process, 0 once it is gone."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def case_rank_killed(a):
    argv = [*mpirun(a, 3), "montecarlo", "--algorithm", "eigenaxis", "--runs", "3000", "--seed", "5", "--mpi"]
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=dict(os.environ, **MPI_ENV), start_new_session=True, stdin=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        ranks = {}
        while time.monotonic() < deadline and len(ranks) < 3:
            ranks = ranks_of(p.pid)
            time.sleep(0.2)
        check(len(ranks) == 3, f"found ranks {ranks} under mpirun")
        # Killed only once every rank is flying runs (past MPI_Init and the plan): a kill during start-up is
        # another failure, reported by mpirun in other words. A rank at work accumulates CPU time; one in MPI_Init
        # on a cold page cache barely does.
        while time.monotonic() < deadline and min(cpu_s(pid) for pid in ranks.values()) < 1.0:
            time.sleep(0.2)
        check(min(cpu_s(pid) for pid in ranks.values()) >= 1.0, "the ranks never got to work")
        check(p.poll() is None, f"mpirun ended before the kill (exit {p.returncode})")
        os.kill(ranks[1], signal.SIGKILL)
        t_kill = time.monotonic()
        try:
            out, err = p.communicate(timeout=60)
        except subprocess.TimeoutExpired:
            raise AssertionError("mpirun still running 60 s after rank 1 was killed (a hang)")
        took = time.monotonic() - t_kill
        print(f"mpirun exit {p.returncode} {took:.1f} s after rank 1 was SIGKILLed")
        print("\n".join(line for line in err.splitlines() if line.strip())[-1500:])
        check(p.returncode != 0, "mpirun exited 0 although a rank was killed")
        check("rank 1" in err and ("signal 9" in err or "Killed" in err), f"mpirun did not name the rank and signal:\n{err}")
        check(out == "", f"a result was printed from an incomplete job: {out[:300]!r}")
        left = [pid for pid in ranks.values() if os.path.exists(f"/proc/{pid}") and
                open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()[0] != "Z"]
        check(not left, f"ranks still running after mpirun ended: {left}")
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def case_rank_failed(a):
    # A 180-deg yaw in 2 min is beyond the jets: rank 0's solve is infeasible; the other ranks wait for its solution.
    argv = [*mpirun(a, 3), "montecarlo", "--algorithm", "opm", "--nodes", "8", "--duration-min", "2", "--runs", "5",
            "--mpi"]
    t0 = time.monotonic()
    rc, out, err = run(argv, timeout_s=300)
    print(f"exit {rc} after {time.monotonic() - t0:.1f} s")
    print("\n".join(line for line in err.splitlines() if "gnc-analyze" in line))
    check(rc == 2, f"exit {rc}, expected 2 (bad input: the plan did not converge):\n{err[-3000:]}")
    check("gnc-analyze: rank 0 of 3: error: plan did not converge" in err, f"the reason is not on stderr:\n{err[-3000:]}")
    check(out == "", f"a result was printed: {out[:300]!r}")


CASES = {name[len("case_"):]: f for name, f in globals().items() if name.startswith("case_")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--analyze", required=True)
    ap.add_argument("--mpirun", required=True)
    a = ap.parse_args()
    CASES[a.case](a)
    print(f"{a.case}: PASSED")


if __name__ == "__main__":
    sys.exit(main())
