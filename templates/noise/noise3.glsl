// 3D gradient noise on a lattice cell: eight corner terms, interpolated along
// x, then y, then z (Perlin's order).
// Needs: ng_hash, ng_grad, ng_fade, ng_lerp.

float ng_corner(ivec4 cell, ivec4 c, vec4 f) { return ng_grad(ng_hash(cell + c), f - vec4(c)); }

float ng_noise_lattice(ivec4 cell, vec4 f) {
  float n000 = ng_corner(cell, ivec4(0, 0, 0, 0), f);
  float n100 = ng_corner(cell, ivec4(1, 0, 0, 0), f);
  float n010 = ng_corner(cell, ivec4(0, 1, 0, 0), f);
  float n110 = ng_corner(cell, ivec4(1, 1, 0, 0), f);
  float n001 = ng_corner(cell, ivec4(0, 0, 1, 0), f);
  float n101 = ng_corner(cell, ivec4(1, 0, 1, 0), f);
  float n011 = ng_corner(cell, ivec4(0, 1, 1, 0), f);
  float n111 = ng_corner(cell, ivec4(1, 1, 1, 0), f);
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  float w = ng_fade(f.z);
  float z0 = ng_lerp(v, ng_lerp(u, n000, n100), ng_lerp(u, n010, n110));
  float z1 = ng_lerp(v, ng_lerp(u, n001, n101), ng_lerp(u, n011, n111));
  return ng_lerp(w, z0, z1);
}
