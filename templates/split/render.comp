// Render for the splits that read filtered textures (texture, factorized):
// templates/main/render.comp's interface (push constants, output layout,
// NG_COLUMNS_PER_INVOCATION neighbouring pixels of one row per invocation,
// rows padded to a multiple of 16 floats), but every pixel is evaluated by
// ng_noise_lattice() on its own: the noise along a row through a cell is not
// the four-coefficient function of x that main/render.comp reuses.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_noise_lattice().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

// The plane: ng_params (templates/main/plane.glsl, read first in main).

uint ng_row_stride() { return (ng_params.width + 15u) & ~15u; }

float ng_pixel(uint column, vec4 rowOffset, ivec4 originCell) {
  vec4 p = ng_in_dimensions(ng_params.originFrac +
                            ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
  vec4 whole = floor(p);
  return ng_noise_lattice(originCell + ivec4(whole), p - whole);
}

vec4 ng_quad(uint column, vec4 rowOffset, ivec4 originCell) {
  return vec4(ng_pixel(column, rowOffset, originCell), ng_pixel(column + 1u, rowOffset, originCell),
              ng_pixel(column + 2u, rowOffset, originCell), ng_pixel(column + 3u, rowOffset, originCell));
}

void main() {
  ng_read_plane();
  uint row = gl_GlobalInvocationID.y;
  uint first = gl_GlobalInvocationID.x * 16u;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  // Columns past the width fill the row's padding, which is not read back.
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_store_run16(quad, ng_quad(first, rowOffset, originCell),
                 ng_quad(first + 4u, rowOffset, originCell),
                 ng_quad(first + 8u, rowOffset, originCell),
                 ng_quad(first + 12u, rowOffset, originCell));
}
