// Library form, shaped variants (docs/shaping.md): the public entry points.
//   float NG_ENTRY(vecN p)                       the fractal stage's value at p
//                                                (noise, fBm, turbulence, ridged)
//   float NG_ENTRY_CELL(ivecN cell, vecN frac)   the same at cell + frac
// With NG_DERIVATIVES, value and gradient (d/dx, d/dy, ... in lattice units):
//   vec(N+1) NG_ENTRY_D(vecN p)                  (value, gradient), N <= 3
//   float NG_ENTRY_D(vecN p, out vecN gradient)  every N, 4D included
// With NG_PATTERN:
//   vec3 NG_ENTRY_PATTERN(vecN p)                wood or marble colour in [0, 1]
// Needs: NG_DIM, NG_ENTRY, NG_ENTRY_CELL, NG_ENTRY_D, NG_ENTRY_PATTERN,
// NG_DERIVATIVES, NG_PATTERN, ng_fractal(), ng_pattern().

#if NG_DIM == 1
#define NG_VEC float
#define NG_IVEC int
#define NG_TO4(v) vec4(v, 0.0, 0.0, 0.0)
#define NG_ITO4(v) ivec4(v, 0, 0, 0)
#define NG_FROM4(v) (v).x
#elif NG_DIM == 2
#define NG_VEC vec2
#define NG_IVEC ivec2
#define NG_TO4(v) vec4(v, 0.0, 0.0)
#define NG_ITO4(v) ivec4(v, 0, 0)
#define NG_FROM4(v) (v).xy
#elif NG_DIM == 3
#define NG_VEC vec3
#define NG_IVEC ivec3
#define NG_TO4(v) vec4(v, 0.0)
#define NG_ITO4(v) ivec4(v, 0)
#define NG_FROM4(v) (v).xyz
#else
#define NG_VEC vec4
#define NG_IVEC ivec4
#define NG_TO4(v) (v)
#define NG_ITO4(v) (v)
#define NG_FROM4(v) (v)
#endif

float NG_ENTRY_CELL(NG_IVEC cell, NG_VEC frac) { return ng_fractal(NG_ITO4(cell), NG_TO4(frac)).v; }

float NG_ENTRY(NG_VEC p) {
  NG_VEC whole = floor(p);
  return NG_ENTRY_CELL(NG_IVEC(whole), p - whole);
}

#if NG_DERIVATIVES
float NG_ENTRY_D(NG_VEC p, out NG_VEC gradient) {
  NG_VEC whole = floor(p);
  NgValueGradient vg = ng_fractal(NG_ITO4(NG_IVEC(whole)), NG_TO4(p - whole));
  gradient = NG_FROM4(vg.g);
  return vg.v;
}
#if NG_DIM == 1
vec2 NG_ENTRY_D(float p) {
  float gradient;
  float value = NG_ENTRY_D(p, gradient);
  return vec2(value, gradient);
}
#elif NG_DIM == 2
vec3 NG_ENTRY_D(vec2 p) {
  vec2 gradient;
  float value = NG_ENTRY_D(p, gradient);
  return vec3(value, gradient);
}
#elif NG_DIM == 3
vec4 NG_ENTRY_D(vec3 p) {
  vec3 gradient;
  float value = NG_ENTRY_D(p, gradient);
  return vec4(value, gradient);
}
#endif
#endif

#if NG_PATTERN
vec3 NG_ENTRY_PATTERN(NG_VEC p) {
  NG_VEC whole = floor(p);
  ivec4 cell = NG_ITO4(NG_IVEC(whole));
  vec4 frac = NG_TO4(p - whole);
  return ng_pattern(cell, frac, ng_fractal(cell, frac).v);
}
#endif

#undef NG_VEC
#undef NG_IVEC
#undef NG_TO4
#undef NG_ITO4
#undef NG_FROM4
