#pragma once

#include <filesystem>
#include <string>

namespace servowalk::testing {

// What two strict JSON readers independent of the writer say of `file`: "" when both Python's
// json module (with NaN, Infinity and -Infinity refused: it accepts them by default) and jq read
// it as one valid document; otherwise each one's complaint, prefixed by its name.
[[nodiscard]] std::string strictJsonProblems(const std::filesystem::path& file);

}  // namespace servowalk::testing
