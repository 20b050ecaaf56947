#include "sphase/io/case_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <deque>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <unordered_map>
#include <utility>

#include <toml++/toml.h>

#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"

namespace sphase::io {

namespace detail {

struct TableEntry {
  toml::table* node = nullptr;      // the table in the input document
  toml::table* resolved = nullptr;  // its counterpart in the resolved-parameters tree
  std::string path;                 // "" for the top level, "time", "region[2]"
  std::vector<std::string> allowed; // keys the program asked for, in the order asked
  std::set<std::string, std::less<>> used;  // keys present and read
};

struct Override {
  std::string path;  // display path of the key it set ("time.end", "region[1].x")
  std::string text;  // "--set time.end=2"
};

struct DocumentState {
  std::string source_name;
  toml::table doc;
  toml::table resolved;
  std::vector<Override> overrides;
  std::vector<std::string> override_texts;
  std::deque<TableEntry> tables;  // deque: references stay valid when entries are added
  std::unordered_map<const toml::table*, std::size_t> index;
  // Order in which keys were first written into each resolved table (toml::table is sorted).
  std::unordered_map<const toml::table*, std::vector<std::string>> resolved_order;
  bool reading_started = false;
};

}  // namespace detail

using detail::DocumentState;
using detail::TableEntry;

namespace {

// ---------------------------------------------------------------- formatting helpers

std::string fmt_num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool is_bare_key(std::string_view k) {
  if (k.empty()) return false;
  return std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

/// A string in double quotes with escapes, shortened if very long (for messages).
std::string quote(std::string_view s, std::size_t max_len = 60) {
  std::string out = "\"";
  std::size_t n = 0;
  for (char c : s) {
    if (n++ >= max_len) {
      out += "...";
      break;
    }
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string key_display(std::string_view k) {
  if (k.size() > 60) return quote(k, 60);  // a 100 kB key is quoted by its start
  return is_bare_key(k) ? std::string(k) : quote(k, 60);
}

std::string join(std::string_view path, std::string_view key) {
  if (path.empty()) return key_display(key);
  return std::string(path) + "." + key_display(key);
}

std::string label(std::string_view path) {
  if (path.empty()) return "the top level";
  if (path.back() == ']') return "'" + std::string(path) + "'";
  return "[" + std::string(path) + "]";
}

std::string join_list(const std::vector<std::string>& items, bool quoted) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i) out += ", ";
    out += quoted ? quote(items[i], 60) : items[i];
  }
  return out;
}

std::string describe_node(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "string " + quote(n.as_string()->get());
    case toml::node_type::integer: return "integer " + std::to_string(n.as_integer()->get());
    case toml::node_type::floating_point: return "number " + fmt_num(n.as_floating_point()->get());
    case toml::node_type::boolean:
      return std::string("boolean ") + (n.as_boolean()->get() ? "true" : "false");
    case toml::node_type::array: {
      const auto& a = *n.as_array();
      return "an array of " + std::to_string(a.size()) + (a.size() == 1 ? " element" : " elements");
    }
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "a value of unknown type";
  }
}

std::string with_range(std::string what, const Range& r) {
  std::string d = r.describe();
  if (!d.empty()) what += " " + d;
  return what;
}

/// Optimal-string-alignment distance, case-insensitive (for "did you mean").
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto low = [](char c) { return (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c; };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      std::size_t cost = low(a[i - 1]) == low(b[j - 1]) ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && low(a[i - 1]) == low(b[j - 2]) && low(a[i - 2]) == low(b[j - 1]))
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  return at(n, m);
}

std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& options) {
  std::optional<std::string> best;
  std::size_t best_d = 0;
  const std::size_t limit = word.size() >= 5 ? 2 : 1;
  for (const auto& o : options) {
    std::size_t d = edit_distance(word, o);
    if (d <= limit && d < std::max(word.size(), o.size()) && (!best || d < best_d)) {
      best = o;
      best_d = d;
    }
  }
  return best;
}

// ---------------------------------------------------------------- locations

bool has_line(const toml::source_region& r) { return r.begin.line > 0; }

