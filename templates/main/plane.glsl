// The plane a run shader renders (Renderer's PlaneParams, as push
// constants), read into ng_params by ng_read_plane(), the first statement of
// main. Why a copy: lavapipe (Mesa 22.3) loads a push constant once for all
// lanes only where no lane mask is active, before main's first branch; after
// it (an early return is one) every component read is a gather, eight loads
// behind a bounds clamp, and the default variant read 15 of them per
// invocation, about a sixth of its time (docs/performance.md, "Where the
// time goes, profiled").
// Pixel (i, j) samples originCell + originFrac + i * stepX + j * stepY; a
// render larger than one dispatch is issued in bands of rows starting at
// firstRow; a region of a larger image starts at (firstColumn, firstRow).

struct NgPlane {
  ivec4 originCell;
  vec4 originFrac;
  vec4 stepX;
  vec4 stepY;
  uint width;
  uint rows;
  uint firstRow;
  uint firstColumn;
};

// The same 80 bytes as the struct's members on their own: a struct member
// is aligned as its vec4s are.
layout(push_constant) uniform NgRenderParams {
  NgPlane plane;
} ng_push_constants;

NgPlane ng_params;

void ng_read_plane() { ng_params = ng_push_constants.plane; }
