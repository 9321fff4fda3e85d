// Internal to core/shader_test: the pieces of a .shader_test line — text
// helpers, numbers as piglit's parse_floats / strtof_hex read them, and a
// [vertex data] column header (piglit-vbo.cpp).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shader_test/shader_test.h"

namespace pl::shadertest::lexing {

std::string_view skipSpace(std::string_view s);  // leading spaces and tabs removed
std::string_view trim(std::string_view s);       // and trailing white space
// If `s` starts with `word`, the rest after it (parse_str in shader_runner).
bool startsWith(std::string_view s, std::string_view word, std::string_view* rest = nullptr);

// Numbers separated by spaces, tabs, commas and parentheses.
std::vector<std::string> numberTokens(std::string_view s);
// The tokens parse_floats would read: all, or up to the first with text after its number.
std::vector<std::string> numberList(std::string_view s);
// strtof_hex / strtod_hex / strtol_hex ("0x…" is a bit pattern); true when the token's start parses.
bool parseFloatToken(const std::string& t, float& out);
bool parseDoubleToken(const std::string& t, double& out);
bool parseIntToken(const std::string& t, int32_t& out);
bool parseUintToken(const std::string& t, uint32_t& out);

// "name[i]/gltype/glsltype[/column]"; nullopt with `why` filled when malformed.
std::optional<VertexColumn> parseColumn(const std::string& header, std::string& why);

}  // namespace pl::shadertest::lexing
