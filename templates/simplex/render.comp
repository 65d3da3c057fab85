// Render, simplex noise: render.comp's plane, its runs of 16 pixels per
// invocation and its four vec4 stores, with row coefficients of its own.
// Along a row the point moves by the constant step D, so each simplex corner
// c's offset is d + j D (j pixels on), its kernel factor
// r^2 - |d + j D|^2 = A + j (B + j C) and its g . (d + j D) = E + j H: per
// pixel only the polynomials are left, no locating and no hashing
// (templates/simplex/run_rows.glsl). Rows cross simplices at irregular
// points, so each run locates its first pixel exactly (ng_simplex_locate,
// as for a single point, the cell's skew from a 64-bit F) and then finds the
// corners it meets in one of two ways (ng_simplex_run): where kernels end
// with their simplices it walks from simplex to simplex through the faces
// the row crosses (templates/simplex/run_walk.glsl); where they reach past
// them (Gustavson's r^2 = 0.6 in 3D and 4D) every pixel must get exactly
// the simplex the reference finds, and it cuts the run into segments, each
// located exactly (templates/simplex/run_segments.glsl). Either way each
// corner the run meets is hashed once and its kernel evaluated once over the
// 16 pixels (about five per run at 64 pixels per lattice unit in 3D).
// lavapipe runs every instruction for all lanes and leaves a loop only when
// every lane is done; the lanes are numbered rows first, so they cross faces
// at nearly the same pixels.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_simplex_run() and what run_rows.glsl needs.

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

// The plane: ng_params (templates/main/plane.glsl, read first in main).

// Row j of the band starts at float j * ng_row_stride().

uint ng_row_stride() { return (ng_params.width + 15u) & ~15u; }

void main() {
  ng_read_plane();
  // The workgroup's runs and rows as the dispatch lays them out, but its
  // invocations in order of rows first: lavapipe packs consecutive
  // invocations into one SIMD vector, and the runs of neighbouring rows
  // cross simplex faces at nearly the same pixels, so the lanes of a vector
  // need fewer passes than neighbouring runs of one row would.
  uint localRun = gl_LocalInvocationIndex / uint(NG_LOCAL_SIZE_Y);
  uint localRow = gl_LocalInvocationIndex % uint(NG_LOCAL_SIZE_Y);
  uint row = gl_WorkGroupID.y * uint(NG_LOCAL_SIZE_Y) + localRow;
  uint first = (gl_WorkGroupID.x * uint(NG_LOCAL_SIZE_X) + localRun) * 16u;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  vec4 step = ng_in_dimensions(ng_params.stepX);
  float stepSquared = ng_dot(step, step);
  NgRowRates rates = ng_row_rates(step);
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  NgSimplexPoint start = ng_pixel_point(first, rowOffset, originCell);
  ng_simplex_run(first, rowOffset, originCell, start, rates, step, stepSquared, q0, q1, q2,
                 q3);
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_store_run16(quad, q0, q1, q2, q3);
}
