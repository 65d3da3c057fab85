// The tables of split `table` (templates/split/table.glsl), one per bake:
// NG_BAKE_TABLE 0 perm2d (AA, AB, BA, BB), 1 permgrad G(p[i]), 2 grad G(v),
// 3 perm p[i]. G(v) = ng_grad_vector(ng_perm_seeded(v)): the gradient the
// compute split decodes for final hash value v, components past NG_DIM 0.
// The cell is the texel (k = 1). Needs: NG_BAKE_TABLE, ng_perm,
// ng_perm_seeded, ng_grad_vector.

vec4 ng_gradient_of(uint v) { return ng_grad_vector(ng_perm_seeded(v)); }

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
