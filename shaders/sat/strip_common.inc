// Included by the strip-path shaders of the integer SAT (strip_offsets, strips*; not a shader
// itself: the build compiles *.glsl only). The source's 8-bit texels, copied to a buffer,
// tightly packed row-major: four R8 texels or one RGBA8 texel per uint, read as uint or as
// uvec4 (where rows are whole uvec4s).
#extension GL_KHR_shader_subgroup_arithmetic : require
layout(local_size_x = 8) in;

#ifdef SOURCE_UVEC4
layout(set = 0, binding = 0) readonly buffer Source { uvec4 src4[]; };
#else
layout(set = 0, binding = 0) readonly buffer Source { uint src[]; };
#endif

layout(push_constant) uniform Params {
    int width;
    int height;
    uint channels; // 1 (R8, width % 4 == 0) or 4 (RGBA8)
    int strips;    // ceil(width / 32)
    int splitRow;  // RGBA8 tables: rows from here on are in a second binding (strips*4)
} pc;

// The four bytes of a uint, low byte first.
uvec4 bytes(uint v) { return uvec4(v & 0xffu, (v >> 8) & 0xffu, (v >> 16) & 0xffu, v >> 24); }
