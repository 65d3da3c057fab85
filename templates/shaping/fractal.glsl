// Fractal sums of octaves (docs/shaping.md "Fractals"). Octave k samples the
// lattice noise at L^k p + k * NG_OCTAVE_SHIFT (a shift on every axis, so no
// two octaves share lattice rows) with weight gain^k:
//   fbm         sum g^k n_k / sum g^k                   in [-N, N]
//   turbulence  sum g^k |n_k| / sum g^k                 in [0, N]
//   ridged      sum g^k (1 - min(|n_k|, 1))^2 / sum g^k in [0, 1]
// where N bounds |noise| (docs/variants.md). With an integer lacunarity the
// octave's cell is computed in integers, L (C + F) = L C + floor(L F) +
// fract(L F), kept modulo NG_CELL_MODULUS (the period, or the hash's own),
// so tiling is exact and precision does not fall with the octave.
// Needs: NG_DIM, NG_FRACTAL_*, NG_OCTAVES, NG_LACUNARITY, NG_LACUNARITY_INT,
// NG_GAIN, NG_FRACTAL_NORM, NG_CELL_MODULUS, NG_OCTAVE_SHIFT, ng_lattice_vg.

#if !defined(NG_FRACTAL_NONE)
// m is a compile-time constant at every call, so the select and the
// division fold away.
int ng_cell_mod(int x, int m) {
  if (m == 0) return x;
  int r = x - (x / m) * m;
  return r < 0 ? r + m : r;
}

// One octave step of one axis: L (C + F) = L C + floor(L F) + fract(L F).
void ng_advance(inout int c, inout float f, int m) {
  float t = f * float(NG_LACUNARITY_INT);
  float whole = floor(t);
  f = t - whole;
  c = ng_cell_mod(c * NG_LACUNARITY_INT + int(whole), m);
}
#endif

NgValueGradient ng_fractal(ivec4 cell0, vec4 f0) {
#if defined(NG_FRACTAL_NONE)
  return ng_lattice_vg(cell0, f0);
#else
  // Written out per axis (no dynamically indexed vectors: lavapipe keeps
  // those in memory).
  ivec4 cell = cell0;
  cell.x = ng_cell_mod(cell.x, NG_CELL_MODULUS.x);
#if NG_DIM >= 2
  cell.y = ng_cell_mod(cell.y, NG_CELL_MODULUS.y);
#endif
#if NG_DIM >= 3
  cell.z = ng_cell_mod(cell.z, NG_CELL_MODULUS.z);
#endif
#if NG_DIM >= 4
  cell.w = ng_cell_mod(cell.w, NG_CELL_MODULUS.w);
#endif
  vec4 f = f0;
  float amplitude = 1.0;
  float frequency = 1.0;
  NgValueGradient sum;
  sum.v = 0.0;
  sum.g = vec4(0.0);
  for (int k = 0; k < NG_OCTAVES; ++k) {
    ivec4 ck = cell;
    vec4 fk = f;
    if (k > 0) {
#if NG_LACUNARITY_INT
      ng_advance(cell.x, f.x, NG_CELL_MODULUS.x);
#if NG_DIM >= 2
      ng_advance(cell.y, f.y, NG_CELL_MODULUS.y);
#endif
#if NG_DIM >= 3
      ng_advance(cell.z, f.z, NG_CELL_MODULUS.z);
#endif
#if NG_DIM >= 4
      ng_advance(cell.w, f.w, NG_CELL_MODULUS.w);
#endif
      ck = cell;
      fk = f;
#else
      vec4 x = (vec4(cell0) + f0) * frequency;
      vec4 whole = floor(x);
      ck = ivec4(whole);
      fk = x - whole;
#endif
      // k * shift = whole + part: whole cells to the cell, the part (< 1) to
      // the fraction, which so keeps its precision. Both are exact in float.
      vec4 shift = float(k) * NG_OCTAVE_SHIFT;
      vec4 shiftWhole = floor(shift);
      vec4 shifted = ng_in_dimensions(fk + (shift - shiftWhole));
      vec4 carried = floor(shifted);
      fk = shifted - carried;
      ck += ng_in_dimensions(ivec4(carried) + ivec4(shiftWhole));
    }
    NgValueGradient n = ng_lattice_vg(ck, fk);
    float value = n.v;
    vec4 slope = n.g;
    float negative = n.v < 0.0 ? -1.0 : 1.0;
#if defined(NG_FRACTAL_TURBULENCE)
    value = abs(n.v);
    slope *= negative;
#elif defined(NG_FRACTAL_RIDGED)
    float ridge = 1.0 - min(abs(n.v), 1.0);
    value = ridge * ridge;
    slope *= abs(n.v) < 1.0 ? -2.0 * ridge * negative : 0.0;
#endif
    sum.v += amplitude * value;
    sum.g += (amplitude * frequency) * slope;
    amplitude *= NG_GAIN;
    frequency *= NG_LACUNARITY;
  }
  sum.v /= NG_FRACTAL_NORM;
  sum.g /= NG_FRACTAL_NORM;
  return sum;
#endif
}
