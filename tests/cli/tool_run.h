#pragma once
// Running texel-render as a user would, for the CLI tests: its exit code and what it printed
// on stderr (stdout is dropped).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace texel::test {

struct ToolRun {
    int exitCode;
    std::string stderrText;
};

inline ToolRun runTexelRender(const std::string& args) {
    const std::string command = std::string(TEXEL_RENDER_EXE) + " " + args + " 2>&1 >/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    std::string text;
    std::array<char, 512> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), pipe))
        text.append(buf.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

inline size_t lineCount(const std::string& s) {
    size_t n = 0;
    for (char c : s)
        n += c == '\n';
    return n;
}

} // namespace texel::test
