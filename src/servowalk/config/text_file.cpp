#include "servowalk/config/text_file.hpp"

#include <fstream>
#include <sstream>

#include "servowalk/config/load_error.hpp"

namespace servowalk::config {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw LoadError(path, "", "cannot open file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace servowalk::config
