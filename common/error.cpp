#include "common/error.hpp"

namespace spotkick {

std::string format_location(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!key.empty()) out += "key '" + key + "': ";
  out += message;
  return out;
}

void throw_input_error(const std::string& file, int line, const std::string& key,
                       const std::string& message) {
  throw InputError(format_location(file, line, key, message));
}

}  // namespace spotkick
