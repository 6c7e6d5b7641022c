// The corpus's own description of its files, read for the corpus test:
// manifest.json (per file: source, validator error count and issue codes, the
// extensions it uses and requires) and, for the severity of each validator code,
// the validator's expected reports (*.report.json in khronos-validator-tests/).
// The manifest counts codes of every severity together; the reports say which
// codes are errors, so a file's *error* codes can be told apart from its warnings.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace loaders_test {

struct CorpusFile {
    std::string file;   ///< relative to the corpus root, '/'-separated
    std::string source; ///< the top folder, e.g. "khronos-sample-assets"
    int validatorErrors = 0;
    std::map<std::string, int> codes;       ///< every validator code, any severity
    std::vector<std::string> required;      ///< extensionsRequired, from `ext:NAME(required)`
    std::vector<std::string> errorCodes;    ///< the codes that are errors (see errorCodesOf)
    /// Each validator error as (code, JSON pointer): from the expected report for the
    /// validator tests, else one per error code with an empty pointer.
    std::vector<std::pair<std::string, std::string>> errors;
};

/// Severity of each validator code (0 error, 1 warning, 2 info, 3 hint), and the error
/// pointers of each validator-test file, keyed by its corpus-relative path.
struct ValidatorReports {
    std::map<std::string, int> severity;
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> errors;
};

inline nlohmann::json readJsonFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + p.string());
    return nlohmann::json::parse(in);
}

inline ValidatorReports readValidatorReports(const std::filesystem::path& root) {
    ValidatorReports out;
    const auto dir = root / "khronos-validator-tests";
    if (!std::filesystem::exists(dir)) return out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        const std::string suffix = ".report.json";
        if (!e.is_regular_file() || name.size() <= suffix.size() ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        const nlohmann::json r = readJsonFile(e.path());
        auto asset = std::filesystem::relative(e.path(), root).generic_string();
        asset.resize(asset.size() - suffix.size());
        auto& errors = out.errors[asset];
        for (const auto& m : r["issues"]["messages"]) {
            const int s = m["severity"].get<int>();
            const std::string code = m["code"].get<std::string>();
            out.severity[code] = s;
            if (s == 0)
                errors.emplace_back(code, m.contains("pointer") ? m["pointer"].get<std::string>() : std::string());
        }
    }
    return out;
}

/// The error codes of `f`: those the reports know as errors. When they do not add
/// up to the validator's error count, the codes the reports do not know are taken
/// as errors too (the only one in this corpus is INVALID_INDEX).
inline std::vector<std::string> errorCodesOf(const CorpusFile& f, const ValidatorReports& reports) {
    std::vector<std::string> known, unknown;
    int knownCount = 0;
    for (const auto& [code, n] : f.codes) {
        auto it = reports.severity.find(code);
        if (it == reports.severity.end()) unknown.push_back(code);
        else if (it->second == 0) {
            known.push_back(code);
            knownCount += n;
        }
    }
    if (knownCount < f.validatorErrors) known.insert(known.end(), unknown.begin(), unknown.end());
    return known;
}

/// "ext:A,B(required),C" features → the names marked (required).
inline std::vector<std::string> requiredExtensions(const nlohmann::json& features) {
    std::set<std::string> out;
    const std::string mark = "(required)";
    for (const auto& feature : features) {
        const std::string s = feature.get<std::string>();
        if (s.rfind("ext:", 0) != 0) continue;
        std::size_t at = 4;
        while (at <= s.size()) {
            const std::size_t comma = std::min(s.find(',', at), s.size());
            const std::string name = s.substr(at, comma - at);
            if (name.size() > mark.size() && name.compare(name.size() - mark.size(), mark.size(), mark) == 0)
                out.insert(name.substr(0, name.size() - mark.size()));
            at = comma + 1;
        }
    }
    return {out.begin(), out.end()};
}

inline std::vector<CorpusFile> readManifest(const std::filesystem::path& root) {
    const ValidatorReports reports = readValidatorReports(root);
    const nlohmann::json m = readJsonFile(root / "manifest.json");
    std::vector<CorpusFile> out;
    for (const auto& f : m["files"]) {
        CorpusFile c;
        c.file = f["file"].get<std::string>();
        c.source = f["source"].get<std::string>();
        c.validatorErrors = f["validator"]["errors"].get<int>();
        for (const auto& [code, n] : f["validator"]["codes"].items()) c.codes[code] = n.get<int>();
        c.required = requiredExtensions(f["features"]);
        c.errorCodes = errorCodesOf(c, reports);
        if (auto it = reports.errors.find(c.file); it != reports.errors.end() && !it->second.empty()) {
            c.errors = it->second;
        } else {
            for (const auto& code : c.errorCodes) c.errors.emplace_back(code, std::string());
        }
        out.push_back(std::move(c));
    }
    return out;
}

} // namespace loaders_test
