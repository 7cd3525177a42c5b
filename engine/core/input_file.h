#pragma once
// Every input file texel reads goes through here before it is opened: it must exist, be a
// regular file (a FIFO or device would block the reader or feed it without end) and be no
// larger than the documented limit of its kind (README, "Limits"). Running out of memory while
// a file is read becomes an Error naming the file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace texel {

// Documented input limits (README.md, "Limits").
inline constexpr uintmax_t kMaxSceneFileBytes = 4u << 20; // 4 MiB of TOML
inline constexpr uintmax_t kMaxObjFileBytes = 512u << 20; // 512 MiB of OBJ text
inline constexpr uintmax_t kMaxImageFileBytes = 1u << 30; // 1 GiB per image file
inline constexpr uint32_t kMaxImageDimension = 16384;     // texels per side, per the header
inline constexpr double kMaxObjCoordinate = 1e9;          // |v|, |vt|, |vn| components in an OBJ

// InputError "PATH: <problem>" unless `path` is a regular file of at most `maxBytes`;
// `what` names the kind in messages ("a scene file", "an OBJ file", "an image file").
void checkInputFile(const std::filesystem::path& path, const char* what, uintmax_t maxBytes);

// A file checkInputFile accepted, as it was then: its identity (st_dev, st_ino) and what it
// was read as. In a process that is one run of a tool (rememberInputFilesRead, which runTool
// turns on), every such file is recorded, so an output is never written over a file the run
// has read (engine/io/output_files.h: checkOutputsAreNotInputs and OutputBatch::stage compare
// by identity); a new kind of input that goes through checkInputFile is covered without
// further code. Off by default: a test suite or a fuzzer may well rewrite the files it reads.
struct InputFileRecord {
    std::filesystem::path path;
    std::string what; // "an OBJ file"
    uintmax_t device = 0, inode = 0;
};
void rememberInputFilesRead(bool on);
// Every file checkInputFile has accepted while remembering that still exists, each path once
// (thread-safe).
std::vector<InputFileRecord> inputFilesRead();

// checkInputFile, then the whole file; InputError if it cannot be read, Error if memory runs out.
std::string readInputFile(const std::filesystem::path& path, const char* what, uintmax_t maxBytes);

} // namespace texel
