// VTK XML PolyData (.vtp, appended raw binary) and .pvd collection files; see vtk_writer.hpp.
//
// Appended layout: after the XML header comes `<AppendedData encoding="raw">_` followed by one
// block per DataArray, each an UInt64 byte count and then the raw little-endian values. Every
// DataArray's `offset` attribute is the position of its block counted from just after the `_`.
#include "sphase/io/vtk_writer.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>

#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"
#include "sphase/io/atomic_file.hpp"

namespace sphase::io {

static_assert(std::endian::native == std::endian::little,
              "the VTK writer emits host byte order and declares it LittleEndian");

namespace {

std::string format_full_precision(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::size_t value_size(VtkType type) {
  switch (type) {
    case VtkType::Float64: return 8;
    case VtkType::Int32: return 4;
    case VtkType::Int64: return 8;
  }
  return 0;
}

const char* vtk_type_name(VtkType type) {
  switch (type) {
    case VtkType::Float64: return "Float64";
    case VtkType::Int32: return "Int32";
    case VtkType::Int64: return "Int64";
  }
  return "?";
}

/// One appended block: its byte count is known up front, its bytes are streamed on demand.
struct AppendedBlock {
  std::uint64_t bytes;
  std::function<void(std::ostream&)> write_payload;
};

/// Streams `tuples` tuples of `in_components` values (each `value_bytes` wide) from `data`,
/// zero-padding every tuple to `out_components`. Works in chunks to keep memory flat.
void write_padded(std::ostream& out, const void* data, std::size_t tuples, std::size_t value_bytes,
                  std::size_t in_components, std::size_t out_components) {
  const auto* source = static_cast<const char*>(data);
  const std::size_t in_tuple = value_bytes * in_components;
  if (in_components == out_components) {
    out.write(source, static_cast<std::streamsize>(tuples * in_tuple));
    return;
  }
  const std::size_t out_tuple = value_bytes * out_components;
  constexpr std::size_t chunk_tuples = 4096;
  std::vector<char> buffer(chunk_tuples * out_tuple, 0);
  for (std::size_t first = 0; first < tuples; first += chunk_tuples) {
    const std::size_t count = std::min(chunk_tuples, tuples - first);
    for (std::size_t i = 0; i < count; ++i) {
      std::memcpy(buffer.data() + i * out_tuple, source + (first + i) * in_tuple, in_tuple);
    }  // padding bytes stay zero: buffer was zero-filled and only the leading part is overwritten
    out.write(buffer.data(), static_cast<std::streamsize>(count * out_tuple));
  }
}

/// Streams the Int64 sequence start, start + 1, ..., start + count - 1 (vertex connectivity and
/// offsets are both such ranges).
void write_int64_range(std::ostream& out, std::int64_t start, std::size_t count) {
  constexpr std::size_t chunk = 4096;
  std::vector<std::int64_t> buffer(chunk);
  for (std::size_t first = 0; first < count; first += chunk) {
    const std::size_t m = std::min(chunk, count - first);
    for (std::size_t i = 0; i < m; ++i) buffer[i] = start + static_cast<std::int64_t>(first + i);
    out.write(reinterpret_cast<const char*>(buffer.data()),
              static_cast<std::streamsize>(m * sizeof(std::int64_t)));
  }
}

/// Collects DataArray XML elements and their appended blocks, assigning offsets in order.
class AppendedLayout {
 public:
  std::string data_array(const std::string& name, const char* type, int components,
                         AppendedBlock block, const std::string& extra_attributes = "") {
    std::ostringstream xml;
    xml << "<DataArray type=\"" << type << "\" Name=\"" << xml_escape(name) << "\"";
    if (components > 0) xml << " NumberOfComponents=\"" << components << "\"";
    xml << extra_attributes << " format=\"appended\" offset=\"" << next_offset_ << "\"/>";
    next_offset_ += sizeof(std::uint64_t) + block.bytes;
    blocks_.push_back(std::move(block));
    return xml.str();
  }

  void write_blocks(std::ostream& out) const {
    for (const AppendedBlock& block : blocks_) {
      const std::uint64_t header = block.bytes;
      out.write(reinterpret_cast<const char*>(&header), sizeof header);
      block.write_payload(out);
    }
  }

 private:
  std::uint64_t next_offset_ = 0;
  std::vector<AppendedBlock> blocks_;
};

// --- minimal reader for the .pvd files this module writes -----------------------------------

std::string xml_unescape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '&') {
      out += text[i];
      continue;
    }
    const std::size_t end = text.find(';', i);
    SPHASE_REQUIRE(end != std::string_view::npos, "unterminated XML entity in '" << text << "'");
    const std::string_view entity = text.substr(i + 1, end - i - 1);
    if (entity == "amp") out += '&';
    else if (entity == "lt") out += '<';
    else if (entity == "gt") out += '>';
    else if (entity == "quot") out += '"';
    else if (entity == "apos") out += '\'';
    else SPHASE_REQUIRE(false, "unsupported XML entity '&" << entity << ";'");
    i = end;
  }
  return out;
}

