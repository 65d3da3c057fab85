#!/usr/bin/env python3
"""Fractal sums against plain noise, and noisegen against stb_perlin, per bench run.

Usage:
  bench/fractal_floors.py run NOISEGEN OUT.json [BENCH OPTION ...]
  bench/fractal_floors.py report RUN.json [RUN.json ...]

`run` times, in one interleaved `noisegen bench --cpu-peers` run, the default
3D variant plain and with -deriv, -p16 and -p16-deriv, and fbm, turbulence
and ridged sums of 2, 4, 6 and 8 octaves (fbm 3, 5 and 7 too) with each of
those options, then prints the report. `report` compares each sum of O
octaves with the plain row of the same options round by round (rows of one
round ran back to back, so a slow stretch of the machine falls on both) and
flags those under 0.8 / O; then plain noise over stb_perlin_noise3 on one
thread and fbm of 4 octaves over stb_perlin_fbm_noise3 on one thread, the
ratios FastNoise2 reaches on two threads (17x and 13.5x,
docs/performance.md). Each figure is the median of the per-round ratios;
with several files, per file and over all rounds.
"""
import json
import re
import statistics
import subprocess
import sys

BASE = "d3-corner-mod61-quintic-compute"
OPTIONS = ["", "-p16", "-deriv", "-p16-deriv"]
FRACTALS = ["fbm", "turbulence", "ridged"]
STB = "cpu:stb_perlin_noise3 (1 thread)"
STB_FBM = "cpu:stb_perlin_fbm_noise3 (1 thread)"
FBM4 = BASE + "-fbm-o4-l2-g0.5"
SUM = re.compile(re.escape(BASE) + r"-(\w+)-o(\d+)-l2-g0\.5(.*)$")


def specs():
    names = [BASE + option for option in OPTIONS]
    names += [f"{BASE}-fbm-o{octaves}-l2-g0.5" for octaves in (3, 5, 7)]
    for fractal in FRACTALS:
        for octaves in (2, 4, 6, 8):
            names += [f"{BASE}-{fractal}-o{octaves}-l2-g0.5{option}" for option in OPTIONS]
    return names


def per_round(runs, row, over):
    """Row's rate over `over`'s, round by round (time of over / time of row)."""
    return [b / a for a, b in zip(runs[row], runs[over])]


def report(paths):
    files = []
    for path in paths:
        with open(path) as f:
            files.append({r["name"]: r["time_ms"]["runs"] for r in json.load(f)["rows"]})
    sums = [name for name in files[0] if SUM.match(name)]
    print(f"{'row':42s} {'floor':>6s} {'all':>6s}  per file")
    below = 0
    for name in sums:
        match = SUM.match(name)
        octaves, option = int(match.group(2)), match.group(3)
        floor = 0.8 / octaves
        ratios = [per_round(runs, name, BASE + option) for runs in files]
        medians = [statistics.median(r) for r in ratios]
        overall = statistics.median([x for r in ratios for x in r])
        short = [m for m in medians if m < floor]
        below += len(short)
        flag = "  <-- below" if short or overall < floor else ""
        print(f"{name[len(BASE) + 1:]:42s} {floor:6.3f} {overall:6.3f}  " +
              ", ".join(f"{m:.3f}" for m in medians) + flag)
    print(f"rows x files under the floor: {below} of {len(sums) * len(files)}")
    for label, row, peer in (("plain / stb_perlin_noise3 (1 thread)", BASE, STB),
                             ("fbm o4 / stb_perlin_fbm_noise3 (1 thread)", FBM4, STB_FBM)):
        if peer not in files[0]:
            continue
        ratios = [per_round(runs, row, peer) for runs in files]
        print(f"{label}: {statistics.median([x for r in ratios for x in r]):.2f}x (per file " +
              ", ".join(f"{statistics.median(r):.2f}" for r in ratios) + ")")


def main():
    if len(sys.argv) >= 4 and sys.argv[1] == "run":
        noisegen, out, extra = sys.argv[2], sys.argv[3], sys.argv[4:]
        command = [noisegen, "bench", "--interleave", "--cpu-peers", "--repeat", "7", "--size",
                   "2048x2048", "--json", out] + extra
        for name in specs():
            command += ["--spec", name]
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        report([out])
    elif len(sys.argv) >= 3 and sys.argv[1] == "report":
        report(sys.argv[2:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
