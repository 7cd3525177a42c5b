#version 460
// One level of a baked solid texture's 3D mip chain (passes/procedural/solid_volume.h): texel x
// of level l + 1 is the mean of level l's texels 2x and 2x + 1 on each axis (a 2x2x2 box);
// where a side of level l is odd, the last texel of the level above also takes 2x + 2 (a
// 3-tap box on that axis), so every texel of level l counts (a 1-texel side stays 1). Reads
// level l and stores level l + 1 through storage views of one level each. Built per volume
// format (VOLUME_FORMAT, as bake_solid.comp.glsl).
layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;

layout(set = 0, binding = 0, VOLUME_FORMAT) uniform readonly image3D source;
layout(set = 0, binding = 1, VOLUME_FORMAT) uniform writeonly image3D target;

// The taps along one axis: first source texel, count (1, 2 or 3).
ivec2 taps(int x, int sourceSize, int targetSize) {
    if (sourceSize == 1) return ivec2(0, 1);
    int count = (x == targetSize - 1 && (sourceSize & 1) == 1) ? 3 : 2;
    return ivec2(2 * x, count);
}

void main() {
    ivec3 size = imageSize(target);
    ivec3 i = ivec3(gl_GlobalInvocationID);
    if (any(greaterThanEqual(i, size))) return;
    ivec3 sourceSize = imageSize(source);
    ivec2 tx = taps(i.x, sourceSize.x, size.x), ty = taps(i.y, sourceSize.y, size.y),
          tz = taps(i.z, sourceSize.z, size.z);
    vec4 sum = vec4(0.0);
    for (int z = 0; z < tz.y; ++z)
        for (int y = 0; y < ty.y; ++y)
            for (int x = 0; x < tx.y; ++x)
                sum += imageLoad(source, ivec3(tx.x + x, ty.x + y, tz.x + z));
    imageStore(target, i, sum / float(tx.y * ty.y * tz.y));
}
