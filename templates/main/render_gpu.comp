// Render shaped for GPUs: NG_GPU_COLUMNS neighbouring pixels of one row per
// invocation, each value stored as soon as it is computed, rows unpadded.
//
// render.comp's runs of 16 pixels suit lavapipe, which stores one lane at a
// time (hence its four vec4 stores, fed by a shift register of 16 values) and
// runs both sides of every branch. On a GPU a store per value is one
// instruction for the whole wave, the shift register is 16 register moves per
// pixel, and the 16 live values cost registers and so occupancy. The cell
// loop stays: hashing a lattice cell once for the pixels of the run inside it
// is what keeps the work per pixel low. NG_GPU_COLUMNS was chosen from the
// compiler statistics of `noisegen stats` (docs/gpu-cost.md).
//
// The plane, the push constants and the arithmetic are render.comp's: the
// cell's row coefficients (ng_cell_row) evaluated at each pixel's x fraction
// (ng_row_value), so every value is bit for bit the one render.comp computes
// (tests/gpu/render_form_test.cpp). The texture-based splits render with
// split/render.comp in both forms: with a pixel loop here their compiled code
// cost 1.2 to 1.9 times the instructions per pixel of split/render.comp.
// Row j of the band starts at float j * width.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_GPU_COLUMNS, ng_in_dimensions(),
// ng_cell_setup(), ng_cell_row(), ng_row_value().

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

// render.comp's ng_position(), term for term.
vec4 ng_position(uint column, vec4 rowOffset) {
  return ng_in_dimensions(ng_params.originFrac +
                          ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
}

void main() {
  uint row = gl_GlobalInvocationID.y;
  uint first = gl_GlobalInvocationID.x * uint(NG_GPU_COLUMNS);
  if (row >= ng_params.rows || first >= ng_params.width) return;
  uint end = min(first + uint(NG_GPU_COLUMNS), ng_params.width);
  uint rowStart = row * ng_params.width;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  uint column = first;
  bool alongX = all(equal(ng_in_dimensions(ng_params.stepX).yzw, vec3(0.0)));
  while (column < end) {
    vec4 p = ng_position(column, rowOffset);
    vec4 whole = floor(p);
    ivec4 cell = originCell + ivec4(whole);
    vec4 rowInCell = ng_cell_row(ng_cell_setup(cell), p - whole);
    float x = p.x;
    float wholeX = whole.x;
    do {
      ng_values[rowStart + column] = ng_row_value(rowInCell, x - wholeX);
      ++column;
      x = ng_position(column, rowOffset).x;
      wholeX = floor(x);
    } while (alongX && column < end && originCell.x + int(wholeX) == cell.x);
  }
}
