#include "request/fields.h"

#include <algorithm>

#include "io/image_writer.h"
#include "run/limits.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using enum Command;
using enum FieldKind;

const std::vector<Command> kVariantCommands{render, eval, emit, bake, analyze};
const std::vector<Command> kShapingCommands{render, eval, emit, analyze};
// A bake takes the fractal sum that split texture pre-bakes.
const std::vector<Command> kBakedShapingCommands{render, eval, emit, bake, analyze};
const std::vector<Command> kDeviceCommands{render, eval, bake, bench, compare, analyze};

std::string rangeText(const NumberRange& range) { return range.text(); }

std::vector<FieldInfo> variantFields() {
  return {
      {"preset", 0, "Variant", text, "NAME", "Preset: " + joinedNames(presets()), "modified",
       kVariantCommands, true},
      {"dim", 0, "Variant", text, "N", "Dimension, 1 to 4", "3", kVariantCommands, true},
      {"family", 0, "Variant", text, "NAME",
       "Noise family: " + joinedNames(families()) + " (default: the preset's)", "",
       kVariantCommands, true},
      {"gradient", 0, "Variant", text, "NAME",
       "Gradient set: " + joinedNames(gradients()) + " (default: the preset's)", "",
       kVariantCommands, true},
      {"hash", 0, "Variant", text, "NAME",
       "Hash: " + joinedNames(hashes()) + " (default: the preset's)", "", kVariantCommands, true},
      {"fade", 0, "Variant", text, "NAME",
       "Fade: " + joinedNames(fades()) + " (default: the preset's)", "", kVariantCommands, true},
      {"split", 0, "Variant", text, "NAME", "Texture/compute split: " + joinedNames(splits()),
       "compute", kVariantCommands, true},
      {"feature", 0, "Variant", text, "NAME", "Cellular noise's output: " + joinedNames(features()),
       "f1", kVariantCommands, true},
      {"metric", 0, "Variant", text, "NAME", "Cellular noise's distance: " + joinedNames(metrics()),
       "euclidean", kVariantCommands, true},
      {"jitter", 0, "Variant", text, "J",
       "Cellular noise: how far feature points move from their cells' centres, " +
           kJitterRange.text() + " (the search stays exact at every jitter)",
       "1", kVariantCommands, true},
      {"seed", 0, "Variant", text, "S", "Seed, 0 to 4294967295 (0 is the reference)", "0",
       kVariantCommands, true},
      {"spec", 0, "Variant", text, "NAME",
       "Canonical variant name, e.g. d3-corner-mod61-quintic-compute; it fixes every axis and "
       "shaping option, so it cannot be combined with them",
       "", kVariantCommands, true},
  };
}

std::vector<FieldInfo> shapingFields() {
  return {
      {"fractal", 0, "Shaping", text, "NAME",
       "Fractal sum: " + joinedNames(fractals()) + " (turbulence with {pattern} marble)", "none",
       kBakedShapingCommands, true},
      {"octaves", 0, "Shaping", text, "N", "Octaves of the fractal sum, " + rangeText(kOctaveRange),
       "4", kBakedShapingCommands, true},
      {"lacunarity", 0, "Shaping", text, "L",
       "Frequency ratio between octaves, " + rangeText(kLacunarityRange), "2",
       kBakedShapingCommands, true},
      {"gain", 0, "Shaping", text, "G", "Amplitude ratio between octaves, " + rangeText(kGainRange),
       "0.5", kBakedShapingCommands, true},
      {"pattern", 0, "Shaping", text, "NAME", "Pattern: " + joinedNames(patterns()), "none",
       kShapingCommands, true},
      {"pattern-frequency", 0, "Shaping", text, "F",
       "Rings (wood, default 1) or veins (marble, default 0.75) per lattice unit, " +
           rangeText(kPatternFrequencyRange),
       "", kShapingCommands, true},
      {"pattern-strength", 0, "Shaping", text, "A",
       "How far the noise moves rings (default 0.35) or veins (default 0.75), " +
           rangeText(kPatternStrengthRange),
       "", kShapingCommands, true},
      {"pattern-axis", 0, "Shaping", text, "AXIS",
       "Wood: the axis the rings go around, x, y or z (z: end grain in the xy plane; x or y: "
       "side grain, planks)",
       "z", kShapingCommands, true},
      {"period", 0, "Shaping", text, "P",
       "Tile: the lattice repeats every P cells (P, or Px,Py,...), 1 to the hash's period "
       "(65536 for a hash without one); a render must span whole periods (see {tile})",
       "", kShapingCommands, true},
      {"derivatives", 0, "Shaping", flag, "",
       "Also output the analytic gradient (extra EXR/NPY channels, eval columns)", "",
       kShapingCommands, true},
  };
}

