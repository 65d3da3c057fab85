// Simplex noise's runs where kernels end with their simplices
// (NG_SIMPLEX_KERNEL_ENDS; templates/simplex/render.comp): from its first
// pixel, located exactly, the run walks from simplex to simplex. A straight
// row crosses each hyperplane of the skewed lattice's arrangement (u_k = n,
// u_i - u_k = n for integers n) at most once and always the same way, so
// the face it leaves a simplex by is the first one ahead that it reaches,
// and that face says which corner leaves and which enters (ng_walk_cross),
// with no locating and no comparing of corners. A corner's simplices form a
// convex set bounded by such hyperplanes, so a corner that has left never
// comes back: each corner the run meets is hashed once, and its kernel, 0
// outside its simplices, is added to all 16 pixels as it enters. Float
// rounding can take a crossing a little early or late, which changes a
// kernel only where it is within that rounding of 0 (on the faces, which is
// why kernels reaching past their simplices take
// templates/simplex/run_segments.glsl instead).
// Needs: templates/simplex/run_rows.glsl.

// The walk's state: the current simplex's first corner as an offset from
// the first simplex's, and its ranks (NgSimplexPoint.rank).
struct NgWalk {
  ivec4 moved;
  ivec4 rank;
};

// Offset from the current simplex's first corner to the run's first pixel:
// the first simplex's d0 less the unskewed move (whole numbers and G, so no
// rounding carries from one crossing to the next).
vec4 ng_walk_offset(NgSimplexPoint start, NgWalk w) {
  vec4 moved = vec4(w.moved);
  return ng_in_dimensions(start.d0 - moved +
                          NG_SIMPLEX_G * (((moved.x + moved.y) + moved.z) + moved.w));
}

// The face the row leaves the current simplex by: the time it reaches it
// (pixels from the run's first) and what crossing it does (`code`): 0-3 the
// offset on that axis rises through 1 (the first corner moves up the axis),
// 4-7 it falls through 0 (moves down), 8 + r the axes of ranks r and r + 1
// swap.
struct NgExit {
  float time;
  int code;
};

void ng_consider(inout NgExit best, float time, int code) {
  bool earlier = time < best.time;
  best.time = earlier ? time : best.time;
  best.code = earlier ? code : best.code;
}

// Axes i < k, ranked rankI and rankK, whose offsets differ by diff at the
// first pixel and by rate more per pixel: their face is one of the
// simplex's if the ranks are adjacent, and ahead if the upper one falls
// toward the lower.
void ng_consider_pair(inout NgExit best, float diff, int rankI, int rankK, float rate,
                      float inverse, float never) {
  bool iAbove = rankI > rankK;
  bool ahead = abs(rankI - rankK) == 1 && (iAbove ? rate < 0.0 : rate > 0.0);
  float time = (iAbove ? diff : -diff) * inverse + never;
  ng_consider(best, ahead ? time : NG_NEVER, 8 + min(rankI, rankK));
}

NgExit ng_walk_exit(NgSimplexPoint start, NgWalk w, NgRowRates r, ivec4 cubeCode) {
  vec4 d0 = ng_walk_offset(start, w);
  vec4 u = ng_in_dimensions(d0 + NG_SIMPLEX_F * (((d0.x + d0.y) + d0.z) + d0.w));
  // Only the top-ranked axis can rise through 1, and only the bottom one
  // fall through 0 (1D's one axis is both).
  bvec4 rising = greaterThanEqual(r.w, vec4(0.0));
  bvec4 ahead = equal(w.rank, mix(ivec4(0), ivec4(NG_DIM - 1), rising));
  vec4 time = mix(u, 1.0 - u, rising) * r.wInverse + r.wNever;
  vec4 cube = mix(vec4(NG_NEVER), time, ahead);
  NgExit best;
  best.time = cube.x;
  best.code = cubeCode.x;
#if NG_DIM >= 2
  ng_consider(best, cube.y, cubeCode.y);
  ng_consider_pair(best, d0.x - d0.y, w.rank.x, w.rank.y, r.pairRate.x, r.pairInverse.x,
                   r.pairNever.x);
#endif
#if NG_DIM >= 3
  ng_consider(best, cube.z, cubeCode.z);
  ng_consider_pair(best, d0.x - d0.z, w.rank.x, w.rank.z, r.pairRate.y, r.pairInverse.y,
                   r.pairNever.y);
  ng_consider_pair(best, d0.y - d0.z, w.rank.y, w.rank.z, r.pairRate.z, r.pairInverse.z,
                   r.pairNever.z);
#endif
#if NG_DIM >= 4
  ng_consider(best, cube.w, cubeCode.w);
  ng_consider_pair(best, d0.x - d0.w, w.rank.x, w.rank.w, r.pairRate.w, r.pairInverse.w,
                   r.pairNever.w);
  ng_consider_pair(best, d0.y - d0.w, w.rank.y, w.rank.w, r.pairRateW.x, r.pairInverseW.x,
                   r.pairNeverW.x);
  ng_consider_pair(best, d0.z - d0.w, w.rank.z, w.rank.w, r.pairRateW.y, r.pairInverseW.y,
                   r.pairNeverW.y);
#endif
  return best;
}

