// A volume as a 2D atlas of its slices: `columns` x `rows` tiles, slice z in
// tile (z % columns, z / columns), left to right, top to bottom; tiles past
// the last slice are 0. This is the flipbook that Unreal's volume texture
// (from a 2D texture's tiles), Unity's Texture3D import (columns, rows) and
// Godot's Texture3D import (horizontal and vertical slices) take.
//
// Slices arrive row by row, as for every writer; one row of tiles is held
// (columns x height x width samples) until its last slice is in, so memory
// stays bounded by one row of tiles.
#pragma once

#include <filesystem>
#include <memory>

#include "io/image_writer.h"
#include "util/result.h"

namespace noisegen::io {

// `desc` describes the volume (each slice width x height, depth slices);
// the file is an image of (columns * width) x (rows * height) pixels
// written by openImageWriter(). columns * rows must hold every slice.
Result<std::unique_ptr<ImageWriter>> openAtlasWriter(const std::filesystem::path& path,
                                                     const ImageDesc& desc, int columns, int rows);

}  // namespace noisegen::io
