#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "sphase/core/error.hpp"
#include "sphase/io/case_reader.hpp"

using sphase::io::CaseDocument;
using sphase::io::Range;
using sphase::io::Table;

namespace {

CaseDocument doc(const std::string& text) { return CaseDocument::from_string(text, "case.toml"); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const sphase::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no sphase::Error thrown";
  return {};
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

const char* kCase = R"(title = "dam break"

[time]
end = 2.0
cfl = 0.25

[kernel]
type = "wendland_c2"
support = 2

[output]
every = 100
fields = ["rho", "p"]
)";

}  // namespace

TEST(CaseReader, ReadsValuesAndFillsDefaults) {
  auto d = doc(kCase);
  Table root = d.root();
  EXPECT_EQ(root.string("title"), "dam break");
  Table time = root.table("time");
  EXPECT_EQ(time.path(), "time");
  EXPECT_DOUBLE_EQ(time.real("end", {}, Range::positive()), 2.0);
  EXPECT_DOUBLE_EQ(time.real("cfl", 0.3, Range::between(0, 1)), 0.25);
  EXPECT_DOUBLE_EQ(time.real("viscous_factor", 0.125), 0.125);  // default
  Table kernel = root.table("kernel");
  EXPECT_EQ(kernel.choice("type", {"wendland_c2", "cubic_spline", "wendland_c4"}), "wendland_c2");
  EXPECT_DOUBLE_EQ(kernel.real("support"), 2.0);  // integer accepted as real
  Table output = root.table("output");
  EXPECT_EQ(output.integer("every", {}, Range::at_least(1)), 100);
  EXPECT_EQ(output.strings("fields"), (std::vector<std::string>{"rho", "p"}));
  EXPECT_TRUE(output.boolean("vtk", true));
  EXPECT_EQ(output.string("dir", "out"), "out");
  EXPECT_FALSE(root.optional_table("gravity").has_value());
  EXPECT_EQ(root.reals("gravity_vector", 2, std::vector<double>{0, -9.81}), (std::vector<double>{0, -9.81}));
  EXPECT_NO_THROW(d.check_all_used());
}

TEST(CaseReader, IntegerAcceptsIntegralFloat) {
  auto d = doc("steps = 1e6\nbad = 2.5\n");
  auto root = d.root();
  EXPECT_EQ(root.integer("steps"), 1000000);
  std::string msg = error_of([&] { root.integer("bad"); });
  EXPECT_CONTAINS(msg, "case.toml:2:1: key 'bad': expected an integer, got number 2.5");
}

TEST(CaseReader, WrongTypeNamesFileLineAndKey) {
  auto d = doc("[time]\n\nend = \"abc\"\n");
  auto time = d.root().table("time");
  std::string msg = error_of([&] { time.real("end"); });
  EXPECT_CONTAINS(msg, "case.toml:3:1: key 'time.end': expected a number, got string \"abc\"");
  EXPECT_CONTAINS(error_of([&] { time.boolean("end"); }), "expected true or false");
  EXPECT_CONTAINS(error_of([&] { time.table("end"); }), "expected a table, got string");
}

TEST(CaseReader, OutOfRange) {
  auto d = doc("[time]\nend = -1\nfrac = 1.5\nn = 0\nv = [1, -2]\n");
  auto time = d.root().table("time");
  EXPECT_CONTAINS(error_of([&] { time.real("end", {}, Range::positive()); }),
                  "case.toml:2:1: key 'time.end': must be > 0 (got -1)");
  EXPECT_CONTAINS(error_of([&] { time.real("frac", {}, Range::between(0, 1)); }),
                  "case.toml:3:1: key 'time.frac': must be >= 0 and <= 1 (got 1.5)");
  EXPECT_CONTAINS(error_of([&] { time.integer("n", {}, Range::at_least(1)); }), "must be >= 1 (got 0)");
  std::string msg = error_of([&] { time.reals("v", 2, {}, Range::non_negative()); });
  EXPECT_CONTAINS(msg, "case.toml:5:9: key 'time.v': element 1 (counting from 0) must be >= 0 (got -2)");
  EXPECT_CONTAINS(error_of([&] { time.reals("v", 3); }),
                  "key 'time.v': expected an array of 3 numbers, got an array of 2 elements");
}

