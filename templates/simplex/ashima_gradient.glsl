// webgl-noise's simplex gradients (McEwan, Ashima Arts, and Gustavson;
// src/noise2D/3D/4D.glsl), built from the mod289 value v in float as its
// files build them: 2D, 41 points on a line folded onto a diamond; 3D, 7x7
// points over a square folded onto an octahedron; 4D, 7x7x6 points over a
// cube folded onto a cross polytope. Each is scaled by the Taylor inverse
// square root 1.79284291400159 - 0.85373472095314 |g|^2 of its length.
// Needs: NG_DIM.

float ng_taylor_inv_sqrt(float r) { return 1.79284291400159 - 0.85373472095314 * r; }

vec4 ng_grad_vector(uint v) {
  float p = float(v);
  vec4 g = vec4(0.0);
#if NG_DIM == 2
  float x = 2.0 * fract(p * 0.024390243902439) - 1.0;
  float h = abs(x) - 0.5;
  g.xy = vec2(x - floor(x + 0.5), h);
#elif NG_DIM == 3
  float n = 0.142857142857;
  float j = p - 49.0 * floor(p * n * n);
  float xi = floor(j * n);
  float yi = floor(j - 7.0 * xi);
  float x = xi * (n * 2.0) + (n * 0.5 - 1.0);
  float y = yi * (n * 2.0) + (n * 0.5 - 1.0);
  float h = 1.0 - abs(x) - abs(y);
  float fold = h <= 0.0 ? -1.0 : 0.0;
  g.xyz = vec3(x + (floor(x) * 2.0 + 1.0) * fold, y + (floor(y) * 2.0 + 1.0) * fold, h);
#else
  vec3 ip = vec3(1.0 / 294.0, 1.0 / 49.0, 1.0 / 7.0);
  vec3 c = floor(fract(vec3(p) * ip) * 7.0) * ip.z - 1.0;
  float w = 1.5 - (abs(c.x) + abs(c.y) + abs(c.z));
  if (w < 0.0) c += mix(vec3(-1.0), vec3(1.0), lessThan(c, vec3(0.0)));
  g = vec4(c, w);
#endif
  return g * ng_taylor_inv_sqrt(dot(g, g));
}
