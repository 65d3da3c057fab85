// Evaluate, shaped variants (docs/shaping.md): NG_CHANNELS values per point of
// an input buffer (fractal, pattern colour, derivatives), as eval.comp. Each point arrives
// split on the CPU (in double precision) into its integer lattice cell and its
// float fraction, so the hash is exact at any coordinate.
// Needs: NG_EVAL_LOCAL_SIZE, NG_CHANNELS, ng_shaped_sample().

layout(local_size_x = NG_EVAL_LOCAL_SIZE) in;

layout(push_constant) uniform NgEvalParams { uint count; } ng_params;

struct NgPoint {
  ivec4 cell;
  vec4 frac;
};

layout(std430, set = 0, binding = 0) readonly buffer NgPoints { NgPoint ng_points[]; };
layout(std430, set = 0, binding = 1) writeonly buffer NgValues { float ng_values[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= ng_params.count) return;
  vec4 c;
  float c4;
  ng_shaped_sample(ng_points[i].cell, ng_points[i].frac, c, c4);
  uint base = i * uint(NG_CHANNELS);
  for (uint k = 0u; k < uint(NG_CHANNELS); ++k) ng_values[base + k] = k < 4u ? c[k] : c4;
}
