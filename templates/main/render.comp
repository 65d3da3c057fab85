// Render: one noise value per pixel of a W x H plane through nD space.
// Pixel (i, j) samples origin + i * stepX + j * stepY. The origin arrives
// split into an integer lattice cell and a float fraction (computed on the
// CPU in double), so the hash stays exact far from the origin; only the
// in-plane offset is float. A render larger than one dispatch is issued in
// bands of rows starting at firstRow; a region of a larger image starts at
// (firstColumn, firstRow).
//
// Each invocation renders a run of 16 neighbouring pixels of one row and
// hashes a lattice cell once for all the pixels of the run inside it: at
// render's default 64 pixels per lattice unit, one cell setup per 16 pixels
// instead of one per pixel. The shape suits how lavapipe runs shaders: it
// executes both sides of every `if` under a lane mask, so work is skipped
// only by leaving a loop early, and the outer loop below runs once per cell
// the run touches. lavapipe also stores one lane at a time, so the 16 values
// leave in four vec4 stores; rows are padded to a multiple of 16 floats to
// keep those stores aligned. docs/performance.md has the measurements.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_cell_setup(), ng_cell_row(), ng_row_value().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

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

// Row j of the band starts at float j * ng_row_stride().
layout(std430, set = 0, binding = 0) writeonly buffer NgOutput { vec4 ng_quads[]; };

uint ng_row_stride() { return (ng_params.width + 15u) & ~15u; }

// Components past NG_DIM are 0 in the push constants; the constant zeros
// of ng_in_dimensions() spare the per-pixel floor and cell test there.
vec4 ng_position(uint column, vec4 rowOffset) {
  return ng_in_dimensions(ng_params.originFrac +
                          ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
}

void main() {
  uint row = gl_GlobalInvocationID.y;
  uint first = gl_GlobalInvocationID.x * 16u;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  // The run's values pass through q0..q3 as a shift register: each new value
  // enters at q3.w, so after 16 samples the first is at q0.x. (Writing each
  // value to its component by a select on the column costs twice as much.)
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  uint column = first;
  bool alongX = all(equal(ng_in_dimensions(ng_params.stepX).yzw, vec3(0.0)));
  while (column < first + 16u) {
    vec4 p = ng_position(column, rowOffset);
    vec4 whole = floor(p);
    ivec4 cell = originCell + ivec4(whole);
    vec4 rowInCell = ng_cell_row(ng_cell_setup(cell), p - whole);
    // Only x changes along the row: the inner loop carries x alone (lavapipe
    // pays a select per carried value per pass).
    float x = p.x;
    float wholeX = whole.x;
    do {
      float value = ng_row_value(rowInCell, x - wholeX);
      q0 = vec4(q0.yzw, q1.x);
      q1 = vec4(q1.yzw, q2.x);
      q2 = vec4(q2.yzw, q3.x);
      q3 = vec4(q3.yzw, value);
      ++column;
      x = ng_position(column, rowOffset).x;
      wholeX = floor(x);
    } while (alongX && column < first + 16u && originCell.x + int(wholeX) == cell.x);
  }
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_quads[quad] = q0;
  ng_quads[quad + 1u] = q1;
  ng_quads[quad + 2u] = q2;
  ng_quads[quad + 3u] = q3;
}