TEST(CaseReader, NonFiniteRejected) {
  auto d = doc("a = nan\nb = inf\n");
  auto root = d.root();
  EXPECT_CONTAINS(error_of([&] { root.real("a"); }), "must be a finite number");
  EXPECT_CONTAINS(error_of([&] { root.real("b"); }), "must be a finite number");
}

TEST(CaseReader, ChoiceListsAllowedValues) {
  auto d = doc("[kernel]\ntype = \"wendland\"\n");
  auto kernel = d.root().table("kernel");
  std::string msg = error_of([&] { kernel.choice("type", {"wendland_c2", "cubic_spline", "wendland_c4"}); });
  EXPECT_CONTAINS(msg, "case.toml:2:1: key 'kernel.type': must be one of \"wendland_c2\", \"cubic_spline\", "
                       "\"wendland_c4\" (got \"wendland\")");
  auto d2 = doc("fields = [\"rho\", \"presure\"]\n");
  std::vector<std::string> allowed{"rho", "pressure", "velocity"};
  msg = error_of([&] { d2.root().strings("fields", {}, allowed); });
  EXPECT_CONTAINS(msg, "case.toml:1:18: key 'fields': element 1");
  EXPECT_CONTAINS(msg, "did you mean \"pressure\"?");
}

TEST(CaseReader, MissingRequiredKeyGivesTableLine) {
  auto d = doc("title = \"x\"\n\n[time]\ncfl = 0.2\n");
  auto root = d.root();
  auto time = root.table("time");
  std::string msg = error_of([&] { time.real("end", {}, Range::positive()); });
  EXPECT_CONTAINS(msg, "case.toml: [time] (line 3): missing required key 'time.end' (a number > 0)");
  EXPECT_CONTAINS(msg, "add 'end = ...' to [time]");
  msg = error_of([&] { root.integer("steps"); });
  EXPECT_CONTAINS(msg, "case.toml: missing required key 'steps'");
  msg = error_of([&] { root.table("kernel"); });
  EXPECT_CONTAINS(msg, "case.toml: missing required table [kernel]; add a [kernel] section");
  msg = error_of([&] { time.table("limits"); });
  EXPECT_CONTAINS(msg, "case.toml: [time] (line 3): missing required table [time.limits]");
}

TEST(CaseReader, UnknownKeyDetectedWithLineAndAllowedKeys) {
  auto d = doc("[time]\nend = 1.0\ncfl = 0.2\n\nedn = 3\n");
  auto time = d.root().table("time");
  time.real("end");
  time.real("cfl", 0.25);
  time.real("viscous_factor", 0.125);
  std::string msg = error_of([&] { d.check_all_used(); });
  EXPECT_CONTAINS(msg, "case.toml:5:1: unknown key 'time.edn'");
  EXPECT_CONTAINS(msg, "allowed keys in [time]: end, cfl, viscous_factor");
  EXPECT_CONTAINS(msg, "did you mean 'end'?");
}

TEST(CaseReader, UnknownTableAndSeveralProblemsInOneError) {
  auto d = doc("[time]\nend = 1.0\nfoo = 1\n\n[outptu]\nevery = 3\n\n[[regoin]]\nx = 1\n");
  auto root = d.root();
  root.table("time").real("end");
  root.optional_table("output");
  root.array_of_tables("region");
  std::string msg = error_of([&] { d.check_all_used(); });
  EXPECT_CONTAINS(msg, "case.toml:3:1: unknown key 'time.foo'");
  EXPECT_CONTAINS(msg, "case.toml:5:2: unknown table [outptu]");  // toml++ points at the name in "[outptu]"
  EXPECT_CONTAINS(msg, "allowed top-level keys: time, output, region; did you mean 'output'?");
  EXPECT_CONTAINS(msg, "unknown table array [[regoin]]");
  // One line per problem, in file order.
  EXPECT_LT(msg.find("time.foo"), msg.find("outptu"));
  EXPECT_LT(msg.find("outptu"), msg.find("regoin"));
}

