// raiseError: the single throw site of engine errors (see engine/Error.h).
#include <engine/Error.h>

namespace tessera {

void raiseError(ErrorCode code, const std::string& message) { throw Error(code, message); }

} // namespace tessera
