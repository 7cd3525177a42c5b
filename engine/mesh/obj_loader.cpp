#include "engine/mesh/obj_loader.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/mesh/tangents.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <new>
#include <system_error>
#include <tuple>

namespace texel {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& problem) {
    std::string p = problem;
    std::replace(p.begin(), p.end(), '\n', ' ');
    while (!p.empty() && p.back() == ' ')
        p.pop_back();
    throw InputError(path.string() + ": " + p);
}

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
            ++j;
        if (j > i) out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

// The text both the check below and tinyobjloader read, so they cannot disagree on what a line
// holds: line ends made '\n' (tinyobjloader also ends a line at a lone '\r', which the check
// would have read as a space) and comments, '#' to the end of the line, removed (tinyobjloader
// only knows them at a line's start and reads "v #0 1e20" as the vertex (0, 1e20, 0), which a
// check skipping the comment never saw). A NUL byte, where tinyobjloader's C-string scanning
// would end a line early, is an InputError.
std::string normalizedObjText(const fs::path& path, const std::string& text) {
    std::string out;
    out.reserve(text.size());
    size_t lineNo = 1;
    bool inComment = false;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '\r') {
            if (i + 1 < text.size() && text[i + 1] == '\n') continue;
            c = '\n';
        }
        if (c == '\0')
            fail(path, "line " + std::to_string(lineNo) + ": a NUL byte (not an OBJ text file)");
        if (c == '\n') {
            ++lineNo;
            inComment = false;
        } else if (c == '#') {
            inComment = true;
        }
        if (!inComment) out.push_back(c);
    }
    return out;
}

// tinyobjloader reads "nan" and "inf" as 0 and wraps indices past 32 bits, so the text is
// checked here first, line by line, with the exact parsers of <charconv>: every number of a
// v/vn/vt line finite and within kMaxObjCoordinate, every index of an f/l/p line an integer
// that names an existing vertex, uv or normal (negative ones relative to the line, as in OBJ).
void checkObjText(const fs::path& path, std::string_view text) {
    enum Kind { Position, Uv, Normal };
    size_t total[3] = {0, 0, 0};
    for (int pass = 0; pass < 2; ++pass) {
        size_t seen[3] = {0, 0, 0};
        size_t lineNo = 0;
        for (size_t start = 0; start < text.size();) {
            size_t end = text.find('\n', start);
            if (end == std::string_view::npos) end = text.size();
            std::string_view line = text.substr(start, end - start);
            start = end + 1;
            ++lineNo;
            const std::vector<std::string_view> w = words(line);
            if (w.empty()) continue;
            const auto at = [&](const std::string& what) {
                fail(path, "line " + std::to_string(lineNo) + ": " + what);
            };
            const Kind kind = w[0] == "vt" ? Uv : w[0] == "vn" ? Normal : Position;
            if (w[0] == "v" || w[0] == "vt" || w[0] == "vn") {
                ++seen[kind];
                if (pass == 1) continue;
                for (size_t k = 1; k < w.size(); ++k) {
                    const std::string_view t = w[k].substr(w[k][0] == '+'); // from_chars: no '+'
                    double v = 0;
                    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
                    if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v))
                        at("'" + std::string(w[0]) + "' value '" + std::string(w[k]) +
                           "' is not a finite number");
                    if (std::abs(v) > kMaxObjCoordinate)
                        at("'" + std::string(w[0]) + "' value " + std::string(w[k]) +
                           " is beyond the limit of 1e9");
                }
            } else if (pass == 1 && (w[0] == "f" || w[0] == "l" || w[0] == "p")) {
                static const char* names[3] = {"vertex", "texture coordinate", "normal"};
                for (size_t k = 1; k < w.size(); ++k) {
                    // v, v/vt, v//vn, v/vt/vn
                    std::string_view rest = w[k];
                    for (int part = 0; part < 3 && !rest.empty(); ++part) {
                        const size_t slash = rest.find('/');
                        const std::string_view num = rest.substr(0, slash);
                        rest = slash == std::string_view::npos ? std::string_view()
                                                               : rest.substr(slash + 1);
                        if (num.empty() && part > 0) continue;
                        int64_t index = 0;
                        const auto [ptr, ec] =
                            std::from_chars(num.data(), num.data() + num.size(), index);
                        if (ec != std::errc() || ptr != num.data() + num.size() || index == 0)
                            at("face index '" + std::string(w[k]) + "' is not a valid index");
                        // Positive indices may refer ahead; negative ones count back from here.
                        const size_t count = index > 0 ? total[part] : seen[part];
                        const uint64_t magnitude = index > 0 ? uint64_t(index) : uint64_t(-index);
                        if (magnitude > count)
                            at("face index " + std::string(num) + " refers to a missing " +
                               names[part] + " (" + std::to_string(count) + " defined)");
                    }
                }
            }
        }
        std::copy(seen, seen + 3, total);
    }
}

} // namespace

