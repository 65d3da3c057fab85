// Edge gradients (Perlin 2002). 1D-3D: Perlin's 16-entry decoding of h & 15
// (12 cube-edge midpoints; 12-15 repeat (1,1,0), (0,-1,1), (-1,1,0),
// (0,-1,-1)); 1D and 2D use the leading components, zero gradients included.
// 4D: the 32 vectors with one zero component and three +-1 components.
// Needs: NG_DIM, ng_hash_index() from the hash.

#if NG_DIM <= 3
// Perlin's grad(h, x, y, z) on h = index(v, 4) as a vector, decoded with
// selects rather than a table (lavapipe pessimizes dynamically indexed
// constant arrays; see templates/tables.glsl): his u term (x below 8, else y)
// carries the sign of bit 0, his v term (y below 4, x for 12 and 14, else z)
// the sign of bit 1. The two terms never share an axis.
vec4 ng_grad_vector(uint v) {
  uint h = ng_hash_index(v, 4u);
  float su = (h & 1u) != 0u ? -1.0 : 1.0;
  float sv = (h & 2u) != 0u ? -1.0 : 1.0;
  vec4 g = vec4(0.0);
  if (h < 8u) g.x = su; else g.y = su;
  if (h < 4u) g.y = sv; else if (h == 12u || h == 14u) g.x = sv; else g.z = sv;
  return g;
}
#else
// k = 8a + b: axis a is zero, the other three axes (in increasing order) take
// -1 where bits 0, 1, 2 of b are set.
vec4 ng_grad_vector(uint v) {
  uint k = ng_hash_index(v, 5u);
  uint zeroAxis = k >> 3u;
  vec4 g = vec4(0.0);
  uint bit = 0u;
  for (uint axis = 0u; axis < 4u; ++axis) {
    if (axis == zeroAxis) continue;
    g[axis] = ((k >> bit) & 1u) != 0u ? -1.0 : 1.0;
    ++bit;
  }
  return g;
}
#endif
