// Front-to-back raycaster implementing SPEC §3–4; the constants come from render.RaySetup,
// the same object the CPU reference renderer (render.CpuRenderer) marches with.
#include "../common/transfer.glsl"

// Compiled in by the loader (render.gl.GlRaycaster), one program per combination:
// CHANNELS (1…16), SKIP_EMPTY (0/1: empty-space skipping), CORRECT_OPACITY (0/1: sampleRate ≠ 1),
// MIP (0/1: maximum intensity projection instead of compositing), FETCH_ONLY (0/1: the cost
// floor the benchmarks measure against: the same rays and steps, one fetch a sample, no shading),
// BRICKED (0/1: a multiresolution frame, sampling bricks of finer levels from an atlas where its
// page table has one, bricked.glsl; without it the code compiled is that of an in-core image),
// FORM (0–2: how samples are composited, see composite), TRANSFER (0–2: transfer.glsl) and
// CORRECTION_DEGREE (0: the power; 3, 6 or 12: a fitted polynomial, correctionRatio), COLOR_MAPS
// (0/1: colour maps and gamma, see accumulate) and LABELS (0–4: label channels drawn as surfaces,
// see labelLayer), all chosen per frame from the channels' parameters by render.ShadingForm.
//
// Mesa's llvmpipe runs a shader on 8 pixels at once and executes every side of every branch
// (masked), so the loop body is what each step costs whatever its conditions: it holds the
// fetch, the transfer functions and the compositing. Per-ray work (the clip range, where the
// plane grid lies along the ray) is done once, outside it; empty-space skipping looks a brick up
// once every two samples, and GlRaycaster uses it only where enough bricks are empty to pay.
const int MAX_CHANNELS = 16;

uniform vec2 uViewport;          // frame width, height in pixels
uniform float uTanHalfFov;       // tan(15°)
uniform mat3 uEyeToWorld;        // R⁻¹
uniform mat3 uWorldToEye;        // R
uniform vec3 uTranslation;       // (pan_x, pan_y, d)
uniform vec3 uCameraWorld;       // camera position in world space
uniform vec3 uHalfExtents;       // volume box [-h, h]
uniform float uStep;             // Δ
uniform float uInvSampleRate;    // 1 / sampleRate
uniform float uSampleRate;       // sampleRate (FORM 1's stopping product)
uniform int uClipMode;           // 0 off, 1 behind-plane, 2 slice
uniform float uPlaneDepth;       // z_p
uniform vec2 uPlaneCentreXY;     // plane centre, eye x and y
uniform bool uGrid;
uniform float uGridSpacing;
uniform float uGridHalfWidth;
uniform float uGridOpacity;
uniform vec3 uGridColor;
uniform vec3 uBackground;
uniform float uTermination;      // rays stop once the transmittance is at most 1 − 0.99
uniform vec4 uColorAlpha[MAX_CHANNELS];  // colour, effective opacity (0 for hidden channels)
uniform vec4 uTransfer[MAX_CHANNELS];    // transfer coefficients times opacity (transfer.glsl)
uniform vec3 uOneColour;         // FORM 1: the colour of the one channel with any opacity
uniform sampler3D uVolume0;
uniform sampler3D uVolume1;
uniform sampler3D uVolume2;
uniform sampler3D uVolume3;
uniform usampler3D uOccupancy;   // per brick: 0 where every sample is transparent
uniform vec3 uVoxels;            // volume size in voxels

const float BRICK = 8.0;
#ifndef RUN
#define RUN 8
#endif
#ifndef BRICKED
#define BRICKED 0
#endif

#if BRICKED
#include "bricked.glsl"
// A fetch of one texture's channels at a sample: from the brick the lookup found, else the
// in-core volume.
#define FETCH(volume, atlas, tc) fetchBricked(volume, atlas, tc, brick)
#define LOOKUP(tc) BrickSample brick = brickLookup(tc)
#else
#define FETCH(volume, atlas, tc) texture(volume, tc)
#define LOOKUP(tc)
#endif

