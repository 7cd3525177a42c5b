#pragma once
// What texel-render was asked to do, parsed from its command line.
#include "tools/texel-render/sequence.h"

#include <string>
#include <vector>

namespace texel {

struct RenderCommand {
    std::string scene = "default"; // a TOML file or a built-in scene name
    std::string output = "texel.png";
    std::vector<std::string> overrides; // key=value, applied in order
    std::string device;
    bool validate = false;
    bool timings = false;
    bool exactTimings = false;
    bool dumpGraph = false;
    std::string graphvizFile; // write the compiled graph as graphviz dot here
    SequenceSpec sequence;    // numbered frames instead of one image (sequence.h)
};

// Renders as asked and writes the output file. Returns the process exit code; throws
// InputError (exit 2) or Error (exit 1) with one line for the user.
int runRender(const RenderCommand& command);

} // namespace texel
