#include "servowalk/app/summary_reader.hpp"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace servowalk::app {

struct SummaryReader::Value {
  enum class Kind { kNull, kBoolean, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<Value> items;
  // In document order; keys are unique (the parser rejects duplicates).
  std::vector<std::pair<std::string, Value>> members;
};

namespace {

using Value = SummaryReader::Value;

constexpr int kMaxDepth = 64;

// A recursive-descent parser over the whole text (RFC 8259 grammar).
class Parser {
 public:
  explicit Parser(const std::string& text) : text_(text) {}

  Value document() {
    Value value = parseValue(0);
    skipWhitespace();
    if (pos_ != text_.size()) {
      fail("text after the JSON value");
    }
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw JsonError("line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                    what);
  }

  bool atEnd() const { return pos_ >= text_.size(); }
  char peek() const { return atEnd() ? '\0' : text_[pos_]; }

  void skipWhitespace() {
    while (!atEnd() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
                        text_[pos_] == '\r')) {
      ++pos_;
    }
  }

  bool consumeWord(const char* word) {
    const std::string_view w(word);
    if (text_.compare(pos_, w.size(), w) != 0) {
      return false;
    }
    pos_ += w.size();
    return true;
  }

  void expect(char c) {
    if (peek() != c) {
      fail(atEnd() ? std::string("unexpected end, expected '") + c + "'"
                   : std::string("expected '") + c + "'");
    }
    ++pos_;
  }

  Value parseValue(int depth) {
    skipWhitespace();
    Value value;
    const char c = peek();
    if (c == '{') {
      value.kind = Value::Kind::kObject;
      parseObject(value, depth);
    } else if (c == '[') {
      value.kind = Value::Kind::kArray;
      parseArray(value, depth);
    } else if (c == '"') {
      value.kind = Value::Kind::kString;
      value.text = parseString();
    } else if (consumeWord("true")) {
      value.kind = Value::Kind::kBoolean;
      value.boolean = true;
    } else if (consumeWord("false")) {
      value.kind = Value::Kind::kBoolean;
    } else if (consumeWord("null")) {
      value.kind = Value::Kind::kNull;
    } else if (c == '-' || c == 'n' || c == 'i' || (c >= '0' && c <= '9')) {
      value.kind = Value::Kind::kNumber;
      value.number = parseNumber();
    } else {
      fail(atEnd() ? "unexpected end, expected a value" : "expected a value");
    }
    return value;
  }

  // `depth` counts the arrays and objects around this one.
  void checkDepth(int depth) const {
    if (depth >= kMaxDepth) {
      fail("nested deeper than " + std::to_string(kMaxDepth));
    }
  }

  void parseObject(Value& object, int depth) {
    checkDepth(depth);
    expect('{');
    skipWhitespace();
    if (peek() == '}') {
      ++pos_;
      return;
    }
    while (true) {
      skipWhitespace();
      if (peek() != '"') {
        fail("expected a key in double quotes");
      }
      const std::size_t key_pos = pos_;
      std::string key = parseString();
      for (const auto& member : object.members) {
        if (member.first == key) {
          pos_ = key_pos;
          fail("duplicate key \"" + key + "\"");
        }
      }
      skipWhitespace();
      expect(':');
      Value member = parseValue(depth + 1);
      object.members.emplace_back(std::move(key), std::move(member));
      skipWhitespace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect('}');
      return;
    }
  }

  void parseArray(Value& array, int depth) {
    checkDepth(depth);
    expect('[');
    skipWhitespace();
    if (peek() == ']') {
      ++pos_;
      return;
    }
    while (true) {
      array.items.push_back(parseValue(depth + 1));
      skipWhitespace();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      expect(']');
      return;
    }
  }

  unsigned hex4() {
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = peek();
      unsigned digit = 0;
      if (c >= '0' && c <= '9') {
        digit = static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        digit = static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        digit = static_cast<unsigned>(c - 'A' + 10);
      } else {
        fail("\\u needs four hexadecimal digits");
      }
      code = code * 16 + digit;
      ++pos_;
    }
    return code;
  }