std::string loc(const DocumentState& s, const toml::source_region& r) {
  return s.source_name + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

/// The override that set `full_path` or a table or array containing it (longest, latest match).
const detail::Override* find_override(const DocumentState& s, std::string_view full_path) {
  const detail::Override* best = nullptr;
  for (const auto& o : s.overrides) {
    const std::string& p = o.path;
    bool match = full_path == p ||
                 (full_path.size() > p.size() && full_path.substr(0, p.size()) == p &&
                  (full_path[p.size()] == '.' || full_path[p.size()] == '['));
    if (match && (!best || p.size() >= best->path.size())) best = &o;
  }
  return best;
}

std::string table_loc(const DocumentState& s, const TableEntry& e) {
  if (!e.path.empty())
    if (const auto* o = find_override(s, e.path)) return o->text;
  if (has_line(e.node->source())) return loc(s, e.node->source());
  return s.source_name;
}

std::string key_loc(const DocumentState& s, const TableEntry& e, std::string_view key) {
  if (const auto* o = find_override(s, join(e.path, key))) return o->text;
  if (auto it = e.node->find(key); it != e.node->end()) {
    if (has_line(it->first.source())) return loc(s, it->first.source());
    if (has_line(it->second.source())) return loc(s, it->second.source());
  }
  return table_loc(s, e);
}

std::string element_loc(const DocumentState& s, const TableEntry& e, std::string_view key,
                        const toml::node& element) {
  if (const auto* o = find_override(s, join(e.path, key))) return o->text;
  if (has_line(element.source())) return loc(s, element.source());
  return key_loc(s, e, key);
}

[[noreturn]] void key_error(const std::string& where, const std::string& full, const std::string& msg) {
  throw Error(where + ": key '" + full + "': " + msg);
}

[[noreturn]] void type_error(const DocumentState& s, const TableEntry& e, std::string_view key,
                             const toml::node& n, const std::string& expected) {
  key_error(key_loc(s, e, key), join(e.path, key), "expected " + expected + ", got " + describe_node(n));
}

/// "case.toml: [time] (line 3)", "case.toml" for the top level, "--set a.b=1: [a]".
std::string table_where(const DocumentState& s, const TableEntry& e) {
  const detail::Override* o = e.path.empty() ? nullptr : find_override(s, e.path);
  if (o) return o->text + ": " + label(e.path);
  if (e.path.empty()) return s.source_name;
  if (has_line(e.node->source()))
    return s.source_name + ": " + label(e.path) + " (line " + std::to_string(e.node->source().begin.line) + ")";
  return s.source_name + ": " + label(e.path);
}

/// "region[2].shape" -> "region.shape" (the form used in [table] headers).
std::string without_indices(std::string_view path) {
  std::string out;
  bool in_index = false;
  for (char c : path) {
    if (c == '[') in_index = true;
    if (!in_index) out += c;
    if (c == ']') in_index = false;
  }
  return out;
}

/// A key present in the table that the program has not asked for and that is within a small
/// edit distance of `wanted` (the misspelling of a required key), with its location.
std::optional<std::string> misspelling_of(const TableEntry& e, std::string_view wanted, bool tables) {
  std::vector<std::string> unknown;
  for (auto&& [k, v] : *e.node) {
    if (v.is_table() != tables && !(tables && v.is_array_of_tables())) continue;
    if (k.str() == wanted || std::find(e.allowed.begin(), e.allowed.end(), k.str()) != e.allowed.end()) continue;
    unknown.emplace_back(k.str());
  }
  const std::vector<std::string> target{std::string(wanted)};
  std::optional<std::string> best;
  std::size_t best_d = 0;
  for (const auto& u : unknown)
    if (closest(u, target) && (!best || edit_distance(u, wanted) < best_d)) {
      best = u;
      best_d = edit_distance(u, wanted);
    }
  if (!best) return std::nullopt;
  std::string where;
  if (auto it = e.node->find(*best); it != e.node->end() && has_line(it->first.source()))
    where = " (line " + std::to_string(it->first.source().begin.line) + ")";
  return join(e.path, *best) + "'" + where;
}

[[noreturn]] void missing_key(const DocumentState& s, const TableEntry& e, std::string_view key,
                              const std::string& what) {
  const std::string where = table_where(s, e);
  if (auto typo = misspelling_of(e, key, false))
    throw Error(where + ": missing required key '" + join(e.path, key) + "' (" + what + "); the unknown key '" +
                *typo + " is probably meant: did you mean '" + key_display(key) + "'?");
  std::string add = e.path.empty() ? "at the top level, before any [table] header" : "to " + label(e.path);
  throw Error(where + ": missing required key '" + join(e.path, key) + "' (" + what + "); add '" +
              key_display(key) + " = ...' " + add);
}

// ---------------------------------------------------------------- value checks

std::optional<double> as_number(const toml::node& n) {
  if (const auto* f = n.as_floating_point()) return f->get();
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return std::nullopt;
}

std::optional<std::int64_t> as_int(const toml::node& n) {
  if (const auto* i = n.as_integer()) return i->get();
  if (const auto* f = n.as_floating_point()) {
    double v = f->get();
    if (std::isfinite(v) && std::trunc(v) == v && std::fabs(v) < 9.2e18) return static_cast<std::int64_t>(v);
  }
  return std::nullopt;
}

/// Empty if fine, else "must be > 0 (got -1)".
std::string check_number(double v, const Range& r) {
  if (!std::isfinite(v)) return "must be a finite number (got " + fmt_num(v) + ")";
  if (!r.contains(v)) return "must be " + r.describe() + " (got " + fmt_num(v) + ")";
  return {};
}

std::string not_allowed(std::string_view v, const std::vector<std::string>& allowed) {
  std::string msg = "must be one of " + join_list(allowed, true) + " (got " + quote(v) + ")";
  if (auto c = closest(v, allowed)) msg += "; did you mean " + quote(*c) + "?";
  return msg;
}

void note_allowed(TableEntry& e, std::string_view key) {
  if (std::find(e.allowed.begin(), e.allowed.end(), key) == e.allowed.end()) e.allowed.emplace_back(key);
}

const toml::node* lookup(TableEntry& e, std::string_view key) {
  note_allowed(e, key);
  const toml::node* n = e.node->get(key);
  if (n) e.used.insert(std::string(key));
  return n;
}

std::size_t child_entry(DocumentState& s, std::size_t parent_id, toml::table* node,
                        toml::table* resolved, std::string path) {
  (void)parent_id;
  if (auto it = s.index.find(node); it != s.index.end()) return it->second;
  TableEntry e;
  e.node = node;
  e.resolved = resolved;
  e.path = std::move(path);
  s.tables.push_back(std::move(e));
  s.index.emplace(node, s.tables.size() - 1);
  return s.tables.size() - 1;
}

/// Writes a value into a resolved table, remembering the order keys were first written.
template <class V>
void put(DocumentState& s, toml::table& t, std::string_view key, V&& value) {
  if (!t.contains(key)) s.resolved_order[&t].emplace_back(key);
  t.insert_or_assign(std::string(key), std::forward<V>(value));
}

toml::table* resolved_subtable(DocumentState& s, toml::table& parent, std::string_view key) {
  if (auto* t = parent.get_as<toml::table>(key)) return t;
  put(s, parent, key, toml::table{});
  return parent.get_as<toml::table>(key);
}

// ---------------------------------------------------------------- parsing helpers

[[noreturn]] void throw_syntax_error(const std::string& name, const toml::parse_error& err) {
  const auto& b = err.source().begin;
  throw Error(name + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
              ": TOML syntax error: " + std::string(err.description()));
}

toml::table parse_toml(std::string_view text, const std::string& name) {
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text, std::string_view(name));
  } catch (const toml::parse_error& err) {
    throw_syntax_error(name, err);
  }
