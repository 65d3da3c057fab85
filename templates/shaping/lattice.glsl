// Lattice noise for the shaped variants (docs/shaping.md), shared by the
// families that blend 2^NG_DIM corner terms with the fade (gradient and value
// noise; FamilyInfo::shapedChainTemplate): each corner coordinate reduced mod
// the tiling period (NG_PERIODIC) before hashing, and the analytic gradient
// (NG_DERIVATIVES). The cell is reduced once; a corner then only wraps P to
// 0. The family's own file, assembled after this one, defines the corner
// term ng_vg_corner (templates/shaping/gradient_corner.glsl,
// templates/value/shaped.glsl); the value is blended in the same order as
// the family's noise template: along x, then y, z, w. A blend
// a + u (b - a) along axis i has gradient ga + u (gb - ga) + u' (b - a) e_i.
// Needs: NG_DIM, NG_PERIODIC, NG_PERIOD, NG_DERIVATIVES, ng_in_dimensions,
// ng_fade, ng_lerp, and NG_FADE_QUINTIC or NG_FADE_CUBIC.

struct NgValueGradient {
  float v;
  vec4 g;  // components >= NG_DIM are 0
};

#if defined(NG_FADE_QUINTIC)
float ng_fade_derivative(float t) {
  float s = t * (t - 1.0);
  return 30.0 * s * s;  // 30 t^2 (t - 1)^2
}
#else
float ng_fade_derivative(float t) { return 6.0 * t * (1.0 - t); }
#endif

#if NG_PERIODIC
// Non-negative remainder (GLSL leaves % undefined for negative operands).
int ng_period_mod(int x, int p) {
  int r = x - (x / p) * p;
  return r < 0 ? r + p : r;
}
#endif

// The cell reduced mod the period, once per evaluation.
ivec4 ng_periodic(ivec4 q) {
#if NG_PERIODIC
  q.x = ng_period_mod(q.x, NG_PERIOD.x);
#if NG_DIM >= 2
  q.y = ng_period_mod(q.y, NG_PERIOD.y);
#endif
#if NG_DIM >= 3
  q.z = ng_period_mod(q.z, NG_PERIOD.z);
#endif
#if NG_DIM >= 4
  q.w = ng_period_mod(q.w, NG_PERIOD.w);
#endif
#endif
  return q;
}

// A corner of a reduced cell: cell + c is at most P on each axis, and P
// wraps to 0.
ivec4 ng_periodic_corner(ivec4 cell, ivec4 c) {
  ivec4 q = ng_in_dimensions(cell + c);
#if NG_PERIODIC
  q = mix(q, ivec4(0), equal(q, NG_PERIOD));
#endif
  return q;
}

// The corner c of the reduced cell, with f relative to the cell
// (defined by the family's corner template).
NgValueGradient ng_vg_corner(ivec4 cell, ivec4 c, vec4 f);

NgValueGradient ng_vg_blend(NgValueGradient a, NgValueGradient b, float u, float du, int axis) {
  NgValueGradient r;
  r.v = ng_lerp(u, a.v, b.v);
#if NG_DERIVATIVES
  r.g = a.g + u * (b.g - a.g);
  r.g[axis] += du * (b.v - a.v);
#else
  r.g = vec4(0.0);
#endif
  return r;
}

// The corners c and c + e_x blended along x; then pairs of those along y, ...
NgValueGradient ng_vg_x(ivec4 cell, vec4 f, ivec4 c, vec4 u, vec4 du) {
  return ng_vg_blend(ng_vg_corner(cell, c, f), ng_vg_corner(cell, c + ivec4(1, 0, 0, 0), f), u.x,
                     du.x, 0);
}

NgValueGradient ng_vg_xy(ivec4 cell, vec4 f, ivec4 c, vec4 u, vec4 du) {
  return ng_vg_blend(ng_vg_x(cell, f, c, u, du), ng_vg_x(cell, f, c + ivec4(0, 1, 0, 0), u, du),
                     u.y, du.y, 1);
}

NgValueGradient ng_vg_xyz(ivec4 cell, vec4 f, ivec4 c, vec4 u, vec4 du) {
  return ng_vg_blend(ng_vg_xy(cell, f, c, u, du), ng_vg_xy(cell, f, c + ivec4(0, 0, 1, 0), u, du),
                     u.z, du.z, 2);
}

NgValueGradient ng_lattice_vg(ivec4 cell, vec4 f) {
  vec4 u = vec4(ng_fade(f.x), ng_fade(f.y), ng_fade(f.z), ng_fade(f.w));
  vec4 du = vec4(ng_fade_derivative(f.x), ng_fade_derivative(f.y), ng_fade_derivative(f.z),
                 ng_fade_derivative(f.w));
  ivec4 origin = ivec4(0);
  cell = ng_periodic(cell);
#if NG_DIM == 1
  NgValueGradient r = ng_vg_x(cell, f, origin, u, du);
  r.g.yzw = vec3(0.0);
#elif NG_DIM == 2
  NgValueGradient r = ng_vg_xy(cell, f, origin, u, du);
  r.g.zw = vec2(0.0);
#elif NG_DIM == 3
  NgValueGradient r = ng_vg_xyz(cell, f, origin, u, du);
  r.g.w = 0.0;
#else
  NgValueGradient r = ng_vg_blend(ng_vg_xyz(cell, f, origin, u, du),
                                  ng_vg_xyz(cell, f, ivec4(0, 0, 0, 1), u, du), u.w, du.w, 3);
#endif
  return r;
}
