// One Vulkan context (lavapipe by default) shared by a GPU test program.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "vk/context.h"

namespace noisegen::testing {

inline const vk::Context& vulkan() {
  static std::unique_ptr<vk::Context> context = [] {
    auto created = vk::Context::create({});
    if (!created) {
      ADD_FAILURE() << created.error().message;
      std::abort();
    }
    return std::move(*created);
  }();
  return *context;
}

}  // namespace noisegen::testing
