// Every kind of bad input gets one line naming the file and the problem.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <fstream>
#include <limits>

#include "SessionFixtures.h"
#include "TempDir.h"
#include "io/PathOpener.h"
#include "io/SessionWriter.h"

namespace ghostlab::io {
namespace bad_input_test {

namespace fs = std::filesystem;
using test::TempDir;

/// The message openPath(path) throws; fails the test if it throws none or a multi-line one.
std::string openError(const fs::path& path) {
  try {
    openPath(path);
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  }
  ADD_FAILURE() << "no error for " << path;
  return {};
}

void expectMentions(const std::string& msg, const std::string& what) {
  EXPECT_NE(msg.find(what), std::string::npos) << "'" << msg << "' does not mention '" << what << "'";
}

void truncate(const fs::path& p, std::size_t bytes) { fs::resize_file(p, bytes); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
void spit(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

fs::path writeCloud(const TempDir& d, const std::string& name, bool compressed) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 100; ++i) c.push_back(pcl::PointXYZ(float(i), float(i % 7), 1.5f));
  const fs::path p = d / name;
  if (compressed) pcl::io::savePCDFileBinaryCompressed(p.string(), c);
  else pcl::io::savePCDFileBinary(p.string(), c);
  return p;
}

/// An ascii PCD of 10 points, as PCL's own writer writes it.
fs::path writeAsciiPcd(const TempDir& d, const std::string& name) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 10; ++i) c.push_back(pcl::PointXYZ(float(i), 0, 0));
  const fs::path p = d / name;
  pcl::io::savePCDFileASCII(p.string(), c);
  return p;
}

/// A binary PLY of 50 points, as PCL's own writer writes it.
fs::path writePly(const TempDir& d, const std::string& name) {
  pcl::PointCloud<pcl::PointXYZ> c;
  for (int i = 0; i < 50; ++i) c.push_back(pcl::PointXYZ(float(i), 0, 0));
  const fs::path p = d / name;
  pcl::PLYWriter().write(p.string(), c, true);
  return p;
}

TEST(BadInput, MissingPath) {
  TempDir d;
  const std::string msg = openError(d / "nowhere");
  expectMentions(msg, (d / "nowhere").string());
  expectMentions(msg, "no such file");
}

TEST(BadInput, DirectoryThatIsNoSession) {
  TempDir d;
  fs::create_directory(d / "empty");
  spit(d / "empty/readme.txt", "hi");
  const std::string msg = openError(d / "empty");
  expectMentions(msg, (d / "empty").string());
  expectMentions(msg, "not a session");
}

TEST(BadInput, UnknownFileType) {
  TempDir d;
  spit(d / "cloud.xyz", "1 2 3\n");
  expectMentions(openError(d / "cloud.xyz"), "not a .pcd or .ply");
}

TEST(BadInput, TruncatedBinaryPcd) {
  TempDir d;
  const fs::path p = writeCloud(d, "t.pcd", false);
  truncate(p, fs::file_size(p) - 10);
  const std::string msg = openError(p);
  expectMentions(msg, p.string());
  expectMentions(msg, "truncated");
}

TEST(BadInput, TruncatedBinaryCompressedPcd) {
  TempDir d;
  const fs::path p = writeCloud(d, "c.pcd", true);
  truncate(p, fs::file_size(p) - 10);
  const std::string msg = openError(p);
  expectMentions(msg, p.string());
  expectMentions(msg, "truncated");
}

TEST(BadInput, PcdCutInsideItsHeader) {
  TempDir d;
  const fs::path p = writeCloud(d, "h.pcd", false);
  truncate(p, 120);  // in the middle of the header lines
  const std::string msg = openError(p);
  expectMentions(msg, p.string());
  expectMentions(msg, "truncated");
}

TEST(BadInput, PcdCutInsideAHeaderKeywordIsTruncatedNotUnknown) {
  TempDir d;
  const fs::path p = writeCloud(d, "k.pcd", false);
  const std::string text = slurp(p);
  truncate(p, text.find("TYPE") + 3);  // "TYP", the file's last bytes
  const std::string msg = openError(p);
  expectMentions(msg, "truncated: the file ends inside its header");
  EXPECT_EQ(msg.find("unknown header keyword"), std::string::npos) << msg;
}

