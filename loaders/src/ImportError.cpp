// ImportError: the message is "<file>: <jsonPath>: <problem>", or "<file>: <problem>"
// when the problem concerns the whole file (empty JSON path).
#include <loaders/ImportError.h>

namespace tessera::loaders {

namespace {

std::string composeMessage(const std::string& file, const std::string& jsonPath,
                           const std::string& problem) {
    std::string message = file;
    if (!jsonPath.empty()) {
        message += ": ";
        message += jsonPath;
    }
    message += ": ";
    message += problem;
    return message;
}

} // namespace

ImportError::ImportError(Kind kind, std::string file, std::string jsonPath, std::string problem)
    : tessera::Error(ErrorCode::BadInput, composeMessage(file, jsonPath, problem)), kind_(kind),
      file_(std::move(file)), jsonPath_(std::move(jsonPath)), problem_(std::move(problem)) {}

} // namespace tessera::loaders
