// Diagnostics: warnings about content that was survived (an unknown optional
// extension, lights beyond 8, a missing accessor min/max…), each reported once.
#pragma once

#include <string>
#include <vector>

namespace tessera::loaders {

struct Diagnostic {
    std::string jsonPath; ///< JSON pointer of the element concerned ("" = the file)
    std::string message;
};

struct Diagnostics {
    std::vector<Diagnostic> warnings;
    void warn(std::string jsonPath, std::string message);   ///< drops exact repeats
};

} // namespace tessera::loaders