/// Value of attribute `name` inside the element text `element` (e.g. `<DataSet a="1" .../>`).
std::optional<std::string> attribute(std::string_view element, std::string_view name) {
  std::size_t pos = 0;
  while ((pos = element.find(name, pos)) != std::string_view::npos) {
    const bool starts_word = pos > 0 && std::isspace(static_cast<unsigned char>(element[pos - 1]));
    std::size_t after = pos + name.size();
    while (after < element.size() && std::isspace(static_cast<unsigned char>(element[after]))) ++after;
    if (starts_word && after < element.size() && element[after] == '=') {
      ++after;
      while (after < element.size() && std::isspace(static_cast<unsigned char>(element[after]))) ++after;
      if (after < element.size() && (element[after] == '"' || element[after] == '\'')) {
        const char quote = element[after];
        const std::size_t close = element.find(quote, after + 1);
        if (close == std::string_view::npos) return std::nullopt;
        return xml_unescape(element.substr(after + 1, close - after - 1));
      }
    }
    pos += name.size();
  }
  return std::nullopt;
}

double parse_double(const std::string& text, const std::filesystem::path& file) {
  double value = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  SPHASE_REQUIRE(ec == std::errc() && ptr == end,
                 "'" << file.string() << "': cannot parse time value '" << excerpt(text, 40) << "'");
  return value;
}

}  // namespace

void write_vtp(const std::filesystem::path& file, const double* points, int dim, std::size_t n,
               const std::vector<VtkArray>& arrays, double time) {
  SPHASE_REQUIRE(dim == 2 || dim == 3,
                 "write_vtp '" << file.string() << "': dim must be 2 or 3, got " << dim);
  SPHASE_REQUIRE(n == 0 || points != nullptr, "write_vtp '" << file.string() << "': null points");
  std::set<std::string> seen_names;
  for (const VtkArray& array : arrays) {
    SPHASE_REQUIRE(!array.name.empty(), "write_vtp '" << file.string() << "': array without a name");
    SPHASE_REQUIRE(seen_names.insert(array.name).second,
                   "write_vtp '" << file.string() << "': duplicate array name '" << array.name << "'");
    SPHASE_REQUIRE(array.components >= 1 && array.components <= 3,
                   "write_vtp '" << file.string() << "': array '" << array.name
                                 << "' has " << array.components << " components (1, 2 or 3 allowed)");
    SPHASE_REQUIRE(value_size(array.type) != 0,
                   "write_vtp '" << file.string() << "': array '" << array.name << "' has an invalid type");
    SPHASE_REQUIRE(n == 0 || array.data != nullptr,
                   "write_vtp '" << file.string() << "': array '" << array.name << "' has null data");
  }

  AppendedLayout layout;
  const auto count = static_cast<std::uint64_t>(n);

  const double time_value = time;
  const std::string time_xml = layout.data_array(
      "TimeValue", "Float64", 0,
      {sizeof(double),
       [time_value](std::ostream& out) {
         out.write(reinterpret_cast<const char*>(&time_value), sizeof time_value);
       }},
      " NumberOfTuples=\"1\"");

  std::vector<std::string> point_data_xml;
  for (const VtkArray& array : arrays) {
    const std::size_t bytes_per_value = value_size(array.type);
    const std::size_t in_components = static_cast<std::size_t>(array.components);
    const std::size_t out_components = array.components == 2 ? 3 : in_components;
    point_data_xml.push_back(layout.data_array(
        array.name, vtk_type_name(array.type), static_cast<int>(out_components),
        {count * out_components * bytes_per_value,
         [&array, n, bytes_per_value, in_components, out_components](std::ostream& out) {
           write_padded(out, array.data, n, bytes_per_value, in_components, out_components);
         }}));
  }

  const std::string points_xml = layout.data_array(
      "Points", "Float64", 3,
      {count * 3 * sizeof(double),
       [points, n, dim](std::ostream& out) {
         write_padded(out, points, n, sizeof(double), static_cast<std::size_t>(dim), 3);
       }});
  const std::string connectivity_xml = layout.data_array(
      "connectivity", "Int64", 0,
      {count * sizeof(std::int64_t), [n](std::ostream& out) { write_int64_range(out, 0, n); }});
  const std::string offsets_xml = layout.data_array(
      "offsets", "Int64", 0,
      {count * sizeof(std::int64_t), [n](std::ostream& out) { write_int64_range(out, 1, n); }});

  write_file_atomic(file, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
        << "  <PolyData>\n"
        << "    <FieldData>\n"
        << "      " << time_xml << "\n"
        << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <PointData>\n";
    for (const std::string& xml : point_data_xml) out << "        " << xml << "\n";
    out << "      </PointData>\n"
        << "      <Points>\n"
        << "        " << points_xml << "\n"
        << "      </Points>\n"
        << "      <Verts>\n"
        << "        " << connectivity_xml << "\n"
        << "        " << offsets_xml << "\n"
        << "      </Verts>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "  <AppendedData encoding=\"raw\">\n"
        << "   _";
    layout.write_blocks(out);
    out << "\n  </AppendedData>\n"
        << "</VTKFile>\n";
  });
}

