// Render, shaped gradient noise (docs/shaping.md) in runs: NG_CHANNELS values
// per pixel of a W x H plane through nD space, 16 neighbouring pixels of a
// row per invocation, as render.comp renders plain noise.
// Along x (the pipeline without NG_OBLIQUE_ROWS) each octave is written out
// (NG_OCTAVE_STEP, its constants folded) and renders in one of two ways,
// chosen per pipeline by NG_FINE_FROM:
// - a cell at a time (ng_octave_cells): a loop over the octave's cells the
//   run touches, each pass setting one new cell face up and evaluating all
//   16 pixels from the cell's row coefficients (templates/shaping/runs.glsl)
//   as four vec4s, keeping those inside; the octave's term is then added to
//   the sums, held as four vec4s per channel;
// - a pixel at a time (ng_octave_pixel), for octaves whose cells span fewer
//   pixels: one loop over the 16 pixels after the coarser octaves, each pixel
//   setting every fine octave's cell up for itself; the pixels' sums pass
//   through shift registers (each leaves at the front and returns at the back
//   with the fine octaves' terms added). Octaves before NG_SHARED_UNTIL, whose
//   cells span a pixel or more, keep the pixel before's faces and set up only
//   the face ahead (ng_octave_pixel_shared); those before NG_PAIRED_UNTIL,
//   whose cells span two pixels or more, one face per two pixels
//   (ng_octave_pair_shared).
// (lavapipe skips work only by leaving a loop: an `if` runs under a lane
// mask, a loop's body runs at least once, and every value a loop carries
// costs a select per pass; docs/performance.md.) Rows with y, z or w steps
// (NG_OBLIQUE_ROWS) take the general form instead: for each octave a loop
// over segments whose y, z, w cells stay the same, one over the cells of a
// segment and one over its pixels (ng_octave_pass), as do rows along x
// when the lacunarity is not a power of two (no NG_RUN_SCALED_X: an octave's
// x cells then need the octave-0 cell too).
// A pattern is applied to the sums at the end, per pixel.
// The plane arithmetic is render.comp's, so both sample the same points.
// Pixel (i, j) samples origin + i * stepX + j * stepY; the origin arrives
// split into an integer lattice cell and a float fraction. A render larger
// than one dispatch is issued in bands of rows starting at firstRow; a
// region of a larger image starts at (firstColumn, firstRow).
// Output: NG_CHANNELS floats per pixel (channels interleaved), rows padded to
// whole runs of 16 pixels, so row j starts at float
// j * NG_CHANNELS * ((width + 15) & ~15); every store is a vec4.
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// NG_UNROLLED_FINE_OCTAVES,
// NG_CHANNELS, NG_RUN_OCTAVES, NG_RUN_NORM, ng_in_dimensions(),
// ng_octave_frac(), ng_octave_cell(), ng_octave_cell_of(), ng_next_power(),
// ng_periodic(), ng_inner(), ng_face(), ng_row_of(), ng_octave_term(),
// ng_pattern(), and with NG_RUN_SCALED_X ng_octave_x(), ng_octave_x4(),
// ng_cell_pass4(), ng_add_terms4().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render_shaped_runs.comp renders runs of 16 pixels"
#endif
#if NG_RUN_OCTAVES > 16
#error "render_shaped_runs.comp writes out 16 octaves at most (NG_OCTAVE_STEP)"
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

// The plane: ng_params (templates/main/plane.glsl, read first in main).

// As in render.comp: a per-pixel path for rows with y, z or w steps slows
// the along-x path merely by being in the pipeline, so specialization
// constant 0 picks one (true: any rows; false, the default: rows along x,
// NaN for an oblique row).
layout(constant_id = 0) const bool NG_OBLIQUE_ROWS = false;
// Octaves before this one render a cell at a time, the cell's row shared by
// the pixels inside; the octaves from it on a pixel at a time, each pixel
// setting its own cell up, which costs less once cells span a few pixels or
// fewer (and skips the cells between pixels further apart). Every value
// gives the same output; noisegen's renderer sets it per plane
// (gen/specialization.h), and 0, the default, costs what one pixel per
// invocation would at most.
layout(constant_id = 1) const int NG_FINE_FROM = 0;
// Pixel-at-a-time octaves before this one take the previous pixel's cell
// faces where they can: while an octave's cells span a pixel or more
// (|stepX.x| L^k <= 1), the next pixel is in the same cell or the next one,
// so it sets up one face, not two (ng_octave_pixel_shared). The default, 0,
// shares none; noisegen sets it to the first octave whose cells span less
// than a pixel. A plane where a sharing octave's cells span less than a
// pixel is written as NaN, as an oblique row is.
layout(constant_id = 2) const int NG_SHARED_UNTIL = 0;
// Sharing octaves before this one set up one face per pass of the pixel loop,
// which renders two pixels per pass: while an octave's cells span two pixels
// or more (|stepX.x| L^k <= 1/2), a pass's second pixel is at most one cell on
// from the pass before's last (ng_octave_pair_shared). The default, 0, pairs
// none; noisegen sets it to the first octave whose cells span less than two
// pixels. A plane where a pairing octave's cells span less is written as NaN.
layout(constant_id = 3) const int NG_PAIRED_UNTIL = 0;


