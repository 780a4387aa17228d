#include "takt/io/atomic_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "support/files.hpp"
#include "support/input_error.hpp"

namespace takt {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::size_t entries(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, TheTargetAppearsOnlyOnCommit) {
  const fs::path dir = test::scratch_folder("atomic-commit");
  const fs::path target = dir / "out.csv";
  {
    AtomicFile file(target, "--out");
    file.write("a,b\n");
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(entries(dir), 1u);  // the hidden temporary sibling
    file.write("1,2\n");
    file.commit();
  }
  EXPECT_EQ(test::text_of(target), "a,b\n1,2\n");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, UncommittedLeavesThePreviousFileAndNoTemporary) {
  const fs::path dir = test::scratch_folder("atomic-abandon");
  const fs::path target = dir / "out.csv";
  write_file_atomically(target, "previous\n", "--out");
  {
    AtomicFile file(target, "--out");
    file.write("half of a new fi");
  }  // destroyed uncommitted, as when an error unwinds the export
  EXPECT_EQ(test::text_of(target), "previous\n");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, KeepsTheUmasksPermissions) {
  const fs::path dir = test::scratch_folder("atomic-mode");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  write_file_atomically(dir / "f", "x", "--out");
  struct stat st {};
  ASSERT_EQ(::stat((dir / "f").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

TEST(AtomicFile, AFolderThatCannotTakeTheFileIsAnInputErrorNamingTheOption) {
  EXPECT_THAT(test::input_error_of([] { AtomicFile f("/nonexistent-folder/x.csv", "--out"); }),
              HasSubstr("--out: cannot create a file in '/nonexistent-folder'"));
  const fs::path dir = test::scratch_folder("atomic-folder");
  write_file_atomically(dir / "plain", "x", "--out");
  EXPECT_THAT(test::input_error_of([&] { create_output_folder(dir / "plain" / "sub", "--out"); }),
              HasSubstr("--out: cannot create folder"));
  create_output_folder(dir / "a" / "b", "--out");
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
}

}  // namespace
}  // namespace takt
