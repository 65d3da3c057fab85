#include "cli/bake_command.h"

#include <cstdio>
#include <memory>

#include "cli/split_options.h"
#include "run/bake.h"
#include "variant/registry.h"
#include "vk/context.h"

namespace noisegen::cli {
namespace {

struct BakeOptions {
  VariantOptions variant;
  SplitCliOptions split;
  std::string output;
  std::string device;
};

bool endsWithExr(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  for (char& c : tail) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return tail == ".exr";
}

int runBake(const BakeOptions& options) {
  auto variant = resolveVariant(options.variant);
  if (!variant) return reportError(variant.error());
  if (variant->split == Split::compute) {
    return reportError(
        usageError("--split compute: " + canonicalName(*variant) +
                   " reads no lookup textures; bake needs split texture, factorized or table"));
  }
  auto split = resolveSplitOptions(options.split);
  if (!split) return reportError(split.error());
  if (auto lookups = lookupsFor(*variant, *split); !lookups) return reportError(lookups.error());
  if (!endsWithExr(options.output)) {
    return reportError(
        usageError("-o '" + options.output + "': bake writes .exr (with a .json sidecar)"));
  }
  const Status writable = checkOutputPath(options.output, "-o");
  if (!writable) return reportError(writable.error());

  auto context = vk::Context::create({options.device, false});
  if (!context) return reportError(context.error());
  auto baked = bakeLookups(**context, *variant, *split);
  if (!baked) return reportError(baked.error());
  const Status written = writeBake(options.output, *variant, *split, *baked);
  if (!written) return reportError(written.error());
  for (const LookupData& data : *baked) {
    std::printf("noisegen: baked '%s' %dx%d %s (%llu bytes) for %s\n", data.desc.name.c_str(),
                data.desc.width, data.desc.height, vk::formatName(data.desc.vkFormat()).c_str(),
                static_cast<unsigned long long>(data.desc.imageBytes()),
                canonicalName(*variant).c_str());
  }
  std::printf("noisegen: wrote %s and %s\n", options.output.c_str(),
              sidecarPath(options.output).c_str());
  return 0;
}

}  // namespace

void registerBake(CLI::App& app, Action& action) {
  auto options = std::make_shared<BakeOptions>();
  CLI::App* command = app.add_subcommand(
      "bake", "Bake the lookup textures of a texture-based split to EXR (+ JSON sidecar)");
  addVariantOptions(*command, options->variant);
  addSplitOptions(*command, options->split);
  command
      ->add_option(
          "-o,--output", options->output,
          "Output .exr (one part per texture, named channels); the sidecar goes next to it "
          "with extension .json")
      ->required();
  command->add_option("--device", options->device,
                      "Vulkan device: index or name substring (default: lavapipe when present)");
  command->callback([options, &action] { action = [options] { return runBake(*options); }; });
}

}  // namespace noisegen::cli
