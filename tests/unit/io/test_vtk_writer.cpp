// write_vtp argument checks and the empty case; PvdSeries add/load/truncate. Exact read-back of
// .vtp contents through VTK itself is the separate `vtk_readback` test.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>

#include "io_test_dir.hpp"
#include "sphase/core/error.hpp"
#include "sphase/io/vtk_writer.hpp"

namespace sphase::io::test_support {
namespace {

TEST(VtpWriter, EmptyParticleSetProducesValidFile) {
  ScratchDir dir;
  const auto file = dir / "out/empty.vtp";
  const std::vector<VtkArray> arrays{{"density", 1, VtkType::Float64, nullptr},
                                     {"velocity", 2, VtkType::Float64, nullptr}};
  write_vtp(file, nullptr, 2, 0, arrays, 0.5);
  ASSERT_TRUE(std::filesystem::exists(file));
  const std::string text = read_text(file);
  EXPECT_NE(text.find("NumberOfPoints=\"0\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"TimeValue\""), std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_NE(text.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 11), "</VTKFile>\n");
  EXPECT_EQ(count_temporary_files(dir.path()), 0);
}

TEST(VtpWriter, AppendedBlocksHaveExpectedSizes) {
  // 2 points in 2-D, one Int32 scalar: blocks are TimeValue(8), Int32(8), Points(48),
  // connectivity(16), offsets(16), each preceded by an 8-byte count.
  ScratchDir dir;
  const double points[] = {1.0, 2.0, 3.0, 4.0};
  const std::int32_t phase[] = {7, -7};
  write_vtp(dir / "two.vtp", points, 2, 2, {{"phase", 1, VtkType::Int32, phase}}, 0.0);
  const std::string text = read_text(dir / "two.vtp");
  const std::size_t start = text.find('_', text.find("<AppendedData")) + 1;
  const std::size_t end = text.rfind("\n  </AppendedData>");
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(end - start, 5 * 8 + 8 + 8 + 48 + 16 + 16);
  EXPECT_NE(text.find("offset=\"16\""), std::string::npos);  // the Int32 block follows the time
  EXPECT_NE(text.find("offset=\"32\""), std::string::npos);  // then the points
}

TEST(VtpWriter, RejectsBadArguments) {
  ScratchDir dir;
  const double points[] = {0.0, 0.0, 0.0};
  const double values[] = {1.0, 2.0, 3.0, 4.0};
  EXPECT_THROW(write_vtp(dir / "a.vtp", points, 1, 1, {}, 0.0), sphase::Error);
  EXPECT_THROW(write_vtp(dir / "a.vtp", nullptr, 3, 1, {}, 0.0), sphase::Error);
  EXPECT_THROW(write_vtp(dir / "a.vtp", points, 3, 1, {{"v", 4, VtkType::Float64, values}}, 0.0),
               sphase::Error);
  EXPECT_THROW(write_vtp(dir / "a.vtp", points, 3, 1, {{"v", 1, VtkType::Float64, nullptr}}, 0.0),
               sphase::Error);
  EXPECT_THROW(write_vtp(dir / "a.vtp", points, 3, 1,
                         {{"v", 1, VtkType::Float64, values}, {"v", 1, VtkType::Float64, values}}, 0.0),
               sphase::Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "a.vtp"));
}

TEST(PvdSeries, AddLoadTruncate) {
  ScratchDir dir;
  const auto pvd = dir / "run.pvd";
  PvdSeries series(pvd);
  EXPECT_FALSE(std::filesystem::exists(pvd));  // nothing written before the first add
  series.add(0.0, "vtk/step_0000.vtp");
  series.add(0.1, "vtk/step_0001.vtp");
  series.add(1.0 / 3.0, "vtk/step_0002.vtp");
  series.add(0.7, "vtk/a&b <\"q\">.vtp");
  ASSERT_TRUE(std::filesystem::exists(pvd));
  EXPECT_EQ(count_temporary_files(dir.path()), 0);

  PvdSeries loaded = PvdSeries::load(pvd);
  ASSERT_EQ(loaded.entries().size(), 4u);
  EXPECT_EQ(loaded.entries(), series.entries());  // times exact thanks to %.17g
  EXPECT_EQ(loaded.entries()[2].first, 1.0 / 3.0);
  EXPECT_EQ(loaded.entries()[3].second, "vtk/a&b <\"q\">.vtp");

  loaded.truncate_after(0.2);
  ASSERT_EQ(loaded.entries().size(), 2u);
  loaded.add(0.25, "vtk/step_0002.vtp");
  const PvdSeries reloaded = PvdSeries::load(pvd);
  ASSERT_EQ(reloaded.entries().size(), 3u);
  EXPECT_EQ(reloaded.entries()[1], (std::pair<double, std::string>{0.1, "vtk/step_0001.vtp"}));
  EXPECT_EQ(reloaded.entries()[2], (std::pair<double, std::string>{0.25, "vtk/step_0002.vtp"}));
}

TEST(PvdSeries, AddingTheSamePathAgainReplacesTheEntry) {
  ScratchDir dir;
  PvdSeries series(dir / "run.pvd");
  series.add(0.0, "a.vtp");
  series.add(0.5, "b.vtp");
  series.add(0.5, "b.vtp");
  ASSERT_EQ(PvdSeries::load(dir / "run.pvd").entries().size(), 2u);
}

TEST(PvdSeries, LoadRejectsMissingOrForeignFile) {
  ScratchDir dir;
  EXPECT_THROW(PvdSeries::load(dir / "missing.pvd"), sphase::Error);
  std::ofstream(dir / "foreign.pvd") << "<html></html>\n";
  EXPECT_THROW(PvdSeries::load(dir / "foreign.pvd"), sphase::Error);
}

}  // namespace
}  // namespace sphase::io::test_support
