#include "engine/core/input_file.h"

#include "engine/core/error.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <new>
#include <system_error>

#include <sys/stat.h>

namespace texel {

namespace fs = std::filesystem;

namespace {

std::mutex readMutex;
bool remembering = false;                             // under readMutex
std::map<std::string, InputFileRecord>& readFiles() { // by path as it was checked
    static std::map<std::string, InputFileRecord> files;
    return files;
}

bool identityOf(const fs::path& path, uintmax_t& device, uintmax_t& inode) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return false;
    device = uintmax_t(st.st_dev);
    inode = uintmax_t(st.st_ino);
    return true;
}

// Kept once per path; a long process that reads many files that are then deleted (a fuzzer, a
// test suite) drops the records of files that are gone, so the list stays as long as the
// files that still exist.
void recordRead(const fs::path& path, const char* what) {
    const std::lock_guard<std::mutex> lock(readMutex);
    if (!remembering) return;
    InputFileRecord r{path, what};
    if (!identityOf(path, r.device, r.inode)) return;
    auto& files = readFiles();
    files[path.string()] = r;
    if (files.size() < 1024) return;
    for (auto it = files.begin(); it != files.end();) {
        uintmax_t device = 0, inode = 0;
        const bool same = identityOf(it->second.path, device, inode) &&
                          device == it->second.device && inode == it->second.inode;
        it = same ? std::next(it) : files.erase(it);
    }
}

} // namespace

void rememberInputFilesRead(bool on) {
    const std::lock_guard<std::mutex> lock(readMutex);
    remembering = on;
}

std::vector<InputFileRecord> inputFilesRead() {
    const std::lock_guard<std::mutex> lock(readMutex);
    std::vector<InputFileRecord> list;
    for (const auto& [path, record] : readFiles())
        list.push_back(record);
    return list;
}

void checkInputFile(const fs::path& path, const char* what, uintmax_t maxBytes) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    // "No such file" only when that is why: a name too long or a folder not searchable says so.
    if (ec && st.type() != fs::file_type::not_found)
        throw InputError(path.string() + ": cannot open: " + ec.message());
    if (!fs::exists(st)) throw InputError(path.string() + ": no such file");
    if (fs::is_directory(st))
        throw InputError(path.string() + ": is a directory, not " + std::string(what));
    if (!fs::is_regular_file(st))
        throw InputError(path.string() + ": is not a regular file (a FIFO, device or socket), " +
                         "not " + std::string(what));
    const uintmax_t size = fs::file_size(path, ec);
    if (ec) throw InputError(path.string() + ": cannot read: " + ec.message());
    if (size > maxBytes)
        throw InputError(path.string() + ": " + std::to_string(size) +
                         " bytes, over the limit of " + std::to_string(maxBytes) + " bytes for " +
                         std::string(what));
    recordRead(path, what);
}

std::string readInputFile(const fs::path& path, const char* what, uintmax_t maxBytes) {
    checkInputFile(path, what, maxBytes);
    try {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw InputError(path.string() + ": cannot open: " + std::strerror(errno));
        std::string text(fs::file_size(path), '\0');
        in.read(text.data(), std::streamsize(text.size()));
        if (size_t(in.gcount()) != text.size())
            throw InputError(path.string() + ": cannot read " + std::string(what));
        return text;
    } catch (const std::bad_alloc&) {
        throw Error(path.string() + ": out of memory while loading " + std::string(what));
    }
}

} // namespace texel
