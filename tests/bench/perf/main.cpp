// tessera-bench-perf: Tessera's frame time against Mesa's llvmpipe on the same
// workloads — the same operation lists, geometry, state and target — 2 threads
// each. Prints a markdown report (and with --write-doc writes docs/performance.md
// and a bar chart beside it). See Report.cpp's preamble for the method.
//
//   tessera-bench-perf [--frames N] [--short] [--only NAME] [--size WxH] [--corpus DIR] [--images DIR]
//                      [--write-doc PATH]
//
//   --frames N      timed frames per renderer and workload (default 7, at least 1; quick
//                   workloads get more: a quarter second's worth, at most 200)
//   --short         CI mode: 256x192, 1 warm-up and 1 timed frame, every workload; exit
//                   status 0 whatever the ratios (only a failed check fails it)
//   --only NAME     one workload (its id, e.g. trilinear-fog; "fixed-costs" for the
//                   empty frame and the per-draw cost)
//   --size WxH      the target (default 1024x768)
//   --corpus DIR    the glTF corpus (default: TESSERA_GLTF_CORPUS_DIR of the build)
//   --images DIR    write both renderers' pictures of each workload there as PNG
//   --write-doc P   also write the report to P and the chart to images/performance.svg
//                   beside it (the hand-written part of an existing P is kept)
//
// Exit status: 0; 1 when a check fails (1- and 2-thread pictures differ, a model's
// replay differs from the engine's picture or shows nothing, an error); 2 for bad
// arguments.
#include "perf/CpuLoad.h"
#include "perf/Measure.h"
#include "perf/Report.h"
#include "perf/Workload.h"

#include "BenchUtil.h"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

using namespace tessera;
using namespace tessera::bench;
using namespace tessera::bench::perf;

namespace {

struct Options {
    int frames = 7, warmup = 2;
    int width = 1024, height = 768;
    bool shortMode = false;
    std::string only;
    std::string doc;
    std::string images; ///< --images DIR: the pictures as PNG
    std::string corpus = TESSERA_GLTF_CORPUS_DIR;
};

constexpr const char* USAGE = "usage: tessera-bench-perf [--frames N] [--short] [--only NAME] [--size WxH] "
                              "[--corpus DIR] [--images DIR] [--write-doc PATH]\n";

std::optional<Options> parse(int argc, char** argv) {
    Options o;
    bool sizeGiven = false, framesGiven = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool hasValue = i + 1 < argc;
        if (a == "--frames" && hasValue) {
            o.frames = std::atoi(argv[++i]);
            framesGiven = true;
            if (o.frames < 1) return std::nullopt;
        } else if (a == "--short") {
            o.shortMode = true;
        } else if (a == "--only" && hasValue) {
            o.only = argv[++i];
        } else if (a == "--write-doc" && hasValue) {
            o.doc = argv[++i];
        } else if (a == "--images" && hasValue) {
            o.images = argv[++i];
        } else if (a == "--corpus" && hasValue) {
            o.corpus = argv[++i];
        } else if (a == "--size" && hasValue) {
            if (std::sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2 || o.width < 64 || o.height < 64)
                return std::nullopt;
            sizeGiven = true;
        } else {
            return std::nullopt;
        }
    }
    if (o.shortMode) {
        if (!sizeGiven) o.width = 256, o.height = 192;
        if (!framesGiven) o.frames = 1;
        o.warmup = 1;
    }
    return o;
}

std::string cpuModel(int& cpus) {
    std::ifstream in("/proc/cpuinfo");
    std::string line, model = "unknown";
    cpus = 0;
    while (std::getline(in, line)) {
        if (line.rfind("processor", 0) == 0) ++cpus;
        if (model == "unknown" && line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) model = line.substr(line.find_first_not_of(" \t", colon + 1));
        }
    }
    return model;
}

std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    if (!(in >> one >> five >> fifteen)) return "unknown";
    return one + " " + five + " " + fifteen;
}

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
    return buf;
}

