#!/usr/bin/env python3
"""Bar chart of samples/s per variant from `noisegen bench --json` output.

    python3 bench/plot.py bench/results-lavapipe.json -o docs/images/bench-lavapipe.png

One horizontal bar per row of the JSON (median M samples/s, a thin whisker from
min to max), GPU rows blue, custom GLSL rows orange, CPU peers grey, with the
device and size in the title. Needs only the Python standard library: the PNG
is written by the small encoder below and labels use a 5x7 bitmap font (the
glyphs of src/io/bitmap_font.cpp plus a few punctuation marks), so the script
runs on any machine that runs the benchmark.
"""

import argparse
import json
import math
import struct
import sys
import zlib

# 5x7 glyphs, 5 bits per row, bit 4 leftmost. Letters are drawn upper case.
GLYPHS = {
    "A": (0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11),
    "B": (0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E),
    "C": (0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E),
    "D": (0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E),
    "E": (0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F),
    "F": (0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10),
    "G": (0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F),
    "H": (0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11),
    "I": (0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E),
    "J": (0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C),
    "K": (0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11),
    "L": (0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F),
    "M": (0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11),
    "N": (0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11),
    "O": (0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E),
    "P": (0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10),
    "Q": (0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D),
    "R": (0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11),
    "S": (0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E),
    "T": (0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04),
    "U": (0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E),
    "V": (0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04),
    "W": (0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A),
    "X": (0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11),
    "Y": (0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04),
    "Z": (0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F),
    "0": (0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E),
    "1": (0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E),
    "2": (0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F),
    "3": (0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E),
    "4": (0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02),
    "5": (0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E),
    "6": (0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E),
    "7": (0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08),
    "8": (0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E),
    "9": (0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C),
    "-": (0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00),
    "(": (0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02),
    ")": (0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08),
    " ": (0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00),
    ":": (0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00),
    ".": (0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C),
    ",": (0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08),
    "_": (0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F),
    "/": (0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10),
}
UNKNOWN = (0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F)

COLORS = {"gpu": (52, 101, 164), "custom": (230, 140, 30), "cpu": (136, 138, 133)}
WHITE, BLACK, GRID = (255, 255, 255), (20, 20, 20), (225, 225, 225)


class Canvas:
    def __init__(self, width, height):
        self.width, self.height = width, height
        self.pixels = bytearray(WHITE * (width * height))

    def rect(self, x0, y0, x1, y1, color):
        x0, x1 = max(0, int(x0)), min(self.width, int(x1))
        y0, y1 = max(0, int(y0)), min(self.height, int(y1))
        if x1 <= x0:
            return
        line = bytes(color) * (x1 - x0)
        for y in range(y0, y1):
            start = (y * self.width + x0) * 3
            self.pixels[start:start + len(line)] = line

    def text(self, x, y, text, color=BLACK, scale=2):
        """Draws `text` with its top-left corner at (x, y); returns the width drawn."""
        for i, char in enumerate(text.upper()):
            rows = GLYPHS.get(char, UNKNOWN)
            gx = x + i * 6 * scale
            for row, bits in enumerate(rows):
                for col in range(5):
                    if bits & (0x10 >> col):
                        self.rect(gx + col * scale, y + row * scale,
                                  gx + (col + 1) * scale, y + (row + 1) * scale, color)
        return text_width(text, scale)

    def png(self):
        raw = b"".join(b"\x00" + bytes(self.pixels[y * self.width * 3:(y + 1) * self.width * 3])
                       for y in range(self.height))

        def chunk(kind, data):
            body = kind + data
            return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

        header = struct.pack(">IIBBBBB", self.width, self.height, 8, 2, 0, 0, 0)  # 8-bit RGB
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def text_width(text, scale=2):
    return len(text) * 6 * scale - scale if text else 0


