#version 460
// The tessellation path's vertex shader: nothing to do. Each patch is one control point
// without attributes; the control and evaluation shaders know the patch by gl_PrimitiveID.
void main() {}
