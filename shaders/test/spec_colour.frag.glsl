#version 460
// One source, variants by specialization constant: the colour is chosen by `mode`, scaled by
// `scale`, with red and blue swapped when `swapRB`.
layout(constant_id = 0) const int mode = 0;
layout(constant_id = 1) const float scale = 1.0;
layout(constant_id = 2) const bool swapRB = false;

layout(location = 0) out vec4 outColour;

void main() {
    // Branches, not `mode == 1 ? vec3(..) : vec3(..)`: glslang makes that an OpSpecConstantOp
    // Select of vectors on a scalar condition, which lavapipe (Mesa 22.3) evaluates wrongly
    // (measured: components other than the first come out wrong).
    vec3 c = vec3(0.2);
    if (mode == 1) c = vec3(1.0, 0.0, 0.2);
    if (mode == 2) c = vec3(0.0, 1.0, 0.6);
    c *= scale;
    if (swapRB) c = c.bgr;
    outColour = vec4(c, 1.0);
}
