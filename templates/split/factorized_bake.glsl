// The lookup texture of split `factorized`: at 2D lattice position
// (X + x, Y + y), the four corners' seed-0 2D hashes v = H(X + cx, Y + cy, 0, 0)
// give gradients g (of the variant's dimension); blended in x and y with the
// fade weights:
//   zconst = blend of g.x (x - cx) + g.y (y - cy)   (with corner gradients: 2D noise)
//   zgrad  = blend of g.z
//   wgrad  = blend of g.w                            (4D only; 0 in 3D)
// Compiled with NG_SEED 0: the seed enters the render as a y offset.
// Needs: ng_hash, ng_grad_vector, ng_fade, ng_lerp.

vec4 ng_factor_corner(ivec2 cell, ivec2 c, vec2 f) {
  vec4 g = ng_grad_vector(ng_hash(ivec4(cell + c, 0, 0)));
  vec2 d = f - vec2(c);
  return vec4(g.x * d.x + g.y * d.y, g.z, g.w, 0.0);
}

vec4 ng_bake_texel(ivec2 cell, vec2 f) {
  vec4 c00 = ng_factor_corner(cell, ivec2(0, 0), f);
  vec4 c10 = ng_factor_corner(cell, ivec2(1, 0), f);
  vec4 c01 = ng_factor_corner(cell, ivec2(0, 1), f);
  vec4 c11 = ng_factor_corner(cell, ivec2(1, 1), f);
  float u = ng_fade(f.x);
  float v = ng_fade(f.y);
  vec4 out_;
  for (int i = 0; i < 3; ++i) {
    out_[i] = ng_lerp(v, ng_lerp(u, c00[i], c10[i]), ng_lerp(u, c01[i], c11[i]));
  }
  out_.w = 0.0;
  return out_;
}
