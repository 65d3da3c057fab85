// Library form: the public entry points of an includable noise library.
//   float NG_ENTRY(vecN p)                      noise at p
//   float NG_ENTRY_CELL(ivecN cell, vecN frac)  noise at cell + frac, for
//       positions far from the origin: keep the integer cell separate and
//       the float fraction in [0, 1), so the hash stays exact.
// Needs: NG_DIM, NG_ENTRY, NG_ENTRY_CELL, ng_noise_lattice().

#if NG_DIM == 1
float NG_ENTRY_CELL(int cell, float frac) {
  return ng_noise_lattice(ivec4(cell, 0, 0, 0), vec4(frac, 0.0, 0.0, 0.0));
}
float NG_ENTRY(float p) {
  float whole = floor(p);
  return NG_ENTRY_CELL(int(whole), p - whole);
}
#elif NG_DIM == 2
float NG_ENTRY_CELL(ivec2 cell, vec2 frac) {
  return ng_noise_lattice(ivec4(cell, 0, 0), vec4(frac, 0.0, 0.0));
}
float NG_ENTRY(vec2 p) {
  vec2 whole = floor(p);
  return NG_ENTRY_CELL(ivec2(whole), p - whole);
}
#elif NG_DIM == 3
float NG_ENTRY_CELL(ivec3 cell, vec3 frac) {
  return ng_noise_lattice(ivec4(cell, 0), vec4(frac, 0.0));
}
float NG_ENTRY(vec3 p) {
  vec3 whole = floor(p);
  return NG_ENTRY_CELL(ivec3(whole), p - whole);
}
#else
float NG_ENTRY_CELL(ivec4 cell, vec4 frac) { return ng_noise_lattice(cell, frac); }
float NG_ENTRY(vec4 p) {
  vec4 whole = floor(p);
  return NG_ENTRY_CELL(ivec4(whole), p - whole);
}
#endif
