// ScopedFlushDenormals: sets flush-to-zero and denormals-are-zero for the
// current thread while in scope, and restores the caller's mode on exit.
//
// Why: a denormal operand costs x86 cores up to ~100 cycles per operation, so a
// scene fed tiny values (1e-40) could run many times slower for no visible
// difference — every result the rasterizer stores is quantized far above the
// denormal range (8-bit colour, 16/24/32-bit depth, 1/256-pixel positions).
// Used around vertex processing and setup (Rasterizer::draw, on the caller's
// thread) and around tile rendering (TileExecutor, on the workers). The
// caller's own floating-point mode is never changed beyond those calls.
#pragma once

#if defined(__SSE__) || defined(__x86_64__) || defined(_M_X64)
#include <xmmintrin.h>
#define TESSERA_HAS_MXCSR 1
#endif

namespace tessera::rast {

class ScopedFlushDenormals {
public:
#if TESSERA_HAS_MXCSR
    // MXCSR bit 15 = FTZ (flush results), bit 6 = DAZ (treat inputs as zero).
    static constexpr unsigned FTZ_DAZ = 0x8040u;
    ScopedFlushDenormals() noexcept : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | FTZ_DAZ); }
    ~ScopedFlushDenormals() { _mm_setcsr(saved_); }

private:
    unsigned saved_;
#else
    ScopedFlushDenormals() noexcept = default; // other ISAs: no-op (documented in docs/stability.md)
#endif
public:
    ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
    ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;
};

} // namespace tessera::rast
