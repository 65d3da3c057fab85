// webgl-noise's 3D cellular noise `cellular` (Gustavson 2011; src/cellular3D.glsl
// of github.com/ashima/webgl-noise, 2024), rewritten here from its
// definitions for timing it in noisegen's harness and for testing the
// `ashima-cellular` preset against it: float throughout on the raw position,
// Pi = mod289(floor(P)), the 3x3x3 search, p = permute(permute(permute(X) +
// Y) + Z) with permute(x) = mod289((34 x + 10) x), the point offset from the
// cell's centre fract(p K) - Ko, mod7(floor(p K)) K - Ko, floor(p K2) Kz - Kzo
// (K = 1/7, Ko = 3/7, K2 = 1/49, Kz = 1/6, Kzo = 5/12) times jitter 1.0,
// squared distances sorted into F1 and F2, their square roots returned.
// Like webgl-noise's file, the three x cells of a row travel together in a vec3.
// noisegen bench --custom bench/custom/webgl_cellular3.glsl --entry cellular3_f1 --dim 3

vec3 wc3_mod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 wc3_mod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 wc3_permute(vec3 x) { return wc3_mod289((34.0 * x + 10.0) * x); }

vec2 wc3_cellular(vec3 P) {
  const float K = 0.142857142857;
  const float Ko = 0.428571428571;
  const float K2 = 0.020408163265306;
  const float Kz = 0.166666666667;
  const float Kzo = 0.416666666667;
  const float jitter = 1.0;
  vec3 Pi = wc3_mod289(floor(P));
  vec3 Pf = fract(P) - 0.5;
  // Components: the cells at x offsets -1, 0, 1.
  vec3 toX = Pf.x + vec3(1.0, 0.0, -1.0);
  vec3 px = wc3_permute(Pi.x + vec3(-1.0, 0.0, 1.0));
  vec3 f1 = vec3(1.0e9);
  vec3 f2 = vec3(1.0e9);
  for (int j = -1; j <= 1; ++j) {
    vec3 py = wc3_permute(px + Pi.y + float(j));
    float toY = Pf.y - float(j);
    for (int k = -1; k <= 1; ++k) {
      vec3 p = wc3_permute(py + Pi.z + float(k));
      vec3 dx = toX + jitter * (fract(p * K) - Ko);
      vec3 dy = toY + jitter * (wc3_mod7(floor(p * K)) * K - Ko);
      vec3 dz = (Pf.z - float(k)) + jitter * (floor(p * K2) * Kz - Kzo);
      vec3 d = dx * dx + dy * dy + dz * dz;
      f2 = min(f2, max(f1, d));
      f1 = min(f1, d);
    }
  }
  // The smallest of the three columns' nearest, and the second smallest of
  // all: the middle of their nearest or the least of their second-nearest.
  float first = min(min(f1.x, f1.y), f1.z);
  float middle = max(min(f1.x, f1.y), min(max(f1.x, f1.y), f1.z));
  float second = min(middle, min(min(f2.x, f2.y), f2.z));
  return sqrt(vec2(first, second));
}

float cellular3_f1(vec3 p) { return wc3_cellular(p).x; }
float cellular3_f2(vec3 p) { return wc3_cellular(p).y; }
