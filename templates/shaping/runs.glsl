// Shaped gradient noise along rows (templates/main/render_shaped_runs.comp):
// each octave of the fractal sum is an axis-aligned lattice too, so
// render.comp's row coefficients apply to it. Along a row through a cell only
// x varies and the noise there is lerp(fade(fx), ax fx + a0, bx (fx - 1) + b0)
// (lattice.glsl). Its gradient across the row (d/dy, d/dz, d/dw) is a row of
// the same form: the blends over y, z, w have constant weights along the row,
// and differentiating a blend a + v (b - a) along its axis adds v' (b - a),
// a row as well. d/dx is the row polynomial's own derivative.
// A row is built from the cell's two x faces (ng_face): the next cell along
// x shares one, and a nested hash's inner levels (y, z, w) are hashed once per
// octave and run (ng_inner).
// Octave k's position is fractal.glsl's: with an integer lacunarity L the
// cell is (L^k C mod m + floor(L^k F)) mod m and the fraction fract(L^k F)
// (one product, exact for a power-of-two L; the generator uses this form only
// while L^k stays at or below 2^24, so floor(L^k F) is an exact integer), then
// the octave shift, k * NG_OCTAVE_SHIFT, its whole cells to the cell and its
// part to the fraction. Frequency L^k and the gains step as in fractal.glsl's
// loop (frequency *= L). Pixels share an octave's row while the octave's
// whole cells along x stay the same.
// Needs: NG_DIM, NG_DERIVATIVES, NG_FRACTAL_*, NG_OCTAVES, NG_LACUNARITY,
// NG_LACUNARITY_INT, NG_GAIN, NG_FRACTAL_NORM, NG_CELL_MODULUS,
// NG_OCTAVE_SHIFT, NG_PERIODIC, NG_RUN_NESTED (then ng_hash_nest,
// NG_HASH_RANGE, NG_SEED), ng_periodic, ng_periodic_corner, ng_hash,
// ng_grad_vector, ng_dot, ng_fade, ng_fade_derivative, ng_lerp, ng_cell_mod
// (fractals).

#if defined(NG_FRACTAL_NONE)
#define NG_RUN_OCTAVES 1
#define NG_RUN_SHIFT vec4(0.0)
#define NG_RUN_MODULUS ivec4(0)
#define NG_RUN_GAIN 1.0
#define NG_RUN_LACUNARITY 1.0
#else
#define NG_RUN_OCTAVES NG_OCTAVES
#define NG_RUN_SHIFT NG_OCTAVE_SHIFT
#define NG_RUN_MODULUS NG_CELL_MODULUS
#define NG_RUN_GAIN NG_GAIN
#define NG_RUN_LACUNARITY NG_LACUNARITY
#endif

// A row's value coefficients and, with derivatives, the rows of d/dy, d/dz,
// d/dw (those past NG_DIM stay 0).
struct NgRow {
  vec4 v;
#if NG_DERIVATIVES
  vec4 dy, dz, dw;
#endif
};

// One x face of a cell: its corners at x offset `side`, blended over y, z,
// w. A corner term is g.x fx + (the rest of g . (f - c)), so a face is two
// numbers (g.x and the rest, blended), and a cell's row is (face 0, face 1):
// lattice.glsl's ng_row_pair split in halves. Face 1 of cell X is face 0 of
// cell X + 1, so a row moving along x sets up one new face per cell.
struct NgFace {
  vec2 v;
#if NG_DERIVATIVES
  vec2 dy, dz, dw;
#endif
};

