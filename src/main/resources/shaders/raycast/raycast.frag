// Front-to-back raycaster implementing SPEC §3–4; the constants come from render.RaySetup,
// the same object the CPU reference renderer (render.CpuRenderer) marches with.
#include "../common/transfer.glsl"

// Compiled in by the loader (render.gl.GlRaycaster), one program per combination:
// CHANNELS (1…16), SKIP_EMPTY (0/1: empty-space skipping), CORRECT_OPACITY (0/1: sampleRate ≠ 1),
// MIP (0/1: maximum intensity projection instead of compositing).
const int MAX_CHANNELS = 16;

uniform vec2 uViewport;          // frame width, height in pixels
uniform float uTanHalfFov;       // tan(15°)
uniform mat3 uEyeToWorld;        // R⁻¹
uniform mat3 uWorldToEye;        // R
uniform vec3 uTranslation;       // (pan_x, pan_y, d)
uniform vec3 uCameraWorld;       // camera position in world space
uniform vec3 uHalfExtents;       // volume box [-h, h]
uniform float uStep;             // Δ
uniform float uSampleRate;
uniform int uClipMode;           // 0 off, 1 behind-plane, 2 slice
uniform float uPlaneDepth;       // z_p
uniform vec2 uPlaneCentreXY;     // plane centre, eye x and y
uniform bool uGrid;
uniform float uGridSpacing;
uniform float uGridHalfWidth;
uniform float uGridOpacity;
uniform vec3 uGridColor;
uniform vec3 uBackground;
uniform float uTermination;
uniform vec4 uColorAlpha[MAX_CHANNELS];  // colour, effective opacity
uniform vec3 uLevels[MAX_CHANNELS];      // dark, medium, bright
uniform sampler3D uVolume0;
uniform sampler3D uVolume1;
uniform sampler3D uVolume2;
uniform sampler3D uVolume3;
uniform usampler3D uOccupancy;   // per brick: 0 where every sample is transparent
uniform vec3 uVoxels;            // volume size in voxels

const float BRICK = 8.0;

out vec4 fragColor;

void accumulate(vec4 values, int base, inout vec3 rgb, inout float transparency) {
  for (int k = 0; k < 4; k++) {
    int c = base + k;
    if (c >= CHANNELS) {
      return;
    }
    float a = uColorAlpha[c].a;
    if (a == 0.0) {
      continue;
    }
    float ai = a * transferIntensity(values[k], uLevels[c]);
    rgb += uColorAlpha[c].rgb * ai;
    transparency *= 1.0 - ai;
  }
}

// C_s and A_s at a point in texture coordinates. texture() rather than textureLod(): the
// textures have one level and linear min and mag filters, so the level chosen cannot matter,
// and Mesa's llvmpipe samples far faster without an explicit level.
vec4 sampleAt(vec3 tc) {
  vec3 rgb = vec3(0.0);
  float transparency = 1.0;
  accumulate(texture(uVolume0, tc), 0, rgb, transparency);
#if CHANNELS > 4  // 4 channels per texture
  accumulate(texture(uVolume1, tc), 4, rgb, transparency);
#endif
#if CHANNELS > 8
  accumulate(texture(uVolume2, tc), 8, rgb, transparency);
#endif
#if CHANNELS > 12
  accumulate(texture(uVolume3, tc), 12, rgb, transparency);
#endif
  return vec4(min(rgb, vec3(1.0)), 1.0 - transparency);
}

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
#endif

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

// The brick holding the sample at ray distance t, the ray being vOrigin + t·vDir in voxel
// coordinates (invDir = 1 / vDir, 0 where vDir is 0): whether it is occupied (some sample in it
// may be visible), and the ray distance at which the ray leaves it.
bool brickAt(vec3 vOrigin, vec3 vDir, vec3 invDir, float t, out float exit) {
  vec3 b = floor(clamp(vOrigin + t * vDir, vec3(0.0), uVoxels - 1.0) / BRICK);
  // Brick b spans voxel coordinates [8b, 8b + 8]; the ray leaves it through its far faces.
  vec3 far = (b + step(0.0, vDir)) * BRICK;
  vec3 tFar = mix(vec3(1e30), (far - vOrigin) * invDir, notEqual(vDir, vec3(0.0)));
  exit = min(min(tFar.x, tFar.y), tFar.z);
  return texelFetch(uOccupancy, ivec3(b), 0).r != 0u;
}

