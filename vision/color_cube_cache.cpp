// ColorCube's cache folder. One file per colour table, named by its key:
//
//   colorcube-<key>.bin = "SKCUBE02" | key (64 hex digits) | palette size (uint32) |
//                         256 palette masks (uint32, unused ones 0) | 2^24 index bytes
//
// in the machine's byte order (a cache is local). A file is used only when its size,
// magic and key match and every index is inside its palette (one pass over the mapping,
// about 2 ms), so a truncated, foreign or damaged file cannot change a result: it is
// rebuilt. Files are written under a temporary name and renamed, so concurrent processes
// see either no file or a whole one.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "common/sha256.hpp"
#include "vision/color_cube.hpp"
#include "vision/hsi.hpp"

namespace spotkick::vision {
namespace {

constexpr std::size_t kColors = std::size_t{1} << 24;
constexpr char kMagic[8] = {'S', 'K', 'C', 'U', 'B', 'E', '0', '2'};
constexpr std::size_t kKeyBytes = 64;  // the key as named in the file name
constexpr std::size_t kPaletteOffset = sizeof kMagic + kKeyBytes + sizeof(std::uint32_t);
constexpr std::size_t kCubeOffset = kPaletteOffset + 256 * sizeof(std::uint32_t);
constexpr std::size_t kFileBytes = kCubeOffset + kColors;

/// The largest of N bytes at P (a plain loop: the compiler vectorises it).
std::uint8_t largest(const std::uint8_t* p, std::size_t n) {
  std::uint8_t m = 0;
  for (std::size_t i = 0; i < n; ++i) m = p[i] > m ? p[i] : m;
  return m;
}

/// A read-only mapping of the whole file at PATH when it has the cache file's size.
std::shared_ptr<const void> map_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  void* at = MAP_FAILED;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::size_t>(st.st_size) == kFileBytes)
    at = ::mmap(nullptr, kFileBytes, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);  // the mapping keeps the file
  if (at == MAP_FAILED) return nullptr;
  return std::shared_ptr<const void>(
      at, [](const void* p) { ::munmap(const_cast<void*>(p), kFileBytes); });
}

/// Writes BYTES pieces to PATH through a temporary file and a rename; false on any error.
bool write_atomically(const std::string& path, std::initializer_list<std::string_view> pieces) {
  std::random_device entropy;  // only names the temporary file
  const std::string tmp =
      path + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(entropy());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) return false;
  bool ok = true;
  for (std::string_view piece : pieces)
    ok = ok && std::fwrite(piece.data(), 1, piece.size(), f) == piece.size();
  ok = (std::fclose(f) == 0) && ok;
  if (ok) ok = std::rename(tmp.c_str(), path.c_str()) == 0;
  if (!ok) std::remove(tmp.c_str());
  return ok;
}

}  // namespace

std::string ColorCube::cache_key(const ColorTable& table) {
  return sha256_hex("spotkick colour cube, file format SKCUBE02\n" + table.fingerprint() +
                    HsiLut::instance().fingerprint());
}

std::string ColorCube::default_cache_dir() {
  if (const char* dir = std::getenv("SPOTKICK_CACHE_DIR"))
    return std::strcmp(dir, "off") == 0 ? std::string() : std::string(dir);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return std::string(xdg) + "/spotkick";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::string(home) + "/.cache/spotkick";
  return {};
}

std::shared_ptr<const ColorCube> ColorCube::cached(const ColorTable& table,
                                                   const std::string& cache_dir) {
  if (cache_dir.empty()) return std::make_shared<const ColorCube>(table);
  const std::string key = cache_key(table);
  const std::string path = cache_dir + "/colorcube-" + key + ".bin";

  if (std::shared_ptr<const void> mapping = map_file(path)) {
    const auto* bytes = static_cast<const std::uint8_t*>(mapping.get());
    std::uint32_t size = 0;
    std::memcpy(&size, bytes + sizeof kMagic + kKeyBytes, sizeof size);
    const std::uint8_t* cube = bytes + kCubeOffset;
    const bool valid = std::memcmp(bytes, kMagic, sizeof kMagic) == 0 &&
                       std::memcmp(bytes + sizeof kMagic, key.data(), kKeyBytes) == 0 &&
                       size >= 1 && size <= 256 && largest(cube, kColors) < size;
    if (valid) {
      std::shared_ptr<ColorCube> c(new ColorCube());
      c->palette_.resize(size);
      std::memcpy(c->palette_.data(), bytes + kPaletteOffset, size * sizeof(std::uint32_t));
      c->storage_ = std::move(mapping);
      c->cube_ = cube;
      c->from_cache_ = true;
      return c;
    }
  }

  auto built = std::make_shared<const ColorCube>(table);
  std::error_code ignored;  // best effort: the next process builds again
  std::filesystem::create_directories(cache_dir, ignored);
  std::uint32_t palette[256] = {};
  std::copy(built->palette_.begin(), built->palette_.end(), palette);
  const auto size = static_cast<std::uint32_t>(built->palette_.size());
  write_atomically(path, {std::string_view(kMagic, sizeof kMagic), key,
                          std::string_view(reinterpret_cast<const char*>(&size), sizeof size),
                          std::string_view(reinterpret_cast<const char*>(palette), sizeof palette),
                          std::string_view(reinterpret_cast<const char*>(built->cube_), kColors)});
  return built;
}

}  // namespace spotkick::vision
