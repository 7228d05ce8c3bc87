// A fragment shader with an error on line 5 of this file, after an include.
#include "../common/transfer.glsl"
out vec4 fragColor;
void main() {
  fragColor = vec4(undeclaredVariable, 0.0, 0.0, 1.0);
}
