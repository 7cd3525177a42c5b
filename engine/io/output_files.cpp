#include "engine/io/output_files.h"

#include "engine/core/error.h"
#include "engine/core/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <system_error>

namespace texel {
namespace {

namespace fs = std::filesystem;

fs::path folderOf(const fs::path& path) {
    return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// The temporary (".NAME.tmp.XXXXXX") and the backup (".NAME.old.XXXXXX") made beside a
// target have names this many bytes longer than the target's own.
constexpr size_t kSideNameExtra = 12;

// Every name in `path` must fit the folder's limit (NAME_MAX, 255 on Linux file systems), and
// the file's own name with room for the temporary's: checked here, before any work, rather
// than found when the temporary is created after a render.
void checkNameLengths(const fs::path& path, const fs::path& existingFolder) {
    const long limit = ::pathconf(existingFolder.c_str(), _PC_NAME_MAX);
    if (limit <= 0) return; // no limit the system will state
    for (const fs::path& part : path.parent_path())
        if (part.string().size() > size_t(limit))
            throw InputError(path.string() + ": the folder name " + part.string().substr(0, 16) +
                             "... is " + std::to_string(part.string().size()) +
                             " bytes; the file system allows " + std::to_string(limit));
    const size_t length = path.filename().string().size();
    if (length + kSideNameExtra > size_t(limit))
        throw InputError(path.string() + ": the file name is " + std::to_string(length) +
                         " bytes; the file system allows " + std::to_string(limit) +
                         ", and texel writes a temporary beside it whose name is " +
                         std::to_string(kSideNameExtra) + " bytes longer (at most " +
                         std::to_string(limit - long(kSideNameExtra)) + " bytes)");
}

// The permissions a file created by open(2) would get; mkstemp makes 0600.
mode_t defaultFileMode() {
    static const mode_t mode = [] {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        return mode_t(0666 & ~mask);
    }();
    return mode;
}

struct FileIdentity {
    dev_t device;
    ino_t inode;
    bool operator==(const FileIdentity&) const = default;
};

// What `path` resolves to (symbolic links followed), or nothing when it does not exist.
std::optional<FileIdentity> identityOf(const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return std::nullopt;
    return FileIdentity{st.st_dev, st.st_ino};
}

} // namespace

void checkOutputsAreNotInputs(const std::vector<RunOutput>& outputs,
                              const std::vector<RunInput>& inputs) {
    std::vector<RunInput> all = inputs;
    for (const InputFileRecord& r : inputFilesRead())
        all.push_back({r.what, r.path});
    for (const RunOutput& out : outputs) {
        const std::optional<FileIdentity> target = identityOf(out.path);
        if (!target) continue; // a new file replaces nothing
        for (const RunInput& in : all)
            if (identityOf(in.path) == target)
                throw InputError(out.option + " " + out.path.string() + ": is the same file as " +
                                 in.what + " (" + in.path.string() +
                                 "), which this run reads; an output never replaces an input");
    }
}

void checkOutputPath(const fs::path& path) {
    if (path.empty()) throw InputError("an output path is empty");
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st))
        throw InputError(path.string() + ": is a directory, not a file that can be written");
    if (fs::exists(st) && !fs::is_regular_file(st))
        throw InputError(path.string() +
                         ": is not a regular file (a FIFO, device or socket); only regular "
                         "files are replaced");
    // The folder, or the nearest ancestor that exists when folders are to be created.
    fs::path folder = folderOf(path);
    while (!fs::exists(folder, ec) && folder.has_parent_path() && folder.parent_path() != folder)
        folder = folder.parent_path();
    if (!fs::exists(folder, ec)) folder = ".";
    if (!fs::is_directory(folder, ec))
        throw InputError(path.string() + ": " + folder.string() + " is not a folder");
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError(path.string() + ": cannot write in folder " + folder.string() + ": " +
                         std::strerror(errno));
    checkNameLengths(path, folder);
}

OutputBatch::~OutputBatch() {
    if (committed_) return;
    std::error_code ec;
    for (const Staged& s : staged_)
        fs::remove(s.temp, ec);
    for (auto f = createdFolders_.rbegin(); f != createdFolders_.rend(); ++f)
        fs::remove(*f, ec); // only while empty
}