#else
  auto res = toml::parse(text, std::string_view(name));
  if (!res) throw_syntax_error(name, res.error());
  return std::move(res).table();
#endif
}

std::optional<toml::table> try_parse_toml(std::string_view text) {
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text);
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
#else
  auto res = toml::parse(text);
  if (!res) return std::nullopt;
  return std::move(res).table();
#endif
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

struct KeyPart {
  std::string key;
  std::optional<std::size_t> index;
};

/// Parses "a.\"b c\".d[2].e" up to the '='; `pos` ends on the '=' (or the end).
std::vector<KeyPart> parse_key_path(std::string_view s, std::size_t& pos, const std::string& text) {
  auto bad = [&](const std::string& why) -> Error {
    return Error(text + ": " + why + "; write --set key=value, e.g. --set time.end=2.0 or "
                 "--set 'region[0].name=\"inlet\"'");
  };
  auto skip_ws = [&] {
    while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\t')) ++pos;
  };
  std::vector<KeyPart> parts;
  for (;;) {
    skip_ws();
    KeyPart part;
    if (pos < s.size() && s[pos] == '"') {
      ++pos;
      bool closed = false;
      while (pos < s.size()) {
        char c = s[pos++];
        if (c == '"') {
          closed = true;
          break;
        }
        if (c == '\\' && pos < s.size()) {
          char n = s[pos++];
          part.key += n == 'n' ? '\n' : n == 't' ? '\t' : n;
        } else {
          part.key += c;
        }
      }
      if (!closed) throw bad("unterminated quoted key");
    } else if (pos < s.size() && s[pos] == '\'') {
      ++pos;
      std::size_t end = s.find('\'', pos);
      if (end == std::string_view::npos) throw bad("unterminated quoted key");
      part.key = std::string(s.substr(pos, end - pos));
      pos = end + 1;
    } else {
      std::size_t start = pos;
      while (pos < s.size() && is_bare_key(s.substr(pos, 1))) ++pos;
      part.key = std::string(s.substr(start, pos - start));
      if (part.key.empty()) {
        if (pos >= s.size() || s[pos] == '=' || s[pos] == '.')
          throw bad(parts.empty() && (pos >= s.size() || s[pos] == '=') ? "the key is missing"
                                                                          : "a key name is missing before or after a '.'");
        throw bad(std::string("unexpected character '") + s[pos] + "' in the key (keys are made of "
                  "letters, digits, '_' and '-', or are \"quoted\")");
      }
    }
    skip_ws();
    if (pos < s.size() && s[pos] == '[') {
      ++pos;
      std::size_t start = pos;
      while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') ++pos;
      if (pos == start || pos >= s.size() || s[pos] != ']')
        throw bad("an index must be a non-negative integer in brackets, as in region[0]");
      std::size_t idx = 0;
      std::from_chars(s.data() + start, s.data() + pos, idx);
      part.index = idx;
      ++pos;
      skip_ws();
    }
    parts.push_back(std::move(part));
    if (pos < s.size() && s[pos] == '.') {
      ++pos;
      continue;
    }
    if (pos < s.size() && s[pos] != '=')
      throw bad(std::string("unexpected character '") + s[pos] + "' after the key");
    return parts;
  }
}

}  // namespace

