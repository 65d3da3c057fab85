// Split `texture` with a fractal sum (docs/splits.md "Pre-baked octaves"):
// the whole normalized sum of every octave is baked into the one texture
// (templates/split/texture_fractal_bake.glsl), so a sample costs one
// filtered read instead of one per octave. It holds exactly when the hash
// has a period P and the lacunarity L is an integer: octave k repeats every
// P / L^k, which divides P, so the sum repeats every P like the texture.
// Takes the place of templates/shaping/fractal.glsl.
// Needs: ng_lattice_vg (templates/split/shaped.glsl).

NgValueGradient ng_fractal(ivec4 cell, vec4 f) { return ng_lattice_vg(cell, f); }
