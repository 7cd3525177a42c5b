#include "engine/core/input_file.h"

#include "engine/core/error.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <new>
#include <system_error>

namespace texel {

namespace fs = std::filesystem;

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
