// CsvLog: header and rows survive flush/load, truncate_after drops later rows, bad rows rejected.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "io_test_dir.hpp"
#include "sphase/core/error.hpp"
#include "sphase/io/csv_log.hpp"

namespace sphase::io::test_support {
namespace {

TEST(CsvLog, FlushWritesHeaderAndRows) {
  ScratchDir dir;
  CsvLog log(dir / "diag.csv", {"time", "energy", "mass"});
  log.row({0.0, 1.5, 2.0});
  log.row({0.25, -3.5, 1e-300});
  log.flush();
  EXPECT_EQ(read_text(dir / "diag.csv"), "time,energy,mass\n0,1.5,2\n0.25,-3.5,1e-300\n");
  EXPECT_EQ(count_temporary_files(dir.path()), 0);
}

TEST(CsvLog, FlushLoadTruncateRoundtrip) {
  ScratchDir dir;
  const auto file = dir / "sub/diag.csv";
  CsvLog log(file, {"time", "kinetic", "max_speed"});
  for (int i = 0; i < 10; ++i) log.row({0.5 * i, 1.25 * i - 3.0, 1e-12 * i});
  log.row({5.0, std::numeric_limits<double>::infinity(), 123456789.0});
  log.flush();
  ASSERT_EQ(log.rows(), 11u);

  CsvLog loaded = CsvLog::load(file);
  EXPECT_EQ(loaded.columns(), (std::vector<std::string>{"time", "kinetic", "max_speed"}));
  ASSERT_EQ(loaded.rows(), 11u);
  EXPECT_EQ(loaded.values(), log.values());

  loaded.truncate_after(2.0);  // keeps time 0, 0.5, 1, 1.5, 2
  EXPECT_EQ(loaded.rows(), 5u);
  loaded.row({2.25, 0.0, 0.0});
  loaded.flush();

  const CsvLog reloaded = CsvLog::load(file);
  ASSERT_EQ(reloaded.rows(), 6u);
  EXPECT_EQ(reloaded.values().back(), (std::vector<double>{2.25, 0.0, 0.0}));
  EXPECT_EQ(reloaded.values()[4][0], 2.0);
}

TEST(CsvLog, FlushWithoutRowsWritesHeaderOnly) {
  ScratchDir dir;
  CsvLog log(dir / "empty.csv", {"time"});
  log.flush();
  EXPECT_EQ(read_text(dir / "empty.csv"), "time\n");
  EXPECT_EQ(CsvLog::load(dir / "empty.csv").rows(), 0u);
}

TEST(CsvLog, RejectsWrongRowSizeAndBadColumns) {
  ScratchDir dir;
  CsvLog log(dir / "diag.csv", {"time", "energy"});
  EXPECT_THROW(log.row({1.0}), sphase::Error);
  EXPECT_THROW(log.row({1.0, 2.0, 3.0}), sphase::Error);
  EXPECT_EQ(log.rows(), 0u);
  EXPECT_THROW(CsvLog(dir / "x.csv", {}), sphase::Error);
  EXPECT_THROW(CsvLog(dir / "x.csv", {"a,b"}), sphase::Error);
}

TEST(CsvLog, LoadRejectsMissingOrMalformedFile) {
  ScratchDir dir;
  EXPECT_THROW(CsvLog::load(dir / "missing.csv"), sphase::Error);
  std::ofstream(dir / "bad.csv") << "time,energy\n1,2\n3,oops\n";
  EXPECT_THROW(CsvLog::load(dir / "bad.csv"), sphase::Error);
  std::ofstream(dir / "short.csv") << "time,energy\n1\n";
  EXPECT_THROW(CsvLog::load(dir / "short.csv"), sphase::Error);
}

}  // namespace
}  // namespace sphase::io::test_support
