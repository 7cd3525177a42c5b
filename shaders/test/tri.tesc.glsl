#version 460
// Passes the 3 control points through with one fixed tessellation level for every edge and
// the inside (a specialization constant: the test also builds level 1, i.e. no subdivision).
layout(vertices = 3) out;
layout(constant_id = 0) const float level = 4.0;

void main() {
    gl_out[gl_InvocationID].gl_Position = gl_in[gl_InvocationID].gl_Position;
    if (gl_InvocationID == 0) {
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = level;
        gl_TessLevelInner[0] = level;
    }
}