out vec4 fragColor;

#ifndef COLOR_MAPS
#define COLOR_MAPS 0
#endif
#if COLOR_MAPS
// Each channel's colour map as a row of 256 entries (its own colour throughout for "solid"), read
// with the linear filter at i·255, as math.ColorMap interpolates; and its gamma.
uniform sampler2D uLut;
uniform float uGamma[MAX_CHANNELS];
#endif

// Adds the channels of one texture to C_s (rgb) and to Π(1 − alpha·i) (transparency). The loop
// is unrolled and the channels past CHANNELS dropped at compile time; hidden channels (and label
// channels) have opacity 0 and add nothing.
void accumulate(vec4 values, int base, inout vec3 rgb, inout float transparency) {
  for (int k = 0; k < 4; k++) {
    int c = base + k;
    if (c < CHANNELS) {
#if COLOR_MAPS
      // SPEC §4: i raised to gamma, colour lut(i): C_s sums lut(i)·alpha·i.
      float i = transferIntensity(values[k], uTransfer[c]);
      i = i > 0.0 ? pow(i, uGamma[c]) : 0.0;
      vec3 colour = texture(uLut, vec2((i * 255.0 + 0.5) / 256.0,
          (float(c) + 0.5) / float(MAX_CHANNELS))).rgb;
      float ai = uColorAlpha[c].a * i;
      rgb += colour * ai;
#else
      float ai = transferOpacity(values[k], uTransfer[c], uColorAlpha[c].a);
      rgb += uColorAlpha[c].rgb * ai;
#endif
      transparency -= transparency * ai;  // · (1 − ai)
    }
  }
}

#ifndef LABELS
#define LABELS 0
#endif
#if LABELS
// Label channels (SPEC §4, docs/SPEC-NOTES.md "Label surfaces"; render.Labels in Java): their
// stored values, one channel per component, in an integer texture read at the nearest voxel; a
// surface sample is one whose id is drawn and differs from the previous sample's (or is the first
// of the ray's range), shaded by the normal of the region's boundary (central differences of the
// region's indicator over the six neighbours).
uniform usampler3D uLabels;
uniform sampler2D uLabelColors;  // per label slot, uLabelRows rows of 256 stored values: rgb, a drawn
uniform int uLabelRows;
uniform vec4 uLabelAlpha;        // per slot: the channel's opacity
uniform vec3 uNormalScale;       // N / (2h): voxel differences to world gradients
uniform vec3 uOutlineX;          // slice mode: texture-coordinate offsets of the outline test
uniform vec3 uOutlineY;

vec3 gDir;                       // the ray's unit direction (world)
vec4 gLabelPrevious = vec4(-1.0);  // per slot: the stored value of the region the ray is in, or −1

ivec3 nearestVoxel(vec3 tc) {
  return clamp(ivec3(floor(tc * uVoxels)), ivec3(0), ivec3(uVoxels) - 1);
}

uvec4 labelsAt(ivec3 q) {
  return texelFetch(uLabels, clamp(q, ivec3(0), ivec3(uVoxels) - 1), 0);
}

vec4 labelColor(int slot, uint s) {
  return texelFetch(uLabelColors, ivec2(int(s % 256u), slot * uLabelRows + int(s / 256u)), 0);
}