uint ng_row_pixels() { return (ng_params.width + 15u) & ~15u; }

vec4 ng_position(uint column, vec4 rowOffset) {
  return ng_in_dimensions(ng_params.originFrac +
                          ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
}

// One channel of the run's 16 values, pixel i at component i % 4 of the
// (i / 4)-th vec4.
struct NgQuads {
  vec4 a, b, c, d;
};

NgQuads ng_quads_zero() { return NgQuads(vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0)); }

// The front value leaves, and `value` enters at the back.
void ng_push(inout NgQuads q, float value) {
  q.a = vec4(q.a.yzw, q.b.x);
  q.b = vec4(q.b.yzw, q.c.x);
  q.c = vec4(q.c.yzw, q.d.x);
  q.d = vec4(q.d.yzw, value);
}

// The front pixel's sum returns at the back with `term` added.
void ng_accumulate(inout NgQuads q, float term) { ng_push(q, q.a.x + term); }

// Four pixels' channels (v, x, y, z, w: the first NG_CHANNELS, 2 to 5),
// interleaved into NG_CHANNELS vec4s from quad `at` on; with 2 or 4 channels
// they leave in pairs (`at` is even: a run starts at a whole run of 16
// pixels). One channel's run is ng_store_run16's.
void ng_store(uint at, vec4 v, vec4 x, vec4 y, vec4 z, vec4 w) {
#if NG_CHANNELS == 2
  ng_store_quad_pair(at, vec4(v.x, x.x, v.y, x.y), vec4(v.z, x.z, v.w, x.w));
#elif NG_CHANNELS == 3
  ng_store_quad(at, vec4(v.x, x.x, y.x, v.y));
  ng_store_quad(at + 1u, vec4(x.y, y.y, v.z, x.z));
  ng_store_quad(at + 2u, vec4(y.z, v.w, x.w, y.w));
#elif NG_CHANNELS == 4
  ng_store_quad_pair(at, vec4(v.x, x.x, y.x, z.x), vec4(v.y, x.y, y.y, z.y));
  ng_store_quad_pair(at + 2u, vec4(v.z, x.z, y.z, z.z), vec4(v.w, x.w, y.w, z.w));
#else
  ng_store_quad(at, vec4(v.x, x.x, y.x, z.x));
  ng_store_quad(at + 1u, vec4(w.x, v.y, x.y, y.y));
  ng_store_quad(at + 2u, vec4(z.y, w.y, v.z, x.z));
  ng_store_quad(at + 3u, vec4(y.z, z.z, w.z, v.w));
  ng_store_quad(at + 4u, vec4(x.w, y.w, z.w, w.w));
#endif
}

void ng_store_run(uint at, NgQuads v, NgQuads x, NgQuads y, NgQuads z, NgQuads w) {
#if NG_CHANNELS == 1
  ng_store_run16(at, v.a, v.b, v.c, v.d);
#else
  const uint c = uint(NG_CHANNELS);
  ng_store(at, v.a, x.a, y.a, z.a, w.a);
  ng_store(at + c, v.b, x.b, y.b, z.b, w.b);
  ng_store(at + 2u * c, v.c, x.c, y.c, z.c, w.c);
  ng_store(at + 3u * c, v.d, x.d, y.d, z.d, w.d);
#endif
}

