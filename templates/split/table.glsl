// Split `table` (hash perm, 1D-4D): the corners' gradients from Perlin's
// permutation and gradient tables in textures, in the manner of GPU Gems 2
// ch. 26 (Green 2005), in place of lattice.glsl's arithmetic ng_corner_grad().
// The noise templates blend them with the compute split's own arithmetic, so
// the values equal the compute split's.
// Tables, all read with texelFetch (no filtering), indices & 255:
//   perm     256x1 R       p[i]
//   perm2d   256x256 RGBA  (AA, AB, BA, BB) = (p[p[X] + Y], p[p[X] + Y + 1],
//                          p[p[X + 1] + Y], p[p[X + 1] + Y + 1])
//   grad     256x1 RGBA    G(v) = ng_grad_vector(final hash of chain value v):
//                          the seed's outer lookup is folded in
//   permgrad 256x1 RGBA    G(p[i]), Green's combined permutation-gradient table
// Distinct fetches per cell (the noise templates ask once per corner; fetches
// at equal coordinates are the same expression):
//   NG_TABLE_GEMS (the optimized layout): 1D 2 permgrad; 2D perm2d + 4 grad = 5;
//     3D perm2d + 8 permgrad = 9; 4D perm2d + 4 perm2d + 16 grad = 21.
//   plain: the perm chain then grad: 1D 4, 2D 10, 3D 22, 4D 46.
// Needs: NG_DIM, NG_TABLE_GEMS, NG_LOOKUP_SET, NG_LOOKUP_BINDING.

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
// (AA, AB, BA, BB) at (x, y): the 2-level hashes of the four x-y corners.
uvec4 ng_read_perm2d(uint x, uint y) {
  return uvec4(texelFetch(ng_perm2d_table, ivec2(int(x & 255u), int(y & 255u)), 0));
}

// Component (a, b) of an (AA, AB, BA, BB) texel: a picks A/B, b the second letter.
uint ng_pick(uvec4 t, int a, int b) { return a == 0 ? (b == 0 ? t.x : t.y) : (b == 0 ? t.z : t.w); }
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

// Corner gradients: the texel holds +-1; rebuilt as the selects of +-1.0 that
// templates/gradient/corner.glsl produces, so that the compiler, which knows
// their values, simplifies the blend of both splits alike (read as plain
// factors, 2D values differed from compute's in the last bit on lavapipe).
vec4 ng_table_gradient(vec4 g) {
#if defined(NG_GRADIENT_CORNER)
  return vec4(g.x < 0.0 ? -1.0 : 1.0, NG_DIM >= 2 ? (g.y < 0.0 ? -1.0 : 1.0) : 0.0,
              NG_DIM >= 3 ? (g.z < 0.0 ? -1.0 : 1.0) : 0.0, NG_DIM >= 4 ? (g.w < 0.0 ? -1.0 : 1.0) : 0.0);
#else
  return g;
#endif
}

vec4 ng_table_corner(ivec4 cell, ivec4 corner) {
  uvec4 q = uvec4(cell);
#if NG_TABLE_GEMS
#if NG_DIM == 1
  return ng_read_permgrad(q.x + uint(corner.x));
#else
  uint xy = ng_pick(ng_read_perm2d(q.x, q.y), corner.x, corner.y);
#if NG_DIM == 2
  return ng_read_grad(xy);
#elif NG_DIM == 3
  return ng_read_permgrad(xy + q.z + uint(corner.z));
#else
  return ng_read_grad(ng_pick(ng_read_perm2d(xy + q.z, q.w), corner.z, corner.w));
#endif
#endif
#else
  uvec4 c = q + uvec4(corner);
  uint v = ng_read_perm(c.x);
#if NG_DIM >= 2
  v = ng_read_perm(v + c.y);
#endif
#if NG_DIM >= 3
  v = ng_read_perm(v + c.z);
#endif
#if NG_DIM >= 4
  v = ng_read_perm(v + c.w);
#endif
  return ng_read_grad(v);
#endif
}

vec4 ng_corner_grad(ivec4 cell, ivec4 corner) { return ng_table_gradient(ng_table_corner(cell, corner)); }
