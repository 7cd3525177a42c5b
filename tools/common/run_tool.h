#pragma once
// How every tool reports a failure: the one place an error reaches the user. One line on
// stderr, "<tool>: <message>" with the message made printable (engine/core/error.h), so no
// value, path or name from the input can break it into several lines; exit 2 for an
// InputError, 1 for anything else, and never an uncaught exception.
#include "engine/core/error.h"
#include "engine/core/input_file.h"

#include <cstdio>
#include <exception>
#include <new>

namespace texel {

inline void reportError(const char* tool, const char* message) {
    std::fprintf(stderr, "%s: %s\n", tool, printable(message).c_str());
}

// The process is one run: every file it reads is kept from being overwritten by its outputs
// (engine/core/input_file.h).
template <class Body> int runTool(const char* tool, Body&& body) {
    rememberInputFilesRead(true);
    try {
        return body();
    } catch (const InputError& e) {
        reportError(tool, e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        reportError(tool, "out of memory");
        return 1;
    } catch (const std::exception& e) {
        reportError(tool, e.what());
        return 1;
    } catch (...) {
        reportError(tool, "unknown failure");
        return 1;
    }
}

} // namespace texel