TEST(CaseReader, UnreadSubtableKeysAreReported) {
  auto d = doc("[phase.water]\nrho0 = 1000\n\n[phase.air]\nrho0 = 1.2\ncolour = 3\n");
  auto phase = d.root().table("phase");
  auto names = phase.subtable_names();
  ASSERT_EQ(names, (std::vector<std::string>{"water", "air"}));  // file order
  for (const auto& n : names) phase.table(n).real("rho0");
  std::string msg = error_of([&] { d.check_all_used(); });
  EXPECT_CONTAINS(msg, "case.toml:6:1: unknown key 'phase.air.colour'");
  EXPECT_CONTAINS(msg, "allowed keys in [phase.air]: rho0");
}

TEST(CaseReader, ArrayOfTables) {
  auto d = doc("[[region]]\nshape = \"box\"\nsize = [1, 2]\n\n[[region]]\nshape = \"sphere\"\nradius = -1\n");
  auto regions = d.root().array_of_tables("region");
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].path(), "region[0]");
  EXPECT_EQ(regions[0].choice("shape", {"box", "sphere"}), "box");
  EXPECT_EQ(regions[0].reals("size", 2), (std::vector<double>{1, 2}));
  EXPECT_EQ(regions[1].choice("shape", {"box", "sphere"}), "sphere");
  std::string msg = error_of([&] { regions[1].real("radius", {}, Range::positive()); });
  EXPECT_CONTAINS(msg, "case.toml:7:1: key 'region[1].radius': must be > 0 (got -1)");
  msg = error_of([&] { regions[0].real("radius"); });
  EXPECT_CONTAINS(msg, "case.toml: 'region[0]' (line 1): missing required key 'region[0].radius'");
  EXPECT_TRUE(d.root().array_of_tables("absent").empty());
}

TEST(CaseReader, FailNamesKeyOrTable) {
  auto d = doc("[domain]\nmin = [0, 0]\nmax = [1, 0]\n");
  auto domain = d.root().table("domain");
  EXPECT_CONTAINS(error_of([&] { domain.fail("max", "must be greater than 'min' in every direction"); }),
                  "case.toml:3:1: key 'domain.max': must be greater than 'min' in every direction");
  EXPECT_CONTAINS(error_of([&] { domain.fail("", "needs either 'max' or 'size'"); }),
                  "case.toml:1:1: [domain]: needs either 'max' or 'size'");
  EXPECT_TRUE(domain.has("min"));
  EXPECT_FALSE(domain.has("size"));
}

TEST(CaseReader, OverrideNumericStringArrayAndTable) {
  auto d = doc(kCase);
  d.apply_override("time.end=3.5");
  d.apply_override("title=\"quoted title\"");
  d.apply_override("output.dir=results/run 1");  // not TOML -> bare string
  d.apply_override("output.fields = [\"u\", \"v\", \"w\"]");
  d.apply_override("kernel={support = 3}");       // merged into [kernel]
  d.apply_override("gravity.g=[0, -9.81]");       // new table and key
  auto root = d.root();
  EXPECT_EQ(root.string("title"), "quoted title");
  EXPECT_DOUBLE_EQ(root.table("time").real("end"), 3.5);
  EXPECT_DOUBLE_EQ(root.table("time").real("cfl"), 0.25);
  auto output = root.table("output");
  EXPECT_EQ(output.string("dir"), "results/run 1");
  EXPECT_EQ(output.strings("fields"), (std::vector<std::string>{"u", "v", "w"}));
  output.integer("every");
  auto kernel = root.table("kernel");
  EXPECT_EQ(kernel.string("type"), "wendland_c2");
  EXPECT_DOUBLE_EQ(kernel.real("support"), 3.0);
  EXPECT_EQ(root.table("gravity").reals("g", 2), (std::vector<double>{0, -9.81}));
  EXPECT_NO_THROW(d.check_all_used());
  std::string resolved = d.resolved_toml();
  EXPECT_CONTAINS(resolved, "# Override: --set time.end=3.5");
}

