#pragma once
// Some image codecs (libpng) print their own "libpng error: ..." line on stderr before
// OpenImageIO reports the failure to us. texel promises one error line per failure, so while a
// decoder runs, stderr is pointed at /dev/null; our own message carries the decoder's text.
#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

namespace texel {

class QuietStderr {
  public:
    QuietStderr() {
        std::fflush(stderr);
        saved_ = ::dup(STDERR_FILENO);
        const int null = ::open("/dev/null", O_WRONLY);
        if (saved_ >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
        if (null >= 0) ::close(null);
    }
    ~QuietStderr() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            ::dup2(saved_, STDERR_FILENO);
            ::close(saved_);
        }
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

  private:
    int saved_ = -1;
};

} // namespace texel