Mesh loadObjText(const fs::path& path, const std::string& original) {
    const std::string text = normalizedObjText(path, original);
    checkObjText(path, text);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = path.parent_path().string();
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(text, "", config))
        fail(path, "cannot parse OBJ: " +
                       (reader.Error().empty() ? std::string("unknown error") : reader.Error()));

    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    size_t positionCount = attrib.vertices.size() / 3;
    size_t normalCount = attrib.normals.size() / 3;
    size_t uvCount = attrib.texcoords.size() / 2;

    Mesh mesh;
    mesh.name = path.stem().string();
    mesh.hasUVs = true;
    std::vector<bool> needsNormal; // per vertex: the file gave no usable normal
    std::map<std::tuple<int, int, int>, uint32_t> shared;

    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const tinyobj::mesh_t& m = shape.mesh;
        size_t offset = 0;
        for (size_t f = 0; f < m.num_face_vertices.size(); ++f) {
            size_t n = m.num_face_vertices[f];
            if (n != 3) { // lines/points or polygons tinyobj could not triangulate
                offset += n;
                continue;
            }
            for (size_t k = 0; k < 3; ++k) {
                const tinyobj::index_t& idx = m.indices[offset + k];
                if (idx.vertex_index < 0 || static_cast<size_t>(idx.vertex_index) >= positionCount)
                    fail(path, "face " + std::to_string(f + 1) + " of '" + shape.name +
                                   "' refers to a missing vertex (corrupt file)");
                if (idx.normal_index >= 0 && static_cast<size_t>(idx.normal_index) >= normalCount)
                    fail(path, "face " + std::to_string(f + 1) +
                                   " refers to a missing normal (corrupt file)");
                if (idx.texcoord_index >= 0 && static_cast<size_t>(idx.texcoord_index) >= uvCount)
                    fail(path, "face " + std::to_string(f + 1) +
                                   " refers to a missing texture coordinate (corrupt file)");
                if (idx.texcoord_index < 0) mesh.hasUVs = false;
                auto key = std::make_tuple(idx.vertex_index, idx.normal_index, idx.texcoord_index);
                auto [it, added] =
                    shared.try_emplace(key, static_cast<uint32_t>(mesh.vertices.size()));
                if (added) {
                    Vertex v;
                    bool missing = true;
                    size_t p = static_cast<size_t>(idx.vertex_index) * 3;
                    v.position = {attrib.vertices[p], attrib.vertices[p + 1],
                                  attrib.vertices[p + 2]};
                    if (idx.normal_index >= 0) {
                        size_t q = static_cast<size_t>(idx.normal_index) * 3;
                        glm::vec3 nv(attrib.normals[q], attrib.normals[q + 1],
                                     attrib.normals[q + 2]);
                        float len = glm::length(nv);
                        if (len > 0.0f && std::isfinite(len)) {
                            v.normal = nv / len;
                            missing = false;
                        }
                    }
                    if (idx.texcoord_index >= 0) {
                        size_t t = static_cast<size_t>(idx.texcoord_index) * 2;
                        v.uv = {attrib.texcoords[t],
                                1.0f - static_cast<float>(attrib.texcoords[t + 1])};
                    }
                    mesh.vertices.push_back(v);
                    needsNormal.push_back(missing);
                }
                mesh.indices.push_back(it->second);
            }
            offset += 3;
        }
    }
    if (mesh.indices.empty()) fail(path, "contains no triangles");
    for (const Vertex& v : mesh.vertices)
        if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) ||
            !std::isfinite(v.position.z))
            fail(path, "has a non-finite vertex position (corrupt file)");

    if (std::find(needsNormal.begin(), needsNormal.end(), true) != needsNormal.end()) {
        // Only vertices without a usable file normal take the generated one.
        Mesh generated = mesh;
        computeSmoothNormals(generated);
        for (size_t i = 0; i < mesh.vertices.size(); ++i)
            if (needsNormal[i]) mesh.vertices[i].normal = generated.vertices[i].normal;
    }
    if (!mesh.hasUVs)
        for (Vertex& v : mesh.vertices)
            v.uv = glm::vec2(0.0f);
    computeTangents(mesh);
    return mesh;
}

Mesh loadObj(const fs::path& path) {
    const std::string text = readInputFile(path, "an OBJ file", kMaxObjFileBytes);
    try {
        return loadObjText(path, text);
    } catch (const std::bad_alloc&) {
        throw Error(path.string() + ": out of memory while loading an OBJ file");
    }
}

} // namespace texel
