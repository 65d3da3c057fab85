// Cellular noise for the shaped variants (docs/shaping.md): the feature of
// templates/cellular/noise.glsl (whose search already reduces each visited
// cell mod NG_PERIOD) and its gradient: the metric's gradient at the
// displacement from the nearest point for F1 (euclidean: the unit vector
// from it), from the second for F2, their difference for F2 - F1, 0 for the
// cell value.
// Needs: NG_DIM, NG_DERIVATIVES, NG_METRIC_*, NG_FEATURE_*, ng_cellular,
// ng_cellular_feature.

struct NgValueGradient {
  float v;
  vec4 g;  // components >= NG_DIM are 0
};

vec4 ng_metric_gradient(vec4 d) {
#if defined(NG_METRIC_EUCLIDEAN)
  float length = sqrt(dot(d, d));
  return length > 0.0 ? d / length : vec4(0.0);
#elif defined(NG_METRIC_SQUARED)
  return 2.0 * d;
#elif defined(NG_METRIC_MANHATTAN)
  return sign(d);
#else
  vec4 a = abs(d);
  // The first axis of the largest |d_i|, as the CPU reference picks it.
  vec4 g = vec4(0.0);
  if (a.x >= a.y && a.x >= a.z && a.x >= a.w) {
    g.x = sign(d.x);
  } else if (a.y >= a.z && a.y >= a.w) {
    g.y = sign(d.y);
  } else if (a.z >= a.w) {
    g.z = sign(d.z);
  } else {
    g.w = sign(d.w);
  }
  return g;
#endif
}

NgValueGradient ng_lattice_vg(ivec4 cell, vec4 f) {
  NgCellular s = ng_cellular(cell, f);
  NgValueGradient r;
  r.v = ng_cellular_feature(s);
  r.g = vec4(0.0);
#if NG_DERIVATIVES
#if defined(NG_FEATURE_F1)
  r.g = ng_metric_gradient(s.d1);
#elif defined(NG_FEATURE_F2)
  r.g = ng_metric_gradient(s.d2);
#elif defined(NG_FEATURE_F2F1)
  r.g = ng_metric_gradient(s.d2) - ng_metric_gradient(s.d1);
#endif
#endif
  return r;
}
