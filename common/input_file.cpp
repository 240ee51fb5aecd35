#include "common/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "common/error.hpp"

namespace spotkick {

void check_input_file(const std::string& path, long long max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw_input_error(
        path, 0, "",
        std::string("cannot open: ") + (errno == ENOENT ? "no such file" : std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) throw_input_error(path, 0, "", "is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    throw_input_error(path, 0, "", "not a regular file (a device, FIFO or socket)");
  if (max_bytes >= 0 && st.st_size > max_bytes)
    throw_input_error(path, 0, "",
                      std::to_string(st.st_size) + " bytes: larger than the " +
                          std::to_string(max_bytes >> 20) + " MiB an input file may be");
}

std::string file_stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

}  // namespace spotkick
