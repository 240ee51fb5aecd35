// Where the source tree and the built program are, for tests, benchmarks and fuzzers.
//
// The absolute paths live in one generated file (source_paths.cpp.in) instead of compile
// definitions, so that no other object depends on where the tree was cloned: a compiler
// cache (ccache, which scripts/setup.sh turns on) then serves every other object to a
// fresh clone of the same commit.
#pragma once

namespace spotkick::support {

/// The source tree's root, absolute (assets/, tests/ and scripts/ are below it).
const char* source_dir();
/// The spotkick program of this build tree, absolute.
const char* program_path();

}  // namespace spotkick::support

#define SPOTKICK_SOURCE_DIR (::spotkick::support::source_dir())
#define SPOTKICK_BIN (::spotkick::support::program_path())
