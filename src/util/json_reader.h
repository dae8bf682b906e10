// A JSON reader (RFC 8259) into plain data, with a bound on the nesting
// depth. It exists so that a file can be checked before a library with a
// recursive parser sees it (tinygltf's values recurse once per level: a
// 53 KB file nesting arrays 20,000 deep overflows the stack), and so that
// values such a library silently drops or clamps can be seen as written.
//
// It accepts every text nlohmann::json (tinygltf's parser) accepts; it is
// laxer only where that one is stricter than needed here: strings are not
// checked to be UTF-8, and a number too large for a double reads as inf.
// As nlohmann::json does, it skips a UTF-8 byte order mark, takes a NUL
// byte outside strings as the end of the text, and keeps the last of two
// members of the same name (json_member finds the last).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ps {

struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  bool boolean = false;
  double number = 0;              // numbers: the value, +-inf beyond a double
  bool integer_literal = false;   // numbers: written without fraction or exponent
  std::string text;               // strings: the decoded value; numbers: the literal as written
  std::vector<std::string> keys;  // objects: member names in file order
  std::vector<JsonValue> items;   // arrays: the elements; objects: the values of `keys`
  size_t begin = 0, end = 0;      // where the value lies in the parsed text: bytes [begin, end)
};

struct JsonParseResult {
  bool ok = false;
  JsonValue root;
  std::string error;  // when !ok: "<what> at line L, column C", one line
};

// Parses `size` bytes. Nesting deeper than max_depth arrays and objects
// is an error ("nesting deeper than N levels at line L, column C") found
// before any deeper value is read.
JsonParseResult parse_json(const char* text, size_t size, int max_depth);

// The value of `object`'s member `key` (the last of that name), or nullptr
// when `object` is not an object or has no such member.
const JsonValue* json_member(const JsonValue& object, const std::string& key);

// Whether `v` is a number written as an integer (nlohmann::json's integer
// kinds) whose value lies in [lo, hi]; *out gets the value.
bool json_integer_in(const JsonValue& v, int64_t lo, int64_t hi, int64_t* out);

// "a string", "an array", "an object", "null", "true", "false", or the
// number as written (at most 24 characters): for messages.
std::string json_describe(const JsonValue& v);

}  // namespace ps