// ==================================================================== Range

bool Range::contains(double v) const {
  if (min && (min_exclusive ? !(v > *min) : !(v >= *min))) return false;
  if (max && (max_exclusive ? !(v < *max) : !(v <= *max))) return false;
  return true;
}

std::string Range::describe() const {
  std::string out;
  if (min) out += (min_exclusive ? "> " : ">= ") + fmt_num(*min);
  if (max) {
    if (!out.empty()) out += " and ";
    out += (max_exclusive ? "< " : "<= ") + fmt_num(*max);
  }
  return out;
}

// ==================================================================== CaseDocument

CaseDocument::CaseDocument(std::shared_ptr<DocumentState> state) : state_(std::move(state)) {}
CaseDocument::CaseDocument(CaseDocument&&) noexcept = default;
CaseDocument& CaseDocument::operator=(CaseDocument&&) noexcept = default;
CaseDocument::~CaseDocument() = default;

CaseDocument CaseDocument::load(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw Error("case file '" + file.string() + "' does not exist; check the path (relative paths "
                "are taken from the current directory, " + std::filesystem::current_path(ec).string() + ")");
  if (std::filesystem::is_directory(file, ec))
    throw Error("'" + file.string() + "' is a directory; give the path of a .toml case file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error("cannot open case file '" + file.string() + "' for reading; check its permissions");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("error while reading case file '" + file.string() + "'");
  return from_string(ss.str(), file.string());
}

CaseDocument CaseDocument::from_string(std::string_view text, std::string source_name) {
  auto st = std::make_shared<DocumentState>();
  st->source_name = std::move(source_name);
  st->doc = parse_toml(text, st->source_name);
  TableEntry root;
  root.node = &st->doc;
  root.resolved = &st->resolved;
  st->tables.push_back(std::move(root));
  st->index.emplace(&st->doc, 0);
  return CaseDocument(std::move(st));
}

namespace {

void record_override(DocumentState& s, std::string path, const std::string& text) {
  s.overrides.push_back({std::move(path), text});
}

/// Sets parent[key] = value; a table merged onto a table replaces only the keys it names.
void assign_override(DocumentState& s, toml::table& parent, const std::string& key, toml::node&& value,
                     const std::string& full, const std::string& text) {
  toml::node* existing = parent.get(key);
  if (existing && existing->is_table() && value.is_table()) {
    auto& dst = *existing->as_table();
    for (auto&& [k, v] : *value.as_table())
      assign_override(s, dst, std::string(k.str()), std::move(v), join(full, k.str()), text);
    if (value.as_table()->empty()) record_override(s, full, text);
    return;
  }
  std::move(value).visit([&](auto&& v) { parent.insert_or_assign(key, std::move(v)); });
  record_override(s, full, text);
}

}  // namespace

void CaseDocument::apply_override(std::string_view assignment) {
  DocumentState& s = *state_;
  // Messages quote the assignment by its start: a 1 MB value is not repeated in every error.
  const std::string text = "--set " + excerpt(trim(assignment), 80);
  if (s.reading_started)
    throw Error(text + ": overrides must be applied before the case is read (internal error)");
  std::string_view a = trim(assignment);
  std::size_t pos = 0;
  std::vector<KeyPart> parts = parse_key_path(a, pos, text);
  if (pos >= a.size() || a[pos] != '=')
    throw Error(text + ": expected key=value, e.g. --set time.end=2.0");
  std::string_view value_text = trim(a.substr(pos + 1));

  // The value: a TOML value if it parses as one, else the text itself as a string.
  toml::table parsed;
  bool is_toml = false;
  if (!value_text.empty()) {
    if (auto t = try_parse_toml("v = " + std::string(value_text)); t && t->size() == 1 && t->contains("v")) {
      parsed = std::move(*t);
      is_toml = true;
    }
  }
  if (!is_toml) parsed.insert_or_assign("v", std::string(value_text));
  toml::node& value = *parsed.get("v");

  toml::table* cur = &s.doc;
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const KeyPart& part = parts[i];
    const bool last = i + 1 == parts.size();
    std::string full = join(path, part.key);
    if (last && !part.index) {
      assign_override(s, *cur, part.key, std::move(value), full, text);
      break;
    }
    toml::node* child = cur->get(part.key);
    if (!child) {
      if (part.index)
        throw Error(text + ": there is no array '" + full + "' to index; [[" + full +
                    "]] entries must exist in the case file to be overridden");
      cur->insert_or_assign(part.key, toml::table{});
      child = cur->get(part.key);
      record_override(s, full, text);
    }
    if (part.index) {
      auto* arr = child->as_array();
      if (!arr) throw Error(text + ": '" + full + "' is " + describe_node(*child) + ", not an array, so it cannot be indexed");
      if (*part.index >= arr->size())
        throw Error(text + ": index " + std::to_string(*part.index) + " is out of range: '" + full + "' has " +
                    std::to_string(arr->size()) + " entries" +
                    (arr->empty() ? "" : ", numbered 0 to " + std::to_string(arr->size() - 1)));
      full += "[" + std::to_string(*part.index) + "]";
      toml::node* element = arr->get(*part.index);
      if (last) {
        if (element->is_table() && value.is_table()) {
          for (auto&& [k, v] : *value.as_table())
            assign_override(s, *element->as_table(), std::string(k.str()), std::move(v), join(full, k.str()), text);
        } else {
          auto where = arr->cbegin() + static_cast<std::ptrdiff_t>(*part.index);
          std::move(value).visit([&](auto&& v) { arr->replace(where, std::move(v)); });
        }
        record_override(s, full, text);
        break;
      }
      child = element;
    }
    auto* t = child->as_table();
    if (!t)
      throw Error(text + ": cannot set a key inside '" + full + "', which is " + describe_node(*child) +
                  ", not a table");
    cur = t;
    path = full;
  }
  std::string note = text;
  std::replace(note.begin(), note.end(), '\n', ' ');
  s.override_texts.push_back(note);
}