// The label surfaces at a sample: C_L (unclamped) and 1 − A_L; where live, the regions the ray is
// in move on.
void labelLayer(vec3 tc, bool live, out vec3 cl, out float tl) {
  ivec3 q = nearestVoxel(tc);
  uvec4 s = labelsAt(q);
  uvec4 xm = labelsAt(q - ivec3(1, 0, 0));
  uvec4 xp = labelsAt(q + ivec3(1, 0, 0));
  uvec4 ym = labelsAt(q - ivec3(0, 1, 0));
  uvec4 yp = labelsAt(q + ivec3(0, 1, 0));
  uvec4 zm = labelsAt(q - ivec3(0, 0, 1));
  uvec4 zp = labelsAt(q + ivec3(0, 0, 1));
  cl = vec3(0.0);
  tl = 1.0;
  for (int k = 0; k < 4; k++) {
    if (k < LABELS) {
      vec4 colour = labelColor(k, s[k]);
      bool shown = colour.a > 0.5;
      float v = float(s[k]);
      bool surface = shown && v != gLabelPrevious[k];
      gLabelPrevious[k] = live ? (shown ? v : -1.0) : gLabelPrevious[k];
      vec3 g = vec3(float(xm[k] == s[k]) - float(xp[k] == s[k]),
          float(ym[k] == s[k]) - float(yp[k] == s[k]),
          float(zm[k] == s[k]) - float(zp[k] == s[k])) * uNormalScale;
      float len = length(g);
      float shade = len > 0.0 ? 0.3 + 0.7 * abs(dot(g, gDir)) / len : 1.0;
      float a = surface && live ? uLabelAlpha[k] : 0.0;
      cl += colour.rgb * shade * a;
      tl *= 1.0 - a;
    }
  }
}

// Slice mode: the ids' colours at the plane's point, their outlines half as bright.
void labelSlice(vec3 tc, out vec3 cl, out float tl) {
  uvec4 s = labelsAt(nearestVoxel(tc));
  uvec4 a = labelsAt(nearestVoxel(tc - uOutlineX));
  uvec4 b = labelsAt(nearestVoxel(tc + uOutlineX));
  uvec4 c = labelsAt(nearestVoxel(tc - uOutlineY));
  uvec4 d = labelsAt(nearestVoxel(tc + uOutlineY));
  cl = vec3(0.0);
  tl = 1.0;
  for (int k = 0; k < 4; k++) {
    if (k < LABELS) {
      vec4 colour = labelColor(k, s[k]);
      bool edge = a[k] != s[k] || b[k] != s[k] || c[k] != s[k] || d[k] != s[k];
      float o = colour.a > 0.5 ? uLabelAlpha[k] : 0.0;
      cl += colour.rgb * (edge ? 0.5 : 1.0) * o;
      tl *= 1.0 - o;
    }
  }
}
#endif

// C_s (unclamped) and 1 − A_s at a point in texture coordinates. texture() rather than
// textureLod(): the textures have one level and linear min and mag filters, so the level chosen
// cannot matter, and Mesa's llvmpipe samples far faster without an explicit level.
void sampleAt(vec3 tc, out vec3 rgb, out float transparency) {
  rgb = vec3(0.0);
  transparency = 1.0;
  LOOKUP(tc);
  accumulate(FETCH(uVolume0, uAtlas0, tc), 0, rgb, transparency);
#if CHANNELS > 4  // 4 channels per texture
  accumulate(FETCH(uVolume1, uAtlas1, tc), 4, rgb, transparency);
#endif
#if CHANNELS > 8
  accumulate(FETCH(uVolume2, uAtlas2, tc), 8, rgb, transparency);
#endif
#if CHANNELS > 12
  accumulate(FETCH(uVolume3, uAtlas3, tc), 12, rgb, transparency);
#endif
}

vec3 toTexture(vec3 world) {
  return world / (2.0 * uHalfExtents) + 0.5;
}

float distanceToLine(float q) {
  float cells = q / uGridSpacing;
  return abs(cells - floor(cells + 0.5)) * uGridSpacing;
}

bool onGrid(vec3 world) {
  vec3 e = uWorldToEye * world + uTranslation;
  vec2 d = e.xy - uPlaneCentreXY;
  return distanceToLine(d.x) <= uGridHalfWidth || distanceToLine(d.y) <= uGridHalfWidth;
}

