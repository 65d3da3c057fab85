// The lookup texture of split `factorized` for value noise: zconst is the
// seed-0 2D value noise at (X + x, Y + y); zgrad and wgrad are 0, since
// value noise has no gradient terms. With a nested hash a (Z, W) layer of
// the corners is the 2D layer shifted in y by o = h(Z + h(W + seed)), so
// noise3 = flerp(z, T(x, y + o(Z0)), T(x, y + o(Z1))) exactly (4D likewise
// from four layers): templates/split/factorized.glsl reads it unchanged.
// Compiled with NG_SEED 0: the seed enters the render as a y offset.
// Needs: ng_corner_value, ng_fade, ng_lerp.

vec4 ng_bake_texel(ivec2 cell, vec2 f) {
  ivec4 c = ivec4(cell, 0, 0);
  float v00 = ng_value_of(ng_hash(c));
  float v10 = ng_value_of(ng_hash(c + ivec4(1, 0, 0, 0)));
  float v01 = ng_value_of(ng_hash(c + ivec4(0, 1, 0, 0)));
  float v11 = ng_value_of(ng_hash(c + ivec4(1, 1, 0, 0)));
  float u = ng_fade(f.x);
  float zconst = ng_lerp(ng_fade(f.y), ng_lerp(u, v00, v10), ng_lerp(u, v01, v11));
  return vec4(zconst, 0.0, 0.0, 0.0);
}
