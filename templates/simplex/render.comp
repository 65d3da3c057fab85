// Render, simplex noise: render.comp's plane, its runs of 16 pixels per
// invocation and its four vec4 stores, with row coefficients of its own.
// Along a row the point moves by the constant step D, so while it stays in
// one simplex each corner's offset is d + j D (j pixels on), its kernel
// factor r^2 - |d + j D|^2 = A + j (B + j C) and its g . (d + j D) = E + j H:
// per pixel only the polynomials are left, no locating and no hashing.
// Rows cross simplices at irregular points, so a run is cut into segments:
// each segment locates its first pixel exactly (ng_simplex_locate_skewed, as
// for a single point), hashes that simplex's corners, and computes from the
// row's affine skewed coordinates how many pixels stay inside it
// (ng_segment_length); then all 16 pixels get the segment's polynomials,
// kept from the segment's first pixel on (a later segment overwrites the
// pixels past its start). lavapipe runs every instruction for all lanes and
// leaves a loop only when every lane is done, so this fixed-shape body
// (four vec4s of pixels per segment, no per-pixel branch) costs segments x
// 16 kernel evaluations; at 64 pixels per lattice unit a run of 16 meets
// about two simplices. The skew of the integer cell is exact once per run and
// then carried in float (the cell moves by a few units within a run).
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_dot(), ng_simplex_locate_skewed(), ng_simplex_corners().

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

// A point is kept in a segment only if it lies this far (in lattice units of
// the skewed coordinates) inside every face of the simplex: float rounding of
// d0 is about 1e-7, so a pixel the row-coefficient count keeps is in the
// simplex that locating it alone would find. A pixel nearer a face than this
// starts a segment of its own.
const float NG_SEGMENT_MARGIN = 1e-5;
const float NG_NEVER = 1e30;

// How the row's step moves the simplex's faces, the same for every pixel:
// the skewed offset u = d0 + F sum(d0) changes by w = D + F sum(D) per pixel
// (it leaves the simplex when a component reaches 0 or 1), and the difference
// d0_i - d0_k of two axes by D_i - D_k (the ranks swap when it changes sign).
struct NgRowRates {
  vec4 w;         // per-pixel change of u
  vec4 wInverse;  // 1 / |w|, 0 where w = 0
  vec4 wNever;    // NG_NEVER where w = 0: that component never leaves
  vec4 pairRate;     // D_x - D_y, D_x - D_z, D_y - D_z, D_x - D_w
  vec4 pairInverse;  // 1 / |rate|, 0 where the rate is 0
  vec4 pairNever;
  vec2 pairRateW;  // D_y - D_w, D_z - D_w (4D)
  vec2 pairInverseW;
  vec2 pairNeverW;
};

// 1 / |r| and 0 where r = 0; NG_NEVER where r = 0 and 0 elsewhere.
vec4 ng_inverse_or_zero(vec4 r) {
  return mix(vec4(0.0), 1.0 / abs(r), greaterThan(abs(r), vec4(1e-30)));
}
vec4 ng_never_if_zero(vec4 r) {
  return mix(vec4(NG_NEVER), vec4(0.0), greaterThan(abs(r), vec4(1e-30)));
}

NgRowRates ng_row_rates(vec4 stepX) {
  vec4 step = ng_in_dimensions(stepX);
  NgRowRates r;
  r.w = ng_in_dimensions(step + NG_SIMPLEX_F * (((step.x + step.y) + step.z) + step.w));
  r.pairRate = vec4(step.x - step.y, step.x - step.z, step.y - step.z, step.x - step.w);
  vec4 rateW = vec4(step.y - step.w, step.z - step.w, 0.0, 0.0);
  r.pairRateW = rateW.xy;
  r.wInverse = ng_inverse_or_zero(r.w);
  r.wNever = ng_never_if_zero(r.w);
  r.pairInverse = ng_inverse_or_zero(r.pairRate);
  r.pairNever = ng_never_if_zero(r.pairRate);
  r.pairInverseW = ng_inverse_or_zero(rateW).xy;
  r.pairNeverW = ng_never_if_zero(rateW).xy;
  return r;
}

// Pixels (fractional) until the difference of two axes' offsets, now diff,
// reaches 0 moving at rate per pixel; never if it moves away from 0.
float ng_pair_exit(float diff, float rate, float inverse, float never) {
  // i < k ranks i above k while d0_i >= d0_k: a falling difference crosses
  // from >= 0, a rising one from < 0.
  float distance = rate < 0.0 ? diff : -diff;
  return distance < 0.0 ? NG_NEVER : (distance - NG_SEGMENT_MARGIN) * inverse + never;
}

