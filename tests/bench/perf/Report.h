// The report of tessera-bench-perf: markdown (stdout, and docs/performance.md with
// --write-doc) and a bar chart of the ratios as SVG, written by hand.
#pragma once

#include "perf/Measure.h"
#include "perf/Workload.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tessera::bench::perf {

/// Where and how the numbers were taken.
struct Environment {
    std::string command;            ///< the command line that made the report
    std::string cpu;                ///< /proc/cpuinfo's model name
    int cpus = 0;                   ///< logical CPUs
    std::string renderer;           ///< Mesa's GL_RENDERER
    std::string glVersion;          ///< Mesa's GL_VERSION
    std::string date;               ///< UTC, ISO 8601
    std::string loadStart, loadEnd; ///< /proc/loadavg before and after
    double othersCpu =
        -1; ///< the share of the CPUs other processes used during the run (CpuLoad.h; −1: unknown)
    int width = 0, height = 0;
    int warmup = 0, frames = 0;
    bool shortMode = false;
};

/// One workload's results (scaling only for fill-bound workloads).
struct Row {
    const Workload* workload = nullptr;
    std::optional<Measurement> measurement; ///< empty: skipped
    std::optional<ThreadScaling> scaling;
    double othersCpu = -1; ///< the share of the CPUs other processes used while it was measured (−1: unknown)
};

/// Above this share of the CPUs used by other processes a measurement is marked as disturbed.
inline constexpr double BUSY_SHARE = 0.05;

/// The fixed costs: an empty frame, and the same with `draws` tiny draw calls.
struct FixedCosts {
    int width = 0, height = 0, draws = 0;
    Measurement empty, tiny;
    double tesseraUsPerDraw() const { return 1000.0 * (tiny.tessera - empty.tessera) / draws; }
    double mesaUsPerDraw() const { return 1000.0 * (tiny.mesa - empty.mesa) / draws; }
};

inline constexpr double SPEED_UP_TARGET = 1.85; // 1 → 2 threads on fill-bound work

bool ratioMet(const Row& row);

/// The whole report. `svgLink`: the chart's path relative to the document (empty: none).
std::string reportMarkdown(const Environment& env, const std::vector<Row>& rows,
                           const std::optional<FixedCosts>& fixed, double seconds,
                           const std::string& svgLink);

/// The bar chart: each workload's ratio against its target.
void writeSvg(const std::filesystem::path& path, const std::vector<Row>& rows, const Environment& env);

/// Writes `generated` to `path`, followed by the hand-written part of the document
/// already there (everything after HAND_WRITTEN_MARKER), or, for a new document,
/// headed sections that say what to write by hand (issue #18).
void writeDocument(const std::filesystem::path& path, const std::string& generated);

inline constexpr const char* HAND_WRITTEN_MARKER =
    "<!-- Everything below this line is written by hand: tessera-bench-perf --write-doc keeps it. -->";

} // namespace tessera::bench::perf
