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
// shaped.glsl reads it; ng_noise_lattice's caller drops it). It is split
// into locating the point, hashing the corners and summing the kernels, so
// templates/simplex/render.comp can locate a run's simplices and hash each
// corner once for the whole run (ng_simplex_step, ng_simplex_offset).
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

// Where a point lies: its simplex's first corner, the ranks of the axes
// (which order the path to the other corners) and the offset from the first
// corner. Two points with the same base and ranks share their corners.
struct NgSimplexPoint {
  ivec4 base;
  ivec4 rank;
  vec4 d0;
};

// The gradients of the simplex's NG_DIM + 1 corners, and the offsets
// o_m = m G - e_m from the first corner's offset d0 to corner m's.
struct NgSimplexCorners {
  vec4 g0, g1, g2, g3, g4;
  vec4 o1, o2, o3, o4;
};

int ng_cell_sum(ivec4 cell) {
  cell = ng_in_dimensions(cell);
  return cell.x + cell.y + cell.z + cell.w;
}

// The point cell + f, given F sum(cell) = whole + a.
NgSimplexPoint ng_simplex_locate_skewed(ivec4 cell, vec4 f, int whole, float a) {
  cell = ng_in_dimensions(cell);
  f = ng_in_dimensions(f);
  float t = a + NG_SIMPLEX_F * (((f.x + f.y) + f.z) + f.w);
  ivec4 k = ng_in_dimensions(ivec4(floor(f + t)));
  int kSum = k.x + k.y + k.z + k.w;
  NgSimplexPoint s;
  s.d0 = ng_in_dimensions(f - vec4(k) + NG_SIMPLEX_G * float(kSum) +
                          a * (1.0 - float(NG_DIM) * NG_SIMPLEX_G));
  s.base = ng_in_dimensions(cell + k + ivec4(whole));
  vec4 d0 = s.d0;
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
  s.rank = rank;
  return s;
}

NgSimplexPoint ng_simplex_locate(ivec4 cell, vec4 f) {
  int whole;
  float a;
  ng_skew_cell(ng_cell_sum(cell), whole, a);
  return ng_simplex_locate_skewed(cell, f, whole, a);
}

// Corner m's step from the first corner.
ivec4 ng_simplex_step(NgSimplexPoint s, int m) {
  return ng_in_dimensions(ivec4(greaterThanEqual(s.rank, ivec4(NG_DIM - m))));
}

vec4 ng_simplex_gradient(NgSimplexPoint s, int m) {
  return ng_grad_vector(ng_simplex_hash(s.base + ng_simplex_step(s, m)));
}

vec4 ng_simplex_offset(NgSimplexPoint s, int m) {
  return ng_in_dimensions(float(m) * NG_SIMPLEX_G - vec4(ng_simplex_step(s, m)));
}

NgSimplexCorners ng_simplex_corners(NgSimplexPoint s) {
  NgSimplexCorners c;
  c.g0 = ng_grad_vector(ng_simplex_hash(s.base));
  c.g1 = ng_simplex_gradient(s, 1);
  c.o1 = ng_simplex_offset(s, 1);
  c.g2 = c.g3 = c.g4 = vec4(0.0);
  c.o2 = c.o3 = c.o4 = vec4(0.0);
#if NG_DIM >= 2
  c.g2 = ng_simplex_gradient(s, 2);
  c.o2 = ng_simplex_offset(s, 2);
#endif
#if NG_DIM >= 3
  c.g3 = ng_simplex_gradient(s, 3);
  c.o3 = ng_simplex_offset(s, 3);
#endif
#if NG_DIM >= 4
  c.g4 = ng_simplex_gradient(s, 4);
  c.o4 = ng_simplex_offset(s, 4);
#endif
  return c;
}

// One corner's kernel: t = max(r^2 - |d|^2, 0) adds t^4 (g . d) to the value
// and t^4 g - 8 t^3 (g . d) d to the gradient.
void ng_simplex_kernel(inout NgSimplex sum, vec4 g, vec4 d) {
  float t = max(NG_SIMPLEX_R2 - ng_dot(d, d), 0.0);
  float gd = ng_dot(g, d);
  float t2 = t * t;
  sum.v += t2 * t2 * gd;
  sum.g += t2 * t2 * g - (8.0 * t2 * t * gd) * d;
}


NgSimplex ng_simplex_sum(NgSimplexPoint s, NgSimplexCorners c) {
  NgSimplex sum;
  sum.v = 0.0;
  sum.g = vec4(0.0);
  // Corner m's kernel at offset d0 + o_m = d0 - e_m + m G.
  ng_simplex_kernel(sum, c.g0, s.d0);
  ng_simplex_kernel(sum, c.g1, s.d0 + c.o1);
#if NG_DIM >= 2
  ng_simplex_kernel(sum, c.g2, s.d0 + c.o2);
#endif
#if NG_DIM >= 3
  ng_simplex_kernel(sum, c.g3, s.d0 + c.o3);
#endif
#if NG_DIM >= 4
  ng_simplex_kernel(sum, c.g4, s.d0 + c.o4);
#endif
  sum.v *= NG_SIMPLEX_SCALE;
  sum.g *= NG_SIMPLEX_SCALE;
  return sum;
}

NgSimplex ng_simplex(ivec4 cell, vec4 f) {
  NgSimplexPoint s = ng_simplex_locate(cell, f);
  return ng_simplex_sum(s, ng_simplex_corners(s));
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_simplex(cell, f).v; }
