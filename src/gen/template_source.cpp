#include "gen/template_source.h"

#include <fstream>
#include <sstream>

#include "gen/embedded_templates.h"
#include "io/read_file.h"
#include "run/limits.h"

namespace noisegen {

TemplateSource TemplateSource::embedded() { return TemplateSource(); }

TemplateSource TemplateSource::directory(std::filesystem::path root) {
  TemplateSource source;
  source.root_ = std::move(root);
  return source;
}

Result<std::string> TemplateSource::read(const std::string& name) const {
  if (!root_) {
    for (const EmbeddedFile& file : embeddedTemplates()) {
      if (file.name == name) return std::string(file.contents);
    }
    return runtimeError("template '" + name + "' is not embedded in this build");
  }
  const std::filesystem::path path = *root_ / name;
  // A template that is a folder, a FIFO or a link to /dev/zero is refused, not
  // read without end.
  return io::readBoundedFile(path, kMaxTemplateBytes, "template-dir");
}

std::optional<std::filesystem::path> TemplateSource::pathOf(const std::string& name) const {
  if (!root_) return std::nullopt;
  return *root_ / name;
}

}  // namespace noisegen