// A nested hash's chain (hash/nested.glsl) with the highest dimension
// innermost, h(X + h(Y + h(Z + h(W + seed)))), leaves x to the last level:
// along a row the inner part of each y, z, w corner is the same for every
// cell of an octave, so it is hashed once per octave and run
// (NG_RUN_NESTED, from the registry's `nested`). Corner c = y + 2 z + 4 w's
// inner hash is component c % 4 of lo (c < 4) or hi.
#if NG_RUN_NESTED && defined(NG_HASH_MOD61)
// mod61's chain runs in float (hash/mod61.glsl): its inner levels stay
// whole floats, with no conversion per level.
#define NG_INNER_T float
#define NG_INNER_VEC vec4
NG_INNER_T ng_run_nest(int q, NG_INNER_T inner) {
  return ng_square_mod_exact(ng_reduce_exact(q) + inner);
}
NG_INNER_T ng_run_seed() { return float(NG_SEED % NG_HASH_RANGE); }
#else
#define NG_INNER_T uint
#define NG_INNER_VEC uvec4
#if NG_RUN_NESTED
NG_INNER_T ng_run_nest(int q, NG_INNER_T inner) { return ng_hash_nest(q, inner); }
NG_INNER_T ng_run_seed() { return NG_SEED % NG_HASH_RANGE; }
#endif
#endif

struct NgInner {
  NG_INNER_VEC lo, hi;
};

#if NG_RUN_NESTED && defined(NG_HASH_MOD61)
// mod61's levels read each coordinate as its residue mod 61 (a whole float,
// 0 to 61: the residue plus an inner hash stays below 122, as
// ng_square_mod_exact needs), so a cell's residues are reduced once and a
// corner adds its offsets; a periodic corner is below the period, at most
// 61 for mod61, and is its own residue.
struct NgResidues {
  vec4 base;
};

NgResidues ng_residues(ivec4 cell) {
#if NG_PERIODIC
  return NgResidues(vec4(0.0));
#else
  return NgResidues(vec4(ng_reduce_exact(cell.x), ng_reduce_exact(cell.y),
                         ng_reduce_exact(cell.z), ng_reduce_exact(cell.w)));
#endif
}

NG_INNER_T ng_inner_of(ivec4 cell, NgResidues r, ivec4 c) {
#if NG_PERIODIC
  vec4 q = vec4(ng_periodic_corner(cell, c));
#else
  vec4 q = r.base + vec4(c);
#endif
  NG_INNER_T v = ng_run_seed();
  v = ng_square_mod_exact(q.w + v);
  v = ng_square_mod_exact(q.z + v);
  return ng_square_mod_exact(q.y + v);
}
#elif NG_RUN_NESTED
struct NgResidues {
  int unused;
};

NgResidues ng_residues(ivec4 cell) { return NgResidues(0); }

NG_INNER_T ng_inner_of(ivec4 cell, NgResidues r, ivec4 c) {
  ivec4 q = ng_periodic_corner(cell, c);
  NG_INNER_T v = ng_run_seed();
  v = ng_run_nest(q.w, v);
  v = ng_run_nest(q.z, v);
  return ng_run_nest(q.y, v);
}
#endif

// The inner hashes of a reduced cell's y, z, w corners (zeros without
// NG_RUN_NESTED: the corners are then hashed whole).
NgInner ng_inner(ivec4 cell) {
  NgInner r;
  r.lo = NG_INNER_VEC(0);
  r.hi = NG_INNER_VEC(0);
#if NG_RUN_NESTED
  NgResidues residues = ng_residues(cell);
  r.lo.x = ng_inner_of(cell, residues, ivec4(0, 0, 0, 0));
#if NG_DIM >= 2
  r.lo.y = ng_inner_of(cell, residues, ivec4(0, 1, 0, 0));
#endif
#if NG_DIM >= 3
  r.lo.z = ng_inner_of(cell, residues, ivec4(0, 0, 1, 0));
  r.lo.w = ng_inner_of(cell, residues, ivec4(0, 1, 1, 0));
#endif
#if NG_DIM >= 4
  r.hi.x = ng_inner_of(cell, residues, ivec4(0, 0, 0, 1));
  r.hi.y = ng_inner_of(cell, residues, ivec4(0, 1, 0, 1));
  r.hi.z = ng_inner_of(cell, residues, ivec4(0, 0, 1, 1));
  r.hi.w = ng_inner_of(cell, residues, ivec4(0, 1, 1, 1));
#endif
#endif
  return r;
}

