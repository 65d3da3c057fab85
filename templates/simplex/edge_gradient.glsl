// Simplex noise's edge gradients (Gustavson 2005): in 2D and 3D the 12
// cube-edge midpoints in his order (2D reads their x and y), chosen by
// choice(v, 12); in 4D the 32 vectors with one zero and three +-1, by
// choice(v, 32). choice(v, n) is v mod n for Perlin's permutation (his
// perm[...] % 12), else floor(v n / M), the leading digits of v / M.
// Needs: NG_DIM, NG_HASH_PERM, NG_HASH_WORD or NG_HASH_MODULUS.

uint ng_hash_choice(uint v, uint n) {
#if defined(NG_HASH_PERM)
  return v % n;
#elif defined(NG_HASH_WORD)
  uint high, low;
  umulExtended(v, n, high, low);
  return high;
#else
  return (v * n) / NG_HASH_MODULUS;
#endif
}

#if NG_DIM <= 3
// Entry i: (+-1, +-1) on the axes xy (i < 4), xz (i < 8) or yz, the first
// -1 where bit 0 of i is set, the second where bit 1 is. Decoded with
// selects rather than a table (see templates/tables.glsl).
vec4 ng_grad_vector(uint v) {
  uint i = ng_hash_choice(v, 12u);
  float first = (i & 1u) != 0u ? -1.0 : 1.0;
  float second = (i & 2u) != 0u ? -1.0 : 1.0;
  uint pair = i >> 2u;
  vec4 g = vec4(0.0);
  if (pair == 2u) g.y = first; else g.x = first;
  if (pair == 0u) g.y = second; else g.z = second;
#if NG_DIM == 2
  g.z = 0.0;
#endif
  return g;
}
#else
// k = 8a + b: axis a is zero, the other three axes (in increasing order)
// take -1 where bits 2, 1, 0 of b are set.
vec4 ng_grad_vector(uint v) {
  uint k = ng_hash_choice(v, 32u);
  uint zeroAxis = k >> 3u;
  vec4 g = vec4(0.0);
  uint bit = 2u;
  for (uint axis = 0u; axis < 4u; ++axis) {
    if (axis == zeroAxis) continue;
    g[axis] = ((k >> bit) & 1u) != 0u ? -1.0 : 1.0;
    bit -= 1u;
  }
  return g;
}
#endif
