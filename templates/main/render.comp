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
// executes both sides of an `if` whose lanes disagree under a lane mask, and
// a loop runs as long as its slowest lane. So the
// invocations of a workgroup are numbered rows first: the 8 lanes of a SIMD
// vector render the same 16 columns of 8 rows, and along x they cross cell
// faces at the same pixels. Each pass of the loop sets one cell up and
// evaluates all 16 pixels as four vec4s, keeping those inside the cell (one
// or two passes per run at 64 pixels per cell); no loop carries the 16
// values pixel by pixel. lavapipe also stores one lane at a time, so the 16
// values leave in four vec4 stores; rows are padded to a multiple of 16
// floats to keep those stores aligned. Where cells span 32 pixels or more,
// the pipeline can take runs of 32 (specialization constant NG_WIDE_RUNS):
// a cell's set-up then serves twice the pixels. docs/performance.md has the
// measurements.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_cell_setup(), ng_cell_row(), ng_row_value().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

// The plane: ng_params (templates/main/plane.glsl, read first in main).

// Rows with y, z or w steps (oblique through the lattice) need a per-pixel
// path, and its mere presence beside the along-x path slowed that path by a
// quarter on lavapipe, although never taken (docs/performance.md). So the
// pipeline holds one of them: specialization constant 0 true selects the
// per-pixel path (any rows), false (the default) the along-x path, which
// writes NaN if the push constants give it an oblique row.
layout(constant_id = 0) const bool NG_OBLIQUE_ROWS = false;

// Specialization constant 1 true: each invocation renders 32 neighbouring
// pixels instead of 16, so a dispatch needs half the workgroups along x
// (ceil(width / (NG_LOCAL_SIZE_X * 32))). A cell set up once serves a run
// twice as long, where cells span 32 pixels or more (the pass over a cell
// evaluates every pixel of the run, so finer cells cost more passes of twice
// the pixels); noisegen's renderer sets it for such planes. Rows stay padded
// to 16 floats: a run whose row ends in its first half stores only that half.
layout(constant_id = 1) const bool NG_WIDE_RUNS = false;
const uint NG_RUN_COLUMNS = uint(NG_WIDE_RUNS) * 16u + 16u;

// Row j of the band starts at float j * ng_row_stride() in the output
// buffer (templates/main/output.glsl, ng_store_quad).
uint ng_row_stride() { return (ng_params.width + 15u) & ~15u; }