TEST(CaseReader, OverrideErrorsNameTheSetOption) {
  auto d = doc(kCase);
  d.apply_override("time.end=abc");
  d.apply_override("time.edn=4");
  d.apply_override("newtable.x=1");
  auto root = d.root();
  auto time = root.table("time");
  std::string msg = error_of([&] { time.real("end"); });
  EXPECT_CONTAINS(msg, "--set time.end=abc: key 'time.end': expected a number, got string \"abc\"");
  time.real("cfl");
  root.string("title");
  root.table("kernel").string("type");
  root.table("kernel").real("support");
  root.table("output").integer("every");
  root.table("output").strings("fields");
  msg = error_of([&] { d.check_all_used(); });
  EXPECT_CONTAINS(msg, "--set time.edn=4: unknown key 'time.edn'");
  EXPECT_CONTAINS(msg, "did you mean 'end'?");
  EXPECT_CONTAINS(msg, "--set newtable.x=1: unknown table [newtable]");
}

TEST(CaseReader, OverrideArrayElementAndBadOverrides) {
  auto d = doc("[[region]]\nx = 1\n[[region]]\nx = 2\n");
  d.apply_override("region[1].x=5");
  EXPECT_CONTAINS(error_of([&] { d.apply_override("region[2].x=5"); }), "index 2 is out of range");
  EXPECT_CONTAINS(error_of([&] { d.apply_override("region.x=5"); }), "not a table");
  EXPECT_CONTAINS(error_of([&] { d.apply_override("novalue"); }), "--set novalue: expected key=value");
  EXPECT_CONTAINS(error_of([&] { d.apply_override("=3"); }), "the key is missing");
  EXPECT_CONTAINS(error_of([&] { d.apply_override("a..b=3"); }), "a key name is missing");
  auto regions = d.root().array_of_tables("region");
  EXPECT_DOUBLE_EQ(regions[0].real("x"), 1);
  EXPECT_DOUBLE_EQ(regions[1].real("x"), 5);
  std::string msg = error_of([&] { regions[1].real("x", {}, Range::at_least(10)); });
  EXPECT_CONTAINS(msg, "--set region[1].x=5: key 'region[1].x': must be >= 10 (got 5)");
  EXPECT_THROW(d.apply_override("region[0].x=3"), sphase::Error);  // after reading started
}

TEST(CaseReader, SyntaxErrorHasFileLineColumn) {
  std::string msg = error_of([] { doc("[time]\nend = = 2\n"); });
  EXPECT_CONTAINS(msg, "case.toml:2:");
  EXPECT_CONTAINS(msg, "TOML syntax error");
  msg = error_of([] { doc("a = 1\na = 2\n"); });
  EXPECT_CONTAINS(msg, "case.toml:2:");
}

TEST(CaseReader, LoadFromFile) {
  auto dir = std::filesystem::temp_directory_path() / "sphase_test_case_reader";
  std::filesystem::create_directories(dir);
  auto file = dir / "case.toml";
  {
    std::ofstream out(file);
    out << "[time]\nend = \"x\"\n";
  }
  auto d = CaseDocument::load(file);
  EXPECT_EQ(d.source_name(), file.string());
  std::string msg = error_of([&] { d.root().table("time").real("end"); });
  EXPECT_CONTAINS(msg, file.string() + ":2:1: key 'time.end'");
  EXPECT_CONTAINS(error_of([&] { CaseDocument::load(dir / "missing.toml"); }), "does not exist");
  EXPECT_CONTAINS(error_of([&] { CaseDocument::load(dir); }), "is a directory");

  // write_resolved + movability
  CaseDocument moved = std::move(d);
  moved.write_resolved(dir / "resolved.toml");
  EXPECT_TRUE(std::filesystem::exists(dir / "resolved.toml"));
  std::filesystem::remove_all(dir);
}

