#include "cli/render_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <glm/common.hpp>

#include "cli/progress.h"
#include "cli/render_form_option.h"
#include "cli/split_options.h"
#include "io/image_writer.h"
#include "run/bake.h"
#include "run/preview.h"
#include "run/renderer.h"
#include "vk/context.h"

namespace noisegen::cli {
namespace {

constexpr int kMaxSide = 65536;
constexpr double kMaxCoordinate = 1e9;  // keeps every lattice cell inside int32

struct RenderOptions {
  VariantOptions variant;
  SplitCliOptions split;
  std::string size = "512x512";
  std::string origin = "0,0,0.5,0.5";
  std::string scale = "0.015625";
  std::string region;
  std::int64_t maxPixels = std::int64_t{1} << 30;
  std::vector<std::string> outputs;
  std::string device;
  std::string lookup;
  std::string renderForm = "auto";
  bool optimize = false;
  bool timings = false;
};

Result<Plane> resolvePlane(const RenderOptions& options) {
  auto size = parseSize(options.size, "--size", kMaxSide);
  if (!size) return size.error();
  auto origin = parseVector(options.origin, "--origin");
  if (!origin) return origin.error();
  auto scale = parseFinite(options.scale, "--scale", true);
  if (!scale) return scale.error();
  if (options.maxPixels < 1) return usageError("--max-pixels must be at least 1");
  Plane plane;
  plane.width = size->x;
  plane.height = size->y;
  plane.origin = *origin;
  plane.scale = *scale;
  if (!options.region.empty()) {
    // x0,y0,w,h inside the --size image.
    auto region = parseVector(options.region, "--region");
    if (!region) return region.error();
    const glm::dvec4 r = *region;
    const bool integral = r == glm::floor(r);
    if (!integral || r.x < 0 || r.y < 0 || r.z < 1 || r.w < 1 || r.x + r.z > plane.width ||
        r.y + r.w > plane.height) {
      return usageError("--region '" + options.region +
                        "': expected x0,y0,w,h, whole numbers, inside the --size image (" +
                        options.size + ")");
    }
    plane.regionX = static_cast<int>(r.x);
    plane.regionY = static_cast<int>(r.y);
    plane.width = static_cast<int>(r.z);
    plane.height = static_cast<int>(r.w);
  }
  const std::int64_t pixels = std::int64_t{plane.width} * plane.height;
  if (pixels > options.maxPixels) {
    return usageError("--size " + options.size + ": " + std::to_string(pixels) +
                      " pixels exceeds the limit --max-pixels " +
                      std::to_string(options.maxPixels));
  }
  const double extent = *scale * double(std::max(size->x, size->y));
  for (int axis = 0; axis < 4; ++axis) {
    if (std::abs(plane.origin[axis]) + extent > kMaxCoordinate) {
      return usageError("--origin/--scale: the plane must stay within +-1e9 lattice units");
    }
  }
  return plane;
}

int runRender(const RenderOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto variant = resolveVariant(options.variant);
  if (!variant) return reportError(variant.error());
  auto plane = resolvePlane(options);
  if (!plane) return reportError(plane.error());
  auto split = resolveSplitOptions(options.split);
  if (!split) return reportError(split.error());
  if (auto lookups = lookupsFor(*variant, *split); !lookups) return reportError(lookups.error());
  if (!options.lookup.empty()) {
    std::error_code error;
    if (variant->split == Split::compute) {
      return reportError(usageError("--lookup: split compute reads no lookup textures"));
    }
    if (!std::filesystem::is_regular_file(options.lookup, error)) {
      return reportError(usageError("--lookup '" + options.lookup + "': no such file"));
    }
  }
  for (const std::string& output : options.outputs) {
    if (!io::formatFromPath(output)) {
      return reportError(
          usageError("-o '" + output + "': unknown extension (allowed: .exr, .png, .npy)"));
    }
    const Status writable = checkOutputPath(output, "-o");
    if (!writable) return reportError(writable.error());
  }

  auto form = resolveRenderFormOption(options.renderForm);
  if (!form) return reportError(form.error());

  auto context = vk::Context::create({options.device, false});
  if (!context) return reportError(context.error());
  std::unique_ptr<LookupTextures> lookups;
  if (!options.lookup.empty()) {
    auto baked = readBake(options.lookup, *variant);
    if (!baked) return reportError(baked.error());
    auto uploaded = LookupTextures::upload(**context, baked->lookups);
    if (!uploaded) return reportError(uploaded.error());
    lookups = std::move(*uploaded);
    *split = baked->options;  // the shader reads the file's layout
  }
  auto renderer = Renderer::create(**context, *variant, {TargetEnv::vulkan1_0, options.optimize},
                                   *split, std::move(lookups), *form);
  if (!renderer) return reportError(renderer.error());

  // Every writer holds a temporary file until finish(); any failure before
  // then destroys the writers, which removes the temporaries.
  // PNG gets the preview of shaped samples (run/preview.h); EXR and NPY
  // every channel.
  std::vector<std::unique_ptr<io::ImageWriter>> writers;
  std::vector<bool> previews;
  const bool shaped = isShaped(variant->shaping);
  for (const std::string& output : options.outputs) {
    const bool preview = shaped && io::formatFromPath(output) == io::ImageFormat::png;
    std::vector<std::string> channels = channelNames(variant->shaping, variant->dim);
    if (preview)
      channels = previewChannels(*variant) == 3 ? std::vector<std::string>{"R", "G", "B"}
                                                : std::vector<std::string>{"Y"};
    auto writer = io::openImageWriter(output, {plane->width, plane->height, channels});
    if (!writer) return reportError(writer.error());
    writers.push_back(std::move(*writer));
    previews.push_back(preview);
  }
  Progress progress("render", "rows", plane->height, double(plane->width));
  const Status rendered =
      renderer->render(*plane, [&](int y, int rows, std::span<const float> values) -> Status {
        std::vector<float> preview;
        for (std::size_t i = 0; i < writers.size(); ++i) {
          if (previews[i] && preview.empty()) preview = previewPixels(*variant, values);
          NG_TRY(writers[i]->writeRows(y, rows, previews[i] ? preview.data() : values.data()));
        }
        progress.update(y + rows);
        return okStatus();
      });
  if (!rendered) return reportError(rendered.error());
  for (auto& writer : writers) {
    const Status finished = writer->finish();
    if (!finished) return reportError(finished.error());
  }
  const double wallMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();

  for (const std::string& output : options.outputs) {
    std::printf("noisegen: wrote %s (%dx%d, %s, %s)\n", output.c_str(), plane->width, plane->height,
                canonicalName(*variant).c_str(), (*context)->info().name.c_str());
  }
  if (options.timings) {
    const RenderTimings& t = renderer->timings();
    std::printf(
        "timings: generate %.3f ms, compile %.3f ms, pipeline %.3f ms, gpu %.3f ms, "
        "wall %.3f ms\n",
        t.generateMs, t.compileMs, t.pipelineMs, t.gpuMs, wallMs);
    if (variant->split != Split::compute)
      std::printf("timings: lookup textures baked in %.3f ms\n", t.bakeMs);
    std::printf("timings: render form %s\n",
                std::string(renderFormName(renderer->renderForm())).c_str());
  }
  return 0;
}

}  // namespace

void registerRender(CLI::App& app, Action& action) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "Render a variant over a plane to EXR/PNG/NPY");
  addVariantOptions(*command, options->variant);
  addSplitOptions(*command, options->split);
  command->add_option("--size", options->size, "Image size WxH, each side 1 to 65536")
      ->capture_default_str();
  command
      ->add_option("--origin", options->origin,
                   "Position of pixel (0,0): x,y[,z[,w]] in lattice units; components past "
                   "the dimension are ignored")
      ->capture_default_str();
  command->add_option("--scale", options->scale, "Lattice units per pixel (> 0)")
      ->capture_default_str();
  command->add_option("--region", options->region,
                      "Render only x0,y0,w,h of the --size image; tiles from separate runs "
                      "assemble bit for bit into the full image");
  command
      ->add_option("--max-pixels", options->maxPixels,
                   "Refuse renders of more pixels than this, before allocating anything")
      ->capture_default_str();
  command
      ->add_option("-o,--output", options->outputs,
                   "Output file: .exr (float32, channel Y; R,G,B "
                   "for a pattern; Y,dYdx,... with --derivatives), .png (8-bit preview, [-1,1] -> "
                   "[0,255]) or .npy (float32, every channel); repeatable")
      ->required();
  command->add_option("--device", options->device,
                      "Vulkan device: index or name substring (default: lavapipe when present)");
  command->add_option(
      "--lookup", options->lookup,
      "Texture-based splits: read the lookup textures from this `noisegen bake` EXR "
      "instead of baking them");
  addRenderFormOption(*command, options->renderForm);
  command->add_flag("-O,--optimize", options->optimize, "Run the SPIRV-Tools optimizer");
  command->add_flag("--timings", options->timings,
                    "Print generate/compile/pipeline times, GPU time (timestamps) and wall time");
  command->callback([options, &action] { action = [options] { return runRender(*options); }; });
}

}  // namespace noisegen::cli
