#include "run/render_job.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

#include "io/atomic_file.h"
#include "io/image_writer.h"
#include "run/bake.h"
#include "run/output_files.h"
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

// Every plane of the request: one, or a volume's slices, each handed to
// `sink` with rows numbered through the whole volume (slice k's row y is row
// k * height + y), the order every writer takes.
Status renderAll(Renderer& renderer, const RenderRequest& request, const BandSink& sink) {
  const Plane& plane = request.plane;
  if (plane.depth <= 1) return renderer.render(plane, sink);
  for (int slice = 0; slice < plane.depth; ++slice) {
    const PlaneParams params = sliceParams(plane, request.variant.dim, slice);
    NG_TRY(renderer.render(params, plane.height,
                           [&](int y, int rows, std::span<const float> values) -> Status {
                             return sink(slice * plane.height + y, rows, values);
                           }));
  }
  return okStatus();
}

// --range auto: a first pass over the whole render finds the minimum and
// maximum of what each auto-ranged output stores (the pipeline is compiled
// once; the GPU work is done twice, memory stays one band).
Status findRanges(Renderer& renderer, const RenderRequest& request,
                  std::vector<OutputFile>& files) {
  std::vector<std::pair<double, double>> ranges(files.size(), {1e300, -1e300});
  bool any = false;
  for (const OutputFile& file : files) any = any || file.rangeAuto;
  if (!any) return okStatus();
  NG_TRY(renderAll(renderer, request, [&](int, int, std::span<const float> values) -> Status {
    for (std::size_t i = 0; i < files.size(); ++i) {
      if (!files[i].rangeAuto) continue;
      for (float v : outputSamples(request, files[i].kind, values)) {
        if (!std::isfinite(v)) continue;
        ranges[i].first = std::min(ranges[i].first, double(v));
        ranges[i].second = std::max(ranges[i].second, double(v));
      }
    }
    return okStatus();
  }));
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (files[i].rangeAuto) setRange(files[i], ranges[i].first, ranges[i].second);
  }
  return okStatus();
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
  std::vector<OutputFile> files = describeOutputs(request);
  NG_TRY(findRanges(*renderer, request, files));
  // Every output or none: a failure before publish() removes every
  // temporary, finished or not.
  io::OutputTransaction transaction;
  std::vector<std::unique_ptr<io::ImageWriter>> writers;
  for (const OutputFile& file : files) {
    auto writer = openOutput(file);
    if (!writer) return writer.error();
    writers.push_back(std::move(*writer));
  }
  NG_TRY(
      renderAll(*renderer, request, [&](int y, int rows, std::span<const float> values) -> Status {
        // Outputs of the same kind share one conversion.
        std::vector<float> converted[3];
        for (std::size_t i = 0; i < writers.size(); ++i) {
          const OutputKind kind = files[i].kind;
          const float* data = values.data();
          if (kind != OutputKind::raw) {
            auto& samples = converted[static_cast<int>(kind)];
            if (samples.empty()) samples = outputSamples(request, kind, values);
            data = samples.data();
          }
          NG_TRY(writers[i]->writeRows(y, rows, data));
        }
        if (progress) progress(y + rows);
        return okStatus();
      }));
  for (auto& writer : writers) NG_TRY(writer->finish());
  NG_TRY(transaction.publish());
  RenderReport report;
  report.deviceName = (*context)->info().name;
  report.variantName = canonicalName(request.variant);
  report.width = request.plane.width;
  report.height = request.plane.height;
  report.depth = request.plane.depth;
  report.timings = renderer->timings();
  report.renderForm = renderer->renderForm();
  report.wallMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return report;
}

}  // namespace noisegen
