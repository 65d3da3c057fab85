// Evaluate: one noise value per point of an input buffer. Each point arrives
// split on the CPU (in double precision) into its integer lattice cell and its
// float fraction, so the hash is exact at any coordinate.
// Needs: NG_EVAL_LOCAL_SIZE, ng_noise_lattice().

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
  ng_values[i] = ng_noise_lattice(ng_points[i].cell, ng_points[i].frac);
}
