// Writes .vtp files with known, deterministic contents for check_vtp_readback.py, which reads
// them back through VTK and compares every value bit for bit. The values are defined by
// simple IEEE operations (exact, or a single rounding) so Python recomputes the same doubles;
// keep the formulas here and in the script in sync.
//
// Usage: sphase_vtp_fixture OUTPUT_DIR
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <vector>

#include "sphase/io/vtk_writer.hpp"

namespace {

using sphase::io::VtkArray;
using sphase::io::VtkType;

constexpr std::size_t kPoints2d = 11;
constexpr std::size_t kPoints3d = 5;
constexpr double kTime2d = 0.1;
constexpr double kTime3d = 1.0 / 3.0;
constexpr double kTimeEmpty = 1e-300;

// Every step is exact for small i, so fused multiply-add cannot change the result.
double coordinate(std::size_t i, int axis) {
  const double x = static_cast<double>(i);
  switch (axis) {
    case 0: return x * 0.25 - 1.0;
    case 1: return -(x * x) * 0.125;
    default: return x * 1e10 + 0.5;
  }
}

double scalar(std::size_t i) {
  static const double special[] = {1e-300, -3.5, 0.0, -0.0, 5e-324, 1.7976931348623157e308, 1.0 / 3.0};
  return i < std::size(special) ? special[i] : static_cast<double>(i) * 0.1;
}

double special_value(std::size_t i) {
  const double values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(), -0.0, 2.2250738585072014e-308};
  return values[i % std::size(values)];
}

double vector_component(std::size_t i, int component) {
  return static_cast<double>(i + 1) / static_cast<double>(component + 3);
}

std::int32_t int32_value(std::size_t i) {
  static const std::int32_t special[] = {-2147483647 - 1, 2147483647, 0, -1, 42};
  return i < std::size(special) ? special[i] : static_cast<std::int32_t>(i) * 1000 - 7;
}

std::int64_t int64_value(std::size_t i) {
  static const std::int64_t special[] = {123456789012, std::numeric_limits<std::int64_t>::min(),
                                         std::numeric_limits<std::int64_t>::max(), -1, 0};
  return i < std::size(special) ? special[i] : static_cast<std::int64_t>(i) * 123456789012;
}

struct Fields {
  std::vector<double> points, density, velocity2, velocity3, specials;
  std::vector<std::int32_t> phase;
  std::vector<std::int64_t> id;
};

Fields make_fields(std::size_t n, int dim) {
  Fields f;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) f.points.push_back(coordinate(i, d));
    f.density.push_back(scalar(i));
    f.specials.push_back(special_value(i));
    for (int c = 0; c < 2; ++c) f.velocity2.push_back(vector_component(i, c));
    for (int c = 0; c < 3; ++c) f.velocity3.push_back(vector_component(i, c));
    f.phase.push_back(int32_value(i));
    f.id.push_back(int64_value(i));
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path out = argv[1];

    const Fields f2 = make_fields(kPoints2d, 2);
    sphase::io::write_vtp(out / "fixture_2d.vtp", f2.points.data(), 2, kPoints2d,
                          {{"density", 1, VtkType::Float64, f2.density.data()},
                           {"velocity", 2, VtkType::Float64, f2.velocity2.data()},
                           {"phase", 1, VtkType::Int32, f2.phase.data()},
                           {"id", 1, VtkType::Int64, f2.id.data()}},
                          kTime2d);

    const Fields f3 = make_fields(kPoints3d, 3);
    sphase::io::write_vtp(out / "fixture_3d.vtp", f3.points.data(), 3, kPoints3d,
                          {{"density", 1, VtkType::Float64, f3.density.data()},
                           {"velocity", 3, VtkType::Float64, f3.velocity3.data()},
                           {"planar velocity", 2, VtkType::Float64, f3.velocity2.data()},
                           {"weird <&\"'> name", 1, VtkType::Float64, f3.specials.data()},
                           {"phase", 1, VtkType::Int32, f3.phase.data()},
                           {"id", 1, VtkType::Int64, f3.id.data()}},
                          kTime3d);

    sphase::io::write_vtp(out / "empty.vtp", nullptr, 3, 0,
                          {{"density", 1, VtkType::Float64, nullptr}, {"velocity", 2, VtkType::Float64, nullptr}},
                          kTimeEmpty);

    sphase::io::PvdSeries series(out / "series.pvd");
    series.add(kTimeEmpty, "empty.vtp");
    series.add(kTime2d, "fixture_2d.vtp");
    series.add(kTime3d, "fixture_3d.vtp");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sphase_vtp_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
