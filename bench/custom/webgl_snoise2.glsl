// webgl-noise's 2D simplex noise `snoise` (McEwan, Ashima Arts, Gustavson;
// src/noise2D.glsl of github.com/ashima/webgl-noise, 2024), rewritten here
// from its definitions for timing and for the `ashima` preset's test: float
// on the raw position, permute(x) = mod289((34 x + 10) x) chained y
// innermost, 41 gradients on a line folded onto a diamond, normalized by the
// Taylor inverse square root, kernel (0.5 - |d|^2)^4, scale 130.
// noisegen bench --custom bench/custom/webgl_snoise2.glsl --entry snoise2 --dim 2

vec3 ws2_mod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 ws2_mod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 ws2_permute(vec3 x) { return ws2_mod289(((x * 34.0) + 10.0) * x); }

float snoise2(vec2 v) {
  const float G = 0.211324865405187;  // (3 - sqrt(3)) / 6
  const float F = 0.366025403784439;  // (sqrt(3) - 1) / 2
  vec2 i = floor(v + dot(v, vec2(F)));
  vec2 x0 = v - i + dot(i, vec2(G));
  vec2 i1 = x0.x > x0.y ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
  vec4 x12 = x0.xyxy + vec4(G, G, -0.577350269189626, -0.577350269189626);
  x12.xy -= i1;
  i = ws2_mod289(i);
  vec3 p = ws2_permute(ws2_permute(i.y + vec3(0.0, i1.y, 1.0)) + i.x + vec3(0.0, i1.x, 1.0));
  vec3 m = max(0.5 - vec3(dot(x0, x0), dot(x12.xy, x12.xy), dot(x12.zw, x12.zw)), 0.0);
  m = m * m;
  m = m * m;
  vec3 x = 2.0 * fract(p * 0.024390243902439) - 1.0;
  vec3 h = abs(x) - 0.5;
  vec3 a0 = x - floor(x + 0.5);
  m *= 1.79284291400159 - 0.85373472095314 * (a0 * a0 + h * h);
  vec3 g;
  g.x = a0.x * x0.x + h.x * x0.y;
  g.yz = a0.yz * x12.xz + h.yz * x12.yw;
  return 130.0 * dot(m, g);
}