def nice_step(span):
    """A round grid step giving 4 to 10 lines over `span`."""
    raw = span / 6.0
    magnitude = 10 ** math.floor(math.log10(raw))
    for factor in (1, 2, 5, 10):
        if raw <= factor * magnitude:
            return factor * magnitude
    return 10 * magnitude


def kind_of(row):
    if row["backend"] == "cpu":
        return "cpu"
    return "custom" if row["name"].startswith("custom:") else "gpu"


def draw(report, marks):
    rows = report["rows"]
    if not rows:
        raise SystemExit("plot.py: the JSON holds no rows")
    values = [(r["samples_per_second"]["median"] / 1e6, r["samples_per_second"]["min"] / 1e6,
               r["samples_per_second"]["max"] / 1e6) for r in rows]
    top = max(max(v[2] for v in values), max(marks, default=0.0)) * 1.08 or 1.0
    step = nice_step(top)

    bar_h, gap, left_pad = 16, 6, 10
    label_w = max(text_width(r["name"]) for r in rows) + 2 * left_pad
    plot_w = 720
    title_h, axis_h = 58, 40
    width = label_w + plot_w + 90
    height = title_h + len(rows) * (bar_h + gap) + axis_h
    canvas = Canvas(width, height)

    device = report["device"]
    size = report["size"]
    canvas.text(left_pad, 10, "noisegen bench: M samples/s, median with min-max", BLACK)
    canvas.text(left_pad, 32, "{} ({}), {}x{}, {} repeats, noisegen {}".format(
        device["name"], device["driver_info"], size["width"], size["height"], report["repeat"],
        report["noisegen_version"]), (90, 90, 90))

    x_of = lambda v: label_w + v / top * plot_w  # noqa: E731
    plot_top, plot_bottom = title_h - 4, title_h + len(rows) * (bar_h + gap)
    tick = 0.0
    while tick <= top:
        x = x_of(tick)
        canvas.rect(x, plot_top, x + 1, plot_bottom, GRID)
        label = "{:g}".format(tick)
        canvas.text(x - text_width(label) / 2, plot_bottom + 8, label, (90, 90, 90))
        tick += step
    for mark in marks:
        x = x_of(mark)
        for y in range(plot_top, plot_bottom, 8):
            canvas.rect(x, y, x + 2, y + 4, (204, 0, 0))
        canvas.text(x + 5, plot_top + 2, "{:g}".format(mark), (204, 0, 0))

    for index, (row, (median, low, high)) in enumerate(zip(rows, values)):
        y = title_h + index * (bar_h + gap)
        canvas.text(label_w - left_pad - text_width(row["name"]), y + 1, row["name"])
        canvas.rect(label_w, y, x_of(median), y + bar_h, COLORS[kind_of(row)])
        canvas.rect(x_of(low), y + bar_h // 2 - 1, x_of(high) + 1, y + bar_h // 2 + 1, BLACK)
        canvas.rect(x_of(low), y + 3, x_of(low) + 1, y + bar_h - 3, BLACK)
        canvas.rect(x_of(high), y + 3, x_of(high) + 1, y + bar_h - 3, BLACK)
        canvas.text(max(x_of(median), x_of(high)) + 6, y + 1, "{:.0f}".format(median), BLACK)
    canvas.rect(label_w, plot_top, label_w + 1, plot_bottom, BLACK)
    return canvas


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", help="output of noisegen bench --json")
    parser.add_argument("-o", "--output", required=True, help="PNG file to write")
    parser.add_argument("--mark", type=float, action="append", default=[],
                        help="draw a dashed line at this many M samples/s (a target); repeatable")
    args = parser.parse_args(argv)
    with open(args.json, encoding="utf-8") as f:
        report = json.load(f)
    png = draw(report, args.mark).png()
    with open(args.output, "wb") as f:
        f.write(png)
    print("plot.py: wrote {} ({} rows)".format(args.output, len(report["rows"])))


if __name__ == "__main__":
    main(sys.argv[1:])
