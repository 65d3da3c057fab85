// Render shaped for GPUs: one pixel per invocation. render.comp's runs of 16
// pixels suit lavapipe, which pays for every invocation and runs both sides
// of every branch; a GPU hides latency by keeping many invocations in flight
// (occupancy), and the runs' loop and 16 live values cost it registers.
// `noisegen stats` compares the two forms on AMD's compiler (docs/gpu-cost.md).
//
// The plane and the push constants are render.comp's. The value is computed
// with render.comp's arithmetic: the lattice cell's row coefficients
// (ng_cell_row) evaluated at the pixel's x fraction (ng_row_value). Along a
// row the coefficients depend only on the cell and the fraction's y, z, w,
// which every pixel of the row shares, so this pixel's value is bit for bit
// the value render.comp computes for it from the first pixel of its cell
// (tests/gpu/render_form_test.cpp). The texture-based splits evaluate
// ng_noise_lattice(), as split/render.comp does.
// Rows are not padded: row j of the band starts at float j * width.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, ng_in_dimensions(), and
// ng_cell_setup(), ng_cell_row(), ng_row_value() or (texture-based splits)
// ng_noise_lattice().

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

float ng_pixel_value(ivec4 cell, vec4 f) {
#if defined(NG_SPLIT_TEXTURE) || defined(NG_SPLIT_FACTORIZED)
  return ng_noise_lattice(cell, f);
#else
  return ng_row_value(ng_cell_row(ng_cell_setup(cell), f), f.x);
#endif
}

void main() {
  uvec2 id = gl_GlobalInvocationID.xy;
  if (id.x >= ng_params.width || id.y >= ng_params.rows) return;
  // render.comp's ng_position(), term for term.
  vec4 rowOffset = ng_params.stepY * float(id.y + ng_params.firstRow);
  vec4 p = ng_in_dimensions(ng_params.originFrac +
                            ng_params.stepX * float(id.x + ng_params.firstColumn) + rowOffset);
  vec4 whole = floor(p);
  ivec4 cell = ng_in_dimensions(ng_params.originCell) + ivec4(whole);
  ng_values[id.y * ng_params.width + id.x] = ng_pixel_value(cell, p - whole);
}
