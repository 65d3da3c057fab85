#include "bench/gpu_bench.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <memory>

#include "gen/embedded_templates.h"
#include "gen/generate.h"
#include "run/renderer.h"
#include "vk/buffer.h"
#include "vk/compute.h"

namespace noisegen::bench {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double sum(std::span<const float> values) {
  double total = 0;
  for (float value : values) total += value;
  return total;
}

bool isIdentifier(const std::string& name) {
  if (name.empty()) return false;
  const auto alpha = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (!alpha(name[0])) return false;
  return std::all_of(name.begin(), name.end(), [&](char c) { return alpha(c) || digit(c); });
}

// The user's file may begin with its own #version line; the generated shader
// supplies one, so the line is commented out (keeping line numbers).
std::string withoutVersionLine(std::string source) {
  std::size_t start = 0;
  while (start < source.size()) {
    const std::size_t end = std::min(source.find('\n', start), source.size());
    const std::size_t text = source.find_first_not_of(" \t\r", start);
    if (text != std::string::npos && text < end) {
      if (source.compare(text, 8, "#version") == 0) source.insert(text, "// ");
      break;
    }
    start = end + 1;
  }
  return source;
}

const char* positionType(int dim) {
  switch (dim) {
    case 1:
      return "float";
    case 2:
      return "vec2";
    case 3:
      return "vec3";
    default:
      return "vec4";
  }
}

const char* positionSwizzle(int dim) {
  switch (dim) {
    case 1:
      return "p.x";
    case 2:
      return "p.xy";
    case 3:
      return "p.xyz";
    default:
      return "p";
  }
}

}  // namespace

Plane benchPlane(const BenchOptions& options) {
  Plane plane;
  plane.width = options.width;
  plane.height = options.height;
  plane.origin = glm::dvec4(0.0, 0.0, 0.5, 0.5);
  plane.scale = 1.0 / 64.0;
  return plane;
}

namespace {

// A renderer's row: each run renders the bench plane, timed by the queue's
// timestamp queries where it has them, else by the dispatches' wall time;
// the last run's values give the checksum. A shader with specialization
// constants builds its pipeline for the plane at the first render
// (Renderer::pipelineFor, in the warm-up), so the pipeline time is read after
// the runs.
TimedRow rendererRow(Renderer renderer, const vk::Context& context, const BenchOptions& options,
                     Row row) {
  const bool timestamps = context.timestampPeriodNs() > 0;
  row.backend = Backend::gpu;
  row.timer = timestamps ? "timestamps" : "wall";
  auto shared = std::make_shared<Renderer>(std::move(renderer));
  const Plane plane = benchPlane(options);
  TimedRow timed;
  timed.row = std::move(row);
  timed.run = [shared, plane, timestamps](Row& out, bool last) -> Result<double> {
    const RenderTimings before = shared->timings();
    double checksum = 0;
    NG_TRY(shared->render(plane, [&](int, int, std::span<const float> values) -> Status {
      if (last) checksum += sum(values);
      return okStatus();
    }));
    const RenderTimings& after = shared->timings();
    if (last) out.checksum = checksum;
    return timestamps ? after.gpuMs - before.gpuMs : after.dispatchWallMs - before.dispatchWallMs;
  };
  timed.finish = [shared](Row& out) { out.pipelineMs = shared->timings().pipelineMs; };
  return timed;
}

}  // namespace

Result<TimedRow> prepareVariant(const vk::Context& context, const Variant& variant,
                                const BenchOptions& options) {
  auto renderer =
      Renderer::create(context, variant, options.compile, {}, nullptr, options.renderForm);
  if (!renderer) return renderer.error();
  Row row;
  row.name = canonicalName(variant);
  row.dim = variant.dim;
  row.generateCompileMs = renderer->timings().generateMs + renderer->timings().compileMs;
  return rendererRow(std::move(*renderer), context, options, std::move(row));
}

Result<Row> benchVariant(const vk::Context& context, const Variant& variant,
                         const BenchOptions& options) {
  auto timed = prepareVariant(context, variant, options);
  if (!timed) return timed.error();
  return timeAlone(std::move(*timed), options);
}

namespace {

// GLSL for rowStride(width) of run/renderer.h.
std::string rowStrideGlsl() {
  const std::string mask = std::to_string(kColumnsPerInvocation - 1);
  return "((ng_params.width + " + mask + "u) & ~" + mask + "u)";
}

}  // namespace

Status checkCustomFunction(const CustomFunction& function) {
  if (!isIdentifier(function.entry) || function.entry == "main" ||
      function.entry.rfind("gl_", 0) == 0) {
    return usageError(field("entry") + " '" + function.entry +
                      "': expected the name of a GLSL function (letters, digits, '_'; not main)");
  }
  if (function.dim < kMinDim || function.dim > kMaxDim) {
    return usageError(field("dim") + " " + std::to_string(function.dim) +
                      ": dimension must be 1 to 4");
  }
  return okStatus();
}

