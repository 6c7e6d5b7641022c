// importGltf(): parse → validate → build. Parsing reads the file and its JSON;
// validation checks the raw JSON against the data with JSON paths; tinygltf then
// parses it again (its model is what the builder reads) with every file read and
// image decode going through our callbacks; the builder makes the World.
#include <loaders/GltfImporter.h>

#include "DracoDecoder.h"
#include "GltfContext.h"
#include "MeshoptDecoder.h"
#include "TinyGltfInput.h"

#include <new>
#include <system_error>

namespace tessera::loaders {

namespace gltf {

Context::Context(const std::filesystem::path& f, const ImportOptions& o, Diagnostics& d)
    : file(f), name(f.string()),
      folder(std::filesystem::absolute(f).lexically_normal().parent_path()), options(o),
      diagnostics(d), resolver(folder, o.allowOutsideAssetFolder) {}

} // namespace gltf

namespace {

/// The phases after `read` has filled ctx.bytes and parsed the JSON, with every
/// exception that is not an ImportError turned into one naming the file.
template <class Read> ImportResult runPhases(gltf::Context& ctx, Diagnostics& diagnostics, Read read) {
    try {
        read();
        gltf::validate(ctx);
        gltf::rewriteForTinyGltf(ctx);
        gltf::parseWithTinyGltf(ctx);
        gltf::restoreIndices(ctx);
        gltf::decodeMeshoptViews(ctx);
        gltf::decodeDracoPrimitives(ctx);
        gltf::checkData(ctx);
        gltf::checkSkinAnimationData(ctx);
        ImportResult result = gltf::buildScene(ctx);
        result.diagnostics = std::move(diagnostics);
        return result;
    } catch (const ImportError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw ImportError(ImportError::Kind::LimitExceeded, ctx.name, "", "out of memory");
    } catch (const tessera::Error& e) {
        // The engine refused a value the validator let through: still bad input.
        throw ImportError(ImportError::Kind::Malformed, ctx.name, "", e.what());
    } catch (const std::exception& e) {
        throw ImportError(ImportError::Kind::Malformed, ctx.name, "", std::string("unexpected error: ") + e.what());
    }
}

} // namespace

ImportResult importGltf(const std::filesystem::path& file, const ImportOptions& options) {
    Diagnostics diagnostics;
    gltf::Context ctx(file, options, diagnostics);
    return runPhases(ctx, diagnostics, [&] { gltf::readAssetFile(ctx); });
}

ImportResult importGltf(std::span<const std::byte> bytes, const std::filesystem::path& nameAndFolder,
                        const ImportOptions& options) {
    Diagnostics diagnostics;
    gltf::Context ctx(nameAndFolder, options, diagnostics);
    return runPhases(ctx, diagnostics, [&] { gltf::useAssetBytes(ctx, bytes); });
}

} // namespace tessera::loaders
