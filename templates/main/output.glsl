// The output buffer of the run shaders (binding 0) and how a run's values
// reach it: a vec4 at a time, at float 4 * quad. lavapipe (Mesa 22.3) stores
// a buffer one lane and one component at a time, each behind a bounds test,
// so every float costs a store of its own; with NG_WIDE_STORES (noisegen's
// renderer on a device with shaderInt64) two floats leave as one 64-bit
// integer, their bits unchanged: half the stores, the same bytes. And since
// each store is a loop over the lanes whose set-up (the lane's mask and the
// buffer's bounds) is paid per store, two quads leave as one u64vec4 where
// they are neighbours from an even quad on (ng_store_quad_pair): a run of 16
// values is two stores (ng_store_run16; docs/performance.md, "Stores: a run
// in two").
// Needs: NG_WIDE_STORES (optional; then GL_ARB_gpu_shader_int64).

#if defined(NG_WIDE_STORES)
layout(std430, set = 0, binding = 0) writeonly buffer NgOutput { u64vec2 ng_pairs[]; };
// The same buffer, 32 bytes at a time (quads 2i and 2i + 1).
layout(std430, set = 0, binding = 0) writeonly buffer NgOutputPairs { u64vec4 ng_quad_pairs[]; };

uint64_t ng_float_pair(float low, float high) {
  return packUint2x32(uvec2(floatBitsToUint(low), floatBitsToUint(high)));
}
#else
layout(std430, set = 0, binding = 0) writeonly buffer NgOutput { vec4 ng_quads[]; };
#endif

void ng_store_quad(uint quad, vec4 values) {
#if defined(NG_WIDE_STORES)
  ng_pairs[quad] = u64vec2(ng_float_pair(values.x, values.y), ng_float_pair(values.z, values.w));
#else
  ng_quads[quad] = values;
#endif
}

// Quads `quad` (even) and quad + 1.
void ng_store_quad_pair(uint quad, vec4 low, vec4 high) {
#if defined(NG_WIDE_STORES)
  ng_quad_pairs[quad >> 1u] =
      u64vec4(ng_float_pair(low.x, low.y), ng_float_pair(low.z, low.w),
              ng_float_pair(high.x, high.y), ng_float_pair(high.z, high.w));
#else
  ng_store_quad(quad, low);
  ng_store_quad(quad + 1u, high);
#endif
}

// A run's 16 values from quad `quad` (even: runs start at whole runs).
void ng_store_run16(uint quad, vec4 q0, vec4 q1, vec4 q2, vec4 q3) {
  ng_store_quad_pair(quad, q0, q1);
  ng_store_quad_pair(quad + 2u, q2, q3);
}
