#include "vk/check.h"

#include <string>

namespace noisegen::vk {

std::string_view resultName(VkResult result) {
  switch (result) {
#define NG_CASE(name) \
  case name:          \
    return #name;
    NG_CASE(VK_SUCCESS)
    NG_CASE(VK_NOT_READY)
    NG_CASE(VK_TIMEOUT)
    NG_CASE(VK_INCOMPLETE)
    NG_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    NG_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    NG_CASE(VK_ERROR_INITIALIZATION_FAILED)
    NG_CASE(VK_ERROR_DEVICE_LOST)
    NG_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    NG_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    NG_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    NG_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    NG_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    NG_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    NG_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    NG_CASE(VK_ERROR_FRAGMENTED_POOL)
    NG_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    NG_CASE(VK_ERROR_INVALID_SHADER_NV)
    NG_CASE(VK_ERROR_UNKNOWN)
#undef NG_CASE
    default:
      return "VK_ERROR_(unlisted)";
  }
}

Error callError(std::string_view call, VkResult result, std::string_view object) {
  // Keep only the function name from the macro's text "vkFoo(args...)".
  const std::string_view function = call.substr(0, call.find('('));
  return runtimeError(std::string(function) + " failed with " + std::string(resultName(result)) +
                      " (" + std::string(object) + ")");
}

}  // namespace noisegen::vk
