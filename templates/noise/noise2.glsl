// 2D gradient noise on a lattice cell: four corner terms, interpolated along
// x, then y. ng_cell_setup hashes the corners once per cell, ng_cell_eval
// blends them for one point (see noise1.glsl).
// Needs: ng_corner_grad, ng_dot, ng_row_pair, ng_fade, ng_lerp.

struct NgCell {
  vec4 g00, g10, g01, g11;
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.g00 = ng_corner_grad(cell, ivec4(0, 0, 0, 0));
  c.g10 = ng_corner_grad(cell, ivec4(1, 0, 0, 0));
  c.g01 = ng_corner_grad(cell, ivec4(0, 1, 0, 0));
  c.g11 = ng_corner_grad(cell, ivec4(1, 1, 0, 0));
  return c;
}

float ng_cell_eval(NgCell c, vec4 f) {
  float n00 = ng_dot(c.g00, f);
  float n10 = ng_dot(c.g10, f - vec4(1, 0, 0, 0));
  float n01 = ng_dot(c.g01, f - vec4(0, 1, 0, 0));
  float n11 = ng_dot(c.g11, f - vec4(1, 1, 0, 0));
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  return ng_lerp(v, ng_lerp(u, n00, n10), ng_lerp(u, n01, n11));
}

// Noise along a row through the cell (see ng_row_value in lattice.glsl).
vec4 ng_cell_row(NgCell c, vec4 f) {
  vec4 y0 = ng_row_pair(c.g00, c.g10, f);
  vec4 y1 = ng_row_pair(c.g01, c.g11, f - vec4(0, 1, 0, 0));
  return ng_lerp(ng_fade(f.y), y0, y1);
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_cell_eval(ng_cell_setup(cell), f); }