fs::path OutputBatch::stage(const fs::path& target) {
    checkOutputPath(target);
    checkOutputsAreNotInputs({{"output", target}}, {});
    for (const Staged& s : staged_)
        if (s.target == target) throw InputError(target.string() + ": written twice in one run");

    // Create the missing folders top-down, remembering them for the destructor.
    std::vector<fs::path> missing;
    std::error_code ec;
    for (fs::path f = folderOf(target); !f.empty() && !fs::exists(f, ec); f = f.parent_path()) {
        missing.push_back(f);
        if (!f.has_parent_path() || f.parent_path() == f) break;
    }
    for (auto f = missing.rbegin(); f != missing.rend(); ++f) {
        if (!fs::create_directory(*f, ec) && ec)
            throw Error(target.string() + ": cannot create folder " + f->string() + ": " +
                        ec.message());
        createdFolders_.push_back(*f);
    }

    // mkstemp creates the name exclusively: unique among threads, processes and leftovers.
    std::string name =
        (folderOf(target) / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
        throw Error(target.string() +
                    ": cannot create a temporary file beside it: " + std::strerror(errno));
    ::fchmod(fd, defaultFileMode());
    ::close(fd);
    staged_.push_back({target, name});
    return name;
}

namespace {

// A new hard link to `file` under a unique name beside it (".NAME.old.XXXXXX"), or, where the
// file system has no hard links, a copy; empty when neither can be made (errno says why).
fs::path keepBackup(const fs::path& file) {
    const std::string base = (folderOf(file) / ("." + file.filename().string() + ".old.")).string();
    // mkstemp's names are unique only as files it creates; link(2) needs a name that does not
    // exist, so the name is reserved, freed and linked, again if another process took it.
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = base + "XXXXXX";
        const int fd = ::mkstemp(name.data());
        if (fd < 0) return {};
        ::close(fd);
        ::unlink(name.c_str());
        if (::link(file.c_str(), name.c_str()) == 0) return name;
        if (errno == EEXIST) continue;
        std::error_code ec; // no hard links here (EPERM, ENOTSUP, EXDEV...): a copy will do
        if (fs::copy_file(file, name, fs::copy_options::overwrite_existing, ec)) return name;
        const int error = ec.value();
        ::unlink(name.c_str());
        errno = error;
        return {};
    }
    errno = EEXIST;
    return {};
}

} // namespace

void OutputBatch::commit() {
    // Again, just before: a target may have changed while the run was working.
    for (const Staged& s : staged_)
        checkOutputPath(s.target);
    // Every target that exists is kept under a backup name first (a hard link: the target
    // itself stays in place until its rename replaces it), so a rename that fails part-way can
    // put back the ones already replaced.
    std::vector<fs::path> backups(staged_.size());
    auto removeBackups = [&] {
        for (const fs::path& b : backups)
            if (!b.empty()) ::unlink(b.c_str());
    };
    for (size_t i = 0; i < staged_.size(); ++i) {
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(staged_[i].target, ec))) continue;
        backups[i] = keepBackup(staged_[i].target);
        if (backups[i].empty()) {
            const int error = errno;
            removeBackups();
            throw Error(
                staged_[i].target.string() +
                ": cannot keep the previous file while replacing it: " + std::strerror(error));
        }
    }
    for (size_t i = 0; i < staged_.size(); ++i) {
        if (::rename(staged_[i].temp.c_str(), staged_[i].target.c_str()) != 0)
            rollBack(i, backups,
                     staged_[i].target.string() + ": cannot replace file: " + std::strerror(errno));
    }
    committed_ = true;
    removeBackups();
}

void OutputBatch::rollBack(size_t failed, std::vector<fs::path>& backups, const std::string& why) {
    // Targets 0..failed-1 hold this run's files: each goes back to its backup (a rename, so
    // the old file returns whole, inode, permissions and all) or, if it was absent, is removed.
    std::string unrestored;
    for (size_t j = failed; j-- > 0;) {
        const fs::path& target = staged_[j].target;
        const bool ok = backups[j].empty() ? ::unlink(target.c_str()) == 0 || errno == ENOENT
                                           : ::rename(backups[j].c_str(), target.c_str()) == 0;
        if (ok) {
            backups[j].clear();
            continue;
        }
        unrestored += "; could not restore " + target.string() +
                      (backups[j].empty() ? std::string(" (it was absent)")
                                          : " (its previous file is " + backups[j].string() + ")") +
                      ": " + std::strerror(errno);
        backups[j].clear(); // kept for the user: it is the only copy of the old file
    }
    for (size_t j = failed; j < backups.size(); ++j)
        if (!backups[j].empty()) ::unlink(backups[j].c_str());
    // The temporaries (those renamed away are gone already) and created folders go with the
    // destructor.
    throw Error(why + (unrestored.empty()
                           ? "; the files already replaced were put back: every output is as it was"
                           : unrestored));
}

void stageTextFile(OutputBatch& batch, const fs::path& target, const std::string& text) {
    const fs::path temp = batch.stage(target);
    const int fd = ::open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw Error(target.string() + ": cannot write: " + std::strerror(errno));
    size_t done = 0;
    int error = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error = n < 0 ? errno : ENOSPC;
            break;
        }
        done += size_t(n);
    }
    if (::close(fd) != 0 && !error) error = errno;
    if (error)
        throw Error(target.string() + ": cannot write: " + std::strerror(error) +
                    " (disk full or file-size limit?)");
}

} // namespace texel