void CaseDocument::apply_overrides(const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) apply_override(a);
}

Table CaseDocument::root() {
  state_->reading_started = true;
  return Table(state_, 0);
}

const std::string& CaseDocument::source_name() const { return state_->source_name; }

namespace {

struct Problem {
  int group;  // 0: in the file, 1: from --set or without position
  std::uint32_t line, column;
  std::string text;
};

void collect_unused(const DocumentState& s, const toml::table& t, const std::string& path,
                    std::vector<Problem>& out) {
  const TableEntry* e = nullptr;
  if (auto it = s.index.find(&t); it != s.index.end()) e = &s.tables[it->second];
  static const std::vector<std::string> none;
  const std::vector<std::string>& allowed = e ? e->allowed : none;
  for (auto&& [k, v] : t) {
    const std::string full = join(path, k.str());
    if (e && e->used.count(k.str())) {
      if (const auto* sub = v.as_table()) {
        collect_unused(s, *sub, full, out);
      } else if (const auto* arr = v.as_array()) {
        for (std::size_t i = 0; i < arr->size(); ++i)
          if (const auto* el = arr->get(i)->as_table())
            collect_unused(s, *el, full + "[" + std::to_string(i) + "]", out);
      }
      continue;
    }
    Problem p{1, 0, 0, {}};
    std::string where;
    if (const auto* o = find_override(s, full)) {
      where = o->text;
    } else {
      const toml::source_region& r = has_line(k.source()) ? k.source() : v.source();
      if (has_line(r)) {
        where = loc(s, r);
        p = {0, r.begin.line, r.begin.column, {}};
      } else {
        where = s.source_name;
      }
    }
    std::string what;
    if (v.is_table())
      what = "unknown table [" + full + "]";
    else if (v.is_array_of_tables())
      what = "unknown table array [[" + full + "]]";
    else
      what = "unknown key '" + full + "'";
    std::string msg = where + ": " + what + " (misspelt, or not used with these settings); ";
    if (allowed.empty())
      msg += path.empty() ? "no top-level keys are read" : "no keys are read in " + label(path);
    else
      msg += (path.empty() ? "allowed top-level keys: " : "allowed keys in " + label(path) + ": ") +
             join_list(allowed, false);
    if (auto c = closest(k.str(), allowed)) msg += "; did you mean '" + *c + "'?";
    p.text = std::move(msg);
    out.push_back(std::move(p));
  }
}

}  // namespace

