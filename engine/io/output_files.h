#pragma once
// A run's output files, written all or none. Every destination is checked before anything is
// written (checkOutputPath); each file is written under a new, uniquely named temporary in its
// target's folder (OutputBatch::stage) and checked whole by its writer; only when every file of
// the run is written are they renamed over their targets (OutputBatch::commit), one by one; a
// rename that fails puts back the targets already replaced. A batch that is destroyed
// uncommitted removes its temporaries and the folders it created, so a failed run leaves every
// output path as it was. Not covered: a crash or power loss between the first and the last
// rename of a commit, which can leave some targets replaced and the others not, and backups
// (".NAME.old.XXXXXX") beside them.
//
// A target is replaced only when it is a regular file or absent: a directory, FIFO, device or
// socket at an output path is an InputError, never renamed over.
#include <filesystem>
#include <string>
#include <vector>

namespace texel {

// InputError naming `path` unless a file may be written there: the path is a regular file or
// absent, and its folder (or, when folders are to be created, the nearest existing ancestor)
// is a writable folder.
void checkOutputPath(const std::filesystem::path& path);

// An output never replaces an input. A file the run reads, named for messages: `what` is the
// key or option that names it ("mesh.0.material.texture", "the input image").
struct RunInput {
    std::string what;
    std::filesystem::path path;
};
// A planned output: `option` is what names it ("-o", "--graphviz", "--levels").
struct RunOutput {
    std::string option;
    std::filesystem::path path;
};
// InputError "OPTION PATH: is the same file as WHAT (PATH), which this run reads; ..." when an
// output that exists is the same file as one of `inputs` or of the files read so far
// (engine/core/input_file.h: inputFilesRead) -- by identity (st_dev and st_ino of what each path
// resolves to), so hard links, symbolic links and any spelling of the path are caught. Called by
// the tools where they plan their outputs, before any work; OutputBatch::stage checks each
// target against the files read so far again, so an input read later (one a loader finds
// itself) is never replaced either.
void checkOutputsAreNotInputs(const std::vector<RunOutput>& outputs,
                              const std::vector<RunInput>& inputs);

class OutputBatch {
  public:
    OutputBatch() = default;
    OutputBatch(const OutputBatch&) = delete;
    OutputBatch& operator=(const OutputBatch&) = delete;
    ~OutputBatch(); // removes what an uncommitted batch wrote

    // Checks `target`, creates its missing folders, and returns a new empty temporary file
    // beside it for the caller to write. Each target may be staged once per batch.
    std::filesystem::path stage(const std::filesystem::path& target);

    // Checks every target again, keeps each existing target under a backup name beside it (a
    // hard link, or a copy where there are none), then renames each temporary over its target.
    // If a rename fails, the targets already replaced are put back from their backups (or
    // removed, if they were absent) before the Error is thrown; on success the backups go.
    void commit();

  private:
    struct Staged {
        std::filesystem::path target, temp;
    };
    // Undoes renames 0..failed-1 and throws `why` (naming any target it could not restore).
    [[noreturn]] void rollBack(size_t failed, std::vector<std::filesystem::path>& backups,
                               const std::string& why);
    std::vector<Staged> staged_;
    std::vector<std::filesystem::path> createdFolders_; // in creation order
    bool committed_ = false;
};

// Stages `text` as the contents of `target`, every byte checked written (a full disk or a
// file-size limit is an Error naming the target).
void stageTextFile(OutputBatch& batch, const std::filesystem::path& target,
                   const std::string& text);

} // namespace texel
