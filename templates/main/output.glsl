// The output buffer of the run shaders (binding 0) and how a run's values
// reach it: a vec4 at a time, at float 4 * quad. lavapipe (Mesa 22.3) stores
// a buffer one lane and one component at a time, each behind a bounds test,
// so every float costs a store of its own; with NG_WIDE_STORES (noisegen's
// renderer on a device with shaderInt64) two floats leave as one 64-bit
// integer, their bits unchanged: half the stores, the same bytes.
// Needs: NG_WIDE_STORES (optional; then GL_ARB_gpu_shader_int64).

#if defined(NG_WIDE_STORES)
layout(std430, set = 0, binding = 0) writeonly buffer NgOutput { u64vec2 ng_pairs[]; };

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
