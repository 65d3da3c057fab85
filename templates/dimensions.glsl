// The variant's dimensions: every family's templates read vec4 / ivec4
// points whose components past NG_DIM are 0 (render's plane, eval's points,
// the library's entry points). Writing the zeros as constants lets the
// compiler fold the nested hash's levels for the missing dimensions.
// Needs: NG_DIM.

ivec4 ng_in_dimensions(ivec4 q) {
#if NG_DIM < 4
  q.w = 0;
#endif
#if NG_DIM < 3
  q.z = 0;
#endif
#if NG_DIM < 2
  q.y = 0;
#endif
  return q;
}

vec4 ng_in_dimensions(vec4 p) {
#if NG_DIM < 4
  p.w = 0.0;
#endif
#if NG_DIM < 3
  p.z = 0.0;
#endif
#if NG_DIM < 2
  p.y = 0.0;
#endif
  return p;
}
