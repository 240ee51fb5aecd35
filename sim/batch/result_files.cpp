#include "sim/batch/result_files.hpp"

#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"

namespace spotkick::sim {

void make_output_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create the output directory: " + ec.message());
  if (!std::filesystem::is_directory(dir))
    throw InputError(dir +
                     ": cannot create the output directory: a file of that name is in the way");
}

void write_file(const std::string& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out << text;
  out.flush();
  if (!out)
    throw InputError(path + ": cannot write: " + (errno ? std::strerror(errno) : "stream error"));
}

void replace_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  write_file(tmp, text);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw InputError(path + ": cannot replace: " + std::strerror(errno));
}

std::string read_whole_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const size_t last_newline = text.find_last_of('\n');
  const size_t keep = last_newline == std::string::npos ? 0 : last_newline + 1;
  if (keep != text.size()) {
    if (::truncate(path.c_str(), static_cast<off_t>(keep)) != 0)
      throw InputError(path + ": cannot cut the torn last line");
    text.resize(keep);
  }
  return text;
}

}  // namespace spotkick::sim
