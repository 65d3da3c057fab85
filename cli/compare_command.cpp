#include "cli/compare_command.h"

#include <cstdio>
#include <memory>

#include "io/image_writer.h"
#include "run/comparison.h"
#include "run/shaping_figure.h"
#include "vk/context.h"

namespace noisegen::cli {
namespace {

constexpr int kMaxPanel = 4096;

struct CompareOptions {
  std::string output;
  int panel = 256;
  std::string origin = "0,0,0.5";
  std::string scale = "0.03125";
  std::string device;
  bool shapingFigure = false;
};

// The "Using noise" figure (run/shaping_figure.h), RGB.
int writeShapingFigure(const CompareOptions& options, const vk::Context& context,
                       const ComparisonOptions& figureOptions) {
  auto figure = renderShapingFigure(context, figureOptions);
  if (!figure) return reportError(figure.error());
  auto writer =
      io::openImageWriter(options.output, {figure->width, figure->height, {"R", "G", "B"}});
  if (!writer) return reportError(writer.error());
  Status status = (*writer)->writeRows(0, figure->height, figure->pixels.data());
  if (status) status = (*writer)->finish();
  if (!status) return reportError(status.error());
  std::printf("noisegen: wrote %s (%dx%d: noise, turbulence, wood, marble; 3D at z = %g)\n",
              options.output.c_str(), figure->width, figure->height, figureOptions.origin[2]);
  return 0;
}

int runCompare(const CompareOptions& options) {
  if (!io::formatFromPath(options.output)) {
    return reportError(
        usageError("-o '" + options.output + "': unknown extension (allowed: .png, .exr, .npy)"));
  }
  const Status writable = checkOutputPath(options.output, "-o");
  if (!writable) return reportError(writable.error());
  if (options.panel < 16 || options.panel > kMaxPanel) {
    return reportError(usageError("--panel " + std::to_string(options.panel) +
                                  ": panel size must be 16 to " + std::to_string(kMaxPanel)));
  }
  auto origin = parseVector(options.origin, "--origin");
  if (!origin) return reportError(origin.error());
  auto scale = parseFinite(options.scale, "--scale", true);
  if (!scale) return reportError(scale.error());

  auto context = vk::Context::create({options.device, false});
  if (!context) return reportError(context.error());
  if (options.shapingFigure)
    return writeShapingFigure(options, **context, {options.panel, *origin, *scale});
  auto figure = renderComparison(**context, {options.panel, *origin, *scale});
  if (!figure) return reportError(figure.error());
  auto writer = io::openImageWriter(options.output, {figure->width, figure->height, {"Y"}});
  if (!writer) return reportError(writer.error());
  Status status = (*writer)->writeRows(0, figure->height, figure->pixels.data());
  if (status) status = (*writer)->finish();
  if (!status) return reportError(status.error());
  std::printf("noisegen: wrote %s (%dx%d: original, improved, corner, modified; 3D at z = %g)\n",
              options.output.c_str(), figure->width, figure->height, (*origin)[2]);
  return 0;
}

}  // namespace

void registerCompare(CLI::App& app, Action& action) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "Render the paper's comparison figure: one labeled panel per preset");
  command->add_option("-o,--output", options->output, "Output image (.png, .exr or .npy)")
      ->required();
  command->add_option("--panel", options->panel, "Panel size in pixels, 16 to 4096")
      ->capture_default_str();
  command->add_option("--origin", options->origin, "Position of each panel's pixel (0,0): x,y,z")
      ->capture_default_str();
  command->add_option("--scale", options->scale, "Lattice units per pixel (> 0)")
      ->capture_default_str();
  command->add_option("--device", options->device,
                      "Vulkan device: index or name substring (default: lavapipe when present)");
  command->add_flag(
      "--shaping", options->shapingFigure,
      "Render the paper's 'Using noise' figure instead: 3D noise, 3D turbulence, wood, marble");
  command->callback([options, &action] { action = [options] { return runCompare(*options); }; });
}

}  // namespace noisegen::cli
