// Argument checks for the M3G API. Each failure raises tessera::Error with a
// message in the house form "Class::method(): what went wrong".
#pragma once

#include <engine/Error.h>

#include <cmath>
#include <sstream>
#include <string>

namespace tessera::detail {

template <class... Args> std::string concat(const Args&... args) {
    std::ostringstream s;
    (s << ... << args);
    return s.str();
}

inline void checkArgument(bool ok, const char* call, const std::string& what) {
    if (!ok) raiseError(ErrorCode::IllegalArgument, concat(call, ": ", what));
}

inline void checkNotNull(const void* p, const char* call, const char* name) {
    if (!p) raiseError(ErrorCode::NullPointer, concat(call, ": ", name, " is null"));
}

inline void checkIndex(long long index, long long size, const char* call, const char* name = "index") {
    if (index < 0 || index >= size)
        raiseError(ErrorCode::IndexOutOfBounds,
                   concat(call, ": ", name, " ", index, " out of range [0, ", size, ")"));
}

inline void checkRange(float v, float lo, float hi, const char* call, const char* name) {
    if (!(v >= lo && v <= hi)) // also refuses NaN
        raiseError(ErrorCode::IllegalArgument,
                   concat(call, ": ", name, " ", v, " out of range [", lo, ", ", hi, "]"));
}

} // namespace tessera::detail