// Octave k of the run: its term added to every pixel's sums; amplitude,
// frequency and power step to octave k + 1.
void ng_octave_pass(int k, uint first, vec4 rowOffset, ivec4 originCell, bool alongX,
                    inout NgQuads sum, inout NgQuads dx, inout NgQuads dy, inout NgQuads dz,
                    inout NgQuads dw, inout float amplitude, inout float frequency,
                    inout ivec4 power) {
  vec4 shift = float(k) * NG_RUN_SHIFT;
  float slopeWeight = amplitude * frequency;
  uint column = first;
  int lastX = 0;
  NgFace high;
  // Segments of the run with the same cells on y, z and w: the whole run
  // along x, a pixel on oblique rows. Their cells, fractions and the
  // corners' inner hashes there are set up once per segment. Both loops
  // test at the end of a pass: lavapipe leaves a loop only there, so a test
  // at the top would run one more pass under an empty mask.
  do {
    ivec4 segmentCell;
    vec4 segmentFrac;
    {
      vec4 p = ng_position(column, rowOffset);
      vec4 whole = floor(p);
      ng_octave_cell_of(k, originCell + ivec4(whole), p - whole, frequency, shift, power,
                        segmentCell, segmentFrac);
    }
    ivec4 reduced = ng_periodic(segmentCell);
    NgInner inner = ng_inner(reduced);
#if NG_RUN_SCALED_X
    float segmentKey;
    ng_octave_x(ng_position(column, rowOffset).x, frequency, shift.x, segmentKey);
#endif
    // Cells of the segment: only x changes.
    do {
      float x = ng_position(column, rowOffset).x;
      float wholeOfX = floor(x);
      int cellX = originCell.x + int(wholeOfX);
#if NG_RUN_SCALED_X
      // The octave's cell is L^k originCell.x + key + the shift's whole
      // cells (ng_octave_x), so it moves with the key from the segment's
      // first cell: congruent modulo m to ng_octave_cell's, which is all the
      // hash and the period reduction see. (No division per cell.)
      float key;
      float fx = ng_octave_x(x, frequency, shift.x, key);
      int ckX = segmentCell.x + int(key - segmentKey);
#else
      float wholeX, carryX;
      float fx = ng_octave_frac(k, cellX, x - wholeOfX, frequency, shift.x, wholeX, carryX);
      int ckX = ng_octave_cell(k, cellX, wholeX, carryX, shift.x, NG_RUN_MODULUS.x, power.x);
      float key = wholeX + carryX;
#endif
#if NG_PERIODIC
      reduced.x = ng_period_mod(ckX, NG_PERIOD.x);
#else
      reduced.x = ckX;
#endif
      vec4 fk = vec4(fx, segmentFrac.yzw);
      // The next cell along x shares this one's face 1: one face to set up.
      bool sharesFace = alongX && column != first && ckX == lastX + 1;
      NgFace low = high;
      int side = sharesFace ? 1 : 0;
      do {
        NgFace face = ng_face(ng_face_x(reduced, side), fk, inner);
        if (side == 0) low = face;
        high = face;
      } while (++side < 2);
      lastX = ckX;
      NgRow rowInCell = ng_row_of(low, high);
      float keyHere = key;
      int cellHere = cellX;
      // Pixels of the cell; this loop carries x alone.
      do {
        vec4 slope;
        float term = ng_octave_term(rowInCell, fx, slope);
        ng_accumulate(sum, amplitude * term);
#if NG_DERIVATIVES
        ng_accumulate(dx, slopeWeight * slope.x);
#if NG_DIM >= 2
        ng_accumulate(dy, slopeWeight * slope.y);
#endif
#if NG_DIM >= 3
        ng_accumulate(dz, slopeWeight * slope.z);
#endif
#if NG_DIM >= 4
        ng_accumulate(dw, slopeWeight * slope.w);
#endif
#endif
        ++column;
        x = ng_position(column, rowOffset).x;
#if NG_RUN_SCALED_X
        // The octave's whole cells along x change whenever x's own do.
        fx = ng_octave_x(x, frequency, shift.x, keyHere);
#else
        wholeOfX = floor(x);
        cellHere = originCell.x + int(wholeOfX);
        float wholeHere, carryHere;
        fx = ng_octave_frac(k, cellHere, x - wholeOfX, frequency, shift.x, wholeHere, carryHere);
        keyHere = wholeHere + carryHere;
#endif
      } while (alongX && column < first + 16u && cellHere == cellX && keyHere == key);
    } while (alongX && column < first + 16u);
  } while (column < first + 16u);
  power = ng_next_power(power);
#if !defined(NG_FRACTAL_NONE)
  amplitude *= NG_GAIN;
  frequency *= NG_LACUNARITY;
#endif
}

// An along-x pipeline given an oblique row: row coefficients do not hold
// there, so the run's values are NaN, loudly wrong.
void ng_refuse_oblique(bool refused, inout NgQuads q) {
  vec4 nan = vec4(uintBitsToFloat(0x7fc00000u));
  q.a = refused ? nan : q.a;
  q.b = refused ? nan : q.b;
  q.c = refused ? nan : q.c;
  q.d = refused ? nan : q.d;
}

#if NG_RUN_SCALED_X
// Faces along the run step a mod61 chain's x residue (ng_octave_face_x).
#define NG_RUN_STEPPED_RESIDUE (NG_RUN_RESIDUE_X && !NG_PERIODIC)

// The reduced cell with x the octave cell cellX (reduced mod the period).
ivec4 ng_octave_reduced_x(ivec4 reduced, int cellX) {
#if NG_PERIODIC
  reduced.x = ng_period_mod(cellX, NG_PERIOD.x);
#else
  reduced.x = cellX;
#endif
  return reduced;
}

// Octave k's lattice along a run along x: its y, z and w cells and
// fractions (the same at every pixel), the inner hashes there, where its x
// cells start, and its weights.
struct NgOctave {
  ivec4 reduced;  // the run's first cell, reduced; x is replaced per cell
  int cellX;      // the octave's x cell at the run's first pixel
  float key;      // and its key (ng_octave_x): x cells follow keys
  vec4 frac;      // (0, the y, z, w fractions)
  NgInner inner;
  float frequency, shiftX, amplitude;
#if NG_RUN_STEPPED_RESIDUE
  float residueKey;  // the first cell's residue mod 61 less its key
#endif
};

