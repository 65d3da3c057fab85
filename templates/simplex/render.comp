// Render, simplex noise: render.comp's plane, its runs of 16 pixels per
// invocation and its four vec4 stores, with row coefficients of its own.
// Along a row the point moves by the constant step D, so each simplex corner
// c's offset is d + j D (j pixels on), its kernel factor
// r^2 - |d + j D|^2 = A + j (B + j C) and its g . (d + j D) = E + j H: per
// pixel only the polynomials are left, no locating and no hashing.
// Rows cross simplices at irregular points, so a run is cut into segments:
// each segment locates its first pixel exactly (ng_simplex_locate_skewed, as
// for a single point) and computes from the row's affine skewed coordinates
// how many pixels stay inside it (ng_segment_length). Neighbouring segments
// share corners (a row leaves a simplex through a face, and the simplices
// around a corner form a convex set, so the pixels in simplices of corner c
// are one interval of the run). The run keeps one slot per corner of the
// current simplex: its lattice point, its row polynomials (set up once, when
// the corner enters) and the pixel it entered at. A new segment replaces the
// corners it does not share, one per pass of the loop: the corner that
// leaves adds its kernel to the pixels of its interval (to all 16 where
// kernels end with their simplices: NG_KERNEL_ENDS_WITH_SIMPLICES), the one
// that enters is hashed. At the end of the run the corners left add theirs.
// So each corner the run meets is hashed once and its kernel evaluated once
// over the 16 pixels (about five per run at 64 pixels per lattice unit in
// 3D, where a fresh set per segment needed about eight). lavapipe runs every
// instruction for all lanes and leaves a loop only when every lane is done;
// the lanes are numbered rows first, so they cross faces at nearly the same
// pixels. The skew of the integer cell is exact once per run and then
// carried in float (the cell moves by a few units within a run).
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_dot(), ng_simplex_locate_skewed(),
// ng_simplex_step(), ng_simplex_offset(), ng_simplex_hash(), ng_grad_vector().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

// The plane: ng_params (templates/main/plane.glsl, read first in main).

// Row j of the band starts at float j * ng_row_stride().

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

// One corner of the current simplex: its lattice point, its row
// polynomials from the pixel it entered at (`from`) on.
struct NgSlot {
  ivec4 vertex;
  NgCornerRow row;
  float from;
};

NgSlot ng_pick(bool second, NgSlot a, NgSlot b) {
  NgSlot r;
  r.vertex = second ? b.vertex : a.vertex;
  r.row.a = second ? b.row.a : a.row.a;
  r.row.b = second ? b.row.b : a.row.b;
  r.row.e = second ? b.row.e : a.row.e;
  r.row.h = second ? b.row.h : a.row.h;
  r.from = second ? b.from : a.from;
  return r;
}

// Corner m of the simplex located as s, entering at pixel `at`.
NgSlot ng_slot(NgSimplexPoint s, int m, float at, vec4 step) {
  NgSlot slot;
  slot.vertex = s.base + ng_simplex_step(s, m);
  slot.row = ng_corner_row(ng_grad_vector(ng_simplex_hash(slot.vertex)),
                           s.d0 + ng_simplex_offset(s, m), step);
  slot.from = at;
  return slot;
}

// The corners' lattice points of the simplex located as s (past NG_DIM + 1
// repeats of corner 0, which leave membership unchanged).
struct NgVertices {
  ivec4 v0, v1, v2, v3, v4;
};

NgVertices ng_vertices(NgSimplexPoint s) {
  NgVertices w;
  w.v0 = s.base;
  w.v1 = s.base + ng_simplex_step(s, 1);
  w.v2 = w.v3 = w.v4 = w.v0;
#if NG_DIM >= 2
  w.v2 = s.base + ng_simplex_step(s, 2);
#endif
#if NG_DIM >= 3
  w.v3 = s.base + ng_simplex_step(s, 3);
#endif
#if NG_DIM >= 4
  w.v4 = s.base + ng_simplex_step(s, 4);
#endif
  return w;
}

bool ng_same(ivec4 a, ivec4 b) { return all(equal(a, b)); }

