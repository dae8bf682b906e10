// A small ordered JSON object for --stats files: numbers, strings, booleans
// and nested objects, written in insertion order (so files diff cleanly).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "util/exact_text.h"

namespace ps {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double v) {
    items_.emplace_back(key, std::isfinite(v) ? exact_text(v) : "null");  // JSON has no inf or NaN
    return *this;
  }
  JsonObject& add(const std::string& key, int64_t v) { items_.emplace_back(key, std::to_string(v)); return *this; }
  JsonObject& add(const std::string& key, uint64_t v) { items_.emplace_back(key, std::to_string(v)); return *this; }
  JsonObject& add(const std::string& key, int v) { return add(key, int64_t(v)); }
  JsonObject& add(const std::string& key, bool v) { items_.emplace_back(key, v ? "true" : "false"); return *this; }
  JsonObject& add(const std::string& key, const std::string& v) { items_.emplace_back(key, quote(v)); return *this; }
  JsonObject& add(const std::string& key, const char* v) { return add(key, std::string(v)); }
  JsonObject& add(const std::string& key, const std::vector<double>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + (std::isfinite(v[i]) ? exact_text(v[i]) : "null");
    items_.emplace_back(key, out + "]");
    return *this;
  }
  JsonObject& add(const std::string& key, const JsonObject& v) { items_.emplace_back(key, v.str(indent_ + 2)); return *this; }

  std::string str(int indent = 0) const {
    std::string pad(size_t(indent) + 2, ' '), out = "{\n";
    for (size_t i = 0; i < items_.size(); ++i) {
      out += pad + quote(items_[i].first) + ": " + reindent(items_[i].second, indent) + (i + 1 < items_.size() ? ",\n" : "\n");
    }
    return out + std::string(size_t(indent), ' ') + "}";
  }

  // A JSON string (RFC 8259, section 7) of the bytes of `s`: quote,
  // backslash and control characters escaped; each byte that does not
  // belong to a UTF-8 character (a Linux path may hold any bytes) is
  // U+FFFD, so the file is always UTF-8 (section 8.1).
  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (size_t i = 0; i < s.size();) {
      const size_t n = utf8_length(s, i);
      if (n == 0) out += "\\ufffd";
      else if (n > 1) out.append(s, i, n);
      else out += escaped(s[i]);
      i += n == 0 ? 1 : n;
    }
    return out + "\"";
  }

 private:
  // One ASCII character inside a JSON string.
  static std::string escaped(char c) {
    switch (c) {
      case '"': return "\\\"";
      case '\\': return "\\\\";
      case '\n': return "\\n";
      case '\t': return "\\t";
      default:
        if (static_cast<unsigned char>(c) >= 0x20) return std::string(1, c);
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", unsigned(c));
        return buf;
    }
  }
  // The bytes of the UTF-8 character at s[i] (RFC 3629: no overlong form,
  // no surrogate, at most U+10FFFF), or 0 when none starts there.
  static size_t utf8_length(const std::string& s, size_t i) {
    const unsigned char lead = static_cast<unsigned char>(s[i]);
    if (lead < 0x80) return 1;
    const size_t n = lead >= 0xc2 && lead <= 0xdf ? 2 : lead >= 0xe0 && lead <= 0xef ? 3 : lead >= 0xf0 && lead <= 0xf4 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    uint32_t code = lead & (0x7f >> n);
    for (size_t k = 1; k < n; ++k) {
      const unsigned char next = static_cast<unsigned char>(s[i + k]);
      if ((next & 0xc0) != 0x80) return 0;
      code = code << 6 | (next & 0x3f);
    }
    const uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < least[n] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
    return n;
  }
  // Nested objects were rendered at indent 0: shift their lines to this depth.
  static std::string reindent(const std::string& v, int indent) {
    std::string out;
    for (char c : v) {
      out += c;
      if (c == '\n') out += std::string(size_t(indent) + 2, ' ');
    }
    return out;
  }
  int indent_ = 0;
  std::vector<std::pair<std::string, std::string>> items_;
};

}  // namespace ps
