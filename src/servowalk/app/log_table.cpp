#include "servowalk/app/log_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "servowalk/config/load_error.hpp"

namespace servowalk::app {

namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) {
    fields.push_back(field);
  }
  if (!line.empty() && line.back() == ',') {
    fields.emplace_back();
  }
  return fields;
}

// A field's value: NaN when empty; nullopt when it is not a number.
std::optional<double> parseField(const std::string& field) {
  if (field.empty()) {
    return std::nan("");
  }
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [stop, error] = std::from_chars(field.data(), end, value);
  if (error != std::errc() || stop != end) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

const std::vector<double>& LogTable::column(const std::string& name) const {
  const auto found = columns.find(name);
  if (found == columns.end()) {
    throw config::LoadError(path.string(), name, "no such column");
  }
  return found->second;
}

std::size_t LogTable::rows() const {
  return columns.empty() ? 0 : columns.begin()->second.size();
}

LogTable readLogTable(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw config::LoadError(path.string(), "", "cannot read the file");
  }
  LogTable table;
  table.path = path;
  std::string line;
  std::getline(in, line);
  table.names = splitFields(line);
  std::vector<std::vector<double>*> by_index;
  for (const std::string& name : table.names) {
    if (table.columns.contains(name)) {
      throw config::LoadError(path.string(), "line 1", "column " + name + " twice");
    }
    by_index.push_back(&table.columns[name]);
  }
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> fields = splitFields(line);
    const std::string where = "line " + std::to_string(number);
    if (fields.size() != table.names.size()) {
      throw config::LoadError(path.string(), where,
                              std::to_string(fields.size()) + " fields, the header has " +
                                  std::to_string(table.names.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::optional<double> value = parseField(fields[i]);
      if (!value) {
        throw config::LoadError(
            path.string(), where,
            "'" + fields[i] + "' in column " + table.names[i] + " is not a number");
      }
      by_index[i]->push_back(*value);
    }
  }
  return table;
}

}  // namespace servowalk::app
