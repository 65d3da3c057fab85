// The registry as Markdown tables, for docs/variants.md: the page's
// "Axes at a glance" section is this text (`noisegen list markdown` prints
// it, and a test fails when the page and the registry differ).
#pragma once

#include <string>

namespace noisegen {

std::string registryMarkdown();

}  // namespace noisegen
