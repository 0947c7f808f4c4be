// Tests of io/project/tokenizer: blanks, comments, quotes, key=value, bad bytes.
#include "alidade/io/project/tokenizer.hpp"

#include "alidade/models/input_error.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using alidade::io::SourcePosition;
using alidade::io::Token;
using alidade::io::tokenize_line;

namespace {

const std::string kFile = "t.adj";
const SourcePosition kAt{&kFile, 7};

std::vector<Token> tokens(std::string_view line) {
  std::vector<Token> result;
  tokenize_line(line, kAt, result);
  return result;
}

std::string error_of(std::string_view line) {
  try {
    tokens(line);
  } catch (const alidade::models::InputError& error) {
    return error.what();
  }
  FAIL("no InputError for " << line);
  return {};
}

}  // namespace

TEST_CASE("tokenizer: positional and key=value fields, blanks, comments") {
  const auto t = tokens(" \timage  1001\tp1 1.5 -2 sigma=3um # comment \"x\"\r");
  REQUIRE(t.size() == 6);
  CHECK(t[0].value == "image");
  CHECK(t[1].value == "1001");
  CHECK(t[4].value == "-2");
  CHECK(t[5].key == "sigma");
  CHECK(t[5].value == "3um");
  CHECK(t[5].text == "sigma=3um");
  CHECK(tokens("# only a comment").empty());
  CHECK(tokens("   \t \r").empty());
  const auto glued = tokens("point p1#glued");
  REQUIRE(glued.size() == 2);
  CHECK(glued[1].value == "p1");
  const auto twice = tokens("a=b=c");
  CHECK(twice[0].key == "a");
  CHECK(twice[0].value == "b=c");
}

TEST_CASE("tokenizer: quotes") {
  const auto t = tokens("title \"a # b=c\" key=\"x y\" \"\"");
  REQUIRE(t.size() == 4);
  CHECK(t[1].value == "a # b=c");
  CHECK(t[1].quoted);
  CHECK(t[1].key.empty());
  CHECK(t[2].key == "key");
  CHECK(t[2].value == "x y");
  CHECK(t[2].quoted);
  CHECK(t[3].value.empty());
  CHECK(tokens("title \"x\"#c").size() == 2);
  CHECK_THAT(error_of("title \"open"),
             Catch::StartsWith("t.adj:7: unterminated quoted string (got '\"open')"));
  CHECK_THAT(error_of("title ab\"c\""), Catch::Contains("a quote may only open a token"));
  CHECK_THAT(error_of("title \"ab\"c"), Catch::Contains("text after a closing quote"));
}

TEST_CASE("tokenizer: control characters and malformed UTF-8 are errors") {
  CHECK_THAT(error_of(std::string_view("point \x01p", 8)),
             Catch::StartsWith("t.adj:7: control character") && Catch::Contains("(got '\\x01')"));
  CHECK_THAT(error_of("point p\x7f"), Catch::Contains("(got '\\x7F')"));
  CHECK_THAT(error_of("point caf\xE9"),
             Catch::Contains("malformed UTF-8 in project file (got '\\xE9')"));
  CHECK_THAT(error_of("point \xC0\xAF"), Catch::Contains("malformed UTF-8"));      // overlong
  CHECK_THAT(error_of("point \xED\xA0\x80"), Catch::Contains("malformed UTF-8"));  // surrogate
  CHECK_THAT(error_of("title \"\xF4\x90\x80\x80\""), Catch::Contains("malformed UTF-8"));
  CHECK(tokens("point caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x93\xB7")[1].value == "caf\xC3\xA9");
  CHECK_THAT(error_of("=5"), Catch::Contains("empty key before '=' (got '=5')"));
}
