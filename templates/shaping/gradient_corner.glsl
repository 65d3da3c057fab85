// Gradient noise's corner term for the shared shaped chain
// (templates/shaping/lattice.glsl): dot(g, f - c) with the gradient
// template's vector g (ng_grad_vector), whose gradient is g itself.
// Needs: ng_periodic_corner, ng_hash, ng_grad_vector, ng_dot, NG_DERIVATIVES.

NgValueGradient ng_vg_corner(ivec4 cell, ivec4 c, vec4 f) {
  uint h = ng_hash(ng_periodic_corner(cell, c));
  NgValueGradient r;
  vec4 g = ng_grad_vector(h);
  r.v = ng_dot(g, f - vec4(c));
#if NG_DERIVATIVES
  r.g = g;  // components past NG_DIM are cleared by ng_lattice_vg
#else
  r.g = vec4(0.0);
#endif
  return r;
}