void CaseDocument::check_all_used() const {
  std::vector<Problem> problems;
  collect_unused(*state_, state_->doc, "", problems);
  if (problems.empty()) return;
  std::stable_sort(problems.begin(), problems.end(), [](const Problem& a, const Problem& b) {
    return std::tie(a.group, a.line, a.column) < std::tie(b.group, b.line, b.column);
  });
  std::string msg;
  for (const auto& p : problems) {
    if (!msg.empty()) msg += '\n';
    msg += p.text;
  }
  throw Error(msg);
}

namespace {

bool is_nonempty_table_array(const toml::node& n) {
  const auto* a = n.as_array();
  return a && !a->empty() && a->is_array_of_tables();
}

/// Keys of a resolved table in the order they were written (then any others, sorted).
std::vector<std::string> ordered_keys(const DocumentState& s, const toml::table& t) {
  std::vector<std::string> keys;
  if (auto it = s.resolved_order.find(&t); it != s.resolved_order.end())
    for (const auto& k : it->second)
      if (t.contains(k) && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  for (auto&& [k, v] : t)
    if (std::find(keys.begin(), keys.end(), k.str()) == keys.end()) keys.emplace_back(k.str());
  return keys;
}

/// A TOML value in a readable, exactly round-tripping form (shortest float representation).
std::string toml_value_text(const toml::node& v) {
  if (const auto* f = v.as_floating_point()) {
    std::string t = fmt_num(f->get());
    if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // "2" -> "2.0"; nan/inf as is
    return t;
  }
  if (const auto* i = v.as_integer()) return std::to_string(i->get());
  if (const auto* b = v.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* str = v.as_string()) return quote(str->get(), std::string::npos);
  if (const auto* a = v.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + toml_value_text(*a->get(i));
    return out + "]";
  }
  std::ostringstream os;
  os << toml::toml_formatter{v};
  return os.str();
}

void print_resolved(std::ostream& os, const DocumentState& s, const toml::table& t, const std::string& path) {
  const auto keys = ordered_keys(s, t);
  for (const auto& k : keys) {
    const toml::node& v = *t.get(k);
    if (v.is_table() || is_nonempty_table_array(v)) continue;
    os << key_display(k) << " = " << toml_value_text(v) << "\n";
  }
  for (const auto& k : keys) {
    const toml::node& v = *t.get(k);
    const std::string sub = join(path, k);
    if (const auto* tab = v.as_table()) {
      // A table holding only sub-tables needs no header of its own.
      const bool only_subtables =
          !tab->empty() && std::all_of(tab->begin(), tab->end(), [](auto&& kv) {
            return kv.second.is_table() || is_nonempty_table_array(kv.second);
          });
      if (!only_subtables) os << "\n[" << sub << "]\n";
      print_resolved(os, s, *tab, sub);
    } else if (is_nonempty_table_array(v)) {
      for (const auto& el : *v.as_array()) {
        os << "\n[[" << sub << "]]\n";
        print_resolved(os, s, *el.as_table(), sub);
      }
    }
  }
}

}  // namespace

std::string CaseDocument::resolved_toml() const {
  std::ostringstream os;
  os << "# Parameters used by this run, with defaults filled in.\n";
  os << "# Case file: " << state_->source_name << "\n";
  for (const auto& o : state_->override_texts) os << "# Override: " << o << "\n";
  os << "\n";
  print_resolved(os, *state_, state_->resolved, "");
  return os.str();
}

void CaseDocument::write_resolved(const std::filesystem::path& file) const {
  const std::string text = resolved_toml();
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write the resolved parameters to '" + file.string() + "'; check that the folder exists and is writable");
  out << text;
  out.close();
  if (!out) throw Error("error while writing the resolved parameters to '" + file.string() + "'");
}

// ==================================================================== Table

std::string Table::path() const { return state_->tables[id_].path; }

bool Table::has(std::string_view key) const {
  TableEntry& e = state_->tables[id_];
  note_allowed(e, key);
  return e.node->contains(key);
}

bool Table::is_string(std::string_view key) const {
  TableEntry& e = state_->tables[id_];
  note_allowed(e, key);
  const toml::node* n = e.node->get(key);
  return n && n->is_string();
}

bool Table::is_table(std::string_view key) const {
  TableEntry& e = state_->tables[id_];
  note_allowed(e, key);
  const toml::node* n = e.node->get(key);
  return n && n->is_table();
}

void Table::fail(std::string_view key, std::string_view message) const {
  const DocumentState& s = *state_;
  const TableEntry& e = s.tables[id_];
  if (!key.empty() && e.node->contains(key)) key_error(key_loc(s, e, key), join(e.path, key), std::string(message));
  if (!key.empty() && find_override(s, join(e.path, key)))
    key_error(find_override(s, join(e.path, key))->text, join(e.path, key), std::string(message));
  throw Error(table_loc(s, e) + ": " + label(e.path) + ": " + std::string(message));
}

std::string Table::where(std::string_view key) const {
  try {
    fail(key, "");
  } catch (const Error& e) {
    std::string w = e.what();
    if (w.size() >= 2 && w.compare(w.size() - 2, 2, ": ") == 0) w.resize(w.size() - 2);
    return w;
  }
  return {};
}

double Table::real(std::string_view key, std::optional<double> default_value, Range range) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  double v = 0;
  if (!n) {
    if (!default_value) missing_key(s, e, key, with_range("a number", range));
    v = *default_value;
  } else {
    auto num = as_number(*n);
    if (!num) type_error(s, e, key, *n, "a number");
    v = *num;
    if (auto err = check_number(v, range); !err.empty()) key_error(key_loc(s, e, key), join(e.path, key), err);
  }
  put(s, *e.resolved, key, v);
  return v;
}

