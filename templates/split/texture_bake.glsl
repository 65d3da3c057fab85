// The lookup texture of split `texture`: the variant's own noise (the
// compute split's arithmetic, templates/noise/noise<dim>.glsl) at the 2D
// lattice position (X + x, Y + y); 1D textures have one row.
// Needs: ng_noise_lattice.

vec4 ng_bake_texel(ivec2 cell, vec2 f) {
  return vec4(ng_noise_lattice(ivec4(cell, 0, 0), vec4(f, 0.0, 0.0)), 0.0, 0.0, 0.0);
}
