// Wood and marble (docs/shaping.md "Patterns"), colours in [0, 1]; v is the
// fractal stage's value at the point.
//   wood:   t = fract(frequency * r + strength * v), rings around the
//           NG_PATTERN_AXIS axis (0 x, 1 y, 2 z) at distance r from it;
//           colour from light to dark wood by t^2.
//   marble: w = sqrt(0.5 + 0.5 sin(2 pi (frequency * p.x + strength * v))),
//           from the vein colour to the stone's.
// Needs: NG_PATTERN_WOOD (with NG_PATTERN_AXIS) or NG_PATTERN_MARBLE,
// NG_PATTERN_FREQUENCY, NG_PATTERN_STRENGTH.

#if NG_PATTERN
vec3 ng_pattern(ivec4 cell, vec4 f, float v) {
  vec4 p = vec4(cell) + f;
#if defined(NG_PATTERN_WOOD)
#if NG_PATTERN_AXIS == 0
  vec2 across = p.yz;
#elif NG_PATTERN_AXIS == 1
  vec2 across = p.xz;
#else
  vec2 across = p.xy;
#endif
  float ring = NG_PATTERN_FREQUENCY * sqrt(across.x * across.x + across.y * across.y) +
               NG_PATTERN_STRENGTH * v;
  float t = ring - floor(ring);
  vec3 light = vec3(0.86, 0.64, 0.40);
  vec3 dark = vec3(0.52, 0.30, 0.12);
  return light + (t * t) * (dark - light);
#else
  float phase = 6.283185307179586 * (NG_PATTERN_FREQUENCY * p.x + NG_PATTERN_STRENGTH * v);
  float w = sqrt(0.5 + 0.5 * sin(phase));
  vec3 vein = vec3(0.22, 0.22, 0.30);
  vec3 stone = vec3(0.93, 0.92, 0.88);
  return vein + w * (stone - vein);
#endif
}
#endif

// The values a shaped render or eval writes per sample: NG_CHANNELS of
// (c.x, c.y, c.z, c.w, c4): R, G, B for a pattern; else the value followed
// by the gradient (with NG_DERIVATIVES).
void ng_shaped_sample(ivec4 cell, vec4 f, out vec4 c, out float c4) {
  NgValueGradient vg = ng_fractal(cell, f);
#if NG_PATTERN
  c = vec4(ng_pattern(cell, f, vg.v), 0.0);
  c4 = 0.0;
#else
  c = vec4(vg.v, vg.g.xyz);
  c4 = vg.g.w;
#endif
}
