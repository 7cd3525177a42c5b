// Included by the strip-path shaders of the integer SAT (strip_offsets, strips*; not a shader
// itself: the build compiles *.glsl only). The source's 8-bit texels, copied to a buffer,
// tightly packed row-major: four R8 texels or one RGBA8 texel per uint, read as uint or as
// uvec4 (where rows are whole uvec4s).
#extension GL_KHR_shader_subgroup_arithmetic : require
layout(local_size_x = 8) in;

// ACCESS_64 (the *_64 variants, devices with shaderInt64): 16-byte buffer elements are u64vec2,
// not uvec4: the same bytes in the same place, but two 64-bit accesses instead of four 32-bit
// ones (llvmpipe runs each component of a storage-buffer access as its own loop over the lanes).
#ifdef ACCESS_64
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#define VEC16 u64vec2
VEC16 to16(uvec4 v) { return u64vec2(packUint2x32(v.xy), packUint2x32(v.zw)); }
uvec4 from16(VEC16 v) { return uvec4(unpackUint2x32(v.x), unpackUint2x32(v.y)); }
#else
#define VEC16 uvec4
VEC16 to16(uvec4 v) { return v; }
uvec4 from16(VEC16 v) { return v; }
#endif

#ifdef SOURCE_UVEC4
layout(set = 0, binding = 0) readonly buffer Source { VEC16 src4[]; }; // read with from16()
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