std::vector<FieldInfo> lookupFields() {
  return {
      {"texels-per-unit",
       0,
       "Lookup textures",
       text,
       "K",
       "Splits texture and factorized: texels per lattice unit of the lookup texture, " +
           std::to_string(kMinTexelsPerUnit) + " to " + std::to_string(kMaxTexelsPerUnit),
       std::to_string(kDefaultTexelsPerUnit),
       {render, eval, bake, analyze},
       false},
      {"texture-format",
       0,
       "Lookup textures",
       text,
       "F",
       "Lookup texture format: float32 (R32F/RG32F/RGBA32F) or float16 (R16F/RG16F/RGBA16F)",
       "float32",
       {render, eval, bake, analyze},
       false},
      {"table-layout",
       0,
       "Lookup textures",
       text,
       "L",
       "Split table: gems (GPU Gems 2 ch. 26: 2D permutation texture + combined "
       "permutation-gradient table) or plain (permutation + gradient tables)",
       "gems",
       {render, eval, bake, emit, analyze},
       true},
      {"lookup",
       0,
       "Lookup textures",
       text,
       "FILE.exr",
       "Texture-based splits: read the lookup textures from this `noisegen bake` EXR instead "
       "of baking them",
       "",
       {render},
       false},
  };
}

std::vector<FieldInfo> renderFields() {
  return {
      {"size",
       0,
       "Plane",
       text,
       "WxH",
       "Image size, each side 1 to " + std::to_string(kMaxRenderSide) +
           "; WxHxD renders a volume of D slices (3D and 4D variants)",
       "512x512",
       {render},
       false},
      {"origin",
       0,
       "Plane",
       text,
       "x,y[,z[,w]]",
       "Position of pixel (0,0) in lattice units; components past the dimension must be 0 or "
       "left out",
       "0,0,0.5,0.5",
       {render},
       false},
      {"scale",
       0,
       "Plane",
       text,
       "S",
       "Lattice units per pixel (> 0)",
       "0.015625",
       {render},
       false},
      {"tile",
       0,
       "Plane",
       flag,
       "",
       "Choose the scale so that the image is exactly one {period} on every axis it spans "
       "(the output tiles seamlessly)",
       "",
       {render},
       false},
      {"region",
       0,
       "Plane",
       text,
       "x0,y0,w,h",
       "Render only this rectangle of the {size} image; tiles from separate runs assemble bit "
       "for bit into the full image",
       "",
       {render},
       false},
      {"max-pixels",
       0,
       "Plane",
       text,
       "N",
       "Refuse renders of more pixels than this, before allocating anything",
       std::to_string(kDefaultMaxPixels),
       {render},
       false},
      {"manifest",
       0,
       "Output",
       text,
       "FILE",
       "JSON manifest of many renders in one run: one Vulkan device, one compile per variant "
       "(docs/cli.md \"Render manifests\")",
       "",
       {render},
       false},
      {"output",
       'o',
       "Output",
       list,
       "FILE",
       "Output file: .exr (float32, channel Y; R,G,B for a pattern; Y,dYdx,... with "
       "{derivatives}), .png (8-bit preview, [-1,1] -> [0,255]), .npy (float32, every "
       "channel) or .ktx2 (a 2D or 3D texture); repeatable",
       "",
       {render},
       false},
  };
}

