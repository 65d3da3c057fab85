#include "run/descriptors.h"

namespace noisegen {
namespace {

VkDescriptorType vulkanType(BindingKind kind) {
  switch (kind) {
    case BindingKind::storageBuffer:
      return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case BindingKind::uniformBuffer:
      return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case BindingKind::sampledImage:
      break;
  }
  return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
}

}  // namespace

std::vector<VkDescriptorType> descriptorTypes(ShaderForm form, std::size_t lookupTextures) {
  std::vector<VkDescriptorType> out;
  for (const FormBinding& binding : info(form).bindings) out.push_back(vulkanType(binding.kind));
  out.push_back(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);  // the tables
  out.resize(out.size() + lookupTextures, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
  return out;
}

}  // namespace noisegen
