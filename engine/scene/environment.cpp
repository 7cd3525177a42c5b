#include "engine/scene/environment.h"

#include "engine/core/error.h"
#include "engine/io/load_image.h"
#include "engine/scene/scene_paths.h"
#include "engine/scene/technique_params.h"
#include "engine/scene/toml_reader.h"

#include <cmath>

namespace texel {

const std::vector<EnvironmentKey>& environmentKeys() {
    static const std::vector<EnvironmentKey> keys{
        {"file", "string", "—",
         "a latitude-longitude image (2:1; EXR/HDR linear, 8-bit files sRGB) or a cross of six "
         "faces (4:3 horizontal, 3:4 vertical; [layouts](environment.md)); relative to the scene "
         "file's folder, absolute or `assets:REL`"},
        {"faces", "array of 6 strings", "—",
         "the cube's faces in the order +x, −x, +y, −y, +z, −z, each the square picture seen "
         "from the centre along that axis (sides +y up, +y face +z up, −y face −z up); all the "
         "same size"},
        {"faces_from", "string", "—",
         "`folder/prefix`: the six files prefix + `posx`…`negz`, or `rt lf up dn bk ft`, or "
         "`right left top bottom back front`, each with an image extension (front = −z; the "
         "`rt`…`ft` skyboxes' up and down faces are turned a quarter, as Quake's and "
         "`assets:cubemap_irrlicht` draw them)"},
        {"rotation", "number", "`0`",
         "degrees about +y, counter-clockwise seen from above; finite"},
        {"intensity", "number", "`1`", "multiplies the environment's radiance, >= 0"},
        {"background", "boolean", "`true`",
         "draw the environment behind everything (instead of `output.background`)"},
    };
    return keys;
}

const std::vector<CubeFaceNaming>& cubeFaceNamings() {
    // CubeFace order: +X, -X, +Y, -Y, +Z, -Z; front is -Z, so "back" / "bk" is +Z.
    static const std::vector<CubeFaceNaming> namings{
        {{"posx", "negx", "posy", "negy", "posz", "negz"}, {0, 0, 0, 0, 0, 0}},
        {{"rt", "lf", "up", "dn", "bk", "ft"}, {0, 0, 1, 3, 0, 0}},
        {{"right", "left", "top", "bottom", "back", "front"}, {0, 0, 0, 0, 0, 0}},
    };
    return namings;
}

namespace {

// prefix + suffix + the first image extension that exists, or empty.
std::filesystem::path existingFace(const std::filesystem::path& prefix, const std::string& suffix) {
    for (const char* ext : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".exr", ".hdr"}) {
        std::filesystem::path p = prefix;
        p += suffix + ext;
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec)) return p;
    }
    return {};
}

} // namespace

CubeFaceFiles findCubeFaces(const std::filesystem::path& prefix) {
    for (const CubeFaceNaming& naming : cubeFaceNamings()) {
        CubeFaceFiles files;
        files.turns = naming.turns;
        int found = 0;
        for (size_t f = 0; f < 6; ++f)
            found += !(files.faces[f] = existingFace(prefix, naming.suffixes[f])).empty();
        if (found == 6) return files;
        if (found > 0)
            for (size_t f = 0; f < 6; ++f)
                if (files.faces[f].empty())
                    throw InputError("missing cube face '" + prefix.string() + naming.suffixes[f] +
                                     ".*' (the other faces of that naming exist)");
    }
    throw InputError("no cube faces '" + prefix.string() +
                     "{posx..negz | rt,lf,up,dn,bk,ft | right,left,top,bottom,back,front}"
                     ".png/.jpg/...' found");
}

Environment readEnvironment(const TableReader& r, const std::filesystem::path& baseDir) {
    Environment env;
    const int sources = int(r.has("file")) + int(r.has("faces")) + int(r.has("faces_from"));
    if (sources != 1)
        r.failTable(sources == 0 ? "needs one of 'file', 'faces' or 'faces_from'"
                                 : "sets more than one of 'file', 'faces', 'faces_from'; give one");
    auto resolveImage = [&](std::string_view key, const std::string& text) {
        if (text.empty()) r.fail(key, "must not be empty");
        std::filesystem::path path;
        try {
            path = resolveScenePath(baseDir, text);
        } catch (const InputError& e) {
            r.fail(key, e.what());
        }
        const std::string bad = imageFileProblem(path);
        if (!bad.empty()) r.fail(key, "'" + path.string() + "': " + bad);
        return path;
    };
    std::string text;
    if (r.string("file", text)) {
        env.source = Environment::Source::File;
        env.file = resolveImage("file", text);
    }
    if (r.has("faces")) {
        const toml::array* a = r.at("faces").as_array();
        if (!a || a->size() != 6)
            r.fail("faces", "must be an array of six image paths (+x, -x, +y, -y, +z, -z)");
        for (size_t f = 0; f < 6; ++f) {
            const std::optional<std::string> s = a->get(f)->value<std::string>();
            if (!s) r.fail("faces", "must be an array of six image paths (strings)");
            env.faces[f] = resolveImage("faces", *s);
        }
        env.source = Environment::Source::Faces;
    }
    if (r.string("faces_from", text)) {
        if (text.empty()) r.fail("faces_from", "must not be empty");
        try {
            env.facesFrom = resolveScenePath(baseDir, text);
            const CubeFaceFiles files = findCubeFaces(env.facesFrom);
            env.faces = files.faces;
            env.faceTurns = files.turns;
        } catch (const InputError& e) {
            r.fail("faces_from", e.what());
        }
        env.source = Environment::Source::Faces;
    }
    if (r.number("rotation", env.rotation) && !std::isfinite(env.rotation))
        r.fail("rotation", "must be a finite number of degrees");
    if (r.number("intensity", env.intensity) && !(env.intensity >= 0))
        r.fail("intensity", "must be >= 0, got " + formatNumber(env.intensity));
    if (r.has("background")) {
        if (!r.at("background").is_boolean()) r.fail("background", "must be true or false");
        env.background = r.at("background").value<bool>().value();
    }
    return env;
}

} // namespace texel