// A face's x as its corners' hashes take it. A mod61 chain's last level
// reads the x coordinate only as its residue mod 61 (ng_reduce_exact): a
// whole float from 0 to 61 (61 hashes as 0; the residue plus an inner hash
// stays below 122, as ng_square_mod_top needs). The run path steps residues
// along x (ng_octave_face_x in templates/main/render_shaped_runs.comp)
// instead of reducing every face's cell: ng_reduce_exact costs about 13
// instructions a face on lavapipe. Other hashes take the reduced cell and the
// face's side.
#if NG_RUN_NESTED && defined(NG_HASH_MOD61)
#define NG_RUN_RESIDUE_X 1
struct NgFaceX {
  float residue;
};
#else
#define NG_RUN_RESIDUE_X 0
struct NgFaceX {
  ivec4 cell;
  int side;
};
#endif

// Face `side` of a reduced cell.
NgFaceX ng_face_x(ivec4 cell, int side) {
#if NG_RUN_RESIDUE_X
  int x = ng_periodic_corner(cell, ivec4(side, 0, 0, 0)).x;
#if NG_PERIODIC
  // The periodic corner is below the period, which is at most 61 for mod61.
  return NgFaceX(float(x));
#else
  return NgFaceX(ng_reduce_exact(x));
#endif
#else
  return NgFaceX(cell, side);
#endif
}

#if !NG_RUN_RESIDUE_X
// Corner c = (0, y, z, w) of a face: the lattice point, reduced.
ivec4 ng_face_corner_of(NgFaceX x, ivec4 c) {
  return ng_periodic_corner(x.cell, ivec4(x.side, c.yzw));
}
#endif

#if defined(NG_GRADIENT_CORNER)
// The first NG_DIM digits of corner c's hash (ng_grad_vector_of_top's t):
// axis i is -1 where bit NG_DIM - 1 - i is set. A mod61 chain's last level
// gives them directly (ng_square_mod_top). c is (0, y, z, w).
uint ng_corner_top(NgFaceX x, ivec4 c, NG_INNER_T inner) {
#if NG_RUN_RESIDUE_X
  return ng_square_mod_top(x.residue + inner, uint(NG_DIM));
#elif NG_RUN_NESTED
  return ng_hash_top(ng_run_nest(ng_face_corner_of(x, c).x, inner), uint(NG_DIM));
#else
  return ng_hash_top(ng_hash(ng_face_corner_of(x, c)), uint(NG_DIM));
#endif
}
#endif

// Corner c = (0, y, z, w) of a face (f relative to the cell's origin: the
// face's side does not enter its terms, ng_face's split); `inner` its y, z, w
// corner's inner hash.
NgFace ng_face_corner(NgFaceX x, ivec4 c, vec4 f, NG_INNER_T inner) {
#if defined(NG_GRADIENT_CORNER)
  // The corner gradient reads only the hash's first digits.
  vec4 g = ng_grad_vector_of_top(ng_corner_top(x, c, inner));
#else
#if NG_RUN_RESIDUE_X
  // Through int: see hash/mod61.glsl (its chain gives whole floats).
  uint h = uint(int(ng_square_mod_exact(x.residue + inner)));
#elif NG_RUN_NESTED
  uint h = ng_run_nest(ng_face_corner_of(x, c).x, inner);
#else
  uint h = ng_hash(ng_face_corner_of(x, c));
#endif
  vec4 g = ng_grad_vector(h);
#endif
  NgFace r;
  r.v = vec2(g.x, ng_dot(g * vec4(0.0, 1.0, 1.0, 1.0), f - vec4(c)));
#if NG_DERIVATIVES
  r.dy = vec2(0.0, g.y);
  r.dz = vec2(0.0, g.z);
  r.dw = vec2(0.0, g.w);
#endif
  return r;
}

// a + u (b - a) along `axis` (1 y, 2 z, 3 w; a constant at every call).
NgFace ng_face_blend(NgFace a, NgFace b, float u, float du, int axis) {
  NgFace r;
  r.v = a.v + u * (b.v - a.v);
#if NG_DERIVATIVES
  r.dy = a.dy + u * (b.dy - a.dy);
  r.dz = a.dz + u * (b.dz - a.dz);
  r.dw = a.dw + u * (b.dw - a.dw);
  vec2 across = du * (b.v - a.v);
  if (axis == 1) {
    r.dy += across;
  } else if (axis == 2) {
    r.dz += across;
  } else {
    r.dw += across;
  }
#endif
  return r;
}