std::vector<FieldInfo> encodingFields() {
  std::string compressions;
  for (const auto& row : io::exrCompressions())
    compressions += (compressions.empty() ? "" : ", ") + std::string(row.name);
  return {
      {"exr-compression",
       0,
       "Encoding",
       text,
       "NAME",
       "EXR outputs: " + compressions + " (pxr24, b44, dwaa and dwab are lossy)",
       "none",
       {render},
       false},
      {"half",
       0,
       "Encoding",
       flag,
       "",
       "EXR outputs: half-float channels; KTX2 outputs: R16_SFLOAT",
       "",
       {render},
       false},
      {"bit-depth",
       0,
       "Encoding",
       text,
       "N",
       "PNG outputs: 8 or 16 bits per sample (default 8); KTX2 outputs: 8 or 16-bit UNORM "
       "(default float32)",
       "",
       {render},
       false},
      {"range",
       0,
       "Encoding",
       text,
       "auto|MIN,MAX",
       "Integer outputs (PNG, KTX2 with {bit-depth}): the values mapped to 0 and the largest "
       "code; auto takes the rendered minimum and maximum; recorded in the file (default -1,1; "
       "0,1 for turbulence and ridged)",
       "",
       {render},
       false},
      {"atlas",
       0,
       "Encoding",
       text,
       "CxR",
       "Volume as EXR or PNG: an atlas of C columns and R rows of slices, slice k at column "
       "k % C, row k / C (default 1xD, one tall image)",
       "",
       {render},
       false},
      {"normal-map",
       0,
       "Encoding",
       text,
       "STRENGTH",
       "Write a tangent-space normal map of the height STRENGTH * value (lattice units) from "
       "the analytic derivatives, RGB = normal * 0.5 + 0.5, greater than 0 and at most 1000",
       "",
       {render},
       false},
      {"normal-convention",
       0,
       "Encoding",
       text,
       "NAME",
       "Normal map: opengl (+Y, green up the image: Blender, Godot, Unity) or directx (-Y: "
       "Unreal); recorded in the file",
       "opengl",
       {render},
       false},
  };
}

std::vector<FieldInfo> emitFields() {
  return {
      {"as",
       0,
       "Emit",
       text,
       "FORM",
       "shader (a compute shader filling a buffer) or library (includable functions such as "
       "float ng_noise3(vec3))",
       "shader",
       {emit},
       true},
      {"prefix",
       0,
       "Emit",
       text,
       "PREFIX",
       "Library form: the prefix of its function names (ng_noise3 for ng_)",
       "ng_",
       {emit},
       true},
      {"format",
       0,
       "Emit",
       text,
       "FORMAT",
       "glsl, spirv or c-header (default: from -o's extension .glsl/.comp, .spv, .h)",
       "",
       {emit},
       true},
      {"output", 'o', "Output", text, "FILE", "Output file, or - for stdout", "", {emit}, true},
      {"name",
       0,
       "Emit",
       text,
       "NAME",
       "C header: the array's name (default ng_<variant>)",
       "",
       {emit},
       true},
      {"target-env",
       0,
       "Emit",
       text,
       "ENV",
       "vulkan1.0, vulkan1.1, vulkan1.2 or vulkan1.3",
       "vulkan1.0",
       {emit},
       true},
      {"json",
       0,
       "Emit",
       text,
       "FILE",
       "Write binding metadata (JSON) to this path",
       "",
       {emit},
       true},
      {"tables-set",
       0,
       "Emit",
       text,
       "N",
       "Descriptor set of the tables uniform buffer and the lookup textures, 0 to 31",
       "0",
       {emit},
       true},
      {"tables-binding",
       0,
       "Emit",
       text,
       "N",
       "Binding of the tables uniform buffer, 0 to 1023 (default: 1 for shader, 0 for library); "
       "only for variants that read tables",
       "",
       {emit},
       true},
      {"lookup-binding",
       0,
       "Emit",
       text,
       "N",
       "Texture-based splits: binding of the first lookup texture, 0 to 1023 (default: the "
       "tables binding + 1)",
       "",
       {emit},
       true},
      {"set",
       0,
       "Emit",
       text,
       "N|NAME=N,...",
       "Library form: the descriptor set of every resource (N), or of each by name (tables, "
       "or a lookup texture: noise, factor, perm2d, permgrad, grad, perm), 0 to 31",
       "",
       {emit},
       true},
      {"binding",
       0,
       "Emit",
       text,
       "N|NAME=N,...",
       "Library form: the first resource's binding (the others follow), or each one's by name, "
       "0 to 1023 (default: from 0 in the order the header comment lists)",
       "",
       {emit},
       true},
      {"manifest",
       0,
       "Emit",
       text,
       "FILE",
       "JSON manifest of many outputs (docs/build-integration.md)",
       "",
       {emit},
       false},
      {"template-dir",
       0,
       "Emit",
       text,
       "DIR",
       "Read templates from DIR/templates instead of the embedded copies (so depfiles can list "
       "them)",
       "",
       {emit},
       false},
      {"md",
       0,
       "Emit",
       flag,
       "",
       "Write a make-syntax depfile OUT.d next to each output",
       "",
       {emit},
       false},
      {"mf", 0, "Emit", text, "FILE", "Write the depfile to this path", "", {emit}, false},
  };
}

