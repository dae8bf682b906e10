#include "util/json_reader.h"

#include <cstdlib>
#include <limits>
#include <utility>

namespace ps {
namespace {

struct ParseFailure {
  size_t offset;
  std::string what;
};

struct Cursor {
  const char* text;
  size_t size;  // up to the first NUL outside a string, at most the whole text
  size_t pos;
  int max_depth;
};

bool at_end(const Cursor& c) { return c.pos >= c.size || c.text[c.pos] == '\0'; }

[[noreturn]] void fail(const Cursor& c, const std::string& what) {
  throw ParseFailure{c.pos, at_end(c) ? "unexpected end of the text: " + what : what};
}

char peek(const Cursor& c) { return at_end(c) ? '\0' : c.text[c.pos]; }

void skip_whitespace(Cursor& c) {
  while (!at_end(c)) {
    char ch = c.text[c.pos];
    if (ch != ' ' && ch != '\t' && ch != '\n' && ch != '\r') return;
    ++c.pos;
  }
}

void expect_word(Cursor& c, const char* word) {
  for (const char* w = word; *w; ++w, ++c.pos)
    if (peek(c) != *w) fail(c, std::string("invalid literal (expected ") + word + ")");
}

bool is_digit(char ch) { return ch >= '0' && ch <= '9'; }

void read_digits(Cursor& c, const char* what) {
  if (!is_digit(peek(c))) fail(c, std::string("invalid number (expected a digit ") + what + ")");
  while (is_digit(peek(c))) ++c.pos;
}

// -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
void read_number(Cursor& c, JsonValue& v) {
  size_t start = c.pos;
  if (peek(c) == '-') ++c.pos;
  if (peek(c) == '0') ++c.pos;
  else read_digits(c, "in the integer part");
  bool integer = true;
  if (peek(c) == '.') {
    ++c.pos;
    read_digits(c, "after the decimal point");
    integer = false;
  }
  if (peek(c) == 'e' || peek(c) == 'E') {
    ++c.pos;
    if (peek(c) == '+' || peek(c) == '-') ++c.pos;
    read_digits(c, "in the exponent");
    integer = false;
  }
  v.kind = JsonValue::Kind::number;
  v.integer_literal = integer;
  v.text.assign(c.text + start, c.pos - start);
  // strtod in the C locale (the program never sets another): overflow
  // gives +-HUGE_VAL, which is +-inf.
  v.number = std::strtod(v.text.c_str(), nullptr);
}

int hex_value(char ch) {
  if (ch >= '0' && ch <= '9') return ch - '0';
  if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
  if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
  return -1;
}

unsigned read_hex4(Cursor& c) {
  unsigned u = 0;
  for (int k = 0; k < 4; ++k, ++c.pos) {
    int h = c.pos < c.size ? hex_value(c.text[c.pos]) : -1;
    if (h < 0) fail(c, "invalid \\u escape (expected 4 hexadecimal digits)");
    u = u * 16 + unsigned(h);
  }
  return u;
}

void append_utf8(unsigned code, std::string& out) {
  if (code < 0x80) {
    out += char(code);
  } else if (code < 0x800) {
    out += char(0xc0 | (code >> 6));
    out += char(0x80 | (code & 0x3f));
  } else if (code < 0x10000) {
    out += char(0xe0 | (code >> 12));
    out += char(0x80 | ((code >> 6) & 0x3f));
    out += char(0x80 | (code & 0x3f));
  } else {
    out += char(0xf0 | (code >> 18));
    out += char(0x80 | ((code >> 12) & 0x3f));
    out += char(0x80 | ((code >> 6) & 0x3f));
    out += char(0x80 | (code & 0x3f));
  }
}

// Inside a string a NUL byte is a character, not the end of the text.
std::string read_string(Cursor& c) {
  ++c.pos;  // the opening quote
  std::string out;
  while (true) {
    if (c.pos >= c.size) fail(c, "a string is not closed");
    char ch = c.text[c.pos++];
    if (ch == '"') return out;
    if (ch != '\\') {
      out += ch;
      continue;
    }
    if (c.pos >= c.size) fail(c, "a string is not closed");
    char e = c.text[c.pos++];
    switch (e) {
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      case '/': out += '/'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        unsigned code = read_hex4(c);
        bool high = code >= 0xd800 && code < 0xdc00;
        if (high && c.pos + 1 < c.size && c.text[c.pos] == '\\' && c.text[c.pos + 1] == 'u') {
          size_t back = c.pos;
          c.pos += 2;
          unsigned low = read_hex4(c);
          if (low >= 0xdc00 && low < 0xe000) code = 0x10000 + ((code - 0xd800) << 10) + (low - 0xdc00);
          else c.pos = back;  // not a pair: each half stands alone
        }
        append_utf8(code, out);
        break;
      }
      default:
        --c.pos;
        fail(c, "invalid escape in a string");
    }
  }
}

void read_value(Cursor& c, int depth, JsonValue& v);

void enter(Cursor& c, int depth) {
  if (depth > c.max_depth)
    fail(c, "arrays and objects nested deeper than " + std::to_string(c.max_depth) + " levels");
}

// Past the opening bracket of an array or object; true when it closes at
// once (empty).
bool open_container(Cursor& c, int depth, JsonValue& v, JsonValue::Kind kind, char close) {
  enter(c, depth);
  v.kind = kind;
  ++c.pos;
  skip_whitespace(c);
  if (peek(c) != close) return false;
  ++c.pos;
  return true;
}

// After an element or member: true when `close` ends the container, false
// at the ',' before the next.
bool container_closes(Cursor& c, char close, const char* what) {
  skip_whitespace(c);
  char ch = peek(c);
  if (ch != close && ch != ',') fail(c, std::string("expected ',' or '") + close + "' in " + what);
  ++c.pos;
  return ch == close;
}

void read_array(Cursor& c, int depth, JsonValue& v) {
  if (open_container(c, depth, v, JsonValue::Kind::array, ']')) return;
  do {
    v.items.emplace_back();
    read_value(c, depth, v.items.back());
  } while (!container_closes(c, ']', "an array"));
}

void read_object(Cursor& c, int depth, JsonValue& v) {
  if (open_container(c, depth, v, JsonValue::Kind::object, '}')) return;
  do {
    skip_whitespace(c);
    if (peek(c) != '"') fail(c, "expected a member name in an object");
    v.keys.push_back(read_string(c));
    skip_whitespace(c);
    if (peek(c) != ':') fail(c, "expected ':' after a member name");
    ++c.pos;
    v.items.emplace_back();
    read_value(c, depth, v.items.back());
  } while (!container_closes(c, '}', "an object"));
}

// `depth`: arrays and objects around this value; c at its first byte.
void read_value_here(Cursor& c, int depth, JsonValue& v) {
  char ch = peek(c);
  switch (ch) {
    case '{': read_object(c, depth + 1, v); return;
    case '[': read_array(c, depth + 1, v); return;
    case '"':
      v.kind = JsonValue::Kind::string;
      v.text = read_string(c);
      return;
    case 't':
      expect_word(c, "true");
      v.kind = JsonValue::Kind::boolean;
      v.boolean = true;
      return;
    case 'f':
      expect_word(c, "false");
      v.kind = JsonValue::Kind::boolean;
      return;
    case 'n':
      expect_word(c, "null");
      return;
    default:
      if (ch == '-' || is_digit(ch)) {
        read_number(c, v);
        return;
      }
      fail(c, "expected a value");
  }
}

void read_value(Cursor& c, int depth, JsonValue& v) {
  skip_whitespace(c);
  v.begin = c.pos;
  read_value_here(c, depth, v);
  v.end = c.pos;
}

std::string where(const char* text, size_t size, size_t offset) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < offset && i < size; ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return " at line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

JsonParseResult parse_json(const char* text, size_t size, int max_depth) {
  JsonParseResult result;
  Cursor c{text, size, 0, max_depth};
  if (size >= 3 && (unsigned char)text[0] == 0xef && (unsigned char)text[1] == 0xbb &&
      (unsigned char)text[2] == 0xbf)
    c.pos = 3;
  try {
    read_value(c, 0, result.root);
    skip_whitespace(c);
    if (!at_end(c)) fail(c, "unexpected text after the value");
    result.ok = true;
  } catch (const ParseFailure& f) {
    result.error = f.what + where(text, size, f.offset);
    result.root = JsonValue{};
  }
  return result;
}

const JsonValue* json_member(const JsonValue& object, const std::string& key) {
  if (object.kind != JsonValue::Kind::object) return nullptr;
  for (size_t i = object.keys.size(); i-- > 0;)
    if (object.keys[i] == key) return &object.items[i];
  return nullptr;
}

bool json_integer_in(const JsonValue& v, int64_t lo, int64_t hi, int64_t* out) {
  if (v.kind != JsonValue::Kind::number || !v.integer_literal) return false;
  bool negative = v.text[0] == '-';
  // Magnitudes up to 2^63 (the most negative int64) are representable.
  const uint64_t limit = uint64_t(std::numeric_limits<int64_t>::max()) + (negative ? 1 : 0);
  uint64_t magnitude = 0;
  for (size_t i = negative ? 1 : 0; i < v.text.size(); ++i) {
    uint64_t digit = uint64_t(v.text[i] - '0');
    if (magnitude > (limit - digit) / 10) return false;
    magnitude = magnitude * 10 + digit;
  }
  int64_t value = negative ? (magnitude == limit ? std::numeric_limits<int64_t>::min() : -int64_t(magnitude))
                           : int64_t(magnitude);
  if (value < lo || value > hi) return false;
  *out = value;
  return true;
}

std::string json_describe(const JsonValue& v) {
  switch (v.kind) {
    case JsonValue::Kind::null: return "null";
    case JsonValue::Kind::boolean: return v.boolean ? "true" : "false";
    case JsonValue::Kind::string: return "a string";
    case JsonValue::Kind::array: return "an array";
    case JsonValue::Kind::object: return "an object";
    case JsonValue::Kind::number: break;
  }
  constexpr size_t kMaxShown = 24;
  return v.text.size() <= kMaxShown ? v.text : v.text.substr(0, kMaxShown) + "...";
}

}  // namespace ps
