#pragma once
// The scene's distant environment (the top-level `[environment]` table, docs/scene.md): one
// latitude-longitude image or cross, or six cube faces, turned about +y, scaled, and drawn
// behind everything when `background` is set. What the keys mean is declared once here
// (environmentKeys(): the reader's known keys, the docs' rows and the doc test all use it).
//
// Directions: texel's world is right-handed, y up, the default camera looking down -Z. A face
// file is the picture seen from the cube's centre looking along its axis, upright: the four
// side faces have +y up; the +y face (looking up) has +z at its top, the -y face (looking down)
// -z at its top (both continue the -z face, which is "front"). The lat-long image's centre
// column looks down -Z, u grows towards +X (the picture seen from inside, not mirrored) and the
// top row is +Y: d(u, v) = (sin(pi v) sin(phi), cos(pi v), -sin(pi v) cos(phi)),
// phi = 2 pi (u - 0.5). docs/environment.md has the crosses' layouts.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace texel {

class TableReader; // engine/scene/toml_reader.h

// Cube faces in Vulkan's layer order: +X, -X, +Y, -Y, +Z, -Z.
enum class CubeFace { PosX, NegX, PosY, NegY, PosZ, NegZ };

struct Environment {
    enum class Source { None, File, Faces } source = Source::None;
    // Source::File: a lat-long image (2:1) or a cross (4:3 horizontal, 3:4 vertical), absolute.
    std::filesystem::path file;
    // Source::Faces: six files in CubeFace order, absolute (from `faces` or `faces_from`).
    std::array<std::filesystem::path, 6> faces;
    // Quarter turns clockwise that make each file the face texel's convention wants (a naming's
    // own habit: the rt/lf/up/dn/bk/ft skyboxes draw up and down turned); 0 for `faces`.
    std::array<uint8_t, 6> faceTurns{};
    // `faces_from`'s prefix, resolved (written back instead of the six files); empty otherwise.
    std::filesystem::path facesFrom;
    float rotation = 0;     // degrees about +y, counter-clockwise seen from above
    float intensity = 1;    // multiplies the environment's radiance, >= 0
    bool background = true; // drawn behind everything instead of output.background

    bool present() const { return source != Source::None; }
};

// One key of `[environment]`: its docs/scene.md row is
// "| `key` | type | default | doc |" (tests/unit/scene/environment_test.cpp compares them).
struct EnvironmentKey {
    std::string key, type, defaultValue, doc;
};
const std::vector<EnvironmentKey>& environmentKeys();

// The three face namings faces_from accepts, each six suffixes in CubeFace order:
// Vulkan's posx..negz, the common rt/lf/up/dn/bk/ft and the lecture's right/left/top/bottom/
// back/front. Front is -Z (what the default camera looks at), right is +X. The rt..ft skyboxes
// (Quake's habit, and ../shared/assets/cubemap_irrlicht) draw the up face with its top towards
// +x and the down face with its top towards -x: turned a quarter clockwise / anticlockwise.
struct CubeFaceNaming {
    std::array<std::string, 6> suffixes;
    std::array<uint8_t, 6> turns; // quarter turns clockwise to texel's convention
};
const std::vector<CubeFaceNaming>& cubeFaceNamings();

// The six files `prefix` names (prefix + suffix + an image extension) in the first naming with
// every face present, with that naming's turns. InputError naming the missing file when some
// naming is partly present, or naming the prefix when none is.
struct CubeFaceFiles {
    std::array<std::filesystem::path, 6> faces;
    std::array<uint8_t, 6> turns{};
};
CubeFaceFiles findCubeFaces(const std::filesystem::path& prefix);

// The `[environment]` table (its keys: environmentKeys()), paths resolved against `baseDir`.
// Exactly one of file, faces, faces_from; every named file must exist and be an image file
// (whether it decodes, and the faces' sizes, are checked when it is loaded:
// engine/render/environment_source.h).
Environment readEnvironment(const TableReader& r, const std::filesystem::path& baseDir);

} // namespace texel
