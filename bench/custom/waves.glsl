// A stand-in for "someone else's noise" that costs a few transcendentals:
// a product of sines, 3 sin/cos per sample.
// noisegen bench --custom bench/custom/waves.glsl --entry waves --dim 3
float waves(vec3 p) { return sin(6.2831853 * p.x) * cos(6.2831853 * p.y) * sin(6.2831853 * p.z); }
