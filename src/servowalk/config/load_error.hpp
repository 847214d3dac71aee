#pragma once

#include <stdexcept>
#include <string>

namespace servowalk::config {

// The one error type thrown while loading a file (URDF, robot module, scenario). Its message
// is a single line that names the file and the key or element at fault, e.g.
// "robots/x/module.yaml: feet.left.length: must be positive (got -0.2)".
class LoadError : public std::runtime_error {
 public:
  LoadError(const std::string& file, const std::string& where, const std::string& what);

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }

 private:
  std::string file_;
  std::string where_;
};

}  // namespace servowalk::config