#if defined(NG_GRADIENT_CORNER) && !NG_DERIVATIVES
// Corner gradients without derivatives: a face is linear in its corners'
// gradients, with weights that stay the same along the row (the y, z, w
// blend weights, and those times the corner's offsets), and each gradient
// component is +-1. So a face is a sum of those weights, each with the sign
// of a hash digit put in by flipping its sign bit: no gradient vector, no
// products and no blends per face (the weights fold to once per octave and
// run). The sums round differently from the blends, within the tolerances.

// w with axis `axis`'s sign from digits t: -w where the axis's bit is set.
float ng_signed(float w, uint t, int axis) {
  uint bit = uint(NG_DIM - 1 - axis);
  return uintBitsToFloat(floatBitsToUint(w) ^ ((t << (31u - bit)) & 0x80000000u));
}

// Corner c = (0, y, z, w)'s share of a face: its weight times g.x, and
// times g . (f - c) over y, z, w; u the fades of f.
vec2 ng_face_share(NgFaceX x, ivec4 c, vec4 f, vec4 u, NG_INNER_T inner) {
  uint t = ng_corner_top(x, c, inner);
  vec4 d = f - vec4(c);
  // c is a constant at every call: the weights' selects fold away.
  vec4 weight = mix(vec4(1.0) - u, u, equal(c, ivec4(1)));
  float w = weight.y * weight.z * weight.w;
  vec2 share = vec2(ng_signed(w, t, 0), 0.0);
#if NG_DIM >= 2
  share.y = ng_signed(w * d.y, t, 1);
#endif
#if NG_DIM >= 3
  share.y += ng_signed(w * d.z, t, 2);
#endif
#if NG_DIM >= 4
  share.y += ng_signed(w * d.w, t, 3);
#endif
  return share;
}

NgFace ng_face(NgFaceX x, vec4 f, NgInner inner) {
  // Fades past NG_DIM stay 0: weight 1 - 0 on those axes.
  vec4 u = vec4(0.0);
#if NG_DIM >= 2
  u.y = ng_fade(f.y);
#endif
#if NG_DIM >= 3
  u.z = ng_fade(f.z);
#endif
#if NG_DIM >= 4
  u.w = ng_fade(f.w);
#endif
  NgFace r;
  r.v = ng_face_share(x, ivec4(0, 0, 0, 0), f, u, inner.lo.x);
#if NG_DIM >= 2
  r.v += ng_face_share(x, ivec4(0, 1, 0, 0), f, u, inner.lo.y);
#endif
#if NG_DIM >= 3
  r.v += ng_face_share(x, ivec4(0, 0, 1, 0), f, u, inner.lo.z);
  r.v += ng_face_share(x, ivec4(0, 1, 1, 0), f, u, inner.lo.w);
#endif
#if NG_DIM >= 4
  r.v += ng_face_share(x, ivec4(0, 0, 0, 1), f, u, inner.hi.x);
  r.v += ng_face_share(x, ivec4(0, 1, 0, 1), f, u, inner.hi.y);
  r.v += ng_face_share(x, ivec4(0, 0, 1, 1), f, u, inner.hi.z);
  r.v += ng_face_share(x, ivec4(0, 1, 1, 1), f, u, inner.hi.w);
#endif
  return r;
}
#else
// A face: its corners blended over y, then z, then w, as noise/noise<N>.glsl
// blends.
NgFace ng_face(NgFaceX x, vec4 f, NgInner inner) {
#if NG_DIM == 1
  return ng_face_corner(x, ivec4(0, 0, 0, 0), f, inner.lo.x);
#else
  float v = ng_fade(f.y);
  float dv = ng_fade_derivative(f.y);
  NgFace r = ng_face_blend(ng_face_corner(x, ivec4(0, 0, 0, 0), f, inner.lo.x),
                           ng_face_corner(x, ivec4(0, 1, 0, 0), f, inner.lo.y), v, dv, 1);
#if NG_DIM >= 3
  float w = ng_fade(f.z);
  float dw = ng_fade_derivative(f.z);
  NgFace z1 = ng_face_blend(ng_face_corner(x, ivec4(0, 0, 1, 0), f, inner.lo.z),
                            ng_face_corner(x, ivec4(0, 1, 1, 0), f, inner.lo.w), v, dv, 1);
  r = ng_face_blend(r, z1, w, dw, 2);
#endif
#if NG_DIM == 4
  NgFace w10 = ng_face_blend(ng_face_corner(x, ivec4(0, 0, 0, 1), f, inner.hi.x),
                             ng_face_corner(x, ivec4(0, 1, 0, 1), f, inner.hi.y), v, dv, 1);
  NgFace w11 = ng_face_blend(ng_face_corner(x, ivec4(0, 0, 1, 1), f, inner.hi.z),
                             ng_face_corner(x, ivec4(0, 1, 1, 1), f, inner.hi.w), v, dv, 1);
  r = ng_face_blend(r, ng_face_blend(w10, w11, w, dw, 2), ng_fade(f.w), ng_fade_derivative(f.w),
                    3);
#endif
  return r;
#endif
}
#endif

