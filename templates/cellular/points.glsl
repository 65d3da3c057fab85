// Cellular noise's feature points (docs/variants.md "cellular"): the point
// of a lattice cell, as its position inside the cell, and the cell's value.
//   worley: each coordinate u_i in (0, 1) from the hash, moved to
//     0.5 + NG_JITTER (u_i - 0.5). pcg4d gives u_i from the 24 leading bits of
//     word i and the value from the words' xor; a small-range hash (range M)
//     gives c_0 = H(cell), c_i = h(c_0 + i) for the further coordinates and
//     c_dim for the value, u_i = (c_i + 1/2) / M.
//   ashima: webgl-noise's cellular: p = permute(permute(permute(X) + Y) + Z)
//     (the mod289 chain with x innermost), offsets fract(p K) - Ko,
//     mod7(floor(p K)) K - Ko and floor(p K2) Kz - Kzo from the centre, the
//     point at 0.5 - NG_JITTER * offset; its float arithmetic as it rounds.
// Needs: NG_DIM, NG_JITTER, ng_hash (ng_hash4 for pcg4d), NG_HASH_WORD or
// NG_HASH_MODULUS, and h: ng_hash_step, ng_square_mod (mod61) or
// ng_table_perm (perm).

struct NgFeature {
  vec4 point;  // components past NG_DIM are 0
  float value;
};

#if defined(NG_GRADIENT_ASHIMA)
NgFeature ng_feature(ivec4 q) {
  // The chain with x innermost: the coordinates reversed.
#if NG_DIM == 2
  float p = float(ng_hash(ivec4(q.y, q.x, 0, 0)));
#else
  float p = float(ng_hash(ivec4(q.z, q.y, q.x, 0)));
#endif
  const float K = 0.142857142857;    // 1/7
  const float Ko = 0.428571428571;   // 3/7
  const float K2 = 0.020408163265306;  // 1/49
  const float Kz = 0.166666666667;   // 1/6
  const float Kzo = 0.416666666667;  // 5/12
  float row = floor(p * K);
  vec4 o = vec4(fract(p * K) - Ko, (row - floor(row * (1.0 / 7.0)) * 7.0) * K - Ko, 0.0, 0.0);
#if NG_DIM == 3
  o.z = floor(p * K2) * Kz - Kzo;
#endif
  NgFeature r;
  r.point = vec4(0.5) - NG_JITTER * o;
#if NG_DIM == 2
  r.point.zw = vec2(0.0);
#else
  r.point.w = 0.0;
#endif
  r.value = (2.0 * p + 1.0) / 289.0 - 1.0;
  return r;
}
#else

#if defined(NG_HASH_WORD)
// The 24 leading bits at the centre of their step, exactly.
vec4 ng_unit_of(uvec4 w) { return (vec4(w >> 8u) + 0.5) * (1.0 / 16777216.0); }
#else
uint ng_point_step(uint x) {
#if defined(NG_HASH_MOD61)
  return ng_square_mod(x);
#elif defined(NG_HASH_PERM)
  return ng_table_perm(x);
#else
  return ng_hash_step(x);
#endif
}
#endif

NgFeature ng_feature(ivec4 q) {
  NgFeature r;
#if defined(NG_HASH_WORD)
  uvec4 w = ng_hash4(q);
  vec4 u = ng_unit_of(w);
  uint v = w.x ^ w.y ^ w.z ^ w.w;
  r.value = float(2u * (v >> 9u) + 1u) * (1.0 / 8388608.0) - 1.0;
#else
  uint c = ng_hash(q);
  const float m = float(NG_HASH_MODULUS);
  vec4 u = vec4(float(c), float(ng_point_step(c + 1u)), 0.0, 0.0);
#if NG_DIM >= 3
  u.z = float(ng_point_step(c + 2u));
#endif
#if NG_DIM >= 4
  u.w = float(ng_point_step(c + 3u));
#endif
  u = (u + 0.5) / m;
  r.value = float(2u * ng_point_step(c + uint(NG_DIM)) + 1u) / m - 1.0;
#endif
  r.point = vec4(0.5) + NG_JITTER * (u - 0.5);
#if NG_DIM < 4
  r.point.w = 0.0;
#endif
#if NG_DIM < 3
  r.point.z = 0.0;
#endif
  return r;
}
#endif
