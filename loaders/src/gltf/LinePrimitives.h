// glTF POINTS, LINES, LINE_LOOP and LINE_STRIP (glTF 2.0 §3.7.2.1) as the index
// lists of an IndexBuffer of type POINTS or LINES: strips and loops become
// segment lists, as triangle strips become triangle lists, keeping GL's
// provoking vertex (GLES 1.1 §2.14.7: the second vertex of each segment, the
// first vertex for a loop's closing one). Private to the loaders.
#pragma once

#include <cstdint>
#include <vector>

namespace tessera::loaders::gltf {

/// The list for `mode` 0–3 from the primitive's vertex sequence. LINES drops a
/// last unpaired vertex (`dropped` is set); a strip or loop of fewer than two
/// vertices, or a loop of two, draws what GL draws (nothing, or one segment).
std::vector<std::uint32_t> pointOrLineList(int mode, const std::vector<std::uint32_t>& sequence, bool& dropped);

} // namespace tessera::loaders::gltf
