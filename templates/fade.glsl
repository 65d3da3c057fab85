// Fade curves: the interpolation weight along each axis.
// Needs: NG_FADE_QUINTIC or NG_FADE_CUBIC.

#if defined(NG_FADE_QUINTIC)
// 6t^5 - 15t^4 + 10t^3 (Perlin 2002): first and second derivatives vanish at
// t = 0 and 1, so the second derivative is continuous across cell faces.
float ng_fade(float t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
#else
// 3t^2 - 2t^3 (Perlin 1985): the second derivative jumps at cell faces.
float ng_fade(float t) { return t * t * (3.0 - 2.0 * t); }
#endif

// lerp(t, a, b) = a + t (b - a), Perlin's form, so that t = 0 returns a exactly.
float ng_lerp(float t, float a, float b) { return a + t * (b - a); }
vec4 ng_lerp(float t, vec4 a, vec4 b) { return a + t * (b - a); }
