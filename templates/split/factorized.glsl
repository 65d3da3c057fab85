// Split `factorized` (3D and 4D, nested hashes; Olano 2005). With the chain
// H = h(X + h(Y + h(Z + h(W + seed)))), the hash of a corner is the seed-0 2D
// hash shifted in y: H(X, Y, Z, W) = H2(X, Y + o), o = h(Z + h(W + seed)).
// Interpolating the corner terms of one (Z, W) layer in x and y gives
//   zconst(x, y + o) + zgrad(x, y + o) * (z - cz) [+ wgrad(x, y + o) * (w - cw)]
// where zconst, zgrad and wgrad are 2D functions of period P baked into one
// texture (templates/split/factorized_bake.glsl): zconst is the bilinear
// fade blend of the x-y part of the corner terms (with corner gradients, the
// 2D noise itself), zgrad and wgrad the blends of the z and w gradient
// components. 3D reads the texture twice (Z0, Z1), 4D four times.
// Sampled with linear filtering and repeat addressing at k texels per unit,
// exactly as templates/split/texture.glsl.
// Needs: NG_DIM, NG_SPLIT_PERIOD, NG_SEED, NG_LOOKUP_SET, NG_LOOKUP_BINDING,
// ng_hash_nest() from the hash, ng_fade, ng_lerp.

layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING) uniform sampler2D ng_factor_texture;

float ng_wrap_cell(int x) {
  int r = x - (x / NG_SPLIT_PERIOD) * NG_SPLIT_PERIOD;
  return float(r < 0 ? r + NG_SPLIT_PERIOD : r);
}

// (zconst, zgrad, wgrad) at (X + x, Y + offset + y).
vec3 ng_factor(ivec4 cell, vec4 f, uint offset) {
  vec2 size = vec2(textureSize(ng_factor_texture, 0));
  float k = size.x / float(NG_SPLIT_PERIOD);
  vec2 t;
  t.x = ((ng_wrap_cell(cell.x) + f.x) * k + 0.5) / size.x;
  t.y = ((ng_wrap_cell(cell.y + int(offset)) + f.y) * k + 0.5) / size.y;
  return textureLod(ng_factor_texture, t, 0.0).rgb;
}

float ng_noise_lattice(ivec4 cell, vec4 f) {
  uint seed = NG_SEED % uint(NG_SPLIT_PERIOD);
#if NG_DIM == 3
  uint inner = ng_hash_nest(0, seed);
  vec3 a = ng_factor(cell, f, ng_hash_nest(cell.z, inner));
  vec3 b = ng_factor(cell, f, ng_hash_nest(cell.z + 1, inner));
  return ng_lerp(ng_fade(f.z), a.x + a.y * f.z, b.x + b.y * (f.z - 1.0));
#else
  uint w0 = ng_hash_nest(cell.w, seed);
  uint w1 = ng_hash_nest(cell.w + 1, seed);
  vec3 t00 = ng_factor(cell, f, ng_hash_nest(cell.z, w0));
  vec3 t10 = ng_factor(cell, f, ng_hash_nest(cell.z + 1, w0));
  vec3 t01 = ng_factor(cell, f, ng_hash_nest(cell.z, w1));
  vec3 t11 = ng_factor(cell, f, ng_hash_nest(cell.z + 1, w1));
  float n00 = t00.x + t00.y * f.z + t00.z * f.w;
  float n10 = t10.x + t10.y * (f.z - 1.0) + t10.z * f.w;
  float n01 = t01.x + t01.y * f.z + t01.z * (f.w - 1.0);
  float n11 = t11.x + t11.y * (f.z - 1.0) + t11.z * (f.w - 1.0);
  float w = ng_fade(f.z);
  return ng_lerp(ng_fade(f.w), ng_lerp(w, n00, n10), ng_lerp(w, n01, n11));
#endif
}
