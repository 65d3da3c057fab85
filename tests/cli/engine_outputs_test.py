"""Outputs engines import (issue 17), read back by readers that are not
noisegen's own: numpy for NPY, OpenImageIO for EXR and PNG, and for KTX2 a
parser written here from the KTX 2.0 specification (identifier, header,
level index, data format descriptor, key/value data, texels).

Usage: engine_outputs_test.py NOISEGEN_BINARY. Every check can fail; failures are
listed and the exit status is 1. Each command runs in a fresh temporary
folder, so refused commands can be checked to have written nothing.
"""

import atexit
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

import numpy as np
import OpenImageIO as oiio

NG = os.path.abspath(sys.argv[1])
FAILURES = []
TOP = tempfile.mkdtemp(prefix="noisegen-outputs-")
atexit.register(shutil.rmtree, TOP, True)
COUNTER = [0]


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print("FAIL:", what)
    return condition


def folder():
    COUNTER[0] += 1
    path = os.path.join(TOP, "case%03d" % COUNTER[0])
    os.mkdir(path)
    return path


def run(args, cwd, stdin=None):
    return subprocess.run([NG] + args, cwd=cwd, capture_output=True, text=True, input=stdin,
                          timeout=600)


def render(args, cwd):
    r = run(["render"] + args, cwd)
    if not check(r.returncode == 0, "render %s: exit %d: %s" % (" ".join(args), r.returncode,
                                                                r.stderr.strip())):
        raise SystemExit(report())
    return r


def refused(args, parts):
    """Bad usage: exit 2, one error line naming each of `parts`, no file."""
    cwd = folder()
    r = run(["render"] + args, cwd)
    what = "render %s" % " ".join(args)
    check(r.returncode == 2, "%s: exit %d, expected 2 (%s)" % (what, r.returncode, r.stderr))
    check(r.stderr.startswith("noisegen: error: ") and r.stderr.count("\n") == 1,
          "%s: expected one error line, got %r" % (what, r.stderr))
    for part in parts:
        check(part in r.stderr, "%s: error should name %r: %r" % (what, part, r.stderr))
    check(os.listdir(cwd) == [], "%s: left files %s" % (what, os.listdir(cwd)))


def cpu_eval(variant_args, points):
    text = "".join(" ".join(repr(float(c)) for c in p) + "\n" for p in points)
    r = run(["eval", "--backend", "cpu"] + variant_args, TOP, stdin=text)
    check(r.returncode == 0, "eval: %s" % r.stderr)
    return np.array([[float(x) for x in line.split()] for line in r.stdout.splitlines()])


def read_oiio(path):
    image = oiio.ImageInput.open(path)
    check(image is not None, "OpenImageIO cannot open %s: %s" % (path, oiio.geterror()))
    spec = image.spec()
    native = image.read_image(oiio.UNKNOWN)  # the file's own sample type
    image.close()
    return spec, np.asarray(native).reshape(spec.height, spec.width, spec.nchannels)


def attribute(spec, name):
    value = spec.getattribute(name)
    return "" if value is None else str(value)


def png_chunks(path):
    data = open(path, "rb").read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path)
    chunks, at = [], 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        chunks.append((kind.decode(), data[at + 8:at + 8 + length]))
        at += 12 + length
    return chunks


# --- KTX2, from https://registry.khronos.org/KTX/specs/2.0/ktxspec.v2.html ---

KTX2_ID = b"\xabKTX 20\xbb\r\n\x1a\n"
VK_FORMATS = {9: ("R8_UNORM", np.uint8, 1), 70: ("R16_UNORM", np.uint16, 1),
              76: ("R16_SFLOAT", np.float16, 1), 100: ("R32_SFLOAT", np.float32, 1),
              109: ("R32G32B32A32_SFLOAT", np.float32, 4), 43: ("R8G8B8A8_SRGB", np.uint8, 4),
              37: ("R8G8B8A8_UNORM", np.uint8, 4)}