// A cell's rows from its two faces.
NgRow ng_row_of(NgFace low, NgFace high) {
  NgRow r;
  r.v = vec4(low.v, high.v);
#if NG_DERIVATIVES
  r.dy = vec4(low.dy, high.dy);
  r.dz = vec4(low.dz, high.dz);
  r.dw = vec4(low.dw, high.dw);
#endif
  return r;
}

// Octave k's fraction on one axis, and the whole cells it adds: `whole`, the
// floor of the scaled coordinate, and `carry`, the octave shift's carry.
// frequency is L^k, shift k times the octave shift.
float ng_octave_frac(int k, int c0, float f0, float frequency, float shift, out float whole,
                     out float carry) {
#if NG_LACUNARITY_INT
  float t = f0 * frequency;
#else
  float t = (float(c0) + f0) * frequency;
#endif
  whole = floor(t);
  float s = (t - whole) + (shift - floor(shift));
  carry = floor(s);
  // Octave 0 is the sample itself (exactly so for a non-integer L too).
  whole = k == 0 ? 0.0 : whole;
  carry = k == 0 ? 0.0 : carry;
  return k == 0 ? f0 : s - carry;
}

// With a power-of-two lacunarity (or none), L^k x is exact in float and its
// fraction is fract(L^k F), so along a row the octave's fraction and whole
// cells follow from the row's x alone: the inner loop skips the octave-0 cell.
#if defined(NG_FRACTAL_NONE)
#define NG_RUN_SCALED_X 1
#elif NG_LACUNARITY_INT > 0 && (NG_LACUNARITY_INT & (NG_LACUNARITY_INT - 1)) == 0
#define NG_RUN_SCALED_X 1
#else
#define NG_RUN_SCALED_X 0
#endif

// Octave k's fraction at x (L^k x, shifted; the same value as
// ng_octave_frac's there), and `key`, its whole cells along x.
float ng_octave_x(float x, float frequency, float shift, out float key) {
  float t = x * frequency;
  float whole = floor(t);
  float s = (t - whole) + (shift - floor(shift));
  float carry = floor(s);
  key = whole + carry;
  return s - carry;
}

// Octave k's cell on one axis (m: the axis's cell modulus, 0 for none;
// power: L^k mod m, or L^k wrapping around when m is 0, ng_next_power()).
int ng_octave_cell(int k, int c0, float whole, float carry, float shift, int m, int power) {
#if defined(NG_FRACTAL_NONE)
  return c0;
#else
  int c = ng_cell_mod(c0, m);
#if NG_LACUNARITY_INT
  // m is a constant at every call: one branch folds away. c, power < m <=
  // 65536, so the product fits 32 unsigned bits.
  if (m == 0) {
    c = c * power + int(whole);
  } else {
    c = ng_cell_mod(int((uint(c) * uint(power)) % uint(m)) + int(whole), m);
  }
#else
  c = k == 0 ? c : int(whole);
#endif
  return c + int(carry) + int(floor(shift));
#endif
}

