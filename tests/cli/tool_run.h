#pragma once
// Running texel-render as a user would, for the CLI tests: its exit code and what it printed
// on stderr (stdout is dropped).
#include <sys/wait.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <string>

namespace texel::test {

struct ToolRun {
    int exitCode;
    std::string stderrText;
};

// Runs a shell command, capturing its stderr.
inline ToolRun runShell(const std::string& shellCommand) {
    const std::string command = shellCommand + " 2>&1 >/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    std::string text;
    std::array<char, 512> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
        text.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

inline ToolRun runTexelRender(const std::string& args) {
    return runShell(std::string(TEXEL_RENDER_EXE) + " " + args);
}

// texel-render under a file-size limit of `kib` KiB with SIGXFSZ ignored, so writes past it fail
// with EFBIG as on a full disk (`args` must not hold single quotes).
inline ToolRun runTexelRenderWithFileSizeLimit(unsigned kib, const std::string& args) {
    return runShell("bash -c 'trap \"\" XFSZ; ulimit -f " + std::to_string(kib) + "; exec " +
                    TEXEL_RENDER_EXE + " " + args + "'");
}

#ifdef TEXEL_FAIL_RENAME_LIB
// texel-render with every rename(2) onto `target` failing (EIO), by the preloaded library
// tests/cli/preload/fail_rename.cpp; in an instrumented build the sanitizer runtime is told not
// to insist on coming first. `target` and `args` must not hold single quotes.
inline ToolRun runTexelRenderFailingRenameTo(const std::string& target, const std::string& args) {
    return runShell(std::string("ASAN_OPTIONS=${ASAN_OPTIONS:-}:verify_asan_link_order=0 "
                                "LD_PRELOAD='") +
                    TEXEL_FAIL_RENAME_LIB + "' TEXEL_TEST_FAIL_RENAME_TO='" + target + "' " +
                    TEXEL_RENDER_EXE + " " + args);
}
#endif

// What texel itself wrote on stderr: every line but the sanitizer runtime's own, which begin
// "==PID==" (in an instrumented build, e.g. "==12==WARNING: invalid path to external
// symbolizer!" where llvm-symbolizer is missing). A sanitizer error still fails the run: it
// aborts (abort_on_error=1), so the exit code shows it.
inline std::string texelMessages(const std::string& stderrText) {
    std::string kept;
    size_t start = 0;
    while (start < stderrText.size()) {
        size_t end = stderrText.find('\n', start);
        end = end == std::string::npos ? stderrText.size() : end + 1;
        const std::string line = stderrText.substr(start, end - start);
        size_t digits = 2;
        while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits])))
            ++digits;
        const bool sanitizer =
            line.rfind("==", 0) == 0 && digits > 2 && line.compare(digits, 2, "==") == 0;
        if (!sanitizer) kept += line;
        start = end;
    }
    return kept;
}

inline size_t lineCount(const std::string& s) {
    size_t n = 0;
    for (char c : s)
        n += c == '\n';
    return n;
}

} // namespace texel::test
