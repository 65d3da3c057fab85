// Split `table` (hash perm, 1D-4D): Perlin's permutation and the gradients
// read from textures, in the manner of GPU Gems 2 ch. 26 (Green 2005), with
// the float arithmetic of the compute split (so the values are equal).
// Tables, all read with texelFetch (no filtering), indices & 255:
//   perm     256x1 R     p[i]
//   perm2d   256x256 RGBA  (AA, AB, BA, BB) = (p[p[X] + Y], p[p[X] + Y + 1],
//                          p[p[X + 1] + Y], p[p[X + 1] + Y + 1])
//   grad     256x1 RGBA  G(v): the gradient of final chain value v (the
//                        seed's outer lookup folded in)
//   permgrad 256x1 RGBA  G(p[i]), Green's combined permutation-gradient table
// Texture reads per evaluation:
//   NG_TABLE_GEMS (the optimized layout): 1D 2 permgrad; 2D perm2d + 4 grad = 5;
//     3D perm2d + 8 permgrad = 9; 4D perm2d + 4 perm2d + 16 grad = 21.
//   plain: perm chain then grad: 1D 4, 2D 10, 3D 22, 4D 46.
// Needs: NG_DIM, NG_TABLE_GEMS, NG_LOOKUP_SET, NG_LOOKUP_BINDING, ng_fade, ng_lerp.

#if NG_TABLE_GEMS
#if NG_DIM == 1
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING) uniform sampler2D ng_permgrad_table;
#elif NG_DIM == 3
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING) uniform sampler2D ng_perm2d_table;
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING + 1) uniform sampler2D ng_permgrad_table;
#else
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING) uniform sampler2D ng_perm2d_table;
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING + 1) uniform sampler2D ng_grad_table;
#endif
#else
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING) uniform sampler2D ng_perm_table;
layout(set = NG_LOOKUP_SET, binding = NG_LOOKUP_BINDING + 1) uniform sampler2D ng_grad_table;
#endif

#if NG_TABLE_GEMS && NG_DIM != 1
// The four 2-level hashes of the x-y corners of (x, y): (AA, AB, BA, BB).
uvec4 ng_read_perm2d(uint x, uint y) {
  return uvec4(texelFetch(ng_perm2d_table, ivec2(int(x & 255u), int(y & 255u)), 0));
}
#endif
#if NG_TABLE_GEMS && (NG_DIM == 1 || NG_DIM == 3)
vec4 ng_read_permgrad(uint i) { return texelFetch(ng_permgrad_table, ivec2(int(i & 255u), 0), 0); }
#endif
#if !NG_TABLE_GEMS || NG_DIM == 2 || NG_DIM == 4
vec4 ng_read_grad(uint v) { return texelFetch(ng_grad_table, ivec2(int(v & 255u), 0), 0); }
#endif
#if !NG_TABLE_GEMS
uint ng_read_perm(uint i) { return uint(texelFetch(ng_perm_table, ivec2(int(i & 255u), 0), 0).x); }
#endif

// g . d in the order of templates/gradient/sphere.glsl (components past NG_DIM
// are not read).
float ng_table_dot(vec4 g, vec4 d) {
  float r = g.x * d.x;
#if NG_DIM >= 2
  r += g.y * d.y;
#endif
#if NG_DIM >= 3
  r += g.z * d.z;
#endif
#if NG_DIM >= 4
  r += g.w * d.w;
#endif
  return r;
}

#if defined(NG_GRADIENT_SPHERE)
float ng_term(vec4 g, vec4 f, ivec4 c) { return ng_table_dot(g, f - vec4(c)); }
#else
// Components in {-1, 0, 1}: the signed sum of selects that
// templates/gradient/{corner,edge}.glsl evaluate, so that the compiler sees
// (and rewrites) the same expression as in the compute split.
float ng_pick(float g, float d) { return g == 0.0 ? 0.0 : (g < 0.0 ? -d : d); }
float ng_term(vec4 g, vec4 f, ivec4 c) {
  vec4 d = f - vec4(c);
  float r = ng_pick(g.x, d.x);
#if NG_DIM >= 2
  r += ng_pick(g.y, d.y);
#endif
#if NG_DIM >= 3
  r += ng_pick(g.z, d.z);
#endif
#if NG_DIM >= 4
  r += ng_pick(g.w, d.w);
#endif
  return r;
}
#endif

#if NG_DIM == 1
float ng_noise_lattice(ivec4 cell, vec4 f) {
  uint x = uint(cell.x);
#if NG_TABLE_GEMS
  vec4 g0 = ng_read_permgrad(x);
  vec4 g1 = ng_read_permgrad(x + 1u);
#else
  vec4 g0 = ng_read_grad(ng_read_perm(x));
  vec4 g1 = ng_read_grad(ng_read_perm(x + 1u));
#endif
  float n0 = ng_term(g0, f, ivec4(0, 0, 0, 0));
  float n1 = ng_term(g1, f, ivec4(1, 0, 0, 0));
  return ng_lerp(ng_fade(f.x), n0, n1);
}

#else
// The 2-level hashes (AA, AB, BA, BB) of the x-y corners.
uvec4 ng_xy_hashes(ivec4 cell) {
  uint x = uint(cell.x);
  uint y = uint(cell.y);
#if NG_TABLE_GEMS
  return ng_read_perm2d(x, y);
#else
  uint a = ng_read_perm(x) + y;
  uint b = ng_read_perm(x + 1u) + y;
  return uvec4(ng_read_perm(a), ng_read_perm(a + 1u), ng_read_perm(b), ng_read_perm(b + 1u));
#endif
}
#endif

