// A workload of tessera-bench-perf: one frame's operation list (viewport, clears,
// draws) and the target it renders into. The same list is replayed on
// rast::Rasterizer and on Mesa (MesaReference), so both renderers get exactly
// the same geometry, state and target.
#pragma once

#include "mesa/MesaReference.h"
#include "mesa/TargetImage.h"

#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tessera::bench::perf {

using test::mesa::Operation;
using test::mesa::TargetImage;

struct TargetShape {
    int width = 0, height = 0;
    rast::ColorFormat color = rast::ColorFormat::RGBA8;
    std::optional<rast::DepthFormat> depth = rast::DepthFormat::D24S8;

    TargetImage make() const { return TargetImage(width, height, color, depth); }
};

/// How a workload's speed is judged.
enum class Group {
    Fill,     ///< fill-bound: also measured with 1 thread (the 1→2-thread speed-up)
    Geometry, ///< vertex- or setup-bound
    Model,    ///< a glTF model as the engine draws it
};

struct Workload {
    std::string id;          ///< the name --only takes, e.g. "trilinear-fog"
    std::string title;       ///< the table's row, e.g. "trilinear + EXP2 fog"
    std::string description; ///< exactly what is drawn
    Group group = Group::Fill;
    double targetRatio = 0.5; ///< Tessera ÷ llvmpipe should be at most this
    TargetShape target;
    std::vector<Operation> operations;
    /// Why the workload cannot run (e.g. the glTF corpus is absent); empty: it runs.
    std::string skipped;
    /// Models: the engine's own RGBA8 picture of the captured frame, which the
    /// replay on a Rasterizer must reproduce bit for bit (else the capture missed
    /// something). Empty for the synthetic workloads.
    std::vector<std::uint8_t> engineImage;

    /// Keeps an array the draws point into; returns its data. Deques: adding an
    /// array never moves the earlier ones, so the pointers stay valid.
    const float* keep(std::vector<float> v) {
        floats_.push_back(std::move(v));
        return floats_.back().data();
    }
    const std::uint32_t* keepIndices(std::vector<std::uint32_t> v) {
        indices_.push_back(std::move(v));
        return indices_.back().data();
    }

    Workload() = default;
    // The operations point into this object's arrays: never copied or moved.
    Workload(const Workload&) = delete;
    Workload& operator=(const Workload&) = delete;

  private:
    std::deque<std::vector<float>> floats_;
    std::deque<std::vector<std::uint32_t>> indices_;
};

using WorkloadPtr = std::unique_ptr<Workload>;

/// The synthetic workloads (Workloads.cpp) for a width × height target, in report order.
std::vector<WorkloadPtr> syntheticWorkloads(int width, int height);

/// Fixed costs: a frame that only clears, and one that also makes `draws` draw
/// calls of one tiny triangle each (the difference over the count is the cost of
/// a draw call).
WorkloadPtr emptyFrame(int width, int height);
WorkloadPtr tinyDraws(int width, int height, int draws);

/// A glTF model of the corpus as Graphics3D draws it (GltfCapture.cpp): imported,
/// rendered through the engine with a recorder that deep-copies every clear and
/// draw. A missing file gives a workload with `skipped` set.
WorkloadPtr captureModel(const std::filesystem::path& corpus, const std::string& id,
                         const std::string& relativePath, int width, int height);

} // namespace tessera::bench::perf
