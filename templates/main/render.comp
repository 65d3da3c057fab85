// Render: one noise value per pixel of a W x H plane through nD space.
// Pixel (i, j) samples origin + i * stepX + j * stepY. The origin arrives
// split into an integer lattice cell and a float fraction (computed on the
// CPU in double), so the hash stays exact far from the origin; only the
// in-plane offset is float. A render larger than one dispatch is issued in
// bands of rows starting at firstRow; a region of a larger image starts at
// (firstColumn, firstRow).
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, ng_noise_lattice().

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
  ng_values[id.y * ng_params.width + id.x] = ng_noise_lattice(cell, p - whole);
}
