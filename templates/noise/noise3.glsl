// 3D gradient noise on a lattice cell: eight corner terms, interpolated along
// x, then y, then z (Perlin's order). ng_cell_setup hashes the corners once
// per cell, ng_cell_eval blends them for one point (see noise1.glsl).
// Needs: ng_corner_grad, ng_dot, ng_row_pair, ng_fade, ng_lerp.

struct NgCell {
  vec4 g000, g100, g010, g110, g001, g101, g011, g111;
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.g000 = ng_corner_grad(cell, ivec4(0, 0, 0, 0));
  c.g100 = ng_corner_grad(cell, ivec4(1, 0, 0, 0));
  c.g010 = ng_corner_grad(cell, ivec4(0, 1, 0, 0));
  c.g110 = ng_corner_grad(cell, ivec4(1, 1, 0, 0));
  c.g001 = ng_corner_grad(cell, ivec4(0, 0, 1, 0));
  c.g101 = ng_corner_grad(cell, ivec4(1, 0, 1, 0));
  c.g011 = ng_corner_grad(cell, ivec4(0, 1, 1, 0));
  c.g111 = ng_corner_grad(cell, ivec4(1, 1, 1, 0));
  return c;
}

float ng_cell_eval(NgCell c, vec4 f) {
  float n000 = ng_dot(c.g000, f);
  float n100 = ng_dot(c.g100, f - vec4(1, 0, 0, 0));
  float n010 = ng_dot(c.g010, f - vec4(0, 1, 0, 0));
  float n110 = ng_dot(c.g110, f - vec4(1, 1, 0, 0));
  float n001 = ng_dot(c.g001, f - vec4(0, 0, 1, 0));
  float n101 = ng_dot(c.g101, f - vec4(1, 0, 1, 0));
  float n011 = ng_dot(c.g011, f - vec4(0, 1, 1, 0));
  float n111 = ng_dot(c.g111, f - vec4(1, 1, 1, 0));
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  float w = ng_fade(f.z);
  float z0 = ng_lerp(v, ng_lerp(u, n000, n100), ng_lerp(u, n010, n110));
  float z1 = ng_lerp(v, ng_lerp(u, n001, n101), ng_lerp(u, n011, n111));
  return ng_lerp(w, z0, z1);
}

// Noise along a row through the cell (see ng_row_value in lattice.glsl).
vec4 ng_cell_row(NgCell c, vec4 f) {
  float v = ng_fade(f.y);
  vec4 z0 = ng_lerp(v, ng_row_pair(c.g000, c.g100, f),
                    ng_row_pair(c.g010, c.g110, f - vec4(0, 1, 0, 0)));
  vec4 z1 = ng_lerp(v, ng_row_pair(c.g001, c.g101, f - vec4(0, 0, 1, 0)),
                    ng_row_pair(c.g011, c.g111, f - vec4(0, 1, 1, 0)));
  return ng_lerp(ng_fade(f.z), z0, z1);
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_cell_eval(ng_cell_setup(cell), f); }
