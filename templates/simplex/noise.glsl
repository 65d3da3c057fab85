// Simplex noise (Perlin 2001; Gustavson, "Simplex noise demystified", 2005)
// on the skewed lattice, docs/variants.md "simplex". A point p = cell + f is
// skewed by F (x + y + ...); the floor of the skewed point is the simplex's
// first corner K, the ranks of the components of d0 = p - unskew(K) order
// the path to the other corners, and each of the NG_DIM + 1 corners adds
// (r^2 - |d|^2)^4 dot(g, d) (0 outside radius r), the sum times the scale.
// The skew of the integer cell, F * s with s = sum(cell), is split into its
// whole part and fraction with a 64-bit fixed-point F (umulExtended), so
// the simplex is found exactly at any cell; the rest is small floats.
// ng_simplex() also carries the analytic gradient (templates/simplex/
// shaped.glsl reads it; ng_noise_lattice's caller drops it).
// Needs: NG_DIM, NG_SIMPLEX_F, NG_SIMPLEX_G, NG_SIMPLEX_F_HI, NG_SIMPLEX_F_LO,
// NG_SIMPLEX_R2, NG_SIMPLEX_SCALE, NG_SIMPLEX_REVERSED, ng_in_dimensions,
// ng_hash, ng_grad_vector, ng_dot.

// F s = whole + a, a in [0, 1]: F = (NG_SIMPLEX_F_HI + NG_SIMPLEX_F_LO /
// 2^32) / 2^32, |s| <= 2^31, so F |s| = (hi1 2^32 + lo1 + hi2) / 2^32 up to
// 2^-32.
void ng_skew_cell(int s, out int whole, out float a) {
  uint m = s < 0 ? 0u - uint(s) : uint(s);
  uint hi1, lo1, hi2, lo2;
  umulExtended(m, NG_SIMPLEX_F_HI, hi1, lo1);
  umulExtended(m, NG_SIMPLEX_F_LO, hi2, lo2);
  uint fraction = lo1 + hi2;
  uint w = hi1 + (fraction < lo1 ? 1u : 0u);
  float t = float(fraction) * (1.0 / 4294967296.0);
  if (s < 0 && fraction != 0u) {
    whole = -int(w) - 1;
    a = 1.0 - t;
  } else if (s < 0) {
    whole = -int(w);
    a = 0.0;
  } else {
    whole = int(w);
    a = t;
  }
}

// The lattice point's hash: the chain runs with the highest dimension
// innermost (Gustavson's perm[i + perm[j + perm[k]]]), so a hash whose chain
// runs x innermost (NG_SIMPLEX_REVERSED) reads the coordinates reversed.
uint ng_simplex_hash(ivec4 q) {
#if NG_SIMPLEX_REVERSED && NG_DIM == 2
  q = ivec4(q.yx, 0, 0);
#elif NG_SIMPLEX_REVERSED && NG_DIM == 3
  q = ivec4(q.zyx, 0);
#elif NG_SIMPLEX_REVERSED && NG_DIM == 4
  q = q.wzyx;
#endif
  return ng_hash(ng_in_dimensions(q));
}

struct NgSimplex {
  float v;
  vec4 g;  // the gradient; components >= NG_DIM are 0
};

// One corner's kernel: t = max(r^2 - |d|^2, 0) adds t^4 (g . d) to the value
// and t^4 g - 8 t^3 (g . d) d to the gradient.
void ng_simplex_corner(inout NgSimplex sum, ivec4 lattice, vec4 d) {
  vec4 g = ng_grad_vector(ng_simplex_hash(lattice));
  float t = max(NG_SIMPLEX_R2 - ng_dot(d, d), 0.0);
  float gd = ng_dot(g, d);
  float t2 = t * t;
  sum.v += t2 * t2 * gd;
  sum.g += t2 * t2 * g - (8.0 * t2 * t * gd) * d;
}

NgSimplex ng_simplex(ivec4 cell, vec4 f) {
  cell = ng_in_dimensions(cell);
  f = ng_in_dimensions(f);
  int whole;
  float a;
  ng_skew_cell(cell.x + cell.y + cell.z + cell.w, whole, a);
  float t = a + NG_SIMPLEX_F * (((f.x + f.y) + f.z) + f.w);
  ivec4 k = ng_in_dimensions(ivec4(floor(f + t)));
  int kSum = k.x + k.y + k.z + k.w;
  vec4 d0 = ng_in_dimensions(f - vec4(k) + NG_SIMPLEX_G * float(kSum) +
                             a * (1.0 - float(NG_DIM) * NG_SIMPLEX_G));
  ivec4 base = ng_in_dimensions(cell + k + ivec4(whole));
  // Rank of each axis by its offset (ties to the lower axis); corner m of
  // the path steps along the axes of rank >= NG_DIM - m.
  ivec4 rank = ivec4(0);
#if NG_DIM >= 2
  int xy = d0.x >= d0.y ? 1 : 0;
  rank.x += xy;
  rank.y += 1 - xy;
#endif
#if NG_DIM >= 3
  int xz = d0.x >= d0.z ? 1 : 0;
  int yz = d0.y >= d0.z ? 1 : 0;
  rank.x += xz;
  rank.y += yz;
  rank.z += 2 - xz - yz;
#endif
#if NG_DIM >= 4
  int xw = d0.x >= d0.w ? 1 : 0;
  int yw = d0.y >= d0.w ? 1 : 0;
  int zw = d0.z >= d0.w ? 1 : 0;
  rank.x += xw;
  rank.y += yw;
  rank.z += zw;
  rank.w += 3 - xw - yw - zw;
#endif
  NgSimplex sum;
  sum.v = 0.0;
  sum.g = vec4(0.0);
  ng_simplex_corner(sum, base, d0);
  for (int m = 1; m <= NG_DIM; ++m) {
    ivec4 e = ng_in_dimensions(ivec4(greaterThanEqual(rank, ivec4(NG_DIM - m))));
    ng_simplex_corner(sum, base + e, ng_in_dimensions(d0 - vec4(e) + float(m) * NG_SIMPLEX_G));
  }
  sum.v *= NG_SIMPLEX_SCALE;
  sum.g *= NG_SIMPLEX_SCALE;
  return sum;
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_simplex(cell, f).v; }
