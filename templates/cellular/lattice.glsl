// What cellular noise's templates share: the distance metric (the zeros
// past NG_DIM are templates/dimensions.glsl's). The search compares keys:
// the squared distance for the euclidean metric (its square root is taken
// once, at the end), the distance itself for the others.
// Needs: NG_DIM, NG_METRIC_*.

// The key of displacement d (components past NG_DIM are 0).
float ng_metric_key(vec4 d) {
#if defined(NG_METRIC_EUCLIDEAN) || defined(NG_METRIC_SQUARED)
  return dot(d, d);
#elif defined(NG_METRIC_MANHATTAN)
  vec4 a = abs(d);
  return (a.x + a.y) + (a.z + a.w);
#else
  vec4 a = abs(d);
  return max(max(a.x, a.y), max(a.z, a.w));
#endif
}

// A key's distance in the metric (the squared metric's is the key).
float ng_metric_value(float key) {
#if defined(NG_METRIC_EUCLIDEAN)
  return sqrt(key);
#else
  return key;
#endif
}

// The key of a distance bound L (a euclidean or squared key is L^2).
float ng_metric_bound(float distance) {
#if defined(NG_METRIC_EUCLIDEAN) || defined(NG_METRIC_SQUARED)
  return distance * distance;
#else
  return distance;
#endif
}

// The ring lemma's margin min_i min(f_i, 1 - f_i) (docs/variants.md "cellular").
float ng_ring_margin(vec4 f) {
  vec4 m = min(f, 1.0 - f);
  float r = min(m.x, m.y);
#if NG_DIM >= 3
  r = min(r, m.z);
#endif
#if NG_DIM >= 4
  r = min(r, m.w);
#endif
  return r;
}
