// Split `texture` (1D and 2D): the noise baked into a 2D texture at k texels
// per lattice unit over one hash period P in each axis (P = 61, 289 or 256),
// sampled with linear filtering and repeat addressing. Texel (i, j) holds the
// noise at lattice point (i / k, j / k), so a point p samples at
// (p * k + 0.5) / (P * k) in normalized coordinates. 1D reads row 0: of the
// 2D texture when the gradients are corner and the hash nested (then
// noise1(x) == noise2(x, 0)), else of a one-row texture; the same arithmetic
// serves both. k is read back from the texture size, so one shader serves
// every density. One texture read per evaluation.
// Needs: NG_DIM, NG_SPLIT_PERIOD, NG_LOOKUP_SET, NG_LOOKUP_BINDING.

layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING) uniform sampler2D ng_noise_texture;

// The non-negative remainder of a lattice coordinate by the period, so the
// texture coordinate stays small (and exact) at any cell.
float ng_wrap_cell(int x) {
  int r = x - (x / NG_SPLIT_PERIOD) * NG_SPLIT_PERIOD;
  return float(r < 0 ? r + NG_SPLIT_PERIOD : r);
}

float ng_noise_lattice(ivec4 cell, vec4 f) {
  vec2 size = vec2(textureSize(ng_noise_texture, 0));
  float k = size.x / float(NG_SPLIT_PERIOD);
  vec2 t;
  t.x = ((ng_wrap_cell(cell.x) + f.x) * k + 0.5) / size.x;
#if NG_DIM >= 2
  t.y = ((ng_wrap_cell(cell.y) + f.y) * k + 0.5) / size.y;
#else
  t.y = 0.5 / size.y;
#endif
  return textureLod(ng_noise_texture, t, 0.0).r;
}
