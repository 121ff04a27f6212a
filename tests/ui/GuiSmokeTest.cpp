// The real executable: the GUI under Xvfb draws frames, saves a screenshot and exits on its
// own; with no DISPLAY the headless demo writes its snapshot; --play replays a recording.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "ui/render/PngFile.h"

namespace fs = std::filesystem;
using namespace ghostlab::ui;

namespace {
/// This process's own folder (ctest runs the cases in parallel processes, and other
/// checkouts' runs may share the machine), removed when the process ends.
fs::path outDir() {
  struct Folder {
    fs::path path = fs::temp_directory_path() / ("ghostlab_gui_smoke-" + std::to_string(::getpid()));
    Folder() { fs::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Folder d;
  return d.path;
}

int run(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string binary() { return GHOSTLAB_BINARY; }
std::string env() { return "XDG_CONFIG_HOME=" + (outDir() / "config").string() + " "; }

// Pixels of the muted static grey of the truth mode: the cloud is drawn.
std::size_t staticGrey(const RgbaImage& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      n += p[0] == 150 && p[1] == 150 && p[2] == 150;
    }
  return n;
}
}  // namespace

TEST(GuiSmoke, WindowUnderXvfbDrawsFramesSavesAScreenshotAndExits) {
  ASSERT_EQ(run("command -v xvfb-run > /dev/null"), 0) << "xvfb-run is needed (Debian package xvfb)";
  const fs::path png = outDir() / "xvfb.png";
  fs::remove(png);
  const std::string cmd = env() + "xvfb-run -a -s '-screen 0 1400x900x24' " + binary() +
                          " sim:lap-laser --frames 5 --screenshot " + png.string() + " > " +
                          (outDir() / "xvfb.log").string() + " 2>&1";
  ASSERT_EQ(run(cmd), 0) << cmd;
  const RgbaImage img = readPng(png);
  EXPECT_EQ(img.width, 1280);
  EXPECT_EQ(img.height, 800);
  EXPECT_GT(staticGrey(img), 5000u);
  std::ifstream log(outDir() / "xvfb.log");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(text.find("screenshot: " + png.string()), std::string::npos) << text;
}

// A scripted run (CI) on a file that cannot be opened ends with the error, exit code 1 and
// the screenshot of the window saying so, instead of waiting for a session that never comes.
TEST(GuiSmoke, AScriptedWindowRunOnAMissingFileExitsWithItsError) {
  const fs::path png = outDir() / "missing.png", log = outDir() / "missing.log";
  fs::remove(png);
  const std::string cmd = env() + "timeout 60 xvfb-run -a -s '-screen 0 1400x900x24' " + binary() + " " +
                          (outDir() / "no-such.pcd").string() + " --frames 3 --screenshot " + png.string() + " > " +
                          log.string() + " 2>&1";
  EXPECT_EQ(run(cmd), 1) << cmd;  // (124: timed out, waiting)
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("no-such.pcd: no such file or directory"), std::string::npos) << text;
  EXPECT_TRUE(fs::exists(png));
}

TEST(GuiSmoke, NoDisplayRunsTheHeadlessDemo) {
  const fs::path png = outDir() / "headless.png";
  fs::remove(png);
  const fs::path log = outDir() / "headless.log";
  const std::string cmd = "env -u DISPLAY " + env() + binary() + " --size 960x600 --screenshot " + png.string() +
                          " > " + log.string() + " 2>&1";
  ASSERT_EQ(run(cmd), 0) << cmd;
  const RgbaImage img = readPng(png);
  EXPECT_EQ(img.width, 960);
  EXPECT_EQ(img.height, 600);
  EXPECT_GT(staticGrey(img), 3000u);
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("points   70590"), std::string::npos) << text;  // lap-laser, seed 1
  EXPECT_NE(text.find("snapshot: " + png.string()), std::string::npos) << text;
}

TEST(GuiSmoke, PlayReplaysARecordingWithNoDisplay) {
  const fs::path rec = outDir() / "top.jsonl";
  {
    std::ofstream f(rec);
    f << "{\"ghostlab_recording\":1,\"width\":800,\"height\":600,\"source\":\"sim:lap-laser\"}\n"
         "{\"f\":1,\"e\":\"key\",\"k\":56,\"a\":1}\n"
         "{\"f\":2,\"e\":\"key\",\"k\":56,\"a\":0}\n"
         "{\"f\":4,\"e\":\"end\"}\n";
  }
  const fs::path png = outDir() / "top.png";
  fs::remove(png);
  const std::string cmd = "env -u DISPLAY " + env() + binary() + " --play " + rec.string() + " --screenshot " +
                          png.string() + " > /dev/null 2>&1";
  ASSERT_EQ(run(cmd), 0) << cmd;
  const RgbaImage img = readPng(png);
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 600);
  EXPECT_GT(staticGrey(img), 2000u);
  // A malformed recording is refused with the file and line.
  {
    std::ofstream f(rec);
    f << "{\"ghostlab_recording\":1}\n{\"f\":1,\"e\":\"wiggle\"}\n";
  }
  const fs::path err = outDir() / "bad.log";
  EXPECT_NE(run("env -u DISPLAY " + binary() + " --play " + rec.string() + " 2> " + err.string()), 0);
  std::ifstream in(err);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find(rec.string() + ":2: unknown event \"wiggle\""), std::string::npos) << text;
}
