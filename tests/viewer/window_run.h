#pragma once
// Running texel-view in a real X window (a new Xvfb server) from a test, and what it printed.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace texel::test {

namespace fs = std::filesystem;

inline int runCommand(const std::string& command) {
    const int status = std::system((command + " > /dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string readText(const fs::path& file) {
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// texel-view with `args` in a window of a new Xvfb server; its own exit code, which the
// command writes to a file: xvfb-run's status would hide it behind xvfb-run's own set-up and
// clean-up (it exits 5 when removing its temporary folder fails, seen once under ctest -j2).
// Its stdout and stderr go to dir/texel-view.out and .err.
inline int runInWindow(const fs::path& dir, const std::string& args) {
    const fs::path code = dir / "texel-view.exit";
    fs::remove(code);
    runCommand("xvfb-run -a -s '-screen 0 640x480x24' sh -c \"" TEXEL_VIEW_EXE + args + " > " +
               (dir / "texel-view.out").string() + " 2> " + (dir / "texel-view.err").string() +
               "; echo \\$? > " + code.string() + "\"");
    std::ifstream in(code);
    int result = -1;
    in >> result;
    return result;
}

// The first number after `prefix` in `text` ("texel-view: panel: KEY=" -> the value set).
inline std::string after(const std::string& text, const std::string& prefix, const char* stop) {
    const size_t at = text.find(prefix);
    if (at == std::string::npos) return {};
    const size_t from = at + prefix.size();
    return text.substr(from, text.find_first_of(stop, from) - from);
}

inline bool haveXvfb() {
    return runCommand("command -v xvfb-run") == 0;
}

inline fs::path testDir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("texel_viewer_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace texel::test
