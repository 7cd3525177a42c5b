#include "engine/mesh/gltf_accessors.h"

#include "engine/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>

namespace texel::gltf {
namespace {

// As OBJ coordinates (engine/core/input_file.h): beyond it, transforms overflow float.
constexpr float kMaxGltfValue = 1e9f;

size_t componentBytes(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0; // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

template <class T> T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// One component as a float (glTF 2.0 spec 3.11, "normalized" integers).
float componentValue(const unsigned char* p, int type, bool normalized) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? load<uint8_t>(p) / 255.0f : float(load<uint8_t>(p));
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return normalized ? std::max(load<int8_t>(p) / 127.0f, -1.0f) : float(load<int8_t>(p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return normalized ? load<uint16_t>(p) / 65535.0f : float(load<uint16_t>(p));
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return normalized ? std::max(load<int16_t>(p) / 32767.0f, -1.0f) : float(load<int16_t>(p));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return normalized ? float(double(load<uint32_t>(p)) / 4294967295.0)
                          : float(load<uint32_t>(p));
    }
    return 0;
}

// Where an accessor's elements are: the first byte and the stride, everything bounds-checked.
struct Span {
    const unsigned char* first = nullptr; // null: no buffer view (all zeros, spec 3.6.2.3)
    size_t stride = 0, elementBytes = 0;
};

// `bytes` bytes at `offset` in buffer view `index`, checked against the view and its buffer.
const unsigned char* viewBytes(const tinygltf::Model& model, int index, size_t offset, size_t bytes,
                               const std::function<void(const std::string&)>& fail) {
    if (index < 0 || size_t(index) >= model.bufferViews.size())
        fail("buffer view " + std::to_string(index) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[size_t(index)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        fail("buffer view " + std::to_string(index) + " names buffer " +
             std::to_string(view.buffer) + ", which does not exist");
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail("buffer view " + std::to_string(index) + " reaches past its buffer");
    if (offset > view.byteLength || bytes > view.byteLength - offset)
        fail(std::to_string(bytes) + " bytes at " + std::to_string(offset) +
             " reach past buffer view " + std::to_string(index) + " (" +
             std::to_string(view.byteLength) + " bytes)");
    return data.data() + view.byteOffset + offset;
}

Span locate(const tinygltf::Model& model, const tinygltf::Accessor& a, int components,
            const std::string& file, const std::string& where) {
    auto fail = [&](const std::string& why) { throw InputError(file + ": " + where + ": " + why); };
    const size_t cbytes = componentBytes(a.componentType);
    if (cbytes == 0) fail("component type " + std::to_string(a.componentType) + " is not valid");
    if (componentsOf(a.type) != components)
        fail("has " + std::to_string(componentsOf(a.type)) + " components per element, expected " +
             std::to_string(components));
    Span s;
    s.elementBytes = cbytes * size_t(components);
    if (a.bufferView < 0) return s;
    if (size_t(a.bufferView) >= model.bufferViews.size())
        fail("buffer view " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& view = model.bufferViews[size_t(a.bufferView)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        fail("its buffer view names buffer " + std::to_string(view.buffer) +
             ", which does not exist");
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail("buffer view " + std::to_string(a.bufferView) + " (" +
             std::to_string(view.byteLength) + " bytes at " + std::to_string(view.byteOffset) +
             ") reaches past its buffer's " + std::to_string(data.size()) + " bytes");
    s.stride = view.byteStride ? view.byteStride : s.elementBytes;
    if (s.stride < s.elementBytes)
        fail("byte stride " + std::to_string(s.stride) + " < element size");
    if (a.count > 0) {
        // Overflow-free: offset + (count - 1) * stride + element <= length.
        const size_t length = view.byteLength;
        const bool fits = a.byteOffset <= length && s.elementBytes <= length - a.byteOffset &&
                          (a.count - 1) <= (length - a.byteOffset - s.elementBytes) / s.stride;
        if (!fits)
            fail(std::to_string(a.count) + " elements at byte " + std::to_string(a.byteOffset) +
                 " reach past buffer view " + std::to_string(a.bufferView) + " (" +
                 std::to_string(length) + " bytes)");
    }
    s.first = data.data() + view.byteOffset + a.byteOffset;
    return s;
}

} // namespace

int componentsOf(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

const tinygltf::Accessor& accessorAt(const tinygltf::Model& model, int index,
                                     const std::string& file, const std::string& what) {
    if (index < 0 || size_t(index) >= model.accessors.size())
        throw InputError(file + ": " + what + ": accessor " + std::to_string(index) +
                         " does not exist (the file has " + std::to_string(model.accessors.size()) +
                         ")");
    return model.accessors[size_t(index)];
}

std::vector<float> readFloats(const tinygltf::Model& model, int index, int components,
                              const std::string& file, const std::string& what) {
    const tinygltf::Accessor& a = accessorAt(model, index, file, what);
    const std::string where = "accessor " + std::to_string(index) + " (" + what + ")";
    const Span s = locate(model, a, components, file, where);
    std::vector<float> out(a.count * size_t(components), 0.0f);
    const size_t cbytes = s.elementBytes / size_t(components);
    auto element = [&](const unsigned char* p, size_t i) {
        for (int c = 0; c < components; ++c) {
            const float v = componentValue(p + size_t(c) * cbytes, a.componentType, a.normalized);
            if (!std::isfinite(v))
                throw InputError(file + ": " + where + ": element " + std::to_string(i) + " is " +
                                 (std::isnan(v) ? "NaN" : "infinite"));
            if (std::abs(v) > kMaxGltfValue)
                throw InputError(file + ": " + where + ": element " + std::to_string(i) +
                                 " is beyond texel's limit of 1e9");
            out[i * size_t(components) + size_t(c)] = v;
        }
    };
    for (size_t i = 0; s.first && i < a.count; ++i)
        element(s.first + i * s.stride, i);
    if (a.sparse.isSparse) {
        // Sparse substitution (spec 3.6.2.3): `count` (index, value) pairs over the base,
        // indices strictly increasing, values tightly packed.
        auto fail = [&](const std::string& why) {
            throw InputError(file + ": " + where + ": sparse: " + why);
        };
        const int type = a.sparse.indices.componentType;
        const size_t ibytes = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                              : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                              : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                               : 0;
        if (ibytes == 0) fail("indices must be unsigned byte, short or int");
        if (a.sparse.count < 1 || size_t(a.sparse.count) > a.count)
            fail("count " + std::to_string(a.sparse.count) + " is not in 1.." +
                 std::to_string(a.count));
        const size_t n = size_t(a.sparse.count);
        if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
            fail("negative byte offset");
        const unsigned char* indices =
            viewBytes(model, a.sparse.indices.bufferView, size_t(a.sparse.indices.byteOffset),
                      n * ibytes, fail);
        const unsigned char* values =
            viewBytes(model, a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset),
                      n * s.elementBytes, fail);
        size_t previous = 0;
        for (size_t k = 0; k < n; ++k) {
            const unsigned char* p = indices + k * ibytes;
            const size_t i = ibytes == 1   ? load<uint8_t>(p)
                             : ibytes == 2 ? load<uint16_t>(p)
                                           : load<uint32_t>(p);
            if (i >= a.count || (k > 0 && i <= previous))
                fail("index " + std::to_string(k) + " is " + std::to_string(i) +
                     " (indices must increase and be below " + std::to_string(a.count) + ")");
            previous = i;
            element(values + k * s.elementBytes, i);
        }
    }
    return out;
}

std::vector<uint32_t> readIndices(const tinygltf::Model& model, int index, size_t vertexCount,
                                  const std::string& file, const std::string& what) {
    const tinygltf::Accessor& a = accessorAt(model, index, file, what);
    const std::string where = "accessor " + std::to_string(index) + " (" + what + ")";
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw InputError(file + ": " + where + ": indices must be unsigned byte, short or int");
    if (a.sparse.isSparse)
        throw InputError(file + ": " + where + ": sparse index accessors are not supported");
    const Span s = locate(model, a, 1, file, where);
    std::vector<uint32_t> out(a.count, 0);
    for (size_t i = 0; s.first && i < a.count; ++i) {
        const unsigned char* p = s.first + i * s.stride;
        out[i] = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? load<uint8_t>(p)
                 : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? load<uint16_t>(p)
                                                                             : load<uint32_t>(p);
    }
    for (size_t i = 0; i < out.size(); ++i)
        if (out[i] >= vertexCount)
            throw InputError(file + ": " + where + ": index " + std::to_string(i) + " is " +
                             std::to_string(out[i]) + ", but the primitive has " +
                             std::to_string(vertexCount) + " vertices");
    return out;
}

} // namespace texel::gltf
