// The per-channel quadratic transfer function of SPEC §4 (math.TransferFunction in Java), times
// the channel's opacity, without branches: coefficients = (scale, offset, alpha·qa, alpha·qb)
// from TransferFunction.shaderCoefficients, u = clamp(v·scale + offset, 0, 1) (offset =
// −dark·scale) and alpha·i = clamp(u·(alpha·qa·u + alpha·qb), 0, alpha). For dark < bright that
// is scale = 1/(bright − dark), qa = 2 − 4m, qb = 4m − 1 (u ≤ 0 gives 0, u ≥ 1 gives
// alpha·(qa + qb) = alpha); dark = bright, a step at dark, is the scale 2^100 (so that dark·scale
// is exact and v·scale − dark·scale has the sign of v − dark) with qa = 0, qb = 1. A software
// rasterizer runs every side of every branch, so the clamps cost less than the tests they replace.
float transferOpacity(float v, vec4 coefficients, float alpha) {
  float u = clamp(v * coefficients.x + coefficients.y, 0.0, 1.0);
  return clamp(u * (coefficients.z * u + coefficients.w), 0.0, alpha);
}
