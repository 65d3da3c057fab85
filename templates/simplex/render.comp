// Render, simplex noise: render.comp's plane, its runs of 16 pixels per
// invocation and its four vec4 stores, with simplex noise's own reuse. Rows
// cross simplices at irregular points, so there are no row coefficients;
// instead the corners' gradients are hashed once for the pixels of the run
// that lie in the same simplex (same first corner and axis ranks), and only
// the kernels are summed per pixel. As in render.comp, the inner loop leaves
// as soon as a pixel enters another simplex (lavapipe skips work only by
// leaving loops), and the outer loop runs once per simplex the run crosses.
// The skew of the integer cell is exact once per run and then carried in
// float (the cell moves by a few units within a run); the rest is
// ng_simplex()'s arithmetic.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_simplex_locate(), ng_simplex_corners(), ng_simplex_sum().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

layout(push_constant) uniform NgRenderParams {
  ivec4 originCell;
  vec4 originFrac;
  vec4 stepX;
  vec4 stepY;
  uint width;
  uint rows;
  uint firstRow;
  uint firstColumn;
} ng_params;

// Row j of the band starts at float j * ng_row_stride().
layout(std430, set = 0, binding = 0) writeonly buffer NgOutput { vec4 ng_quads[]; };

uint ng_row_stride() { return (ng_params.width + 15u) & ~15u; }

// The skew of the run's first cell, F s0 = whole0 + a0, is computed exactly
// once (ng_skew_cell); a later cell of the run differs from it by a small
// integer d, and F (s0 + d) = whole0 + a0 + F d.
struct NgRunSkew {
  int sum;
  int whole;
  float a;
};

NgSimplexPoint ng_pixel_point(uint column, vec4 rowOffset, ivec4 originCell, NgRunSkew run) {
  vec4 p = ng_in_dimensions(ng_params.originFrac +
                            ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
  vec4 whole = floor(p);
  ivec4 cell = originCell + ivec4(whole);
  float t = run.a + NG_SIMPLEX_F * float(ng_cell_sum(cell) - run.sum);
  float carry = floor(t);
  return ng_simplex_locate_skewed(cell, p - whole, run.whole + int(carry), t - carry);
}

void main() {
  uint row = gl_GlobalInvocationID.y;
  uint first = gl_GlobalInvocationID.x * 16u;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  // The run's values pass through q0..q3 as a shift register (render.comp).
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  uint column = first;
  vec4 p0 = ng_in_dimensions(ng_params.originFrac +
                             ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
  NgRunSkew run;
  run.sum = ng_cell_sum(originCell + ivec4(floor(p0)));
  ng_skew_cell(run.sum, run.whole, run.a);
  NgSimplexPoint s = ng_pixel_point(column, rowOffset, originCell, run);
  while (column < first + 16u) {
    NgSimplexCorners corners = ng_simplex_corners(s);
    ivec4 base = s.base;
    ivec4 rank = s.rank;
    do {
      float value = ng_simplex_sum(s, corners).v;
      q0 = vec4(q0.yzw, q1.x);
      q1 = vec4(q1.yzw, q2.x);
      q2 = vec4(q2.yzw, q3.x);
      q3 = vec4(q3.yzw, value);
      ++column;
      s = ng_pixel_point(column, rowOffset, originCell, run);
    } while (column < first + 16u && all(equal(s.base, base)) && all(equal(s.rank, rank)));
  }
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_quads[quad] = q0;
  ng_quads[quad + 1u] = q1;
  ng_quads[quad + 2u] = q2;
  ng_quads[quad + 3u] = q3;
}
