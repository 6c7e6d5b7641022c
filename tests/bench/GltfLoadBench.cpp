// tessera-bench-gltf-load: what the importer's checks and scene building cost on
// top of parsing. For a few small and the largest files of the glTF corpus it
// times, in one process and interleaved (so that caches and the machine's load
// hit every variant alike):
//   tinygltf          LoadASCIIFromFile / LoadBinaryFromFile, images not decoded
//                     (an image callback that only accepts the bytes)
//   tinygltf + OIIO   the same, images decoded by the callback through
//                     tessera::loaders::readImage (the importer's own OIIO decode)
//   importGltf        tessera::loaders::importGltf: read, validate, tinygltf with
//                     the OIIO decode, build the World
// and prints the medians and the ratio importGltf / (tinygltf + OIIO) as a
// markdown table (docs/gltf.md §9 "Load time" is its output).
//
//   tessera-bench-gltf-load [--reps N] [--out FILE] [CORPUS_DIR]
#include "BenchUtil.h"

#include <loaders/GltfImporter.h>
#include <loaders/ImageIO.h>

#include <tiny_gltf.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace tessera;

namespace {

// Small files (parse-bound) and the largest of the corpus (data- and image-bound).
const char* const FILES[] = {
    "khronos-sample-assets/Triangle/glTF-Embedded/Triangle.gltf",
    "khronos-sample-assets/Box/glTF/Box.gltf",
    "khronos-sample-assets/BoxTextured/glTF-Binary/BoxTextured.glb",
    "khronos-sample-assets/Cameras/glTF/Cameras.gltf",
    "khronos-sample-assets/Fox/glTF-Binary/Fox.glb",
    "khronos-sample-assets/CesiumMilkTruck/glTF-Binary/CesiumMilkTruck.glb",
    "khronos-sample-assets/CesiumMilkTruck/glTF-Embedded/CesiumMilkTruck.gltf",
    "khronos-sample-assets/CesiumMan/glTF-Binary/CesiumMan.glb",
    "khronos-sample-assets/MorphStressTest/glTF-Binary/MorphStressTest.glb",
    "khronos-sample-assets/NormalTangentTest/glTF-Binary/NormalTangentTest.glb",
};

bool acceptImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*,
                 int, void*) {
    return true;
}

bool decodeImage(tinygltf::Image* image, const int, std::string* err, std::string*, int, int,
                 const unsigned char* bytes, int size, void*) {
    try {
        auto decoded = loaders::readImage(std::span(bytes, std::size_t(size > 0 ? size : 0)), "bench", "");
        image->width = decoded->getWidth();
        image->height = decoded->getHeight();
        return true;
    } catch (const std::exception& e) {
        if (err) *err = e.what();
        return false;
    }
}

/// One tinygltf load; false (and the message) when tinygltf refuses the file.
bool loadTinyGltf(const fs::path& file, bool decode, std::string& message) {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(decode ? &decodeImage : &acceptImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    const bool ok = file.extension() == ".glb"
                        ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                        : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
    if (!ok) message = err.substr(0, err.find('\n'));
    return ok;
}

struct Row {
    std::string file;
    std::uintmax_t bytes = 0;
    double tiny = 0, tinyOiio = 0, import = 0;
    std::string problem; ///< why a variant failed; the row then has no times
};

std::string fmt(double v, int digits = 2) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

} // namespace

int main(int argc, char** argv) {
    int reps = 9;
    std::string out;
    fs::path corpus = TESSERA_GLTF_CORPUS_DIR;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--reps" && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
        else if (a == "--out" && i + 1 < argc) out = argv[++i];
        else corpus = a;
    }
    if (!fs::is_directory(corpus)) {
        std::printf("tessera-bench-gltf-load: no glTF corpus at %s; nothing to time\n", corpus.string().c_str());
        return 0;
    }

    std::vector<Row> rows;
    for (const char* relative : FILES) {
        Row row;
        row.file = relative;
        const fs::path file = corpus / relative;
        if (!fs::exists(file)) {
            std::printf("skipped (not in the corpus): %s\n", relative);
            continue;
        }
        row.bytes = fs::file_size(file);
        std::vector<double> t[3];
        // One warm-up round (file cache, OIIO's plugin loading), then `reps` timed ones.
        for (int r = 0; r <= reps && row.problem.empty(); ++r) {
            double times[3];
            std::string message;
            double t0 = bench::nowMs();
            if (!loadTinyGltf(file, false, message)) row.problem = "tinygltf: " + message;
            times[0] = bench::nowMs() - t0;
            t0 = bench::nowMs();
            if (!loadTinyGltf(file, true, message)) row.problem = "tinygltf + OIIO: " + message;
            times[1] = bench::nowMs() - t0;
            t0 = bench::nowMs();
            try {
                const auto result = loaders::importGltf(file);
                if (!result.world) row.problem = "importGltf: no world";
            } catch (const loaders::ImportError& e) {
                row.problem = std::string("importGltf: ") + e.what();
            }
            times[2] = bench::nowMs() - t0;
            if (r > 0)
                for (int v = 0; v < 3; ++v) t[v].push_back(times[v]);
        }
        row.tiny = bench::median(t[0]);
        row.tinyOiio = bench::median(t[1]);
        row.import = bench::median(t[2]);
        rows.push_back(row);
        std::printf("timed %s\n", relative);
        std::fflush(stdout);
    }

    std::ostringstream md;
    md << "| file | KiB | tinygltf, no image decode (ms) | tinygltf + OIIO decode (ms) | importGltf (ms) | "
          "importGltf / tinygltf + OIIO |\n";
    md << "|---|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows) {
        md << "| " << r.file.substr(r.file.find('/') + 1) << " | " << fmt(double(r.bytes) / 1024.0, 0) << " | ";
        if (!r.problem.empty()) {
            md << "– | – | – | refused: " << r.problem << " |\n";
            continue;
        }
        md << fmt(r.tiny, 3) << " | " << fmt(r.tinyOiio, 3) << " | " << fmt(r.import, 3) << " | "
           << fmt(r.import / r.tinyOiio) << " |\n";
    }
    std::printf("\nmedians of %d loads, one process, the three variants interleaved:\n\n%s", reps,
                md.str().c_str());
    if (!out.empty()) {
        std::ofstream f(out);
        f << md.str();
        if (!f) {
            std::fprintf(stderr, "tessera-bench-gltf-load: cannot write %s\n", out.c_str());
            return 1;
        }
    }
    return 0;
}