std::string customPositionType(int dim) { return positionType(dim); }

std::string customFunctionSource(const CustomFunction& function) {
  std::string out = "#line 1 \"" + function.sourceName + "\"\n";
  out += withoutVersionLine(function.source);
  if (!out.empty() && out.back() != '\n') out += '\n';
  return out;
}

// An embedded template the render shaders share: templates/main/plane.glsl
// (how they read the plane) and templates/main/output.glsl (how they store).
std::string_view embeddedTemplate(std::string_view name) {
  for (const EmbeddedFile& file : embeddedTemplates()) {
    if (file.name == name) return file.contents;
  }
  return {};
}

Result<std::string> generateCustomGlsl(const CustomFunction& function, bool wideStores) {
  NG_TRY(checkCustomFunction(function));
  const std::string type = positionType(function.dim);
  std::string out = "#version 450\n";
  out += "#extension GL_GOOGLE_cpp_style_line_directive : require\n";
  if (wideStores) out += "#extension GL_ARB_gpu_shader_int64 : require\n";
  out += "// Generated by noisegen " NOISEGEN_VERSION " bench: custom function float " +
         function.entry + "(" + type + " p) from " + function.sourceName + "\n";
  out += customFunctionSource(function);
  out += "#line 1 \"noisegen-bench-custom-main\"\n";
  out += "layout(local_size_x = " + std::to_string(kLocalSizeX) +
         ", local_size_y = " + std::to_string(kLocalSizeY) + ") in;\n";
  // The render shaders' plane (push constants read before main's first branch).
  out += "#line 1 \"templates/main/plane.glsl\"\n";
  out += embeddedTemplate("templates/main/plane.glsl");
  // The render shaders' stores (a vec4 at a time, 64-bit pairs with wide stores).
  if (wideStores) out += "#define NG_WIDE_STORES 1\n";
  out += "#line 1 \"templates/main/output.glsl\"\n";
  out += embeddedTemplate("templates/main/output.glsl");
  out += "#line 1 \"noisegen-bench-custom-position\"\n";
  out +=
      "vec4 ng_position(uint column, uint row) {\n"
      "  return vec4(ng_params.originCell) + ng_params.originFrac +\n"
      "         ng_params.stepX * float(column + ng_params.firstColumn) +\n"
      "         ng_params.stepY * float(row + ng_params.firstRow);\n"
      "}\n"
      "float ng_custom(vec4 p) { return " +
      function.entry + "(" + positionSwizzle(function.dim) +
      "); }\n"
      // The output layout of templates/main/render.comp: kColumnsPerInvocation
      // pixels per invocation, stored as vec4s, rows padded to whole runs.
      "void main() {\n"
      "  ng_read_plane();\n"
      "  uint row = gl_GlobalInvocationID.y;\n"
      "  uint first = gl_GlobalInvocationID.x * " +
      std::to_string(kColumnsPerInvocation) +
      "u;\n"
      "  if (row >= ng_params.rows || first >= ng_params.width) return;\n"
      "  uint quad = (row * " +
      rowStrideGlsl() + " + first) >> 2u;\n";
  static_assert(kColumnsPerInvocation == 16, "the harness stores a run as ng_store_run16 does");
  out += "  ng_store_run16(quad";
  for (int q = 0; q < kColumnsPerInvocation / 4; ++q) {
    out += ",\n                 vec4(";
    for (int k = 0; k < 4; ++k) {
      out += std::string(k ? ", " : "") + "ng_custom(ng_position(first + " +
             std::to_string(4 * q + k) + "u, row))";
    }
    out += ")";
  }
  out += ");\n}\n";
  return out;
}

Result<TimedRow> prepareCustom(const vk::Context& context, const CustomFunction& function,
                               const BenchOptions& options) {
  Row row;
  row.name = "custom:" + function.entry;
  row.dim = function.dim;

  auto start = Clock::now();
  auto glsl = generateCustomGlsl(function, context.shaderInt64());
  if (!glsl) return glsl.error();
  auto spirv = compileCompute(*glsl, function.sourceName, options.compile);
  if (!spirv) {
    return runtimeError(field("custom") + " " + function.sourceName + ": expected float " +
                        function.entry + "(" + positionType(function.dim) + " p); " +
                        spirv.error().message);
  }
  row.generateCompileMs = millisecondsSince(start);

  Variant variant;
  variant.dim = function.dim;
  auto renderer = Renderer::createFromSpirv(context, *spirv, variant);
  if (!renderer) return renderer.error();
  return rendererRow(std::move(*renderer), context, options, std::move(row));
}

Result<Row> benchCustom(const vk::Context& context, const CustomFunction& function,
                        const BenchOptions& options) {
  auto timed = prepareCustom(context, function, options);
  if (!timed) return timed.error();
  return timeAlone(std::move(*timed), options);
}

}  // namespace noisegen::bench
