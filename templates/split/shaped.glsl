// Shaped variants of the texture-based splits (docs/splits.md "Fractal
// sums"): the lattice noise of a cell is the split's filtered read
// (ng_noise_lattice of texture.glsl or factorized.glsl), values only, so the
// fractal sum and the pattern of templates/shaping/ run on it unchanged.
// Derivatives and --period are refused for these splits
// (variant/shaping.cpp), so the gradient stays 0 and cells are never reduced
// here (the textures repeat at the hash's period).
// Needs: NG_DIM, ng_noise_lattice.

struct NgValueGradient {
  float v;
  vec4 g;  // always 0: the textures hold values
};

NgValueGradient ng_lattice_vg(ivec4 cell, vec4 f) {
  NgValueGradient r;
  r.v = ng_noise_lattice(cell, f);
  r.g = vec4(0.0);
  return r;
}