NgOctave ng_octave_setup(int k, uint first, vec4 rowOffset, ivec4 originCell, float amplitude,
                         float frequency, ivec4 power) {
  NgOctave o;
  vec4 shift = float(k) * NG_RUN_SHIFT;
  vec4 p = ng_position(first, rowOffset);
  vec4 whole = floor(p);
  ivec4 cell;
  vec4 frac;
  ng_octave_cell_of(k, originCell + ivec4(whole), p - whole, frequency, shift, power, cell, frac);
  ng_octave_x(p.x, frequency, shift.x, o.key);
  o.reduced = ng_periodic(cell);
  o.cellX = cell.x;
  o.frac = vec4(0.0, frac.yzw);
  o.inner = ng_inner(o.reduced);
  o.frequency = frequency;
  o.shiftX = shift.x;
  o.amplitude = amplitude;
#if NG_RUN_STEPPED_RESIDUE
  o.residueKey = ng_reduce_exact(cell.x) - o.key;
#endif
  return o;
}

// The octave's cell whose key is `key`, reduced.
ivec4 ng_octave_cell_at(NgOctave o, float key) {
  return ng_octave_reduced_x(o.reduced, o.cellX + int(key - o.key));
}

#if NG_RUN_STEPPED_RESIDUE
// t mod 61 for a whole float 0 <= t < 2^21 (hash/mod61.glsl's quotient).
float ng_residue_of_whole(float t) { return t - 61.0 * floor(t * NG_INV61); }
#endif

// Face `side` of the octave's cell whose key is `key`. With a mod61 chain
// and no period the residue of the cell's x steps with the key from the
// run's first cell: key + residueKey is a whole float t congruent to the
// cell's x, |t| < 2^23 while the octave's positions |L^k x| stay below 2^22
// (beyond that a float holds no fraction of a cell), so one reduction
// (floor(t / 61) to within one: t - 61 floor(...) lies in [-61, 122)) and a
// second from t + 61 >= 0 give the residue exactly, in about 8
// instructions where the cell's ng_reduce_exact takes 13 and the cell's
// integer x 4 more (docs/performance.md). A face at side 1 adds 1: 61
// hashes as 0.
NgFaceX ng_octave_face_x(NgOctave o, float key, int side) {
#if NG_RUN_STEPPED_RESIDUE
  float t = key + o.residueKey;
  t -= 61.0 * floor(t * NG_INV61);
  return NgFaceX(ng_residue_of_whole(t + 61.0) + float(side));
#else
  return ng_face_x(ng_octave_cell_at(o, key), side);
#endif
}

// Face `side` of the octave's cell whose key is `key`, set up.
NgFace ng_octave_face(NgOctave o, float key, int side) {
  return ng_face(ng_octave_face_x(o, key, side), o.frac, o.inner);
}

// ng_octave_face for a cell near the run's first one: a sharing octave's
// (cells of a pixel or more; finer planes are refused), whose keys lie within
// 18 of the first pixel's, so t + 61 is a whole float from 0 to 140 and one
// reduction gives the residue.
NgFace ng_octave_face_near(NgOctave o, float key, int side) {
#if NG_RUN_STEPPED_RESIDUE
  NgFaceX x = NgFaceX(ng_residue_of_whole(key + o.residueKey + 61.0) + float(side));
#else
  NgFaceX x = ng_octave_face_x(o, key, side);
#endif
  return ng_face(x, o.frac, o.inner);
}

