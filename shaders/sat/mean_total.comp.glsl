#version 460
// Float SAT, before the scan, step 2 of 2: the image mean from the row means (one invocation).
layout(local_size_x = 1) in;

layout(set = 0, binding = 0) readonly buffer RowMeans { vec4 rowMeans[]; };
layout(set = 0, binding = 1) writeonly buffer Mean { vec4 mean; };

layout(push_constant) uniform Params {
    int width;
    int height;
} pc;

void main() {
    vec4 sum = vec4(0.0);
    for (int r = 0; r < pc.height; ++r) sum += rowMeans[r];
    mean = sum / float(pc.height);
}
