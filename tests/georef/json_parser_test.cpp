// The strict JSON reader under SKETCH.json: what RFC 8259 allows, what it does
// not, and hostile input (deep nesting, huge numbers, broken UTF-8).
#include "json_value.hpp"

#include "../core/test_support.hpp"

#include <gtest/gtest.h>

#include <string>

namespace contour::georef::json {
namespace {

std::string error_of(const std::string& text)
{
    Result<Value> v = parse(text, "S.json");
    EXPECT_FALSE(v.ok()) << text;
    if (v.ok()) return {};
    EXPECT_EQ(v.status().code(), Errc::parse);
    return v.status().message();
}

TEST(JsonParser, ReadsEveryKindOfValueWithPositions)
{
    Result<Value> v =
        parse("{\n  \"a\": [1, -2.5e3, true, false, null],\n  \"b\": {\"c\": \"x\\u00e9\\n\"}\n}", "S.json");
    ASSERT_TRUE(v.ok()) << v.status().to_string();
    ASSERT_EQ(v->type, Type::object);
    ASSERT_EQ(v->members.size(), 2u);
    const Value& a = v->members[0].value;
    EXPECT_EQ(v->members[0].position.line, 2);
    EXPECT_EQ(v->members[0].position.column, 3);
    ASSERT_EQ(a.items.size(), 5u);
    EXPECT_EQ(a.items[1].number, -2500.0);
    EXPECT_EQ(a.items[1].text, "-2.5e3");
    EXPECT_TRUE(a.items[2].boolean);
    EXPECT_EQ(a.items[4].type, Type::null);
    EXPECT_EQ(a.items[1].position.column, 12);
    EXPECT_EQ(v->members[1].value.members[0].value.text, "x\xC3\xA9\n");
}

TEST(JsonParser, SurrogatePairsAndRawUtf8AreDecoded)
{
    Result<Value> v = parse(R"(["\ud83d\ude00", "caf\u00e9 \u6f22", "rib )"
                            "\xe2\x86\x92"
                            R"( face"])",
                            "S.json");
    ASSERT_TRUE(v.ok()) << v.status().to_string();
    EXPECT_EQ(v->items[0].text, "\xF0\x9F\x98\x80");
    EXPECT_EQ(v->items[2].text, "rib \xE2\x86\x92 face");
}

TEST(JsonParser, ErrorsNameLineAndColumn)
{
    EXPECT_EQ(error_of("{\n  \"a\": 1,\n  \"b\": tru\n}"), "S.json:3:8: unexpected 't', expected a value");
    EXPECT_EQ(error_of("{\"a\": 1,}"), "S.json:1:9: unexpected '}', expected a key in quotes");
    EXPECT_EQ(error_of("[1, 2,]"), "S.json:1:7: unexpected ']', expected a value");
    EXPECT_EQ(error_of("{\"a\": 1} x"), "S.json:1:10: unexpected text after the end of the document");
    EXPECT_EQ(error_of("{\"a\": 1, \"a\": 2}"), "S.json:1:10: duplicate key 'a' (first on line 1)");
    EXPECT_EQ(error_of("{\"a\" 1}"), "S.json:1:6: expected ':' after the key 'a'");
    EXPECT_EQ(error_of("[1 2]"), "S.json:1:4: unexpected '2', expected ',' or ']'");
    EXPECT_EQ(error_of("{\"a\": 1"), "S.json:1:8: unexpected end of the document inside an object");
    EXPECT_EQ(error_of(""), "S.json:1:1: unexpected end of the document, expected a value");
}

TEST(JsonParser, CommentsAndSingleQuotesAreNotJson)
{
    EXPECT_NE(error_of("{\"a\": 1 // metres\n}").find("expected ',' or '}'"), std::string::npos);
    EXPECT_NE(error_of("/* sketch */ {}").find("expected a value"), std::string::npos);
    EXPECT_NE(error_of("{'a': 1}").find("expected a key in quotes"), std::string::npos);
}