bool ng_among(ivec4 v, NgVertices w) {
  return ng_same(v, w.v0) || ng_same(v, w.v1) || ng_same(v, w.v2) || ng_same(v, w.v3) ||
         ng_same(v, w.v4);
}

// The slots of the current simplex (those past NG_DIM + 1 are never read).
struct NgSlots {
  NgSlot s0, s1, s2, s3, s4;
};

NgVertices ng_slot_vertices(NgSlots k) {
  NgVertices w;
  w.v0 = k.s0.vertex;
  w.v1 = k.s1.vertex;
  w.v2 = w.v3 = w.v4 = w.v0;
#if NG_DIM >= 2
  w.v2 = k.s2.vertex;
#endif
#if NG_DIM >= 3
  w.v3 = k.s3.vertex;
#endif
#if NG_DIM >= 4
  w.v4 = k.s4.vertex;
#endif
  return w;
}

// Slot i = `entering` where `replace` is i.
void ng_put(inout NgSlots k, int replace, NgSlot entering) {
  k.s0 = ng_pick(replace == 0, k.s0, entering);
  k.s1 = ng_pick(replace == 1, k.s1, entering);
#if NG_DIM >= 2
  k.s2 = ng_pick(replace == 2, k.s2, entering);
#endif
#if NG_DIM >= 3
  k.s3 = ng_pick(replace == 3, k.s3, entering);
#endif
#if NG_DIM >= 4
  k.s4 = ng_pick(replace == 4, k.s4, entering);
#endif
}

// Where r^2 is at most the squared distance from a corner to the opposite
// faces of its simplices (0.5 with this skew in 2D-4D, 1 on 1D's integer
// lattice: docs/variants.md, "simplex"; tests/unit/simplex_star_test.cpp), a
// corner's kernel is 0 outside its simplices, so the pixels of the run in
// simplices without the corner get 0 from it anyway and its kernel needs no
// interval. With Gustavson's 0.6 in 3D and 4D a kernel reaches past its
// simplices, and only the pixels of the corner's interval may take it.
const bool NG_KERNEL_ENDS_WITH_SIMPLICES =
    NG_DIM == 1 ? NG_SIMPLEX_R2 <= 1.0 : NG_SIMPLEX_R2 <= 0.5;

// The pixels k from `from` to `until` - 1 (step(e, k) is 1 where k >= e),
// or, where a kernel ends with its simplices, every pixel if that interval
// is not empty.
vec4 ng_corner_interval(vec4 k, float from, float until) {
  if (NG_KERNEL_ENDS_WITH_SIMPLICES) return vec4(until > from ? 1.0 : 0.0);
  return step(vec4(from), k) - step(vec4(until), k);
}

// A corner's kernel over the run's pixels from its `from` to `until` - 1,
// added to the four vec4s of the run.
void ng_add_corner(NgSlot s, float until, float stepSquared, inout vec4 q0, inout vec4 q1,
                   inout vec4 q2, inout vec4 q3) {
  const vec4 k0 = vec4(0.0, 1.0, 2.0, 3.0);
  vec4 k = k0;
  q0 += ng_corner_kernel(s.row, stepSquared, k - s.from) * ng_corner_interval(k, s.from, until);
  k = k0 + 4.0;
  q1 += ng_corner_kernel(s.row, stepSquared, k - s.from) * ng_corner_interval(k, s.from, until);
  k = k0 + 8.0;
  q2 += ng_corner_kernel(s.row, stepSquared, k - s.from) * ng_corner_interval(k, s.from, until);
  k = k0 + 12.0;
  q3 += ng_corner_kernel(s.row, stepSquared, k - s.from) * ng_corner_interval(k, s.from, until);
}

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
  vec4 p0 = ng_in_dimensions(ng_params.originFrac +
                             ng_params.stepX * float(first + ng_params.firstColumn) + rowOffset);
  NgRunSkew run;
  run.sum = ng_cell_sum(originCell + ivec4(floor(p0)));
  ng_skew_cell(run.sum, run.whole, run.a);
  // The first segment's corners.
  NgSimplexPoint s = ng_pixel_point(first, rowOffset, originCell, run);
  NgSlots slots;
  slots.s0 = ng_slot(s, 0, 0.0, step);
  slots.s1 = ng_slot(s, 1, 0.0, step);
  slots.s2 = slots.s3 = slots.s4 = slots.s0;
