// The pipeline layout of a generated shader, from the form table
// (gen/forms.h): the form's own bindings, the tables uniform buffer, then
// one combined image sampler per lookup texture.
#pragma once

#include <cstddef>
#include <vector>

#include <vulkan/vulkan.h>

#include "gen/forms.h"

namespace noisegen {

std::vector<VkDescriptorType> descriptorTypes(ShaderForm form, std::size_t lookupTextures = 0);

}  // namespace noisegen
