#pragma once
// The command-line options texel-render and texel-view share: which scene, how to change it,
// which device, validation. Both tools parse them the same way and report errors alike.
#include "engine/core/error.h"
#include "engine/scene/output_size.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

namespace texel {

struct SceneOptions {
    std::string scene = "default"; // a TOML file or a built-in scene name
    std::vector<std::string> sets; // --set KEY=VALUE, in order
    uint32_t width = 0, height = 0;
    std::string technique;
    std::string device;
    bool validate = false;

    // --set overrides plus those that --width, --height and --technique stand for.
    std::vector<std::string> overrides() const {
        std::vector<std::string> all = sets;
        if (width) all.push_back("output.width=" + std::to_string(width));
        if (height) all.push_back("output.height=" + std::to_string(height));
        if (!technique.empty()) all.push_back("technique=\"" + technique + "\"");
        return all;
    }
};

// Option values are text the scene reads as TOML, which must be UTF-8.
inline const CLI::Validator& utf8Text() {
    static const CLI::Validator v(
        [](std::string& s) {
            return isValidUtf8(s) ? std::string() : "not valid UTF-8: '" + s + "'";
        },
        "UTF-8");
    return v;
}

inline void addSceneOptions(CLI::App& app, SceneOptions& o) {
    app.add_option(
           "scene", o.scene,
           "scene TOML file, built-in scene name (see texel-render --list), or a glTF model "
           "(.gltf/.glb) rendered with a camera and key light made for it")
        ->capture_default_str();
    // The scene's range for output.width and output.height, checked here so that the error names
    // the option typed: overrides() turns the value into output.width=N, whose own error would
    // name that override instead. 0 would also mean "not given" below. Text that is not a
    // number is left to CLI11's conversion error (which names the option too).
    const CLI::Validator pixels(
        [](std::string& s) {
            const size_t first = s.find_first_not_of(' '), last = s.find_last_not_of(' ');
            const std::string digits =
                first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
            if (!digits.empty() && digits.find_first_not_of("0123456789") != std::string::npos)
                return std::string();
            uint64_t n = 0; // stays 0 for "" (CLI11 would read it as 0: not given)
            const std::errc ec = std::from_chars(digits.data(), digits.data() + digits.size(), n).ec;
            if (ec == std::errc() && n >= 1 && n <= kMaxOutputSize) return std::string();
            return "must be between 1 and " + std::to_string(kMaxOutputSize) + ", got " + digits;
        },
        "PIXELS");
    app.add_option("--width", o.width, "image width in pixels (overrides output.width)")
        ->check(pixels);
    app.add_option("--height", o.height, "image height in pixels (overrides output.height)")
        ->check(pixels);
    app.add_option("--technique", o.technique, "technique to render with (see texel-render --list)")
        ->check(CLI::Validator(
            [](std::string& s) { return s.empty() ? std::string("must not be empty") : ""; },
            "NAME"))
        ->check(utf8Text());
    app.add_option(
           "--set", o.sets,
           "override a scene key: KEY=VALUE, e.g. camera.fov=40; material.KEY=V sets KEY on "
           "every mesh's material (repeatable)")
        ->check(utf8Text());
    app.add_option("--device", o.device, "use the Vulkan device whose name contains NAME");
    app.add_flag(
        "--validate", o.validate,
        "enable the Khronos validation layer (with synchronization validation); exit 1 if it "
        "reports anything");
}

// Parses; returns -1 to go on, else the exit code (0 after --help, 2 for a usage error).
inline int parseCommandLine(CLI::App& app, int argc, char** argv, const char* tool) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::printf("%s", app.help().c_str());
        return 0;
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: %s (see --help)\n", tool, printable(e.what()).c_str());
        return 2;
    }
    return -1;
}

} // namespace texel
