#pragma once

#include <string>

namespace servowalk::config {

// The whole content of the file at `path`; a file that cannot be opened is a LoadError naming
// it ("cannot open file").
[[nodiscard]] std::string readTextFile(const std::string& path);

}  // namespace servowalk::config
