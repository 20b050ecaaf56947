// write_file_atomic: content replaced, parent dirs created, no temporary left, errors name the file.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io_test_dir.hpp"
#include "sphase/core/error.hpp"
#include "sphase/io/atomic_file.hpp"

namespace sphase::io::test_support {

namespace {

TEST(AtomicFile, WritesAndReplacesContentWithoutLeavingTemporary) {
  ScratchDir dir;
  const auto file = dir / "out.txt";
  write_file_atomic(file, std::string_view("first version, rather long\n"));
  EXPECT_EQ(read_text(file), "first version, rather long\n");
  write_file_atomic(file, [](std::ostream& out) { out << "second " << 42 << '\n'; });
  EXPECT_EQ(read_text(file), "second 42\n");
  EXPECT_EQ(count_temporary_files(dir.path()), 0);
}

TEST(AtomicFile, CreatesMissingParentDirectories) {
  ScratchDir dir;
  const auto file = dir / "a/b/c/out.bin";
  const std::string binary("x\0y\n\r\xff", 6);
  write_file_atomic(file, binary);
  EXPECT_EQ(read_text(file), binary);
  EXPECT_EQ(count_temporary_files(dir.path()), 0);
}

TEST(AtomicFile, WriterExceptionKeepsOldContentAndRemovesTemporary) {
  ScratchDir dir;
  const auto file = dir / "out.txt";
  write_file_atomic(file, std::string_view("old"));
  EXPECT_THROW(write_file_atomic(file,
                                 [](std::ostream& out) {
                                   out << "partial";
                                   throw std::runtime_error("writer failed");
                                 }),
               std::runtime_error);
  EXPECT_EQ(read_text(file), "old");
  EXPECT_EQ(count_temporary_files(dir.path()), 0);
}

TEST(AtomicFile, FailureThrowsErrorNamingTheFile) {
  ScratchDir dir;
  const auto target = dir / "is_a_directory";
  std::filesystem::create_directories(target / "child");  // rename over a non-empty dir fails
  try {
    write_file_atomic(target, std::string_view("data"));
    FAIL() << "expected sphase::Error";
  } catch (const sphase::Error& e) {
    EXPECT_NE(std::string(e.what()).find("is_a_directory"), std::string::npos) << e.what();
  }
  EXPECT_EQ(count_temporary_files(dir.path()), 0);
}

}  // namespace
}  // namespace sphase::io::test_support
