// Diagnostics: the importer's warnings, each (path, message) pair recorded once.
#include <loaders/Diagnostics.h>

#include <algorithm>

namespace tessera::loaders {

void Diagnostics::warn(std::string jsonPath, std::string message) {
    const bool repeat = std::any_of(warnings.begin(), warnings.end(), [&](const Diagnostic& d) {
        return d.jsonPath == jsonPath && d.message == message;
    });
    if (!repeat) warnings.push_back({std::move(jsonPath), std::move(message)});
}

} // namespace tessera::loaders