TEST(BadInput, MalformedPcdHeaders) {
  TempDir d;
  const fs::path good = writeCloud(d, "good.pcd", false);
  const std::string text = slurp(good);
  struct Case {
    const char* from;
    const char* to;
    const char* mention;
  } cases[] = {
      {"SIZE 4 4 4", "SIZE 4 4", "SIZE"},
      {"TYPE F F F", "TYPE F F Q", "TYPE"},
      {"WIDTH 100", "WIDTH banana", "WIDTH"},
      {"POINTS 100", "POINTS 99", "POINTS"},
      {"DATA binary", "DATA zipped", "DATA"},
      {"VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 0 1", "VIEWPOINT"},
  };
  for (const Case& c : cases) {
    std::string bad = text;
    const auto at = bad.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    bad.replace(at, std::strlen(c.from), c.to);
    const fs::path p = d / "bad.pcd";
    spit(p, bad);
    const std::string msg = openError(p);
    expectMentions(msg, p.string());
    expectMentions(msg, c.mention);
  }
}

TEST(BadInput, EmptyAndGarbagePcd) {
  // PCL 1.13 itself crashes (SIGSEGV) on both; the header check refuses them first.
  TempDir d;
  spit(d / "empty.pcd", "");
  expectMentions(openError(d / "empty.pcd"), "empty");
  spit(d / "garbage.pcd", "hello world\nthis is not a cloud\n");
  expectMentions(openError(d / "garbage.pcd"), "not");
  // A binary file's bytes are quoted escaped: a NUL does not cut the message short.
  spit(d / "binary.pcd", std::string("\x7f" "ELF\x02\x01\x00\x00rest", 12));
  const std::string msg = openError(d / "binary.pcd");
  expectMentions(msg, "(found '\\x7fELF\\x02\\x01\\x00\\x00rest')");
  EXPECT_EQ(msg.find('\0'), std::string::npos);
}

TEST(BadInput, TruncatedAsciiPcd) {
  TempDir d;
  spit(d / "a.pcd",
       "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 2 3\n4 5 6\n");
  expectMentions(openError(d / "a.pcd"), "truncated");
}

TEST(BadInput, AsciiPcdValueThatIsNoNumber) {
  // PCL reads "five" as 0 without a word; the check names the file, line and column.
  TempDir d;
  const std::string head = "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n";
  spit(d / "a.pcd", head + "1 2 3\n4 five 6\n");
  const std::string msg = openError(d / "a.pcd");
  expectMentions(msg, (d / "a.pcd").string() + ": line 11, column 3: 'five' is not a number");
  expectMentions(msg, "field y");
  // The line counts header comments and blank lines as an editor does; tabs are separators.
  spit(d / "b.pcd", "# made by hand\n" + head + "\n1 2 3\n4\t5  6x\n");
  expectMentions(openError(d / "b.pcd"), "line 13, column 6: '6x' is not a number (field z");
  // Whole-number fields take only whole numbers in their range.
  const std::string ints = "VERSION .7\nFIELDS x y z label\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n";
  spit(d / "c.pcd", ints + "1 2 3 1.5\n");
  expectMentions(openError(d / "c.pcd"), "line 10, column 7: '1.5' is not a whole number (field label, TYPE U 1");
  spit(d / "e.pcd", ints + "1 2 3 256\n");
  expectMentions(openError(d / "e.pcd"), "'256' is out of range");
  // What PCL writes still reads: nan, exponents, a leading '+'.
  spit(d / "ok.pcd", ints + "nan +2 -3e-1 255\n");
  expectMentions(openError(d / "ok.pcd"), "no valid point");  // its only point is NaN, read as such
  spit(d / "ok2.pcd", ints + "1 +2 -3e-1 255\n");
  EXPECT_EQ(openPath(d / "ok2.pcd").pointCount(), 1u);
}

TEST(BadInput, CloudWithoutAnyValidPoint) {
  TempDir d;
  pcl::PointCloud<pcl::PointXYZ> c(4, 2);
  for (auto& p : c) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  c.is_dense = false;
  pcl::io::savePCDFileBinaryCompressed((d / "nan.pcd").string(), c);
  const std::string msg = openError(d / "nan.pcd");
  expectMentions(msg, "no valid point");
  expectMentions(msg, "8 of 8");
}

TEST(BadInput, PcdWithoutXyz) {
  TempDir d;
  spit(d / "n.pcd", "VERSION .7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2\n");
  expectMentions(openError(d / "n.pcd"), "no x, y and z");
}