def read_ktx2(path):
    data = open(path, "rb").read()
    check(data[:12] == KTX2_ID, "%s: not a KTX2 identifier" % path)
    (vk_format, type_size, width, height, depth, layers, faces, levels,
     supercompression) = struct.unpack_from("<9I", data, 12)
    dfd_offset, dfd_length, kvd_offset, kvd_length = struct.unpack_from("<4I", data, 48)
    sgd_offset, sgd_length = struct.unpack_from("<2Q", data, 64)
    level_offset, level_length, level_uncompressed = struct.unpack_from("<3Q", data, 80)
    check(levels == 1 and faces == 1 and layers == 0 and supercompression == 0,
          "%s: levels %d faces %d layers %d supercompression %d" % (path, levels, faces, layers,
                                                                    supercompression))
    check(sgd_offset == 0 and sgd_length == 0, "%s: unexpected supercompression data" % path)
    check(vk_format in VK_FORMATS, "%s: unexpected vkFormat %d" % (path, vk_format))
    name, dtype, components = VK_FORMATS[vk_format]
    check(type_size == np.dtype(dtype).itemsize, "%s: typeSize %d" % (path, type_size))
    # The data format descriptor: total size, then one basic block.
    total = struct.unpack_from("<I", data, dfd_offset)[0]
    check(total == dfd_length, "%s: dfdTotalSize %d != %d" % (path, total, dfd_length))
    word1, word2 = struct.unpack_from("<2I", data, dfd_offset + 4)
    check(word1 & 0x1FFFF == 0 and (word1 >> 17) == 0, "%s: DFD not Khronos basic" % path)
    block_size = word2 >> 16
    samples = (block_size - 24) // 16
    check(samples == components, "%s: DFD has %d samples, format %d" % (path, samples, components))
    bytes_plane0 = struct.unpack_from("<B", data, dfd_offset + 4 + 16)[0]
    check(bytes_plane0 == components * type_size, "%s: bytesPlane0 %d" % (path, bytes_plane0))
    transfer = (struct.unpack_from("<I", data, dfd_offset + 12)[0] >> 16) & 0xFF
    # Key/value data: sorted keys, NUL-terminated, 4-byte aligned.
    kvd, at = {}, kvd_offset
    while at < kvd_offset + kvd_length:
        size = struct.unpack_from("<I", data, at)[0]
        key, value = data[at + 4:at + 4 + size].split(b"\0", 1)
        kvd[key.decode()] = value.rstrip(b"\0").decode()
        at += 4 + size
        at += (-at) % 4
    check(list(kvd) == sorted(kvd), "%s: keys not sorted: %s" % (path, list(kvd)))
    texel = components * type_size
    check(level_offset % np.lcm(texel, 4) == 0, "%s: level offset %d unaligned" %
          (path, level_offset))
    count = width * max(height, 1) * max(depth, 1) * components
    check(level_length == level_uncompressed == count * type_size,
          "%s: level length %d, expected %d" % (path, level_length, count * type_size))
    check(level_offset + level_length == len(data), "%s: level does not end the file" % path)
    texels = np.frombuffer(data, dtype=np.dtype(dtype).newbyteorder("<"), count=count,
                           offset=level_offset)
    shape = (max(depth, 1), max(height, 1), width, components)
    return {"format": name, "width": width, "height": height, "depth": depth, "kvd": kvd,
            "transfer": transfer, "texels": texels.reshape(shape)}


def ktx_parse_check(paths):
    """The files read by ktx-parse (npm), when NODE_PATH holds it: its
    header, level and DFD reading must agree with read_ktx2()'s."""
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "ktx2_parse_check.mjs")
    folders = [f for f in os.environ.get("NODE_PATH", "").split(os.pathsep) if f]
    if shutil.which("node") is None or not any(
            os.path.isfile(os.path.join(f, "ktx-parse", "package.json")) for f in folders):
        print("skipped: ktx-parse (./scripts/test installs it with npm into the build "
              "folder's node_modules; or set NODE_PATH to one that holds it)")
        return
    r = subprocess.run(["node", script] + paths, capture_output=True, text=True)
    if not check(r.returncode == 0, "ktx-parse: %s" % r.stderr.strip()):
        return
    import json
    for path, theirs in zip(paths, json.loads(r.stdout)):
        ours = read_ktx2(path)
        name = [k for k, v in VK_FORMATS.items() if v[0] == ours["format"]][0]
        check((theirs["vkFormat"], theirs["width"], theirs["height"], theirs["depth"],
               theirs["levels"], theirs["bytes"], theirs["transfer"]) ==
              (name, ours["width"], ours["height"], ours["depth"], 1, ours["texels"].nbytes,
               ours["transfer"]), "ktx-parse reads %s as %s" % (path, theirs))
        check(theirs["keys"] == sorted(ours["kvd"]), "ktx-parse keys %s" % theirs["keys"])
    print("ktx-parse agrees on %d files" % len(paths))