void main() {
  // Pixel (i, j) counted from the top-left; gl_FragCoord counts rows from the bottom.
  vec2 px = vec2(gl_FragCoord.x, uViewport.y - gl_FragCoord.y);
  vec3 dirEye = normalize(vec3((2.0 * px.x / uViewport.x - 1.0) * (uViewport.x / uViewport.y)
      * uTanHalfFov, (2.0 * px.y / uViewport.y - 1.0) * uTanHalfFov, 1.0));
  vec3 dir = normalize(uEyeToWorld * dirEye);
  vec3 origin = uCameraWorld;

  vec3 ta = (-uHalfExtents - origin) / dir;
  vec3 tb = (uHalfExtents - origin) / dir;
  vec3 tmin = min(ta, tb);
  vec3 tmax = max(ta, tb);
  float t0 = max(max(tmin.x, tmin.y), max(tmin.z, 0.0));
  float t1 = min(min(tmax.x, tmax.y), tmax.z);

  vec4 acc = vec4(0.0);
  if (t1 > t0) {
    vec3 zRow = vec3(uWorldToEye[0][2], uWorldToEye[1][2], uWorldToEye[2][2]);
    float ez0 = dot(zRow, origin) + uTranslation.z;
    float ezd = dot(zRow, dir);
    float tPlane = ezd != 0.0 ? (uPlaneDepth - ez0) / ezd : -1.0;
    bool planeInside = tPlane >= 0.0 && tPlane >= t0 && tPlane <= t1;
    bool gridHere = uGrid && planeInside && onGrid(origin + tPlane * dir);

    if (uClipMode == 2) {
      if (planeInside) {
        acc = sampleAt(toTexture(origin + tPlane * dir));
      }
      if (gridHere) {
        acc.rgb = uGridOpacity * uGridColor + (1.0 - uGridOpacity) * acc.rgb;
        acc.a = uGridOpacity + (1.0 - uGridOpacity) * acc.a;
      }
    } else {
      int n = int(floor((t1 - t0) / uStep + 0.5));
      bool gridPending = gridHere;
      bool stopped = false;
      vec3 tcOrigin = toTexture(origin);
      vec3 tcDir = dir / (2.0 * uHalfExtents);
      vec3 vOrigin = tcOrigin * uVoxels - 0.5;
      vec3 vDir = tcDir * uVoxels;
      vec3 invDir = mix(vec3(0.0), 1.0 / vDir, notEqual(vDir, vec3(0.0)));
      float occupiedUntil = -1.0; // samples before this distance lie in a known occupied brick
#if MIP
      vec4 m0 = vec4(0.0);
      vec4 m1 = vec4(0.0);
      vec4 m2 = vec4(0.0);
      vec4 m3 = vec4(0.0);
#endif
      for (int k = 0; k < n; k++) {
        float t = t0 + (float(k) + 0.5) * uStep;
#if !MIP
        if (gridPending && t >= tPlane) {
          acc.rgb += (1.0 - acc.a) * uGridOpacity * uGridColor;
          acc.a += (1.0 - acc.a) * uGridOpacity;
          gridPending = false;
        }
#endif
        if (uClipMode == 1 && ez0 + t * ezd < uPlaneDepth) {
          continue;
        }
#if SKIP_EMPTY
        if (t >= occupiedUntil) {
          float exit;
          if (brickAt(vOrigin, vDir, invDir, t, exit)) {
            occupiedUntil = exit; // look again only once past this brick
          } else {
            // Jump to the first sample past the brick; a small margin keeps rounding from
            // skipping a sample of the next brick. Skipped samples are all transparent.
            int next = int(ceil((exit - t0) / uStep - 0.5 - 0.01));
            if (next > k) {
              k = next - 1;
            }
            continue;
          }
        }
#endif
#if MIP
        vec3 tc = tcOrigin + t * tcDir;
        m0 = max(m0, texture(uVolume0, tc));
#if CHANNELS > 4
        m1 = max(m1, texture(uVolume1, tc));
#endif
#if CHANNELS > 8
        m2 = max(m2, texture(uVolume2, tc));
#endif
#if CHANNELS > 12
        m3 = max(m3, texture(uVolume3, tc));
#endif
      }
      // No depth order in a projection: the grid lies over it, as over the slice sample.
      acc = projection(m0, m1, m2, m3);
      if (gridHere) {
        acc.rgb = uGridOpacity * uGridColor + (1.0 - uGridOpacity) * acc.rgb;
        acc.a = uGridOpacity + (1.0 - uGridOpacity) * acc.a;
      }
#else
        vec4 s = sampleAt(tcOrigin + t * tcDir);
#if CORRECT_OPACITY
        float a = 1.0 - pow(1.0 - s.a, 1.0 / uSampleRate);
        vec3 rgb = s.a > 0.0 ? s.rgb * (a / s.a) : vec3(0.0);
#else
        float a = s.a;
        vec3 rgb = s.rgb;
#endif
        acc.rgb += (1.0 - acc.a) * rgb;
        acc.a += (1.0 - acc.a) * a;
        if (acc.a >= uTermination) {
          stopped = true;
          break;
        }
      }
      if (gridPending && !stopped) {
        acc.rgb += (1.0 - acc.a) * uGridOpacity * uGridColor;
        acc.a += (1.0 - acc.a) * uGridOpacity;
      }
#endif
    }
  }
  fragColor = vec4(clamp(acc.rgb + (1.0 - acc.a) * uBackground, 0.0, 1.0), 1.0);
}
