// VkResult checking: every call's result is checked, and a failure message
// names the call, the result and the object (vk-bootstrap's habit).
#pragma once

#include <string>
#include <string_view>

#include <vulkan/vulkan.h>

#include "util/result.h"

namespace noisegen::vk {

std::string_view resultName(VkResult result);

// "vkCreateBuffer failed with VK_ERROR_OUT_OF_DEVICE_MEMORY (output buffer, 64 MiB)"
Error callError(std::string_view call, VkResult result, std::string_view object);

}  // namespace noisegen::vk

// Returns the error from the enclosing function when the call fails.
#define NG_VK_CHECK(call, object)                                       \
  do {                                                                  \
    const VkResult ng_vk_result_ = (call);                              \
    if (ng_vk_result_ != VK_SUCCESS)                                    \
      return ::noisegen::vk::callError(#call, ng_vk_result_, (object)); \
  } while (0)
