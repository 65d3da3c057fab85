#include "cli/bake_command.h"

#include <cstdio>

#include "request/bake_request.h"
#include "run/bake.h"

namespace noisegen::cli {
namespace {

int runBake(const Fields& fields) {
  auto request = bakeRequestFromFields(fields);
  if (!request) return reportError(request.error());
  auto baked = bakeToFile(*request);
  if (!baked) return reportError(baked.error());
  const std::string variant = canonicalName(request->variant);
  for (const LookupDesc& desc : *baked) {
    std::printf("noisegen: baked '%s' %dx%d %s (%llu bytes) for %s\n", desc.name.c_str(),
                desc.width, desc.height, vk::formatName(desc.vkFormat()).c_str(),
                static_cast<unsigned long long>(desc.imageBytes()), variant.c_str());
  }
  std::printf("noisegen: wrote %s and %s\n", request->output.c_str(),
              sidecarPath(request->output).c_str());
  return 0;
}

}  // namespace

void registerBake(CLI::App& app, Action& action) {
  registerFieldCommand(app, action, Command::bake,
                       "Bake the lookup textures of a texture-based split to EXR (+ JSON sidecar)",
                       runBake);
}

}  // namespace noisegen::cli
