// RADV's null hardware: Mesa's AMD Vulkan driver compiles for a named AMD GPU
// family with no GPU present when RADV_FORCE_FAMILY is set before the Vulkan
// instance enumerates its devices. The device ("Null hardware (RADV NAVI21)")
// creates compute pipelines and reports their compiler statistics, but has no
// host-visible memory, so nothing can run on it (docs/gpu-cost.md).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "util/result.h"
#include "vk/context.h"

namespace noisegen::vk {

struct GpuFamily {
  std::string_view name;          // RADV_FORCE_FAMILY's spelling, e.g. "navi21"
  std::string_view architecture;  // e.g. "RDNA 2"
  std::string_view gfx;           // the ISA generation, e.g. "GFX10.3"
  std::string_view example;       // a product, e.g. "Radeon RX 6800/6900"
};

// The families Mesa 22.3.6's RADV accepts, oldest first. RADV aborts the
// process on a name it does not know, so names are checked against this list
// before the environment is set.
std::span<const GpuFamily> nullDeviceFamilies();

// Case-insensitive; nullptr when the name is not in the list.
const GpuFamily* findNullDeviceFamily(std::string_view name);

// "tahiti, pitcairn, ...": for error messages and help text.
std::string joinedNullDeviceFamilyNames();

// A Context on the null device of `family`, with pipeline statistics enabled.
// Sets RADV_FORCE_FAMILY for the instance's device enumeration and restores
// the previous value afterwards. An unknown family is a usage error naming
// --family; a missing RADV driver is a runtime error.
Result<std::unique_ptr<Context>> createNullDeviceContext(std::string_view family);

}  // namespace noisegen::vk
