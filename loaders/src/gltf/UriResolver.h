// UriResolver: turns a glTF URI into a file path the importer may read, and
// checks paths that tinygltf's file callbacks ask for. URIs are percent-decoded
// (RFC 3986) and must stay inside the asset's folder: no scheme (http:, file:…;
// never allowed), no absolute path and no ".." that leaves the folder after
// normalisation (both allowed with ImportOptions::allowOutsideAssetFolder).
// Symbolic links are followed as the OS does, and the file they lead to must be
// inside the folder too (unless allowOutsideAssetFolder).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace tessera::loaders::gltf {

class UriResolver {
public:
    UriResolver(std::filesystem::path folder, bool allowOutside);

    struct Result {
        std::filesystem::path path; ///< absolute and lexically normal
        std::string display;        ///< the decoded URI, for messages
        std::string problem;        ///< empty when resolved
        bool forbidden = false;     ///< problem is a confinement violation (else malformed)
    };
    Result resolve(const std::string& uri) const;

    /// May a callback read `path` (absolute or relative to the folder)?
    bool allows(const std::filesystem::path& path) const;
    std::filesystem::path normalise(const std::filesystem::path& path) const;

    static bool isDataUri(std::string_view uri) { return uri.substr(0, 5) == "data:"; }
    static std::optional<std::string> percentDecode(std::string_view s);

private:
    /// Does `path` stay inside the folder once symbolic links are resolved?
    bool staysInsideThroughLinks(const std::filesystem::path& path) const;

    std::filesystem::path folder_;
    bool allowOutside_;
};

} // namespace tessera::loaders::gltf
