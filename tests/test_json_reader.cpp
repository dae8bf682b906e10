// The JSON reader the glTF checks parse with (util/json_reader.h): values
// as written, the depth limit at its boundary, the places where it follows
// nlohmann::json (BOM, NUL, duplicate members), and one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "util/json_reader.h"

namespace ps {
namespace {

JsonParseResult parse(const std::string& text, int max_depth = 64) {
  return parse_json(text.data(), text.size(), max_depth);
}

std::string nested_arrays(int depth) { return std::string(size_t(depth), '[') + std::string(size_t(depth), ']'); }

TEST(JsonReader, ReadsEveryKindOfValue) {
  JsonParseResult r = parse(R"({"a": [1, -2.5e3, true, false, null], "s": "x\"\\\/\n\u00e9\ud83d\ude00", "o": {}})");
  ASSERT_TRUE(r.ok) << r.error;
  const JsonValue* a = json_member(r.root, "a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->kind, JsonValue::Kind::array);
  ASSERT_EQ(a->items.size(), 5u);
  EXPECT_EQ(a->items[0].number, 1.0);
  EXPECT_TRUE(a->items[0].integer_literal);
  EXPECT_EQ(a->items[1].number, -2500.0);
  EXPECT_FALSE(a->items[1].integer_literal);
  EXPECT_EQ(a->items[1].text, "-2.5e3");
  EXPECT_TRUE(a->items[2].boolean);
  EXPECT_EQ(a->items[3].kind, JsonValue::Kind::boolean);
  EXPECT_FALSE(a->items[3].boolean);
  EXPECT_EQ(a->items[4].kind, JsonValue::Kind::null);
  // U+00E9 is C3 A9 in UTF-8, U+1F600 (a surrogate pair) F0 9F 98 80.
  EXPECT_EQ(json_member(r.root, "s")->text, "x\"\\/\n\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_EQ(json_member(r.root, "o")->kind, JsonValue::Kind::object);
  EXPECT_EQ(json_member(r.root, "missing"), nullptr);
  EXPECT_EQ(json_member(*a, "a"), nullptr) << "an array has no members";
}

TEST(JsonReader, EscapedMemberNamesAreDecoded) {
  JsonParseResult r = parse(R"({"by\u0074eOffset": 4})");
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_NE(json_member(r.root, "byteOffset"), nullptr);
}

// Each value knows the bytes it was read from, so that a caller can
// replace one in the text (the glTF loader does, for buffers it reads
// itself: scene/gltf_load.h).
TEST(JsonReader, EachValueKnowsWhereItLiesInTheText) {
  const std::string text = " {\"uri\" : \"a\\\"b.bin\" ,\"n\":[ 12, {}, -0.5e1 ]}\n";
  JsonParseResult r = parse(text);
  ASSERT_TRUE(r.ok) << r.error;
  auto bytes = [&](const JsonValue& v) { return text.substr(v.begin, v.end - v.begin); };
  EXPECT_EQ(bytes(r.root), text.substr(1, text.size() - 2));
  EXPECT_EQ(bytes(*json_member(r.root, "uri")), "\"a\\\"b.bin\"");
  const JsonValue& n = *json_member(r.root, "n");
  EXPECT_EQ(bytes(n), "[ 12, {}, -0.5e1 ]");
  EXPECT_EQ(bytes(n.items[0]), "12");
  EXPECT_EQ(bytes(n.items[1]), "{}");
  EXPECT_EQ(bytes(n.items[2]), "-0.5e1");
}

TEST(JsonReader, TheLastOfTwoMembersOfOneNameCounts) {
  JsonParseResult r = parse(R"({"k": 1, "k": 2})");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(json_member(r.root, "k")->number, 2.0);
}

TEST(JsonReader, DepthIsLimitedAtExactlyMaxDepth) {
  EXPECT_TRUE(parse(nested_arrays(64)).ok);
  JsonParseResult deeper = parse(nested_arrays(65));
  EXPECT_FALSE(deeper.ok);
  // The 65th '[' is at column 65.
  EXPECT_EQ(deeper.error, "arrays and objects nested deeper than 64 levels at line 1, column 65");
  EXPECT_TRUE(parse(R"({"a": {"b": [[]]}})", 4).ok);
  EXPECT_FALSE(parse(R"({"a": {"b": [[{}]]}})", 4).ok);
}

TEST(JsonReader, TwentyThousandLevelsAreRefusedWithoutRecursingThatDeep) {
  JsonParseResult r = parse(nested_arrays(20000));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("nested deeper than 64 levels"), std::string::npos) << r.error;
}

TEST(JsonReader, BracketsInsideStringsDoNotCount) {
  std::string brackets(1000, '[');
  EXPECT_TRUE(parse("[\"" + brackets + "\", \"\\\"[[[\"]", 2).ok);
}

TEST(JsonReader, ByteOrderMarkAndTrailingNulAreAcceptedAsNlohmannDoes) {
  EXPECT_TRUE(parse("\xef\xbb\xbf{\"a\": 1}").ok);
  EXPECT_TRUE(parse(std::string("{\"a\": 1}  \0\0\0", 13)).ok);
  // A NUL inside a string is a character.
  JsonParseResult r = parse(std::string("[\"a\0b\"]", 7));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.root.items[0].text, std::string("a\0b", 3));
}

TEST(JsonReader, MalformedTextIsOneLineNamingWhere) {
  JsonParseResult cut = parse("{\"a\": [1,\n2");
  EXPECT_FALSE(cut.ok);
  EXPECT_EQ(cut.error, "unexpected end of the text: expected ',' or ']' in an array at line 2, column 2");
  for (const char* bad : {"", "   ", "{\"a\" 1}", "[1,]", "[01]", "[1.]", "[.5]", "[-]", "[1e]", "[tru]",
                          "{\"a\":1} x", "[\"\\x\"]", "[\"\\u12g4\"]", "{1: 2}", "[\"open", "NaN", "[Infinity]"}) {
    JsonParseResult r = parse(bad);
    EXPECT_FALSE(r.ok) << bad;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(" at line "), std::string::npos) << r.error;
  }
}

