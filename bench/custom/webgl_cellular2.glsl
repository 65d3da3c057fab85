// webgl-noise's 2D cellular noise `cellular` (Gustavson 2011; src/cellular2D.glsl
// of github.com/ashima/webgl-noise, 2024), rewritten here from its
// definitions for testing the `ashima-cellular` preset against it: float
// throughout on the raw position, Pi = mod289(floor(P)), the 3x3 search,
// p = permute(permute(X) + Y) with permute(x) = mod289((34 x + 10) x), the
// point offset from the cell's centre fract(p K) - Ko, mod7(floor(p K)) K - Ko
// (K = 1/7, Ko = 3/7) times jitter 1.0, squared distances sorted into F1 and
// F2, their square roots returned.
// noisegen bench --custom bench/custom/webgl_cellular2.glsl --entry cellular2_f1 --dim 2

vec3 wc2_mod289(vec3 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec2 wc2_mod289(vec2 x) { return x - floor(x * (1.0 / 289.0)) * 289.0; }
vec3 wc2_mod7(vec3 x) { return x - floor(x * (1.0 / 7.0)) * 7.0; }
vec3 wc2_permute(vec3 x) { return wc2_mod289((34.0 * x + 10.0) * x); }

vec2 wc2_cellular(vec2 P) {
  const float K = 0.142857142857;
  const float Ko = 0.428571428571;
  const float jitter = 1.0;
  vec2 Pi = wc2_mod289(floor(P));
  vec2 Pf = fract(P) - 0.5;
  // Components: the cells at y offsets -1, 0, 1.
  vec3 toY = Pf.y + vec3(1.0, 0.0, -1.0);
  vec3 f1 = vec3(1.0e9);
  vec3 f2 = vec3(1.0e9);
  for (int i = -1; i <= 1; ++i) {
    vec3 p = wc2_permute(wc2_permute(vec3(Pi.x + float(i))) + Pi.y + vec3(-1.0, 0.0, 1.0));
    float toX = Pf.x - float(i);
    vec3 dx = toX + jitter * (fract(p * K) - Ko);
    vec3 dy = toY + jitter * (wc2_mod7(floor(p * K)) * K - Ko);
    vec3 d = dx * dx + dy * dy;
    f2 = min(f2, max(f1, d));
    f1 = min(f1, d);
  }
  float first = min(min(f1.x, f1.y), f1.z);
  float middle = max(min(f1.x, f1.y), min(max(f1.x, f1.y), f1.z));
  float second = min(middle, min(min(f2.x, f2.y), f2.z));
  return sqrt(vec2(first, second));
}

float cellular2_f1(vec2 p) { return wc2_cellular(p).x; }
float cellular2_f2(vec2 p) { return wc2_cellular(p).y; }
