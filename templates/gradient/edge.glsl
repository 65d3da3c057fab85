// Edge gradients (Perlin 2002). 1D-3D: Perlin's 16-entry decoding of h & 15
// (12 cube-edge midpoints; 12-15 repeat (1,1,0), (0,-1,1), (-1,1,0),
// (0,-1,-1)); 1D and 2D use the leading components, zero gradients included.
// 4D: the 32 vectors with one zero component and three +-1 components.
// Needs: NG_DIM, ng_hash_index() from the hash.

#if NG_DIM <= 3
// Perlin's grad(h, x, y, z) on h = index(v, 4), decoded with selects rather
// than a table (lavapipe pessimizes dynamically indexed constant arrays; see
// templates/tables.glsl). The components of f past NG_DIM are 0, so 2D and 1D
// read the leading components of the 3D vectors.
float ng_grad(uint v, vec4 f) {
  uint h = ng_hash_index(v, 4u);
  float u = h < 8u ? f.x : f.y;
  float w = h < 4u ? f.y : (h == 12u || h == 14u ? f.x : f.z);
  return ((h & 1u) != 0u ? -u : u) + ((h & 2u) != 0u ? -w : w);
}
#else
// k = 8a + b: axis a is zero, the other three axes (in increasing order) take
// -1 where bits 0, 1, 2 of b are set.
float ng_grad(uint v, vec4 f) {
  uint k = ng_hash_index(v, 5u);
  uint zeroAxis = k >> 3u;
  vec4 g = vec4(0.0);
  uint bit = 0u;
  for (uint axis = 0u; axis < 4u; ++axis) {
    if (axis == zeroAxis) continue;
    g[axis] = ((k >> bit) & 1u) != 0u ? -1.0 : 1.0;
    ++bit;
  }
  return g.x * f.x + g.y * f.y + g.z * f.z + g.w * f.w;
}
#endif