TEST(JsonReader, NumberBeyondADoubleReadsAsInfinity) {
  JsonParseResult r = parse("[1e400, -1e400]");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.root.items[0].number, HUGE_VAL);
  EXPECT_EQ(r.root.items[1].number, -HUGE_VAL);
}

TEST(JsonReader, IntegersInRange) {
  JsonParseResult r = parse("[0, -1, 2147483647, 2147483648, 9223372036854775807, 9223372036854775808, "
                            "-9223372036854775808, -9223372036854775809, 4.0, 1e2, -0, 18446744073709551617]");
  ASSERT_TRUE(r.ok) << r.error;
  const auto& v = r.root.items;
  int64_t n = 0;
  EXPECT_TRUE(json_integer_in(v[0], 0, 10, &n) && n == 0);
  EXPECT_FALSE(json_integer_in(v[1], 0, 10, &n));
  EXPECT_TRUE(json_integer_in(v[1], -1, 10, &n) && n == -1);
  EXPECT_TRUE(json_integer_in(v[2], 0, 2147483647, &n) && n == 2147483647);
  EXPECT_FALSE(json_integer_in(v[3], 0, 2147483647, &n));
  EXPECT_TRUE(json_integer_in(v[4], 0, INT64_MAX, &n) && n == INT64_MAX);
  EXPECT_FALSE(json_integer_in(v[5], 0, INT64_MAX, &n));
  EXPECT_TRUE(json_integer_in(v[6], INT64_MIN, 0, &n) && n == INT64_MIN);
  EXPECT_FALSE(json_integer_in(v[7], INT64_MIN, 0, &n));
  EXPECT_FALSE(json_integer_in(v[8], 0, 10, &n)) << "4.0 is not an integer literal (nlohmann reads a float)";
  EXPECT_FALSE(json_integer_in(v[9], 0, 1000, &n));
  EXPECT_TRUE(json_integer_in(v[10], 0, 0, &n) && n == 0);
  EXPECT_FALSE(json_integer_in(v[11], 0, 10, &n)) << "2^64 + 1 must not wrap around to 1";
  JsonValue text;
  text.kind = JsonValue::Kind::string;
  text.text = "4";
  EXPECT_FALSE(json_integer_in(text, 0, 10, &n));
}

TEST(JsonReader, DescribeForMessages) {
  JsonParseResult r = parse("[\"s\", [], {}, null, true, -12, 1.25e-300, 123456789012345678901234567890]");
  ASSERT_TRUE(r.ok) << r.error;
  const auto& v = r.root.items;
  EXPECT_EQ(json_describe(v[0]), "a string");
  EXPECT_EQ(json_describe(v[1]), "an array");
  EXPECT_EQ(json_describe(v[2]), "an object");
  EXPECT_EQ(json_describe(v[3]), "null");
  EXPECT_EQ(json_describe(v[4]), "true");
  EXPECT_EQ(json_describe(v[5]), "-12");
  EXPECT_EQ(json_describe(v[6]), "1.25e-300");
  EXPECT_EQ(json_describe(v[7]), "123456789012345678901234...");
}

}  // namespace
}  // namespace ps
