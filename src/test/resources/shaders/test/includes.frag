// line 1
#include "parts/part.glsl"
float afterInclude = 2.0;
