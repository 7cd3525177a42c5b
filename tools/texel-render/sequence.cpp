#include "tools/texel-render/sequence.h"

#include "engine/core/error.h"

#include <glm/gtc/matrix_transform.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>

namespace texel {
namespace {

// A whole number in [lo, hi] from all of `text`, or nullopt.
std::optional<uint64_t> wholeNumber(const std::string& text, uint64_t lo, uint64_t hi) {
    uint64_t v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
        return std::nullopt;
    return v;
}

std::optional<double> finiteNumber(const std::string& text) {
    double v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

constexpr uint32_t kMaxFrames = 100000;

} // namespace

std::string exactNumber(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

std::filesystem::path sequenceFramePath(const std::filesystem::path& output, uint32_t index) {
    char number[16];
    std::snprintf(number, sizeof number, "_%04u", index);
    std::filesystem::path path = output;
    path.replace_filename(output.stem().string() + number + output.extension().string());
    return path;
}

std::vector<SequenceFrame> planSequence(const SequenceSpec& spec, const Scene& scene) {
    if (spec.turntable && !spec.sweep.empty())
        throw InputError("--turntable and --sweep: give one of them (a sequence varies one thing)");
    std::vector<SequenceFrame> frames;
    if (spec.turntable) {
        if (spec.turntable > kMaxFrames)
            throw InputError("--turntable " + std::to_string(spec.turntable) + ": at most " +
                             std::to_string(kMaxFrames) + " steps");
        // In double, so the numbers a user would --set for one frame give that frame exactly.
        const glm::dvec3 target(scene.camera.target),
            offset = glm::dvec3(scene.camera.position) - target;
        const glm::dvec3 up = glm::normalize(glm::dvec3(scene.camera.up));
        for (uint32_t k = 0; k < spec.turntable; ++k) {
            const double angle = 2.0 * M_PI * double(k) / double(spec.turntable);
            const glm::dvec3 p = target + glm::dvec3(glm::rotate(glm::dmat4(1.0), angle, up) *
                                                     glm::dvec4(offset, 0.0));
            frames.push_back({k,
                              {"camera.position=[" + exactNumber(p.x) + "," + exactNumber(p.y) +
                               "," + exactNumber(p.z) + "]"}});
        }
    } else if (!spec.sweep.empty()) {
        const std::string where = "--sweep " + spec.sweep;
        const size_t eq = spec.sweep.find('=');
        if (eq == std::string::npos || eq == 0)
            throw InputError(where + ": expected KEY=A:B:N (e.g. material.height_scale=0:0.1:24)");
        const std::string key = spec.sweep.substr(0, eq), range = spec.sweep.substr(eq + 1);
        const size_t c1 = range.find(':'),
                     c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
        if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos)
            throw InputError(where + ": expected KEY=A:B:N (three fields after '=')");
        const std::optional<double> a = finiteNumber(range.substr(0, c1)),
                                    b = finiteNumber(range.substr(c1 + 1, c2 - c1 - 1));
        const std::optional<uint64_t> n = wholeNumber(range.substr(c2 + 1), 1, kMaxFrames);
        if (!a || !b) throw InputError(where + ": A and B are numbers (KEY=A:B:N)");
        if (!n)
            throw InputError(where + ": N is a whole number of steps from 1 to " +
                             std::to_string(kMaxFrames));
        for (uint32_t k = 0; k < *n; ++k) {
            const double t = *n == 1 ? 0.0 : double(k) / double(*n - 1);
            frames.push_back({k, {key + "=" + exactNumber(*a + (*b - *a) * t)}});
        }
    }
    if (spec.frames.empty()) return frames;
    const std::string where = "--frames " + spec.frames;
    if (frames.empty())
        throw InputError(where + ": a frame range needs a sequence (--turntable N or --sweep)");
    const size_t colon = spec.frames.find(':');
    const std::optional<uint64_t> i =
        colon == std::string::npos ? std::nullopt
                                   : wholeNumber(spec.frames.substr(0, colon), 0, kMaxFrames);
    const std::optional<uint64_t> j =
        colon == std::string::npos ? std::nullopt
                                   : wholeNumber(spec.frames.substr(colon + 1), 0, kMaxFrames);
    if (!i || !j)
        throw InputError(where + ": expected I:J, whole frame numbers from 0 (both included)");
    if (*i > *j || *j >= frames.size())
        throw InputError(where + ": the sequence has frames 0 to " +
                         std::to_string(frames.size() - 1) + "; I:J must lie within, I <= J");
    return std::vector<SequenceFrame>(frames.begin() + long(*i), frames.begin() + long(*j) + 1);
}

} // namespace texel
