// 2D gradient noise on a lattice cell: four corner terms, interpolated along
// x, then y.
// Needs: ng_hash, ng_grad, ng_fade, ng_lerp.

float ng_corner(ivec4 cell, ivec4 c, vec4 f) { return ng_grad(ng_hash(cell + c), f - vec4(c)); }

float ng_noise_lattice(ivec4 cell, vec4 f) {
  float n00 = ng_corner(cell, ivec4(0, 0, 0, 0), f);
  float n10 = ng_corner(cell, ivec4(1, 0, 0, 0), f);
  float n01 = ng_corner(cell, ivec4(0, 1, 0, 0), f);
  float n11 = ng_corner(cell, ivec4(1, 1, 0, 0), f);
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  return ng_lerp(v, ng_lerp(u, n00, n10), ng_lerp(u, n01, n11));
}
