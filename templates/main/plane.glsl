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

layout(push_constant) uniform NgRenderParams {
  ivec4 originCell;
  vec4 originFrac;
  vec4 stepX;
  vec4 stepY;
  uint width;
  uint rows;
  uint firstRow;
  uint firstColumn;
} ng_push_constants;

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

NgPlane ng_params;

void ng_read_plane() {
  ng_params = NgPlane(ng_push_constants.originCell, ng_push_constants.originFrac,
                      ng_push_constants.stepX, ng_push_constants.stepY, ng_push_constants.width,
                      ng_push_constants.rows, ng_push_constants.firstRow,
                      ng_push_constants.firstColumn);
}
