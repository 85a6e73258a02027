// The build's identity, stamped at every build (sim/cmake/stamp.cmake): `git describe --always
// --dirty` of the source tree, so that a binary built from an edited tree is told apart from the
// clean commit. Written into every output and checkpoint (root attribute git_commit).
#pragma once

namespace chute {
const char* git_describe();
}  // namespace chute
