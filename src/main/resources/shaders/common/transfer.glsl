// The per-channel quadratic transfer function of SPEC §4 (math.TransferFunction in Java), times
// the channel's opacity, without branches: coefficients = (scale, offset, alpha·qa, alpha·qb)
// from TransferFunction.shaderCoefficients, u = clamp(v·scale + offset, 0, 1) (offset =
// −dark·scale) and alpha·i = clamp(u·(alpha·qa·u + alpha·qb), 0, alpha). For dark < bright that
// is scale = 1/(bright − dark), qa = 2 − 4m, qb = 4m − 1 (u ≤ 0 gives 0, u ≥ 1 gives
// alpha·(qa + qb) = alpha); dark = bright, a step at dark, is the scale 2^100 (so that dark·scale
// is exact and v·scale − dark·scale has the sign of v − dark) with qa = 0, qb = 1. A software
// rasterizer runs every side of every branch, so the clamps cost less than the tests they replace.
//
// TRANSFER (render.ShadingForm.Transfer, chosen per frame where exact for every channel with any
// opacity): 0 as above; 1 (medium in [1/4, 3/4], or a step) without the outer clamp, which cannot
// act there; 2 (medium 0.5, dark < bright) alpha·clamp(u, 0, 1) as clamp(v·alpha·scale +
// alpha·offset, 0, alpha), the opacity folded into the first two coefficients.
#ifndef TRANSFER
#define TRANSFER 0
#endif

float transferOpacity(float v, vec4 coefficients, float alpha) {
#if TRANSFER == 2
  return clamp(v * coefficients.x + coefficients.y, 0.0, alpha);
#else
  float u = clamp(v * coefficients.x + coefficients.y, 0.0, 1.0);
#if TRANSFER == 1
  return u * (coefficients.z * u + coefficients.w);
#else
  return clamp(u * (coefficients.z * u + coefficients.w), 0.0, alpha);
#endif
#endif
}

// i itself, for the colour-map path (COLOR_MAPS), from coefficients without the opacity folded in:
// (scale, offset, qa, qb).
float transferIntensity(float v, vec4 coefficients) {
  float u = clamp(v * coefficients.x + coefficients.y, 0.0, 1.0);
  return clamp(u * (coefficients.z * u + coefficients.w), 0.0, 1.0);
}
