#include "servowalk/app/json_file.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace servowalk::app {

namespace {

// nlohmann's message without its "[json.exception.parse_error.101] " prefix; one line (it
// shows control characters in the text it quotes as <U+000A>).
std::string withoutPrefix(const char* what) {
  const std::string message = what;
  const std::size_t end = message.find("] ");
  return message.rfind("[json.exception.", 0) == 0 && end != std::string::npos
             ? message.substr(end + 2)
             : message;
}

}  // namespace

nlohmann::ordered_json finiteOrNull(double value) {
  return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json finiteOrNull(const std::optional<double>& value) {
  return value ? finiteOrNull(*value) : nlohmann::ordered_json(nullptr);
}

std::string jsonText(const nlohmann::ordered_json& document) {
  return document.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

JsonDocument JsonDocument::parse(const std::string& text, const std::string& source) {
  try {
    return {std::make_shared<const nlohmann::json>(
                nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/true,
                                      /*ignore_comments=*/false)),
            source};
  } catch (const nlohmann::json::exception& error) {  // a parse error, or a number overflow
    throw JsonError(source + ": " + withoutPrefix(error.what()));
  }
}

JsonDocument JsonDocument::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw JsonError(path + ": cannot read the file");
  }
  std::stringstream text;
  text << in.rdbuf();  // an empty file reads as "" and fails to parse, naming the file
  return parse(text.str(), path);
}

void JsonDocument::fail(const std::string& path, const std::string& what) const {
  throw JsonError(source_ + ": " + path + ": " + what);
}

const nlohmann::json* JsonDocument::find(const std::string& path) const {
  const nlohmann::json* value = root_.get();
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (value->is_null()) {
      return nullptr;
    }
    if (!value->is_object()) {
      const std::string parent = begin == 0 ? "the document" : path.substr(0, begin - 1);
      fail(path, parent + " is " + value->type_name() + ", not an object");
    }
    const auto member = value->find(key);
    if (member == value->end()) {
      return nullptr;
    }
    value = &*member;
    if (dot == std::string::npos) {
      return value;
    }
    begin = dot + 1;
  }
}

bool JsonDocument::has(const std::string& path) const {
  return find(path) != nullptr;
}

std::optional<double> JsonDocument::number(const std::string& path) const {
  const nlohmann::json* value = find(path);
  if (value == nullptr || value->is_null()) {
    return std::nullopt;
  }
  if (!value->is_number()) {
    fail(path, std::string("is ") + value->type_name() + ", not a number");
  }
  return value->get<double>();
}

std::optional<bool> JsonDocument::boolean(const std::string& path) const {
  const nlohmann::json* value = find(path);
  if (value == nullptr || value->is_null()) {
    return std::nullopt;
  }
  if (!value->is_boolean()) {
    fail(path, std::string("is ") + value->type_name() + ", not true or false");
  }
  return value->get<bool>();
}

std::optional<std::string> JsonDocument::string(const std::string& path) const {
  const nlohmann::json* value = find(path);
  if (value == nullptr || value->is_null()) {
    return std::nullopt;
  }
  if (!value->is_string()) {
    fail(path, std::string("is ") + value->type_name() + ", not a string");
  }
  return value->get<std::string>();
}

}  // namespace servowalk::app
