#version 460
// Float SAT, before the scan, step 1 of 2: the mean of each row (one invocation per row).
// The image mean is subtracted from every texel so the table's values stay near zero and keep
// float32 precision (Hensley et al. 2005). Its exact value does not matter, only that the scan
// and the reader use the same one.
layout(local_size_x = 8) in;

layout(set = 0, binding = 0) uniform sampler2D source;
layout(set = 0, binding = 1) writeonly buffer RowMeans { vec4 rowMeans[]; };

layout(push_constant) uniform Params {
    int width;
    int height;
} pc;

void main() {
    int y = int(gl_GlobalInvocationID.x);
    if (y >= pc.height) return;
    vec4 sum = vec4(0.0);
    for (int x = 0; x < pc.width; ++x) sum += texelFetch(source, ivec2(x, y), 0);
    rowMeans[y] = sum / float(pc.width);
}
