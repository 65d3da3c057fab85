// Cellular noise on a lattice cell (docs/variants.md "cellular"): the
// nearest two feature points of the cells around, found exactly. The 3^NG_DIM
// cells of rings 0 and 1 are always visited; ring r >= 2 only while a point
// in it could still be nearer than the feature returned: an unvisited cell's
// point is at least r - 1 + NG_CELLULAR_BOX_LOW + ng_ring_margin(f) away
// along one axis (the ring lemma), and by ring NG_CELLULAR_RINGS that bound
// exceeds F2's (the ashima point set stops at ring 1, webgl-noise's window).
// Needs: NG_DIM, NG_CELLULAR_SECOND, NG_CELLULAR_BOX_LOW, NG_CELLULAR_RINGS,
// NG_FEATURE_*, ng_feature, ng_in_dimensions, ng_metric_key, ng_metric_value,
// ng_metric_bound, ng_ring_margin; NG_PERIODIC / NG_PERIOD when shaped.

struct NgCellular {
  float f1;  // keys (ng_metric_key)
  float f2;
  float value;  // the nearest point's cell value
  vec4 d1;      // point minus the nearest feature point
  vec4 d2;      // and minus the second-nearest
};

#if defined(NG_PERIODIC) && NG_PERIODIC
int ng_cellular_wrap(int x, int p) {
  int r = x - (x / p) * p;
  return r < 0 ? r + p : r;
}
#endif

// The hashed coordinates of a visited cell: reduced mod the period, if any.
ivec4 ng_cellular_cell(ivec4 q) {
#if defined(NG_PERIODIC) && NG_PERIODIC
  q.x = ng_cellular_wrap(q.x, NG_PERIOD.x);
  q.y = ng_cellular_wrap(q.y, NG_PERIOD.y);
#if NG_DIM >= 3
  q.z = ng_cellular_wrap(q.z, NG_PERIOD.z);
#endif
#if NG_DIM >= 4
  q.w = ng_cellular_wrap(q.w, NG_PERIOD.w);
#endif
#endif
  return ng_in_dimensions(q);
}

void ng_cellular_visit(inout NgCellular s, ivec4 cell, vec4 f, ivec4 o) {
  NgFeature p = ng_feature(ng_cellular_cell(cell + o));
  vec4 d = f - (vec4(o) + p.point);
  float k = ng_metric_key(d);
  bool nearest = k < s.f1;
  bool second = k < s.f2;
  s.f2 = nearest ? s.f1 : (second ? k : s.f2);
  s.d2 = nearest ? s.d1 : (second ? d : s.d2);
  s.f1 = nearest ? k : s.f1;
  s.d1 = nearest ? d : s.d1;
  s.value = nearest ? p.value : s.value;
}

// The cell after o in ring r's order (x fastest; where the other axes are
// inside the ring, x jumps from -r to r); after the ring's last cell, the
// first of ring r + 1. Returns whether ring r was completed.
bool ng_shell_next(inout ivec4 o, inout int r) {
  bool inside = max(abs(o.y), max(abs(o.z), abs(o.w))) < r;
  o.x += inside && o.x == -r ? 2 * r : 1;
  bool carry = o.x > r;
  o.x = carry ? -r : o.x;
  o.y += carry ? 1 : 0;
  carry = o.y > r;
#if NG_DIM >= 3
  o.y = carry ? -r : o.y;
  o.z += carry ? 1 : 0;
  carry = o.z > r;
#endif
#if NG_DIM >= 4
  o.z = carry ? -r : o.z;
  o.w += carry ? 1 : 0;
  carry = o.w > r;
#endif
  r += carry ? 1 : 0;
  o = carry ? ng_in_dimensions(ivec4(-r)) : o;
  return carry;
}

// Rings 2 .. NG_CELLULAR_RINGS, one cell per pass, while some cell not yet
// visited could hold a point nearer than the feature returned: while in
// ring r, every unvisited cell is at least L_{r-1} away, and L_r once ring r
// is complete (the ring lemma). lavapipe runs a loop's body at least once
// (masked) and leaves it as soon as no lane goes on, so a pass costs one
// cell for everyone and the far rings only the lanes that need them.
void ng_cellular_far(inout NgCellular s, ivec4 cell, vec4 f) {
  float margin = ng_ring_margin(f);
  int r = 2;
  ivec4 o = ng_in_dimensions(ivec4(-2));
  float bound = ng_metric_bound(1.0 + NG_CELLULAR_BOX_LOW + margin);
#if NG_CELLULAR_SECOND
  while (s.f2 > bound && r <= NG_CELLULAR_RINGS) {
#else
  while (s.f1 > bound && r <= NG_CELLULAR_RINGS) {
#endif
    ng_cellular_visit(s, cell, f, o);
    float completed = float(r) + NG_CELLULAR_BOX_LOW + margin;
    if (ng_shell_next(o, r)) bound = ng_metric_bound(completed);
  }
}

NgCellular ng_cellular_start() {
  NgCellular s;
  s.f1 = 3.0e38;
  s.f2 = 3.0e38;
  s.value = 0.0;
  s.d1 = vec4(0.0);
  s.d2 = vec4(0.0);
  return s;
}

NgCellular ng_cellular(ivec4 cell, vec4 f) {
  NgCellular s = ng_cellular_start();
  f = ng_in_dimensions(f);
  // Rings 0 and 1.
#if NG_DIM >= 4
  for (int w = -1; w <= 1; ++w)
#else
  const int w = 0;
#endif
#if NG_DIM >= 3
    for (int z = -1; z <= 1; ++z)
#else
  const int z = 0;
#endif
      for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) ng_cellular_visit(s, cell, f, ivec4(x, y, z, w));
#if NG_CELLULAR_RINGS > 1
  ng_cellular_far(s, cell, f);
#endif
  return s;
}

// The variant's feature from a search.
float ng_cellular_feature(NgCellular s) {
#if defined(NG_FEATURE_F1)
  return ng_metric_value(s.f1);
#elif defined(NG_FEATURE_F2)
  return ng_metric_value(s.f2);
#elif defined(NG_FEATURE_F2F1)
  return ng_metric_value(s.f2) - ng_metric_value(s.f1);
#else
  return s.value;
#endif
}

float ng_noise_lattice(ivec4 cell, vec4 f) { return ng_cellular_feature(ng_cellular(cell, f)); }