std::vector<FieldInfo> evalFields() {
  return {
      {"input", 'i', "Eval", text, "FILE", "Points file, or - for stdin", "-", {eval}, false},
      {"backend",
       0,
       "Eval",
       text,
       "NAME",
       "cpu (double-precision reference) or vulkan",
       "vulkan",
       {eval},
       false},
  };
}

std::vector<FieldInfo> bakeFields() {
  return {
      {"output",
       'o',
       "Output",
       text,
       "FILE.exr",
       "Output .exr (one part per texture, named channels); the sidecar goes next to it with "
       "extension .json",
       "",
       {bake},
       false},
  };
}

// The variants a command measures (bench: times, stats: compiler
// statistics): --spec, --matrix and a user's --custom function.
std::vector<FieldInfo> matrixFields(Command command, const std::string& group,
                                    const std::string& verb, const std::string& what) {
  return {
      {"spec",
       0,
       group,
       list,
       "NAME",
       "Canonical variant name to " + verb +
           "; repeatable (default: every preset in dims 1-4 and every valid split)",
       "",
       {command},
       false},
      {"matrix",
       0,
       group,
       text,
       "FILE",
       "JSON file holding an array of canonical variant names to " + verb,
       "",
       {command},
       false},
      {"custom",
       0,
       group,
       text,
       "FILE",
       "GLSL file defining float NAME(vecN p), " + what + " in the same harness as row custom:NAME",
       "",
       {command},
       false},
      {"entry",
       0,
       group,
       text,
       "NAME",
       "Function to " + verb + " in the {custom} file",
       "",
       {command},
       false},
      {"dim",
       0,
       group,
       text,
       "N",
       "Dimension N of the {custom} function's vecN argument, 1 to 4",
       "3",
       {command},
       false},
  };
}

