#pragma once

#include <filesystem>
#include <string>

namespace servowalk::testing {

// A fresh folder for one test under the system temp directory, named from `prefix`, the
// process id and `name` (parallel CTest processes and tests do not collide), removed with its
// contents on destruction.
class ScratchDirectory {
 public:
  ScratchDirectory(const std::string& prefix, const std::string& name);
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The whole text of a file ("" when it cannot be read), and a file written with `text`.
[[nodiscard]] std::string readTextFile(const std::filesystem::path& path);
void writeTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace servowalk::testing
