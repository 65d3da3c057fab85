// Times variants on a Vulkan device: a registry variant through Renderer, or a
// user's GLSL function `float NAME(vecN p)` wrapped in the same render main.
// Each is built once, run `warmup` times untimed (lavapipe compiles the
// pipeline's code at its first dispatch), then `repeat` times, each run's GPU
// time read from the dispatcher's timestamp queries: one row's runs back to
// back, or all rows' in rounds (timed_row.h).
#pragma once

#include <string>

#include "bench/report.h"
#include "bench/timed_row.h"
#include "compile/compile.h"
#include "run/plane.h"
#include "run/render_form.h"
#include "run/renderer.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/context.h"

namespace noisegen::bench {

struct BenchOptions {
  int width = 2048;
  int height = 2048;
  int warmup = 1;
  int repeat = 5;
  CompileOptions compile;
  // Registry variants' render shader (run/render_form.h); custom functions
  // always run in render.comp's layout of 16 pixels per invocation.
  RenderForm renderForm = RenderForm::automatic;
  // Every row timed in rounds (timeInterleaved), not one after another.
  bool interleave = false;
};

// The plane every row samples, GPU and CPU alike: the render defaults (origin
// (0, 0, 0.5, 0.5), 1/64 lattice unit per pixel), so 3D rows are the slice z = 0.5.
Plane benchPlane(const BenchOptions& options);

// Generates and compiles one registry variant.
Result<TimedRow> prepareVariant(const vk::Context& context, const Variant& variant,
                                const BenchOptions& options);

// Generates, compiles and times one registry variant: its warm-up, then its
// repeats back to back.
Result<Row> benchVariant(const vk::Context& context, const Variant& variant,
                         const BenchOptions& options);

struct CustomFunction {
  std::string source;      // GLSL defining `float <entry>(vecN p)` (a #version line is ignored)
  std::string sourceName;  // names the source in compile errors, e.g. the file path
  std::string entry;
  int dim = 3;
};

// A bad entry name or dimension: a usage error naming --entry or --dim.
Status checkCustomFunction(const CustomFunction& function);

// "float", "vec2", "vec3" or "vec4": the custom function's argument.
std::string customPositionType(int dim);

// The user's source as the generated shaders include it: after a #line
// naming the file, with its own #version line commented out (line numbers
// kept), ending in a newline. (`noisegen stats` wraps it in other mains.)
std::string customFunctionSource(const CustomFunction& function);

// The compute shader around a custom function: the push-constant block and
// output binding 0 of templates/main/render.comp, and a main that passes the
// entry one float position, vec(originCell) + originFrac + stepX * i + stepY * j.
// A bad entry name or dimension is a usage error naming --entry or --dim.
// wideStores: the render shaders' 64-bit stores (GlslOptions::wideStores),
// for a device with shaderInt64, so the harness costs what theirs does.
Result<std::string> generateCustomGlsl(const CustomFunction& function, bool wideStores = false);

// Compiles a custom function; its row is named "custom:<entry>".
Result<TimedRow> prepareCustom(const vk::Context& context, const CustomFunction& function,
                               const BenchOptions& options);

// Compiles and times a custom function, its repeats back to back.
Result<Row> benchCustom(const vk::Context& context, const CustomFunction& function,
                        const BenchOptions& options);

}  // namespace noisegen::bench
