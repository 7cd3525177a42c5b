#pragma once
// The two kinds of failure texel reports to users.
//  - InputError: the user's input is at fault (bad option, missing/corrupt file, unknown key).
//    Tools exit with code 2.
//  - Error: something failed at run time (a Vulkan call, an out-of-memory). Tools exit with 1.
// Both carry one line that names the file, key, option or call at fault.
#include <stdexcept>
#include <string>

namespace texel {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class InputError : public Error {
  public:
    using Error::Error;
};

} // namespace texel