#if NG_DIM >= 2
  slots.s2 = ng_slot(s, 2, 0.0, step);
#endif
#if NG_DIM >= 3
  slots.s3 = ng_slot(s, 3, 0.0, step);
#endif
#if NG_DIM >= 4
  slots.s4 = ng_slot(s, 4, 0.0, step);
#endif
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  float end = ng_segment_length(s, rates);
  // Each pass locates the segment starting at `end` and swaps one corner it
  // does not share; once it shares all, the run moves past it. (Each swap
  // brings one of its corners in, so a segment takes at most NG_DIM + 1
  // passes; the bound on passes is never reached.) The test comes after the
  // body: lavapipe leaves a loop only at the end of a pass, so a test at the
  // top would run the body once more under an empty mask after the last
  // lane's last pass; behind the `if`, a vector none of whose runs leaves
  // its first simplex still pays one pass, as a `for` would.
  if (end < 16.0) {
    int pass = 0;
    do {
      NgSimplexPoint next = ng_pixel_point(first + uint(end), rowOffset, originCell, run);
      NgVertices entering = ng_vertices(next);
      NgVertices kept = ng_slot_vertices(slots);
      // The first slot whose corner the segment lacks, and the first of the
      // segment's corners no slot holds; how many slots must go.
      int leaving = -1, leavingCount = 0;
      int arriving = -1;
  #if NG_DIM >= 4
      if (!ng_among(slots.s4.vertex, entering)) { leaving = 4; ++leavingCount; }
      if (!ng_among(entering.v4, kept)) arriving = 4;
  #endif
  #if NG_DIM >= 3
      if (!ng_among(slots.s3.vertex, entering)) { leaving = 3; ++leavingCount; }
      if (!ng_among(entering.v3, kept)) arriving = 3;
  #endif
  #if NG_DIM >= 2
      if (!ng_among(slots.s2.vertex, entering)) { leaving = 2; ++leavingCount; }
      if (!ng_among(entering.v2, kept)) arriving = 2;
  #endif
      if (!ng_among(slots.s1.vertex, entering)) { leaving = 1; ++leavingCount; }
      if (!ng_among(entering.v1, kept)) arriving = 1;
      if (!ng_among(slots.s0.vertex, entering)) { leaving = 0; ++leavingCount; }
      if (!ng_among(entering.v0, kept)) arriving = 0;
      // The leaving corner's kernel over its pixels (none when nothing
      // leaves); the arriving corner takes its slot.
      NgSlot gone = slots.s0;
      gone = ng_pick(leaving == 1, gone, slots.s1);
  #if NG_DIM >= 2
      gone = ng_pick(leaving == 2, gone, slots.s2);
  #endif
  #if NG_DIM >= 3
      gone = ng_pick(leaving == 3, gone, slots.s3);
  #endif
  #if NG_DIM >= 4
      gone = ng_pick(leaving == 4, gone, slots.s4);
  #endif
      ng_add_corner(gone, leaving >= 0 ? end : gone.from, stepSquared, q0, q1, q2, q3);
      ng_put(slots, leaving, ng_slot(next, max(arriving, 0), end, step));
      end += leavingCount <= 1 ? ng_segment_length(next, rates) : 0.0;
    } while (++pass < 16 * (NG_DIM + 1) && end < 16.0);
  }
  ng_add_corner(slots.s0, 16.0, stepSquared, q0, q1, q2, q3);
  ng_add_corner(slots.s1, 16.0, stepSquared, q0, q1, q2, q3);
#if NG_DIM >= 2
  ng_add_corner(slots.s2, 16.0, stepSquared, q0, q1, q2, q3);
#endif
#if NG_DIM >= 3
  ng_add_corner(slots.s3, 16.0, stepSquared, q0, q1, q2, q3);
#endif
#if NG_DIM >= 4
  ng_add_corner(slots.s4, 16.0, stepSquared, q0, q1, q2, q3);
#endif
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_store_run16(quad, q0 * NG_SIMPLEX_SCALE, q1 * NG_SIMPLEX_SCALE, q2 * NG_SIMPLEX_SCALE,
                 q3 * NG_SIMPLEX_SCALE);
}
