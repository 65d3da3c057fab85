// The shaders `noisegen stats` compiles for one variant or custom function,
// one per form, each with the pipeline layout it needs and the number of
// samples one invocation produces (the divisor of the per-sample figures).
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "bench/gpu_bench.h"
#include "gen/generate.h"
#include "util/result.h"
#include "variant/variant.h"
#include "vk/pipeline_stats.h"

namespace noisegen::stats {

enum class Form {
  render,   // the render shader of lavapipe's choice: runs of 16 pixels (render.comp)
  gpu,      // the render shader shaped for GPUs (render_gpu.comp: runs, a store per value)
  library,  // the library function called once per invocation in a minimal shader
};

struct FormInfo {
  Form value;
  std::string_view name;
  std::string_view description;
};

std::span<const FormInfo> forms();
const FormInfo& info(Form form);
std::optional<Form> findForm(std::string_view name);
std::string joinedFormNames();

struct StatsShader {
  std::string glsl;
  std::string sourceName;  // names the source in compile errors
  std::string mainName;    // what wraps the noise, e.g. "templates/main/render.comp"
  vk::PipelineLayoutDescription layout;
  int samplesPerInvocation = 1;
  // Passes per invocation of the code inside one loop and inside two. Known
  // for the render forms on render's default plane (64 pixels per lattice
  // unit from the origin, so each run lies in one cell: the cell loop runs
  // once and the pixel loop once per pixel); elsewhere ACO's own assumption,
  // 8 passes per loop level.
  std::array<double, 2> loopPasses{8.0, 64.0};
};

// A registry variant in `form`. Texture-based splits declare their lookup
// textures' samplers (in `tableLayout` for split table).
Result<StatsShader> variantShader(const Variant& variant, Form form,
                                  TableLayout tableLayout = TableLayout::gems);

// A user's `float ENTRY(vecN p)` in `form`: render is bench's harness (16
// pixels per invocation, render.comp's layout), gpu one pixel per
// invocation, library the call-once shader noisegen's library form gets.
Result<StatsShader> customShader(const bench::CustomFunction& function, Form form);

}  // namespace noisegen::stats
