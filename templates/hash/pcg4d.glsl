// pcg4d (Jarzynski & Olano, "Hash Functions for GPU Rendering", JCGT 9(3),
// 2020) on the four coordinates in every dimension (missing ones 0): four
// well-mixed words per cell. ng_hash4() returns all four (the cellular noise
// reads several per cell); ng_hash() the first, whose leading bits
// templates/hash/word.glsl (which follows this file) reads. Not nested (no
// factorization); the zero padding keeps the slice property in 1D-4D.
// The seed adds seed * K (one odd constant per axis), as for pcg.
// Needs: NG_SEED (a uint literal).

const uvec4 NG_PCG4D_SEED_STEP = uvec4(0x9E3779B1u, 0x85EBCA77u, 0xC2B2AE3Du, 0x27D4EB2Fu);

uvec4 ng_hash4(ivec4 q) {
  uvec4 v = uvec4(q) + NG_SEED * NG_PCG4D_SEED_STEP;
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  return v;
}

uint ng_hash(ivec4 q) { return ng_hash4(q).x; }
