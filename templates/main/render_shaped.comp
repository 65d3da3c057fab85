// Render, shaped variants (docs/shaping.md): NG_CHANNELS values per pixel of a
// W x H plane through nD space (fractal, pattern colour, derivatives). The
// plane arithmetic is render.comp's, so both sample the same points.
// Pixel (i, j) samples origin + i * stepX + j * stepY. The origin arrives
// split into an integer lattice cell and a float fraction (computed on the
// CPU in double), so the hash stays exact far from the origin; only the
// in-plane offset is float. A render larger than one dispatch is issued in
// bands of rows starting at firstRow; a region of a larger image starts at
// (firstColumn, firstRow).
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_CHANNELS, ng_shaped_sample().

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

layout(push_constant) uniform NgRenderParams {
  ivec4 originCell;
  vec4 originFrac;
  vec4 stepX;
  vec4 stepY;
  uint width;
  uint rows;
  uint firstRow;
  uint firstColumn;
} ng_params;

layout(std430, set = 0, binding = 0) writeonly buffer NgOutput { float ng_values[]; };

void main() {
  uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= ng_params.width || id.y >= ng_params.rows) return;
  vec4 p = ng_params.originFrac + ng_params.stepX * float(id.x + ng_params.firstColumn) +
           ng_params.stepY * float(id.y + ng_params.firstRow);
  vec4 whole = floor(p);
  ivec4 cell = ng_params.originCell + ivec4(whole);
  vec4 c;
  float c4;
  ng_shaped_sample(cell, p - whole, c, c4);
  uint base = (id.y * ng_params.width + id.x) * uint(NG_CHANNELS);
  for (uint k = 0u; k < uint(NG_CHANNELS); ++k) ng_values[base + k] = k < 4u ? c[k] : c4;
}
