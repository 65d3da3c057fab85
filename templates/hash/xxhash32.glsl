// xxhash32 (Collet's XXH32) of one 16-byte stripe: the four coordinates
// (missing ones 0) as little-endian words, seeded with NG_SEED; on the Pareto
// frontier of Jarzynski & Olano, "Hash Functions for GPU Rendering", JCGT
// 9(3), 2020. Four lane rounds, their merge, the length (16), the avalanche.
// Not nested (no factorization); the zero padding keeps the slice property.
// templates/hash/word.glsl (which follows this file) reads its leading bits.
// Needs: NG_SEED (a uint literal).

const uint NG_XXH_PRIME1 = 0x9E3779B1u;
const uint NG_XXH_PRIME2 = 0x85EBCA77u;
const uint NG_XXH_PRIME3 = 0xC2B2AE3Du;

uint ng_xxh_rotl(uint x, uint r) { return (x << r) | (x >> (32u - r)); }

uint ng_xxh_round(uint accumulator, uint word) {
  return ng_xxh_rotl(accumulator + word * NG_XXH_PRIME2, 13u) * NG_XXH_PRIME1;
}

uint ng_hash(ivec4 q) {
  uvec4 w = uvec4(q);
  uint v1 = ng_xxh_round(NG_SEED + NG_XXH_PRIME1 + NG_XXH_PRIME2, w.x);
  uint v2 = ng_xxh_round(NG_SEED + NG_XXH_PRIME2, w.y);
  uint v3 = ng_xxh_round(NG_SEED, w.z);
  uint v4 = ng_xxh_round(NG_SEED - NG_XXH_PRIME1, w.w);
  uint h = ng_xxh_rotl(v1, 1u) + ng_xxh_rotl(v2, 7u) + ng_xxh_rotl(v3, 12u) + ng_xxh_rotl(v4, 18u);
  h += 16u;
  h ^= h >> 15u;
  h *= NG_XXH_PRIME2;
  h ^= h >> 13u;
  h *= NG_XXH_PRIME3;
  h ^= h >> 16u;
  return h;
}
