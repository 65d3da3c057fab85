#include "run/render_job.h"

#include <chrono>
#include <memory>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "run/bake.h"
#include "run/preview.h"
#include "vk/context.h"

namespace noisegen {
namespace {

using Clock = std::chrono::steady_clock;

// The lookup textures of a `noisegen bake` file; its layout overrides the
// request's (the shader must read what the file holds).
Result<std::unique_ptr<LookupTextures>> readLookups(const vk::Context& context,
                                                    const RenderRequest& request,
                                                    SplitOptions& split) {
  auto baked = readBake(request.lookup, request.variant);
  if (!baked) return baked.error();
  auto uploaded = LookupTextures::upload(context, baked->lookups);
  if (!uploaded) return uploaded.error();
  split = baked->options;
  return std::move(*uploaded);
}

// One writer per output, each holding a temporary file until finish(). PNG
// gets the preview of shaped samples (run/preview.h); EXR and NPY every
// channel.
struct Outputs {
  std::vector<std::unique_ptr<io::ImageWriter>> writers;
  std::vector<bool> previews;
};

Result<Outputs> openOutputs(const RenderRequest& request) {
  Outputs out;
  const Variant& variant = request.variant;
  for (const std::string& output : request.outputs) {
    const bool preview =
        isShaped(variant.shaping) && io::formatFromPath(output) == io::ImageFormat::png;
    std::vector<std::string> channels = channelNames(variant.shaping, variant.dim);
    if (preview) {
      channels = previewChannels(variant) == 3 ? std::vector<std::string>{"R", "G", "B"}
                                               : std::vector<std::string>{"Y"};
    }
    auto writer =
        io::openImageWriter(output, {request.plane.width, request.plane.height, channels});
    if (!writer) return writer.error();
    out.writers.push_back(std::move(*writer));
    out.previews.push_back(preview);
  }
  return out;
}

}  // namespace

Result<RenderReport> renderToFiles(const RenderRequest& request, const RowProgress& progress) {
  const auto start = Clock::now();
  auto context = vk::Context::create({request.device, false});
  if (!context) return context.error();
  SplitOptions split = request.split;
  std::unique_ptr<LookupTextures> lookups;
  if (!request.lookup.empty()) {
    auto read = readLookups(**context, request, split);
    if (!read) return read.error();
    lookups = std::move(*read);
  }
  auto renderer = Renderer::create(**context, request.variant, request.compile, split,
                                   std::move(lookups), request.renderForm);
  if (!renderer) return renderer.error();
  // Every output or none: a failure before publish() removes every
  // temporary, finished or not.
  io::OutputTransaction transaction;
  auto outputs = openOutputs(request);
  if (!outputs) return outputs.error();
  NG_TRY(renderer->render(request.plane,
                          [&](int y, int rows, std::span<const float> values) -> Status {
                            std::vector<float> preview;
                            for (std::size_t i = 0; i < outputs->writers.size(); ++i) {
                              if (outputs->previews[i] && preview.empty())
                                preview = previewPixels(request.variant, values);
                              NG_TRY(outputs->writers[i]->writeRows(
                                  y, rows, outputs->previews[i] ? preview.data() : values.data()));
                            }
                            if (progress) progress(y + rows);
                            return okStatus();
                          }));
  for (auto& writer : outputs->writers) NG_TRY(writer->finish());
  NG_TRY(transaction.publish());
  RenderReport report;
  report.deviceName = (*context)->info().name;
  report.variantName = canonicalName(request.variant);
  report.width = request.plane.width;
  report.height = request.plane.height;
  report.timings = renderer->timings();
  report.renderForm = renderer->renderForm();
  report.wallMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return report;
}

}  // namespace noisegen
