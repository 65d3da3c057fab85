// 1D gradient noise on a lattice cell: two corner terms, one fade.
// Needs: ng_hash, ng_grad, ng_fade, ng_lerp.

float ng_corner(ivec4 cell, ivec4 c, vec4 f) { return ng_grad(ng_hash(cell + c), f - vec4(c)); }

float ng_noise_lattice(ivec4 cell, vec4 f) {
  float n0 = ng_corner(cell, ivec4(0, 0, 0, 0), f);
  float n1 = ng_corner(cell, ivec4(1, 0, 0, 0), f);
  return ng_lerp(ng_fade(f.x), n0, n1);
}