// One ray's samples in texture coordinates: sample k (at t0 + (k + 0.5)Δ) is at tcStart +
// k·tcStep. Kept this small on purpose: under llvmpipe every value live across the loop holds a
// vector register of 8 pixels, and more than the registers spill to memory on every step.
struct Ray {
  vec3 tcStart;
  vec3 tcStep;
};

vec3 sampleTc(Ray r, int k) {
  return r.tcStart + float(k) * r.tcStep;
}

#if SKIP_EMPTY
// Whether the brick holding sample k may hold a visible sample, and the first sample index past
// it (kNext), rounded so that an occupied brick's range never ends before its last sample and an
// empty brick's never reaches into the next brick.
bool brickAt(Ray r, int k, out int kNext) {
  vec3 p = sampleTc(r, k) * uVoxels - 0.5;  // voxel coordinates
  vec3 b = floor(clamp(p, vec3(0.0), uVoxels - 1.0) * (1.0 / BRICK));
  // Brick b spans voxel coordinates [8b, 8b + 8]; the ray leaves it through its far faces,
  // steps[axis] samples from here. Everything that does not depend on k is computed off the
  // chain from one sample's position to the next (the loop's latency).
  vec3 dp = r.tcStep * uVoxels;  // the voxel coordinates' change from one sample to the next
  bvec3 moving = notEqual(dp, vec3(0.0));
  vec3 invDp = mix(vec3(0.0), 1.0 / dp, moving);
  vec3 farSide = step(0.0, dp) * BRICK;
  vec3 steps = mix(vec3(1e9), (b * BRICK + farSide - p) * invDp, moving);
  float exit = min(min(min(steps.x, steps.y), steps.z), 1e9);
  bool occupied = texelFetch(uOccupancy, ivec3(b), 0).r != 0u;
  // A margin of a hundredth of a step against rounding: an occupied brick takes one sample too
  // many rather than one too few, an empty one skips one too few rather than one too many.
  kNext = k + max(1, int(ceil(exit + (occupied ? 0.01 : -0.01))));
  return occupied;
}
#endif

#if MIP
// C and A of a maximum intensity projection from each texture's per-component maximum over the
// ray's samples. The transfer function is monotonic (non-decreasing), so the largest output of
// the samples is the output of the largest value: one transfer function per pixel, not per sample.
vec4 projection(vec4 m0, vec4 m1, vec4 m2, vec4 m3) {
  vec3 rgb = vec3(0.0);
  float transparency = 1.0;
  accumulate(m0, 0, rgb, transparency);
#if CHANNELS > 4
  accumulate(m1, 4, rgb, transparency);
#endif
#if CHANNELS > 8
  accumulate(m2, 8, rgb, transparency);
#endif
#if CHANNELS > 12
  accumulate(m3, 12, rgb, transparency);
#endif
  return vec4(min(rgb, vec3(1.0)), 1.0 - transparency);
}

#if LABELS
// The label surfaces of a projection, composited front to back over its samples.
vec3 gLabelRgb = vec3(0.0);
float gLabelTransmittance = 1.0;
#endif

