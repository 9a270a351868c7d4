// A strict JSON (RFC 8259) reader for small description files such as
// SKETCH.json: no comments, no trailing commas, no duplicate keys, valid UTF-8,
// numbers that fit a double, nesting at most kMaxJsonDepth deep. Every value
// remembers its line and column for messages. Built for hostile input: it
// never recurses deeper than the limit and never reads past the buffer.
#pragma once

#include "contour/status.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace contour::georef::json {

inline constexpr int kMaxJsonDepth = 32;
inline constexpr size_t kMaxNumberChars = 64;  // longer numbers are refused rather than rounded in silence

struct Position {
    int64_t line = 1;
    int64_t column = 1;  // 1-based, in bytes
};

enum class Type { null, boolean, number, string, array, object };
const char* type_name(Type type);

struct Member;

struct Value {
    Type type = Type::null;
    Position position;
    bool boolean = false;
    double number = 0.0;
    std::string text;  // a string's contents, or a number's token as written
    std::vector<Value> items;
    std::vector<Member> members;  // in file order
};

struct Member {
    std::string key;
    Position position;  // of the key
    Value value;
};

// Errors are Errc::parse, "<display_name>:<line>:<column>: <problem>".
Result<Value> parse(std::string_view text, std::string_view display_name);

}  // namespace contour::georef::json