// Components past NG_DIM are 0 in the push constants; the constant zeros
// of ng_in_dimensions() spare the per-pixel floor and cell test there.
vec4 ng_position(uint column, vec4 rowOffset) {
  return ng_in_dimensions(ng_params.originFrac +
                          ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
}

// The four pixels x of a row along x: in the cell whose x is cellX, each
// takes its value from the cell's row coefficients; the others keep theirs.
// count gains the number inside.
vec4 ng_quad_in_cell(vec4 kept, vec4 row, vec4 x, int cellX, inout uint count) {
  vec4 whole = floor(x);
  bvec4 inside = equal(ng_params.originCell.x + ivec4(whole), ivec4(cellX));
  vec4 f = x - whole;
  vec4 value = vec4(ng_row_value(row, f.x), ng_row_value(row, f.y), ng_row_value(row, f.z),
                    ng_row_value(row, f.w));
  count += uint(dot(vec4(inside), vec4(1.0)));
  return mix(kept, value, inside);
}

void main() {
  ng_read_plane();
  // The workgroup's runs and rows as the dispatch lays them out, but its
  // invocations numbered rows first: lavapipe packs consecutive invocations
  // into one SIMD vector, so its lanes render the same 16 columns of
  // neighbouring rows, which along x cross cell faces at the same pixels.
  uint localRun = gl_LocalInvocationIndex / uint(NG_LOCAL_SIZE_Y);
  uint localRow = gl_LocalInvocationIndex % uint(NG_LOCAL_SIZE_Y);
  uint row = gl_WorkGroupID.y * uint(NG_LOCAL_SIZE_Y) + localRow;
  uint first = (gl_WorkGroupID.x * uint(NG_LOCAL_SIZE_X) + localRun) * NG_RUN_COLUMNS;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  // The second half of a wide run (NG_WIDE_RUNS; unused otherwise).
  vec4 q4 = vec4(0.0), q5 = vec4(0.0), q6 = vec4(0.0), q7 = vec4(0.0);
  uint column = first;
  bool alongX = all(equal(ng_in_dimensions(ng_params.stepX).yzw, vec3(0.0)));
  if (!NG_OBLIQUE_ROWS) {
    // One pass per cell the run touches (one or two at 64 pixels per cell,
    // the same for every lane): the cell is set up once and all 16 (or 32)
    // pixels are evaluated as four (eight) vec4s, those inside it kept. No
    // loop carries a pixel's value, so no per-pixel select for each of the
    // 16 (the loop below pays them).
    const vec4 k0 = vec4(0.0, 1.0, 2.0, 3.0);
    float column0 = float(first + ng_params.firstColumn);
    float ox = ng_params.originFrac.x, sx = ng_params.stepX.x, rx = rowOffset.x;
    vec4 x0 = ox + sx * (column0 + k0) + rx;
    vec4 x1 = ox + sx * (column0 + (k0 + 4.0)) + rx;
    vec4 x2 = ox + sx * (column0 + (k0 + 8.0)) + rx;
    vec4 x3 = ox + sx * (column0 + (k0 + 12.0)) + rx;
    vec4 x4 = ox + sx * (column0 + (k0 + 16.0)) + rx;
    vec4 x5 = ox + sx * (column0 + (k0 + 20.0)) + rx;
    vec4 x6 = ox + sx * (column0 + (k0 + 24.0)) + rx;
    vec4 x7 = ox + sx * (column0 + (k0 + 28.0)) + rx;
    do {
      vec4 p = ng_position(column, rowOffset);
      vec4 whole = floor(p);
      ivec4 cell = originCell + ivec4(whole);
      vec4 rowInCell = ng_cell_row(ng_cell_setup(cell), p - whole);
      uint inside = 0u;
      q0 = ng_quad_in_cell(q0, rowInCell, x0, cell.x, inside);
      q1 = ng_quad_in_cell(q1, rowInCell, x1, cell.x, inside);
      q2 = ng_quad_in_cell(q2, rowInCell, x2, cell.x, inside);
      q3 = ng_quad_in_cell(q3, rowInCell, x3, cell.x, inside);
      if (NG_WIDE_RUNS) {
        q4 = ng_quad_in_cell(q4, rowInCell, x4, cell.x, inside);
        q5 = ng_quad_in_cell(q5, rowInCell, x5, cell.x, inside);
        q6 = ng_quad_in_cell(q6, rowInCell, x6, cell.x, inside);
        q7 = ng_quad_in_cell(q7, rowInCell, x7, cell.x, inside);
      }
      column += inside;
    } while (column < first + NG_RUN_COLUMNS);
    // Row coefficients hold only along x: an oblique row is refused loudly.
    vec4 nan = vec4(uintBitsToFloat(0x7fc00000u));
    q0 = alongX ? q0 : nan;
    q1 = alongX ? q1 : nan;
    q2 = alongX ? q2 : nan;
    q3 = alongX ? q3 : nan;
    q4 = alongX ? q4 : nan;
    q5 = alongX ? q5 : nan;
    q6 = alongX ? q6 : nan;
    q7 = alongX ? q7 : nan;
  } else {
    // The run's values pass through q0..q3 (q0..q7 in a wide run) as a
    // shift register: each new value enters at the last one's w, so after
    // 16 (32) samples the first is at q0.x.
    // Tested at the end (a test at the top costs lavapipe a 17th pass).
    do {
      vec4 p = ng_position(column, rowOffset);
      vec4 whole = floor(p);
      ivec4 cell = originCell + ivec4(whole);
      float value = ng_row_value(ng_cell_row(ng_cell_setup(cell), p - whole), p.x - whole.x);
      q0 = vec4(q0.yzw, q1.x);
      q1 = vec4(q1.yzw, q2.x);
      q2 = vec4(q2.yzw, q3.x);
      if (NG_WIDE_RUNS) {
        q3 = vec4(q3.yzw, q4.x);
        q4 = vec4(q4.yzw, q5.x);
        q5 = vec4(q5.yzw, q6.x);
        q6 = vec4(q6.yzw, q7.x);
        q7 = vec4(q7.yzw, value);
      } else {
        q3 = vec4(q3.yzw, value);
      }
      ++column;
    } while (column < first + NG_RUN_COLUMNS);
  }
  uint quad = (row * ng_row_stride() + first) >> 2u;
  ng_store_run16(quad, q0, q1, q2, q3);
  // A wide run's second half, unless its row (padded to 16) ends before it.
  if (NG_WIDE_RUNS && first + 16u < ng_row_stride()) ng_store_run16(quad + 4u, q4, q5, q6, q7);
}
