// One Vulkan context (lavapipe by default) shared by a GPU test program, with
// the Khronos validation layer enabled: a program whose run drew any
// validation message fails (ValidationEnvironment below).
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "vk/context.h"

namespace noisegen::testing {

inline const vk::Context& vulkan() {
  static std::unique_ptr<vk::Context> context = [] {
    vk::ContextOptions options;
    options.validation = true;
    auto created = vk::Context::create(options);
    if (!created) {
      ADD_FAILURE() << created.error().message;
      std::abort();
    }
    return std::move(*created);
  }();
  return *context;
}

// Fails the test program when the validation layer reported anything.
class ValidationEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    EXPECT_TRUE(vulkan().validationEnabled());
    EXPECT_EQ(vulkan().validationMessages(), 0) << "see the messages printed above";
  }
};

inline ::testing::Environment* const kValidationEnvironment =
    ::testing::AddGlobalTestEnvironment(new ValidationEnvironment);

}  // namespace noisegen::testing
