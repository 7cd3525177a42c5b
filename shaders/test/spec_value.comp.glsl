#version 460
// Writes its specialization constant, so a test can see the value a compute pipeline got.
layout(local_size_x = 1) in;
layout(constant_id = 0) const uint value = 0;

layout(set = 0, binding = 0) writeonly buffer Out {
    uint result;
};

void main() {
    result = value;
}
