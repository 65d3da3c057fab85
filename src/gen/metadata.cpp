#include "gen/metadata.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>

#include "gen/assembly.h"
#include "gen/library_form.h"
#include "gen/specialization.h"
#include "gen/split_glsl.h"
#include "variant/registry.h"

namespace noisegen {
namespace {

using Json = nlohmann::ordered_json;

Json binding(int set, int number, const char* kind, const char* block, const std::string& content) {
  return Json{
      {"set", set}, {"binding", number}, {"kind", kind}, {"block", block}, {"content", content}};
}

Json tablesBinding(const GlslOptions& options) {
  const int number =
      options.tablesBinding >= 0 ? options.tablesBinding : tablesBinding(options.form);
  Json entry = binding(options.tablesSet, number, "uniform_buffer", "NgTables",
                       "noise tables: uvec4 perm[64] (Perlin's permutation, entry i in "
                       "component i % 4 of perm[i / 4]) then vec4 sphere[256] (the sphere "
                       "gradients of this dimension), std140, 5120 bytes");
  entry["bytes"] = 5120;
  return entry;
}

Json pushConstant(const char* name, int offset, const char* type) {
  return Json{{"name", name}, {"offset", offset}, {"type", type}};
}

}  // namespace

std::string targetEnvName(TargetEnv target) {
  switch (target) {
    case TargetEnv::vulkan1_0:
      return "vulkan1.0";
    case TargetEnv::vulkan1_1:
      return "vulkan1.1";
    case TargetEnv::vulkan1_2:
      return "vulkan1.2";
    case TargetEnv::vulkan1_3:
      break;
  }
  return "vulkan1.3";
}

std::string bindingMetadata(const Variant& variant, const GlslOptions& options, TargetEnv target) {
  Json out;
  out["noisegen_version"] = NOISEGEN_VERSION;
  out["variant"] = canonicalName(variant);
  out["dim"] = variant.dim;
  // The family is named where it is not gradient noise (whose metadata
  // predates the families and keeps its bytes).
  if (variant.family != Family::gradient) out["family"] = std::string(info(variant.family).name);
  const int period = latticePeriod(variant);
  out["period"] = period > 0 ? Json(period) : Json(nullptr);
  // |noise| <= dim with corner gradients, <= 1 for value noise
  // (docs/variants.md); others have no closed-form bound and are omitted
  // rather than guessed.
  if (const double bound = info(variant.family).absBound(variant); bound > 0.0) {
    // Whole bounds as integers (the bytes they had); cellular noise's F2 bound is not whole.
    out["abs_bound"] = bound == std::floor(bound) ? Json(static_cast<int>(bound)) : Json(bound);
  }
  Json bindings = Json::array();
  if (options.form == ShaderForm::library) {
    out["form"] = "library";
    const std::string entry = options.prefix + "noise" + std::to_string(variant.dim);
    out["functions"] = Json::array({entry, entry + "_cell"});
    if (variant.shaping.derivatives) out["functions"].push_back(entry + "d");
    if (variant.shaping.pattern != Pattern::none) {
      out["functions"].push_back(options.prefix + "pattern" + std::to_string(variant.dim));
    }
  } else {
    out["form"] = "shader";
    out["target_env"] = targetEnvName(target);
    out["entry_point"] = "main";
    out["local_size"] = Json::array({kLocalSizeX, kLocalSizeY, 1});
    const int channels = outputChannels(variant.shaping, variant.dim);
    bindings.push_back(binding(
        0, 0, "storage_buffer", std::string(info(ShaderForm::shader).bindings[0].block).c_str(),
        channels == 1 ? "output: one float per pixel, row-major; row j starts at float "
                        "j * row_stride"
                      : "output: " + std::to_string(channels) +
                            " floats per pixel (channels), row-major; row j starts at "
                            "float j * row_stride"));
    out["channels"] = channelNames(variant.shaping, variant.dim);
    // render_gpu.comp (ShaderForm::gpuShader) does not pad its rows.
    // (Variants with their own render shader use it in both forms.)
    const bool gpuForm =
        options.form == ShaderForm::gpuShader && ownRenderTemplate(variant).empty();
    if (options.form == ShaderForm::gpuShader) out["render_form"] = "gpu";
    // Shaped variants in runs (render_shaped_runs.comp) pad like render.comp.
    const bool shapedRunsForm = options.form == ShaderForm::shader && shapedRuns(variant);
    const bool onePixel = isShaped(variant.shaping) && !shapedRunsForm;
    const std::string perPixel = channels == 1 ? "" : ", times " + std::to_string(channels);
    out["row_stride"] = onePixel || gpuForm
                            ? "width * " + std::to_string(channels) + " floats"
                            : "width rounded up to a multiple of " +
                                  std::to_string(kColumnsPerInvocation) + perPixel + " floats";
    out["push_constants"] = Json::array({
        pushConstant("originCell", 0, "ivec4"),
        pushConstant("originFrac", 16, "vec4"),
        pushConstant("stepX", 32, "vec4"),
        pushConstant("stepY", 48, "vec4"),
        pushConstant("width", 64, "uint"),
        pushConstant("rows", 68, "uint"),
        pushConstant("firstRow", 72, "uint"),
        pushConstant("firstColumn", 76, "uint"),
    });
    out["push_constant_bytes"] = 80;
    // Other shaped variants (render_shaped.comp) render one pixel per invocation.
    const int columns = onePixel ? 1 : gpuForm ? kGpuColumnsPerInvocation : kColumnsPerInvocation;
    out["columns_per_invocation"] = columns;
    out["dispatch"] =
        "ceil(width / " + std::to_string(kLocalSizeX * columns) + ") x ceil(rows / " +
        std::to_string(kLocalSizeY) + ") workgroups (each invocation renders " +
        std::to_string(columns) + (columns == 1 ? " pixel" : " neighbouring pixels of a row") +
        "); pixel (i, j) samples "
        "originCell + originFrac + (i + firstColumn) * stepX + (j + firstRow) * stepY";
    if (const auto constants = specializationConstants(variant, options.form); !constants.empty()) {
      Json list = Json::array();
      for (const SpecializationConstant& c : constants) {
        Json entry{{"id", c.id}, {"name", c.name}, {"type", c.type}};
        if (c.type == "bool") {
          entry["default"] = c.defaultValue != 0;
        } else {
          entry["default"] = c.defaultValue;
        }
        entry["content"] = c.content;
        list.push_back(std::move(entry));
      }
      out["specialization_constants"] = std::move(list);
    }
  }
  const auto lookups = lookupTextureNames(variant, options.tableLayout);
  if (options.form == ShaderForm::library) {
    // Each resource where gen/library_form.h places it, with its macros.
    for (const LibraryResource& r : libraryResources(variant, options)) {
      const bool tables = r.name == "tables";
      Json entry =
          binding(r.set, r.binding, tables ? "uniform_buffer" : "combined_image_sampler",
                  tables ? "NgTables" : "sampler2D",
                  tables ? std::string("noise tables, std140, 5120 bytes")
                         : "lookup texture '" + r.name + "' of split " +
                               std::string(info(variant.split).name) + ": noisegen bake --spec " +
                               canonicalName(variant) + " writes it");
      std::string macro = options.prefix;
      for (char& c : macro) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      std::string upperName = resourceName(r.glslName);
      for (char& c : upperName) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      entry["name"] = r.name;
      entry["set_macro"] = macro + upperName + "_SET";
      entry["binding_macro"] = macro + upperName + "_BINDING";
      bindings.push_back(entry);
    }
    if (!lookups.empty()) out["lookup_textures"] = lookups;
    out["descriptor_bindings"] = bindings;
    return out.dump(2) + "\n";
  }
  if (usesTables(variant)) bindings.push_back(tablesBinding(options));
  for (std::size_t i = 0; i < lookups.size(); ++i) {
    bindings.push_back(binding(
        options.tablesSet, lookupBinding(options) + int(i), "combined_image_sampler", "sampler2D",
        "lookup texture '" + lookups[i] + "' of split " + std::string(info(variant.split).name) +
            ": noisegen bake --spec " + canonicalName(variant) +
            " writes it; its .json sidecar gives size, format and sampler"));
  }
  if (!lookups.empty()) out["lookup_textures"] = lookups;
  out["descriptor_bindings"] = bindings;
  return out.dump(2) + "\n";
}

}  // namespace noisegen
