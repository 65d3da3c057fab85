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

// A renderer serves every request whose shader and lookup textures are the
// same: everything of the request but its plane and outputs.
bool sameShader(const RenderRequest& a, const RenderRequest& b) {
  return a.variant == b.variant && a.split == b.split && a.lookup == b.lookup &&
         a.compile == b.compile && a.renderForm == b.renderForm;
}

Result<Renderer> createRenderer(const vk::Context& context, const RenderRequest& request) {
  SplitOptions split = request.split;
  std::unique_ptr<LookupTextures> lookups;
  if (!request.lookup.empty()) {
    auto read = readLookups(context, request, split);
    if (!read) return read.error();
    lookups = std::move(*read);
  }
  return Renderer::create(context, request.variant, request.compile, split, std::move(lookups),
                          request.renderForm);
}

// One request's outputs, completed into the caller's transaction.
Status renderOutputs(Renderer& renderer, const RenderRequest& request, std::int64_t rowsBefore,
                     const RowProgress& progress) {
  std::vector<OutputFile> files = describeOutputs(request);
  NG_TRY(findRanges(renderer, request, files));
  std::vector<std::unique_ptr<io::ImageWriter>> writers;
  for (const OutputFile& file : files) {
    auto writer = openOutput(file);
    if (!writer) return writer.error();
    writers.push_back(std::move(*writer));
  }
  NG_TRY(
      renderAll(renderer, request, [&](int y, int rows, std::span<const float> values) -> Status {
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
        if (progress) progress(rowsBefore + y + rows);
        return okStatus();
      }));
  for (auto& writer : writers) NG_TRY(writer->finish());
  return okStatus();
}

}  // namespace

Result<std::vector<RenderReport>> renderAllToFiles(const std::vector<RenderRequest>& requests,
                                                   const RowProgress& progress) {
  if (requests.empty()) return std::vector<RenderReport>{};
  const auto start = Clock::now();
  auto context = vk::Context::create({requests.front().device, false});
  if (!context) return context.error();
  // Every output or none: a failure before publish() removes every
  // temporary, finished or not.
  io::OutputTransaction transaction;
  std::vector<std::unique_ptr<Renderer>> renderers;
  std::vector<std::size_t> rendererOf;
  std::int64_t rowsBefore = 0;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    std::size_t which = renderers.size();
    for (std::size_t j = 0; j < i; ++j) {
      if (sameShader(requests[j], requests[i])) which = rendererOf[j];
    }
    if (which == renderers.size()) {
      auto renderer = createRenderer(**context, requests[i]);
      if (!renderer) return renderer.error();
      renderers.push_back(std::make_unique<Renderer>(std::move(*renderer)));
    }
    rendererOf.push_back(which);
    NG_TRY(renderOutputs(*renderers[which], requests[i], rowsBefore, progress));
    rowsBefore += std::int64_t(requests[i].plane.height) * requests[i].plane.depth;
  }
  NG_TRY(transaction.publish());
  const double wallMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  std::vector<RenderReport> reports;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const Renderer& renderer = *renderers[rendererOf[i]];
    RenderReport report;
    report.deviceName = (*context)->info().name;
    report.variantName = canonicalName(requests[i].variant);
    report.width = requests[i].plane.width;
    report.height = requests[i].plane.height;
    report.depth = requests[i].plane.depth;
    report.timings = renderer.timings();
    report.renderForm = renderer.renderForm();
    report.wallMs = wallMs;
    reports.push_back(std::move(report));
  }
  return reports;
}

Result<RenderReport> renderToFiles(const RenderRequest& request, const RowProgress& progress) {
  auto reports = renderAllToFiles({request}, progress);
  if (!reports) return reports.error();
  return std::move(reports->front());
}

}  // namespace noisegen
