// Hash probe: the lattice hash H of each input cell, as a 32-bit word, so
// tests can check the GPU's integer hashes bit for bit against the CPU.
// Needs: NG_EVAL_LOCAL_SIZE, ng_hash().

layout(local_size_x = NG_EVAL_LOCAL_SIZE) in;

layout(push_constant) uniform NgEvalParams { uint count; } ng_params;

struct NgPoint {
  ivec4 cell;
  vec4 frac;
};

layout(std430, set = 0, binding = 0) readonly buffer NgPoints { NgPoint ng_points[]; };
layout(std430, set = 0, binding = 1) writeonly buffer NgHashes { uint ng_hashes[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= ng_params.count) return;
  ng_hashes[i] = ng_hash(ng_points[i].cell);
}
