// Bake: the texels of one lookup texture of a texture-based split, written
// row by row into a buffer that is then copied into the sampled image (and
// written out by `noisegen bake`). Texel (i, j) holds ng_bake_texel() at the
// lattice position (i / k, j / k). Each invocation writes two neighbouring
// texels of a row, so that half-float single-channel texels (two per 32-bit
// word) are never shared between invocations; rows are `pitch` texels long
// (the width rounded up to even). Large textures are baked in bands of rows
// starting at firstRow; the buffer holds one band.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_BAKE_CHANNELS (1, 2 or 4),
// NG_BAKE_HALF (0 or 1), ng_bake_texel().

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

layout(push_constant) uniform NgBakeParams {
  uint width;
  uint pitch;
  uint texelsPerUnit;
  uint firstRow;
  uint rows;
} ng_bake;

layout(std430, set = 0, binding = 0) writeonly buffer NgTexels { uint ng_words[]; };

vec4 ng_texel(uint i, uint j) {
  int k = int(ng_bake.texelsPerUnit);
  ivec2 texel = ivec2(int(i), int(j));
  ivec2 cell = texel / k;
  vec2 f = vec2(texel - cell * k) / float(k);
  return ng_bake_texel(cell, f);
}

void ng_store(uint texel, vec4 value) {
#if NG_BAKE_HALF
#if NG_BAKE_CHANNELS == 2
  ng_words[texel] = packHalf2x16(value.xy);
#elif NG_BAKE_CHANNELS == 4
  ng_words[2u * texel] = packHalf2x16(value.xy);
  ng_words[2u * texel + 1u] = packHalf2x16(value.zw);
#endif
#else
  for (uint c = 0u; c < uint(NG_BAKE_CHANNELS); ++c) {
    ng_words[texel * uint(NG_BAKE_CHANNELS) + c] = floatBitsToUint(value[c]);
  }
#endif
}

void main() {
  uint i = 2u * gl_GlobalInvocationID.x;
  uint j = gl_GlobalInvocationID.y;
  if (i >= ng_bake.width || j >= ng_bake.rows) return;
  vec4 a = ng_texel(i, ng_bake.firstRow + j);
  vec4 b = i + 1u < ng_bake.width ? ng_texel(i + 1u, ng_bake.firstRow + j) : vec4(0.0);
  uint texel = j * ng_bake.pitch + i;
#if NG_BAKE_HALF && NG_BAKE_CHANNELS == 1
  ng_words[texel / 2u] = packHalf2x16(vec2(a.x, b.x));
#else
  ng_store(texel, a);
  ng_store(texel + 1u, b);
#endif
}
