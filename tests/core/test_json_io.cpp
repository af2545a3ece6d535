// json_io: integers range-checked before conversion, duplicate keys refused, folders refused.
#include "core/json_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/temp_dir.hpp"

namespace strm::core {
namespace {

using json_io::Json;

std::string integerError(const std::string& text, long long lo, long long hi) {
  try {
    json_io::integer(json_io::parse(text, "f.json"), "f.json: n", lo, hi);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonIntegers, AreRangeCheckedBeforeTheyAreConverted) {
  // Each of these would wrap silently if converted first: 2^32+2 -> 2, 2^63 -> 0, 1e300 -> -2^31.
  EXPECT_EQ(integerError("4294967298", 1, 1000),
            "f.json: n: must be an integer in [1, 1000], got 4294967298");
  EXPECT_EQ(integerError("9223372036854775808", 0, 1LL << 53),
            "f.json: n: must be an integer in [0, 9007199254740992], got 9223372036854775808");
  EXPECT_NE(integerError("1e300", 0, 1000).find("got 1e+300"), std::string::npos);
  EXPECT_NE(integerError("-1", 0, 1000).find("got -1"), std::string::npos);
  EXPECT_NE(integerError("2.5", 0, 1000).find("got 2.5"), std::string::npos);
  EXPECT_NE(integerError("\"3\"", 0, 1000).find("got \"3\""), std::string::npos);
  EXPECT_NE(integerError("true", 0, 1000).find("must be an integer"), std::string::npos);
}

TEST(JsonIntegers, AcceptEveryIntegralSpellingInRange) {
  EXPECT_EQ(json_io::integer(Json::parse("1000"), "n", 0, 1000), 1000);
  EXPECT_EQ(json_io::integer(Json::parse("3.0"), "n", 0, 1000), 3);
  EXPECT_EQ(json_io::integer(Json::parse("1e3"), "n", 0, 1000), 1000);
  EXPECT_EQ(json_io::integer(Json::parse("-5"), "n", -5, 5), -5);
}

TEST(JsonParse, RefusesAKeyRepeatedWithinOneObject) {
  try {
    json_io::parse(R"({"a": 1, "b": {"c": 1, "c": 2}})", "f.json");
    FAIL() << "accepted a duplicate key";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.json: duplicate key 'c' in a JSON object");
  }
  // The same key in two different objects is not a repeat.
  EXPECT_NO_THROW(json_io::parse(R"({"a": {"k": 1}, "b": {"k": 2}, "k": [{"k": 3}]})", "f.json"));
}

TEST(JsonFiles, AFolderWhereAFileIsExpectedSaysSo) {
  testing::TempDir dir;
  try {
    json_io::readFile(dir.path().string());
    FAIL() << "read a folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a folder, expected a file"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(json_io::writeFile(dir.path().string(), "{}"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.path().string() + ".tmp"));
}

TEST(JsonFiles, AFailedWriteLeavesNoTempFile) {
  testing::TempDir dir;
  // The parent "folder" is a regular file: the temp file cannot be created, and nothing remains.
  const std::string blocker = dir.write("plain", "x");
  EXPECT_THROW(json_io::writeFile(blocker + "/out.json", "{}"), InputError);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u);
}

}  // namespace
}  // namespace strm::core
