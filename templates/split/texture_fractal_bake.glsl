// The lookup texture of split `texture` with a fractal sum: texel (i, j)
// holds the normalized sum of every octave (templates/shaping/fractal.glsl,
// on the compute split's arithmetic) at the 2D lattice position (X + x,
// Y + y); 1D textures have one row. The sum keeps octave cells modulo the
// hash period, so the texture tiles exactly like the sum.
// Needs: ng_fractal.

vec4 ng_bake_texel(ivec2 cell, vec2 f) {
  return vec4(ng_fractal(ivec4(cell, 0, 0), vec4(f, 0.0, 0.0)).v, 0.0, 0.0, 0.0);
}
