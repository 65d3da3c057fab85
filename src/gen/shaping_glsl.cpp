#include "gen/shaping_glsl.h"

#include <algorithm>
#include <charconv>

#include "gen/assembly.h"
#include "gen/generate.h"
#include "ref/shaped.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

std::string ivec4Literal(const std::array<int, 4>& v) {
  return "ivec4(" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ", " +
         std::to_string(v[2]) + ", " + std::to_string(v[3]) + ")";
}

}  // namespace

std::string glslFloat(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value));
  std::string text = ec == std::errc() ? std::string(buffer, ptr) : "0";
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string shapingPreamble(const Variant& variant, const GlslOptions& options) {
  const Shaping& s = variant.shaping;
  if (!isShaped(s)) return "";
  std::string out;
  const auto define = [&](const std::string& name, const std::string& value) {
    out += "#define " + name + " " + value + "\n";
  };
  define("NG_SHAPED", "1");
  define("NG_CHANNELS", std::to_string(outputChannels(s, variant.dim)));
  define("NG_DERIVATIVES", s.derivatives ? "1" : "0");
  define("NG_PERIODIC", hasPeriod(s) ? "1" : "0");
  define("NG_PERIOD", ivec4Literal(s.period));
  define("NG_FRACTAL_" + macroName(fractalName(s.fractal)), "1");
  if (s.fractal != Fractal::none) {
    double norm = 0.0, amplitude = 1.0;
    for (int k = 0; k < s.octaves; ++k, amplitude *= s.gain) norm += amplitude;
    std::array<int, 4> modulus{0, 0, 0, 0};
    for (int axis = 0; axis < variant.dim; ++axis) {
      modulus[static_cast<std::size_t>(axis)] =
          hasPeriod(s) ? s.period[static_cast<std::size_t>(axis)] : latticePeriod(variant);
    }
    define("NG_OCTAVES", std::to_string(s.octaves));
    define("NG_LACUNARITY", glslFloat(s.lacunarity));
    define("NG_LACUNARITY_INT", std::to_string(integerLacunarity(s)));
    define("NG_GAIN", glslFloat(s.gain));
    define("NG_FRACTAL_NORM", glslFloat(norm));
    define("NG_CELL_MODULUS", ivec4Literal(modulus));
    const auto& shift = ref::kOctaveShift;
    define("NG_OCTAVE_SHIFT", "vec4(" + glslFloat(shift[0]) + ", " + glslFloat(shift[1]) + ", " +
                                  glslFloat(shift[2]) + ", " + glslFloat(shift[3]) + ")");
  }
  // The runs form (gen/assembly.h shapedRuns()) hashes a nested chain's inner
  // levels once per octave and run (templates/shaping/runs.glsl).
  if (options.form == ShaderForm::shader && shapedRuns(variant)) {
    define("NG_RUN_NESTED", info(variant.hash).nested ? "1" : "0");
    define("NG_UNROLLED_FINE_OCTAVES", std::to_string(kUnrolledFineOctaves));
  }
  define("NG_PATTERN", s.pattern != Pattern::none ? "1" : "0");
  if (s.pattern != Pattern::none) {
    define("NG_PATTERN_" + macroName(patternName(s.pattern)), "1");
    define("NG_PATTERN_FREQUENCY", glslFloat(s.frequency));
    define("NG_PATTERN_STRENGTH", glslFloat(s.strength));
    if (s.pattern == Pattern::wood) define("NG_PATTERN_AXIS", std::to_string(s.patternAxis));
  }
  if (options.form == ShaderForm::library) {
    const std::string dim = std::to_string(variant.dim);
    define("NG_ENTRY_D", options.prefix + "noise" + dim + "d");
    define("NG_ENTRY_PATTERN", options.prefix + "pattern" + dim);
  }
  return out;
}

}  // namespace noisegen
