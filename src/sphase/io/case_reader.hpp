#pragma once
// Schema-checked reader of TOML case files.
//
// The program asks for every key it understands (with its type, default and allowed range); the
// reader checks each value as it is read and remembers what was asked. After reading,
// CaseDocument::check_all_used() reports every key in the file that the program never read
// (a misspelt key is never silently replaced by a default), and resolved_toml() gives the
// parameters actually used, defaults filled in, for writing into the run's output folder.
//
// Errors are sphase::Error with the location of the offending key: "case.toml:12:5: key
// 'time.end': ...", or "--set time.end=abc: key 'time.end': ..." for a key set on the command line.
//
// Typical use:
//   auto doc = sphase::io::CaseDocument::load("case.toml");
//   for (const auto& s : cli_overrides) doc.apply_override(s);   // before root()
//   auto root = doc.root();
//   auto time = root.table("time");
//   double t_end = time.real("end", {}, sphase::io::Range::positive());
//   ...
//   doc.check_all_used();
//   doc.write_resolved(out_dir / "resolved_case.toml");
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sphase::io {

/// Allowed interval of a numeric value. Empty (the default) allows any finite number.
struct Range {
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;

  static Range positive() { return {0.0, std::nullopt, true, false}; }          // > 0
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }     // >= 0
  static Range at_least(double a) { return {a, std::nullopt, false, false}; }   // >= a
  static Range greater_than(double a) { return {a, std::nullopt, true, false}; }  // > a
  static Range at_most(double b) { return {std::nullopt, b, false, false}; }    // <= b
  static Range between(double a, double b) { return {a, b, false, false}; }     // a <= x <= b

  bool contains(double v) const;
  /// "> 0", ">= 0 and <= 1", "" for no limit.
  std::string describe() const;
};

namespace detail {
struct DocumentState;
}

class Table;

class CaseDocument {
 public:
  /// Reads and parses a TOML file. Errors: file unreadable, or "file:line:col: TOML syntax error: ...".
  static CaseDocument load(const std::filesystem::path& file);
  /// Parses TOML text; source_name is used in messages in place of a file name.
  static CaseDocument from_string(std::string_view text, std::string source_name);

  CaseDocument(CaseDocument&&) noexcept;
  CaseDocument& operator=(CaseDocument&&) noexcept;
  CaseDocument(const CaseDocument&) = delete;
  CaseDocument& operator=(const CaseDocument&) = delete;
  ~CaseDocument();

  /// Applies one command-line override "a.b.c=value" (the text after --set). Key components are
  /// bare keys or "quoted" keys and may carry an index into an array of tables ("region[1].x=2").
  /// The value is parsed as a TOML value (numbers, true/false, "quoted", [arrays], {inline
  /// tables}); anything that does not parse as TOML is taken as a bare string. Intermediate tables
  /// are created. An inline table merged onto an existing table replaces only the keys it names.
  /// Errors about an overridden key name "--set a.b.c=value" instead of file:line.
  /// Must be called before root().
  void apply_override(std::string_view assignment);
  void apply_overrides(const std::vector<std::string>& assignments);

  /// The top-level table. The returned Table (and Tables obtained from it) stay valid as long as
  /// this document (or any Table of it) lives.
  Table root();

  /// Throws one Error listing every key (or table) present in the input but never read, one per
  /// line, e.g. "case.toml:12:1: unknown key 'time.edn' (misspelt, or not used with these
  /// settings); allowed keys in [time]: end, cfl; did you mean 'end'?"
  void check_all_used() const;

  /// Every key that was read, with defaults filled in, as TOML text (with a comment header naming
  /// the source and the overrides). Loading it and reading the same keys gives the same values.
  std::string resolved_toml() const;
  /// Writes resolved_toml() to a file; Error if it cannot be written.
  void write_resolved(const std::filesystem::path& file) const;

  const std::string& source_name() const;

 private:
  explicit CaseDocument(std::shared_ptr<detail::DocumentState> state);
  std::shared_ptr<detail::DocumentState> state_;
};

/// A view of one table of a document, with its dotted path ("" for the top level, "time",
/// "region[2]"). Every getter records the key as allowed in this table, and as used if present.
class Table {
 public:
  /// A number; integers are accepted. Non-finite values are rejected.
  double real(std::string_view key, std::optional<double> default_value = {}, Range range = {});
  /// An integer; a float with an integral value (e.g. 1e6) is accepted.
  std::int64_t integer(std::string_view key, std::optional<std::int64_t> default_value = {},
                       Range range = {});
  bool boolean(std::string_view key, std::optional<bool> default_value = {});
  std::string string(std::string_view key, std::optional<std::string> default_value = {});
  /// A string that must be one of `allowed`.
  std::string choice(std::string_view key, const std::vector<std::string>& allowed,
                     std::optional<std::string> default_value = {});
  /// An array of numbers (integers accepted), optionally of an exact size; each element in range.
  std::vector<double> reals(std::string_view key, std::optional<std::size_t> exact_size = {},
                            std::optional<std::vector<double>> default_value = {},
                            Range range = {});
  /// An array of strings; if `allowed` is not empty, each element must be one of it.
  std::vector<std::string> strings(std::string_view key,
                                   std::optional<std::vector<std::string>> default_value = {},
                                   const std::vector<std::string>& allowed = {});

  /// A key present in this table, not asked for, within a small edit distance of `key` (a
  /// misspelling of it): "'particles.resolutoin' (line 16)".
  std::optional<std::string> unknown_key_like(std::string_view key) const;
  /// The same for a table or array of tables ("[[phases]]" beside the "[[phase]]" asked for).
  std::optional<std::string> unknown_table_like(std::string_view key) const;
  /// Is the key present? Records it as allowed but does not mark it used.
  bool has(std::string_view key) const;
  /// Is the key present with a string value (a table value)? Records it as allowed only.
  bool is_string(std::string_view key) const;
  bool is_table(std::string_view key) const;
  /// A required sub-table (plain or inline); error if absent or not a table.
  Table table(std::string_view key);
  /// A sub-table if present.
  std::optional<Table> optional_table(std::string_view key);
  /// A sub-table whose keys all have defaults: the table if present, else an empty one, so that
  /// the defaults read from it are recorded with the run's parameters.
  Table table_or_empty(std::string_view key);
  /// The entries of an array of tables ([[key]] or key = [{...}, ...]); empty if absent.
  /// Their paths are "key[0]", "key[1]", ...
  std::vector<Table> array_of_tables(std::string_view key);
  /// Names of the sub-tables of this table, in file order (for user-named sections such as
  /// [phase.water] / [phase.air]); marks them as allowed and used. Their keys are still checked.
  std::vector<std::string> subtable_names();

  /// Throws an Error located at the key ("case.toml:7:1: key 'time.end': <message>"), or at this
  /// table if the key is empty or absent.
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;

  /// Where fail(key, ...) would point, without the message: "case.toml:7:1: key 'time.end'"
  /// (for errors found later, once the particles exist).
  std::string where(std::string_view key) const;

  /// Dotted path of this table: "" (top level), "time", "region[2]", "phase.water".
  std::string path() const;

 private:
  friend class CaseDocument;
  Table(std::shared_ptr<detail::DocumentState> state, std::size_t id)
      : state_(std::move(state)), id_(id) {}
  std::shared_ptr<detail::DocumentState> state_;
  std::size_t id_ = 0;
};

}  // namespace sphase::io