// How many pixels, from the one located as s (>= 1: the located pixel
// itself), stay inside s's simplex by the margin.
float ng_segment_length(NgSimplexPoint s, NgRowRates r) {
  vec4 d0 = s.d0;
  vec4 u = ng_in_dimensions(d0 + NG_SIMPLEX_F * (((d0.x + d0.y) + d0.z) + d0.w));
  // A rising component leaves through 1, a falling one through 0.
  vec4 distance = mix(u, 1.0 - u, greaterThanEqual(r.w, vec4(0.0)));
  vec4 exits = (distance - NG_SEGMENT_MARGIN) * r.wInverse + r.wNever;
  float first = exits.x;
#if NG_DIM >= 2
  first = min(first, exits.y);
  first = min(first, ng_pair_exit(d0.x - d0.y, r.pairRate.x, r.pairInverse.x, r.pairNever.x));
#endif
#if NG_DIM >= 3
  first = min(first, exits.z);
  first = min(first, ng_pair_exit(d0.x - d0.z, r.pairRate.y, r.pairInverse.y, r.pairNever.y));
  first = min(first, ng_pair_exit(d0.y - d0.z, r.pairRate.z, r.pairInverse.z, r.pairNever.z));
#endif
#if NG_DIM >= 4
  first = min(first, exits.w);
  first = min(first, ng_pair_exit(d0.x - d0.w, r.pairRate.w, r.pairInverse.w, r.pairNever.w));
  first = min(first, ng_pair_exit(d0.y - d0.w, r.pairRateW.x, r.pairInverseW.x, r.pairNeverW.x));
  first = min(first, ng_pair_exit(d0.z - d0.w, r.pairRateW.y, r.pairInverseW.y, r.pairNeverW.y));
#endif
  // Pixels j < first are inside; j = 0 is, by locating it.
  return max(ceil(min(first, 16.0)), 1.0);
}

// One corner along the segment: t = r^2 - |d + j D|^2 = a + j (b + j c) and
// g . (d + j D) = e + j h, for four pixels j at once.
struct NgCornerRow {
  float a, b, e, h;
};

NgCornerRow ng_corner_row(vec4 g, vec4 d, vec4 step) {
  NgCornerRow c;
  c.a = NG_SIMPLEX_R2 - ng_dot(d, d);
  c.b = -2.0 * ng_dot(d, step);
  c.e = ng_dot(g, d);
  c.h = ng_dot(g, step);
  return c;
}

vec4 ng_corner_kernel(NgCornerRow c, float stepSquared, vec4 j) {
  vec4 t = max(fma(fma(vec4(-stepSquared), j, vec4(c.b)), j, vec4(c.a)), 0.0);
  vec4 t2 = t * t;
  return t2 * t2 * fma(vec4(c.h), j, vec4(c.e));
}

struct NgSegment {
  NgCornerRow c0, c1, c2, c3, c4;
};

NgSegment ng_segment(NgSimplexPoint s, vec4 step) {
  NgSimplexCorners corners = ng_simplex_corners(s);
  NgSegment seg;
  seg.c0 = ng_corner_row(corners.g0, s.d0, step);
  seg.c1 = ng_corner_row(corners.g1, s.d0 + corners.o1, step);
  seg.c2 = seg.c3 = seg.c4 = seg.c1;
#if NG_DIM >= 2
  seg.c2 = ng_corner_row(corners.g2, s.d0 + corners.o2, step);
#endif
#if NG_DIM >= 3
  seg.c3 = ng_corner_row(corners.g3, s.d0 + corners.o3, step);
#endif
#if NG_DIM >= 4
  seg.c4 = ng_corner_row(corners.g4, s.d0 + corners.o4, step);
#endif
  return seg;
}

// The noise at four pixels j of the segment (j >= 0 from its first pixel).
vec4 ng_segment_values(NgSegment seg, float stepSquared, vec4 j) {
  vec4 sum = ng_corner_kernel(seg.c0, stepSquared, j) + ng_corner_kernel(seg.c1, stepSquared, j);
#if NG_DIM >= 2
  sum += ng_corner_kernel(seg.c2, stepSquared, j);
#endif
#if NG_DIM >= 3
  sum += ng_corner_kernel(seg.c3, stepSquared, j);
#endif
#if NG_DIM >= 4
  sum += ng_corner_kernel(seg.c4, stepSquared, j);
#endif
  return sum * NG_SIMPLEX_SCALE;
}

// Pixels from the segment's first one on take its values.
vec4 ng_from_segment(vec4 kept, NgSegment seg, float stepSquared, vec4 j) {
  return mix(kept, ng_segment_values(seg, stepSquared, j), greaterThanEqual(j, vec4(0.0)));
}

void main() {
  // The workgroup's runs and rows as the dispatch lays them out, but its
  // invocations in order of rows first: lavapipe packs consecutive
  // invocations into one SIMD vector, and the runs of neighbouring rows
  // cross simplex faces at nearly the same pixels, so the lanes of a vector
  // need fewer segments than neighbouring runs of one row would.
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
  vec4 p0 = ng_in_dimensions(ng_params.originFrac +
                             ng_params.stepX * float(first + ng_params.firstColumn) + rowOffset);
  NgRunSkew run;
  run.sum = ng_cell_sum(originCell + ivec4(floor(p0)));
  ng_skew_cell(run.sum, run.whole, run.a);
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  // The run's pixel indices, 0 to 15.
  const vec4 k0 = vec4(0.0, 1.0, 2.0, 3.0);
  float start = 0.0;
  while (start < 16.0) {
    NgSimplexPoint s = ng_pixel_point(first + uint(start), rowOffset, originCell, run);
    NgSegment seg = ng_segment(s, step);
    q0 = ng_from_segment(q0, seg, stepSquared, k0 - start);
    q1 = ng_from_segment(q1, seg, stepSquared, k0 + (4.0 - start));
    q2 = ng_from_segment(q2, seg, stepSquared, k0 + (8.0 - start));
    q3 = ng_from_segment(q3, seg, stepSquared, k0 + (12.0 - start));
    start += ng_segment_length(s, rates);
  }
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_quads[quad] = q0;
  ng_quads[quad + 1u] = q1;
  ng_quads[quad + 2u] = q2;
  ng_quads[quad + 3u] = q3;
}
