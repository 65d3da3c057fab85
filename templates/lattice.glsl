// What every noise template shares: a corner's gradient and its dot product
// with the offset from that corner. The dot product runs over the variant's
// NG_DIM components only, summed in axis order, so an n-dimensional variant
// never reads the unused components of its vec4 arguments.
// Needs: NG_DIM, ng_in_dimensions (templates/dimensions.glsl), ng_hash,
// ng_grad_vector, ng_fade, ng_lerp.

// Split table reads the corners' gradients from textures instead
// (templates/split/table.glsl, included before this file).
#if !defined(NG_SPLIT_TABLE)
vec4 ng_corner_grad(ivec4 cell, ivec4 corner) {
  return ng_grad_vector(ng_hash(ng_in_dimensions(cell + corner)));
}
#endif

float ng_dot(vec4 g, vec4 f) {
  float r = g.x * f.x;
#if NG_DIM >= 2
  r += g.y * f.y;
#endif
#if NG_DIM >= 3
  r += g.z * f.z;
#endif
#if NG_DIM >= 4
  r += g.w * f.w;
#endif
  return r;
}

// A row through a cell: along a line where only x varies, every corner term
// is g.x * (f.x - c.x) plus a constant r, and the blend over the other axes
// has constant weights. So noise along the line is
//   lerp(fade(f.x), ax * f.x + a0, bx * (f.x - 1) + b0)
// with row = (ax, a0, bx, b0) from ng_cell_row() (noise/noise*.glsl), the
// blend over y, z, w of the pairs ng_row_pair() makes of each x edge.

// The x = 0 and x = 1 corners of one x edge, f relative to the x = 0 corner.
vec4 ng_row_pair(vec4 g0, vec4 g1, vec4 f) {
  vec4 notX = vec4(0.0, 1.0, 1.0, 1.0);
  return vec4(g0.x, ng_dot(g0 * notX, f), g1.x, ng_dot(g1 * notX, f));
}

float ng_row_value(vec4 row, float fx) {
  return ng_lerp(ng_fade(fx), row.x * fx + row.y, row.z * (fx - 1.0) + row.w);
}