// L^(k+1) from L^k, as ng_octave_cell takes it.
int ng_next_power(int power, int m) {
#if NG_LACUNARITY_INT
  if (m == 0) return power * NG_LACUNARITY_INT;
  return int((uint(power) * uint(NG_LACUNARITY_INT)) % uint(m));
#else
  return power;
#endif
}

ivec4 ng_next_power(ivec4 power) {
  return ivec4(ng_next_power(power.x, NG_RUN_MODULUS.x), ng_next_power(power.y, NG_RUN_MODULUS.y),
               ng_next_power(power.z, NG_RUN_MODULUS.z), ng_next_power(power.w, NG_RUN_MODULUS.w));
}

// Octave k's cell and fraction around the sample cell0 + f0 on every axis
// (power: ng_next_power's L^k per axis).
void ng_octave_cell_of(int k, ivec4 cell0, vec4 f0, float frequency, vec4 shift, ivec4 power,
                       out ivec4 ck, out vec4 fk) {
  ck = ivec4(0);
  fk = vec4(0.0);
  float whole, carry;
  fk.x = ng_octave_frac(k, cell0.x, f0.x, frequency, shift.x, whole, carry);
  ck.x = ng_octave_cell(k, cell0.x, whole, carry, shift.x, NG_RUN_MODULUS.x, power.x);
#if NG_DIM >= 2
  fk.y = ng_octave_frac(k, cell0.y, f0.y, frequency, shift.y, whole, carry);
  ck.y = ng_octave_cell(k, cell0.y, whole, carry, shift.y, NG_RUN_MODULUS.y, power.y);
#endif
#if NG_DIM >= 3
  fk.z = ng_octave_frac(k, cell0.z, f0.z, frequency, shift.z, whole, carry);
  ck.z = ng_octave_cell(k, cell0.z, whole, carry, shift.z, NG_RUN_MODULUS.z, power.z);
#endif
#if NG_DIM >= 4
  fk.w = ng_octave_frac(k, cell0.w, f0.w, frequency, shift.w, whole, carry);
  ck.w = ng_octave_cell(k, cell0.w, whole, carry, shift.w, NG_RUN_MODULUS.w, power.w);
#endif
}

float ng_row_at(vec4 row, float u, float fx) {
  return ng_lerp(u, row.x * fx + row.y, row.z * (fx - 1.0) + row.w);
}

// One octave's term at fraction fx along its row, as fractal.glsl weighs it
// (|n| for turbulence, (1 - |n|)^2 for ridged), and the term's gradient
// (zero without NG_DERIVATIVES).
float ng_octave_term(NgRow row, float fx, out vec4 slope) {
  vec4 r = row.v;
  float u = ng_fade(fx);
  float a = r.x * fx + r.y;
  float b = r.z * (fx - 1.0) + r.w;
  float n = ng_lerp(u, a, b);
  slope = vec4(0.0);
#if NG_DERIVATIVES
  slope.x = ng_lerp(u, r.x, r.z) + ng_fade_derivative(fx) * (b - a);
#if NG_DIM >= 2
  slope.y = ng_row_at(row.dy, u, fx);
#endif
#if NG_DIM >= 3
  slope.z = ng_row_at(row.dz, u, fx);
#endif
#if NG_DIM >= 4
  slope.w = ng_row_at(row.dw, u, fx);
#endif
#endif
  float value = n;
#if defined(NG_FRACTAL_TURBULENCE) || defined(NG_FRACTAL_RIDGED)
  float negative = n < 0.0 ? -1.0 : 1.0;
#endif
#if defined(NG_FRACTAL_TURBULENCE)
  value = abs(n);
  slope *= negative;
#elif defined(NG_FRACTAL_RIDGED)
  float ridge = 1.0 - min(abs(n), 1.0);
  value = ridge * ridge;
  slope *= abs(n) < 1.0 ? -2.0 * ridge * negative : 0.0;
#endif
  return value;
}

