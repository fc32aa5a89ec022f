#!/usr/bin/env python3
"""Regenerate docs/planning.md and docs/planning/*.png: eigenaxis vs OPM vs TCOPM (python3 stdlib + gnuplot).

    python3 tools/docs/planning_report.py [--analyze build/bin/gnc-analyze] [--out docs/planning.md]
                                          [--sweep-step 5] [--plot-beta -75] [--plot-start-min 25] [--no-plots]

Every figure comes from `gnc-analyze ... --json` with the default model (deploy/config/iss.json):
  1. the comparison: `plan --algorithm eigenaxis|opm|tcopm` for +XVV -> -XVV and -XVV -> +XVV, 93 min from orbit
     noon at beta 0, and at the plot beta from --plot-start-min after orbit noon (default beta -75, +25 min: the
     documented case where every OPM optimum fails the SSV rate test and the TCOPM passes it) (propellant, ratio to eigenaxis, minimum sunlit 20-min average sun rate
     and maximum 16.7-deg cone dwell of the closed-loop flight, solve time, iterations);
  2. the beta table: `plan --algorithm tcopm` at every beta from -75 to 75 (step --sweep-step), which solves the
     OPM first and reports both (TCOPM/OPM ratio, the OPM's worst window);
  3. the seed's Figs 9-10: `beta-sweep` (the beta-0 plans' LVLH attitude history re-flown under each beta);
  4. plots in the spirit of the seed's Figs 6-8 from the `--trajectory-out` CSVs of the plot case: yaw/pitch/roll
     vs time, body-frame sun rate, forward 20-min average with the 1.67 deg/min line, eclipse shaded.
Run time on 2 shared cores: about 5-10 min (each plan is solved with all its starts; mesh checks are skipped).
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ALGS = ["eigenaxis", "opm", "tcopm"]
# One colour per algorithm in every plot (Okabe-Ito, readable by colour-blind readers). Explicit, because gnuplot
# otherwise colours curves by their position in each plot command, which the eclipse shading shifts.
ALG_COLOURS = {"eigenaxis": "#0072b2", "opm": "#d55e00", "tcopm": "#009e73"}
ECLIPSE_COLOUR, THRESHOLD_COLOUR = "#c8c8c8", "#cc0000"


def colour(alg):
    return "lc rgb '%s'" % ALG_COLOURS[alg]
DIRECTIONS = [("+XVV", "-XVV"), ("-XVV", "+XVV")]


CACHE = None  # --cache DIR: reuse earlier gnc-analyze answers (and CSVs) for identical arguments


def analyze(binary, *args):
    key = None
    if CACHE:
        import hashlib
        key = os.path.join(CACHE, hashlib.sha1(" ".join(a for a in args if not a.startswith(tempfile.gettempdir()))
                                                .encode()).hexdigest())
        if os.path.exists(key + ".json"):
            if "--trajectory-out" in args:
                shutil.copy(key + ".csv", args[args.index("--trajectory-out") + 1])
            with open(key + ".json") as f:
                return json.load(f)
    t = time.time()
    p = subprocess.run([binary, *args, "--json"], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("gnc-analyze %s failed (%d): %s" % (" ".join(args), p.returncode, p.stderr.strip()))
    sys.stderr.write("  %-90s %6.1f s\n" % (" ".join(args)[:90], time.time() - t))
    if key:
        with open(key + ".json", "w") as f:
            f.write(p.stdout)
        if "--trajectory-out" in args:
            shutil.copy(args[args.index("--trajectory-out") + 1], key + ".csv")
    return json.loads(p.stdout)


def plan(binary, alg, frm, to, beta, csv=None, start_min=0.0):
    """start_min: minutes after orbit noon (the synthetic-beta geometry has its orbit noon at t = 0, docs/design.md §7)."""
    start = "orbit-noon" if not start_min else "t=%g" % (start_min * 60.0)
    args = ["plan", "--algorithm", alg, "--from", frm, "--to", to, "--duration-min", "93", "--start", start,
            "--beta-deg", str(beta), "--no-mesh-check"]
    if csv:
        args += ["--trajectory-out", csv]
    return analyze(binary, *args)


def fmt(v, digits=3):
    return "-" if v is None else ("%.*f" % (digits, v))


# --- trajectory geometry (docs/design.md §4 conventions) -------------------------------------------------------------

def quat_to_dcm(w, x, y, z):  # Hamilton, R maps frame-I components to frame-B components (Eigen's toRotationMatrix)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def unit(a):
    n = math.sqrt(sum(c * c for c in a))
    return [c / n for c in a]


def matvec(m, v):
    return [sum(m[i][k] * v[k] for k in range(3)) for i in range(3)]


def read_trajectory(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        for line in f:
            c = dict(zip(header, (float(v) for v in line.strip().split(","))))
            rows.append(c)
    out = []
    t0 = rows[0]["t_s"]
    for c in rows:
        R_BI = quat_to_dcm(c["q_w"], c["q_x"], c["q_y"], c["q_z"])
        r = [c["r_x"], c["r_y"], c["r_z"]]
        v = [c["v_x"], c["v_y"], c["v_z"]]
        zl = unit([-a for a in r])
        yl = unit([-a for a in cross(r, v)])
        xl = cross(yl, zl)
        # R_B_L = R_B_I R_L_I^T, columns of R_L_I^T are the LVLH axes in ECI.
        R = [[sum(R_BI[i][k] * ax[k] for k in range(3)) for ax in (xl, yl, zl)] for i in range(3)]
        pitch = math.degrees(math.atan2(-R[0][2], math.hypot(R[0][0], R[0][1])))
        yaw = math.degrees(math.atan2(R[0][1], R[0][0]))
        roll = math.degrees(math.atan2(R[1][2], R[2][2]))
        s_B = matvec(R_BI, [c["sun_x"], c["sun_y"], c["sun_z"]])
        out.append({"t_min": (c["t_s"] - t0) / 60.0, "t_s": c["t_s"], "yaw": yaw, "pitch": pitch, "roll": roll,
                    "s_B": s_B, "sunlit": c["sunlit"] > 0.5})
    # angles unwrapped across ±180° so a yaw through 180° plots as one curve
    for name in ("yaw", "pitch", "roll"):
        for a, b in zip(out, out[1:]):
            d = b[name] - a[name]
            b[name] -= 360.0 * round(d / 360.0)
    # sample-to-sample body sun rate and the forward 20-min average (docs/design.md §6), defined on fully sunlit windows
    theta = [0.0]
    for a, b in zip(out, out[1:]):
        d = max(-1.0, min(1.0, sum(p * q for p, q in zip(a["s_B"], b["s_B"]))))
        ang = math.degrees(math.acos(d))
        a["rate"] = ang / ((b["t_s"] - a["t_s"]) / 60.0)
        theta.append(theta[-1] + ang)
    out[-1]["rate"] = out[-2]["rate"]
    n = len(out)
    j = 0
    for i in range(n):
        end = out[i]["t_s"] + 1200.0
        while j < n and out[j]["t_s"] < end:
            j += 1
        if j >= n:
            out[i]["avg"] = None
            continue
        ok = all(out[k]["sunlit"] for k in range(i, j + 1))
        # linear interpolation of the cumulative angle at the window end
        ta, tb = out[j - 1]["t_s"], out[j]["t_s"]
        th_end = theta[j - 1] + (theta[j] - theta[j - 1]) * (end - ta) / (tb - ta)
        out[i]["avg"] = (th_end - theta[i]) / 20.0 if ok else None
    return out


def write_dat(path, traj, every=10):
    with open(path, "w") as f:
        f.write("# t_min yaw pitch roll sun_rate_deg_per_min avg20_deg_per_min eclipse\n")
        for k, p in enumerate(traj):
            if k % every:
                continue
            f.write("%.4f %.4f %.4f %.4f %.5f %s %d\n" % (p["t_min"], p["yaw"], p["pitch"], p["roll"], p["rate"],
                                                         "NaN" if p["avg"] is None else "%.5f" % p["avg"],
                                                         0 if p["sunlit"] else 1))


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script, text=True, check=True)


def plots(outdir, dats, beta, title, start_min=0.0):
    """dats: {alg: path}. One PNG each for attitude angles, sun rate and 20-min average."""
    case = "beta %d deg, start %s" % (beta, "at orbit noon" if not start_min else "%g min after orbit noon" % start_min)
    ecl = ("'%s' using 1:($7*100) with filledcurves x1 fs solid 0.5 noborder lc rgb '%s' title 'eclipse'"
           % (dats["opm"], ECLIPSE_COLOUR))
    files = []
    common = ("set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,10'\nset grid\nset key outside right\n"
              "set xlabel 'time from maneuver start (min)'\nset xrange [0:93]\n")
    for angle in ("yaw", "pitch", "roll"):
        col = {"yaw": 2, "pitch": 3, "roll": 4}[angle]
        png = os.path.join(outdir, "%s_beta%d_%s.png" % (title, beta, angle))
        s = common + "set output '%s'\nset ylabel '%s (deg, LVLH 3-2-1)'\n" % (png, angle)
        s += "set title '%s angle, %s (seed Fig. 6-7 style)'\nset yrange [*:*]\n" % (angle, case)
        s += "plot " + ", ".join("'%s' using 1:%d with lines lw %d %s title '%s'" % (dats[a], col, 4 - i, colour(a), a)
                                 for i, a in enumerate(ALGS)) + "\n"
        gnuplot(s)
        files.append(png)
    png = os.path.join(outdir, "%s_beta%d_sun_rate.png" % (title, beta))
    s = common + "set output '%s'\nset ylabel 'body-frame sun rate (deg/min)'\nset yrange [0:12]\n" % png
    s += "set title 'sun rate in the body frame, %s (eclipse shaded)'\n" % case
    s += "plot " + ecl + ", " + ", ".join("'%s' using 1:5 with lines lw 1.5 %s title '%s'" % (dats[a], colour(a), a)
                                          for a in ALGS) + "\n"
    gnuplot(s)
    files.append(png)
    png = os.path.join(outdir, "%s_beta%d_avg20.png" % (title, beta))
    s = common + "set output '%s'\nset ylabel 'forward 20-min average sun rate (deg/min)'\nset yrange [0:8]\n" % png
    s += "set title 'forward 20-min average (fully sunlit windows only), %s; SSV below 1.67 deg/min'\n" % case
    s += ("plot " + ecl + ", " + THRESHOLD + ", " +
          ", ".join("'%s' using 1:6 with lines lw 2 %s title '%s'" % (dats[a], colour(a), a) for a in ALGS) + "\n")
    gnuplot(s)
    files.append(png)
    return files


THRESHOLD = "1.67 with lines dt 2 lw 2 lc rgb '%s' title '1.67 deg/min'" % THRESHOLD_COLOUR


def beta_table_script(dat):
    """The plans made at each beta: the OPM's and the TCOPM's worst window."""
    return ("set ylabel 'min sunlit 20-min average (deg/min)'\nset yrange [0:*]\n"
            "set title 'plans made at each beta: OPM vs TCOPM worst window (seed Fig. 9-10 style)'\n"
            "plot '%s' using 1:3 with linespoints lw 2 %s title 'opm (plan S integral)', "
            "'%s' using 1:2 with linespoints lw 2 %s title 'tcopm (closed-loop flight)', %s\n"
            % (dat, colour("opm"), dat, colour("tcopm"), THRESHOLD))


def reflown_script(dat):
    """The beta-0 plans re-flown under each beta."""
    return ("set ylabel 'min sunlit 20-min average (deg/min)'\nset yrange [0:*]\n"
            "set title 'beta-0 plans re-flown under each beta (LVLH attitude history kept)'\n"
            "plot " + ", ".join("'%s' using 1:%d with linespoints lw 2 %s title '%s'" % (dat, i + 2, colour(alg), alg)
                                for i, alg in enumerate(ALGS)) + ", " + THRESHOLD + "\n")


def sweep_plot(outdir, path_dat, png_name, ycol_title):
    png = os.path.join(outdir, png_name)
    s = ("set terminal pngcairo size 1000,560 noenhanced font 'DejaVu Sans,10'\nset grid\nset key outside right\n"
         "set output '%s'\nset xlabel 'beta (deg)'\nset xrange [-75:75]\n" % png)
    s += ycol_title
    gnuplot(s)
    return png


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--analyze", default=os.path.join(ROOT, "build", "bin", "gnc-analyze"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "planning.md"))
    ap.add_argument("--sweep-step", type=float, default=5.0)
    ap.add_argument("--plot-beta", type=int, default=-75)
    ap.add_argument("--plot-start-min", type=float, default=25.0,
                    help="start of the plot case, minutes after orbit noon (beta 0 always starts at noon)")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--cache", help="directory to keep gnc-analyze answers in and reuse them (re-runs after edits)")
    a = ap.parse_args()
    global CACHE
    if a.cache:
        os.makedirs(a.cache, exist_ok=True)
        CACHE = a.cache
    if not os.path.exists(a.analyze):
        sys.exit("no %s: build first (cmake --preset default && cmake --build --preset default)" % a.analyze)
    have_gnuplot = shutil.which("gnuplot") is not None and not a.no_plots
    outdir = os.path.join(os.path.dirname(os.path.abspath(a.out)), "planning")
    os.makedirs(outdir, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="gnc_planning_report_")
    t_start = time.time()

    sys.stderr.write("comparison runs\n")
    comparison = {}
    cases = [(0, 0.0)] + ([(a.plot_beta, a.plot_start_min)] if (a.plot_beta, a.plot_start_min) != (0, 0.0) else [])
    for beta, start_min in cases:
        for frm, to in DIRECTIONS:
            for alg in ALGS:
                csv = os.path.join(tmp, "%s_%s_%s_%d.csv" % (alg, frm[0], to[0], beta))
                comparison[(beta, frm, to, alg)] = (plan(a.analyze, alg, frm, to, beta, csv, start_min), csv)

    sys.stderr.write("beta table (TCOPM with its OPM at every beta)\n")
    betas = []
    b = -75.0
    while b <= 75.0 + 1e-9:
        betas.append(round(b, 6))
        b += a.sweep_step
    table = []
    for beta in betas:
        table.append((beta, plan(a.analyze, "tcopm", "+XVV", "-XVV", beta)))

    sys.stderr.write("re-flown sweeps (seed Figs 9-10)\n")
    reflown = {}
    for alg in ALGS:
        reflown[alg] = analyze(a.analyze, "beta-sweep", "--algorithm", alg, "--from", "+XVV", "--to", "-XVV",
                               "--beta-deg", "0", "--beta-min", "-75", "--beta-max", "75", "--step", "5")

    sys.stderr.write("Monte Carlo and closed-loop breakdown\n")
    mc = analyze(a.analyze, "montecarlo", "--algorithm", "opm", "--from", "+XVV", "--to", "-XVV", "--beta-deg", "0",
                 "--runs", "20", "--seed", "1")
    gap_bin = os.path.join(os.path.dirname(a.analyze), "planning_closed_loop_gap")
    gap = None
    if os.path.exists(gap_bin):
        gap = subprocess.run([gap_bin, "opm", "0", "93"], capture_output=True, text=True, check=True).stdout

    pngs = []
    if have_gnuplot:
        for frm, to in DIRECTIONS:
            dats = {}
            for alg in ALGS:
                _, csv = comparison[(a.plot_beta, frm, to, alg)]
                dat = os.path.join(tmp, "%s_%s%s.dat" % (alg, frm[0], to[0]))
                write_dat(dat, read_trajectory(csv))
                dats[alg] = dat
            title = "pxvv_to_mxvv" if frm == "+XVV" else "mxvv_to_pxvv"
            pngs += plots(outdir, dats, a.plot_beta, title, a.plot_start_min)
        # beta table plot
        dat = os.path.join(tmp, "beta_table.dat")
        with open(dat, "w") as f:
            for beta, j in table:
                th = j.get("thermal", {})
                opm_avg = th.get("opm_min_window_angle_deg")
                tc_min = j.get("min_sunlit_avg_rate_deg_per_min")
                f.write("%g %s %s %.4f\n" % (beta, "NaN" if tc_min is None else "%.4f" % tc_min,
                                             "NaN" if opm_avg is None or th.get("windows", 0) == 0
                                             else "%.4f" % (opm_avg / 20.0), th.get("ratio_to_opm", float("nan"))))
        pngs.append(sweep_plot(outdir, dat, "beta_table_rate.png", beta_table_script(dat)))
        dat2 = os.path.join(tmp, "reflown.dat")
        with open(dat2, "w") as f:
            rows = zip(*[reflown[alg]["betas"] for alg in ALGS])
            for r in rows:
                f.write("%g %s\n" % (r[0]["beta_deg"], " ".join(
                    "NaN" if x["min_sunlit_avg_rate_deg_per_min"] is None else "%.4f" % x["min_sunlit_avg_rate_deg_per_min"]
                    for x in r)))
        pngs.append(sweep_plot(outdir, dat2, "reflown_beta_sweep.png", reflown_script(dat2)))

    # --- markdown -------------------------------------------------------------------------------------------
    L = []
    L.append("# OPM and TCOPM vs eigenaxis (generated)\n")
    L.append("Generated by `python3 tools/docs/planning_report.py` (%s, %.0f s on this machine) from `gnc-analyze` "
             "with the default model of `deploy/config/iss.json` (public, illustrative values: docs/design.md §5). All "
             "maneuvers last 93 min and start at orbit noon of the synthetic-beta geometry (docs/design.md §7), default "
             "envelope (nadir tilt <= 45 deg, rate relative to LVLH <= 0.2 deg/s), 93 Hermite-Simpson segments, "
             "TCOPM threshold 33.4 + 1 deg per fully sunlit 20-min window. Propellant is the planned L1 cost (the "
             "eigenaxis: its inverse-dynamics prediction); the SSV columns are from the closed-loop flight through "
             "the actuator simulator's core (PWM, 40 ms minimum on-time, 10 Hz). Solve times are wall clock on 2 "
             "shared cores and include all starts (and, for the TCOPM, its OPM and continuation).\n"
             % (time.strftime("%Y-%m-%d"), time.time() - t_start))
    if CACHE:
        L.append("(This run reused gnc-analyze answers from `--cache`; solve times are those of the runs that made them, "
                 "on 2 cores shared with other builds at load 5-9.)\n")
    for beta, start_min in cases:
        L.append("\n## Comparison at beta = %d deg, start %s\n" % (
            beta, "at orbit noon" if not start_min else "%g min after orbit noon" % start_min))
        if start_min:
            L.append("The plot case. At |beta| > beta* = 69.9 deg the whole orbit is sunlit, so no eclipse can hide a slow "
                     "sun (in an LVLH hold it moves at n cos(beta), about 1.0 deg/min at 75 deg); from orbit noon one of "
                     "the two mirror OPM paths still meets 1.67 deg/min, %g min later neither does (the test "
                     "`Tcopm.EveryOpmOptimumFailsTheRateTestWhereTheTcopmPassesWithEveryWindowMet` checks every OPM "
                     "optimum), and the TCOPM passes.\n" % start_min)
        L.append("| maneuver | algorithm | propellant kg | ratio to eigenaxis | flown kg | min sunlit 20-min avg deg/min | "
                 "rate SSV | max cone dwell min | dwell SSV | solve s | iterations |")
        L.append("|---|---|---|---|---|---|---|---|---|---|---|")
        for frm, to in DIRECTIONS:
            for alg in ALGS:
                j, _ = comparison[(beta, frm, to, alg)]
                L.append("| %s -> %s | %s | %.3f | %.3f | %.3f | %s | %s | %.1f | %s | %.2f | %d |" % (
                    frm, to, alg, j["propellant_kg"], j["ratio_to_eigenaxis"], j["closed_loop"]["propellant_kg"],
                    fmt(j.get("min_sunlit_avg_rate_deg_per_min")), "yes" if j["rate_ssv"] else "no",
                    j["max_cone_dwell_min"], "yes" if j["dwell_ssv"] else "no", j["solve_time_s"], j["iterations"]))
    L.append("\n## TCOPM vs OPM at every beta (+XVV -> -XVV, plans made at that beta)\n")
    L.append("Step %g deg. `OPM worst window` is the OPM's smallest sun angle over a fully sunlit 20-min window "
             "(plan interpolant) divided by 20 min; the constraint is active where it is below 1.72 deg/min "
             "(33.4 + 1 deg margin). `TCOPM min avg` is the closed-loop flight's minimum (docs/design.md §6 sample test).\n"
             % a.sweep_step)
    L.append("| beta deg | sunlit windows | OPM kg | OPM worst window deg/min | TCOPM kg | TCOPM/OPM | TCOPM min avg deg/min | "
             "rate SSV | max dwell min | solve s | iterations |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|")
    active = []
    for beta, j in table:
        th = j.get("thermal", {})
        w = th.get("windows", 0)
        opm_w = th.get("opm_min_window_angle_deg") if w else None
        ratio = th.get("ratio_to_opm")
        if w and opm_w is not None and opm_w < th.get("threshold_deg", 34.4) - 1e-6:
            active.append((beta, ratio))
        L.append("| %g | %d | %.3f | %s | %.3f | %.3f | %s | %s | %.1f | %.2f | %d |" % (
            beta, w, th.get("opm_propellant_kg", float("nan")), fmt(None if opm_w is None else opm_w / 20.0),
            j["propellant_kg"], ratio if ratio is not None else float("nan"),
            fmt(j.get("min_sunlit_avg_rate_deg_per_min")), "yes" if j["rate_ssv"] else "no", j["max_cone_dwell_min"],
            j["solve_time_s"], j["iterations"]))
    if active:
        worst = max(active, key=lambda x: x[1])
        L.append("\nConstraint active at %d of %d betas (%s); TCOPM/OPM there: max %.3f (beta %g), mean %.3f. "
                 "Issue 5 target: <= 1.12 (seed 10.8/9.7 = 1.11).\n" % (
                     len(active), len(table), ", ".join("%g" % b for b, _ in active), worst[1], worst[0],
                     sum(r for _, r in active) / len(active)))
    else:
        L.append("\nThe OPM already meets every window at every beta here: the constraint is nowhere active.\n")
    L.append("\n## beta-0 plans re-flown under each beta (seed Figs 9-10)\n")
    L.append("`gnc-analyze beta-sweep --algorithm A --from +XVV --to -XVV --beta-deg 0`: the plan's LVLH attitude "
             "history under each beta's sun (minimum sunlit 20-min average, deg/min; `-`: no fully sunlit window; * "
             "rate SSV).\n")
    L.append("| beta deg | " + " | ".join(ALGS) + " |")
    L.append("|---" * (len(ALGS) + 1) + "|")
    for r in zip(*[reflown[alg]["betas"] for alg in ALGS]):
        L.append("| %g | " % r[0]["beta_deg"] + " | ".join(
            fmt(x["min_sunlit_avg_rate_deg_per_min"]) + (" *" if x["rate_ssv"] else "") for x in r) + " |")
    L.append("\n## Closed loop vs plan\n")
    L.append("The planned figure is the L1 cost of the transcription; the flown figure counts the actuator "
             "simulator's thruster on-times (PWM inside each 0.1 s cycle, 40 ms minimum on-time, feed-forward + PD). "
             "Breakdown for the OPM +XVV -> -XVV at beta 0 (`build/bin/planning_closed_loop_gap opm 0 93`: `ff` = "
             "ideal L1 of the streamed feed-forward, `cmd` = of the saturated controller demand before the PWM, `fb` = "
             "of demand minus feed-forward; with a 40 ms minimum on-time most of the demand is below the minimum pulse "
             "and is not fired, so `cmd` is not a propellant there):\n")
    if gap:
        L.append("```\n" + gap.rstrip() + "\n```\n")
    L.append("Until commit 8eb4116 the NLP could put impulses on collocation nodes (u = 1, 0, 0) whose quadratic "
             "interpolant swings to the opposite sign inside the segment: Simpson's rule counted 1.162 kg while the "
             "streamed control (and the cubic state that follows it) integrated to 1.554 kg, and the flight burnt "
             "1.87 kg. The NLP now keeps the interpolants of u+ and u- non-negative (4 u_mid >= u_k + u_k+1), so "
             "the cost is the streamed control's own L1 (1.175 kg planned = 1.175 kg streamed). What is left between "
             "plan and flight is the minimum on-time (compare the `t_min 0` row) and feedback on the open-loop "
             "instability; neither is hidden by tuning.\n")
    st = mc["statistics"]
    L.append("\n## Monte Carlo (`gnc-analyze montecarlo --algorithm opm --runs 20 --seed 1`, beta 0)\n")
    L.append("Plan on the nominal model (%.3f kg; nominal flight %.3f kg), flown with a dispersed truth: inertia "
             "elements +-5 %% (physical), initial attitude <= 1 deg, rate +-0.01 deg/s per axis, density x0.5-x2 "
             "(no effect with the default r_cp = 0).\n" % (mc["planned_propellant_kg"], mc["nominal"]["propellant_kg"]))
    L.append("| metric | mean | std | min | p05 | p50 | p95 | max |")
    L.append("|---|---|---|---|---|---|---|---|")
    for key, name, d in (("propellant_kg", "propellant kg", 3), ("final_attitude_error_deg", "final attitude error deg", 3),
                         ("max_tracking_error_deg", "max tracking error deg", 3),
                         ("min_sunlit_avg_rate_deg_per_min", "min sunlit 20-min avg deg/min", 3),
                         ("max_cone_dwell_min", "max cone dwell min", 2)):
        x = st[key]
        L.append("| %s | %s |" % (name, " | ".join(fmt(x[k], d) for k in ("mean", "std", "min", "p05", "p50", "p95", "max"))))
    L.append("\nRate SSV in %d/%d runs, dwell SSV in %d/%d runs.\n" % (mc["rate_ssv_runs"], mc["runs"],
                                                                      mc["dwell_ssv_runs"], mc["runs"]))
    if pngs:
        L.append("\n## Plots (beta = %d deg, start %g min after orbit noon: the thermal constraint is active)\n"
                 % (a.plot_beta, a.plot_start_min))
        for p in pngs:
            L.append("![%s](planning/%s)\n" % (os.path.basename(p)[:-4], os.path.basename(p)))
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")
    shutil.rmtree(tmp)
    sys.stderr.write("wrote %s and %d plots in %.0f s\n" % (a.out, len(pngs), time.time() - t_start))


if __name__ == "__main__":
    main()