// An octave whose cells span a few pixels or more, a cell at a time: each
// pass of the loop sets up the next cell along the run (one new face: cell
// X's face 1 is cell X + 1's face 0) and evaluates all 16 pixels from its
// row as four vec4s, keeping those inside. No loop carries the 16 values
// pixel by pixel. xs: the pixels' x.
void ng_octave_cells(NgOctave o, NgQuads xs, inout NgQuads sum, inout NgQuads dx,
                     inout NgQuads dy, inout NgQuads dz, inout NgQuads dw) {
  NgQuads key, fx, u, du;
  fx.a = ng_octave_x4(xs.a, o.frequency, o.shiftX, key.a);
  fx.b = ng_octave_x4(xs.b, o.frequency, o.shiftX, key.b);
  fx.c = ng_octave_x4(xs.c, o.frequency, o.shiftX, key.c);
  fx.d = ng_octave_x4(xs.d, o.frequency, o.shiftX, key.d);
  u = NgQuads(ng_fade4(fx.a), ng_fade4(fx.b), ng_fade4(fx.c), ng_fade4(fx.d));
#if NG_DERIVATIVES
  du = NgQuads(ng_fade_derivative4(fx.a), ng_fade_derivative4(fx.b), ng_fade_derivative4(fx.c),
               ng_fade_derivative4(fx.d));
#else
  du = ng_quads_zero();
#endif
  // x steps one way along the run, so its ends hold the lowest and highest keys.
  float cellKey = min(key.a.x, key.d.w);
  float lastKey = max(key.a.x, key.d.w);
  NgQuads n = ng_quads_zero();
  NgQuads sx = n, sy = n, sz = n, sw = n;
  NgFace low = ng_octave_face(o, cellKey, 0);
  do {
    NgFace high = ng_octave_face(o, cellKey, 1);
    NgRow row = ng_row_of(low, high);
    ng_cell_pass4(row, cellKey, key.a, fx.a, u.a, du.a, n.a, sx.a, sy.a, sz.a, sw.a);
    ng_cell_pass4(row, cellKey, key.b, fx.b, u.b, du.b, n.b, sx.b, sy.b, sz.b, sw.b);
    ng_cell_pass4(row, cellKey, key.c, fx.c, u.c, du.c, n.c, sx.c, sy.c, sz.c, sw.c);
    ng_cell_pass4(row, cellKey, key.d, fx.d, u.d, du.d, n.d, sx.d, sy.d, sz.d, sw.d);
    low = high;
    cellKey += 1.0;
  } while (cellKey <= lastKey);
  float slopeWeight = o.amplitude * o.frequency;
  ng_add_terms4(n.a, sx.a, sy.a, sz.a, sw.a, o.amplitude, slopeWeight, sum.a, dx.a, dy.a, dz.a,
                dw.a);
  ng_add_terms4(n.b, sx.b, sy.b, sz.b, sw.b, o.amplitude, slopeWeight, sum.b, dx.b, dy.b, dz.b,
                dw.b);
  ng_add_terms4(n.c, sx.c, sy.c, sz.c, sw.c, o.amplitude, slopeWeight, sum.c, dx.c, dy.c, dz.c,
                dw.c);
  ng_add_terms4(n.d, sx.d, sy.d, sz.d, sw.d, o.amplitude, slopeWeight, sum.d, dx.d, dy.d, dz.d,
                dw.d);
}

// A finer octave at one pixel at x: its own cell, both faces, and the term
// added to the pixel's sum v and gradient g.
void ng_octave_pixel(NgOctave o, float x, inout float v, inout vec4 g) {
  float key;
  float fx = ng_octave_x(x, o.frequency, o.shiftX, key);
  NgRow row = ng_row_of(ng_octave_face(o, key, 0), ng_octave_face(o, key, 1));
  vec4 slope;
  float term = ng_octave_term(row, fx, slope);
  v += o.amplitude * term;
  g += (o.amplitude * o.frequency) * slope;
}

// a where `second` is false, else b.
NgFace ng_face_pick(bool second, NgFace a, NgFace b) {
  NgFace r;
  r.v = second ? b.v : a.v;
#if NG_DERIVATIVES
  r.dy = second ? b.dy : a.dy;
  r.dz = second ? b.dz : a.dz;
  r.dw = second ? b.dw : a.dw;
#endif
  return r;
}

// What a sharing octave carries from pixel to pixel.
struct NgShared {
  float key;      // the cell of the pixel before
  NgFace behind;  // its face against the direction of the row
  NgFace ahead;   // and the one along it
};

// The state before the run's first pixel: as if the pixel before were in the
// cell behind the first pixel's, whose face ahead is the first cell's behind.
NgShared ng_shared_start(NgOctave o, float x, float direction) {
  float key;
  ng_octave_x(x, o.frequency, o.shiftX, key);
  NgShared s;
  s.key = key - direction;
  s.ahead = ng_octave_face_near(o, key, direction > 0.0 ? 0 : 1);
  s.behind = s.ahead;
  return s;
}

// The term of a pixel at fraction fx of the cell whose faces against and
// along the row's direction are `behind` and `ahead`, added to its sums.
void ng_add_shared_term(NgOctave o, bool forward, NgFace behind, NgFace ahead, float fx,
                        inout float v, inout vec4 g) {
  NgRow row =
      ng_row_of(ng_face_pick(forward, ahead, behind), ng_face_pick(forward, behind, ahead));
  vec4 slope;
  float term = ng_octave_term(row, fx, slope);
  v += o.amplitude * term;
  g += (o.amplitude * o.frequency) * slope;
}

// A finer octave whose cells span a pixel or more: along the run each pixel
// is in the cell of the pixel before or the next one along the row's
// direction (+-1), so it keeps that pixel's faces or moves the one ahead
// behind, and sets up only the face ahead. A step of two cells, which only
// rounding at exactly one pixel per cell can make, counts as one: the
// fraction carries the rest (just past 1 or below 0, where the row's
// polynomial is the next cell's to rounding).
void ng_octave_pixel_shared(NgOctave o, float x, float direction, inout NgShared s,
                            inout float v, inout vec4 g) {
  float key;
  float fx = ng_octave_x(x, o.frequency, o.shiftX, key);
  bool moved = key != s.key;
  float cellKey = moved ? s.key + direction : s.key;
  fx += key - cellKey;
  NgFace behind = ng_face_pick(moved, s.behind, s.ahead);
  NgFace ahead = ng_octave_face_near(o, cellKey, direction > 0.0 ? 1 : 0);
  s.key = cellKey;
  s.behind = behind;
  s.ahead = ahead;
  ng_add_shared_term(o, direction > 0.0, behind, ahead, fx, v, g);
}

