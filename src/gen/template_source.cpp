#include "gen/template_source.h"

#include <fstream>
#include <sstream>

#include "gen/embedded_templates.h"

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
  std::ifstream in(path, std::ios::binary);
  if (!in) return runtimeError("cannot read template '" + path.string() + "'");
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

std::optional<std::filesystem::path> TemplateSource::pathOf(const std::string& name) const {
  if (!root_) return std::nullopt;
  return *root_ / name;
}

}  // namespace noisegen
