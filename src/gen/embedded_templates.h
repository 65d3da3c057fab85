// The GLSL templates, embedded into the binary at build time
// (cmake/embed_files.cmake), named by their path from the repository root.
#pragma once

#include <span>
#include <string_view>

namespace noisegen {

struct EmbeddedFile {
  std::string_view name;  // e.g. "templates/hash/mod61.glsl"
  std::string_view contents;
};

std::span<const EmbeddedFile> embeddedTemplates();

}  // namespace noisegen
