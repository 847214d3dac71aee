#include "servowalk/config/load_error.hpp"

namespace servowalk::config {

namespace {

std::string formatMessage(const std::string& file, const std::string& where,
                          const std::string& what) {
  std::string message = file;
  if (!where.empty()) {
    message += ": " + where;
  }
  message += ": " + what;
  for (char& c : message) {
    if (c == '\n' || c == '\r') {
      c = ' ';
    }
  }
  return message;
}

}  // namespace

LoadError::LoadError(const std::string& file, const std::string& where, const std::string& what)
    : std::runtime_error(formatMessage(file, where, what)), file_(file), where_(where) {}

}  // namespace servowalk::config
