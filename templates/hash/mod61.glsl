// Olano's square-mod hash h(x) = x^2 mod 61, nested with the highest
// dimension innermost, always over four levels so that missing dimensions
// count as 0 and noise_n(p) == noise_{n+1}(p, 0) for every seed:
//   H = h(X + h(Y + h(Z + h(W + seed))))   (each coordinate reduced mod 61)
// Exact in 32-bit integers: every operand stays below 122^2.
// Needs: NG_SEED (a uint literal).

const uint NG_HASH_RANGE = 61u;

// Non-negative remainder. GLSL leaves % undefined for negative operands, so
// use truncating division (well defined in SPIR-V's OpSDiv) and fix the sign.
uint ng_reduce(int x) {
  int r = x - (x / 61) * 61;
  return uint(r < 0 ? r + 61 : r);
}

uint ng_square_mod(uint x) { return (x * x) % NG_HASH_RANGE; }

uint ng_hash(ivec4 q) {
  uint v = NG_SEED % NG_HASH_RANGE;
  v = ng_square_mod(ng_reduce(q.w) + v);
  v = ng_square_mod(ng_reduce(q.z) + v);
  v = ng_square_mod(ng_reduce(q.y) + v);
  v = ng_square_mod(ng_reduce(q.x) + v);
  return v;
}

// One level of the chain, h(mod(q) + inner) with inner in [0, M): the
// factorized split computes the y offset h(Z + h(W + seed)) with it.
uint ng_hash_nest(int q, uint inner) { return ng_square_mod(ng_reduce(q) + inner); }

// floor(v * 2^k / 61): the first k binary digits of v / 61.
uint ng_hash_top(uint v, uint k) { return (v << k) / NG_HASH_RANGE; }

// Leading digits, not low bits (design.md section 3).
uint ng_hash_index(uint v, uint k) { return ng_hash_top(v, k); }
