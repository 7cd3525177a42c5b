#pragma once
// texel-render's sequences: numbered frames (out_0000.png, out_0001.png, ...) of one scene, each
// frame a batch of --set changes on top of the command line's, so a frame is a function of its
// number alone and a re-run frame is byte-identical (a renderer's frame after a live change
// equals a fresh renderer's of the changed scene: tests/conformance/live_changes_test).
//   --turntable N        the camera orbits its target about the camera's up axis in N equal
//                        steps: frame k has camera.position = target + R(360 k / N degrees)
//                        (position - target), counter-clockwise seen from above
//   --sweep KEY=A:B:N    a --set key from A to B in N steps: frame k has KEY = A + (B - A) k /
//                        (N - 1) (N = 1: A)
//   --frames I:J         only frames I to J (both included, from 0): a scheduler (GNU parallel, a
//                        Slurm array job) splits a sequence with no coordination
#include "engine/scene/scene.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace texel {

struct SequenceSpec {
    uint32_t turntable = 0; // steps; 0 = no turntable
    std::string sweep;      // KEY=A:B:N as given, or empty
    std::string frames;     // I:J as given, or empty
    bool any() const { return turntable || !sweep.empty() || !frames.empty(); }
};

// One frame of a sequence: its number and the --set changes that make it.
struct SequenceFrame {
    uint32_t index;
    std::vector<std::string> changes;
};

// The frames to render, in order: InputError (one line naming the option) for a bad spec, or
// both --turntable and --sweep, or --frames without either. `scene` is the loaded scene (the
// turntable's camera).
std::vector<SequenceFrame> planSequence(const SequenceSpec& spec, const Scene& scene);

// out.png -> out_0007.png (four digits at least).
std::filesystem::path sequenceFramePath(const std::filesystem::path& output, uint32_t index);

// A number as --set reads it back exactly (%.9g: a float's round trip).
std::string exactNumber(double v);

} // namespace texel
