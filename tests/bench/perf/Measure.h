// Timing of tessera-bench-perf: a workload's frames on Tessera and on llvmpipe,
// alternated, and Tessera with 1 and 2 threads, alternated. Only the frame is
// timed — beginFrame … finish for Tessera, the operations and glFinish() for
// Mesa — never the target's upload or read-back or a texture upload.
#pragma once

#include "perf/Workload.h"

#include <rasterizer/Rasterizer.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tessera::bench::perf {

/// How far Tessera's picture is from llvmpipe's (RGBA8 channels).
struct ImageDiff {
    int maxAbs = 0;     ///< the largest channel difference
    double meanAbs = 0; ///< mean channel difference over all pixels
    double over8 = 0;   ///< share of pixels with some channel differing by more than 8
};

struct Measurement {
    std::vector<double> tesseraMs, mesaMs;    ///< the timed frames
    double tessera = 0, mesa = 0;             ///< their medians
    rast::FrameStats stats;                   ///< Tessera's last frame
    std::vector<rast::ProgramStats> programs; ///< the fragment programs of Tessera's last frame
    std::optional<ImageDiff> diff;            ///< empty when Mesa did not render
    double coverage = 0;                      ///< share of Tessera's pixels that differ from the clear colour
    std::string mesaError;             ///< Mesa refused the operations (std::invalid_argument): not timed
    std::optional<bool> matchesEngine; ///< models: the replay equals the engine's own picture
};

struct ThreadScaling {
    double oneMs = 0, twoMs = 0; ///< medians, 1 and 2 worker threads
    bool identical = false;      ///< colour, depth and stencil planes bit-identical
    double speedUp() const { return twoMs > 0 ? oneMs / twoMs : 0; }
};

class Bench {
  public:
    /// Tessera with 2 and 1 worker threads; `mesa` must be llvmpipe's. Each
    /// measurement is `warmup` untimed rounds, then at least `frames` timed ones,
    /// and more for a quick workload: enough that the faster renderer's timed
    /// frames add up to `minTimedMs` (at most 200 rounds; 0: exactly `frames`), as
    /// the median of a few 1-ms frames is at the mercy of a single scheduling delay.
    Bench(test::mesa::MesaReference& mesa, int warmup, int frames, double minTimedMs);

    /// Tessera (2 threads) and llvmpipe frame by frame, alternating which goes
    /// first.
    Measurement compare(const Workload& w);
    /// Tessera with 1 and with 2 threads, alternated the same way.
    ThreadScaling scaling(const Workload& w);

    /// compare() writes each workload's two pictures there as PNG (<id>-tessera.png,
    /// <id>-llvmpipe.png), to look at; empty: not written.
    void setImageDirectory(std::filesystem::path dir) { imageDir_ = std::move(dir); }

  private:
    test::mesa::MesaReference& mesa_;
    int timedFrames(double fastestMs) const;

    int warmup_, frames_;
    double minTimedMs_;
    std::filesystem::path imageDir_;
    rast::Rasterizer two_, one_;
};

} // namespace tessera::bench::perf
