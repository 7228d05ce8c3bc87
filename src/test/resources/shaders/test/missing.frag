#include "not_there.glsl"
