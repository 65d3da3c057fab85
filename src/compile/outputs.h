// Text forms of compiled output for build systems: a C header holding the
// SPIR-V words, and a make-syntax depfile.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "compile/compile.h"

namespace noisegen {

// "d3-corner-mod61-quintic-compute" -> "ng_d3_corner_mod61_quintic_compute".
std::string defaultArrayName(std::string_view canonicalName);

// True for a valid C identifier.
bool isCIdentifier(std::string_view name);

// #include <stdint.h>, `static const uint32_t NAME[]` and
// `static const uint32_t NAME_size` (bytes). `comment` heads the file.
std::string cHeader(const SpirvModule& module, std::string_view name, std::string_view comment);

// False for a path no depfile can hold: Make and Ninja end a rule at a
// newline and split at a tab, and neither has an escape for them.
bool canNameInDepfile(std::string_view path);

// "target1 target2: dep1 dep2\n" in make syntax (spaces, '#', ':' and '$' escaped), which
// CMake's DEPFILE and Ninja's deps = gcc read. Each dependency also gets an
// empty rule, as gcc -MP writes, so deleting one does not break the build.
std::string makeDepfile(const std::vector<std::string>& targets,
                        const std::vector<std::string>& dependencies);

}  // namespace noisegen
