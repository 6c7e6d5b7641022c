// JSON nesting limit: tinygltf turns every "extras" and unknown extension into
// its Value type recursively (ParseJsonAsValue), so a file nested a hundred
// thousand levels deep ("[[[[…") overflows the stack inside tinygltf, where no
// check of ours can run. The raw bytes are scanned before any parser sees them
// (iteratively, strings and their escapes skipped) and deeper nesting than any
// real glTF needs (the schema nests about ten levels) is refused.
#include "GltfContext.h"

namespace tessera::loaders::gltf {

void checkJsonDepth(const Context& ctx) {
    const char* p = reinterpret_cast<const char*>(ctx.bytes.data()) + ctx.jsonOffset;
    const std::size_t n = ctx.jsonSize;
    int depth = 0;
    bool inString = false;
    std::size_t line = 1, column = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const char c = p[i];
        ++column;
        if (c == '\n') {
            ++line;
            column = 0;
        }
        if (inString) {
            if (c == '\\') {
                ++i; // the escaped character cannot end the string
                ++column;
            } else if (c == '"') {
                inString = false;
            }
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > MAX_JSON_DEPTH)
                ctx.fail(Kind::LimitExceeded, "",
                         "the JSON nests deeper than " + std::to_string(MAX_JSON_DEPTH) + " levels (line " +
                             std::to_string(line) + ", column " + std::to_string(column) + ")");
        } else if (c == ']' || c == '}') {
            --depth; // unbalanced brackets are the JSON parser's to report
        }
    }
}

} // namespace tessera::loaders::gltf
