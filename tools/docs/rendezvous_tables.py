#!/usr/bin/env python3
"""Regenerate docs/rendezvous.md: seed 002's Tables 1-7 against gnc-analyze rendezvous (python3 stdlib).

    python3 tools/docs/rendezvous_tables.py [--analyze build/bin/gnc-analyze] [--out docs/rendezvous.md]
                                            [--no-plots]

Every figure comes from `gnc-analyze rendezvous ... --json` on tests/data/rendezvous/atv_case*.json (the seed's
printed tables are the cases' `seed` blocks). "Ours at the seed's points" solves the case's points (the case
with its `search` block removed) with kappa = 0 and with the case's kappa (fitted to the reference strategy).
With gnuplot on the PATH, one PNG per case of the alpha sweep goes to docs/rendezvous/ (--no-plots: none).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASES = [
    ("atv_case1_coplanar", "Case 1 (coplanar, ISS 350 km)", "table1_reference", [("table2_split_alpha_0_5", None)]),
    ("atv_case2_coplanar", "Case 2 (coplanar)", "table3_reference", [("table4_split_alpha_0_5", None)]),
    ("atv_case3_noncoplanar", "Case 3 (non-coplanar)", "table5_reference",
     [("table6_split_form16_alpha_0_5", "16"), ("table7_split_form15_alpha_0_5", "15")]),
]


def analyze(binary, case_path, *args):
    cmd = [binary, "rendezvous", "--case", case_path, "--json", *args]
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"rendezvous_tables: {' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")
    out = json.loads(p.stdout)
    out["_wall_s"] = time.monotonic() - t0
    return out


def burn(r):
    return (r["T_mps"] ** 2 + r.get("N_mps", 0.0) ** 2 + r.get("W_mps", 0.0) ** 2) ** 0.5


def table_name(key):
    word = key.split("_")[0]
    return "Table " + word[len("table"):]


def f3(x):
    return f"{x:.3f}"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---:" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def compare_rows(seed_rows, ours_zero, ours_fit, lateral):
    rows = []
    for i, s in enumerate(seed_rows):
        z = ours_zero[i] if i < len(ours_zero) else None
        f = ours_fit[i] if i < len(ours_fit) else None
        row = [s["rev"], s["u_deg"], f3(s["phi_rad"]), f3(s["T_mps"])]
        row += [f3(z["T_mps"]) if z else "", f3(f["T_mps"]) if f else ""]
        if lateral:
            row += [f3(s.get("W_mps", 0.0)), f3(z["W_mps"]) if z else "", f3(f["W_mps"]) if f else ""]
        rows.append(row)
    return rows


def plot_sweep(name, sweep, out_png):
    data = "\n".join(f"{p['alpha']} {p['first_part_mps']} {p['second_part_mps']} {p['total_dv_mps']}"
                     for p in sweep["points"])
    with tempfile.NamedTemporaryFile("w", suffix=".dat", delete=False) as d:
        d.write(data + "\n")
    script = f"""set terminal pngcairo size 720,420 noenhanced