TEST(BadInput, PcdHeaderLinesAfterTheDataLineAreRefused) {
  // PCL goes on reading header lines after DATA (any line beginning with a keyword, "DATA"
  // included): an ascii cloud with a COUNT of 10^9 there made PCL size its points by it
  // (a fuzz finding: 64 GB, regressions/label_pcd).
  TempDir d;
  writeAsciiPcd(d, "a.pcd");
  std::string bytes = slurp(d / "a.pcd");
  const std::size_t data = bytes.find("DATA ascii\n");
  ASSERT_NE(data, std::string::npos);
  for (const std::string line : {"COUNT 1 1 1000000000\n", "DATAILED binary\n", "# a comment\n"}) {
    std::string damaged = bytes;
    damaged.insert(data + 11, line);
    spit(d / "b.pcd", damaged);
    const std::string msg = openError(d / "b.pcd");
    expectMentions(msg, (d / "b.pcd").string() + ": line 12 ('" + line.substr(0, line.find(' ')) + "') after the DATA line");
  }
  // A '#' inside a line is not a comment to PCL: this COUNT is of '#', as PCL reads it.
  std::string hashed = bytes;
  hashed.replace(bytes.find("COUNT 1 1 1"), 11, "COUNT 1 1 1 # one each");
  spit(d / "c.pcd", hashed);
  expectMentions(openError(d / "c.pcd"), "header lists 3 FIELDS but 6 COUNT values");
}

TEST(BadInput, PcdHeaderLinesPclWouldEndTheHeaderOnAreRefused) {
  // PCL skips only a line with nothing in it: a line of white space alone ends its header
  // there, and it then read the body by no fields (a fuzz SEGV, regressions/pcd). A vertical
  // tab or form feed inside a line splits words here but not in PCL.
  TempDir d;
  writeAsciiPcd(d, "a.pcd");
  const std::string bytes = slurp(d / "a.pcd");
  const std::size_t fields = bytes.find("FIELDS");
  ASSERT_NE(fields, std::string::npos);
  const std::pair<std::string, std::string> cases[] = {
      {" \n", "holds only white space (PCL's reader would end the header there)"},
      {"\t\n", "holds only white space"},
      {"\r\n", "holds only white space"},
      {"\v\n", "holds only white space"},
      {"# a\vcomment\n", "has a vertical tab or form feed"}};
  for (const auto& [line, why] : cases) {
    std::string damaged = bytes;
    damaged.insert(fields, line);
    spit(d / "b.pcd", damaged);
    expectMentions(openError(d / "b.pcd"), (d / "b.pcd").string() + ": header line 3 " + why);
  }
  // An empty line is skipped, by PCL and here alike.
  std::string blank = bytes;
  blank.insert(fields, "\n");
  spit(d / "c.pcd", blank);
  EXPECT_NO_THROW(openPath(d / "c.pcd"));
}

TEST(BadInput, PcdFieldOfMoreThan16MBIsRefusedWithOrWithoutCountLines) {
  // Without COUNT lines each field counts 1: the message named the COUNT line's words and read
  // past an empty list (a fuzz finding: undefined behaviour, regressions/kth_scan).
  TempDir d;
  writeAsciiPcd(d, "a.pcd");
  std::string bytes = slurp(d / "a.pcd");
  bytes.replace(bytes.find("SIZE 4 4 4"), 10, "SIZE 4 42949672954 4");
  spit(d / "b.pcd", bytes);
  expectMentions(openError(d / "b.pcd"), "field 'y' has SIZE 42949672954 and COUNT 1: a point of more than 16 MB");
  bytes.erase(bytes.find("COUNT 1 1 1\n"), 12);
  spit(d / "c.pcd", bytes);
  expectMentions(openError(d / "c.pcd"), "field 'y' has SIZE 42949672954 and COUNT 1: a point of more than 16 MB");
}

TEST(BadInput, TruncatedPly) {
  TempDir d;
  writePly(d, "t.ply");
  truncate(d / "t.ply", 200);
  expectMentions(openError(d / "t.ply"), (d / "t.ply").string());
  spit(d / "x.ply", "not a ply\n");
  expectMentions(openError(d / "x.ply"), "not a PLY");
}

TEST(BadInput, PlyElementWithoutPropertiesClaimingAHugeCountIsRefusedAtOnce) {
  // PCL's own binary PLY, with an element of no properties and 10^17 items added to its
  // header: PCL's parser looped over them for minutes (a fuzz hang, regressions/ply).
  TempDir d;
  std::string bytes = slurp(writePly(d, "t.ply"));
  const std::size_t end = bytes.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  bytes.insert(end, "element marker 100000000000000000\n");
  spit(d / "t.ply", bytes);
  const std::string msg = openError(d / "t.ply");
  expectMentions(msg, (d / "t.ply").string());
  expectMentions(msg, "element 'marker' claims 100000000000000000 items, more than the");
}

