// `ghostlab render` end to end with no DISPLAY: it writes the PNG it was asked for, and
// every input the user can get wrong gives exit code 2 and one line naming the problem.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "ui/render/PngFile.h"

namespace ghostlab::ui {
namespace {

namespace fs = std::filesystem;

struct CommandRun {
  int code = -1;
  std::string output;
};

CommandRun render(const std::string& args) {
  const fs::path log = fs::temp_directory_path() / ("ghostlab-render-test-" + std::to_string(::getpid()) + ".log");
  const std::string cmd =
      std::string("env -u DISPLAY '") + GHOSTLAB_BINARY + "' render " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  CommandRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  fs::remove(log);
  return r;
}

fs::path tempPng(const char* name) { return fs::temp_directory_path() / (std::to_string(::getpid()) + name); }

TEST(RenderCommand, WritesAnImageOfTheAskedSize) {
  const fs::path out = tempPng("-ok.png");
  const CommandRun r = render("sim:lap-laser:1 -o '" + out.string() + "' --size 160x100 --view side --color-by sensor");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "");  // nothing on stderr: VTK's harmless GLEW message is dropped
  const RgbaImage img = readPng(out);
  EXPECT_EQ(img.width, 160);
  EXPECT_EQ(img.height, 100);
  fs::remove(out);
}

TEST(RenderCommand, BadInputIsOneLineAndExitCodeTwo) {
  const std::string out = "-o '" + tempPng("-bad.png").string() + "'";
  const struct {
    std::string args, mentions;
  } cases[] = {
      {"/no/such/session " + out, "/no/such/session"},
      {"sim:lap-laser:1 --view diagonal " + out, "diagonal"},
      {"sim:lap-laser:1 --view robot:7@1 " + out, "robot:7"},
      {"sim:lap-laser:1 --color-by rainbow " + out, "rainbow"},
      {"sim:lap-laser:1 --backend vulkan " + out, "vulkan"},
      {"sim:lap-laser:1 --size 100 " + out, "--size"},
      {"sim:lap-laser:1 --color-by outcome " + out, "--filter"},
      {"sim:lap-laser:1 --filter nosuchfilter " + out, "nosuchfilter"},
      {"sim:lap-laser:1 -o /no/such/dir/x.png", "/no/such/dir"},
  };
  for (const auto& c : cases) {
    const CommandRun r = render(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.mentions), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(tempPng("-bad.png")));
}

// --classes FILE as the GUI's: the truth colours follow the class file (static in pure
// green here: most of the room's pixels), and a bad class file is one line naming the class.
TEST(RenderCommand, ClassesFileColoursTheLabelsAndABadOneIsRefused) {
  const fs::path classes = tempPng("-classes.json"), bad = tempPng("-bad-classes.json");
  std::ofstream(classes) << R"({"classes": [
    {"name": "unknown", "role": "unknown", "id": 0, "colour": [90, 90, 96]},
    {"name": "wall", "role": "static", "id": 1, "colour": [0, 255, 0]},
    {"name": "ghost", "role": "ghost", "id": 2, "colour": "robot"}]})";
  std::ofstream(bad) << R"({"classes": [
    {"name": "unknown", "role": "unknown", "id": 0, "colour": [90, 90, 96]},
    {"name": "wall", "role": "static", "id": 1, "colour": [0, 255, 0]},
    {"name": "door", "id": 1, "colour": [9, 9, 9]},
    {"name": "ghost", "role": "ghost", "id": 2, "colour": "robot"}]})";
  const fs::path out = tempPng("-classes.png");
  const std::string common = "sim:lap-laser:1 -o '" + out.string() + "' --size 160x100 --view top --color-by truth --no-legend";
  auto greens = [&] {
    const RgbaImage img = readPng(out);
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 < img.pixels.size(); i += 4)  // green, give or take the shading
      n += img.pixels[i] < 60 && img.pixels[i + 1] > 200 && img.pixels[i + 2] < 60;
    return n;
  };
  CommandRun r = render(common);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::size_t builtIn = greens();  // static is grey (green: a robot's marks only)
  r = render(common + " --classes '" + classes.string() + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::size_t walls = greens();
  EXPECT_GT(walls, builtIn + 1000) << builtIn << " green pixels built in, " << walls << " with the class file";
  fs::remove(out);
  r = render(common + " --classes '" + bad.string() + "'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("door"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(out));
  fs::remove(classes);
  fs::remove(bad);
}

}  // namespace
}  // namespace ghostlab::ui
