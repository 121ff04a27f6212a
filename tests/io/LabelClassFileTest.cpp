#include "io/LabelClassFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "TempDir.h"
#include "io/AssetPaths.h"

namespace ghostlab::io {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseLabelClasses(text, "c.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(accepted)";
}

const char* kHead = R"({"classes": [
  {"name": "unknown", "role": "unknown", "id": 0, "colour": [90, 90, 96], "key": "backspace"},
  {"name": "static", "role": "static", "id": 1, "colour": [150, 150, 150], "key": "0"},
  {"name": "ghost", "role": "ghost", "id": 2, "colour": "robot", "key": "1"})";

TEST(LabelClassFile, TheAssetIsTheBuiltInSet) {
  const LabelClasses file = readLabelClasses(assetPath("labels/classes.json"));
  const LabelClasses& built = LabelClasses::builtIn();
  ASSERT_EQ(file.classes().size(), built.classes().size());
  for (std::size_t i = 0; i < built.classes().size(); ++i) {
    const LabelClassDef& a = file.classes()[i];
    const LabelClassDef& b = built.classes()[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.role, b.role);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.colour, b.colour);
    EXPECT_EQ(a.key, b.key);
    EXPECT_EQ(a.code, b.code);
  }
}

TEST(LabelClassFile, ReadsClassesInOrder) {
  const LabelClasses c = parseLabelClasses(std::string(kHead) + R"(,
    {"name": "door", "id": 300, "colour": [1, 2, 3], "key": "d"},
    {"name": "glass", "role": "other", "id": 301, "colour": [4, 5, 6]}]})",
                                           "c.json");
  ASSERT_EQ(c.others().size(), 2u);
  EXPECT_EQ(c.others()[0]->name, "door");
  EXPECT_EQ(c.others()[1]->code, LabelCode(label::kOtherBase + 1));
  EXPECT_EQ(c.others()[1]->colour, (Rgb8{4, 5, 6}));
  EXPECT_TRUE(c.others()[1]->key.empty());
  EXPECT_EQ(c.codeOf(300), label::kOtherBase);
  EXPECT_FALSE(c.ofRole(ClassRole::Ghost).colour.has_value());
}

TEST(LabelClassFile, BadFilesGetOneLineNamingTheClass) {
  const std::string h = kHead;
  EXPECT_EQ(errorOf(h + R"(, {"name": "noise", "id": 300, "key": "n"}]})"), "c.json: class \"noise\" has no colour");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "id": 300, "colour": [0,0,0]}, {"name": "b", "id": 300, "colour": [0,0,0]}]})"),
            "c.json: class \"b\": id 300 is also class \"a\"'s");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "id": 300, "colour": [0,0,0], "key": "d"}, {"name": "b", "id": 301, "colour": [0,0,0], "key": "d"}]})"),
            "c.json: class \"b\": key \"d\" is also class \"a\"'s");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "id": 300, "colour": [0,0,300]}]})"),
            "c.json: class \"a\": colour must be [r, g, b] of 0..255 (found [0,0,300])");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "id": -4, "colour": [0,0,0]}]})"),
            "c.json: class \"a\": id must be a whole number 0..65535 (found -4)");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "id": 300, "colour": "robot"}]})"),
            "c.json: class \"a\": only the ghost class takes its robot's colour");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "role": "moving", "id": 300, "colour": [0,0,0]}]})"),
            "c.json: class \"a\": role \"moving\" is none of unknown, static, ghost, other");
  EXPECT_EQ(errorOf(h + R"(, {"id": 300}]})"), "c.json: class 4 has no \"name\" string");
  EXPECT_EQ(errorOf(h + R"(, {"name": "a", "colour": [0,0,0]}]})"), "c.json: class \"a\" has no id");
  EXPECT_EQ(errorOf(R"({"class": []})"), "c.json: no \"classes\" array");
  EXPECT_EQ(errorOf("[1, 2]"), "c.json: no \"classes\" array");
  EXPECT_NE(errorOf("{\"classes\": [").find("c.json: not valid JSON"), std::string::npos);
}

TEST(LabelClassFile, MissingFileIsRefusedNamingIt) {
  test::TempDir d;
  try {
    readLabelClasses(d / "none.json");
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("none.json: no such class file"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ghostlab::io
