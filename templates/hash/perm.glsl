// Perlin's permutation hash (Perlin 2002, ImprovedNoise.java), x innermost:
// H = perm[perm[perm[X] + Y] + Z], so `improved` 3D reproduces his reference.
// A nonzero seed adds one outer lookup (docs/variants.md).
// Needs: NG_DIM, NG_SEED (a uint literal), NG_SEEDED (0 or 1), ng_table_perm().

const uint NG_HASH_RANGE_LOG2 = 8u;

uint ng_perm(uint i) { return ng_table_perm(i); }

// The seed's outer lookup (identity at seed 0); the table split folds it
// into its gradient tables.
uint ng_perm_seeded(uint v) {
#if NG_SEEDED
  return ng_perm(v + 1u + (NG_SEED - 1u) % 255u);
#else
  return v;
#endif
}

uint ng_hash(ivec4 q) {
  uvec4 u = uvec4(q);
  uint v = ng_perm(u.x);
#if NG_DIM >= 2
  v = ng_perm(v + u.y);
#endif
#if NG_DIM >= 3
  v = ng_perm(v + u.z);
#endif
#if NG_DIM >= 4
  v = ng_perm(v + u.w);
#endif
  return ng_perm_seeded(v);
}

// floor(v * 2^k / 256): the leading k of the 8 bits.
uint ng_hash_top(uint v, uint k) { return v >> (NG_HASH_RANGE_LOG2 - k); }

// Perlin's convention: table indices come from the low bits (h & 15).
uint ng_hash_index(uint v, uint k) { return v & ((1u << k) - 1u); }
