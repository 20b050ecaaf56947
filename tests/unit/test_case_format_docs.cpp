// docs/case-format.md against the case reader: every key the reader writes into a run's
// parameters.toml (every key it read, defaults filled in) for every built-in case must be
// documented in the table of its section, and where the case file leaves a key to its default,
// the default the reader filled in must be the one the documentation states. A key added to
// the reader without its row, or a default changed in one place only, fails here.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sphase/io/case_config.hpp"

using namespace sphase;

namespace {

namespace fs = std::filesystem;

std::string text_of(const toml::node& v) {
  std::ostringstream os;
  v.visit([&](const auto& x) { os << x; });
  return os.str();
}

struct DocKey {
  std::string default_text;  // the table's default cell, backticks removed
};
using DocTables = std::map<std::string, std::map<std::string, DocKey>>;  // table path → key → row

std::vector<std::string> cells(const std::string& row) {
  // Split a markdown table row on unescaped '|'.
  std::vector<std::string> out;
  std::string cur;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '|' && row[i - 1] != '\\') {
      const auto b = cur.find_first_not_of(' '), e = cur.find_last_not_of(' ');
      out.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
      cur.clear();
    } else {
      cur += row[i];
    }
  }
  return out;
}

// Sections are "## `[table]`" or "### `[[table]]`" headings (or a paragraph that starts with a
// table's name in backticks, as `[scheme.pressure_solver]`); "## Top level" is "". Rows are
// "| `key` | type | default | meaning |".
DocTables read_docs(const fs::path& file) {
  std::ifstream in(file);
  DocTables out;
  std::string line, table = "?";
  int default_column = -1;
  const std::regex heading(R"(^#{2,3} (`\[\[?([A-Za-z0-9_.]+)\]?\]`|Top level))");
  const std::regex paragraph(R"(^`\[\[?([A-Za-z0-9_.]+)\]?\]`)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, heading)) {
      table = m[1] == "Top level" ? "" : m[2].str();
      continue;
    }
    if (line.rfind("#", 0) == 0) { table = "?"; continue; }
    if (std::regex_search(line, m, paragraph)) { table = m[1].str(); continue; }
    if (line.rfind("| key |", 0) == 0) {  // a key table's header: where its default column is
      const auto h = cells(line);
      default_column = -1;
      for (std::size_t k = 0; k < h.size(); ++k)
        if (h[k] == "default") default_column = static_cast<int>(k);
      continue;
    }
    if (line.rfind("| `", 0) != 0 || table == "?") continue;
    const auto c = cells(line);
    if (c.size() < 3) continue;
    // The key cell may name several keys ("`x_min`, `x_max`"); take each.
    const std::regex key(R"(`([A-Za-z0-9_]+)`)");
    for (auto it = std::sregex_iterator(c[0].begin(), c[0].end(), key); it != std::sregex_iterator(); ++it) {
      std::string d = default_column >= 0 && static_cast<std::size_t>(default_column) < c.size() ? c[static_cast<std::size_t>(default_column)] : "";
      if (d.size() >= 2 && d.front() == '`' && d.back() == '`') d = d.substr(1, d.size() - 2);
      out[table][(*it)[1].str()] = DocKey{d};
    }
  }
  return out;
}

// The documented default as a literal, if it is one: a number, a quoted string, true/false.
bool literal_matches(const std::string& doc, const toml::node& v, bool& is_literal) {
  is_literal = true;
  if (doc == "true" || doc == "false") {
    if (!v.is_boolean()) return false;
    return (doc == "true") == v.as_boolean()->get();
  }
  if (doc.size() >= 2 && doc.front() == '"' && doc.back() == '"') {
    if (!v.is_string()) return false;
    return doc.substr(1, doc.size() - 2) == v.as_string()->get();
  }
  char* end = nullptr;
  const double x = std::strtod(doc.c_str(), &end);
  if (!doc.empty() && end && *end == '\0') {
    if (!v.is_number()) return false;
    const double y = v.is_integer() ? static_cast<double>(v.as_integer()->get()) : v.as_floating_point()->get();
    return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), 1.0);
  }
  is_literal = false;
  return true;
}

struct Finding {
  std::vector<std::string> undocumented, wrong_default;
  std::set<std::string> seen;  // documented keys some case's parameters.toml holds
  int checked_defaults = 0, keys = 0;
};