namespace {

struct Params {
  std::string title;
  double end, cfl, visc;
  std::int64_t every;
  bool vtk;
  std::string kernel;
  std::vector<double> gravity;
  std::vector<std::string> fields;
  std::vector<double> sizes;
  std::vector<std::string> phases;
  std::vector<double> rho;
  bool operator==(const Params&) const = default;
};

Params read_all(CaseDocument& d) {
  Params p;
  auto root = d.root();
  p.title = root.string("title", "untitled \"quoted\"\n\ttabbed");
  auto time = root.table("time");
  p.end = time.real("end", {}, Range::positive());
  p.cfl = time.real("cfl", 0.25);
  p.visc = time.real("viscous_factor", 0.1 + 0.2);  // a value that needs 17 digits
  auto output = root.table("output");
  p.every = output.integer("every", 50);
  p.vtk = output.boolean("vtk", true);
  p.fields = output.strings("fields", std::vector<std::string>{"rho"});
  p.kernel = root.table("kernel").choice("type", {"wendland_c2", "cubic_spline"}, "cubic_spline");
  p.gravity = root.reals("gravity", 2, std::vector<double>{0.0, -9.81});
  for (auto& r : root.array_of_tables("region")) p.sizes.push_back(r.real("size", 1.0 / 3.0));
  auto phase = root.table("phase");
  p.phases = phase.subtable_names();
  for (const auto& n : p.phases) p.rho.push_back(phase.table(n).real("rho0"));
  return p;
}

}  // namespace

TEST(CaseReader, ResolvedTomlRoundTrip) {
  auto d = doc(R"(
[time]
end = 2

[output]
fields = ["rho", "p"]

[kernel]

[[region]]
size = 0.5

[[region]]

[phase.water]
rho0 = 1000

[phase."air 2"]
rho0 = 1.2

[phase.oil]
rho0 = 1e-300
)");
  Params first = read_all(d);
  d.check_all_used();
  EXPECT_EQ(first.title, "untitled \"quoted\"\n\ttabbed");
  EXPECT_EQ(first.kernel, "cubic_spline");
  EXPECT_EQ(first.sizes, (std::vector<double>{0.5, 1.0 / 3.0}));
  EXPECT_EQ(first.phases, (std::vector<std::string>{"water", "air 2", "oil"}));
  const std::string resolved = d.resolved_toml();
  EXPECT_CONTAINS(resolved, "viscous_factor");
  EXPECT_CONTAINS(resolved, "[[region]]");

  auto again = CaseDocument::from_string(resolved, "resolved.toml");
  Params second = read_all(again);
  EXPECT_NO_THROW(again.check_all_used());
  EXPECT_EQ(first.title, second.title);
  EXPECT_EQ(first.end, second.end);
  EXPECT_EQ(first.cfl, second.cfl);
  EXPECT_EQ(first.visc, second.visc);  // bit-exact
  EXPECT_EQ(first.sizes, second.sizes);
  EXPECT_EQ(first.rho, second.rho);
  EXPECT_EQ(first.gravity, second.gravity);
  EXPECT_EQ(first.fields, second.fields);
  EXPECT_EQ(first.every, second.every);
  EXPECT_EQ(first.vtk, second.vtk);
  EXPECT_EQ(first.kernel, second.kernel);
  // The second resolved text is identical apart from the header naming the source.
  auto body = [](const std::string& s) { return s.substr(s.find("\n\n")); };
  EXPECT_EQ(body(resolved), body(again.resolved_toml()));
}
