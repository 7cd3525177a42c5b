#pragma once
// Running texel-view in a real X window (a new Xvfb server) from a test, and what it printed.
#include "engine/io/load_image.h"
#include "engine/reference/compare.h"
#include "tests/viewer/xwd_image.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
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

// A panel widget's rectangle in window pixels, as --print-widgets printed it.
struct Rect {
    int x = 0, y = 0, w = 0, h = 0;
    int cx() const { return x + w / 2; }
    int cy() const { return y + h / 2; }
};

// The text of the n-th "[camera]" table the viewer printed (key C), up to its "far" line, or
// empty.
inline std::string cameraTable(const std::string& out, int n) {
    size_t at = 0;
    for (int i = 0; i <= n; ++i) {
        at = out.find("[camera]", at);
        if (at == std::string::npos) return {};
        at += 8;
    }
    return out.substr(at, out.find("far = ", at) - at);
}

// The rectangle printed for `key` ("texel-view: widget KEY X Y W H") in `text`, or all zeros.
inline Rect widgetIn(const std::string& text, const std::string& key) {
    std::istringstream in(after(text, "widget " + key + " ", "\n"));
    Rect r;
    in >> r.x >> r.y >> r.w >> r.h;
    return r;
}

// The same from a file of texel-view's output.
inline Rect widget(const fs::path& out, const std::string& key) {
    return widgetIn(readText(out), key);
}

// Pixels of `r` in `image` in the panel's error colour (255 110 90; antialiased text: its
// strongest pixels).
inline int errorColourPixels(const ImageData& image, const Rect& r) {
    int n = 0;
    for (int y = std::max(r.y, 0); y < r.y + r.h && y < int(image.height); ++y)
        for (int x = std::max(r.x, 0); x < r.x + r.w && x < int(image.width); ++x) {
            const uint8_t* p = image.data<uint8_t>() + (size_t(y) * image.width + x) * 4;
            n += p[0] > 200 && p[1] > 70 && p[1] < 150 && p[2] > 50 && p[2] < 130;
        }
    return n;
}

// How many channels differ between `a` and `b` (the same size) right of column `x0`: the picture
// beside the panel (which covers x 8-368).
inline int changedBeside(const ImageData& a, const ImageData& b, uint32_t x0) {
    int n = 0;
    for (uint32_t y = 0; y < a.height && y < b.height; ++y)
        for (uint32_t x = x0; x < a.width && x < b.width; ++x)
            for (int c = 0; c < 3; ++c)
                n += a.data<uint8_t>()[(size_t(y) * a.width + x) * 4 + c] !=
                     b.data<uint8_t>()[(size_t(y) * b.width + x) * 4 + c];
    return n;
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

// Starts `args` (stdout to `out` or /dev/null, stderr to /dev/null; fd 3 to `fd3` when given)
// with `env` ("NAME=VALUE", or empty) added to the environment; its PID, or -1.
inline pid_t spawn(const std::vector<std::string>& args, const std::string& env,
                   const fs::path& fd3, const fs::path& out = {}) {
    const pid_t pid = ::fork();
    if (pid != 0) return pid;
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1), ::dup2(null, 2);
    if (!out.empty()) ::dup2(::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
    if (!fd3.empty()) ::dup2(::open(fd3.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 3);
    if (!env.empty()) ::putenv(const_cast<char*>(env.c_str()));
    std::vector<char*> argv;
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
}

// Ends a process this test started, by its PID, and reaps it.
inline void stop(pid_t pid) {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
}

// Waits for a process this test started to end by itself; its exit code (-1 if signalled).
inline int exitCode(pid_t pid) {
    int status = 0;
    if (pid <= 0 || ::waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline bool haveScreenTools() {
    return runCommand("command -v Xvfb") == 0 && runCommand("command -v xwd") == 0;
}

// Waits up to a minute for `file` to exist and be non-empty (looked at every 50 ms: the viewer
// tests wait like this dozens of times).
inline bool waitForFile(const fs::path& file) {
    for (int i = 0; i < 1200 && (!fs::exists(file) || fs::file_size(file) == 0); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return fs::exists(file) && fs::file_size(file) > 0;
}

// The window's pixels in a screen dump: GLFW's window is at the screen's top left (no window
// manager under Xvfb), `like`'s size.
inline ImageData windowOf(const ImageData& screen, const ImageData& like) {
    ImageData window = ImageData::make(like.width, like.height, 4, PixelType::U8, ColorSpace::SRGB);
    for (uint32_t y = 0; y < like.height && y < screen.height; ++y)
        std::memcpy(window.data<uint8_t>() + size_t(y) * like.width * 4,
                    screen.data<uint8_t>() + size_t(y) * screen.width * 4,
                    size_t(std::min(like.width, screen.width)) * 4);
    return window;
}

// An Xvfb server of the test's own (a free display it picks, 640x480x24), stopped by its PID.
class XvfbServer {
  public:
    explicit XvfbServer(const fs::path& dir) : dir_(dir) {
        const fs::path display = dir / "display";
        pid_ = spawn({"Xvfb", "-displayfd", "3", "-screen", "0", "640x480x24", "-nolisten", "tcp"},
                     {}, display);
        if (pid_ > 0 && waitForFile(display))
            env_ = "DISPLAY=:" + std::to_string(std::stoi(readText(display)));
    }
    ~XvfbServer() { stop(pid_); }
    bool started() const { return !env_.empty(); }
    const std::string& env() const { return env_; } // "DISPLAY=:N"

    // texel-view `args` with a script of `steps` plus a screenshot to `shot` at frame
    // `frame` and Space (pause) at the next: the screen (xwd -root) while paused on that frame,
    // or an empty image when the screenshot or xwd failed. The present of the frame may reach
    // the server after its screenshot is written: the screen is read, and read again every
    // 100 ms until its window shows the screenshot, for 20 s at most (a loaded machine; then the
    // last read is returned, for the test to report). The viewer is stopped by its PID.
    ImageData screenWhilePaused(std::vector<std::string> args, const std::string& steps,
                                uint32_t frame, const fs::path& shot) {
        const fs::path script = dir_ / "screen-script.txt", root = dir_ / "root.xwd";
        fs::remove(shot);
        std::ofstream(script) << steps << frame << " screenshot " << shot.string() << "\n"
                              << frame + 1 << " key space\n";
        args.insert(args.begin(), TEXEL_VIEW_EXE);
        args.insert(args.end(), {"--script", script.string()});
        const pid_t view = spawn(args, env_, {});
        ImageData screen;
        if (view > 0 && waitForFile(shot)) {
            const ImageData frame = loadImage(shot);
            for (int i = 0; i < 200; ++i) {
                if (i > 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
                if (runCommand(env_ + " xwd -root -silent -out " + root.string()) != 0) {
                    screen = {};
                    break;
                }
                screen = readXwd(root);
                if (compareImages(windowOf(screen, frame), frame, 0.5 / 255.0).maxAbs == 0.0) break;
            }
        }
        stop(view);
        return screen;
    }

  private:
    fs::path dir_;
    pid_t pid_ = -1;
    std::string env_;
};

} // namespace texel::test
