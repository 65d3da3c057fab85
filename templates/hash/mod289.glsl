// The hash h(x) = (34x^2 + 10x) mod 289, the permutation polynomial of
// webgl-noise (Gustavson & McEwan, 2021 form), one level of the nested chain
// of templates/hash/nested.glsl (which follows this file).
// Exact in 32-bit integers: 34 * 577^2 < 2^24.

const uint NG_HASH_RANGE = 289u;

uint ng_hash_step(uint x) { return (34u * x * x + 10u * x) % NG_HASH_RANGE; }