std::string commandLine(int argc, char** argv) {
    std::string s;
    for (int i = 0; i < argc; ++i) {
        if (i) s += ' ';
        s += argv[i];
    }
    return s;
}

/// The Khronos models (glTF-Binary variants) under the corpus.
struct Model {
    const char* id;
    const char* path;
};
constexpr Model MODELS[] = {
    {"CesiumMilkTruck", "khronos-sample-assets/CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb"},
    {"Fox", "khronos-sample-assets/Fox/glTF-Binary/Fox.glb"},
    {"BoxTextured", "khronos-sample-assets/BoxTextured/glTF-Binary/BoxTextured.glb"},
};

int run(const Options& o, int argc, char** argv) {
    const double start = nowMs();
    const std::string loadStart = loadAverage();
    const CpuSample cpuStart = sampleCpu();
    // llvmpipe with 2 rasterizer threads, at its real speed: these must be set
    // before the first OSMesa context is made (Gallium reads them once). The
    // settings the Mesa tests use to cut compile time would slow it down.
    setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    setenv("LP_NUM_THREADS", "2", 1);
    for (const char* slowing : {"GALLIVM_PERF", "LP_NATIVE_VECTOR_WIDTH"})
        if (std::getenv(slowing)) {
            std::fprintf(
                stderr,
                "tessera-bench-perf: ignoring %s=%s (llvmpipe is measured as configured by default)\n",
                slowing, std::getenv(slowing));
            unsetenv(slowing);
        }
    test::mesa::MesaReference mesa;
    if (mesa.driver() != "llvmpipe") {
        std::fprintf(stderr, "tessera-bench-perf: Mesa's driver is %s, not llvmpipe\n",
                     mesa.renderer().c_str());
        return 1;
    }

    std::vector<WorkloadPtr> workloads = syntheticWorkloads(o.width, o.height);
    for (const Model& m : MODELS) {
        if (!o.only.empty() && o.only != m.id) continue; // importing takes a while: only when asked for
        try {
            workloads.push_back(captureModel(o.corpus, m.id, m.path, o.width, o.height));
        } catch (const std::exception& e) { // a bad file is a skipped workload, not a failed run
            auto w = std::make_unique<Workload>();
            w->id = m.id;
            w->title = std::string(m.id) + " (glTF)";
            w->group = Group::Model;
            w->targetRatio = 0.4;
            w->skipped = e.what();
            workloads.push_back(std::move(w));
        }
    }
    const bool wantFixed = o.only.empty() || o.only == "fixed-costs";
    std::vector<const Workload*> selected;
    for (const auto& w : workloads)
        if (o.only.empty() || o.only == w->id) selected.push_back(w.get());
    if (selected.empty() && !wantFixed) {
        std::fprintf(stderr, "tessera-bench-perf: no workload '%s'; the workloads:", o.only.c_str());
        for (const auto& w : workloads)
            std::fprintf(stderr, " %s", w->id.c_str());
        for (const Model& m : MODELS)
            std::fprintf(stderr, " %s", m.id);
        std::fprintf(stderr, " fixed-costs\n");
        return 2;
    }

    // Quick workloads get more frames (a quarter second's worth), except in --short mode.
    Bench bench(mesa, o.warmup, o.frames, o.shortMode ? 0.0 : 250.0);
    if (!o.images.empty()) bench.setImageDirectory(o.images);
    bool ok = true;
    std::vector<Row> rows;
    for (const Workload* w : selected) {
        Row row;
        row.workload = w;
        if (!w->skipped.empty()) {
            std::fprintf(stderr, "%-18s skipped: %s\n", w->id.c_str(), w->skipped.c_str());
            rows.push_back(row);
            continue;
        }
        std::fprintf(stderr, "%-18s ", w->id.c_str());
        std::fflush(stderr);
        const CpuSample before = sampleCpu();
        row.measurement = bench.compare(*w);
        const Measurement& m = *row.measurement;
        std::fprintf(stderr, "Tessera %8.2f ms  llvmpipe %8.2f ms  ratio %.3f", m.tessera, m.mesa,
                     m.mesa > 0 ? m.tessera / m.mesa : 0.0);
        if (!m.mesaError.empty()) std::fprintf(stderr, "  (Mesa refused it: %s)", m.mesaError.c_str());
        if (w->group == Group::Fill) {
            row.scaling = bench.scaling(*w);
            std::fprintf(stderr, "  1->2 threads %.2fx%s", row.scaling->speedUp(),
                         row.scaling->identical ? "" : "  PLANES DIFFER");
            ok = ok && row.scaling->identical;
        }
        row.othersCpu = othersShare(before, sampleCpu());
        if (row.othersCpu > BUSY_SHARE)
            std::fprintf(stderr, "  (others used %.0f%% of the CPUs)", 100.0 * row.othersCpu);
        std::fprintf(stderr, "\n");
        if (m.matchesEngine && !*m.matchesEngine) {
            std::fprintf(stderr, "tessera-bench-perf: %s: the replay differs from the engine's own picture\n",
                         w->id.c_str());
            ok = false;
        }
        if (w->group == Group::Model && m.coverage < 0.01) {
            std::fprintf(stderr, "tessera-bench-perf: %s: the picture is empty (%.2f%% covered)\n",
                         w->id.c_str(), 100.0 * m.coverage);
            ok = false;
        }
        rows.push_back(row);
    }

    std::optional<FixedCosts> fixed;
    if (wantFixed) {
        // 640x360 whatever the target size: the cost of a frame and of a draw call do not scale with it.
        FixedCosts f;
        f.width = 640, f.height = 360, f.draws = 1000;
        const WorkloadPtr empty = emptyFrame(f.width, f.height), tiny = tinyDraws(f.width, f.height, f.draws);
        f.empty = bench.compare(*empty);
        f.tiny = bench.compare(*tiny);
        std::fprintf(stderr,
                     "%-18s empty frame %.3f ms (llvmpipe %.3f ms), per draw %.2f us (llvmpipe %.2f us)\n",
                     "fixed-costs", f.empty.tessera, f.empty.mesa, f.tesseraUsPerDraw(), f.mesaUsPerDraw());
        fixed = f;
    }

    Environment env;
    env.command = commandLine(argc, argv);
    env.cpu = cpuModel(env.cpus);
    env.renderer = mesa.renderer();
    env.glVersion = mesa.version();
    env.date = utcNow();
    env.loadStart = loadStart;
    env.loadEnd = loadAverage();
    env.othersCpu = othersShare(cpuStart, sampleCpu());
    env.width = o.width, env.height = o.height;
    env.warmup = o.warmup, env.frames = o.frames;
    env.shortMode = o.shortMode;
    const double seconds = (nowMs() - start) / 1000.0;
    const std::string svgLink = o.doc.empty() ? "" : "images/performance.svg";
    const std::string report = reportMarkdown(env, rows, fixed, seconds, svgLink);
    std::fputs(report.c_str(), stdout);
    if (!o.doc.empty()) {
        const std::filesystem::path doc(o.doc);
        writeSvg(doc.parent_path() / svgLink, rows, env);
        writeDocument(doc, report);
        std::fprintf(stderr, "wrote %s and %s\n", doc.string().c_str(),
                     (doc.parent_path() / svgLink).string().c_str());
    }
    std::fprintf(stderr, "tessera-bench-perf: %.1f s%s\n", (nowMs() - start) / 1000.0,
                 ok ? "" : ", CHECKS FAILED");
    return ok ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    const std::optional<Options> options = parse(argc, argv);
    if (!options) {
        std::fputs(USAGE, stderr);
        return 2;
    }
    try {
        return run(*options, argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera-bench-perf: %s\n", e.what());
        return 1;
    }
}