// Each texture component's largest value over samples kFrom ≤ k < kTo (or those of them in
// occupied bricks: the others have transfer-function output 0, which cannot raise a maximum).
void project(Ray r, int kFrom, int kTo, inout vec4 m0, inout vec4 m1, inout vec4 m2,
    inout vec4 m3) {
#if SKIP_EMPTY
  // Two samples a brick lookup (see composite); past the end, the second is sample kTo − 1 again.
  for (int k = kFrom; k < kTo;) {
    int kNext;
    bool occupied = brickAt(r, k, kNext);
    for (int j = 0; j < 2; j++) {
      vec3 tc = sampleTc(r, min(k + j, kTo - 1));
#else
  for (int k = kFrom; k < kTo; k++) {
    {
      vec3 tc = sampleTc(r, k);
#endif
      LOOKUP(tc);
#if LABELS
      // A repeated last sample (see above) meets the region it is in already: no surface.
      vec3 cl;
      float tl;
      labelLayer(tc, true, cl, tl);
      gLabelRgb += gLabelTransmittance * min(cl, vec3(1.0));
      gLabelTransmittance *= tl;
#endif
      m0 = max(m0, FETCH(uVolume0, uAtlas0, tc));
#if CHANNELS > 4
      m1 = max(m1, FETCH(uVolume1, uAtlas1, tc));
#endif
#if CHANNELS > 8
      m2 = max(m2, FETCH(uVolume2, uAtlas2, tc));
#endif
#if CHANNELS > 12
      m3 = max(m3, FETCH(uVolume3, uAtlas3, tc));
#endif
    }
#if SKIP_EMPTY
    k = occupied ? k + 2 : max(kNext, k + 2);
#endif
  }
}
#else
// How the samples are composited (FORM, chosen per frame by render.ShadingForm; each an exact
// rewrite of SPEC §4 where it is chosen, so that every form draws the same frame):
//  0: the formulas as written, C and A accumulated sample by sample;
//  1: one channel with any opacity, its colour uOneColour: C_s = colour·A_s for every sample
//     (colour and opacity ≤ 1, so the clamp never acts), C_s' = colour·A_s', and the colour sums
//     telescope to colour·(1 − T). Only Π(1 − A_s) is kept per sample, and the opacity
//     correction applies once per segment, to the product: Π (1 − A_s)^(1/sampleRate) =
//     (Π (1 − A_s))^(1/sampleRate);
//  2: at most four channels whose colours times opacities sum to at most 1 in each component,
//     so that the clamp of C_s never acts: C = Σ_c colour_c · W_c with W_c = Σ_s w_s·alpha_c·i_c,
//     w_s the sample's weight (T before it, times A_s'/A_s where corrected): one weight per
//     channel accumulated instead of three colour components.
#ifndef FORM
#define FORM 0
#endif

#ifndef CORRECTION_DEGREE
#define CORRECTION_DEGREE 0
#endif
#if CORRECT_OPACITY && CORRECTION_DEGREE > 0
// The correction's ratio A_s'/A_s for A_s = a (math.OpacityCorrection): a polynomial within
// float rounding of it over the frame's sample opacities, fitted and checked per frame, in place
// of a power and a division per sample.
uniform vec4 uCorrection[4];  // its coefficients c_0…c_CORRECTION_DEGREE

float correctionRatio(float a) {
  float g = uCorrection[CORRECTION_DEGREE / 4][CORRECTION_DEGREE % 4];
  for (int i = CORRECTION_DEGREE - 1; i >= 0; i--) {
    g = g * a + uCorrection[i / 4][i % 4];
  }
  return g;
}
#endif

// Each form's compositeAt (a sample at a point) and compositeValues (from the first texture's
// values, fetched ahead) composite one sample where `live` (the ray still going on and the sample
// inside the range) and leave the state as it was elsewhere: the condition gates one weight and
// the transmittance rather than every value the sample updates, fewer selects under llvmpipe.
#if FORM == 1
// The segment's Π(1 − A_s) times this sample's 1 − A_s.
void compositeAt(vec3 tc, bool live, inout float product) {
  vec3 cs;  // unused (the compiler drops it)
  float ts;
  sampleAt(tc, cs, ts);
  product *= live ? ts : 1.0;
}

void compositeValues(vec4 values, bool live, inout float product) {
  vec3 cs = vec3(0.0);  // unused
  float ts = 1.0;
  accumulate(values, 0, cs, ts);
  product *= live ? ts : 1.0;
}
#else
// A sample's weight (the factor of its C_s, or of its channels' alpha·i, in C) and the
// transmittance after it, from T before it and its 1 − A_s and A_s (whichever was built, the
// other taken from it: the compiler keeps what the form uses).
void weigh(float ts, float as, float transmittance, out float weight, out float after) {
#if CORRECT_OPACITY && CORRECTION_DEGREE > 0
  // A_s' = A_s·g(A_s); the weight T·A_s'/A_s is T·g(A_s) (a transparent sample adds 0).
  weight = transmittance * correctionRatio(as);
  after = transmittance - weight * as;
#elif CORRECT_OPACITY
  // A_s' = 1 − (1 − A_s)^(1/sampleRate), C_s' = C_s·A_s'/A_s; a transparent sample stays so
  // exactly (where C_s = 0 the scale does not matter).
  float tc = ts < 1.0 ? pow(ts, uInvSampleRate) : 1.0;
  weight = transmittance * (1.0 - tc) / max(1.0 - ts, 1e-30);
  after = transmittance * tc;
#else
  weight = transmittance;
  after = transmittance - transmittance * as;
#endif
}

#if FORM == 2
// A sample, from its channels' alpha·i, composited into the per-channel weights.
void compositeValues(vec4 values, bool live, inout vec4 weights, inout float transmittance) {
  vec4 ai = vec4(0.0);
  float as = 0.0;  // A_s = 1 − Π(1 − alpha_c·i_c), built as A += alpha·i·(1 − A)
  for (int c = 0; c < 4; c++) {
    if (c < CHANNELS) {
      ai[c] = transferOpacity(values[c], uTransfer[c], uColorAlpha[c].a);
      as += ai[c] * (1.0 - as);
    }
  }
  float weight;
  float after;
  weigh(1.0 - as, as, transmittance, weight, after);
  weights += (live ? weight : 0.0) * ai;
  transmittance = live ? after : transmittance;
}

void compositeAt(vec3 tc, bool live, inout vec4 weights, inout float transmittance) {
  LOOKUP(tc);
  compositeValues(FETCH(uVolume0, uAtlas0, tc), live, weights, transmittance);
}
#else
// A sample's C_s (unclamped) and 1 − A_s composited front to back into rgb and the transmittance.
void blend(vec3 cs, float ts, bool live, inout vec3 rgb, inout float transmittance) {
  float weight;
  float after;
  weigh(ts, 1.0 - ts, transmittance, weight, after);
  rgb += (live ? weight : 0.0) * min(cs, vec3(1.0));
  transmittance = live ? after : transmittance;
}

void compositeAt(vec3 tc, bool live, inout vec3 rgb, inout float transmittance) {
#if LABELS
  // The sample's label surfaces lie in front of its intensities, not corrected for the step.
  vec3 cl;
  float tl;
  labelLayer(tc, live, cl, tl);
  rgb += transmittance * min(cl, vec3(1.0));
  transmittance *= tl;
#endif
  vec3 cs;
  float ts;
  sampleAt(tc, cs, ts);
  blend(cs, ts, live, rgb, transmittance);
}

void compositeValues(vec4 values, bool live, inout vec3 rgb, inout float transmittance) {
  vec3 cs = vec3(0.0);
  float ts = 1.0;
  accumulate(values, 0, cs, ts);
  blend(cs, ts, live, rgb, transmittance);
}
#endif
#endif

// One texture, in-core: the compositing loop fetches its samples ahead (composite).
#define PREFETCH (CHANNELS <= 4 && !BRICKED && !LABELS)

// Composites samples kFrom ≤ k < kTo front to back into rgb and the transmittance (1 − A),
// stopping once A reaches the termination opacity.
void composite(Ray r, int kFrom, int kTo, inout vec3 rgb, inout float transmittance) {
#if FORM == 1
  // The ray goes on while T·product^(1/sampleRate) > the termination transmittance, that is
  // while product > (termination / T)^sampleRate: one power per segment.
  float product = 1.0;
#if CORRECT_OPACITY
  float productStop = pow(uTermination / transmittance, uSampleRate);
#else
  float productStop = uTermination / transmittance;
#endif
#define GOING_ON (product > productStop)
#define STATE product
#elif FORM == 2
  vec4 weights = vec4(0.0);
#define GOING_ON (transmittance > uTermination)
#define STATE weights, transmittance
#else
#define GOING_ON (transmittance > uTermination)
#define STATE rgb, transmittance
#endif
#if SKIP_EMPTY
  // One brick lookup every two samples. Both are taken (the second unless the ray ended or
  // stopped); where the brick of the first is empty, the march then jumps to its far side, so
  // only samples of empty bricks are left out, and those add exactly nothing. The lookup's
  // result decides where the next step starts, a chain of dependent operations that one sample
  // a lookup would make the loop wait on.
  for (int k = kFrom; k < kTo;) {
    int kNext;
    bool occupied = brickAt(r, k, kNext);
    compositeAt(sampleTc(r, k), true, STATE);
    compositeAt(sampleTc(r, min(k + 1, kTo - 1)), k + 1 < kTo && GOING_ON, STATE);
    if (!GOING_ON) {
      break;
    }
    k = occupied ? k + 2 : max(kNext, k + 2);
  }
#else
  // Four samples a termination test, each after the first taken only while the ray is still
  // going on (and inside the range): the same samples as a test after every one. A test that
  // can end the loop after each sample leaves llvmpipe's compiler one sample to schedule at a
  // time; four in a straight line cost a third less on 4 channels (docs/BENCHMARKS.md), eight
  // cost more again. With one texture the four fetches come first, off the compositing's chain
  // (a sample past the range is fetched where it would be, inside the box or clamped to its
  // edge, and not composited): 6–10 % less on 1 and 2 channels.
  for (int k = kFrom; k < kTo; k += 4) {
#if PREFETCH
    vec4 values[4];
    for (int j = 0; j < 4; j++) {
      values[j] = texture(uVolume0, sampleTc(r, k + j));
    }
#endif
    for (int j = 0; j < 4; j++) {
      bool live = j == 0 || (k + j < kTo && GOING_ON);
#if PREFETCH
      compositeValues(values[j], live, STATE);
#else
      compositeAt(sampleTc(r, min(k + j, kTo - 1)), live, STATE);
#endif
    }
    if (!GOING_ON) {
      break;
    }
  }
#endif
#if FORM == 1
#if CORRECT_OPACITY
  float after = transmittance * pow(product, uInvSampleRate);
#else
  float after = transmittance * product;
#endif
  rgb += (transmittance - after) * uOneColour;
  transmittance = after;
#elif FORM == 2
  for (int c = 0; c < 4; c++) {
    if (c < CHANNELS) {
      rgb += weights[c] * uColorAlpha[c].rgb;
    }
  }
#endif
#undef GOING_ON
#undef STATE
}
#endif

void main() {
  // Pixel (i, j) counted from the top-left; gl_FragCoord counts rows from the bottom.
  vec2 px = vec2(gl_FragCoord.x, uViewport.y - gl_FragCoord.y);
  vec3 dirEye = normalize(vec3((2.0 * px.x / uViewport.x - 1.0) * (uViewport.x / uViewport.y)
      * uTanHalfFov, (2.0 * px.y / uViewport.y - 1.0) * uTanHalfFov, 1.0));
  vec3 dir = normalize(uEyeToWorld * dirEye);
  vec3 origin = uCameraWorld;
#if LABELS
  gDir = dir;
#endif

  vec3 ta = (-uHalfExtents - origin) / dir;
  vec3 tb = (uHalfExtents - origin) / dir;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  float t0 = max(max(tmin.x, tmin.y), max(tmin.z, 0.0));
  float t1 = min(min(tmax.x, tmax.y), tmax.z);

  vec3 rgb = vec3(0.0);
  float transmittance = 1.0;  // 1 − A
  if (t1 > t0) {
    vec3 zRow = vec3(uWorldToEye[0][2], uWorldToEye[1][2], uWorldToEye[2][2]);
    float ez0 = dot(zRow, origin) + uTranslation.z;
    float ezd = dot(zRow, dir);
    float tPlane = ezd != 0.0 ? (uPlaneDepth - ez0) / ezd : -1.0;
    bool planeInside = tPlane >= 0.0 && tPlane >= t0 && tPlane <= t1;
    bool gridHere = uGrid && planeInside && onGrid(origin + tPlane * dir);

    if (uClipMode == 2) {
      if (planeInside) {
        float ts;
        sampleAt(toTexture(origin + tPlane * dir), rgb, ts);
        rgb = min(rgb, vec3(1.0));
        transmittance = ts;
#if LABELS
        vec3 cl;
        float tl;
        labelSlice(toTexture(origin + tPlane * dir), cl, tl);
        rgb = min(cl, vec3(1.0)) + tl * rgb;
        transmittance *= tl;
#endif
      }
      if (gridHere) {
        rgb = uGridOpacity * uGridColor + (1.0 - uGridOpacity) * rgb;
        transmittance *= 1.0 - uGridOpacity;
      }
    } else {
      Ray r;
      vec3 tcDir = dir / (2.0 * uHalfExtents);
      r.tcStart = toTexture(origin) + (t0 + 0.5 * uStep) * tcDir;
      r.tcStep = uStep * tcDir;
      int n = int(floor((t1 - t0) / uStep + 0.5));
#if FETCH_ONLY
      float sum = 0.0;
      for (int k = 0; k < n; k++) {
        sum += dot(texture(uVolume0, sampleTc(r, k)), vec4(1.0));
      }
      rgb = vec3(sum / float(max(n, 1)));
#else
      // The samples the clip mode keeps, kFrom ≤ k < kTo: behind-plane keeps those with
      // ez0 + t·ezd ≥ z_p, one end of the ray, found once per ray.
      int kFrom = 0;
      int kTo = n;
      if (uClipMode == 1) {
        float kPlane = (tPlane - t0) / uStep - 0.5;  // where sample k meets the plane
        if (ezd > 0.0) {
          kFrom = clamp(int(ceil(kPlane)), 0, n);
        } else if (ezd < 0.0) {
          kTo = clamp(int(floor(kPlane)) + 1, 0, n);
        } else if (ez0 < uPlaneDepth) {
          kTo = 0;
        }
      }
#if MIP
      vec4 m0 = vec4(0.0);
      vec4 m1 = vec4(0.0);
      vec4 m2 = vec4(0.0);
      vec4 m3 = vec4(0.0);
      project(r, kFrom, kTo, m0, m1, m2, m3);
      vec4 p = projection(m0, m1, m2, m3);
      rgb = p.rgb;
      transmittance = 1.0 - p.a;
#if LABELS
      // No depth order in a projection: the label surfaces lie over it.
      rgb = gLabelRgb + gLabelTransmittance * rgb;
      transmittance *= gLabelTransmittance;
#endif
      // No depth order in a projection: the grid lies over it, as over the slice sample.
      if (gridHere) {
        rgb = uGridOpacity * uGridColor + (1.0 - uGridOpacity) * rgb;
        transmittance *= 1.0 - uGridOpacity;
      }
#else
      // The grid is composited where the march passes the plane: before the first sample at
      // or beyond it, unless the ray stopped first.
      int kGrid = gridHere ? clamp(int(ceil((tPlane - t0) / uStep - 0.5)), kFrom, kTo) : kTo;
      composite(r, kFrom, kGrid, rgb, transmittance);
      if (gridHere && transmittance > uTermination) {
        rgb += transmittance * uGridOpacity * uGridColor;
        transmittance *= 1.0 - uGridOpacity;
        composite(r, kGrid, kTo, rgb, transmittance);
      }
#endif
#endif
    }
  }
  fragColor = vec4(clamp(rgb + transmittance * uBackground, 0.0, 1.0), 1.0);
}
