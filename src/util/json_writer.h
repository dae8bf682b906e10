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

  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
          } else {
            out += c;
          }
      }
    }
    return out + "\"";
  }

 private:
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
