// How many NaN values a render writes: an along-x pipeline given oblique
// rows writes NaN for every value (render.comp, render_shaped_runs.comp).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <span>

#include "run/renderer.h"

namespace noisegen::testing {

inline int nanCount(Renderer& renderer, const PlaneParams& params, int height) {
  int nans = 0;
  const Status status =
      renderer.render(params, height, [&](int, int, std::span<const float> values) {
        for (float v : values) nans += std::isnan(v) ? 1 : 0;
        return okStatus();
      });
  EXPECT_TRUE(status.ok()) << status.error().message;
  return nans;
}

}  // namespace noisegen::testing