// A pairing octave's state before the run: the first pixel's cell and both
// its faces (a pass's first pixel may then stay in it, its second move on).
NgShared ng_paired_start(NgOctave o, float x, float direction) {
  float key;
  ng_octave_x(x, o.frequency, o.shiftX, key);
  bool forward = direction > 0.0;
  NgShared s;
  s.key = key;
  s.behind = ng_octave_face_near(o, key, forward ? 0 : 1);
  s.ahead = ng_octave_face_near(o, key, forward ? 1 : 0);
  return s;
}

// A finer octave whose cells span two pixels or more, at a pass's two pixels
// x0 and x1: from the pass before's last pixel to x1 is two pixels, a cell at
// most, so the pass moves on one cell or none and sets up one face, the new
// cell's ahead; x0 is in the old cell or the new one. Where rounding alone
// (exactly two pixels per cell) puts a pixel two cells on, the fraction
// carries the second, as in ng_octave_pixel_shared.
void ng_octave_pair_shared(NgOctave o, float x0, float x1, float direction, inout NgShared s,
                           inout float v0, inout vec4 g0, inout float v1, inout vec4 g1) {
  float key0, key1;
  float fx0 = ng_octave_x(x0, o.frequency, o.shiftX, key0);
  float fx1 = ng_octave_x(x1, o.frequency, o.shiftX, key1);
  bool moved = key1 != s.key;
  float cellKey = moved ? s.key + direction : s.key;
  bool forward = direction > 0.0;
  NgFace behind = ng_face_pick(moved, s.behind, s.ahead);
  NgFace ahead = ng_octave_face_near(o, cellKey, forward ? 1 : 0);
  bool firstMoved = key0 != s.key;
  ng_add_shared_term(o, forward, ng_face_pick(firstMoved, s.behind, behind),
                     ng_face_pick(firstMoved, s.ahead, ahead),
                     fx0 + (key0 - (firstMoved ? cellKey : s.key)), v0, g0);
  ng_add_shared_term(o, forward, behind, ahead, fx1 + (key1 - cellKey), v1, g1);
  s.key = cellKey;
  s.behind = behind;
  s.ahead = ahead;
}
#endif

// Octave k of a run along x (k a literal: each octave's frequency, shift and
// powers fold to constants): a cell at a time before NG_FINE_FROM, else kept
// for the pixel loop. Written out per octave rather than as a loop: lavapipe
// does not unroll a loop holding another (the cells' loop).
#define NG_OCTAVE_STEP(k)                                                                    \
  {                                                                                         \
    NgOctave octave =                                                                       \
        ng_octave_setup(k, first, rowOffset, originCell, amplitude, frequency, power);      \
    if (k < NG_FINE_FROM) {                                                                 \
      ng_octave_cells(octave, xs, sum, dx, dy, dz, dw);                                     \
    } else {                                                                                \
      fine[k] = octave;                                                                     \
    }                                                                                       \
    power = ng_next_power(power);                                                           \
    amplitude *= NG_RUN_GAIN;                                                               \
    frequency *= NG_RUN_LACUNARITY;                                                         \
  }

// The fine octaves' pixel loop (below) is written out while at most
// NG_UNROLLED_FINE_OCTAVES octaves render a pixel at a time (the generator's
// kUnrolledFineOctaves, which the renderer's NG_FINE_FROM takes into account).

// One pass of the fine octaves' pixel loop: pixels first + pair and the one
// after, every fine octave's term added to their sums, which then return at
// the back of the shift registers.
#define NG_FINE_PASS(pair)                                                                   \
  {                                                                                         \
    float x0 = ng_position(first + pair, rowOffset).x;                                      \
    float x1 = ng_position(first + pair + 1u, rowOffset).x;                                 \
    float v0 = sum.a.x;                                                                     \
    float v1 = sum.a.y;                                                                     \
    vec4 g0 = vec4(dx.a.x, dy.a.x, dz.a.x, dw.a.x);                                         \
    vec4 g1 = vec4(dx.a.y, dy.a.y, dz.a.y, dw.a.y);                                         \
    [[unroll]] for (int k = NG_FINE_FROM; k < NG_RUN_OCTAVES; ++k) {                        \
      if (k < NG_PAIRED_UNTIL) {                                                            \
        ng_octave_pair_shared(fine[k], x0, x1, direction, sharing[k], v0, g0, v1, g1);      \
      } else if (k < NG_SHARED_UNTIL) {                                                     \
        ng_octave_pixel_shared(fine[k], x0, direction, sharing[k], v0, g0);                 \
        ng_octave_pixel_shared(fine[k], x1, direction, sharing[k], v1, g1);                 \
      } else {                                                                              \
        ng_octave_pixel(fine[k], x0, v0, g0);                                               \
        ng_octave_pixel(fine[k], x1, v1, g1);                                               \
      }                                                                                     \
    }                                                                                       \
    ng_push(sum, v0);                                                                       \
    ng_push(sum, v1);                                                                       \
    NG_PUSH_GRADIENTS                                                                       \
  }

