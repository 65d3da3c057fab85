// The tables of split `table` (templates/split/table.glsl), one per bake:
// NG_BAKE_TABLE 0 perm2d (AA, AB, BA, BB), 1 permgrad G(p[i]), 2 grad G(v),
// 3 perm p[i]. G(v) is the gradient of the variant's dimension for the final
// hash ng_perm_seeded(v), its components read off ng_grad() on unit vectors.
// The cell is the texel (k = 1). Needs: NG_BAKE_TABLE, ng_perm,
// ng_perm_seeded, ng_grad.

// Components past NG_DIM are +0 exactly (not -0): they are not stored in the
// baked EXR, which reads them back as +0.
vec4 ng_gradient_of(uint v) {
  uint h = ng_perm_seeded(v);
  vec4 g = vec4(0.0);
  g.x = ng_grad(h, vec4(1.0, 0.0, 0.0, 0.0));
#if NG_DIM >= 2
  g.y = ng_grad(h, vec4(0.0, 1.0, 0.0, 0.0));
#endif
#if NG_DIM >= 3
  g.z = ng_grad(h, vec4(0.0, 0.0, 1.0, 0.0));
#endif
#if NG_DIM >= 4
  g.w = ng_grad(h, vec4(0.0, 0.0, 0.0, 1.0));
#endif
  return g;
}

vec4 ng_bake_texel(ivec2 cell, vec2 f) {
  uint x = uint(cell.x);
#if NG_BAKE_TABLE == 0
  uint y = uint(cell.y);
  uint a = ng_perm(x) + y;
  uint b = ng_perm(x + 1u) + y;
  return vec4(float(ng_perm(a)), float(ng_perm(a + 1u)), float(ng_perm(b)), float(ng_perm(b + 1u)));
#elif NG_BAKE_TABLE == 1
  return ng_gradient_of(ng_perm(x));
#elif NG_BAKE_TABLE == 2
  return ng_gradient_of(x);
#else
  return vec4(float(ng_perm(x)), 0.0, 0.0, 0.0);
#endif
}
