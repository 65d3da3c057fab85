// Olano's square-mod hash h(x) = x^2 mod 61, one level of the nested chain
// of templates/hash/nested.glsl (which follows this file).
// Exact in 32-bit integers: every operand stays below 122^2.

const uint NG_HASH_RANGE = 61u;

uint ng_hash_step(uint x) { return (x * x) % NG_HASH_RANGE; }