// Crosses the face `code` and returns the corner that enters. Corner m
// steps from the first corner along the axes of rank >= NG_DIM - m. Moving
// up an axis drops corner 0, the axis ranks lowest and the others keep
// their order, so the old corner m + 1 is the new m and the new corner
// NG_DIM enters; moving down drops corner NG_DIM, the axis ranks highest,
// and the new corner 0 enters; swapping ranks r and r + 1 changes only
// corner NG_DIM - 1 - r.
int ng_walk_cross(inout NgWalk w, int code) {
  bool up = code < 4, down = code >= 4 && code < 8;
  bvec4 axis = equal(ivec4(0, 1, 2, 3), ivec4(code & 3));
  w.moved += code < 8 ? ivec4(axis) * (up ? 1 : -1) : ivec4(0);
  int r = code - 8;
  ivec4 swapped = mix(mix(w.rank, ivec4(r), equal(w.rank, ivec4(r + 1))), ivec4(r + 1),
                      equal(w.rank, ivec4(r)));
  ivec4 shifted = mix(w.rank + (up ? 1 : -1), ivec4(up ? 0 : NG_DIM - 1), axis);
  w.rank = code < 8 ? shifted : swapped;
  return up ? NG_DIM : (down ? 0 : NG_DIM - 1 - r);
}

// Corner m of the walk's simplex, its row polynomials from pixel `at` on.
NgSlot ng_walk_corner(NgSimplexPoint start, NgWalk w, int m, float at, vec4 step) {
  NgSimplexPoint s;
  s.base = start.base + w.moved;
  s.rank = w.rank;
  s.d0 = ng_walk_offset(start, w) + at * step;
  return ng_slot(s, m, at, step);
}

// Set per plane (src/gen/specialization.cpp): true where a pixel's step
// is longer than half a lattice unit. There the walk would also cross
// simplices between pixels, about four faces per lattice unit in 3D and
// each crossing about a corner's cost, and each pixel located and summed on
// its own costs less; the values agree to float rounding.
layout(constant_id = 0) const bool NG_LONG_STEPS = false;

// Each pixel on its own, as ng_simplex() finds it.
void ng_pixel_by_pixel(uint first, vec4 rowOffset, ivec4 originCell, inout vec4 q0,
                       inout vec4 q1, inout vec4 q2, inout vec4 q3) {
  const vec4 k0 = vec4(0.0, 1.0, 2.0, 3.0);
  for (uint j = 0u; j < 16u; ++j) {
    NgSimplexPoint s = ng_pixel_point(first + j, rowOffset, originCell);
    float v = ng_simplex_sum(s, ng_simplex_corners(s)).v;
    vec4 k = vec4(float(j));
    q0 += v * vec4(equal(k0, k));
    q1 += v * vec4(equal(k0 + 4.0, k));
    q2 += v * vec4(equal(k0 + 8.0, k));
    q3 += v * vec4(equal(k0 + 12.0, k));
  }
}

// Adds the run's 16 values to q0-q3 (zero on entry), from its first pixel
// located as `start`.
void ng_simplex_run(uint first, vec4 rowOffset, ivec4 originCell,
                    NgSimplexPoint start, NgRowRates rates, vec4 step, float stepSquared,
                    inout vec4 q0, inout vec4 q1, inout vec4 q2, inout vec4 q3) {
  if (NG_LONG_STEPS) {
    ng_pixel_by_pixel(first, rowOffset, originCell, q0, q1, q2, q3);
    return;
  }
  NgWalk w;
  w.moved = ivec4(0);
  w.rank = start.rank;
  // The first simplex's corners.
  ng_add_corner(ng_walk_corner(start, w, 0, 0.0, step), 16.0, stepSquared, q0, q1, q2, q3);
  ng_add_corner(ng_walk_corner(start, w, 1, 0.0, step), 16.0, stepSquared, q0, q1, q2, q3);
#if NG_DIM >= 2
  ng_add_corner(ng_walk_corner(start, w, 2, 0.0, step), 16.0, stepSquared, q0, q1, q2, q3);
#endif
#if NG_DIM >= 3
  ng_add_corner(ng_walk_corner(start, w, 3, 0.0, step), 16.0, stepSquared, q0, q1, q2, q3);
#endif
#if NG_DIM >= 4
  ng_add_corner(ng_walk_corner(start, w, 4, 0.0, step), 16.0, stepSquared, q0, q1, q2, q3);
#endif
  // The code of each axis's cell face (the row's direction decides it).
  ivec4 cubeCode =
      ivec4(0, 1, 2, 3) + mix(ivec4(4), ivec4(0), greaterThanEqual(rates.w, vec4(0.0)));
  NgExit exit = ng_walk_exit(start, w, rates, cubeCode);
  // Pixel 15 is the run's last: a face crossed after it lets in a corner
  // whose kernel is 0 on the run's pixels. Each pass crosses one
  // hyperplane, and a family of parallel ones (u_k = n, or u_i - u_k = n)
  // meets the run at most 15 |rate| + 1 times, so `crossings` (the ten
  // families of 4D, and two for rounding) bounds the passes: a guard, the
  // walk ends at pixel 15 first. Beyond about half a lattice unit per pixel
  // the walk also crosses simplices between pixels and its passes grow with
  // the step (NG_LONG_STEPS takes such planes pixel by pixel). The test comes
  // after the body: lavapipe leaves a loop only at the end of a pass, so a
  // test at the top would run the body once more under an empty mask.
  vec4 rates4 = abs(rates.w) + abs(rates.pairRate);
  vec2 ratesW = abs(rates.pairRateW);
  int crossings =
      int(15.0 * ((((rates4.x + rates4.y) + rates4.z) + rates4.w) + (ratesW.x + ratesW.y))) + 12;
  if (exit.time <= 15.0) {
    int pass = 0;
    do {
      int m = ng_walk_cross(w, exit.code);
      NgSlot entering = ng_walk_corner(start, w, m, exit.time, step);
      ng_add_corner(entering, 16.0, stepSquared, q0, q1, q2, q3);
      exit = ng_walk_exit(start, w, rates, cubeCode);
    } while (++pass < crossings && exit.time <= 15.0);
  }
  ng_scale_run(q0, q1, q2, q3);
}
