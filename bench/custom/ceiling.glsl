// The cost of the bench harness itself: position arithmetic and one store per
// sample, no noise. `noisegen bench --custom bench/custom/ceiling.glsl
// --entry ceiling --dim 3` gives the most samples/s any 3D variant can reach
// on a device; docs/performance.md compares the variants with it.
float ceiling(vec3 p) { return p.x + p.y + p.z; }
