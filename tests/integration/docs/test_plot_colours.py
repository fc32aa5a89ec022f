#!/usr/bin/env python3
"""Every plot of tools/docs/planning_report.py draws each algorithm in its own colour, the same in every PNG: the
gnuplot scripts it writes are captured (gnuplot itself is not run) and every curve titled with an algorithm must
carry that algorithm's `lc rgb`. Without explicit colours gnuplot colours curves by their position in each plot
command, so the eclipse shading in front shifted every algorithm's colour from one PNG to the next.
Standard library only.
"""
import os
import re
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), os.pardir, os.pardir, os.pardir))
sys.path.insert(0, os.path.join(ROOT, "tools", "docs"))
import planning_report as report  # noqa: E402

CURVE = re.compile(r"(?:^plot |, )('[^']*'|1\.67) (?P<spec>[^,]*?)title '(?P<title>[^']*)'", re.M)


def curves(script):
    """(title, spec) of every curve of the plot commands of a script."""
    return [(m.group("title"), m.group("spec")) for m in CURVE.finditer(script)]


def main():
    scripts = []
    report.gnuplot = scripts.append  # capture instead of running gnuplot
    with tempfile.TemporaryDirectory() as tmp:
        dats = {a: os.path.join(tmp, a + ".dat") for a in report.ALGS}
        report.plots(tmp, dats, -75, "pxvv_to_mxvv", 25.0)
    scripts.append(report.beta_table_script("table.dat"))
    scripts.append(report.reflown_script("reflown.dat"))
    colours = report.ALG_COLOURS
    assert len(set(colours.values())) == len(report.ALGS), f"two algorithms share a colour: {colours}"
    seen = {a: 0 for a in report.ALGS}
    for script in scripts:
        found = curves(script)
        assert found, f"no curve parsed in:\n{script}"
        for title, spec in found:
            alg = title.split()[0]
            if alg not in colours:
                assert "lc rgb" in spec, f"curve '{title}' has no explicit colour: it would take an algorithm's"
                assert not any(c in spec for c in colours.values()), f"curve '{title}' uses an algorithm's colour"
                continue
            want = "lc rgb '%s'" % colours[alg]
            assert want in spec, f"curve '{title}' is drawn with '{spec.strip()}', expected {want}"
            seen[alg] += 1
    assert all(n >= 4 for n in seen.values()), f"every algorithm must appear in the plots: {seen}"
    print(f"plot colours: {len(scripts)} scripts, curves per algorithm {seen}: one colour each")


if __name__ == "__main__":
    main()
