// SHA-256 digests (OpenSSL's libcrypto) of bytes and files, as lowercase hex: the
// provenance of results names every input file by its digest.
#pragma once

#include <string>
#include <string_view>

namespace spotkick {

/// SHA-256 of BYTES, 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

/// SHA-256 of the file at PATH; throws InputError naming the path when it cannot be read.
std::string sha256_file(const std::string& path);

/// SHA-256 over a folder's regular files whose names end in SUFFIX, in name order: the
/// digest of the lines "SHA256  NAME\n" (sha256sum's format), so a renamed, added, removed
/// or edited file changes it. Throws InputError when the folder cannot be listed.
std::string sha256_folder(const std::string& dir, const std::string& suffix);

}  // namespace spotkick
