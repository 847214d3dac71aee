#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace servowalk::testing {

// A run's log.csv as columns of numbers by header name, one per tick; an empty field is NaN.
using LogColumns = std::map<std::string, std::vector<double>>;
[[nodiscard]] LogColumns readLogCsv(const std::filesystem::path& path);

}  // namespace servowalk::testing
