// Simplex noise for the shaped variants (docs/shaping.md): the value and
// analytic gradient of templates/simplex/noise.glsl. Simplex noise has no
// tiling period (docs/variants.md), so NG_PERIODIC is always 0 here.
// Needs: ng_simplex.

struct NgValueGradient {
  float v;
  vec4 g;  // components >= NG_DIM are 0
};

NgValueGradient ng_lattice_vg(ivec4 cell, vec4 f) {
  NgSimplex s = ng_simplex(cell, f);
  NgValueGradient r;
  r.v = s.v;
#if NG_DERIVATIVES
  r.g = s.g;
#else
  r.g = vec4(0.0);
#endif
  return r;
}
