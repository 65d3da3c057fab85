// Simplex noise's runs where kernels reach past their simplices
// (Gustavson's r^2 = 0.6 in 3D and 4D; templates/simplex/render.comp): the
// run is cut into segments, one per simplex it crosses. Each segment locates
// its first pixel exactly (ng_pixel_point, as for a single point) and counts
// from the row's affine skewed coordinates how many pixels stay inside it
// (ng_segment_length), so every pixel gets the simplex that locating it
// alone would find, ties included: a pixel given the wrong one would be off
// by up to about 3e-3 here. The run keeps one slot per corner of the current
// simplex: its lattice point, its row polynomials (set up once, when the
// corner enters) and the pixel it entered at. A new segment replaces the
// corners it does not share, one per pass of the loop: the corner that
// leaves adds its kernel to the pixels of its interval, the one that enters
// is hashed. At the end of the run the corners left add theirs.
// Needs: templates/simplex/run_rows.glsl.

// A point is kept in a segment only if it lies this far (in lattice units of
// the skewed coordinates) inside every face of the simplex: float rounding of
// d0 is about 1e-7, so a pixel the row-coefficient count keeps is in the
// simplex that locating it alone would find. A pixel nearer a face than this
// starts a segment of its own.
const float NG_SEGMENT_MARGIN = 1e-5;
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

// Adds the run's 16 values to q0-q3 (zero on entry), from its first pixel
// located as s.
void ng_simplex_run(uint first, vec4 rowOffset, ivec4 originCell, NgSimplexPoint s,
                    NgRowRates rates, vec4 step, float stepSquared, inout vec4 q0, inout vec4 q1,
                    inout vec4 q2, inout vec4 q3) {
  // The first segment's corners.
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
      NgSimplexPoint next = ng_pixel_point(first + uint(end), rowOffset, originCell);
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
  ng_scale_run(q0, q1, q2, q3);
}
