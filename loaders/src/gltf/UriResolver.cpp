// UriResolver: percent-decoding and confinement of glTF URIs (see the header).
#include "UriResolver.h"

#include <cctype>
#include <system_error>

namespace tessera::loaders::gltf {

namespace fs = std::filesystem;

UriResolver::UriResolver(fs::path folder, bool allowOutside)
    : folder_(std::move(folder)), allowOutside_(allowOutside) {}

std::optional<std::string> UriResolver::percentDecode(std::string_view s) {
    auto hex = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        if (c >= 'A' && c <= 'F') return c - 'A' + 10;
        return -1;
    };
    std::string out;
    out.reserve(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '%') {
            out += s[i];
            continue;
        }
        if (i + 2 >= s.size()) return std::nullopt;
        const int hi = hex(s[i + 1]), lo = hex(s[i + 2]);
        if (hi < 0 || lo < 0) return std::nullopt;
        const char c = static_cast<char>(hi * 16 + lo);
        if (c == '\0') return std::nullopt;
        out += c;
        i += 2;
    }
    return out;
}

fs::path UriResolver::normalise(const fs::path& path) const {
    return (path.is_absolute() ? path : folder_ / path).lexically_normal();
}

namespace {

/// Is `path` strictly below `folder` (both absolute and lexically normal)?
bool below(const fs::path& path, const fs::path& folder) {
    const fs::path rel = path.lexically_relative(folder);
    if (rel.empty()) return false;
    const auto first = *rel.begin();
    return first != ".." && first != ".";
}

} // namespace

bool UriResolver::staysInsideThroughLinks(const fs::path& path) const {
    // What the OS opens: every symbolic link along the path resolved (the part
    // that does not exist yet is kept as written), compared with the folder
    // resolved the same way (it may itself be reached through a link).
    std::error_code ec, folderEc;
    const fs::path real = fs::weakly_canonical(normalise(path), ec);
    const fs::path realFolder = fs::weakly_canonical(folder_, folderEc);
    return !ec && !folderEc && below(real, realFolder);
}

bool UriResolver::allows(const fs::path& path) const {
    if (allowOutside_) return true;
    return below(normalise(path), folder_) && staysInsideThroughLinks(path);
}

UriResolver::Result UriResolver::resolve(const std::string& uri) const {
    Result r;
    r.display = uri;
    // A scheme is ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) followed by ':' (RFC 3986 §3.1).
    std::size_t i = 0;
    if (!uri.empty() && std::isalpha(static_cast<unsigned char>(uri[0]))) {
        while (i < uri.size() && (std::isalnum(static_cast<unsigned char>(uri[i])) || uri[i] == '+' ||
                                  uri[i] == '-' || uri[i] == '.'))
            ++i;
        if (i < uri.size() && uri[i] == ':') {
            r.problem = "URI '" + uri + "' has the scheme '" + uri.substr(0, i + 1) +
                        "'; only relative file paths are allowed";
            r.forbidden = true;
            return r;
        }
    }
    const auto decoded = percentDecode(uri);
    if (!decoded) {
        r.problem = "URI '" + uri + "' has an invalid percent-encoding";
        return r;
    }
    r.display = *decoded;
    if (decoded->empty()) {
        r.problem = "URI is empty";
        return r;
    }
    const fs::path p(*decoded);
    if (!allowOutside_ && (p.is_absolute() || (*decoded)[0] == '/' || (*decoded)[0] == '\\')) {
        r.problem = "URI '" + *decoded + "' is an absolute path, outside the asset's folder";
        r.forbidden = true;
        return r;
    }
    r.path = normalise(p);
    if (allowOutside_) return r;
    if (!below(r.path, folder_)) {
        r.problem = "URI '" + *decoded + "' leaves the asset's folder";
        r.forbidden = true;
    } else if (!staysInsideThroughLinks(r.path)) {
        r.problem = "URI '" + *decoded + "' leads outside the asset's folder through a symbolic link";
        r.forbidden = true;
    }
    return r;
}

} // namespace tessera::loaders::gltf
