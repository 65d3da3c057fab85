// `noisegen render` as a library call: a checked RenderRequest in, every
// output written (or, on any failure, none changed), a report out.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "request/render_request.h"
#include "run/render_form.h"
#include "run/renderer.h"
#include "util/result.h"

namespace noisegen {

struct RenderReport {
  std::string deviceName;
  std::string variantName;
  int width = 0;
  int height = 0;
  int depth = 1;  // slices of a volume
  RenderTimings timings;
  RenderForm renderForm = RenderForm::runs;  // the form the device got
  double wallMs = 0;                         // from the call to the last output renamed into place
};

// Called after each band with the rows written so far (of height * depth).
using RowProgress = std::function<void(std::int64_t rowsDone)>;

Result<RenderReport> renderToFiles(const RenderRequest& request, const RowProgress& progress = {});

// Several renders in one run (a render manifest): one Vulkan device, one
// pipeline per distinct variant and shader options (a volume's slices or
// many planes of one variant compile once), and every output of every
// render or none (one io::OutputTransaction). `progress` counts the rows of
// all renders together.
Result<std::vector<RenderReport>> renderAllToFiles(const std::vector<RenderRequest>& requests,
                                                   const RowProgress& progress = {});

}  // namespace noisegen
