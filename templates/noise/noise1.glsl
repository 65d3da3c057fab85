// 1D gradient noise on a lattice cell: two corner terms, one fade.
// The work is split in two: ng_cell_setup hashes the corners of a cell once,
// ng_cell_eval blends them for one point inside it, so that a renderer can
// reuse one setup for every sample that falls in the same cell.
// Needs: ng_corner_grad, ng_dot, ng_row_pair, ng_fade, ng_lerp.

struct NgCell {
  vec4 g0, g1;
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.g0 = ng_corner_grad(cell, ivec4(0, 0, 0, 0));
  c.g1 = ng_corner_grad(cell, ivec4(1, 0, 0, 0));
  return c;
}

float ng_cell_eval(NgCell c, vec4 f) {
  float n0 = ng_dot(c.g0, f);
  float n1 = ng_dot(c.g1, f - vec4(1, 0, 0, 0));
  return ng_lerp(ng_fade(f.x), n0, n1);
}

// Noise along a row through the cell (see ng_row_value in lattice.glsl).
vec4 ng_cell_row(NgCell c, vec4 f) { return ng_row_pair(c.g0, c.g1, f); }

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_cell_eval(ng_cell_setup(cell), f); }
