// Simplex noise's runs, the parts both ways of crossing a run share
// (templates/simplex/render.comp): a pixel located exactly, how the row's
// step moves the simplices' faces, and a corner's kernel along the row as
// polynomials in the pixel index, added to the run's 16 values.
// Needs: ng_params, ng_in_dimensions(), ng_dot(), ng_cell_sum(),
// ng_simplex_locate(), ng_simplex_step(), ng_simplex_offset(),
// ng_simplex_hash(), ng_grad_vector(), NG_SIMPLEX_KERNEL_ENDS.

// Pixel `column` of the row at rowOffset, located exactly (its cell's skew
// from the 64-bit fixed-point F, ng_simplex_locate: about 0.05 million
// instructions per 512x512 render per call in a run, where carrying the run's
// first skew in float loses the simplex once a run spans thousands of cells).
NgSimplexPoint ng_pixel_point(uint column, vec4 rowOffset, ivec4 originCell) {
  vec4 p = ng_in_dimensions(ng_params.originFrac +
                            ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
  vec4 whole = floor(p);
  return ng_simplex_locate(originCell + ivec4(whole), p - whole);
}

const float NG_NEVER = 1e30;

// How the row's step moves the simplex's faces, the same for every pixel:
// the skewed offset u = d0 + F sum(d0) changes by w = D + F sum(D) per pixel
// (the first corner moves when a component reaches 0 or 1), and the
// difference d0_i - d0_k of two axes by D_i - D_k (their ranks swap when it
// changes sign).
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

// One corner along the run: t = r^2 - |d + j D|^2 = a + j (b + j c) and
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

// Corner m of the simplex s, entering at pixel `at` (s.d0: the offset of
// pixel `at` from the simplex's first corner).
NgSlot ng_slot(NgSimplexPoint s, int m, float at, vec4 step) {
  NgSlot slot;
  slot.vertex = s.base + ng_simplex_step(s, m);
  slot.row = ng_corner_row(ng_grad_vector(ng_simplex_hash(slot.vertex)),
                           s.d0 + ng_simplex_offset(s, m), step);
  slot.from = at;
  return slot;
}

// Where a corner's kernel is 0 outside its simplices (NG_SIMPLEX_KERNEL_ENDS:
// r^2 at most the squared distance from a corner to the faces opposite it,
// 0.5 with this skew in 2D-4D and 1 on 1D's integer lattice; docs/
// variants.md, "simplex"; tests/unit/simplex_star_test.cpp), the pixels of
// the run outside its simplices get 0 from it anyway, so it needs no
// interval: such kernels take the walk (run_walk.glsl), which adds each
// corner it meets to all 16 pixels. With Gustavson's 0.6 in 3D and 4D a
// kernel reaches past its simplices, and only the pixels of the corner's
// interval may take it: k from `from` to `until` - 1 (step(e, k) is 1 where
// k >= e).
vec4 ng_corner_interval(vec4 k, float from, float until) {
#if NG_SIMPLEX_KERNEL_ENDS
  return vec4(1.0);
#else
  return step(vec4(from), k) - step(vec4(until), k);
#endif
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

// The run's sums times the noise's scale: its 16 values.
void ng_scale_run(inout vec4 q0, inout vec4 q1, inout vec4 q2, inout vec4 q3) {
  q0 *= NG_SIMPLEX_SCALE;
  q1 *= NG_SIMPLEX_SCALE;
  q2 *= NG_SIMPLEX_SCALE;
  q3 *= NG_SIMPLEX_SCALE;
}
