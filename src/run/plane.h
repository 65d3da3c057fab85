// The W x H plane a render samples: pixel (i, j) lies at
// origin + i * scale * e_x + j * scale * e_y (pixel corners, so pixel (0, 0) is
// the origin itself and integer lattice points fall on pixels when 1 / scale
// is an integer).
//
// The origin is split on the CPU in double precision into an integer lattice
// cell and a float fraction; the shader adds only the in-plane float offset.
// samplePoint() repeats the shader's float arithmetic, so the CPU reference
// can be evaluated at exactly the points the GPU evaluated.
#pragma once

#include <cstdint>

#include <optional>

#include <glm/vec4.hpp>

#include "ref/reference.h"
#include "run/limits.h"
#include "util/result.h"

namespace noisegen {

struct Plane {
  int width = 512;
  int height = 512;
  glm::dvec4 origin{0.0};
  double scale = 1.0 / 64.0;  // lattice units per pixel
  // A region of a larger image: output pixel (i, j) is pixel
  // (regionX + i, regionY + j) of the full image, computed with exactly the
  // same arithmetic, so separately rendered tiles assemble bit for bit.
  int regionX = 0;
  int regionY = 0;
  // A volume (3D and 4D variants): `depth` slices, slice k at
  // origin + k * scale * e_z (sliceParams()).
  int depth = 1;
};

// What a user asks for: a `width` x `height` image whose pixel (0, 0) lies
// at `origin`, `scale` lattice units per pixel, optionally only a region
// (x0, y0, w, h) of it.
struct PlaneRequest {
  int width = 512;
  int height = 512;
  glm::dvec4 origin{0.0, 0.0, 0.5, 0.5};
  double scale = 1.0 / 64.0;
  std::optional<glm::ivec4> region;
  std::int64_t maxPixels = kDefaultMaxPixels;
  int depth = 1;  // slices of a volume
};

// The plane of a request, checked before anything is allocated: each side 1
// to kMaxRenderSide, the region inside the image, at most maxPixels pixels,
// every lattice coordinate within +-kMaxCoordinate. Errors name the field
// (size, region, max-pixels, origin, scale).
Result<Plane> makePlane(const PlaneRequest& request);

// What the shader receives (std430 push-constant layout of NgRenderParams).
struct PlaneParams {
  glm::ivec4 originCell{0};
  glm::vec4 originFrac{0.0f};
  glm::vec4 stepX{0.0f};
  glm::vec4 stepY{0.0f};
  std::uint32_t width = 0;
  std::uint32_t rows = 0;
  std::uint32_t firstRow = 0;
  std::uint32_t firstColumn = 0;
};

// Components at index >= dim are zeroed: they do not exist for the variant.
PlaneParams planeParams(const Plane& plane, int dim);

// Slice k of a volume: the plane at origin + k * scale * e_z, the z
// position computed in double before the origin is split, so every slice
// keeps the hash exact and slice k + n equals slice k moved by n * scale.
PlaneParams sliceParams(const Plane& plane, int dim, int slice);

// The lattice point of pixel (i, j), computed as the shader computes it
// (i and j relative to firstColumn and firstRow).
ref::LatticePoint samplePoint(const PlaneParams& params, int i, int j);

}  // namespace noisegen
