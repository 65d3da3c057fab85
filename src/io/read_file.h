// Reading an input file with a bound: a regular file (links followed) of at
// most `maxBytes`, read whole. A folder, a device or a FIFO (/dev/zero, a
// pipe that never ends) is refused rather than read without end. Errors
// name the field.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "util/result.h"

namespace noisegen::io {

Result<std::string> readBoundedFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                                    std::string_view fieldName);

// The checks alone (a regular file, at most `maxBytes`), for readers that
// open the file themselves (OpenEXR).
Status checkInputFile(const std::filesystem::path& path, std::uint64_t maxBytes,
                      std::string_view fieldName);

}  // namespace noisegen::io
