#!/usr/bin/env python3
"""Range, mean and variance of noise variants over 10^6 random points.

Usage: bench/family_stats.py NOISEGEN SPEC [SPEC ...]
Points are uniform in [-1000, 1000]^dim (Python's random, seed 1), written
to a temporary folder, evaluated by `NOISEGEN eval` on the default device
(float32, within the GPU-vs-reference tolerance of the double reference);
prints one Markdown table row per spec: min, max, mean, variance.
"""
import os
import random
import subprocess
import sys
import tempfile

COUNT = 1_000_000


def main():
    noisegen, specs = sys.argv[1], sys.argv[2:]
    with tempfile.TemporaryDirectory() as folder:
        files = {}
        for spec in specs:
            dim = int(spec[1])
            if dim not in files:
                rng = random.Random(1)
                path = os.path.join(folder, f"points{dim}.txt")
                with open(path, "w") as out:
                    for _ in range(COUNT):
                        out.write(" ".join("%.6f" % rng.uniform(-1000, 1000) for _ in range(dim)))
                        out.write("\n")
                files[dim] = path
            values_path = os.path.join(folder, "values.txt")
            with open(values_path, "w") as values:
                subprocess.run([noisegen, "eval", "--spec", spec, "-i", files[dim]], stdout=values,
                               check=True)
            n = 0
            total = 0.0
            squares = 0.0
            low, high = float("inf"), float("-inf")
            with open(values_path) as values:
                for line in values:
                    v = float(line)
                    n += 1
                    total += v
                    squares += v * v
                    low = min(low, v)
                    high = max(high, v)
            mean = total / n
            print(f"| `{spec}` | {low:.4f} | {high:.4f} | {mean:+.4f} | {squares / n - mean * mean:.4f} |",
                  flush=True)


if __name__ == "__main__":
    main()
