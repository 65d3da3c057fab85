// What value noise's templates share: the value a hash gives a lattice
// point, in (-1, 1), and the row blend render.comp reads. Written on its own
// (not templates/lattice.glsl) because value noise has no gradients; the
// dimensions come from templates/dimensions.glsl, as every family's do.
// Needs: NG_DIM, ng_in_dimensions, ng_hash, ng_fade, ng_lerp, and
// NG_HASH_WORD (a full-word hash) or NG_HASH_MODULUS (the range M of the
// hash, a uint literal).

// The value of hash value v: (2v + 1) / M - 1, the centres of M equal
// steps of (-1, 1); a full-word hash gives its 23 leading bits, which float
// holds exactly. Converted through int (the same value, below 2^24): an
// unsigned conversion costs lavapipe five instructions on AVX2, a signed one.
float ng_value_of(uint v) {
#if defined(NG_HASH_WORD)
  return float(int(2u * (v >> 9u) + 1u)) * (1.0 / 8388608.0) - 1.0;
#else
  return float(int(2u * v + 1u)) / float(NG_HASH_MODULUS) - 1.0;
#endif
}

float ng_corner_value(ivec4 cell, ivec4 corner) {
  return ng_value_of(ng_hash(ng_in_dimensions(cell + corner)));
}

// The values of the four corners (0, 0), (1, 0), (0, 1), (1, 1) of the x-y
// face at (z, w) of a cell.
vec4 ng_face_values(ivec4 cell, int z, int w) {
  return vec4(ng_corner_value(cell, ivec4(0, 0, z, w)), ng_corner_value(cell, ivec4(1, 0, z, w)),
              ng_corner_value(cell, ivec4(0, 1, z, w)), ng_corner_value(cell, ivec4(1, 1, z, w)));
}

// A row through a cell (render.comp): along x the blend over y, z, w has
// constant weights, so noise is lerp(fade(f.x), a, b) with row = (0, a, 0, b)
// from ng_cell_row().
float ng_row_value(vec4 row, float fx) { return ng_lerp(ng_fade(fx), row.y, row.w); }
