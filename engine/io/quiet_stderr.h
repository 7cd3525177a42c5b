#pragma once
// Some image codecs print their own lines on stderr: libpng its "libpng error: ...", libjpeg
// its warnings ("Premature end of JPEG file") while it fills the rest of a truncated image with
// grey and reports success. texel promises one error line per failure, so while a decoder runs,
// stderr goes to an anonymous temporary file; captured() hands back what the codec said, so a
// warning can be treated as corrupt input and our own message can carry its text.
#include <cstdio>
#include <string>
#include <unistd.h>

namespace texel {

class QuietStderr {
  public:
    QuietStderr() {
        std::fflush(stderr);
        sink_ = std::tmpfile();
        saved_ = ::dup(STDERR_FILENO);
        if (saved_ >= 0 && sink_) ::dup2(::fileno(sink_), STDERR_FILENO);
    }
    ~QuietStderr() {
        restore();
        if (sink_) std::fclose(sink_);
    }
    QuietStderr(const QuietStderr&) = delete;
    QuietStderr& operator=(const QuietStderr&) = delete;

    // What the codecs wrote since construction (at most 4 KiB of it).
    std::string captured() {
        std::fflush(stderr);
        if (!sink_) return {};
        std::string text(4096, '\0');
        const ssize_t n = ::pread(::fileno(sink_), text.data(), text.size(), 0);
        text.resize(n > 0 ? size_t(n) : 0);
        return text;
    }

  private:
    void restore() {
        std::fflush(stderr);
        if (saved_ >= 0) {
            ::dup2(saved_, STDERR_FILENO);
            ::close(saved_);
            saved_ = -1;
        }
    }
    std::FILE* sink_ = nullptr;
    int saved_ = -1;
};

} // namespace texel
