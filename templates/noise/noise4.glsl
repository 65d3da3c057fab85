// 4D gradient noise on a lattice cell: sixteen corner terms, interpolated
// along x, then y, then z, then w.
// Needs: ng_hash, ng_grad, ng_fade, ng_lerp.

float ng_corner(ivec4 cell, ivec4 c, vec4 f) { return ng_grad(ng_hash(cell + c), f - vec4(c)); }

// The trilinear (x, y, z) blend of the eight corners at w offset dw.
float ng_noise_w(ivec4 cell, vec4 f, int dw, vec3 uvw) {
  float n000 = ng_corner(cell, ivec4(0, 0, 0, dw), f);
  float n100 = ng_corner(cell, ivec4(1, 0, 0, dw), f);
  float n010 = ng_corner(cell, ivec4(0, 1, 0, dw), f);
  float n110 = ng_corner(cell, ivec4(1, 1, 0, dw), f);
  float n001 = ng_corner(cell, ivec4(0, 0, 1, dw), f);
  float n101 = ng_corner(cell, ivec4(1, 0, 1, dw), f);
  float n011 = ng_corner(cell, ivec4(0, 1, 1, dw), f);
  float n111 = ng_corner(cell, ivec4(1, 1, 1, dw), f);
  float z0 = ng_lerp(uvw.y, ng_lerp(uvw.x, n000, n100), ng_lerp(uvw.x, n010, n110));
  float z1 = ng_lerp(uvw.y, ng_lerp(uvw.x, n001, n101), ng_lerp(uvw.x, n011, n111));
  return ng_lerp(uvw.z, z0, z1);
}

float ng_noise_lattice(ivec4 cell, vec4 f) {
  vec3 uvw = vec3(ng_fade(f.x), ng_fade(f.y), ng_fade(f.z));
  float w0 = ng_noise_w(cell, f, 0, uvw);
  float w1 = ng_noise_w(cell, f, 1, uvw);
  return ng_lerp(ng_fade(f.w), w0, w1);
}
