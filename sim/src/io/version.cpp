#include "io/version.hpp"

#include "chute_stamp.hpp"

namespace chute {
const char* git_describe() { return CHUTE_GIT_DESCRIBE; }
}  // namespace chute
