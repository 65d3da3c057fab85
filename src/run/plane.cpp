#include "run/plane.h"

#include <cmath>

namespace noisegen {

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
