#pragma once

#include <string>

namespace servowalk::app {

// `text` as a JSON string literal: quoted, with '"' and '\' escaped and control characters
// written as \u00XX (RFC 8259, §7).
[[nodiscard]] std::string jsonQuoted(const std::string& text);

}  // namespace servowalk::app
