#include "log_csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace servowalk::testing {

LogColumns readLogCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) {
    names.push_back(name);
  }
  LogColumns columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string field;
    for (const std::string& name : names) {
      std::getline(row, field, ',');
      columns[name].push_back(field.empty() ? std::nan("") : std::stod(field));
    }
  }
  return columns;
}

}  // namespace servowalk::testing
