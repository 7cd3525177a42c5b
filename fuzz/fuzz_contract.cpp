#include "fuzz/fuzz_contract.h"

#include <cstdlib>
#include <unistd.h>

namespace texel::fuzz {

namespace {

std::filesystem::path makeTempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/texel-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) violated("cannot create a private temporary folder");
    return pattern;
}

struct TempDir {
    std::filesystem::path path = makeTempDir();
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

} // namespace

const std::filesystem::path& privateTempDir() {
    static TempDir dir;
    return dir.path;
}

} // namespace texel::fuzz
