// Value noise on a lattice cell (docs/variants.md "value"): the 2^NG_DIM
// corner values, blended over w, z and y with the fade weights into the pair
// (a, b) at x = 0 and x = 1, then along x. ng_cell_setup hashes the corners
// once per cell; ng_cell_eval blends them for one point and ng_cell_row gives
// render.comp the row coefficients (0, a, 0, b).
// Needs: NG_DIM, ng_face_values, ng_corner_value, ng_fade, ng_lerp.

#if NG_DIM == 1
struct NgCell {
  vec2 v;  // x = 0, 1
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.v = vec2(ng_corner_value(cell, ivec4(0)), ng_corner_value(cell, ivec4(1, 0, 0, 0)));
  return c;
}

vec2 ng_cell_pair(NgCell c, vec4 f) { return c.v; }
#elif NG_DIM == 2
struct NgCell {
  vec4 v;  // (00, 10, 01, 11)
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.v = ng_face_values(cell, 0, 0);
  return c;
}

vec2 ng_cell_pair(NgCell c, vec4 f) { return c.v.xy + ng_fade(f.y) * (c.v.zw - c.v.xy); }
#elif NG_DIM == 3
struct NgCell {
  vec4 z0, z1;  // the faces z = 0 and z = 1
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.z0 = ng_face_values(cell, 0, 0);
  c.z1 = ng_face_values(cell, 1, 0);
  return c;
}

vec2 ng_cell_pair(NgCell c, vec4 f) {
  vec4 y = ng_lerp(ng_fade(f.z), c.z0, c.z1);
  return y.xy + ng_fade(f.y) * (y.zw - y.xy);
}
#else
struct NgCell {
  vec4 z0w0, z1w0, z0w1, z1w1;
};

NgCell ng_cell_setup(ivec4 cell) {
  NgCell c;
  c.z0w0 = ng_face_values(cell, 0, 0);
  c.z1w0 = ng_face_values(cell, 1, 0);
  c.z0w1 = ng_face_values(cell, 0, 1);
  c.z1w1 = ng_face_values(cell, 1, 1);
  return c;
}

vec2 ng_cell_pair(NgCell c, vec4 f) {
  float fz = ng_fade(f.z);
  vec4 y = ng_lerp(ng_fade(f.w), ng_lerp(fz, c.z0w0, c.z1w0), ng_lerp(fz, c.z0w1, c.z1w1));
  return y.xy + ng_fade(f.y) * (y.zw - y.xy);
}
#endif

float ng_cell_eval(NgCell c, vec4 f) {
  vec2 pair = ng_cell_pair(c, f);
  return ng_lerp(ng_fade(f.x), pair.x, pair.y);
}

vec4 ng_cell_row(NgCell c, vec4 f) {
  vec2 pair = ng_cell_pair(c, f);
  return vec4(0.0, pair.x, 0.0, pair.y);
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_cell_eval(ng_cell_setup(cell), f); }
