// The per-channel quadratic transfer function of SPEC §4 (math.TransferFunction in Java).
// levels = (dark, medium, bright).
float transferIntensity(float v, vec3 levels) {
  float dark = levels.x;
  float bright = levels.z;
  if (bright <= dark) {
    return v > dark ? 1.0 : 0.0;
  }
  float u = (v - dark) / (bright - dark);
  if (u <= 0.0) {
    return 0.0;
  }
  if (u >= 1.0) {
    return 1.0;
  }
  float m = levels.y;
  return clamp((2.0 - 4.0 * m) * u * u + (4.0 * m - 1.0) * u, 0.0, 1.0);
}