// --- PvdSeries -----------------------------------------------------------------------------

PvdSeries::PvdSeries(std::filesystem::path pvd_file) : pvd_file_(std::move(pvd_file)) {
  SPHASE_REQUIRE(!pvd_file_.empty(), "PvdSeries: empty file name");
}

void PvdSeries::add(double time, const std::string& vtp_relative_path) {
  SPHASE_REQUIRE(!vtp_relative_path.empty(), "PvdSeries '" << pvd_file_.string() << "': empty data set path");
  std::erase_if(entries_, [&](const auto& entry) { return entry.second == vtp_relative_path; });
  entries_.emplace_back(time, vtp_relative_path);
  rewrite();
}

void PvdSeries::truncate_after(double time) {
  std::erase_if(entries_, [time](const auto& entry) { return entry.first > time; });
  rewrite();
}

PvdSeries PvdSeries::load(std::filesystem::path pvd_file) {
  std::ifstream in(pvd_file, std::ios::binary);
  SPHASE_REQUIRE(in.is_open(), "cannot open PVD file '" << pvd_file.string() << "'");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  SPHASE_REQUIRE(text.find("<Collection") != std::string::npos,
                 "'" << pvd_file.string() << "' is not a VTK collection (.pvd) file");

  PvdSeries series(pvd_file);
  std::size_t pos = 0;
  while ((pos = text.find("<DataSet", pos)) != std::string::npos) {
    const std::size_t close = text.find('>', pos);
    SPHASE_REQUIRE(close != std::string::npos, "'" << pvd_file.string() << "': unterminated <DataSet>");
    const std::string_view element(text.data() + pos, close - pos + 1);
    const auto timestep = attribute(element, "timestep");
    const auto file = attribute(element, "file");
    SPHASE_REQUIRE(timestep && file, "'" << pvd_file.string()
                                         << "': <DataSet> without timestep or file attribute");
    series.entries_.emplace_back(parse_double(*timestep, pvd_file), *file);
    pos = close + 1;
  }
  return series;
}

void PvdSeries::rewrite() const {
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const auto& [time, path] : entries_) {
    xml << "    <DataSet timestep=\"" << format_full_precision(time) << "\" group=\"\" part=\"0\" file=\""
        << xml_escape(path) << "\"/>\n";
  }
  xml << "  </Collection>\n"
      << "</VTKFile>\n";
  write_file_atomic(pvd_file_, xml.str());
}

}  // namespace sphase::io
