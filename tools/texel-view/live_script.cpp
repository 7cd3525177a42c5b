#include "tools/texel-view/live_script.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"
#include "engine/io/save_image.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace texel {
namespace {

double number(std::istringstream& words, const std::string& where, const char* what) {
    std::string text;
    if (!(words >> text)) throw InputError(where + ": expected " + what);
    double v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        throw InputError(where + ": expected " + what + ", got '" + text + "'");
    return v;
}

void noMore(std::istringstream& words, const std::string& where, const std::string& command) {
    std::string extra;
    if (words >> extra)
        throw InputError(where + ": '" + extra + "' after " + command + "'s arguments");
}

std::string numberText(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

} // namespace

int scriptKey(const std::string& name) {
    if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
    if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
    if (name == "tab") return GLFW_KEY_TAB;
    if (name == "space") return GLFW_KEY_SPACE;
    if (name == "escape") return GLFW_KEY_ESCAPE;
    if (name.size() >= 2 && name[0] == 'f') {
        int n = 0;
        auto [end, ec] = std::from_chars(name.data() + 1, name.data() + name.size(), n);
        if (ec == std::errc() && end == name.data() + name.size() && n >= 1 && n <= 12)
            return GLFW_KEY_F1 + (n - 1);
    }
    return -1;
}

std::vector<ScriptStep> loadLiveScript(const std::filesystem::path& file, uint32_t frames) {
    const std::string text = readInputFile(file, "a --script file", 1u << 20);
    std::vector<ScriptStep> steps;
    std::istringstream lines(text);
    std::string line;
    for (uint32_t number = 1; std::getline(lines, line); ++number) {
        const std::string where = file.string() + ":" + std::to_string(number);
        if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
        std::istringstream words(line);
        std::string first;
        if (!(words >> first)) continue; // blank or comment
        ScriptStep step;
        step.where = where;
        auto [end, ec] = std::from_chars(first.data(), first.data() + first.size(), step.frame);
        if (ec != std::errc() || end != first.data() + first.size())
            throw InputError(where +
                             ": expected FRAME KEY=VALUE ... (FRAME a frame number from "
                             "0), got '" +
                             first + "'");
        if (frames && step.frame >= frames)
            throw InputError(where + ": frame " + first + " is never shown (--frames " +
                             std::to_string(frames) + " shows frames 0 to " +
                             std::to_string(frames - 1) + ")");
        std::string command;
        words >> command;
        if (command == "key") {
            step.action = ScriptAction::Key;
            std::string name;
            words >> name;
            step.key = scriptKey(name);
            if (step.key < 0)
                throw InputError(where + ": key '" + name +
                                 "' is unknown (a-z, 0-9, tab, space, f1-f12, escape)");
            noMore(words, where, "key");
        } else if (command == "click" || command == "drag") {
            step.action = command == "click" ? ScriptAction::Click : ScriptAction::Drag;
            const char* what = command == "click" ? "click X Y [DX DY]" : "drag DX DY";
            step.x = texel::number(words, where, what);
            step.y = texel::number(words, where, what);
            // A click may move while held (a drag of a panel widget): DX DY, both or neither.
            if (std::string dx; step.action == ScriptAction::Click && words >> dx) {
                std::istringstream one(dx);
                step.dx = texel::number(one, where, what);
                step.dy = texel::number(words, where, what);
            }
            const uint32_t held = step.dx != 0 || step.dy != 0 ? 2 : 1;
            if (step.action == ScriptAction::Click && frames && step.frame + held >= frames)
                throw InputError(where + ": a click at frame " + first + " is released at frame " +
                                 std::to_string(step.frame + held) + ", which is never shown");
            noMore(words, where, command);
        } else if (command == "resize") {
            step.action = ScriptAction::Resize;
            step.x = texel::number(words, where, "resize W H");
            step.y = texel::number(words, where, "resize W H");
            if (step.x < 1 || step.y < 1 || step.x > 8192 || step.y > 8192 ||
                step.x != std::floor(step.x) || step.y != std::floor(step.y))
                throw InputError(where + ": resize " + numberText(step.x) + " " +
                                 numberText(step.y) + ": a size is whole pixels, 1 to 8192");
            noMore(words, where, "resize");
        } else if (command == "frametime") {
            step.action = ScriptAction::FrameTime;
            // The frames averaged: the panel keeps the last 120 frames' times.
            step.x = 60;
            if (std::string count; words >> count) {
                std::istringstream one(count);
                step.x = texel::number(one, where, "frametime [FRAMES]");
                if (step.x < 1 || step.x > 120 || step.x != std::floor(step.x))
                    throw InputError(where + ": frametime " + numberText(step.x) +
                                     ": the frames averaged are 1 to 120");
            }
            noMore(words, where, command);
        } else if (command == "memory" || command == "minimize") {
            step.action = command == "memory" ? ScriptAction::Memory : ScriptAction::Minimize;
            noMore(words, where, command);
        } else if (command == "wait") {
            step.action = ScriptAction::Wait;
            step.x = texel::number(words, where, "wait MS [FILE]");
            if (step.x < 0 || step.x > 60000)
                throw InputError(where + ": wait " + numberText(step.x) +
                                 " ms is outside 0 to 60000");
            if (std::string file; words >> file) step.file = file;
            noMore(words, where, "wait");
        } else if (command == "view") {
            step.action = ScriptAction::View;
            std::string name;
            words >> name;
            const std::vector<std::string>& names = debugViewNames();
            const auto it = std::find(names.begin(), names.end(), name);
            if (it == names.end())
                throw InputError(where + ": view '" + name +
                                 "' is unknown (final, hdr, depth, shadow LAYER, image DRAW NAME "
                                 "LEVEL, sat DRAW)");
            step.view.view = DebugView(it - names.begin());
            const auto whole = [&](const char* what) {
                const double v = texel::number(words, where, what);
                if (v < 0 || v != std::floor(v) || v > 1e6)
                    throw InputError(where + ": " + what + " is a whole number from 0, got " +
                                     numberText(v));
                return uint32_t(v);
            };
            if (step.view.view == DebugView::Shadow) step.view.layer = whole("view shadow LAYER");
            if (step.view.view == DebugView::Sat) step.view.draw = whole("view sat DRAW");
            if (step.view.view == DebugView::Image) {
                step.view.draw = whole("view image DRAW NAME LEVEL");
                if (!(words >> step.view.image))
                    throw InputError(where + ": expected view image DRAW NAME LEVEL");
                step.view.level = whole("view image DRAW NAME LEVEL");
            }
            noMore(words, where, "view");
        } else if (command == "screenshot") {
            step.action = ScriptAction::Screenshot;
            std::string path;
            if (!(words >> path)) throw InputError(where + ": expected screenshot FILE.png");
            step.file = path;
            try {
                checkImageOutputPath(step.file);
            } catch (const InputError& e) {
                throw InputError(where + ": " + e.what());
            }
            if (step.file.extension() != ".png")
                throw InputError(where + ": a screenshot is a PNG (8-bit, as shown): '" + path +
                                 "'");
            noMore(words, where, "screenshot");
        } else {
            for (std::string change = command; !change.empty(); change.clear(), words >> change) {
                if (change.find('=') == std::string::npos || change.front() == '=')
                    throw InputError(where + ": expected KEY=VALUE, key, click, drag, resize, "
                                             "minimize, memory, frametime, wait, view or "
                                             "screenshot, got '" +
                                     change + "'");
                step.changes.push_back(change);
            }
            if (step.changes.empty())
                throw InputError(where + ": frame " + first + " has no KEY=VALUE change");
        }
        steps.push_back(std::move(step));
    }
    std::stable_sort(steps.begin(), steps.end(),
                     [](const ScriptStep& a, const ScriptStep& b) { return a.frame < b.frame; });
    return steps;
}

} // namespace texel
