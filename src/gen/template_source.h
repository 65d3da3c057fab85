// Where GLSL templates come from: the copies embedded at build time, or a
// folder on disk (--template-dir), so a build system can track the files
// through a depfile and a template can be edited without rebuilding noisegen.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "util/result.h"

namespace noisegen {

class TemplateSource {
 public:
  // The templates compiled into this binary.
  static TemplateSource embedded();
  // Templates read from `root`/templates/...; `root` is the folder that holds templates/.
  static TemplateSource directory(std::filesystem::path root);

  // `name` is a repository path such as "templates/hash/mod61.glsl".
  Result<std::string> read(const std::string& name) const;

  // The on-disk path a depfile should name, when the source is a directory.
  std::optional<std::filesystem::path> pathOf(const std::string& name) const;

 private:
  std::optional<std::filesystem::path> root_;
};

}  // namespace noisegen
