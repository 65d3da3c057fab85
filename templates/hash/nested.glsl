// The chain every nested hash shares (design.md section 3): four levels with
// the highest dimension innermost, so that missing dimensions count as 0 and
// noise_n(p) == noise_{n+1}(p, 0) for every seed:
//   H = h(X + h(Y + h(Z + h(W + seed))))   (each coordinate reduced mod M)
// The hash's own template, included just before this one, supplies M and h.
// Needs: NG_HASH_RANGE (M, a uint constant) and ng_hash_step(x) (h for x in
// [0, 2M)), NG_SEED (a uint literal).

// Non-negative remainder. GLSL leaves % undefined for negative operands, so
// use truncating division (well defined in SPIR-V's OpSDiv) and fix the sign.
uint ng_reduce(int x) {
  int m = int(NG_HASH_RANGE);
  int r = x - (x / m) * m;
  return uint(r < 0 ? r + m : r);
}

uint ng_hash(ivec4 q) {
  uint v = NG_SEED % NG_HASH_RANGE;
  v = ng_hash_step(ng_reduce(q.w) + v);
  v = ng_hash_step(ng_reduce(q.z) + v);
  v = ng_hash_step(ng_reduce(q.y) + v);
  v = ng_hash_step(ng_reduce(q.x) + v);
  return v;
}

// One level of the chain, h(mod(q) + inner) with inner in [0, M): the
// factorized split computes the y offset h(Z + h(W + seed)) with it.
uint ng_hash_nest(int q, uint inner) { return ng_hash_step(ng_reduce(q) + inner); }

// floor(v * 2^k / M): the first k binary digits of v / M.
uint ng_hash_top(uint v, uint k) { return (v << k) / NG_HASH_RANGE; }

// Leading digits, not low bits (design.md section 3).
uint ng_hash_index(uint v, uint k) { return ng_hash_top(v, k); }
