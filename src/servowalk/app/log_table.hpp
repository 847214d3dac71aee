#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace servowalk::app {

// A run's log.csv read back (docs/scenario.md, Outputs): one vector of values per column, one
// value per control tick; an empty field is NaN.
struct LogTable {
  std::filesystem::path path;
  std::vector<std::string> names;  // the header's column names, in the file's order
  std::map<std::string, std::vector<double>> columns;

  [[nodiscard]] bool has(const std::string& name) const { return columns.contains(name); }
  // A column; one that is absent is a config::LoadError naming the file and the column.
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] std::size_t rows() const;
};

// Reads `path`. A missing file, a row with another number of fields than the header or a
// field that is not a number is a config::LoadError naming the file (and the line).
[[nodiscard]] LogTable readLogTable(const std::filesystem::path& path);

}  // namespace servowalk::app