#if NG_DIM == 2
float ng_noise_lattice(ivec4 cell, vec4 f) {
  uvec4 h = ng_xy_hashes(cell);
  float n00 = ng_term(ng_read_grad(h.x), f, ivec4(0, 0, 0, 0));
  float n10 = ng_term(ng_read_grad(h.z), f, ivec4(1, 0, 0, 0));
  float n01 = ng_term(ng_read_grad(h.y), f, ivec4(0, 1, 0, 0));
  float n11 = ng_term(ng_read_grad(h.w), f, ivec4(1, 1, 0, 0));
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  return ng_lerp(v, ng_lerp(u, n00, n10), ng_lerp(u, n01, n11));
}
#endif

#if NG_DIM == 3
// The gradient of the 3-level hash p[h + z].
vec4 ng_grad_at(uint h, uint z) {
#if NG_TABLE_GEMS
  return ng_read_permgrad(h + z);
#else
  return ng_read_grad(ng_read_perm(h + z));
#endif
}

float ng_noise_lattice(ivec4 cell, vec4 f) {
  uvec4 h = ng_xy_hashes(cell);
  uint z = uint(cell.z);
  float n000 = ng_term(ng_grad_at(h.x, z), f, ivec4(0, 0, 0, 0));
  float n100 = ng_term(ng_grad_at(h.z, z), f, ivec4(1, 0, 0, 0));
  float n010 = ng_term(ng_grad_at(h.y, z), f, ivec4(0, 1, 0, 0));
  float n110 = ng_term(ng_grad_at(h.w, z), f, ivec4(1, 1, 0, 0));
  float n001 = ng_term(ng_grad_at(h.x, z + 1u), f, ivec4(0, 0, 1, 0));
  float n101 = ng_term(ng_grad_at(h.z, z + 1u), f, ivec4(1, 0, 1, 0));
  float n011 = ng_term(ng_grad_at(h.y, z + 1u), f, ivec4(0, 1, 1, 0));
  float n111 = ng_term(ng_grad_at(h.w, z + 1u), f, ivec4(1, 1, 1, 0));
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  float w = ng_fade(f.z);
  float z0 = ng_lerp(v, ng_lerp(u, n000, n100), ng_lerp(u, n010, n110));
  float z1 = ng_lerp(v, ng_lerp(u, n001, n101), ng_lerp(u, n011, n111));
  return ng_lerp(w, z0, z1);
}
#endif

#if NG_DIM == 4
// The 4-level hashes of the z-w corners above one x-y corner's 2-level hash
// h: (z0 w0, z0 w1, z1 w0, z1 w1).
uvec4 ng_zw_hashes(uint h, uint z, uint w) {
#if NG_TABLE_GEMS
  return ng_read_perm2d(h + z, w);
#else
  uint a = ng_read_perm(ng_read_perm(h + z) + w);
  uint b = ng_read_perm(ng_read_perm(h + z + 1u) + w);
  return uvec4(a, ng_read_perm(ng_read_perm(h + z) + w + 1u), b,
               ng_read_perm(ng_read_perm(h + z + 1u) + w + 1u));
#endif
}

// The trilinear (x, y, z) blend of the eight corners at w offset dw, in the
// order of templates/noise/noise4.glsl.
float ng_noise_w(uvec4 q00, uvec4 q10, uvec4 q01, uvec4 q11, vec4 f, int dw, vec3 uvw) {
  // q_xy holds (z0 w0, z0 w1, z1 w0, z1 w1) of x-y corner xy.
  uint pick0 = dw == 0 ? 0u : 1u;
  uint pick1 = dw == 0 ? 2u : 3u;
  float n000 = ng_term(ng_read_grad(q00[pick0]), f, ivec4(0, 0, 0, dw));
  float n100 = ng_term(ng_read_grad(q10[pick0]), f, ivec4(1, 0, 0, dw));
  float n010 = ng_term(ng_read_grad(q01[pick0]), f, ivec4(0, 1, 0, dw));
  float n110 = ng_term(ng_read_grad(q11[pick0]), f, ivec4(1, 1, 0, dw));
  float n001 = ng_term(ng_read_grad(q00[pick1]), f, ivec4(0, 0, 1, dw));
  float n101 = ng_term(ng_read_grad(q10[pick1]), f, ivec4(1, 0, 1, dw));
  float n011 = ng_term(ng_read_grad(q01[pick1]), f, ivec4(0, 1, 1, dw));
  float n111 = ng_term(ng_read_grad(q11[pick1]), f, ivec4(1, 1, 1, dw));
  float z0 = ng_lerp(uvw.y, ng_lerp(uvw.x, n000, n100), ng_lerp(uvw.x, n010, n110));
  float z1 = ng_lerp(uvw.y, ng_lerp(uvw.x, n001, n101), ng_lerp(uvw.x, n011, n111));
  return ng_lerp(uvw.z, z0, z1);
}

float ng_noise_lattice(ivec4 cell, vec4 f) {
  uvec4 h = ng_xy_hashes(cell);
  uint z = uint(cell.z);
  uint w = uint(cell.w);
  uvec4 q00 = ng_zw_hashes(h.x, z, w);
  uvec4 q10 = ng_zw_hashes(h.z, z, w);
  uvec4 q01 = ng_zw_hashes(h.y, z, w);
  uvec4 q11 = ng_zw_hashes(h.w, z, w);
  vec3 uvw = vec3(ng_fade(f.x), ng_fade(f.y), ng_fade(f.z));
  float w0 = ng_noise_w(q00, q10, q01, q11, f, 0, uvw);
  float w1 = ng_noise_w(q00, q10, q01, q11, f, 1, uvw);
  return ng_lerp(ng_fade(f.w), w0, w1);
}
#endif
