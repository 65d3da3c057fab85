#include "vk/null_device.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <optional>

namespace noisegen::vk {
namespace {

constexpr const char* kForceFamily = "RADV_FORCE_FAMILY";

// Checked on Debian 12's Mesa 22.3.6 one by one: each name gives a device
// "Null hardware (RADV <NAME>)"; names it lacks (navi31, gfx1103, gfx940,
// ...) make RADV abort.
constexpr std::array kFamilies = {
    GpuFamily{"tahiti", "GCN 1", "GFX6", "Radeon HD 7970"},
    GpuFamily{"pitcairn", "GCN 1", "GFX6", "Radeon HD 7870"},
    GpuFamily{"verde", "GCN 1", "GFX6", "Radeon HD 7770"},
    GpuFamily{"oland", "GCN 1", "GFX6", "Radeon R7 240"},
    GpuFamily{"hainan", "GCN 1", "GFX6", "Radeon R5 M330"},
    GpuFamily{"bonaire", "GCN 2", "GFX7", "Radeon R7 260X"},
    GpuFamily{"kabini", "GCN 2", "GFX7", "Athlon 5350 APU"},
    GpuFamily{"kaveri", "GCN 2", "GFX7", "A10-7850K APU"},
    GpuFamily{"hawaii", "GCN 2", "GFX7", "Radeon R9 290X"},
    GpuFamily{"tonga", "GCN 3", "GFX8", "Radeon R9 285"},
    GpuFamily{"iceland", "GCN 3", "GFX8", "Radeon R7 M260"},
    GpuFamily{"carrizo", "GCN 3", "GFX8", "A10-8700P APU"},
    GpuFamily{"fiji", "GCN 3", "GFX8", "Radeon R9 Fury X"},
    GpuFamily{"stoney", "GCN 3", "GFX8", "A9-9420 APU"},
    GpuFamily{"polaris10", "GCN 4", "GFX8", "Radeon RX 480/580"},
    GpuFamily{"polaris11", "GCN 4", "GFX8", "Radeon RX 460/560"},
    GpuFamily{"polaris12", "GCN 4", "GFX8", "Radeon RX 550"},
    GpuFamily{"vegam", "GCN 4", "GFX8", "Radeon RX Vega M"},
    GpuFamily{"vega10", "GCN 5", "GFX9", "Radeon RX Vega 64"},
    GpuFamily{"vega12", "GCN 5", "GFX9", "Radeon Pro Vega 20"},
    GpuFamily{"vega20", "GCN 5", "GFX9", "Radeon VII"},
    GpuFamily{"raven", "GCN 5", "GFX9", "Ryzen 5 2400G APU"},
    GpuFamily{"raven2", "GCN 5", "GFX9", "Athlon 300U APU"},
    GpuFamily{"renoir", "GCN 5", "GFX9", "Ryzen 7 4800U APU"},
    GpuFamily{"arcturus", "CDNA 1", "GFX9", "Instinct MI100"},
    GpuFamily{"aldebaran", "CDNA 2", "GFX9", "Instinct MI250"},
    GpuFamily{"navi10", "RDNA 1", "GFX10", "Radeon RX 5700 XT"},
    GpuFamily{"navi12", "RDNA 1", "GFX10", "Radeon Pro 5600M"},
    GpuFamily{"navi14", "RDNA 1", "GFX10", "Radeon RX 5500 XT"},
    GpuFamily{"navi21", "RDNA 2", "GFX10.3", "Radeon RX 6800/6900"},
    GpuFamily{"navi22", "RDNA 2", "GFX10.3", "Radeon RX 6700 XT"},
    GpuFamily{"navi23", "RDNA 2", "GFX10.3", "Radeon RX 6600"},
    GpuFamily{"navi24", "RDNA 2", "GFX10.3", "Radeon RX 6500 XT"},
    GpuFamily{"vangogh", "RDNA 2", "GFX10.3", "Steam Deck APU"},
    GpuFamily{"rembrandt", "RDNA 2", "GFX10.3", "Ryzen 6000 APU"},
    GpuFamily{"gfx1036", "RDNA 2", "GFX10.3", "Ryzen 7000 desktop graphics"},
    GpuFamily{"gfx1100", "RDNA 3", "GFX11", "Radeon RX 7900 XTX"},
    GpuFamily{"gfx1101", "RDNA 3", "GFX11", "Radeon RX 7800 XT"},
    GpuFamily{"gfx1102", "RDNA 3", "GFX11", "Radeon RX 7600"},
    GpuFamily{"gfx1103_r1", "RDNA 3", "GFX11", "Radeon 780M APU"},
    GpuFamily{"gfx1103_r2", "RDNA 3", "GFX11", "Radeon 740M APU"},
};

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

// Sets an environment variable for the lifetime of the object, then puts the
// previous value (or its absence) back.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) previous_ = std::string(old);
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() {
    if (previous_) {
      ::setenv(name_, previous_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> previous_;
};

}  // namespace

std::span<const GpuFamily> nullDeviceFamilies() { return kFamilies; }

const GpuFamily* findNullDeviceFamily(std::string_view name) {
  const std::string wanted = lower(name);
  for (const GpuFamily& family : kFamilies) {
    if (family.name == wanted) return &family;
  }
  return nullptr;
}

std::string joinedNullDeviceFamilyNames() {
  std::string out;
  for (const GpuFamily& family : kFamilies) {
    if (!out.empty()) out += ", ";
    out += family.name;
  }
  return out;
}

Result<std::unique_ptr<Context>> createNullDeviceContext(std::string_view name) {
  const GpuFamily* family = findNullDeviceFamily(name);
  if (family == nullptr) {
    return usageError("--family '" + std::string(name) +
                      "': unknown GPU family (allowed: " + joinedNullDeviceFamilyNames() + ")");
  }
  // RADV reads the variable when an instance enumerates its devices; the
  // device keeps the family afterwards.
  const ScopedEnvironment force(kForceFamily, std::string(family->name));
  auto devices = listDevices();
  if (!devices) return devices.error();
  const std::string wanted = "Null hardware (RADV " + upper(family->name) + ")";
  const auto found = std::find_if(devices->begin(), devices->end(),
                                  [&](const DeviceInfo& device) { return device.name == wanted; });
  if (found == devices->end()) {
    return runtimeError("no Vulkan device '" + wanted + "' appeared with " + kForceFamily + "=" +
                        std::string(family->name) +
                        "; it comes with Mesa's RADV driver (apt-get install mesa-vulkan-drivers)");
  }
  ContextOptions options;
  options.device = std::to_string(found->index);
  options.pipelineStatistics = true;
  return Context::create(options);
}

}  // namespace noisegen::vk
