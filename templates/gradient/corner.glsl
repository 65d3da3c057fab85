// Corner gradients (Olano 2005): every component +-1. Axis i is -1 when binary
// digit i+1 of v / M is 1 (ng_hash_top(v, i+1) odd). Axis i reads the same
// digit in every dimension, so a slice of n+1-dimensional noise at an integer
// coordinate is n-dimensional noise exactly.
// Needs: NG_DIM, ng_hash_top() from the hash.

float ng_signed(uint digit, float x) { return (digit & 1u) != 0u ? -x : x; }

float ng_grad(uint v, vec4 f) {
  float r = ng_signed(ng_hash_top(v, 1u), f.x);
#if NG_DIM >= 2
  r += ng_signed(ng_hash_top(v, 2u), f.y);
#endif
#if NG_DIM >= 3
  r += ng_signed(ng_hash_top(v, 3u), f.z);
#endif
#if NG_DIM >= 4
  r += ng_signed(ng_hash_top(v, 4u), f.w);
#endif
  return r;
}
