// The one exception type of Tessera's API. JSR-184 throws NullPointerException,
// IllegalArgumentException, IndexOutOfBoundsException, IllegalStateException and
// ArithmeticException; here they are one type with a code, and a message that
// names the call and the bad value: "Group::getChild(): index 5 out of range [0, 3)".
#pragma once

#include <stdexcept>
#include <string>

namespace tessera {

enum class ErrorCode {
    IllegalArgument,
    IndexOutOfBounds,
    IllegalState,
    NullPointer,
    Arithmetic,
    Io,        ///< a file could not be read or written
    BadInput,  ///< a file's content is malformed or unsupported (loaders)
};

class Error : public std::runtime_error {
public:
    Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
    ErrorCode code() const noexcept { return code_; }

private:
    ErrorCode code_;
};

/// Throws Error(code, message). Kept out of line so call sites stay small.
[[noreturn]] void raiseError(ErrorCode code, const std::string& message);

} // namespace tessera