std::int64_t Table::integer(std::string_view key, std::optional<std::int64_t> default_value, Range range) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  std::int64_t v = 0;
  if (!n) {
    if (!default_value) missing_key(s, e, key, with_range("an integer", range));
    v = *default_value;
  } else {
    auto num = as_int(*n);
    if (!num) type_error(s, e, key, *n, "an integer");
    v = *num;
    if (!range.contains(static_cast<double>(v)))
      key_error(key_loc(s, e, key), join(e.path, key),
                "must be " + range.describe() + " (got " + std::to_string(v) + ")");
  }
  put(s, *e.resolved, key, v);
  return v;
}

bool Table::boolean(std::string_view key, std::optional<bool> default_value) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  bool v = false;
  if (!n) {
    if (!default_value) missing_key(s, e, key, "true or false");
    v = *default_value;
  } else {
    const auto* b = n->as_boolean();
    if (!b) type_error(s, e, key, *n, "true or false");
    v = b->get();
  }
  put(s, *e.resolved, key, v);
  return v;
}

std::string Table::string(std::string_view key, std::optional<std::string> default_value) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  std::string v;
  if (!n) {
    if (!default_value) missing_key(s, e, key, "a string in quotes");
    v = std::move(*default_value);
  } else {
    const auto* str = n->as_string();
    if (!str) type_error(s, e, key, *n, "a string in quotes");
    v = str->get();
  }
  put(s, *e.resolved, key, v);
  return v;
}

std::string Table::choice(std::string_view key, const std::vector<std::string>& allowed,
                          std::optional<std::string> default_value) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  std::string v;
  if (!n) {
    if (!default_value) missing_key(s, e, key, "one of " + join_list(allowed, true));
    v = std::move(*default_value);
  } else {
    const auto* str = n->as_string();
    if (!str) type_error(s, e, key, *n, "one of " + join_list(allowed, true));
    v = str->get();
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end())
      key_error(key_loc(s, e, key), join(e.path, key), not_allowed(v, allowed));
  }
  put(s, *e.resolved, key, v);
  return v;
}

std::vector<double> Table::reals(std::string_view key, std::optional<std::size_t> exact_size,
                                 std::optional<std::vector<double>> default_value, Range range) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  std::string what = exact_size ? "an array of " + std::to_string(*exact_size) + " numbers" : "an array of numbers";
  what = with_range(what, range);
  std::vector<double> v;
  if (!n) {
    if (!default_value) missing_key(s, e, key, what + ", e.g. [1.0, 2.0]");
    v = std::move(*default_value);
  } else {
    const auto* arr = n->as_array();
    if (!arr) type_error(s, e, key, *n, what);
    if (exact_size && arr->size() != *exact_size)
      key_error(key_loc(s, e, key), join(e.path, key),
                "expected " + what + ", got " + describe_node(*n));
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& el = *arr->get(i);
      auto num = as_number(el);
      if (!num)
        key_error(element_loc(s, e, key, el), join(e.path, key),
                  "element " + std::to_string(i) + " (counting from 0): expected a number, got " + describe_node(el));
      if (auto err = check_number(*num, range); !err.empty())
        key_error(element_loc(s, e, key, el), join(e.path, key),
                  "element " + std::to_string(i) + " (counting from 0) " + err);
      v.push_back(*num);
    }
  }
  toml::array out;
  for (double d : v) out.push_back(d);
  put(s, *e.resolved, key, std::move(out));
  return v;
}