TEST(BadInput, PlyObjInfoAfterWhiteSpaceIsRefused) {
  // PCL's parser finds the keyword after the white space, then asserts that the line begins
  // with it: the process aborted (a fuzz finding, regressions/ply).
  TempDir d;
  std::string bytes = slurp(writePly(d, "t.ply"));
  const std::size_t element = bytes.find("element vertex");
  ASSERT_NE(element, std::string::npos);
  bytes.insert(element, " obj_info num_cols 1\n");
  spit(d / "t.ply", bytes);
  expectMentions(openError(d / "t.ply"), (d / "t.ply").string() + ": line 4: white space before 'obj_info'");
  bytes.erase(element, 1);  // "obj_info num_cols 1" as PCL writes it reads
  spit(d / "u.ply", bytes);
  EXPECT_NO_THROW(openPath(d / "u.ply"));
}

class BadSession : public ::testing::Test {
 protected:
  void SetUp() override { writeSession(test::handBuiltSession(), d / "s"); }
  nlohmann::json manifest() { return nlohmann::json::parse(slurp(d / "s/manifest.json")); }
  void setManifest(const nlohmann::json& j) { spit(d / "s/manifest.json", j.dump(1)); }
  std::string error() {
    const std::string msg = openError(d / "s");
    expectMentions(msg, (d / "s/manifest.json").string());
    return msg;
  }
  TempDir d;
};

TEST_F(BadSession, ManifestMissingKey) {
  auto j = manifest();
  j["frames"][3].erase("stamp");
  setManifest(j);
  const std::string msg = error();
  expectMentions(msg, "frames[3].stamp");
  expectMentions(msg, "missing");
}

TEST_F(BadSession, ManifestMissingTopLevelKey) {
  auto j = manifest();
  j.erase("robots");
  setManifest(j);
  expectMentions(error(), "'robots' is missing");
}

TEST_F(BadSession, ManifestWrongTypedKey) {
  auto j = manifest();
  j["frames"][2]["stamp"] = "soon";
  setManifest(j);
  const std::string msg = error();
  expectMentions(msg, "frames[2].stamp");
  expectMentions(msg, "must be a number");
}

TEST_F(BadSession, ManifestWrongTypedNestedKey) {
  auto j = manifest();
  j["robots"][1]["body"]["size"] = {0.5, 0.5};
  setManifest(j);
  expectMentions(error(), "robots[1].body.size");
}

TEST_F(BadSession, ManifestRobotOutOfRange) {
  auto j = manifest();
  j["frames"][0]["robot"] = 2;
  setManifest(j);
  expectMentions(error(), "frames[0].robot");
}

TEST_F(BadSession, ManifestUnknownSensor) {
  auto j = manifest();
  j["robots"][0]["sensor"] = "sonar";
  setManifest(j);
  expectMentions(error(), "sonar");
}

TEST_F(BadSession, ManifestNotJson) {
  spit(d / "s/manifest.json", "{\"format\": \"ghostlab-session\", ");
  expectMentions(error(), "not valid JSON");
}

TEST_F(BadSession, FramePcdTruncated) {
  const fs::path p = d / "s/frames/000004.pcd";
  truncate(p, fs::file_size(p) - 1);
  const std::string msg = openError(d / "s");
  expectMentions(msg, p.string());
  expectMentions(msg, "truncated");
}

TEST_F(BadSession, FramePcdMissing) {
  fs::remove(d / "s/frames/000001.pcd");
  expectMentions(openError(d / "s"), "000001.pcd");
}

TEST_F(BadSession, FramePointCountDiffersFromManifest) {
  auto j = manifest();
  j["frames"][0]["points"] = j["frames"][0]["points"].get<int>() + 1;
  j["points"] = j["points"].get<int>() + 1;
  setManifest(j);
  // The truth file is checked first against the manifest's total.
  expectMentions(openError(d / "s"), "truth.label");
}

TEST_F(BadSession, LabelFileOfWrongCount) {
  const fs::path p = d / "s/labels/hand.label";
  truncate(p, fs::file_size(p) - 4);
  const std::string msg = openError(d / "s");
  expectMentions(msg, p.string());
  expectMentions(msg, "labels for a session of");
}

}  // namespace bad_input_test
}  // namespace ghostlab::io