  static void appendUtf8(std::string& out, unsigned code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  // Bytes from 0x80 up are taken as they are (the summary's strings are ASCII).
  std::string parseString() {
    expect('"');
    std::string out;
    while (true) {
      if (atEnd()) {
        fail("unterminated string");
      }
      const char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) {
        fail("control character in a string");
      }
      ++pos_;
      if (c != '\\') {
        out += c;
        continue;
      }
      const char e = peek();
      ++pos_;
      switch (e) {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = hex4();
          if (code >= 0xDC00 && code <= 0xDFFF) {
            fail("unpaired low surrogate");
          }
          if (code >= 0xD800 && code <= 0xDBFF) {
            if (!consumeWord("\\u")) {
              fail("unpaired high surrogate");
            }
            const unsigned low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) {
              fail("unpaired high surrogate");
            }
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          }
          appendUtf8(out, code);
          break;
        }
        default:
          --pos_;
          fail("invalid escape");
      }
    }
  }

  bool digit() const { return peek() >= '0' && peek() <= '9'; }

  double parseNumber() {
    const std::size_t start = pos_;
    const bool negative = peek() == '-';
    if (negative) {
      ++pos_;
    }
    if (consumeWord("nan")) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (consumeWord("inf")) {
      return negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    }
    if (peek() == '0') {
      ++pos_;
      if (digit()) {
        fail("leading zero in a number");
      }
    } else if (digit()) {
      while (digit()) {
        ++pos_;
      }
    } else {
      fail("expected a digit");
    }
    if (peek() == '.') {
      ++pos_;
      if (!digit()) {
        fail("expected a digit after the decimal point");
      }
      while (digit()) {
        ++pos_;
      }
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') {
        ++pos_;
      }
      if (!digit()) {
        fail("expected a digit in the exponent");
      }
      while (digit()) {
        ++pos_;
      }
    }
    double value = 0.0;
    const auto result = std::from_chars(text_.data() + start, text_.data() + pos_, value);
    if (result.ec != std::errc() || result.ptr != text_.data() + pos_) {
      pos_ = start;
      fail("number out of range");
    }
    return value;
  }

  const std::string& text_;
  std::size_t pos_ = 0;
};

const char* kindName(Value::Kind kind) {
  switch (kind) {
    case Value::Kind::kNull:
      return "null";
    case Value::Kind::kBoolean:
      return "a boolean";
    case Value::Kind::kNumber:
      return "a number";
    case Value::Kind::kString:
      return "a string";
    case Value::Kind::kArray:
      return "an array";
    case Value::Kind::kObject:
      return "an object";
  }
  return "?";
}

}  // namespace

SummaryReader SummaryReader::parse(const std::string& text) {
  return SummaryReader(std::make_shared<const Value>(Parser(text).document()));
}

SummaryReader SummaryReader::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw JsonError(path + ": cannot open file");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse(text.str());
  } catch (const JsonError& error) {
    throw JsonError(path + ": " + error.what());
  }
}

const SummaryReader::Value* SummaryReader::find(const std::string& path) const {
  const Value* value = root_.get();
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    if (value->kind == Value::Kind::kNull) {
      return nullptr;
    }
    if (value->kind != Value::Kind::kObject) {
      const std::string parent = begin == 0 ? "the document" : path.substr(0, begin - 1);
      std::string what = path;
      what.append(": ").append(parent).append(" is ").append(kindName(value->kind));
      throw JsonError(what.append(", not an object"));
    }
    const Value* next = nullptr;
    for (const auto& member : value->members) {
      if (member.first == key) {
        next = &member.second;
        break;
      }
    }
    if (next == nullptr) {
      return nullptr;
    }
    value = next;
    if (dot == std::string::npos) {
      return value;
    }
    begin = dot + 1;
  }
}

bool SummaryReader::has(const std::string& path) const {
  return find(path) != nullptr;
}

std::optional<double> SummaryReader::number(const std::string& path) const {
  const Value* value = find(path);
  if (value == nullptr || value->kind == Value::Kind::kNull) {
    return std::nullopt;
  }
  if (value->kind != Value::Kind::kNumber) {
    throw JsonError(path + ": is " + std::string(kindName(value->kind)) + ", not a number");
  }
  return value->number;
}

std::optional<bool> SummaryReader::boolean(const std::string& path) const {
  const Value* value = find(path);
  if (value == nullptr || value->kind == Value::Kind::kNull) {
    return std::nullopt;
  }
  if (value->kind != Value::Kind::kBoolean) {
    throw JsonError(path + ": is " + std::string(kindName(value->kind)) + ", not true or false");
  }
  return value->boolean;
}

std::optional<std::string> SummaryReader::string(const std::string& path) const {
  const Value* value = find(path);
  if (value == nullptr || value->kind == Value::Kind::kNull) {
    return std::nullopt;
  }
  if (value->kind != Value::Kind::kString) {
    throw JsonError(path + ": is " + std::string(kindName(value->kind)) + ", not a string");
  }
  return value->text;
}

}  // namespace servowalk::app
