// pcg3d (1D-3D, missing coordinates 0) and pcg4d (4D), Jarzynski & Olano,
// "Hash Functions for GPU Rendering", JCGT 9(3), 2020. Not nested: no
// factorization; the zero padding keeps the slice property for 1D-3D.
// templates/hash/word.glsl (which follows this file) reads its leading bits.
// The seed adds seed * K (one odd constant per axis), a translation by a
// pseudo-random far-away offset; seed 0 adds nothing.
// Needs: NG_DIM, NG_SEED (a uint literal).

const uvec4 NG_PCG_SEED_STEP = uvec4(0x9E3779B1u, 0x85EBCA77u, 0xC2B2AE3Du, 0x27D4EB2Fu);

#if NG_DIM <= 3

uint ng_hash(ivec4 q) {
  uvec3 v = uvec3(q.xyz) + NG_SEED * NG_PCG_SEED_STEP.xyz;
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v.x;
}
#else
uint ng_hash(ivec4 q) {
  uvec4 v = uvec4(q) + NG_SEED * NG_PCG_SEED_STEP;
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
  return v.x;
}
#endif
