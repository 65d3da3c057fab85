// Constant tables (Perlin's permutation, the sphere gradients) in a uniform
// buffer the host fills once per pipeline.
//
// Why not constant arrays: Mesa's lavapipe (22.3) copies a constant array
// into private memory at every dynamic index, which made 3D `improved` noise
// 40x slower than `modified` and the compile of 4D variants take minutes
// (measured in docs/architecture.md). A uniform buffer is the constant memory
// of every GPU; the `table` split, by contrast, reads textures.
// Declared only for variants that read a table (NG_USES_TABLES), so the
// library form of e.g. modified noise needs no binding at all.
// Needs: NG_USES_TABLES, NG_TABLES_SET, NG_TABLES_BINDING.

#if NG_USES_TABLES
layout(std140, set = NG_TABLES_SET, binding = NG_TABLES_BINDING) uniform NgTables {
  uvec4 perm[64];     // perm[i] is component i % 4 of entry i / 4
  vec4 sphere[256];   // the pinned sphere gradients of this dimension
} ng_tables;

uint ng_table_perm(uint i) { return ng_tables.perm[(i & 255u) >> 2u][i & 3u]; }

vec4 ng_table_sphere(uint i) { return ng_tables.sphere[i & 255u]; }
#endif