TEST(JsonParser, NumbersFollowTheGrammarAndMustFitADouble)
{
    EXPECT_NE(error_of("[01]").find("may not start with 0"), std::string::npos);
    EXPECT_NE(error_of("[1.]").find("decimal point"), std::string::npos);
    EXPECT_NE(error_of("[.5]").find("expected a value"), std::string::npos);
    EXPECT_NE(error_of("[+1]").find("expected a value"), std::string::npos);
    EXPECT_NE(error_of("[1e]").find("exponent"), std::string::npos);
    EXPECT_NE(error_of("[-]").find("followed by digits"), std::string::npos);
    EXPECT_EQ(error_of("[1, 1e400]"), "S.json:1:5: number out of range: 1e400");
    EXPECT_NE(error_of("[NaN]").find("expected a value"), std::string::npos);
    EXPECT_NE(error_of("[Infinity]").find("expected a value"), std::string::npos);
    EXPECT_NE(error_of("[" + std::string(100000, '9') + "]").find("number longer than 64"), std::string::npos);
    Result<Value> v = parse("[520000.123456789, 6700000.987654321, -0, 1E+2]", "S.json");
    ASSERT_TRUE(v.ok());
    EXPECT_EQ(v->items[0].number, 520000.123456789);
    EXPECT_EQ(v->items[1].number, 6700000.987654321);
    EXPECT_EQ(v->items[3].number, 100.0);
}

TEST(JsonParser, StringsRefuseControlCharactersBadEscapesAndBrokenUtf8)
{
    EXPECT_NE(error_of("[\"a\tb\"]").find("control character"), std::string::npos);
    EXPECT_NE(error_of("[\"a\\x\"]").find("unknown escape \\x"), std::string::npos);
    EXPECT_NE(error_of("[\"\\u12\"]").find("4 hexadecimal digits"), std::string::npos);
    EXPECT_NE(error_of("[\"\\ud83d\"]").find("without its low surrogate"), std::string::npos);
    EXPECT_NE(error_of("[\"\\ude00\"]").find("without its high surrogate"), std::string::npos);
    EXPECT_NE(error_of("[\"\xC0\xAF\"]").find("invalid UTF-8"), std::string::npos);      // overlong '/'
    EXPECT_NE(error_of("[\"\xED\xA0\x80\"]").find("invalid UTF-8"), std::string::npos);  // encoded surrogate
    EXPECT_NE(error_of("[\"\xE2\x86\"]").find("invalid UTF-8"), std::string::npos);      // cut short
    EXPECT_NE(error_of("[\"\xE2\x86").find("truncated"), std::string::npos);             // at the end
    EXPECT_NE(error_of("[\"\xFF\"]").find("invalid UTF-8 byte \\xFF"), std::string::npos);
    EXPECT_NE(error_of("[\"abc").find("end of the document in a string"), std::string::npos);
}

TEST(JsonParser, DeepNestingIsRefusedWithoutRecursingFurther)
{
    std::string ok(kMaxJsonDepth, '[');
    ok += std::string(kMaxJsonDepth, ']');
    EXPECT_TRUE(parse(ok, "S.json").ok());
    // A million brackets would overflow the stack of a naive reader.
    const std::string deep(1000000, '[');
    EXPECT_EQ(error_of(deep), "S.json:1:33: nested deeper than 32 levels");
    EXPECT_NE(error_of(std::string(40, '[') + "{\"a\":" + std::string(40, '{')).find("nested deeper"),
              std::string::npos);
}

TEST(JsonParser, ManyKeysAndLongArraysStayLinear)
{
    // Near the SKETCH.json size limit: 10^5 keys, then one duplicated at the end.
    std::string text = "{";
    for (int i = 0; i < 100000; ++i) text += "\"k" + std::to_string(i) + "\":0,";
    text += "\"k7\":1}";
    EXPECT_NE(error_of(text).find("duplicate key 'k7' (first on line 1)"), std::string::npos);
    std::string array = "[";
    for (int i = 0; i < 200000; ++i) array += "0,";
    array += "0]";
    Result<Value> v = parse(array, "S.json");
    ASSERT_TRUE(v.ok());
    EXPECT_EQ(v->items.size(), 200001u);
}

TEST(JsonParser, AByteOrderMarkIsSkippedAndCrLfCountsAsOneLine)
{
    Result<Value> v = parse("\xEF\xBB\xBF{\r\n\"a\": 1\r\n}", "S.json");
    ASSERT_TRUE(v.ok()) << v.status().to_string();
    EXPECT_EQ(v->members[0].position.line, 2);
    EXPECT_EQ(error_of("\xEF\xBB\xBF{\r\n\"a\": x}"), "S.json:2:6: unexpected 'x', expected a value");
}

}  // namespace
}  // namespace contour::georef::json
