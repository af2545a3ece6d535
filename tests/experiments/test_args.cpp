// The command line's list splitter: one way to split "a,b,c", the same for every list flag.
#include "experiments/cli/args.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace strm::cli {
namespace {

using List = std::vector<std::string>;

TEST(SplitList, SplitsAtEveryCommaAndKeepsEmptyItemsForTheCaller) {
  EXPECT_EQ(splitList(""), List{});
  EXPECT_EQ(splitList("a"), List{"a"});
  EXPECT_EQ(splitList("prmstar,bitstar"), (List{"prmstar", "bitstar"}));
  EXPECT_EQ(splitList("1,,2"), (List{"1", "", "2"}));
  EXPECT_EQ(splitList("1,2,"), (List{"1", "2", ""}));
  EXPECT_EQ(splitList(","), (List{"", ""}));
}

TEST(SplitList, ANumberListRefusesAnEmptyItemWhereverItIs) {
  EXPECT_EQ(parseNumberList("0.5,-1,2e3", "--q"), (std::vector<double>{0.5, -1, 2000}));
  for (const char* text : {"1,,2", "1,2,", ",1"}) {
    try {
      parseNumberList(text, "--q");
      ADD_FAILURE() << text << " was accepted";
    } catch (const core::InputError& e) {
      EXPECT_EQ(std::string(e.what()), "--q: '' is not a finite number") << text;
    }
  }
}

}  // namespace
}  // namespace strm::cli
