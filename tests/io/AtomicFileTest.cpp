#include "io/AtomicFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "TempDir.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesNewFile) {
  TempDir d;
  writeFileAtomically(d / "a.txt", "hello");
  EXPECT_EQ(slurp(d / "a.txt"), "hello");
  EXPECT_EQ(entries(d.path()), 1u);  // no temporary left behind
}

TEST(AtomicFile, ReplacesExistingFile) {
  TempDir d;
  writeFileAtomically(d / "a.txt", "old contents");
  writeFileAtomically(d / "a.txt", "new");
  EXPECT_EQ(slurp(d / "a.txt"), "new");
  EXPECT_EQ(entries(d.path()), 1u);
}

TEST(AtomicFile, InterruptedWriteLeavesPreviousFileIntact) {
  TempDir d;
  writeFileAtomically(d / "a.txt", "previous");
  try {
    AtomicFile f(d / "a.txt");
    f.write("half of the new con");
    EXPECT_TRUE(fs::exists(f.temporaryPath()));
    throw std::runtime_error("writer died");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(d / "a.txt"), "previous");
  EXPECT_EQ(entries(d.path()), 1u);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingTheFile) {
  TempDir d;
  const fs::path target = d / "no-such-dir/a.txt";
  try {
    writeFileAtomically(target, "x");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
}

TEST(AtomicDirectory, CreatesAndReplacesWholeDirectory) {
  TempDir d;
  const fs::path target = d / "session";
  {
    AtomicDirectory dir(target);
    writeFileAtomically(dir.path() / "one", "1");
    writeFileAtomically(dir.path() / "two", "2");
    EXPECT_FALSE(fs::exists(target));
    dir.commit();
  }
  EXPECT_EQ(slurp(target / "one"), "1");
  EXPECT_EQ(entries(target), 2u);
  {
    AtomicDirectory dir(target);
    writeFileAtomically(dir.path() / "three", "3");
    dir.commit();
  }
  EXPECT_FALSE(fs::exists(target / "one"));
  EXPECT_EQ(slurp(target / "three"), "3");
  EXPECT_EQ(entries(d.path()), 1u);  // neither the temporary nor the old copy is left
}

TEST(AtomicDirectory, UncommittedDirectoryLeavesPreviousIntact) {
  TempDir d;
  const fs::path target = d / "session";
  {
    AtomicDirectory dir(target);
    writeFileAtomically(dir.path() / "one", "1");
    dir.commit();
  }
  {
    AtomicDirectory dir(target);
    writeFileAtomically(dir.path() / "partial", "p");
  }  // never committed
  EXPECT_EQ(slurp(target / "one"), "1");
  EXPECT_FALSE(fs::exists(target / "partial"));
  EXPECT_EQ(entries(d.path()), 1u);
}

}  // namespace
}  // namespace ghostlab::io
