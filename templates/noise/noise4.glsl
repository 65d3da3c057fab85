// 4D gradient noise on a lattice cell: sixteen corner terms, interpolated
// along x, then y, then z, then w. ng_cell_setup hashes the corners once per
// cell, ng_cell_eval blends them for one point (see noise1.glsl).
// Needs: ng_corner_grad, ng_dot, ng_row_pair, ng_fade, ng_lerp.

// The eight corners of one w face of the cell.
struct NgCellFace {
  vec4 g000, g100, g010, g110, g001, g101, g011, g111;
};

struct NgCell {
  NgCellFace w0, w1;
};

NgCellFace ng_cell_face(ivec4 cell, int dw) {
  NgCellFace c;
  c.g000 = ng_corner_grad(cell, ivec4(0, 0, 0, dw));
  c.g100 = ng_corner_grad(cell, ivec4(1, 0, 0, dw));
  c.g010 = ng_corner_grad(cell, ivec4(0, 1, 0, dw));
  c.g110 = ng_corner_grad(cell, ivec4(1, 1, 0, dw));
  c.g001 = ng_corner_grad(cell, ivec4(0, 0, 1, dw));
  c.g101 = ng_corner_grad(cell, ivec4(1, 0, 1, dw));
  c.g011 = ng_corner_grad(cell, ivec4(0, 1, 1, dw));
  c.g111 = ng_corner_grad(cell, ivec4(1, 1, 1, dw));
  return c;
}

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.w0 = ng_cell_face(cell, 0);
  c.w1 = ng_cell_face(cell, 1);
  return c;
}

// The trilinear (x, y, z) blend of one face's corners; f is relative to the
// face's corner (0, 0, 0, dw).
float ng_face_eval(NgCellFace c, vec4 f, vec3 uvw) {
  float n000 = ng_dot(c.g000, f);
  float n100 = ng_dot(c.g100, f - vec4(1, 0, 0, 0));
  float n010 = ng_dot(c.g010, f - vec4(0, 1, 0, 0));
  float n110 = ng_dot(c.g110, f - vec4(1, 1, 0, 0));
  float n001 = ng_dot(c.g001, f - vec4(0, 0, 1, 0));
  float n101 = ng_dot(c.g101, f - vec4(1, 0, 1, 0));
  float n011 = ng_dot(c.g011, f - vec4(0, 1, 1, 0));
  float n111 = ng_dot(c.g111, f - vec4(1, 1, 1, 0));
  float z0 = ng_lerp(uvw.y, ng_lerp(uvw.x, n000, n100), ng_lerp(uvw.x, n010, n110));
  float z1 = ng_lerp(uvw.y, ng_lerp(uvw.x, n001, n101), ng_lerp(uvw.x, n011, n111));
  return ng_lerp(uvw.z, z0, z1);
}

float ng_cell_eval(NgCell c, vec4 f) {
  vec3 uvw = vec3(ng_fade(f.x), ng_fade(f.y), ng_fade(f.z));
  float w0 = ng_face_eval(c.w0, f, uvw);
  float w1 = ng_face_eval(c.w1, f - vec4(0, 0, 0, 1), uvw);
  return ng_lerp(ng_fade(f.w), w0, w1);
}

// One w face's share of a row (f relative to the face's corner).
vec4 ng_face_row(NgCellFace c, vec4 f, float v, float w) {
  vec4 z0 = ng_lerp(v, ng_row_pair(c.g000, c.g100, f),
                    ng_row_pair(c.g010, c.g110, f - vec4(0, 1, 0, 0)));
  vec4 z1 = ng_lerp(v, ng_row_pair(c.g001, c.g101, f - vec4(0, 0, 1, 0)),
                    ng_row_pair(c.g011, c.g111, f - vec4(0, 1, 1, 0)));
  return ng_lerp(w, z0, z1);
}

// Noise along a row through the cell (see ng_row_value in lattice.glsl).
vec4 ng_cell_row(NgCell c, vec4 f) {
  float v = ng_fade(f.y);
  float w = ng_fade(f.z);
  return ng_lerp(ng_fade(f.w), ng_face_row(c.w0, f, v, w),
                 ng_face_row(c.w1, f - vec4(0, 0, 0, 1), v, w));
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_cell_eval(ng_cell_setup(cell), f); }
