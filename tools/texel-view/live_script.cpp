#include "tools/texel-view/live_script.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"

#include <algorithm>
#include <charconv>
#include <sstream>

namespace texel {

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
            throw InputError(where + ": expected FRAME KEY=VALUE ... (FRAME a frame number from "
                                     "0), got '" + first + "'");
        if (frames && step.frame >= frames)
            throw InputError(where + ": frame " + first + " is never shown (--frames " +
                             std::to_string(frames) + " shows frames 0 to " +
                             std::to_string(frames - 1) + ")");
        for (std::string change; words >> change;) {
            if (change.find('=') == std::string::npos || change.front() == '=')
                throw InputError(where + ": expected KEY=VALUE, got '" + change + "'");
            step.changes.push_back(change);
        }
        if (step.changes.empty())
            throw InputError(where + ": frame " + first + " has no KEY=VALUE change");
        steps.push_back(std::move(step));
    }
    std::stable_sort(steps.begin(), steps.end(),
                     [](const ScriptStep& a, const ScriptStep& b) { return a.frame < b.frame; });
    return steps;
}

} // namespace texel
