#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "poise/error.hpp"
#include "poise/json_writer.hpp"

using namespace poise;

TEST(JsonWriter, WritesNestedValuesAndEscapes) {
  JsonWriter w;
  w.beginObject().field("a", 1).field("s", "q\"\\\n\x01").key("v").beginArray().value(1.5).value(std::nan(""))
      .endArray().field("b", true).endObject();
  EXPECT_EQ(w.str(), "{\"a\":1,\"s\":\"q\\\"\\\\\\n\\u0001\",\"v\":[1.5,null],\"b\":true}");
}

