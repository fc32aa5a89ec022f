#!/usr/bin/env python3
"""Monte Carlo throughput of gnc-analyze, side by side in one run: threads against MPI ranks, same plan, same seed.

For each variant it runs `gnc-analyze --json montecarlo` and reports runs per second of flying (the wall time minus
the plan's solve, which rank 0 does once either way), and checks that every variant found the same statistics.

Usage: nice python3 bench/montecarlo/mc_throughput.py [--bin-dir build/bin] [--runs 60] [--algorithm eigenaxis]
           [--variants threads:1,threads:2,ranks:1,ranks:2,ranks:3]
Needs mpirun (Open MPI). As root it sets Open MPI's run-as-root variables itself.
"""
import argparse
import json
import os
import subprocess
import sys

MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_btl_vader_single_copy_mechanism": "none", "OMPI_MCA_rmaps_base_oversubscribe": "1"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", default="build/bin")
    ap.add_argument("--runs", type=int, default=60)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--algorithm", default="eigenaxis")
    ap.add_argument("--variants", default="threads:1,threads:2,ranks:1,ranks:2,ranks:3")
    a = ap.parse_args()
    analyze = os.path.join(a.bin_dir, "gnc-analyze")
    args = ["--json", "montecarlo", "--algorithm", a.algorithm, "--runs", str(a.runs), "--seed", str(a.seed)]
    env = dict(os.environ, **MPI_ENV)
    reference = None
    print(f"{'variant':<10} {'wall s':>8} {'plan s':>8} {'runs/s':>8}")
    for variant in a.variants.split(","):
        kind, n = variant.split(":")
        if kind == "threads":
            argv = [analyze, *args, "--threads", n]
        else:
            argv = ["mpirun", "-np", n, "--bind-to", "none", "--mca", "btl", "self,vader", analyze, *args, "--mpi"]
        p = subprocess.run(argv, capture_output=True, text=True, env=env)
        if p.returncode != 0:
            sys.exit(f"{variant}: exit {p.returncode}\n{p.stderr[-2000:]}")
        out = json.loads(p.stdout)
        flying_s = out["wall_time_s"] - out["solve_time_s"]
        print(f"{variant:<10} {out['wall_time_s']:8.2f} {out['solve_time_s']:8.2f} {a.runs / flying_s:8.2f}")
        if reference is None:
            reference = out["statistics"]
        elif out["statistics"] != reference:
            sys.exit(f"{variant}: statistics differ from the first variant's")
    print(f"all variants: identical statistics ({a.runs} runs, seed {a.seed})")


if __name__ == "__main__":
    main()