set output '{out_png}'
set title '{name}: alpha sweep (form {sweep['form']})'
set xlabel 'alpha'
set ylabel 'm/s'
set key outside right
set grid
plot '{d.name}' u 1:2 w lp t 'first part', '' u 1:3 w lp t 'second part', '' u 1:4 w lp lw 2 t 'F'
"""
    try:
        p = subprocess.run(["gnuplot"], input=script, capture_output=True, text=True)
        if p.returncode != 0:  # no cairo: fall back to the plain png terminal
            p = subprocess.run(["gnuplot"], input=script.replace("pngcairo", "png"), capture_output=True, text=True)
        return p.returncode == 0
    finally:
        os.unlink(d.name)


def finite_row(name, r):
    """One strategy's finite-burn figures (its JSON's finite_burns block)."""
    f = r["finite_burns"]
    if "error" in f:
        return [name, str(len(r["maneuvers"])), "", "", "", "", "", f"not flown: {f['error']}", "", ""]
    first = f["burns"][0]
    miss = lambda key: f"{f[key]['miss_distance_m'] / 1e3:.3f}" if key in f else ""
    solved = "yes" if f["solved"] else f"no: {f3(f['residual']['max_abs_mps'])} m/s left"
    return [name, str(len(f["burns"])), f"{first['duration_s']:.0f}", f"{first['arc_deg']:.1f}",
            f"{f['longest_burn_s']:.0f}", f3(f["total_dv_mps"]), f3(f["loss_mps"]), solved, miss("flown_impulsive"),
            miss("flown_corrected")]


def finite_burn_section(fit, splits, opt, floor_txt, motive):
    """Per case: the 4-impulse strategy, its split and the optimum as finite burns; one row of the cross-case
    motive table."""
    v = fit["finite_burns"]["vehicle"]
    rows = [finite_row("4 impulses at the seed's points", fit)]
    rows.append([f"optimum, uncapped, {floor_txt}"] + finite_row("", opt)[1:])
    split = splits[0][3] if splits else None
    if split is not None:
        rows.append([f"split α = 0.5, form {split['split']['form']}"] + finite_row("", split)[1:])
        longest = split["finite_burns"]["longest_burn_s"]
        first = fit["finite_burns"]["burns"][0]
        period_min = first["duration_s"] * 360.0 / first["arc_deg"] / 60.0
        motive.append([fit["case"], f"{period_min:.1f}", f"{first['duration_s']:.0f}",
                       f"{first['duration_s'] / 60.0 / period_min:.2f}", f"{longest:.0f}",
                       f3(fit["finite_burns"]["loss_mps"]), f3(split["finite_burns"]["loss_mps"])])
    return [f"### Finite burns (κ fitted; vehicle {v['mass_kg']:.0f} kg, {v['thrust_n']:.0f} N, Isp {v['isp_s']:.0f} s)",
            "", "How the burns are flown and what the columns mean: the last section.", "",
            table(["strategy", "burns", "first burn (s)", "first arc (deg)", "longest burn (s)", "F finite (m/s)",
                   "loss (m/s)", "solved", "open-loop miss, stretched (km)", "open-loop miss, corrected (km)"], rows), ""]


def retarget_row(title, label, predictor, r):
    """One re-targeted flight (the finite_burns block's `retargeted`) against its open-loop flight."""
    f = r["finite_burns"]
    if "retargeted" not in f:
        return [title, label, predictor, f"{f['flown_corrected']['miss_distance_m'] / 1e3:.1f}",
                f"not flown: {f.get('retarget_error', f.get('error', ''))}", "", "", "", "", ""]
    q = f["retargeted"]
    miss = q["miss_distance_m"]
    return [title, label, predictor, f"{f['flown_corrected']['miss_distance_m'] / 1e3:.1f}",
            f"{miss:.3f}" if miss < 1e3 else f"{miss / 1e3:.1f} km", f"{q['relative_speed_mps']:.4f}",
            f3(q["planned_dv_mps"]), f3(q["total_dv_mps"]), f"{q['dv_increase_percent']:+.2f}",
            f"{r['_wall_s']:.2f}"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--analyze", default=os.path.join(ROOT, "build", "bin", "gnc-analyze"))
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "rendezvous.md"))
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args()
    plots = not a.no_plots and shutil.which("gnuplot") is not None
    png_dir = os.path.join(os.path.dirname(a.out), "rendezvous")

    md = ["# Rendezvous strategies: seed 002 against gnc-analyze rendezvous", "",
          "Generated by `python3 tools/docs/rendezvous_tables.py` (it runs `build/bin/gnc-analyze rendezvous ... --json`",
          "on `tests/data/rendezvous/atv_case*.json`; do not edit by hand). Model and corrections: docs/design.md §10,",
          "case format: docs/rendezvous-case-format.md.", "",
          "- *seed*: the seed's printed table (its `seed` block in the case file).",
          "- *κ = 0*: our solve at the seed's application points with Kuzmak's Keplerian model.",
          "- *κ fitted*: the same with the J2 factor κ fitted to the seed's reference strategy (one scalar per case).",
          "- *residual*: the largest row of A X − B of the seed's printed strategy (m/s): how far the printed table",
          "  is from satisfying the equations with that κ.", ""]
    summary = []
    motive = []
    retarget_rows = []
    for stem, title, ref_key, split_keys in CASES:
        src = os.path.join(ROOT, "tests", "data", "rendezvous", stem + ".json")
        with open(src) as f:
            case = json.load(f)
        printed = case["seed"]["printed"]
        lateral = case.get("mode") == "noncoplanar"
        pts_case = dict(case)
        pts_case.pop("search", None)
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as t:
            json.dump(pts_case, t)
        try:
            zero = analyze(a.analyze, t.name, "--kappa", "zero")
            fit = analyze(a.analyze, t.name)
            splits = []
            for key, form in split_keys:
                extra = ["--split-form", form] if form else []
                splits.append((key, form, analyze(a.analyze, t.name, "--kappa", "zero", "--split", "0.5", *extra),
                               analyze(a.analyze, t.name, "--split", "0.5", *extra)))
            sweep = analyze(a.analyze, t.name, "--split", "0.5", "--alpha-sweep", "10")["alpha_sweep"]
            split_extra = ["--split-form", split_keys[0][1]] if split_keys and split_keys[0][1] else []
            for label, extra in (("4 impulses at the seed's points", []),
                                 (f"split α = 0.5{', form ' + split_keys[0][1] if split_extra else ''}",
                                  ["--split", "0.5", *split_extra])):
                for predictor in ("flown", "linear"):
                    rt = analyze(a.analyze, t.name, *extra, "--retarget", predictor)
                    retarget_rows.append(retarget_row(title, label, predictor, rt))
        finally:
            os.unlink(t.name)
        search = analyze(a.analyze, src)
        opt = analyze(a.analyze, src, "--optimal")
        opt_free = analyze(a.analyze, src, "--optimal", "--min-alt-km", "-1")
        floor_km = opt["optimum"]["min_altitude_km"]
        floor_txt = f"floor {floor_km:g} km" if floor_km is not None else "no altitude floor"
        k0, kf = zero["kappa"], fit["kappa"]

        md += [f"## {title}", "", f"`{os.path.relpath(src, ROOT)}`: {case.get('name', stem)}", "",
               f"κ fitted = {kf:.6g} (κ = 0 for Kuzmak's model). Lower bound {f3(fit['lower_bound']['total_mps'])} m/s "
               f"(Δa {f3(fit['lower_bound']['delta_a_mps'])}, e-vector {f3(fit['lower_bound']['eccentricity_mps'])}, "
               f"plane {f3(fit['lower_bound']['out_of_plane_mps'])}).", ""]
        ref = printed[ref_key]
        hdr = ["rev", "u (deg)", "φ (rad)", "T seed", "T κ = 0", "T κ fitted"]
        if lateral:
            hdr += ["W seed", "W κ = 0", "W κ fitted"]
        md += [f"### {table_name(ref_key)}: reference strategy (m/s)", "",
               table(hdr, compare_rows(ref["rows"], zero["maneuvers"], fit["maneuvers"], lateral)), "",
               table(["", "seed", "κ = 0", "κ fitted"],
                     [["F (m/s)", f3(ref["total_dv_mps"]), f3(zero["total_dv_mps"]), f3(fit["total_dv_mps"])],
                      ["residual of the seed's strategy (m/s)", "",
                       f3(zero["reference"]["residual"]["max_abs_mps"]),
                       f3(fit["reference"]["residual"]["max_abs_mps"])],
                      ["our equation residual (relative)", "", f"{zero['residual']['relative']:.1e}",
                       f"{fit['residual']['relative']:.1e}"]]), ""]
        for key, form, sz, sf in splits:
            seed_split = printed[key]
            md += [f"### {table_name(key)}: split of the first burn, α = 0.5, form "
                   f"{sf['split']['form']} (m/s)", "",
                   table(hdr, compare_rows(seed_split["rows"], sz["maneuvers"], sf["maneuvers"], lateral)), "",
                   table(["", "seed", "κ = 0", "κ fitted"],
                         [["F (m/s)", f3(seed_split["total_dv_mps"]), f3(sz["total_dv_mps"]), f3(sf["total_dv_mps"])],
                          ["largest burn (m/s)", f3(max(burn(r) for r in seed_split["rows"])),
                           f3(sz["max_burn_mps"]), f3(sf["max_burn_mps"])]]), ""]
        md += [f"### α sweep (κ fitted, form {sweep['form']}; seed Figs 1–3)", "",
               table(["α", "first part (m/s)", "second part (m/s)", "F (m/s)"],
                     [[f"{p['alpha']:.1f}", f3(p["first_part_mps"]), f3(p["second_part_mps"]), f3(p["total_dv_mps"])]
                      for p in sweep["points"]]), ""]
        if plots:
            os.makedirs(png_dir, exist_ok=True)
            png = os.path.join(png_dir, f"{stem}_alpha_sweep.png")
            if plot_sweep(title, sweep, png):
                md += [f"![α sweep, {title}](rendezvous/{os.path.basename(png)})", ""]

        # Constrained optimum against the seed's split strategies, capped at the split's largest burn.
        rows = [["seed reference", f3(ref["total_dv_mps"]), f3(max(burn(r) for r in ref["rows"])), "", ""],
                ["search over the case's windows (κ fitted)", f3(search["total_dv_mps"]), f3(search["max_burn_mps"]),
                 str(len(search["maneuvers"])), f"{search['_wall_s']:.2f}"],
                ["optimum, uncapped, no altitude floor (κ fitted)", f3(opt_free["total_dv_mps"]),
                 f3(opt_free["max_burn_mps"]), str(len(opt_free["maneuvers"])), f"{opt_free['_wall_s']:.2f}"],
                [f"optimum, uncapped, {floor_txt} (κ fitted)", f3(opt["total_dv_mps"]), f3(opt["max_burn_mps"]),
                 str(len(opt["maneuvers"])), f"{opt['_wall_s']:.2f}"]]
        for key, form, sz, sf in splits:
            seed_split = printed[key]
            cap = max(burn(r) for r in seed_split["rows"])
            capped = analyze(a.analyze, src, "--optimal", "--cap-mps", f"{cap:.6f}")
            rows.append([f"seed split ({table_name(key)})", f3(seed_split["total_dv_mps"]), f3(cap), "5", ""])
            rows.append([f"optimum, cap {f3(cap)} m/s per burn, {floor_txt} (κ fitted)", f3(capped["total_dv_mps"]),
                         f3(capped["max_burn_mps"]), str(len(capped["maneuvers"])), f"{capped['_wall_s']:.2f}"])
            summary.append([title, table_name(key), f3(seed_split["total_dv_mps"]), f3(capped["total_dv_mps"]),
                            f3(capped["total_dv_mps"] - seed_split["total_dv_mps"])])
        md += ["### Constrained optimum against the seed's strategies", "",
               f"Optimum over the case's grid ({opt['optimum']['grid_points']} points, components "
               f"{opt['optimum']['components']}): the restricted LPs on Clp, the Euclidean phase (N, W) on Ipopt; wall times of the whole CLI run. The altitude floor "
               f"(case option optimum.min_altitude_km, default 200 km) bounds the chaser's lowest altitude of the "
               f"linear theory from the grid's first point on; the propagated lowest altitude is in the next table.",
               "",
               table(["strategy", "F (m/s)", "largest burn (m/s)", "burns", "wall (s)"], rows), ""]
        # Validation by propagation of every strategy: the reference, the search, the split (κ fitted, first
        # form) and the optimum uncapped / capped at the last split's largest burn.
        runs = [(q["strategy"], q) for q in opt.get("propagations", []) if q["strategy"] != "optimal"]
        runs += [("split α = 0.5" + (f", form {sf['split']['form']}" if sf.get("split") else ""), q)
                 for _, _, _, sf in splits[:1] for q in sf.get("propagations", []) if q["strategy"] == "split"]
        runs += [("optimum, uncapped, no altitude floor", q) for q in opt_free.get("propagations", [])
                 if q["strategy"] == "optimal"]
        runs += [(f"optimum, uncapped, {floor_txt}", q) for q in opt.get("propagations", [])
                 if q["strategy"] == "optimal"]
        runs += [(f"optimum, cap {f3(cap)} m/s, {floor_txt}", q) for q in capped.get("propagations", [])
                 if q["strategy"] == "optimal"]
        if runs:
            md += ["### Validation by propagation (two-body + J2, κ fitted)", "",
                   "From the initial relative state the linear free drift of B gives at each strategy's first burn. "
                   "Misses are the open-loop error of a first-order theory over ~46 revolutions (they scale with the "
                   "square of B: tests/unit/rendezvous/propagate_test.cpp). The inertial relative speed is mostly "
                   "the rotation of the local frame over the miss (≈ v · miss / r); the local one compares each "
                   "body's own radial / transversal / normal velocity (the model's ΔV rows). The lowest chaser "
                   "altitude shows what the linear problem does not see: the chaser starts low, and strategies "
                   "that raise it late (the split's second half, an optimum whose first burns come revolutions "
                   "later) fly lower; without the altitude floor the optimum may dive below 0 km. With it the "
                   "propagated lowest altitude stays within the linearisation error (≤ 25 km for these cases, "
                   "tests/unit/rendezvous/optimum_altitude_test.cpp) of the floor.", "",
                   table(["strategy", "open-loop miss (km)", "relative speed inertial (m/s)", "relative speed local (m/s)",
                          "lowest chaser altitude (km)"],
                         [[name, f"{q['miss_distance_m'] / 1e3:.3f}", f3(q["relative_speed_mps"]),
                           f3(q["relative_speed_local_mps"]), f"{q['min_chaser_altitude_m'] / 1e3:.1f}"]
                          for name, q in runs]), ""]
        # Finite burns: the seed's motive for splitting, with the case's vehicle.
        md += finite_burn_section(fit, splits, opt, floor_txt, motive)
    md += ["## Summary: capped optimum against the seed's split strategies", "",
           table(["case", "seed table", "seed F (m/s)", "optimum F (m/s)", "difference (m/s)"], summary), "",
           "## Finite burns: the seed's motive, the first burn against its split halves", "",
           "Each impulse becomes a burn of the case's `vehicle` (else the illustrative ATV-like defaults: 20 t at the "
           "first burn, 4 × 490 N, Isp 310 s), centred on its application point, thrust held along its direction in "
           "the local frame; impulses whose burns would overlap merge into one. *F finite* re-solves the burns at "
           "the same points for their arcs (the linear theory's columns averaged over each arc); the *loss* is its "
           "excess over the impulses, and *solved* says whether those points can make the corrections at all. "
           "*Stretched* flies the impulses' Δv as burns uncorrected, *corrected* the re-solved burns; both misses "
           "are open loop and dominated by the linear theory's own error (the impulses' miss in each case's "
           "propagation table).", "",
           "- A burn smears its impulse over the arc θ: the periodic (eccentricity-vector) part of its effect falls "
           "as sinc(θ/2), so the loss grows with the arc, and halving the first burn cuts it (below).",
           "- With tangential burns only, F is Σ|T| while the Δa row needs Σ T = B₁ + B₃: when every burn stays "
           "positive F equals the Δa bound whatever the points, so case 1's split loses nothing; the 4-impulse "
           "strategy carries a negative burn, which the correction has to grow.",
           "- The optimum's points were chosen for impulses. Once its neighbouring grid points merge into one burn, "
           "the remaining points leave little freedom and holding them costs much more than re-optimising the "
           "points for finite burns would (case 2), or cannot make the corrections at all (case 3: from the optimum's "
           "impulses the Gauss-Newton on the finite equations does not converge). The optimum's F is unique, its "
           "strategy is not: case 1's tangential optimum equals the Δa bound at any all-positive set of burns, "
           "and case 3's differs between solvers at the same F (164.216 m/s); the finite-burn and open-loop "
           "figures of an optimum depend on which vertex the solver returns.",
           "- The seed's \"about half an orbital period\": a burn's duration is inversely proportional to the thrust "
           "(τ ≈ m Δv / F), so on two of the four engines the first burns below last twice as long, 0.3–0.55 of a "
           "period.", "",
           table(["case", "orbital period (min)", "4-impulse first burn (s)", "fraction of a period",
                  "split: longest burn (s)", "4-impulse loss (m/s)", "split loss (m/s)"], motive), "",
           "## Re-targeting: the burns re-solved before each burn", "",
           "`gnc-analyze rendezvous --retarget [flown|linear]` flies the finite burns through the same two-body + J2 "
           "flight and, before each burn, re-solves the remaining burns from the state reached (T, N and W of each "
           "may change; the change is the least in a metric where turning a large burn is cheaper than growing it). "
           "The *linear* predictor maps the measured deviation to rendezvous with the linear free drift, as the "
           "plan did; the *flown* predictor flies the remaining burns to rendezvous and corrects what they leave "
           "through the linear columns (Newton with Broyden updates). Goal (issue): miss ≤ 1 km, relative speed ≤ "
           "1 m/s, Δv within 3 % of the plan. Wall times are whole CLI runs (the plan, its validations and the "
           "re-targeted flight).", "",
           "- The linear predictor cannot get there: before the second burn it predicts a deviation at rendezvous "
           "that differs from the flown one by the linear theory's own error over the ~46-revolution coast (the "
           "open-loop miss here, 480–2 000 km), so it corrects towards the wrong target and the terminal burns, a "
           "revolution from the station, are left hundreds of m/s to fix.",
           "- The smallest improvement that does is the predictor, not the model: the same linear columns, used as "
           "the Jacobian of the flown arrival. The first re-solve removes the open-loop miss; the later ones find "
           "nothing left to correct, because this flight has no navigation or execution errors.",
           "- A coplanar case is re-targeted on all six rows: J2 turns the chaser's plane away from the station's at "
           "a rate that depends on its orbit (on four rows the arrival misses by 0.3–5.6 km out of plane).", "",
           table(["case", "strategy", "predictor", "open-loop miss (km)", "re-targeted miss (m)",
                  "relative speed (m/s)", "planned Δv (m/s)", "flown Δv (m/s)", "Δv change (%)", "wall (s)"],
                 retarget_rows), ""]
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(md))
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
