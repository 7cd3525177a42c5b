// LD_PRELOAD library for the CLI tests: rename(2) onto exactly the path in
// TEXEL_TEST_FAIL_RENAME_TO fails with EIO, as on a failing disk or a lost network file system,
// so a test can make one rename of an output commit fail after others have succeeded. Every
// other call goes to the C library's rename.
#include <dlfcn.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

extern "C" int rename(const char* from, const char* to) {
    using Rename = int (*)(const char*, const char*);
    static const Rename real = reinterpret_cast<Rename>(::dlsym(RTLD_NEXT, "rename"));
    const char* fail = std::getenv("TEXEL_TEST_FAIL_RENAME_TO");
    if (fail && *fail && to && std::strcmp(to, fail) == 0) {
        errno = EIO;
        return -1;
    }
    return real(from, to);
}
