// webgl-noise's 4D simplex noise `snoise` (McEwan, Ashima Arts, Gustavson;
// src/noise4D.glsl of github.com/ashima/webgl-noise, 2024), rewritten here
// from its definitions for timing and for the `ashima` preset's test: float
// on the raw position, permute(x) = mod289((34 x + 10) x) chained w
// innermost, 7x7x6 gradients folded onto a cross polytope, normalized by the
// Taylor inverse square root, kernel (0.6 - |d|^2)^4, scale 49.
// noisegen bench --custom bench/custom/webgl_snoise4.glsl --entry snoise4 --dim 4

vec4 ws4_mod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
float ws4_mod289(float x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 ws4_permute(vec4 x) { return ws4_mod289(((x * 34.0) + 10.0) * x); }
float ws4_permute(float x) { return ws4_mod289(((x * 34.0) + 10.0) * x); }
float ws4_taylor(float r) { return 1.79284291400159 - 0.85373472095314 * r; }

// The gradient of hash value j: three coordinates from its base-7 digits,
// the fourth 1.5 - their |sum|, folded where it is negative.
vec4 ws4_grad(float j) {
  vec3 ip = vec3(1.0 / 294.0, 1.0 / 49.0, 1.0 / 7.0);
  vec4 p;
  p.xyz = floor(fract(vec3(j) * ip) * 7.0) * ip.z - 1.0;
  p.w = 1.5 - dot(abs(p.xyz), vec3(1.0));
  vec4 s = vec4(lessThan(p, vec4(0.0)));
  p.xyz = p.xyz + (s.xyz * 2.0 - 1.0) * s.www;
  return p * ws4_taylor(dot(p, p));
}

float snoise4(vec4 v) {
  const float F = 0.309016994374947451;  // (sqrt(5) - 1) / 4
  const float G = 0.138196601125011;     // (5 - sqrt(5)) / 20
  vec4 i = floor(v + dot(v, vec4(F)));
  vec4 x0 = v - i + dot(i, vec4(G));
  // Ranks of x0's components: 0 to 3 each.
  vec4 rank;
  vec3 isX = step(x0.yzw, x0.xxx);
  vec3 isYZ = step(x0.zww, x0.yyz);
  rank.x = isX.x + isX.y + isX.z;
  rank.yzw = 1.0 - isX;
  rank.y += isYZ.x + isYZ.y;
  rank.zw += 1.0 - isYZ.xy;
  rank.z += isYZ.z;
  rank.w += 1.0 - isYZ.z;
  vec4 i3 = clamp(rank, 0.0, 1.0);
  vec4 i2 = clamp(rank - 1.0, 0.0, 1.0);
  vec4 i1 = clamp(rank - 2.0, 0.0, 1.0);
  vec4 x1 = x0 - i1 + G;
  vec4 x2 = x0 - i2 + 2.0 * G;
  vec4 x3 = x0 - i3 + 3.0 * G;
  vec4 x4 = x0 - 1.0 + 4.0 * G;
  i = ws4_mod289(i);
  float j0 = ws4_permute(ws4_permute(ws4_permute(ws4_permute(i.w) + i.z) + i.y) + i.x);
  vec4 j1 = ws4_permute(
      ws4_permute(ws4_permute(ws4_permute(i.w + vec4(i1.w, i2.w, i3.w, 1.0)) + i.z +
                              vec4(i1.z, i2.z, i3.z, 1.0)) +
                  i.y + vec4(i1.y, i2.y, i3.y, 1.0)) +
      i.x + vec4(i1.x, i2.x, i3.x, 1.0));
  vec4 p0 = ws4_grad(j0);
  vec4 p1 = ws4_grad(j1.x);
  vec4 p2 = ws4_grad(j1.y);
  vec4 p3 = ws4_grad(j1.z);
  vec4 p4 = ws4_grad(j1.w);
  vec3 m0 = max(0.6 - vec3(dot(x0, x0), dot(x1, x1), dot(x2, x2)), 0.0);
  vec2 m1 = max(0.6 - vec2(dot(x3, x3), dot(x4, x4)), 0.0);
  m0 = m0 * m0;
  m1 = m1 * m1;
  return 49.0 * (dot(m0 * m0, vec3(dot(p0, x0), dot(p1, x1), dot(p2, x2))) +
                 dot(m1 * m1, vec2(dot(p3, x3), dot(p4, x4))));
}
