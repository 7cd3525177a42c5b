#pragma once
// What every fuzz target asserts, and the helpers they share. A loader given any input either
// throws InputError (the user's input is at fault: exit 2 in the tools) or returns a result
// that passes the target's stated checks; any other exception, or a failed check, aborts, so
// libFuzzer saves the input as a crash.
#include "engine/core/error.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace texel::fuzz {

[[noreturn]] inline void violated(const std::string& what) {
    std::fprintf(stderr, "fuzz contract violated: %s\n", what.c_str());
    std::abort();
}

inline void require(bool ok, const std::string& what) {
    if (!ok) violated(what);
}

// A number a loader hands on: finite, and within `limit` when one applies.
inline void requireFinite(double v, const std::string& what, double limit = 1e9) {
    if (!std::isfinite(v) || std::abs(v) > limit)
        violated(what + " = " + std::to_string(v) + " (not finite or beyond the limit)");
}

// Runs `body`; an InputError must say something, everything else that escapes is a violation.
template <class Body> void inputErrorOrValid(Body&& body) {
    try {
        body();
    } catch (const InputError& e) {
        require(*e.what() != '\0', "an InputError without a message");
    } catch (const std::exception& e) {
        violated(std::string("an exception other than InputError: ") + e.what());
    } catch (...) {
        violated("a non-standard exception");
    }
}

// The input cut at NUL bytes into at most `maxParts` parts (the last keeps any further NULs):
// how one fuzz input carries several strings (a TOML text and its --set overrides).
inline std::vector<std::string> splitAtNul(const uint8_t* data, size_t size, size_t maxParts) {
    std::vector<std::string> parts(1);
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == 0 && parts.size() < maxParts)
            parts.emplace_back();
        else
            parts.back().push_back(char(data[i]));
    }
    return parts;
}

// A folder of the process's own (mkdtemp under TMPDIR), removed at exit: where targets that
// need files put them, so parallel fuzzers and other users never share one.
const std::filesystem::path& privateTempDir();

} // namespace texel::fuzz
