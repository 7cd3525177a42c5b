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
