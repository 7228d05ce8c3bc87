// Sampling a multiresolution frame (raycast.frag with BRICKED 1): the lookup of
// render.BrickPages and render.BrickSampler, the CPU reference, in float.
//
// A sample at texture coordinate tc is at level-0 voxel coordinate p0; the page table (one
// entry per brick of the page level over the bounding box of the view's bricks) says which brick
// it reads: 0 none (the in-core volume), 1 an empty brick (0), else the brick's level + 1 in the
// top 5 bits and its atlas slot's x, y, z in 9 bits each (so no division finds the slot). The brick's level-L coordinate of p0, clamped to the
// level's voxel centres, less the brick's first voxel, plus the one-voxel apron, is its padded
// coordinate q in [0, 33]; the atlas holds the padded brick at slot·34, so the hardware's
// trilinear filter at texel centre slot·34 + q + 0.5 is the trilinear sample of the level.
const int MAX_LEVELS = 31;
const float PADDED = 34.0;

uniform sampler3D uAtlas0;       // the brick atlas, one texture per group of 4 channels
uniform sampler3D uAtlas1;
uniform sampler3D uAtlas2;
uniform sampler3D uAtlas3;
uniform usampler3D uPages;       // the page table
uniform vec3 uTcToLevel0Scale;   // p0 = tc·scale + offset
uniform vec3 uTcToLevel0Offset;
uniform vec3 uInvPageSpan;       // 1 / level-0 voxels per page cell, 1 / (32·f_S)
uniform vec3 uPageFactor;        // f_S
uniform ivec3 uPageOrigin;       // the table's first cell
uniform ivec3 uPageDims;         // its cells
uniform ivec3 uPageCells;        // bricks of the page level
uniform vec3 uInvLevelFactor[MAX_LEVELS];  // 1 / f_L
uniform vec3 uLevelMax[MAX_LEVELS];     // the level's last voxel centre, dims − 1
uniform vec3 uInvAtlasSize;      // 1 / atlas texels along x, y, z
uniform float uBrickScale;       // 65535 / the in-core volume's largest stored value

struct BrickSample {
  int mode;   // 0 the in-core volume, 1 an empty brick, 2 the atlas at atc
  vec3 atc;
};

BrickSample brickLookup(vec3 tc) {
  BrickSample s;
  s.mode = 0;
  s.atc = vec3(0.0);
  vec3 p0 = tc * uTcToLevel0Scale + uTcToLevel0Offset;
  ivec3 cell = clamp(ivec3(floor((p0 + 0.5) * uInvPageSpan)), ivec3(0), uPageCells - 1);
  ivec3 local = cell - uPageOrigin;
  if (any(lessThan(local, ivec3(0))) || any(greaterThanEqual(local, uPageDims))) {
    return s;
  }
  uint e = texelFetch(uPages, local, 0).r;
  if (e < 2u) {
    s.mode = int(e);
    return s;
  }
  int level = int(e >> 27u) - 1;
  vec3 slot = vec3(uvec3(e, e >> 9u, e >> 18u) & 511u);
  vec3 invF = uInvLevelFactor[level];
  vec3 pl = clamp((p0 + 0.5) * invF - 0.5, vec3(0.0), uLevelMax[level]);
  vec3 brick = floor((vec3(cell) + 0.5) * uPageFactor * invF);
  vec3 q = clamp(pl - 32.0 * brick + 1.0, vec3(0.0), vec3(PADDED - 1.0));
  s.atc = (slot * PADDED + q + 0.5) * uInvAtlasSize;
  s.mode = 2;
  return s;
}

// textureLod: the fetches lie in non-uniform control flow, where implicit derivatives are
// undefined (every texture has one level, so level 0 is what texture() would take).
vec4 fetchBricked(sampler3D volume, sampler3D atlas, vec3 tc, BrickSample b) {
  if (b.mode == 2) {
    return textureLod(atlas, b.atc, 0.0) * uBrickScale;
  }
  return b.mode == 1 ? vec4(0.0) : textureLod(volume, tc, 0.0);
}