def report():
    if FAILURES:
        print("%d check(s) failed" % len(FAILURES))
        return 1
    print("every check passed")
    return 0


# --- 1. Volumes ---------------------------------------------------------------

def test_volumes():
    cwd = folder()
    variant = ["--dim", "3", "--fractal", "fbm", "--octaves", "3", "--period", "4,2,1"]
    plane = ["--size", "16x8x4", "--origin", "0.125,0.375,0.0625", "--scale", "0.25"]
    render(variant + plane + ["-o", "v.npy", "-o", "tall.exr", "-o", "v.ktx2", "-o",
                              "tall.png"], cwd)
    volume = np.load(os.path.join(cwd, "v.npy"))
    check(volume.shape == (4, 8, 16) and volume.dtype == np.float32,
          "volume NPY shape %s %s" % (volume.shape, volume.dtype))
    # The CPU reference at points of every slice.
    picks = [(0, 0, 0), (3, 7, 15), (2, 5, 7), (3, 0, 9), (1, 6, 2)]
    points = [(0.125 + i * 0.25, 0.375 + j * 0.25, 0.0625 + k * 0.25) for k, j, i in picks]
    expected = cpu_eval(variant, points)[:, 0]
    got = np.array([volume[k, j, i] for k, j, i in picks])
    check(np.max(np.abs(got - expected)) < 2e-5,
          "volume NPY against eval --backend cpu: %s vs %s" % (got, expected))
    spec, tall = read_oiio(os.path.join(cwd, "tall.exr"))
    check((spec.width, spec.height, spec.channelnames) == (16, 32, ("Y",)),
          "tall EXR %dx%d %s" % (spec.width, spec.height, spec.channelnames))
    check(np.array_equal(tall[:, :, 0], volume.reshape(32, 16)), "tall EXR != NPY slices")
    check("atlas of 1 columns x 4 rows" in attribute(spec, "noisegen.layout"),
          "tall EXR layout attribute: %r" % attribute(spec, "noisegen.layout"))
    ktx = read_ktx2(os.path.join(cwd, "v.ktx2"))
    check((ktx["format"], ktx["width"], ktx["height"], ktx["depth"]) ==
          ("R32_SFLOAT", 16, 8, 4), "KTX2 %s" % {k: ktx[k] for k in ("format", "width",
                                                                      "height", "depth")})
    check(np.array_equal(ktx["texels"][..., 0], volume), "KTX2 texels != NPY")
    check(ktx["kvd"].get("KTXorientation") == "rdi", "KTX2 orientation %s" % ktx["kvd"])
    check("noisegen.variant" in ktx["kvd"], "KTX2 key/value data: %s" % ktx["kvd"])
    spec, png = read_oiio(os.path.join(cwd, "tall.png"))
    codes = np.clip(np.floor((volume.reshape(32, 16).astype(np.float64) + 1) * 127.5 + 0.5), 0,
                    255)
    check(png.shape == (32, 16, 1) and np.max(np.abs(png[:, :, 0] - codes)) <= 0,
          "tall PNG codes")

    # The atlas: 3 x 2 tiles of 16 x 8, slice k at (k % 3, k // 3), tiles 4 and 5 empty.
    cwd = folder()
    render(variant + plane + ["--atlas", "3x2", "-o", "atlas.exr", "-o", "atlas.png"], cwd)
    spec, atlas = read_oiio(os.path.join(cwd, "atlas.exr"))
    check((spec.width, spec.height) == (48, 16), "atlas %dx%d" % (spec.width, spec.height))
    for k in range(6):
        tile = atlas[(k // 3) * 8:(k // 3 + 1) * 8, (k % 3) * 16:(k % 3 + 1) * 16, 0]
        want = volume[k] if k < 4 else np.zeros((8, 16), np.float32)
        check(np.array_equal(tile, want), "atlas tile %d" % k)
    spec, atlas_png = read_oiio(os.path.join(cwd, "atlas.png"))
    check((spec.width, spec.height) == (48, 16), "atlas PNG size")

    # 4D volumes step along z too; every volume output of a tileable volume.
    cwd = folder()
    render(["--dim", "4", "--size", "8x8x8", "--period", "2", "--tile", "-o", "v4.npy", "-o",
            "v4.ktx2", "--half"], cwd)
    v4 = np.load(os.path.join(cwd, "v4.npy"))
    k4 = read_ktx2(os.path.join(cwd, "v4.ktx2"))
    check(k4["format"] == "R16_SFLOAT" and np.array_equal(k4["texels"][..., 0],
                                                          v4.astype(np.float16)),
          "4D KTX2 half texels")

    # Integer KTX2 volumes.
    cwd = folder()
    render(variant + plane + ["-o", "v8.ktx2", "--bit-depth", "8"], cwd)
    k8 = read_ktx2(os.path.join(cwd, "v8.ktx2"))
    want = np.clip(np.floor((volume.astype(np.float64) + 1) * 127.5 + 0.5), 0, 255)
    check(k8["format"] == "R8_UNORM" and np.array_equal(k8["texels"][..., 0], want),
          "R8_UNORM volume codes")

    volumes = cwd
    cwd = folder()
    render(["--size", "16x16", "--pattern", "wood", "--bit-depth", "8", "-o", "w.ktx2"], cwd)
    ktx_parse_check([os.path.join(cwd, "w.ktx2"), os.path.join(volumes, "v8.ktx2")])

    refused(["--dim", "2", "--size", "8x8x4", "-o", "v.npy"], ["--size", "3D or 4D"])
    refused(["--size", "8x8x0", "-o", "v.npy"], ["--size"])
    refused(["--size", "8x8", "--atlas", "2x2", "-o", "v.exr"], ["--atlas", "volume"])
    refused(["--dim", "3", "--size", "8x8x5", "--atlas", "2x2", "-o", "v.exr"], ["--atlas", "5 slices"])
    refused(["--size", "8x8x4", "--atlas", "2x2", "-o", "v.npy"], ["--atlas"])
    refused(["--size", "8x8x4", "--region", "0,0,4,4", "-o", "v.npy"], ["--region"])
    refused(["--size", "8x8x4", "--normal-map", "1", "-o", "v.png"], ["--normal-map"])


# --- 2. Encodings -------------------------------------------------------------

COMPRESSIONS = ["none", "rle", "zips", "zip", "piz", "pxr24", "b44", "dwaa", "dwab"]
LOSSY = {"pxr24", "dwaa", "dwab"}


def test_encodings():
    cwd = folder()
    base = ["--size", "128x96", "--fractal", "fbm", "--octaves", "5"]
    render(base + ["-o", "plain.npy"], cwd)
    values = np.load(os.path.join(cwd, "plain.npy"))
    for name in COMPRESSIONS:
        render(base + ["--exr-compression", name, "-o", name + ".exr"], cwd)
        spec, pixels = read_oiio(os.path.join(cwd, name + ".exr"))
        check(attribute(spec, "compression") == name,
              "%s.exr compression attribute %r" % (name, attribute(spec, "compression")))
        error = np.max(np.abs(pixels[:, :, 0].astype(np.float64) - values))
        if name in LOSSY:
            check(error < 2e-2, "%s.exr error %g" % (name, error))
        else:
            check(error == 0, "%s.exr lossless but differs by %g" % (name, error))
    # Half floats, and lossy half compressions.
    for name in ["none", "zip", "b44", "dwaa"]:
        render(base + ["--half", "--exr-compression", name, "-o", "h" + name + ".exr"], cwd)
        spec, pixels = read_oiio(os.path.join(cwd, "h" + name + ".exr"))
        check(str(spec.format) == "half", "h%s.exr format %s" % (name, spec.format))
        error = np.max(np.abs(pixels[:, :, 0].astype(np.float64) - values))
        if name in ("none", "zip"):
            check(np.array_equal(pixels[:, :, 0], values.astype(np.float16)),
                  "h%s.exr != float16 of the values" % name)
        else:
            check(error < 5e-2, "h%s.exr error %g" % (name, error))
    # PNG 16-bit and ranges.
    render(base + ["--bit-depth", "16", "-o", "p16.png"], cwd)
    spec, p16 = read_oiio(os.path.join(cwd, "p16.png"))
    want = np.clip(np.floor((values.astype(np.float64) + 1) * 32767.5 + 0.5), 0, 65535)
    check(p16.dtype == np.uint16 and np.array_equal(p16[:, :, 0], want), "16-bit PNG codes")
    check(attribute(spec, "noisegen.range") == "-1,1", "PNG range text %r" %
          attribute(spec, "noisegen.range"))
    render(base + ["--range", "auto", "-o", "auto.png"], cwd)
    spec, auto = read_oiio(os.path.join(cwd, "auto.png"))
    check(auto.min() == 0 and auto.max() == 255, "auto range codes %d..%d" % (auto.min(),
                                                                             auto.max()))
    levels = len(np.unique(auto))
    check(levels > 200, "auto range uses %d levels" % levels)
    check(attribute(spec, "noisegen.range").endswith("(auto)"),
          "auto range text %r" % attribute(spec, "noisegen.range"))
    low, high = [float(x) for x in attribute(spec, "noisegen.range").split()[0].split(",")]
    check(abs(low - values.min()) < 1e-6 and abs(high - values.max()) < 1e-6,
          "auto range %g,%g vs data %g,%g" % (low, high, values.min(), values.max()))
    render(base + ["--range", "-0.5,0.5", "-o", "r.png"], cwd)
    spec, ranged = read_oiio(os.path.join(cwd, "r.png"))
    want = np.clip(np.floor((values.astype(np.float64) + 0.5) * 255 + 0.5), 0, 255)
    check(np.array_equal(ranged[:, :, 0], want), "--range -0.5,0.5 codes")
    # Data PNGs have no sRGB chunk; colour PNGs have sRGB (and gAMA), and decode
    # to the linear EXR.
    check("sRGB" not in [k for k, _ in png_chunks(os.path.join(cwd, "r.png"))],
          "noise PNG has an sRGB chunk")
    render(["--size", "64x64", "--pattern", "marble", "-o", "m.png", "-o", "m.exr"], cwd)
    chunks = [k for k, _ in png_chunks(os.path.join(cwd, "m.png"))]
    check("sRGB" in chunks and "gAMA" in chunks, "colour PNG chunks %s" % chunks)
    spec, srgb = read_oiio(os.path.join(cwd, "m.png"))
    check(attribute(spec, "oiio:ColorSpace") == "sRGB", "OpenImageIO colour space %r" %
          attribute(spec, "oiio:ColorSpace"))
    _, linear = read_oiio(os.path.join(cwd, "m.exr"))
    s = srgb.astype(np.float64) / 255
    decoded = np.where(s <= 0.04045, s / 12.92, ((s + 0.055) / 1.055) ** 2.4)
    error = np.max(np.abs(decoded - linear))
    check(error < 0.01, "sRGB PNG decodes to the linear EXR within %g" % error)
    # A colour KTX2 is R8G8B8A8_SRGB with the sRGB transfer in its DFD.
    render(["--size", "16x16", "--pattern", "wood", "--bit-depth", "8", "-o", "w.ktx2"], cwd)
    wood = read_ktx2(os.path.join(cwd, "w.ktx2"))
    check(wood["format"] == "R8G8B8A8_SRGB" and wood["transfer"] == 2,
          "colour KTX2 %s transfer %d" % (wood["format"], wood["transfer"]))

    refused(["--exr-compression", "zip", "-o", "a.png"], ["--exr-compression", "EXR"])
    refused(["--exr-compression", "lzma", "-o", "a.exr"], ["--exr-compression", "lzma"])
    refused(["--half", "-o", "a.png"], ["--half"])
    refused(["--half", "-o", "a.npy"], ["--half"])
    refused(["--bit-depth", "12", "-o", "a.png"], ["--bit-depth", "8 or 16"])
    refused(["--bit-depth", "16", "-o", "a.exr"], ["--bit-depth"])
    refused(["--range", "1,0", "-o", "a.png"], ["--range"])
    refused(["--range", "auto", "-o", "a.exr"], ["--range"])
    refused(["--range", "0,1", "--pattern", "wood", "-o", "a.png"], ["--range", "sRGB"])
    refused(["--texture-format", "float16", "-o", "a.exr"], ["--texture-format", "--half"])


# --- 3. Normal maps -----------------------------------------------------------

def test_normal_maps():
    cwd = folder()
    variant = ["--dim", "2", "--fractal", "fbm", "--octaves", "4"]
    plane = ["--size", "64x48", "--scale", "0.0078125"]
    render(variant + plane + ["--derivatives", "-o", "d.exr"], cwd)
    render(variant + plane + ["--normal-map", "2", "-o", "gl.exr", "-o", "gl.png"], cwd)
    render(variant + plane + ["--normal-map", "2", "--normal-convention", "directx", "-o",
                              "dx.exr"], cwd)
    _, d = read_oiio(os.path.join(cwd, "d.exr"))
    spec, gl = read_oiio(os.path.join(cwd, "gl.exr"))
    check(spec.channelnames == ("R", "G", "B"), "normal map channels %s" % (spec.channelnames,))
    check("opengl" in attribute(spec, "noisegen.normal"), "normal attribute %r" %
          attribute(spec, "noisegen.normal"))
    n = np.stack([-2 * d[..., 1], 2 * d[..., 2], np.ones(d.shape[:2])], axis=-1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    check(np.max(np.abs(gl - (n * 0.5 + 0.5))) < 1e-6, "OpenGL normal map vs the gradient")
    # OpenGL: +Y (green) points up the image, toward row 0. Where the height
    # rises going down the image the slope faces up the image, so green is
    # above 0.5; where it falls, below.
    height = d[..., 0].astype(np.float64)
    down = height[2:, 1:-1] - height[:-2, 1:-1]
    green = gl[1:-1, 1:-1, 1]
    agree = np.concatenate([green[down > 1e-3] > 0.5, green[down < -1e-3] < 0.5])
    check(agree.size > 1000 and agree.mean() > 0.99,
          "OpenGL green agrees with the slope down the image at %.3f of %d pixels" %
          (agree.mean(), agree.size))
    _, dx = read_oiio(os.path.join(cwd, "dx.exr"))
    check(np.max(np.abs(dx[..., 1] - (1 - gl[..., 1]))) < 1e-6 and
          np.array_equal(dx[..., 0], gl[..., 0]), "DirectX flips green only")
    spec, png = read_oiio(os.path.join(cwd, "gl.png"))
    want = np.clip(np.floor(gl.astype(np.float64) * 255 + 0.5), 0, 255)
    check(np.max(np.abs(png.astype(np.float64) - want)) <= 1, "normal map PNG codes")
    check("sRGB" not in [k for k, _ in png_chunks(os.path.join(cwd, "gl.png"))],
          "normal map PNG is data, not sRGB")
    refused(["--normal-map", "0", "-o", "a.png"], ["--normal-map", "greater than 0"])
    refused(["--normal-map", "1", "--dim", "1", "-o", "a.png"], ["--normal-map"])
    refused(["--normal-map", "1", "--pattern", "wood", "-o", "a.png"], ["--normal-map"])
    refused(["--normal-convention", "directx", "-o", "a.png"], ["--normal-convention",
                                                                "--normal-map"])
    refused(["--normal-map", "1", "--normal-convention", "vulkan", "-o", "a.png"],
            ["--normal-convention", "opengl or directx"])
    refused(["--normal-map", "1", "--split", "factorized", "-o", "a.png"], ["--normal-map"])


# --- 4. Exact tiling ----------------------------------------------------------

def seam_ratio(image):
    """The wrap-around step (last column to first, last row to first) over the
    median step between neighbours: about 1 for a seamless tile."""
    image = image.astype(np.float64)
    if image.ndim == 2:
        image = image[..., None]
    inner_x = np.abs(np.diff(image, axis=1)).mean(axis=(0, 2))
    inner_y = np.abs(np.diff(image, axis=0)).mean(axis=(1, 2))
    wrap_x = np.abs(image[:, 0] - image[:, -1]).mean()
    wrap_y = np.abs(image[0] - image[-1]).mean()
    return max(wrap_x / np.median(inner_x), wrap_y / np.median(inner_y))


def check_seamless(args):
    """Renders a --period 8 --tile image to every output kind and checks
    each file, read back by a reader that is not noisegen's, for a seam."""
    cwd = folder()
    render(args + ["--period", "8", "--tile", "-o", "t.npy", "-o", "t.exr", "-o", "t.png",
                   "-o", "t.ktx2"], cwd)
    for name in ["t.npy", "t.exr", "t.png", "t.ktx2"]:
        path = os.path.join(cwd, name)
        if name.endswith(".npy"):
            image = np.load(path)
        elif name.endswith(".ktx2"):
            image = read_ktx2(path)["texels"][0]
        else:
            image = read_oiio(path)[1]
        ratio = seam_ratio(image)
        check(ratio < 2.0, "%s %s: seam %.2f x the median step" % (" ".join(args), name, ratio))


def test_tiling():
    # The measure sees a seam: the render that did not tile (now
    # refused with --period) has one of about 76x without a period. A
    # seamless tile's wrap step is one more step at a lattice line, where
    # gradient noise is steepest: 1.5x the median.
    cwd = folder()
    render(["--hash", "mod61", "--size", "1000x1000", "--scale", "0.0078125", "-o", "s.npy"],
           cwd)
    ratio = seam_ratio(np.load(os.path.join(cwd, "s.npy")))
    check(ratio > 10, "an image that does not tile has a seam of only %.2f" % ratio)
    # Every hash, plain, fractal and pattern, every output kind.
    for hash_name in ["perm", "mod61", "mod289", "pcg"]:
        for shaping in [[], ["--fractal", "fbm", "--octaves", "4"],
                        ["--fractal", "ridged", "--octaves", "3"],
                        ["--pattern", "marble"]]:
            check_seamless(["--hash", hash_name, "--size", "1000x1000"] + shaping)
    # The other families that tile, the same way (value noise: its lattice
    # values wrap like the gradients do; cellular: the feature points of
    # cells reduced mod the period).
    for hash_name in ["mod61", "pcg"]:
        for shaping in [[], ["--fractal", "fbm", "--octaves", "4"]]:
            check_seamless(["--family", "value", "--hash", hash_name, "--size", "512x512"] +
                           shaping)
    for feature in ["f1", "f2f1", "cell"]:
        check_seamless(["--family", "cellular", "--feature", feature, "--size", "512x512"])
    check_seamless(["--family", "cellular", "--hash", "mod61", "--fractal", "fbm", "--octaves",
                    "3", "--size", "512x512"])
    cwd = folder()
    render(["--period", "4", "--size", "256x256", "--tile", "--normal-map", "1", "-o", "n.exr"],
           cwd)
    ratio = seam_ratio(read_oiio(os.path.join(cwd, "n.exr"))[1])
    check(ratio < 2.0, "normal map seam %.2f" % ratio)
    cwd = folder()
    render(["--dim", "3", "--period", "4", "--size", "32x32x32", "--tile", "-o", "v.npy"], cwd)
    volume = np.load(os.path.join(cwd, "v.npy")).astype(np.float64)
    wrap_z = np.abs(volume[0] - volume[-1]).mean()
    inner_z = np.median(np.abs(np.diff(volume, axis=0)).mean(axis=(1, 2)))
    check(wrap_z / inner_z < 2.0, "volume seam along z %.2f" % (wrap_z / inner_z))
    # A tile of 2 periods at a power-of-two scale repeats bit for bit.
    cwd = folder()
    render(["--period", "4", "--size", "128x64", "--scale", "0.0625", "--fractal", "fbm",
            "-o", "two.npy"], cwd)
    two = np.load(os.path.join(cwd, "two.npy"))
    check(np.array_equal(two[:, :64], two[:, 64:]), "two periods are equal")

    refused(["--period", "8", "--size", "1000x1000", "--scale", "0.0078125", "-o", "a.npy"],
            ["--period", "--tile", "whole number"])
    refused(["--pattern", "wood", "--period", "8", "-o", "a.png"], ["--period", "wood"])
    refused(["--pattern", "marble", "--pattern-frequency", "0.3", "--period", "5", "-o",
             "a.png"], ["--period", "marble"])
    # The family that does not tile says why (docs/variants.md "simplex").
    refused(["--family", "simplex", "--period", "8", "-o", "a.npy"], ["--period", "simplex"])
    refused(["--tile", "-o", "a.npy"], ["--tile", "--period"])
    refused(["--tile", "--period", "8", "--scale", "0.5", "-o", "a.npy"], ["--scale", "--tile"])
    refused(["--tile", "--period", "8,4", "--dim", "2", "--size", "64x64", "-o", "a.npy"],
            ["--tile", "--size"])


# --- 5. fBm without lines -----------------------------------------------------

def lattice_rows(image, cell):
    """Mean row-to-row difference at pairs straddling a lattice row over the
    median over every pair (issue 17's measure)."""
    d = np.abs(np.diff(image.astype(np.float64), axis=0)).mean(axis=1)
    at_lines = d[cell - 1::cell]
    return at_lines.mean() / np.median(d)


def test_fbm_lines():
    cwd = folder()
    render(["--size", "1024x1024", "--fractal", "fbm", "--octaves", "6", "--period", "16",
            "--tile", "-o", "f.npy"], cwd)
    image = np.load(os.path.join(cwd, "f.npy"))
    rows = lattice_rows(image, 64)
    columns = lattice_rows(image.T, 64)
    print("fBm lattice rows %.3f, columns %.3f (x the median step)" % (rows, columns))
    check(rows <= 1.3 and columns <= 1.3, "fBm lattice lines: rows %.3f columns %.3f" %
          (rows, columns))


# --- 7. Lookup EXRs for generic importers -------------------------------------

def test_lookup_rgba():
    import json
    cwd = folder()
    r = run(["bake", "--spec", "d3-corner-mod61-quintic-factorized", "-o", "lut.exr"], cwd)
    check(r.returncode == 0, "bake: %s" % r.stderr)
    sidecar = json.load(open(os.path.join(cwd, "lut.json")))
    texture = sidecar["textures"][0]
    check(texture["rgba"] == {"R": "zconst", "G": "zgrad"}, "rgba map %s" % texture["rgba"])
    check([c.get("component") for c in texture["channels"]][:2] == ["R", "G"],
          "channel components %s" % texture["channels"])
    check(texture["binding"]["library"] == 0, "library binding %s" % texture["binding"])
    mapping = ",".join("%s=%s" % item for item in texture["rgba"].items())
    r = subprocess.run(["oiiotool", os.path.join(cwd, "lut.exr"), "--subimage", texture["name"],
                        "--ch", mapping, "-o", os.path.join(cwd, "rgba.exr")],
                       capture_output=True, text=True)
    check(r.returncode == 0, "oiiotool --ch %s: %s" % (mapping, r.stderr))
    spec, rgba = read_oiio(os.path.join(cwd, "rgba.exr"))
    check(spec.channelnames == ("R", "G"), "renamed channels %s" % (spec.channelnames,))
    named = oiio.ImageInput.open(os.path.join(cwd, "lut.exr"))
    nspec = named.spec()
    pixels = np.asarray(named.read_image(oiio.UNKNOWN)).reshape(nspec.height, nspec.width,
                                                                 nspec.nchannels)
    named.close()
    order = [nspec.channelnames.index(texture["rgba"][c]) for c in "RG"]
    check(np.array_equal(rgba, pixels[:, :, order]), "R, G are zconst, zgrad bit for bit")


def main():
    tests = [test_volumes, test_encodings, test_normal_maps, test_tiling, test_fbm_lines,
             test_lookup_rgba]
    chosen = [t for t in tests if len(sys.argv) < 3 or t.__name__ in sys.argv[2:]]
    for test in chosen:
        print("==", test.__name__)
        test()
    return report()


if __name__ == "__main__":
    sys.exit(main())
