// Render, cellular noise: render.comp's plane, its runs of 16 pixels per
// invocation and its four vec4 stores, with cellular noise's own reuse.
// The feature points of the 3^NG_DIM cells around the run's cell are hashed
// once for all the pixels of the run inside that cell; along the row only x
// changes, so each point keeps the key of its other axes (ng_metric_key with
// d.x = 0) and a pixel costs one subtraction, one multiply-add and the
// comparisons per point. A pixel that ring 1 cannot settle (F above the ring
// lemma's bound, docs/variants.md "cellular") goes on into noise.glsl's far
// rings (ng_cellular_far).
// Needs: NG_LOCAL_SIZE_X, NG_LOCAL_SIZE_Y, NG_COLUMNS_PER_INVOCATION,
// ng_in_dimensions(), ng_feature(), ng_cellular_cell(), ng_metric_key(),
// ng_metric_value(), ng_metric_bound(), ng_noise_lattice().

#if NG_COLUMNS_PER_INVOCATION != 16
#error "render.comp passes each run through four vec4s"
#endif

#if NG_DIM == 2
#define NG_RING1 9
#elif NG_DIM == 3
#define NG_RING1 27
#else
#define NG_RING1 81
#endif

layout(local_size_x = NG_LOCAL_SIZE_X, local_size_y = NG_LOCAL_SIZE_Y) in;

// The plane: ng_params (templates/main/plane.glsl, read first in main).

// Row j of the band starts at float j * ng_row_stride() in the output
// buffer (templates/main/output.glsl, ng_store_quad).
uint ng_row_stride() { return (ng_params.width + 15u) & ~15u; }

vec4 ng_position(uint column, vec4 rowOffset) {
  return ng_in_dimensions(ng_params.originFrac +
                          ng_params.stepX * float(column + ng_params.firstColumn) + rowOffset);
}

// A point's key from its x distance and the key of its other axes.
float ng_row_key(float dx, float rest) {
#if defined(NG_METRIC_EUCLIDEAN) || defined(NG_METRIC_SQUARED)
  return dx * dx + rest;
#elif defined(NG_METRIC_MANHATTAN)
  return abs(dx) + rest;
#else
  return max(abs(dx), rest);
#endif
}

void main() {
  ng_read_plane();
  uint row = gl_GlobalInvocationID.y;
  uint first = gl_GlobalInvocationID.x * 16u;
  if (row >= ng_params.rows || first >= ng_params.width) return;
  vec4 rowOffset = ng_params.stepY * float(row + ng_params.firstRow);
  ivec4 originCell = ng_in_dimensions(ng_params.originCell);
  vec4 q0 = vec4(0.0), q1 = vec4(0.0), q2 = vec4(0.0), q3 = vec4(0.0);
  uint column = first;
  bool alongX = all(equal(ng_in_dimensions(ng_params.stepX).yzw, vec3(0.0)));
  while (column < first + 16u) {
    vec4 p = ng_position(column, rowOffset);
    vec4 whole = floor(p);
    ivec4 cell = originCell + ivec4(whole);
    vec4 f = p - whole;
    float px[NG_RING1];
    float rest[NG_RING1];
#if defined(NG_FEATURE_CELL)
    float values[NG_RING1];
#endif
    for (int i = 0; i < NG_RING1; ++i) {
      ivec4 o = ng_in_dimensions(ivec4(i % 3, (i / 3) % 3, (i / 9) % 3, (i / 27) % 3) - 1);
      NgFeature point = ng_feature(ng_cellular_cell(cell + o));
      vec4 d = f - (vec4(o) + point.point);
      px[i] = float(o.x) + point.point.x;
      d.x = 0.0;
      rest[i] = ng_metric_key(d);
#if defined(NG_FEATURE_CELL)
      values[i] = point.value;
#endif
    }
    float x = p.x;
    float wholeX = whole.x;
    do {
      float fx = x - wholeX;
      float f1 = 3.0e38, f2 = 3.0e38, v = 0.0;
      for (int i = 0; i < NG_RING1; ++i) {
        float k = ng_row_key(fx - px[i], rest[i]);
#if NG_CELLULAR_SECOND
        f2 = min(f2, max(f1, k));
#endif
#if defined(NG_FEATURE_CELL)
        v = k < f1 ? values[i] : v;
#endif
        f1 = min(f1, k);
      }
#if defined(NG_FEATURE_F1)
      float value = ng_metric_value(f1);
#elif defined(NG_FEATURE_F2)
      float value = ng_metric_value(f2);
#elif defined(NG_FEATURE_F2F1)
      float value = ng_metric_value(f2) - ng_metric_value(f1);
#else
      float value = v;
#endif
#if NG_CELLULAR_RINGS > 1
      // The rare pixels that ring 1 cannot settle go on into the far rings
      // (one cell per pass for every lane, the far rings only where needed).
      NgCellular s = ng_cellular_start();
      s.f1 = f1;
      s.f2 = f2;
      s.value = v;
      vec4 at = f;
      at.x = fx;
      ng_cellular_far(s, cell, at);
#if defined(NG_FEATURE_F1)
      value = ng_metric_value(s.f1);
#elif defined(NG_FEATURE_F2)
      value = ng_metric_value(s.f2);
#elif defined(NG_FEATURE_F2F1)
      value = ng_metric_value(s.f2) - ng_metric_value(s.f1);
#else
      value = s.value;
#endif
#endif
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
  ng_store_run16(quad, q0, q1, q2, q3);
}
