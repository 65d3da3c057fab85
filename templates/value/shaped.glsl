// Value noise's corner term for the shared shaped chain
// (templates/shaping/lattice.glsl, which also reduces the corner mod the
// tiling period and blends with the fade): the corner's hashed value, a
// constant, so its gradient is 0.
// Needs: ng_periodic_corner, ng_hash, ng_value_of.

NgValueGradient ng_vg_corner(ivec4 cell, ivec4 c, vec4 f) {
  NgValueGradient r;
  r.v = ng_value_of(ng_hash(ng_periodic_corner(cell, c)));
  r.g = vec4(0.0);
  return r;
}