#if NG_DERIVATIVES
#define NG_PUSH_GRADIENTS                                                                    \
  ng_push(dx, g0.x);                                                                        \
  ng_push(dx, g1.x);                                                                        \
  ng_push(dy, g0.y);                                                                        \
  ng_push(dy, g1.y);                                                                        \
  ng_push(dz, g0.z);                                                                        \
  ng_push(dz, g1.z);                                                                        \
  ng_push(dw, g0.w);                                                                        \
  ng_push(dw, g1.w);
#else
#define NG_PUSH_GRADIENTS
#endif

void main() {
  ng_read_plane();
  // Invocations numbered rows first, as in render.comp: the lanes of one
  // SIMD vector render the same 16 columns of neighbouring rows, so along x
  // every lane meets an octave's cells at the same pixels, and the cells'
  // loop runs as many passes as one run has cells, not as many as the
  // vector's 8 neighbouring runs of one row have at most.
  uint localRun = gl_LocalInvocationIndex / uint(NG_LOCAL_SIZE_Y);
  uint localRow = gl_LocalInvocationIndex % uint(NG_LOCAL_SIZE_Y);
  uint row = gl_WorkGroupID.y * uint(NG_LOCAL_SIZE_Y) + localRow;
  uint first = (gl_WorkGroupID.x * uint(NG_LOCAL_SIZE_X) + localRun) * 16u;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  // Rows with y, z or w components set every octave's cell up per pixel.
  bool alongX = all(equal(ng_in_dimensions(ng_params.stepX).yzw, vec3(0.0)));
  bool refused = !NG_OBLIQUE_ROWS && !alongX;
  NgQuads sum = ng_quads_zero();
  NgQuads dx = ng_quads_zero(), dy = dx, dz = dx, dw = dx;
  float amplitude = 1.0;
  float frequency = 1.0;
  ivec4 power = ivec4(1);
#if NG_RUN_SCALED_X
  if (!NG_OBLIQUE_ROWS) {
    NgQuads xs;
    xs.a = vec4(ng_position(first, rowOffset).x, ng_position(first + 1u, rowOffset).x,
                ng_position(first + 2u, rowOffset).x, ng_position(first + 3u, rowOffset).x);
    xs.b = vec4(ng_position(first + 4u, rowOffset).x, ng_position(first + 5u, rowOffset).x,
                ng_position(first + 6u, rowOffset).x, ng_position(first + 7u, rowOffset).x);
    xs.c = vec4(ng_position(first + 8u, rowOffset).x, ng_position(first + 9u, rowOffset).x,
                ng_position(first + 10u, rowOffset).x, ng_position(first + 11u, rowOffset).x);
    xs.d = vec4(ng_position(first + 12u, rowOffset).x, ng_position(first + 13u, rowOffset).x,
                ng_position(first + 14u, rowOffset).x, ng_position(first + 15u, rowOffset).x);
    // Each octave's frequency, shift and powers are constants once the
    // loop is unrolled; octaves from NG_FINE_FROM on wait for the pixel loop.
    NgOctave fine[NG_RUN_OCTAVES];
    NG_OCTAVE_STEP(0)
#if NG_RUN_OCTAVES > 1
    NG_OCTAVE_STEP(1)
#endif
#if NG_RUN_OCTAVES > 2
    NG_OCTAVE_STEP(2)
#endif
#if NG_RUN_OCTAVES > 3
    NG_OCTAVE_STEP(3)
#endif
#if NG_RUN_OCTAVES > 4
    NG_OCTAVE_STEP(4)
#endif
#if NG_RUN_OCTAVES > 5
    NG_OCTAVE_STEP(5)
#endif
#if NG_RUN_OCTAVES > 6
    NG_OCTAVE_STEP(6)
#endif
#if NG_RUN_OCTAVES > 7
    NG_OCTAVE_STEP(7)
#endif
#if NG_RUN_OCTAVES > 8
    NG_OCTAVE_STEP(8)
#endif
#if NG_RUN_OCTAVES > 9
    NG_OCTAVE_STEP(9)
#endif
#if NG_RUN_OCTAVES > 10
    NG_OCTAVE_STEP(10)
#endif
#if NG_RUN_OCTAVES > 11
    NG_OCTAVE_STEP(11)
#endif
#if NG_RUN_OCTAVES > 12
    NG_OCTAVE_STEP(12)
#endif
#if NG_RUN_OCTAVES > 13
    NG_OCTAVE_STEP(13)
#endif
#if NG_RUN_OCTAVES > 14
    NG_OCTAVE_STEP(14)
#endif
#if NG_RUN_OCTAVES > 15
    NG_OCTAVE_STEP(15)
#endif
    // The finer octaves pixel by pixel, each pixel's sums from the front of
    // the shift registers to the back.
    if (NG_FINE_FROM < NG_RUN_OCTAVES) {
      // The sharing octaves' state before the first pixel (ng_shared_start,
      // ng_paired_start); a plane whose cells are finer than a sharing or
      // pairing octave allows is refused.
      float direction = ng_params.stepX.x < 0.0 ? -1.0 : 1.0;
      NgShared sharing[NG_RUN_OCTAVES];
      [[unroll]] for (int k = NG_FINE_FROM;
                      k < max(NG_SHARED_UNTIL, NG_PAIRED_UNTIL) && k < NG_RUN_OCTAVES; ++k) {
        float span = abs(ng_params.stepX.x) * fine[k].frequency;
        if (k < NG_PAIRED_UNTIL) {
          sharing[k] = ng_paired_start(fine[k], xs.a.x, direction);
          refused = refused || span > 0.5;
        } else {
          sharing[k] = ng_shared_start(fine[k], xs.a.x, direction);
          refused = refused || span > 1.0;
        }
      }
      // Two pixels per pass: the shift registers' moves and the selects of
      // the values the loop carries come once per two pixels (four per pass
      // counted more instructions, spilling: docs/performance.md), and a
      // pairing octave sets up one face per pass. With a few fine octaves
      // the eight passes are written out: no loop, so nothing carried under
      // a mask (12% fewer instructions for 8 octaves at the defaults); with
      // more, lavapipe's compile time grows faster than the gain
      // (NG_UNROLLED_FINE_OCTAVES). The choice is made per pipeline, once
      // NG_FINE_FROM is known: the other loop is dead code.
      if (NG_RUN_OCTAVES - NG_FINE_FROM <= NG_UNROLLED_FINE_OCTAVES) {
        [[unroll]] for (uint pair = 0u; pair < 16u; pair += 2u) NG_FINE_PASS(pair)
      } else {
        uint pair = 0u;
        do {
          NG_FINE_PASS(pair)
          pair += 2u;
        } while (pair < 16u);
      }
    }
  } else
#endif
  {
    // Octave 0 on its own: its shift, frequency and powers are constants.
    ng_octave_pass(0, first, rowOffset, originCell, alongX, sum, dx, dy, dz, dw, amplitude,
                   frequency, power);
#if NG_RUN_OCTAVES > 1
    for (int k = 1; k < NG_RUN_OCTAVES; ++k) {
      ng_octave_pass(k, first, rowOffset, originCell, alongX, sum, dx, dy, dz, dw, amplitude,
                     frequency, power);
    }
#endif
  }
  uint at = ((row * ng_row_pixels() + first) * uint(NG_CHANNELS)) >> 2u;
#if NG_PATTERN
  // The pattern of each pixel's sum, by the pixel's position.
  NgQuads red = ng_quads_zero(), green = red, blue = red;
  uint column = first;
  do {
    vec4 p = ng_position(column, rowOffset);
    vec4 whole = floor(p);
    vec3 colour = ng_pattern(originCell + ivec4(whole), p - whole, sum.a.x / NG_RUN_NORM);
    ng_push(sum, 0.0);
    ng_push(red, colour.r);
    ng_push(green, colour.g);
    ng_push(blue, colour.b);
  } while (++column < first + 16u);
  ng_refuse_oblique(refused, red);
  ng_refuse_oblique(refused, green);
  ng_refuse_oblique(refused, blue);
  ng_store_run(at, red, green, blue, blue, blue);
#else
  const float norm = NG_RUN_NORM;
  sum.a /= norm;
  sum.b /= norm;
  sum.c /= norm;
  sum.d /= norm;
#if NG_DERIVATIVES
  dx.a /= norm;
  dx.b /= norm;
  dx.c /= norm;
  dx.d /= norm;
  dy.a /= norm;
  dy.b /= norm;
  dy.c /= norm;
  dy.d /= norm;
  dz.a /= norm;
  dz.b /= norm;
  dz.c /= norm;
  dz.d /= norm;
  dw.a /= norm;
  dw.b /= norm;
  dw.c /= norm;
  dw.d /= norm;
#endif
  ng_refuse_oblique(refused, sum);
  ng_refuse_oblique(refused, dx);
  ng_refuse_oblique(refused, dy);
  ng_refuse_oblique(refused, dz);
  ng_refuse_oblique(refused, dw);
  ng_store_run(at, sum, dx, dy, dz, dw);
#endif
}
