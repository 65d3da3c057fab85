#include "request/eval_request.h"

#include <array>

#include "request/lookup_request.h"
#include "util/error_text.h"

namespace noisegen {
namespace {

struct BackendInfo {
  EvalBackend value;
  std::string_view name;
  std::string_view description;
};

constexpr std::array kBackends{
    BackendInfo{EvalBackend::vulkan, "vulkan", "float, on the device"},
    BackendInfo{EvalBackend::cpu, "cpu", "the double-precision reference"},
};

}  // namespace

Result<EvalRequest> evalRequestFromFields(const Fields& fields) {
  EvalRequest request;
  auto backend = findNamed(std::span<const BackendInfo>(kBackends), fields.text("backend"),
                           "backend", "backend");
  if (!backend) return backend.error();
  request.backend = (*backend)->value;
  if (request.backend == EvalBackend::cpu) {
    for (std::string_view name : {"texels-per-unit", "texture-format", "table-layout", "device"}) {
      if (fields.given(name)) {
        return usageError(field(name) + ": " + field("backend") +
                          " cpu evaluates on the CPU reference, exactly, with no device or "
                          "lookup textures");
      }
    }
  }
  auto chosen = variantAndLookupsFromFields(fields);
  if (!chosen) return chosen.error();
  request.variant = chosen->variant;
  request.split = chosen->split;
  request.input = fields.text("input");
  request.device = fields.text("device");
  return request;
}

}  // namespace noisegen
