#include "scratch_directory.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace servowalk::testing {

ScratchDirectory::ScratchDirectory(const std::string& prefix, const std::string& name)
    : path_(std::filesystem::temp_directory_path() /
            (prefix + "_" + std::to_string(getpid()) + "_" + name)) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string readTextFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeTextFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace servowalk::testing
