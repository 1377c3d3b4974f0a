#include "expr/symbol_table.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace hic::expr {
namespace {

TEST(SymbolTable, SlotsKeepTheirAddressWhileTheTableGrows) {
  SymbolTable table;
  double* first = table.define("x1", 1.5);
  for (int i = 0; i < 1000; ++i) {
    std::string name = "p";  // not "p" + std::to_string(i): GCC 12 -Wrestrict false positive
    name += std::to_string(i);
    table.define(name);
  }
  EXPECT_EQ(table.find("x1"), first);
  EXPECT_EQ(*first, 1.5);
  SymbolTable moved = std::move(table);
  EXPECT_EQ(moved.find("x1"), first);
}

TEST(SymbolTable, RedefiningReturnsTheSameSlotWithTheNewInitialValue) {
  SymbolTable table;
  double* slot = table.define("Kp", 2.0);
  EXPECT_EQ(table.define("Kp", 3.0), slot);
  EXPECT_EQ(*slot, 3.0);
  EXPECT_EQ(table.size(), 1u);
}

TEST(SymbolTable, NamesKeepDefinitionOrder) {
  SymbolTable table;
  table.define("ts");
  table.define("t");
  table.define("a_b2");
  table.define("t");
  EXPECT_EQ(table.names(), (std::vector<std::string>{"ts", "t", "a_b2"}));
  EXPECT_EQ(table.find("nope"), nullptr);
}

TEST(SymbolTable, RejectsInvalidAndReservedNames) {
  SymbolTable table;
  for (const char* bad : {"", "1x", "x-y", "x.y", "x y"}) {
    EXPECT_THROW(table.define(bad), InputError) << bad;
  }
  for (const char* reserved : {"pi", "sin", "clamp", "step", "sum"}) {
    try {
      table.define(reserved);
      ADD_FAILURE() << reserved;
    } catch (const InputError& e) {
      EXPECT_NE(e.message().find("reserved"), std::string::npos) << e.message();
    }
  }
  EXPECT_TRUE(is_valid_name("_x9"));
  EXPECT_FALSE(is_reserved_name("x1"));
}

}  // namespace
}  // namespace hic::expr
