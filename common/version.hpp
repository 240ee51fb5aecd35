// What built this binary: the project version and `git describe --always --dirty` of the
// source tree at build time (recorded in the provenance of every result).
#pragma once

namespace spotkick {

const char* spotkick_version();
const char* spotkick_git_describe();

}  // namespace spotkick