#if NG_RUN_SCALED_X
// ng_octave_x for four pixels.
vec4 ng_octave_x4(vec4 x, float frequency, float shift, out vec4 key) {
  return vec4(ng_octave_x(x.x, frequency, shift, key.x), ng_octave_x(x.y, frequency, shift, key.y),
              ng_octave_x(x.z, frequency, shift, key.z), ng_octave_x(x.w, frequency, shift, key.w));
}
#endif

vec4 ng_fade4(vec4 t) { return vec4(ng_fade(t.x), ng_fade(t.y), ng_fade(t.z), ng_fade(t.w)); }

vec4 ng_fade_derivative4(vec4 t) {
  return vec4(ng_fade_derivative(t.x), ng_fade_derivative(t.y), ng_fade_derivative(t.z),
              ng_fade_derivative(t.w));
}

// ng_row_at for four pixels of one cell.
vec4 ng_row_at4(vec4 row, vec4 u, vec4 fx) {
  vec4 a = row.x * fx + row.y;
  vec4 b = row.z * (fx - 1.0) + row.w;
  return a + u * (b - a);
}

// Four pixels' octave noise n and its gradient s (the rows' values; the
// fractal's weighting comes after, ng_add_terms4). Those whose key is the
// cell's take the cell's row; the others keep theirs.
void ng_cell_pass4(NgRow row, float cellKey, vec4 key, vec4 fx, vec4 u, vec4 du, inout vec4 n,
                   inout vec4 sx, inout vec4 sy, inout vec4 sz, inout vec4 sw) {
  bvec4 inside = equal(key, vec4(cellKey));
  vec4 r = row.v;
  vec4 a = r.x * fx + r.y;
  vec4 b = r.z * (fx - 1.0) + r.w;
  n = mix(n, a + u * (b - a), inside);
#if NG_DERIVATIVES
  sx = mix(sx, (r.x + u * (r.z - r.x)) + du * (b - a), inside);
#if NG_DIM >= 2
  sy = mix(sy, ng_row_at4(row.dy, u, fx), inside);
#endif
#if NG_DIM >= 3
  sz = mix(sz, ng_row_at4(row.dz, u, fx), inside);
#endif
#if NG_DIM >= 4
  sw = mix(sw, ng_row_at4(row.dw, u, fx), inside);
#endif
#endif
}

// Four pixels' octave terms, weighted as ng_octave_term weighs one, added to
// their sums (value times amplitude, gradient times slopeWeight).
void ng_add_terms4(vec4 n, vec4 sx, vec4 sy, vec4 sz, vec4 sw, float amplitude,
                   float slopeWeight, inout vec4 sum, inout vec4 dx, inout vec4 dy, inout vec4 dz,
                   inout vec4 dw) {
  vec4 value = n;
  vec4 scale = vec4(1.0);
#if defined(NG_FRACTAL_TURBULENCE) || defined(NG_FRACTAL_RIDGED)
  vec4 negative = mix(vec4(1.0), vec4(-1.0), lessThan(n, vec4(0.0)));
#endif
#if defined(NG_FRACTAL_TURBULENCE)
  value = abs(n);
  scale = negative;
#elif defined(NG_FRACTAL_RIDGED)
  vec4 ridge = 1.0 - min(abs(n), vec4(1.0));
  value = ridge * ridge;
  scale = mix(vec4(0.0), -2.0 * ridge * negative, lessThan(abs(n), vec4(1.0)));
#endif
  sum += amplitude * value;
#if NG_DERIVATIVES
  dx += slopeWeight * (sx * scale);
#if NG_DIM >= 2
  dy += slopeWeight * (sy * scale);
#endif
#if NG_DIM >= 3
  dz += slopeWeight * (sz * scale);
#endif
#if NG_DIM >= 4
  dw += slopeWeight * (sw * scale);
#endif
#endif
}

// The sums' divisor: the sum of the gains (fractal.glsl's normalization).
#if defined(NG_FRACTAL_NONE)
#define NG_RUN_NORM 1.0
#else
#define NG_RUN_NORM NG_FRACTAL_NORM
#endif
