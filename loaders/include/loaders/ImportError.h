// ImportError: why a file was refused. Its message is one line a user can act
// on, naming the file, the JSON path and the problem:
//
//     scene.gltf: /buffers/0/uri: file 'scene.bin' not found
//
// The kind separates the statuses a caller may treat differently.
#pragma once

#include <engine/Error.h>

#include <string>

namespace tessera::loaders {

class ImportError : public tessera::Error {
public:
    enum class Kind {
        NotFound,                     ///< the file, or a file it references, does not exist
        Io,                           ///< a file exists but could not be read
        Malformed,                    ///< not valid glTF / not a decodable image / inconsistent
        UnsupportedRequiredExtension, ///< extensionsRequired names one we do not implement
        Unsupported,                  ///< valid glTF that Tessera cannot represent
        LimitExceeded,                ///< larger than ImportOptions allows
        Forbidden,                    ///< a URI outside the asset's folder, or a network URI
    };

    ImportError(Kind kind, std::string file, std::string jsonPath, std::string problem);

    Kind kind() const noexcept { return kind_; }
    const std::string& file() const noexcept { return file_; }
    const std::string& jsonPath() const noexcept { return jsonPath_; }  ///< JSON pointer, "" for the whole file
    const std::string& problem() const noexcept { return problem_; }

private:
    Kind kind_;
    std::string file_, jsonPath_, problem_;
};

} // namespace tessera::loaders
