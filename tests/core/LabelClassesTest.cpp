#include "core/model/LabelClasses.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ghostlab {
namespace {

std::vector<LabelClassDef> basic() {
  return {
      {"unknown", ClassRole::Unknown, 0, Rgb8{1, 1, 1}, "backspace"},
      {"static", ClassRole::Static, 1, Rgb8{2, 2, 2}, "0"},
      {"ghost", ClassRole::Ghost, 2, std::nullopt, "1"},
  };
}

std::string errorOf(std::vector<LabelClassDef> classes) {
  try {
    LabelClasses::from(std::move(classes));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(LabelClasses, BuiltInKeepsTheOriginalCodesAndAddsTwo) {
  const LabelClasses& c = LabelClasses::builtIn();
  EXPECT_EQ(c.codeOf(0), label::kUnknown);
  EXPECT_EQ(c.codeOf(1), label::kStatic);
  EXPECT_EQ(c.codeOf(2), label::ghostOf(0));
  EXPECT_EQ(c.codeOf(2 + 7), label::ghostOf(7));
  EXPECT_EQ(c.codeOf(241), label::ghostOf(239));
  EXPECT_EQ(c.codeOf(254), label::kOtherBase);
  EXPECT_EQ(c.codeOf(255), LabelCode(label::kOtherBase + 1));
  EXPECT_FALSE(c.codeOf(242).has_value());
  EXPECT_EQ(c.codeOf(0x00050001u), label::kStatic);  // instance bits ignored
  EXPECT_EQ(c.idOf(label::ghostOf(5)), 7u);
  EXPECT_EQ(c.idOf(LabelCode(label::kOtherBase + 1)), 255u);
  EXPECT_FALSE(c.idOf(LabelCode(label::kOtherBase + 2)).has_value());
  EXPECT_EQ(c.nameOf(label::ghostOf(3)), "ghost of robot 3");
  EXPECT_EQ(c.nameOf(label::kOtherBase), "dynamic, not a robot");
  EXPECT_EQ(c.nameOf(LabelCode(label::kOtherBase + 1)), "sensor noise");
  EXPECT_FALSE(label::isGhost(label::kOtherBase));
  EXPECT_TRUE(label::isOther(label::kOtherBase));
}

TEST(LabelClasses, KeysAssignTheirClassAndGhostKeysCountRobots) {
  const LabelClasses& c = LabelClasses::builtIn();
  EXPECT_EQ(c.codeOfKey("0"), label::kStatic);
  EXPECT_EQ(c.codeOfKey("backspace"), label::kUnknown);
  EXPECT_EQ(c.codeOfKey("1"), label::ghostOf(0));
  EXPECT_EQ(c.codeOfKey("9"), label::ghostOf(8));
  EXPECT_EQ(c.codeOfKey("n"), LabelCode(label::kOtherBase + 1));
  EXPECT_FALSE(c.codeOfKey("q").has_value());
}

TEST(LabelClasses, BadSetsAreRefusedNamingTheClass) {
  auto dupId = basic();
  dupId.push_back({"noise", ClassRole::Other, 300, Rgb8{}, "n"});
  dupId.push_back({"door", ClassRole::Other, 300, Rgb8{}, "d"});
  EXPECT_EQ(errorOf(dupId), "class \"door\": id 300 is also class \"noise\"'s");

  auto inGhosts = basic();
  inGhosts.push_back({"noise", ClassRole::Other, 40, Rgb8{}, "n"});
  EXPECT_NE(errorOf(inGhosts).find("class \"noise\": id 40 is also class \"ghost\"'s"), std::string::npos)
      << errorOf(inGhosts);

  auto dupKey = basic();
  dupKey.push_back({"noise", ClassRole::Other, 300, Rgb8{}, "n"});
  dupKey.push_back({"door", ClassRole::Other, 301, Rgb8{}, "n"});
  EXPECT_EQ(errorOf(dupKey), "class \"door\": key \"n\" is also class \"noise\"'s");

  auto ghostDigit = basic();
  ghostDigit.push_back({"noise", ClassRole::Other, 300, Rgb8{}, "5"});  // ghost takes 1..9
  EXPECT_EQ(errorOf(ghostDigit), "class \"noise\": key \"5\" is also class \"ghost\"'s");

  auto noColour = basic();
  noColour.push_back({"noise", ClassRole::Other, 300, std::nullopt, "n"});
  EXPECT_EQ(errorOf(noColour), "class \"noise\" has no colour");

  auto taken = basic();
  taken.push_back({"noise", ClassRole::Other, 300, Rgb8{}, "z"});
  EXPECT_NE(errorOf(taken).find("class \"noise\": key \"z\" is taken"), std::string::npos) << errorOf(taken);

  auto noStatic = basic();
  noStatic.erase(noStatic.begin() + 1);
  EXPECT_EQ(errorOf(noStatic), "no class has the role \"static\"");

  auto twoGhosts = basic();
  twoGhosts.push_back({"ghost 2", ClassRole::Ghost, 300, std::nullopt, ""});
  EXPECT_EQ(errorOf(twoGhosts), "class \"ghost 2\": a second class of this role");

  auto tooHigh = basic();
  tooHigh[2].id = 65535 - 100;  // 240 ids do not fit
  EXPECT_NE(errorOf(tooHigh).find("class \"ghost\": id 65435 is above 65535"), std::string::npos) << errorOf(tooHigh);

  auto sameName = basic();
  sameName.push_back({"static", ClassRole::Other, 300, Rgb8{}, ""});
  EXPECT_EQ(errorOf(sameName), "two classes are named \"static\"");
}

TEST(LabelClasses, RecodingKeepsEveryIdAndForeignValues) {
  // A set without "dynamic" (254) and with "door" at 40, its ghosts at 1000..1239.
  auto defs = basic();
  defs[2].id = 1000;
  defs.push_back({"door", ClassRole::Other, 40, Rgb8{}, "d"});
  const LabelClasses mine = LabelClasses::from(defs);
  const LabelClasses& built = LabelClasses::builtIn();
  // Built-in codes: static, ghost of robot 38 (id 40), dynamic (id 254), ghost of 0 (id 2),
  // and a foreign value: id 300 with instance 2, known to neither set.
  LabelLayer layer;
  layer.codes = {label::kStatic, label::ghostOf(38), label::kOtherBase, label::ghostOf(0), label::kUnknown};
  layer.foreign = {{4, 0x0002012Cu}};  // id 300, instance 2
  const LabelLayer r = recodeLabels(layer, built, mine);
  // static -> static; id 40 -> door; id 254 -> foreign; id 2 -> foreign (mine's ghosts start at 1000).
  EXPECT_EQ(r.codes, (std::vector<LabelCode>{label::kStatic, label::kOtherBase, label::kUnknown, label::kUnknown,
                                             label::kUnknown}));
  EXPECT_EQ(r.foreign, (std::vector<ForeignLabel>{{2, 254u}, {3, 2u}, {4, 0x0002012Cu}}));
  // And back: every point has its first id again.
  const LabelLayer back = recodeLabels(r, mine, built);
  EXPECT_EQ(back.codes, layer.codes);
  EXPECT_EQ(back.foreign, layer.foreign);
}

}  // namespace
}  // namespace ghostlab