std::vector<FieldInfo> benchFields() {
  std::vector<FieldInfo> out = matrixFields(bench, "Bench", "time", "timed");
  std::vector<FieldInfo> rest{
      {"cpu-peers",
       0,
       "Bench",
       flag,
       "",
       "Also time CPU noise on the same grid (noisegen's reference, glm::perlin, glm::simplex, "
       "stb_perlin_noise3, libnoise Perlin), on 1 thread and on all hardware threads",
       "",
       {bench},
       false},
      {"size",
       0,
       "Bench",
       text,
       "WxH",
       "Samples per render, each side 1 to " + std::to_string(kMaxBenchSide),
       "2048x2048",
       {bench},
       false},
      {"repeat", 0, "Bench", text, "N", "Timed runs per variant, 1 to 1000", "5", {bench}, false},
      {"interleave",
       0,
       "Bench",
       flag,
       "",
       "Time the rows (variants, --custom, --cpu-peers) in rounds, one run of each per round "
       "after every warm-up, instead of each row's runs back to back: a slow stretch of a "
       "shared machine then falls on every row alike",
       "",
       {bench},
       false},
      {"warmup",
       0,
       "Bench",
       text,
       "N",
       "Untimed runs before the timed ones, 0 to 1000",
       "1",
       {bench},
       false},
      {"json",
       0,
       "Bench",
       text,
       "FILE",
       "Write the results as JSON (bench/plot.py reads it)",
       "",
       {bench},
       false},
      {"csv", 0, "Bench", text, "FILE", "Write the results as CSV", "", {bench}, false},
  };
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

// noisegen stats (docs/gpu-cost.md): forms, GPU families, outputs.
std::vector<FieldInfo> statsFields() {
  std::vector<FieldInfo> out = matrixFields(stats, "Stats", "measure", "measured");
  std::vector<FieldInfo> rest{
      {"form",
       0,
       "Stats",
       list,
       "NAME",
       "Shader form: render (lavapipe's render shader, runs of 16 pixels), gpu (the render "
       "shader shaped for GPUs, {render-form} gpu) or library (the function called once); "
       "repeatable (default: all three)",
       "",
       {stats},
       false},
      {"family",
       0,
       "Stats",
       list,
       "NAME",
       "AMD GPU family to compile for (RADV_FORCE_FAMILY), e.g. vega10, navi21, gfx1100; "
       "repeatable; all: every family (default: vega10, navi21, gfx1100; `noisegen list families` "
       "lists them)",
       "",
       {stats},
       false},
      {"json", 0, "Stats", text, "FILE", "Write the results as JSON", "", {stats}, false},
      {"csv", 0, "Stats", text, "FILE", "Write the results as CSV", "", {stats}, false},
      {"disasm",
       0,
       "Stats",
       text,
       "DIR",
       "Write each pipeline's disassembly to DIR/<variant>.<form>.<family>.s",
       "",
       {stats},
       false},
  };
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

std::vector<FieldInfo> compareFields() {
  return {
      {"output",
       'o',
       "Output",
       text,
       "FILE",
       "Output image (.png, .exr or .npy)",
       "",
       {compare},
       false},
      {"panel",
       0,
       "Figure",
       text,
       "N",
       "Panel size in pixels, " + std::to_string(kMinPanel) + " to " + std::to_string(kMaxPanel),
       "256",
       {compare},
       false},
      {"origin",
       0,
       "Figure",
       text,
       "x,y,z",
       "Position of each panel's pixel (0,0)",
       "0,0,0.5",
       {compare},
       false},
      {"scale",
       0,
       "Figure",
       text,
       "S",
       "Lattice units per pixel (> 0)",
       "0.03125",
       {compare},
       false},
      {"shaping",
       0,
       "Figure",
       flag,
       "",
       "Render the shaping figure instead (the paper's 'Using noise' panels): 3D noise, 3D "
       "turbulence, wood, marble",
       "",
       {compare},
       false},
      {"families",
       0,
       "Figure",
       flag,
       "",
       "Render the families figure instead: gradient (modified), value, simplex and ashima "
       "noise side by side, 3D",
       "",
       {compare},
       false},
  };
}

std::vector<FieldInfo> analyzeFields() {
  const std::string side =
      std::to_string(kMinAnalyzeSide) + " to " + std::to_string(kMaxAnalyzeSide);
  return {
      {"size",
       0,
       "Sample",
       text,
       "WxH",
       "Each slice, each side " + side,
       "2048x2048",
       {analyze},
       false},
      {"slices",
       0,
       "Sample",
       text,
       "N",
       "Slices averaged, 1 to " + std::to_string(kMaxAnalyzeSlices) +
           " (slice k at origin + k (37, 53, 7, 3)); slices x width x height at most " +
           std::to_string(kMaxAnalyzeSamples),
       "4",
       {analyze},
       false},
      {"scale",
       0,
       "Sample",
       text,
       "S",
       "Lattice units per pixel, greater than 0 and at most 1",
       "0.0625",
       {analyze},
       false},
      {"origin",
       0,
       "Sample",
       text,
       "x,y[,z[,w]]",
       "Slice 0's pixel (0,0); each component within +-1e6",
       "0,0,0.5,0.5",
       {analyze},
       false},
      {"cutoff",
       0,
       "Measures",
       text,
       "F",
       "Report the energy above F cycles per lattice unit; greater than 0 and at most the "
       "Nyquist frequency 0.5 / {scale}",
       "1",
       {analyze},
       false},
      {"bins",
       0,
       "Measures",
       text,
       "N",
       "Histogram bins over [-1.5, 1.5), " + std::to_string(kMinHistogramBins) + " to " +
           std::to_string(kMaxHistogramBins),
       "60",
       {analyze},
       false},
      {"max-period",
       0,
       "Measures",
       text,
       "P",
       "Longest period searched, " + std::to_string(kMinAnalyzePeriod) + " to " +
           std::to_string(kMaxAnalyzePeriod) + " lattice units",
       "1024",
       {analyze},
       false},
      {"json",
       0,
       "Output",
       text,
       "FILE",
       "Write every number as JSON to FILE (- : to stdout, instead of the table)",
       "",
       {analyze},
       false},
      {"png",
       0,
       "Output",
       text,
       "FILE.png",
       "Write the one-picture report (slice, log spectrum, radial spectrum, histogram)",
       "",
       {analyze},
       false},
      {"hashes",
       0,
       "Hashes",
       flag,
       "",
       "Measure every hash of the registry instead (distinct values, digit bias, avalanche, "
       "corner-gradient use) for {dim} and {seed}",
       "",
       {analyze},
       false},
      {"hash-stream",
       0,
       "Hashes",
       text,
       "NAME",
       "Write this hash's output stream over the {dim} lattice to {output} (for dieharder)",
       "",
       {analyze},
       false},
      {"words",
       0,
       "Hashes",
       text,
       "N",
       "32-bit words of {hash-stream}: 1 to " + std::to_string(kMaxHashStreamWords) +
           " into a file; with -o -, 0 streams until the reader stops",
       "0",
       {analyze},
       false},
      {"output",
       'o',
       "Hashes",
       text,
       "FILE",
       "The file of {hash-stream}, or - for stdout",
       "",
       {analyze},
       false},
  };
}

std::vector<FieldInfo> commonFields() {
  return {
      {"device", 0, "Device", text, "D",
       "Vulkan device: index or name substring from `noisegen list devices` (default: lavapipe "
       "when present)",
       "", kDeviceCommands, false},
      {"optimize",
       'O',
       "Device",
       flag,
       "",
       "Run the SPIRV-Tools optimizer",
       "",
       {render, emit, bench, stats},
       true},
      {"render-form",
       0,
       "Device",
       text,
       "FORM",
       "Render shader: auto (runs on a CPU device, gpu on a GPU), runs "
       "(templates/main/render.comp, "
       "runs of 16 pixels with rows padded, tuned for lavapipe) or gpu "
       "(templates/main/render_gpu.comp, a store per value, rows unpadded); the values are the "
       "same",
       "auto",
       {render, bench},
       false},
      {"render-form",
       0,
       "Device",
       text,
       "FORM",
       "With {as} shader: runs (templates/main/render.comp, lavapipe's form) or gpu "
       "(templates/main/render_gpu.comp, the form GPUs render with)",
       "runs",
       {emit},
       true},
      {"timings",
       0,
       "Device",
       flag,
       "",
       "Print the time of each stage (render: generate, compile, pipeline, GPU, wall; emit: "
       "each output)",
       "",
       {render, emit},
       false},
      // bench has none: it times the compile, so it never reads the cache.
      {"no-cache",
       0,
       "Device",
       flag,
       "",
       "Compile the shaders again instead of reusing the SPIR-V cached under "
       "$XDG_CACHE_HOME/noisegen (also NOISEGEN_NO_CACHE=1)",
       "",
       {render, eval, bake, compare, emit, analyze},
       false},
  };
}

std::vector<FieldInfo> buildTable() {
  std::vector<FieldInfo> out;
  for (auto part : {variantFields(), shapingFields(), lookupFields(), renderFields(),
                    encodingFields(), emitFields(), evalFields(), bakeFields(), benchFields(),
                    statsFields(), compareFields(), analyzeFields(), commonFields()}) {
    out.insert(out.end(), part.begin(), part.end());
  }
  return out;
}

bool takes(const FieldInfo& info, Command command) {
  return std::find(info.commands.begin(), info.commands.end(), command) != info.commands.end();
}

}  // namespace

std::span<const FieldInfo> requestFields() {
  static const std::vector<FieldInfo> table = buildTable();
  return table;
}

const FieldInfo* findField(Command command, std::string_view name) {
  for (const FieldInfo& info : requestFields()) {
    if (info.name == name && takes(info, command)) return &info;
  }
  return nullptr;
}

std::vector<const FieldInfo*> fieldsOf(Command command) {
  std::vector<const FieldInfo*> out;
  for (const FieldInfo& info : requestFields()) {
    if (takes(info, command)) out.push_back(&info);
  }
  return out;
}

std::string_view commandName(Command command) {
  switch (command) {
    case render:
      return "render";
    case eval:
      return "eval";
    case emit:
      return "emit";
    case bake:
      return "bake";
    case bench:
      return "bench";
    case compare:
      return "compare";
    case analyze:
      return "analyze";
    case stats:
      break;
  }
  return "stats";
}

void Fields::add(std::string name, std::string text) {
  values_.emplace_back(std::move(name), std::move(text));
}

bool Fields::given(std::string_view name) const {
  return std::any_of(values_.begin(), values_.end(),
                     [&](const auto& entry) { return entry.first == name; });
}

std::string Fields::text(std::string_view name) const {
  for (auto it = values_.rbegin(); it != values_.rend(); ++it) {
    if (it->first == name) return it->second;
  }
  const FieldInfo* info = findField(command_, name);
  return info != nullptr ? info->defaultText : std::string();
}

std::vector<std::string> Fields::all(std::string_view name) const {
  std::vector<std::string> out;
  for (const auto& [key, value] : values_) {
    if (key == name) out.push_back(value);
  }
  return out;
}

std::vector<std::string> Fields::givenNames() const {
  std::vector<std::string> out;
  for (const auto& entry : values_) {
    if (std::find(out.begin(), out.end(), entry.first) == out.end()) out.push_back(entry.first);
  }
  return out;
}

}  // namespace noisegen