// Walks a resolved table: `path` the docs' table path (array indices dropped), `original` the
// same table in the case file (nullptr where the case file has none).
void walk(const toml::table& resolved, const toml::table* original, const std::string& path, const DocTables& docs,
          const std::string& where, const std::set<std::string>& set_keys, Finding& out) {
  const auto doc_table = docs.find(path);
  for (const auto& [k, v] : resolved) {
    const std::string key(k.str());
    const std::string full = path.empty() ? key : path + "." + key;
    const bool documented = doc_table != docs.end() && doc_table->second.count(key);
    const toml::node* orig = original ? original->get(key) : nullptr;
    if (documented) {
      ++out.keys;
      out.seen.insert(full);
      // A key documented as a value (an inline table such as viscosity_law or a thermal side):
      // its contents are the key's value, not keys of their own.
      if (!orig && !set_keys.count(full) && !v.is_table() && !v.is_array_of_tables()) {
        bool literal = false;
        if (!literal_matches(doc_table->second.at(key).default_text, v, literal))
          out.wrong_default.push_back(where + ": " + full + " = " + text_of(v) + " (docs: " +
                                      doc_table->second.at(key).default_text + ")");
        out.checked_defaults += literal;
      }
      continue;
    }
    if (v.is_table()) {
      walk(*v.as_table(), orig ? orig->as_table() : nullptr, full, docs, where, set_keys, out);
    } else if (v.is_array_of_tables()) {
      const toml::array& a = *v.as_array();
      const toml::array* oa = orig ? orig->as_array() : nullptr;
      for (std::size_t i = 0; i < a.size(); ++i)
        walk(*a[i].as_table(), oa && i < oa->size() ? (*oa)[i].as_table() : nullptr, full, docs, where, set_keys, out);
    } else {
      out.undocumented.push_back(where + ": " + full);
    }
  }
}

}  // namespace

TEST(CaseFormatDocs, EveryKeyTheReaderWritesIsDocumentedWithItsDefault) {
  const fs::path root = SPHASE_SOURCE_DIR;
  const DocTables docs = read_docs(root / "docs/case-format.md");
  ASSERT_GT(docs.size(), 10u);
  ASSERT_TRUE(docs.count("particles") && docs.at("particles").count("kernel"));
  Finding f;
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(root / "cases")) {
    if (entry.path().extension() != ".toml") continue;
    const io::LoadedCase lc = io::load_case(entry.path());
    const toml::table resolved = toml::parse(lc.resolved_toml);
    const toml::table original = toml::parse_file(entry.path().string());
    walk(resolved, &original, "", docs, entry.path().filename().string(), {}, f);
    ++cases;
  }
  // Options no built-in case takes: the projection schemes' keys and the stability guards.
  const std::vector<std::pair<std::string, std::vector<std::string>>> variants = {
      {"hydrostatic_tank", {"scheme.name=isph_gps"}},
      {"hydrostatic_tank", {"scheme.name=isph_pps", "scheme.density_correction=true"}},
      {"rayleigh_taylor", {"stability.max_density_deviation=0.5"}},
  };
  for (const auto& [name, sets] : variants) {
    const io::LoadedCase lc = io::load_case(io::resolve_case(name), sets);
    std::set<std::string> set_keys;
    for (const auto& kv : sets) set_keys.insert(kv.substr(0, kv.find('=')));
    const fs::path file = io::resolve_case(name);
    const toml::table original = toml::parse_file(file.string());
    walk(toml::parse(lc.resolved_toml), &original, "", docs, name + " --set " + sets.front(), set_keys, f);
    ++cases;
  }
  std::string report;
  for (const auto& s : f.undocumented) report += "\n  undocumented key: " + s;
  for (const auto& s : f.wrong_default) report += "\n  default differs: " + s;
  std::printf("%d built-in cases and variants, %d keys, %d defaults compared with docs/case-format.md\n", cases, f.keys, f.checked_defaults);
  EXPECT_TRUE(f.undocumented.empty() && f.wrong_default.empty()) << report;
  // The other way, for information: documented keys no built-in case uses (read only with
  // options none of them takes; the malformed-input corpus exercises them).
  std::string unseen;
  int n_unseen = 0, n_doc = 0;
  for (const auto& [table, keys] : docs)
    for (const auto& [key, row] : keys) {
      ++n_doc;
      const std::string full = table.empty() ? key : table + "." + key;
      if (!f.seen.count(full)) { unseen += " " + full; ++n_unseen; }
    }
  std::printf("%d of %d documented keys appear in no built-in case:%s\n", n_unseen, n_doc, unseen.c_str());
  EXPECT_GT(f.checked_defaults, 100);  // the comparison ran on many defaults
}