std::vector<std::string> Table::strings(std::string_view key, std::optional<std::vector<std::string>> default_value,
                                        const std::vector<std::string>& allowed) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  std::string what = "an array of strings";
  if (!allowed.empty()) what += " from " + join_list(allowed, true);
  std::vector<std::string> v;
  if (!n) {
    if (!default_value) missing_key(s, e, key, what + ", e.g. [\"a\", \"b\"]");
    v = std::move(*default_value);
  } else {
    const auto* arr = n->as_array();
    if (!arr) type_error(s, e, key, *n, what);
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::node& el = *arr->get(i);
      const auto* str = el.as_string();
      if (!str)
        key_error(element_loc(s, e, key, el), join(e.path, key),
                  "element " + std::to_string(i) + " (counting from 0): expected a string in quotes, got " +
                      describe_node(el));
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), str->get()) == allowed.end())
        key_error(element_loc(s, e, key, el), join(e.path, key),
                  "element " + std::to_string(i) + " (counting from 0) " + not_allowed(str->get(), allowed));
      v.push_back(str->get());
    }
  }
  toml::array out;
  for (const auto& str : v) out.push_back(str);
  put(s, *e.resolved, key, std::move(out));
  return v;
}

std::optional<std::string> Table::unknown_key_like(std::string_view key) const {
  return misspelling_of(state_->tables[id_], key, false);
}

std::optional<std::string> Table::unknown_table_like(std::string_view key) const {
  return misspelling_of(state_->tables[id_], key, true);
}

std::optional<Table> Table::optional_table(std::string_view key) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  if (!n) return std::nullopt;
  auto* t = const_cast<toml::node*>(n)->as_table();
  if (!t) type_error(s, e, key, *n, "a table");
  toml::table* res = resolved_subtable(s, *e.resolved, key);
  std::size_t id = child_entry(s, id_, t, res, join(e.path, key));
  return Table(state_, id);
}

Table Table::table_or_empty(std::string_view key) {
  TableEntry& e = state_->tables[id_];
  if (!lookup(e, key)) e.node->insert(key, toml::table{});
  return *optional_table(key);
}

Table Table::table(std::string_view key) {
  if (auto t = optional_table(key)) return *t;
  const DocumentState& s = *state_;
  const TableEntry& e = s.tables[id_];
  const std::string full = join(e.path, key);
  const std::string header = without_indices(full);
  if (auto typo = misspelling_of(e, key, true))
    throw Error(table_where(s, e) + ": missing required table [" + full + "]; the unknown table '" + *typo +
                " is probably meant: did you mean [" + header + "]?");
  throw Error(table_where(s, e) + ": missing required table [" + full + "]; add a [" + header + "] section" +
              (header != full ? " below the [[...]] entry it belongs to" : " to the case file"));
}

std::vector<Table> Table::array_of_tables(std::string_view key) {
  DocumentState& s = *state_;
  TableEntry& e = s.tables[id_];
  const toml::node* n = lookup(e, key);
  std::vector<Table> result;
  if (!n) return result;
  auto* arr = const_cast<toml::node*>(n)->as_array();
  if (!arr) type_error(s, e, key, *n, "an array of tables ([[" + join(e.path, key) + "]] sections)");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::node& el = *arr->get(i);
    if (!el.is_table())
      key_error(element_loc(s, e, key, el), join(e.path, key),
                "element " + std::to_string(i) + " (counting from 0): expected a table, got " + describe_node(el));
  }
  toml::array* res = e.resolved->get_as<toml::array>(key);
  if (!res || res->size() != arr->size() || !res->is_array_of_tables()) {
    if (res)
      for (auto& el : *res)
        if (auto* t = el.as_table()) s.resolved_order.erase(t);
    toml::array fresh;
    for (std::size_t i = 0; i < arr->size(); ++i) fresh.push_back(toml::table{});
    put(s, *e.resolved, key, std::move(fresh));
    res = e.resolved->get_as<toml::array>(key);
  }
  const std::string base = join(e.path, key);
  for (std::size_t i = 0; i < arr->size(); ++i) {
    std::size_t id = child_entry(s, id_, arr->get(i)->as_table(), res->get(i)->as_table(),
                                 base + "[" + std::to_string(i) + "]");
    result.push_back(Table(state_, id));
  }
  return result;
}

std::vector<std::string> Table::subtable_names() {
  TableEntry& e = state_->tables[id_];
  struct Item {
    std::string name;
    int group;
    std::uint32_t line, column;
  };
  std::vector<Item> items;
  for (auto&& [k, v] : *e.node) {
    if (!v.is_table()) continue;
    const toml::source_region& r = has_line(k.source()) ? k.source() : v.source();
    items.push_back({std::string(k.str()), has_line(r) ? 0 : 1, r.begin.line, r.begin.column});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return std::tie(a.group, a.line, a.column) < std::tie(b.group, b.line, b.column);
  });
  std::vector<std::string> names;
  for (auto& it : items) {
    note_allowed(e, it.name);
    e.used.insert(it.name);
    names.push_back(std::move(it.name));
  }
  return names;
}

}  // namespace sphase::io
