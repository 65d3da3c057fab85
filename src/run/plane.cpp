#include "run/plane.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace noisegen {

Result<Plane> makePlane(const PlaneRequest& request) {
  const std::string size = std::to_string(request.width) + "x" + std::to_string(request.height);
  if (request.width < 1 || request.height < 1 || request.width > kMaxRenderSide ||
      request.height > kMaxRenderSide) {
    return usageError(field("size") + " " + size + ": each side must be 1 to " +
                      std::to_string(kMaxRenderSide));
  }
  if (!(request.scale > 0.0) || !std::isfinite(request.scale)) {
    return usageError(field("scale") + ": must be a finite number greater than 0");
  }
  if (request.maxPixels < 1) return usageError(field("max-pixels") + ": must be at least 1");
  if (request.depth < 1 || request.depth > kMaxRenderSide) {
    return usageError(field("size") + ": a volume's depth must be 1 to " +
                      std::to_string(kMaxRenderSide));
  }
  if (request.depth > 1 && request.region) {
    return usageError(field("region") + ": renders a rectangle of one plane, and " + field("size") +
                      " asks for a volume");
  }
  Plane plane;
  plane.width = request.width;
  plane.height = request.height;
  plane.origin = request.origin;
  plane.scale = request.scale;
  plane.depth = request.depth;
  if (request.region) {
    const glm::ivec4 r = *request.region;
    if (r.x < 0 || r.y < 0 || r.z < 1 || r.w < 1 || std::int64_t{r.x} + r.z > request.width ||
        std::int64_t{r.y} + r.w > request.height) {
      return usageError(field("region") + " " + std::to_string(r.x) + "," + std::to_string(r.y) +
                        "," + std::to_string(r.z) + "," + std::to_string(r.w) +
                        ": must lie inside the " + field("size") + " image (" + size + ")");
    }
    plane.regionX = r.x;
    plane.regionY = r.y;
    plane.width = r.z;
    plane.height = r.w;
  }
  const std::int64_t pixels = std::int64_t{plane.width} * plane.height * plane.depth;
  if (pixels > request.maxPixels) {
    return usageError(field("size") + " " + size +
                      (plane.depth > 1 ? "x" + std::to_string(plane.depth) : std::string()) + ": " +
                      std::to_string(pixels) + " pixels exceeds the limit " + field("max-pixels") +
                      " " + std::to_string(request.maxPixels));
  }
  const double extent =
      request.scale * double(std::max({request.width, request.height, request.depth}));
  for (int axis = 0; axis < 4; ++axis) {
    if (std::abs(request.origin[axis]) + extent > kMaxCoordinate) {
      return usageError(field("origin") + "/" + field("scale") +
                        ": the plane must stay within +-1e9 lattice units");
    }
  }
  return plane;
}

PlaneParams planeParams(const Plane& plane, int dim) {
  PlaneParams params;
  for (int axis = 0; axis < dim; ++axis) {
    const double whole = std::floor(plane.origin[axis]);
    params.originCell[axis] = static_cast<int>(whole);
    params.originFrac[axis] = static_cast<float>(plane.origin[axis] - whole);
  }
  params.stepX.x = static_cast<float>(plane.scale);
  if (dim >= 2) params.stepY.y = static_cast<float>(plane.scale);
  params.width = static_cast<std::uint32_t>(plane.width);
  params.rows = static_cast<std::uint32_t>(plane.height);
  params.firstColumn = static_cast<std::uint32_t>(plane.regionX);
  params.firstRow = static_cast<std::uint32_t>(plane.regionY);
  return params;
}

PlaneParams sliceParams(const Plane& plane, int dim, int slice) {
  Plane moved = plane;
  moved.origin.z = plane.origin.z + double(slice) * plane.scale;
  return planeParams(moved, dim);
}

ref::LatticePoint samplePoint(const PlaneParams& params, int i, int j) {
  ref::LatticePoint point;
  const float fi = static_cast<float>(static_cast<std::uint32_t>(i) + params.firstColumn);
  const float fj = static_cast<float>(static_cast<std::uint32_t>(j) + params.firstRow);
  for (int axis = 0; axis < 4; ++axis) {
    // Same operation order as render.comp: originFrac + stepX * i + stepY * j.
    const float p = params.originFrac[axis] + params.stepX[axis] * fi + params.stepY[axis] * fj;
    const float whole = std::floor(p);
    point.cell[axis] = params.originCell[axis] + static_cast<int>(whole);
    point.frac[axis] = static_cast<double>(p - whole);
  }
  return point;
}

}  // namespace noisegen
