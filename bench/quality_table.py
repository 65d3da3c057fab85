#!/usr/bin/env python3
"""Markdown tables of `noisegen analyze --json` files, for docs/quality.md.

    python3 bench/quality_table.py bench/quality/*.json

One row per file, in the order given: the spectrum (peak and median
frequency, energy above the cutoff, anisotropy, lattice peaks), the values
(variance, range, near the extremes), the lattice-line artifacts, and
repetition (periods, correlation between seeds). Standard library only.
"""

import json
import sys


def shown(value, digits=3):
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}g}"
    return str(value)


def period(p):
    if p is None:
        return "-"
    if p["period"] is None:
        return f"none <= {p['max_lag']:g}"
    return f"{p['period']:g}"


def main():
    rows = [json.load(open(path)) for path in sys.argv[1:]]
    print("| variant | peak f | median f | best octave | above f = 1 | anisotropy |"
          " lattice peaks f = 1, 2, 3 | lattice rows / columns | creases rows / columns |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        s, lines = r["spectrum"], r["lattice_lines"]
        peaks = ", ".join(shown(p["ratio"]) for p in s["lattice_peaks"]) or "-"
        octave = "-" if s["octave_low"] is None else \
            f"{shown(s['octave_fraction'])} from {shown(s['octave_low'])}"
        print(f"| {r['variant']} | {shown(s['peak_frequency'])} | {shown(s['median_frequency'])} |"
              f" {octave} | {shown(s['fraction_above_cutoff'])} | {shown(s['anisotropy'])} | {peaks} |"
              f" {shown(lines['rows'])} / {shown(lines['columns'])} |"
              f" {shown(lines['crease_rows'])} / {shown(lines['crease_columns'])} |")
    print()
    print("| variant | mean | variance | min | max | near extremes | abs(v) > 1 | period x | period y |"
          " seed correlation |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        v, rep = r["values"], r["repetition"]
        print(f"| {r['variant']} | {v['mean']:.2g} | {shown(v['variance'])} | {shown(v['min'])} |"
              f" {shown(v['max'])} | {shown(v['near_extremes'])} | {shown(v['outside_unit'])} |"
              f" {period(rep['period_x'])} | {period(rep['period_y'])} |"
              f" {shown(rep['seed_correlation'])} |")


if __name__ == "__main__":
    main()
