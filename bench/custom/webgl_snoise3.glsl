// webgl-noise's 3D simplex noise `snoise` (McEwan, Ashima Arts, Gustavson;
// src/noise3D.glsl of github.com/ashima/webgl-noise, 2024), rewritten here
// from its definitions for timing it in noisegen's harness against the
// `ashima` and `simplex` presets: float throughout on the raw position,
// permute(x) = mod289((34 x + 10) x) chained z innermost, the 7x7 gradient
// grid folded onto an octahedron, normalized by the Taylor inverse square
// root, kernel (0.5 - |d|^2)^4, scale 105.
// noisegen bench --custom bench/custom/webgl_snoise3.glsl --entry snoise3 --dim 3

vec4 ws_mod289(vec4 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 ws_mod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec4 ws_permute(vec4 x) { return ws_mod289(((x * 34.0) + 10.0) * x); }

float snoise3(vec3 v) {
  // First corner on the skewed grid (F = 1/3, G = 1/6).
  vec3 i = floor(v + dot(v, vec3(1.0 / 3.0)));
  vec3 x0 = v - i + dot(i, vec3(1.0 / 6.0));
  // The two middle corners from the ordering of x0's components.
  vec3 g = step(x0.yzx, x0.xyz);
  vec3 l = 1.0 - g;
  vec3 i1 = min(g.xyz, l.zxy);
  vec3 i2 = max(g.xyz, l.zxy);
  vec3 x1 = x0 - i1 + 1.0 / 6.0;
  vec3 x2 = x0 - i2 + 1.0 / 3.0;
  vec3 x3 = x0 - 0.5;
  // Hash of the four corners.
  i = ws_mod289(i);
  vec4 p = ws_permute(ws_permute(ws_permute(i.z + vec4(0.0, i1.z, i2.z, 1.0)) + i.y +
                                 vec4(0.0, i1.y, i2.y, 1.0)) +
                      i.x + vec4(0.0, i1.x, i2.x, 1.0));
  // Gradients: p mod 49 on a 7x7 grid, folded onto an octahedron.
  float n = 0.142857142857;
  vec3 ns = n * vec3(2.0, 0.5, 1.0) - vec3(0.0, 1.0, 0.0);
  vec4 j = p - 49.0 * floor(p * ns.z * ns.z);
  vec4 gx = floor(j * ns.z);
  vec4 gy = floor(j - 7.0 * gx);
  vec4 x = gx * ns.x + ns.yyyy;
  vec4 y = gy * ns.x + ns.yyyy;
  vec4 h = 1.0 - abs(x) - abs(y);
  vec4 b0 = vec4(x.xy, y.xy);
  vec4 b1 = vec4(x.zw, y.zw);
  vec4 s0 = floor(b0) * 2.0 + 1.0;
  vec4 s1 = floor(b1) * 2.0 + 1.0;
  vec4 sh = -step(h, vec4(0.0));
  vec4 a0 = b0.xzyw + s0.xzyw * sh.xxyy;
  vec4 a1 = b1.xzyw + s1.xzyw * sh.zzww;
  vec3 p0 = vec3(a0.xy, h.x);
  vec3 p1 = vec3(a0.zw, h.y);
  vec3 p2 = vec3(a1.xy, h.z);
  vec3 p3 = vec3(a1.zw, h.w);
  vec4 norm = 1.79284291400159 -
              0.85373472095314 * vec4(dot(p0, p0), dot(p1, p1), dot(p2, p2), dot(p3, p3));
  p0 *= norm.x;
  p1 *= norm.y;
  p2 *= norm.z;
  p3 *= norm.w;
  // The four kernels.
  vec4 m = max(0.5 - vec4(dot(x0, x0), dot(x1, x1), dot(x2, x2), dot(x3, x3)), 0.0);
  m = m * m;
  return 105.0 * dot(m * m, vec4(dot(p0, x0), dot(p1, x1), dot(p2, x2), dot(p3, x3)));
}
