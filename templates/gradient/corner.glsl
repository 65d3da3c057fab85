// Corner gradients (Olano 2005): every component +-1. Axis i is -1 when binary
// digit i+1 of v / M is 1 (ng_hash_top(v, i+1) odd). Axis i reads the same
// digit in every dimension, so a slice of n+1-dimensional noise at an integer
// coordinate is n-dimensional noise exactly.
// Needs: NG_DIM, ng_hash_top() from the hash.

// The gradient of hash value v; components past NG_DIM are 0. One division
// gives all the digits: floor(v 2^k / M) = floor(v 2^NG_DIM / M) >> (NG_DIM - k),
// so axis i reads bit NG_DIM - 1 - i of t = ng_hash_top(v, NG_DIM).
// The bit tested in place rather than shifted down first: one integer
// operation fewer per component on AMD GPUs (docs/gpu-cost.md). It stays a
// select of -1.0 and 1.0: written as a factor built from the bit's pattern,
// lavapipe's compiler blends the corners differently and the noise changes
// in the last bit (docs/splits.md, split table).
float ng_sign_of_bit(uint t, uint bit) { return (t & (1u << bit)) != 0u ? -1.0 : 1.0; }

// The gradient of t = ng_hash_top(v, NG_DIM), v's first NG_DIM digits.
vec4 ng_grad_vector_of_top(uint t) {
  vec4 g = vec4(ng_sign_of_bit(t, uint(NG_DIM - 1)), 0.0, 0.0, 0.0);
#if NG_DIM >= 2
  g.y = ng_sign_of_bit(t, uint(NG_DIM - 2));
#endif
#if NG_DIM >= 3
  g.z = ng_sign_of_bit(t, uint(NG_DIM - 3));
#endif
#if NG_DIM >= 4
  g.w = ng_sign_of_bit(t, 0u);
#endif
  return g;
}

vec4 ng_grad_vector(uint v) { return ng_grad_vector_of_top(ng_hash_top(v, uint(NG_DIM))); }
