#pragma once
// The two kinds of failure texel reports to users.
//  - InputError: the user's input is at fault (bad option, missing/corrupt file, unknown key).
//    Tools exit with code 2.
//  - Error: something failed at run time (a Vulkan call, an out-of-memory). Tools exit with 1.
// Both carry one line that names the file, key, option or call at fault.
#include <stdexcept>
#include <string>
#include <string_view>

namespace texel {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class InputError : public Error {
  public:
    using Error::Error;
};

// `text` made safe for a one-line message: newlines, tabs and other control characters become
// \n, \t, \xNN, and bytes that are not UTF-8 become \xNN; valid UTF-8 is kept as it is. Tools
// pass every message through it before printing, so a value, key, path or name from the user
// can never break the one-line contract.
std::string printable(std::string_view text);

// True when `text` is valid UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool isValidUtf8(std::string_view text);

} // namespace texel
