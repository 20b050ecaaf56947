// HDF5 checkpoint files (serial C API); see checkpoint.hpp.
#include "sphase/io/checkpoint.hpp"

#include <hdf5.h>
#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

namespace sphase::io {

namespace {

constexpr const char* kFormat = "sphase checkpoint";

/// Turns off HDF5's own printing of its error stack while alive: failures become sphase::Error.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// Owns one HDF5 identifier.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

hid_t memory_type(detail::Element e) {
  switch (e) {
    case detail::Element::Int32: return H5T_NATIVE_INT32;
    case detail::Element::Int64: return H5T_NATIVE_INT64;
    case detail::Element::Float64: break;
  }
  return H5T_NATIVE_DOUBLE;
}

hid_t file_type(detail::Element e) {
  switch (e) {
    case detail::Element::Int32: return H5T_STD_I32LE;
    case detail::Element::Int64: return H5T_STD_I64LE;
    case detail::Element::Float64: break;
  }
  return H5T_IEEE_F64LE;
}

const char* element_name(detail::Element e) {
  switch (e) {
    case detail::Element::Int32: return "32-bit integer";
    case detail::Element::Int64: return "64-bit integer";
    case detail::Element::Float64: break;
  }
  return "64-bit float";
}

// ---------------------------------------------------------------- writing

class Writer {
 public:
  Writer(std::filesystem::path target, std::filesystem::path tmp) : target_(std::move(target)), tmp_(std::move(tmp)) {}

  void require(bool ok, const std::string& what) const {
    // HDF5 keeps the reason of a failed write(2) only in errno ("No space left on device").
    if (!ok)
      throw Error("cannot write checkpoint '" + target_.string() + "' (" + what + ")" +
                  (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
  }

  void attribute(hid_t loc, const char* name, hid_t ftype, hid_t mtype, const void* value) const {
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    require(space.ok(), "dataspace");
    Handle a(H5Acreate2(loc, name, ftype, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    require(a.ok() && H5Awrite(a.get(), mtype, value) >= 0, std::string("attribute '") + name + "'");
  }
  void attribute(hid_t loc, const char* name, double v) const {
    attribute(loc, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v);
  }
  void attribute(hid_t loc, const char* name, long v) const {
    const std::int64_t x = v;
    attribute(loc, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &x);
  }
  void attribute(hid_t loc, const char* name, const std::string& v) const {
    Handle t(string_type(v), H5Tclose);
    attribute(loc, name, t.get(), t.get(), v.c_str());
  }

  void string_dataset(hid_t loc, const char* name, const std::string& v) const {
    Handle t(string_type(v), H5Tclose);
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    require(space.ok(), "dataspace");
    Handle d(H5Dcreate2(loc, name, t.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    require(d.ok() && H5Dwrite(d.get(), t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.c_str()) >= 0,
            std::string("dataset '") + name + "'");
  }

  void array(hid_t loc, const detail::ArrayRef& a) const {
    const hsize_t dims[2] = {static_cast<hsize_t>(a.count), static_cast<hsize_t>(a.components)};
    Handle space(H5Screate_simple(a.components == 1 ? 1 : 2, dims, nullptr), H5Sclose);
    require(space.ok(), "dataspace");
    const std::string where = a.group + "/" + a.name;
    Handle d(H5Dcreate2(loc, a.name.c_str(), file_type(a.type), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
    require(d.ok(), "dataset '" + where + "'");
    if (a.count > 0)
      require(H5Dwrite(d.get(), memory_type(a.type), H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data) >= 0,
              "dataset '" + where + "'");
  }

 private:
  hid_t string_type(const std::string& v) const {
    const hid_t t = H5Tcopy(H5T_C_S1);
    require(t >= 0 && H5Tset_size(t, v.size() + 1) >= 0 && H5Tset_strpad(t, H5T_STR_NULLTERM) >= 0, "string type");
    return t;
  }

  std::filesystem::path target_, tmp_;
};

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ignored;
  std::filesystem::remove(p, ignored);
}

/// A full disk or a file-size limit is reported before HDF5 writes anything: a write that
/// fails inside the library can leave it with a half-written file it tries to flush again at
/// exit.
void check_room_for(const std::filesystem::path& file, const std::vector<detail::ArrayRef>& arrays,
                    std::size_t text_bytes) {
  double bytes = 16384 + static_cast<double>(text_bytes);  // attributes, object headers
  for (const auto& a : arrays)
    bytes += static_cast<double>(a.count) * a.components * (a.type == detail::Element::Int32 ? 4 : 8);
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  struct statvfs vfs {};
  if (::statvfs(dir.c_str(), &vfs) == 0) {
    const double free_bytes = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
    if (free_bytes < bytes)
      throw Error("cannot write checkpoint '" + file.string() + "': " + std::strerror(ENOSPC) + " (it needs about " +
                  std::to_string(static_cast<long long>(bytes / 1e6) + 1) + " MB, " +
                  std::to_string(static_cast<long long>(free_bytes / 1e6)) + " MB are free)");
  }
  rlimit rl{};
  if (::getrlimit(RLIMIT_FSIZE, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY && static_cast<double>(rl.rlim_cur) < bytes)
    throw Error("cannot write checkpoint '" + file.string() + "': " + std::strerror(EFBIG) + " (it needs about " +
                std::to_string(static_cast<long long>(bytes)) + " bytes, the file size limit is " +
                std::to_string(static_cast<long long>(rl.rlim_cur)) + ")");
}

}  // namespace

namespace detail {

void write_checkpoint_file(const std::filesystem::path& file, const std::filesystem::path& previous,
                           const CheckpointInfo& info, const Scalars& sc, const std::vector<ArrayRef>& arrays) {
  SPHASE_REQUIRE(file.has_filename(), "checkpoint: '" << file.string() << "' is not a file name");
  if (!file.parent_path().empty()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    SPHASE_REQUIRE(!ec, "cannot create directory '" << file.parent_path().string() << "' for checkpoint '"
                                                    << file.string() << "': " << ec.message());
  }
  std::filesystem::path tmp = file;
  tmp += ".tmp." + std::to_string(static_cast<long long>(::getpid()));
  check_room_for(file, arrays, info.parameters.size());
  const QuietHdf5 quiet;
  const Writer w(file, tmp);
  errno = 0;
  try {
    {
      // STRONG: closing the file closes whatever a failed write left open in it, so that a
      // failure leaves nothing for the library to flush again when the program exits.
      Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
      w.require(fapl.ok() && H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) >= 0, "file access properties");
      Handle f(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
      w.require(f.ok(), "cannot create the file");
      const hid_t root = f.get();
      w.attribute(root, "format", std::string(kFormat));
      w.attribute(root, "version", static_cast<long>(info.version));
      w.attribute(root, "dimension", static_cast<long>(info.dim));
      w.attribute(root, "kernel", info.kernel);
      w.attribute(root, "time", sc.time);
      w.attribute(root, "dt", sc.dt);
      w.attribute(root, "dt_initial", sc.dt_initial);
      w.attribute(root, "step", sc.steps);
      w.attribute(root, "list_builds", sc.list_builds);
      w.attribute(root, "step_limit", sc.step_limit);
      w.attribute(root, "next_output_index", info.next_output_index);
      w.attribute(root, "threads", static_cast<long>(info.threads));
      w.attribute(root, "next_fluid_id", static_cast<long>(sc.next_fluid_id));
      w.attribute(root, "heat_in", sc.heat_in);
      for (int k = 0; k < BoilingTally::size; ++k) w.attribute(root, BoilingTally::names[k], sc.boiling.v[static_cast<std::size_t>(k)]);
      w.string_dataset(root, "parameters", info.parameters);
      for (const char* group : {"fluid", "walls"}) {
        Handle g(H5Gcreate2(root, group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        w.require(g.ok(), std::string("group '") + group + "'");
        for (const ArrayRef& a : arrays)
          if (a.group == group) w.array(g.get(), a);
      }
      w.require(H5Fflush(root, H5F_SCOPE_GLOBAL) >= 0, "writing the file");
    }
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  std::error_code ec;
  if (!previous.empty() && std::filesystem::exists(file)) {
    std::filesystem::rename(file, previous, ec);
    if (ec) {
      remove_quietly(tmp);
      throw Error("cannot rename checkpoint '" + file.string() + "' to '" + previous.string() + "': " + ec.message());
    }
  }
  std::filesystem::rename(tmp, file, ec);
  if (ec) {
    remove_quietly(tmp);
    throw Error("cannot rename '" + tmp.string() + "' to checkpoint '" + file.string() + "': " + ec.message());
  }
}

// ---------------------------------------------------------------- reading

namespace {

std::string read_string(const CheckpointReader& r, hid_t obj, bool is_attribute, const std::string& name) {
  Handle t(is_attribute ? H5Aget_type(obj) : H5Dget_type(obj), H5Tclose);
  if (!t.ok() || H5Tget_class(t.get()) != H5T_STRING || H5Tis_variable_str(t.get()) != 0)
    r.fail("'" + name + "' is not a fixed-length string");
  const std::size_t size = H5Tget_size(t.get());
  std::string buf(size, '\0');
  const herr_t st = is_attribute ? H5Aread(obj, t.get(), buf.data()) : H5Dread(obj, t.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
  if (st < 0) r.fail("cannot read '" + name + "'");
  if (const auto z = buf.find('\0'); z != std::string::npos) buf.resize(z);
  return buf;
}

}  // namespace

CheckpointReader::CheckpointReader(const std::filesystem::path& file) : file_(file) {
  if (!std::filesystem::exists(file_)) throw Error("checkpoint '" + file_.string() + "' does not exist");
  if (!std::filesystem::is_regular_file(file_)) throw Error("checkpoint '" + file_.string() + "' is not a file");
  const QuietHdf5 quiet;
  if (H5Fis_hdf5(file_.c_str()) <= 0)
    throw Error("checkpoint '" + file_.string() + "' is not an HDF5 file (damaged, truncated or of another kind)");
  id_ = H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id_ < 0) throw Error("checkpoint '" + file_.string() + "': cannot open the HDF5 file (damaged?)");
  try {
    auto attr = [&](const char* name) -> hid_t {
      if (H5Aexists(id_, name) <= 0) fail(std::string("attribute '") + name + "' is missing");
      const hid_t a = H5Aopen(id_, name, H5P_DEFAULT);
      if (a < 0) fail(std::string("cannot open attribute '") + name + "'");
      return a;
    };
    auto string_attr = [&](const char* name) {
      Handle a(attr(name), H5Aclose);
      return read_string(*this, a.get(), true, name);
    };
    auto number_attr = [&](const char* name, hid_t mtype, void* out, H5T_class_t cls) {
      Handle a(attr(name), H5Aclose);
      Handle t(H5Aget_type(a.get()), H5Tclose);
      Handle s(H5Aget_space(a.get()), H5Sclose);
      if (!t.ok() || H5Tget_class(t.get()) != cls || H5Sget_simple_extent_npoints(s.get()) != 1 ||
          H5Aread(a.get(), mtype, out) < 0)
        fail(std::string("attribute '") + name + "' is not a " + (cls == H5T_FLOAT ? "number" : "integer"));
    };
    if (H5Aexists(id_, "format") <= 0 || string_attr("format") != kFormat)
      fail("is an HDF5 file but not an sphase checkpoint (no format = \"" + std::string(kFormat) + "\" attribute)");
    std::int64_t v = 0;
    number_attr("version", H5T_NATIVE_INT64, &v, H5T_INTEGER);
    info_.version = static_cast<int>(v);
    if (info_.version != kCheckpointVersion)
      fail("has checkpoint format version " + std::to_string(v) + ", but this sphase reads version " +
           std::to_string(kCheckpointVersion));
    number_attr("dimension", H5T_NATIVE_INT64, &v, H5T_INTEGER);
    info_.dim = static_cast<int>(v);
    if (info_.dim != 2 && info_.dim != 3) fail("has dimension " + std::to_string(v) + " (expected 2 or 3)");
    info_.kernel = string_attr("kernel");
    number_attr("time", H5T_NATIVE_DOUBLE, &scalars_.time, H5T_FLOAT);
    number_attr("dt", H5T_NATIVE_DOUBLE, &scalars_.dt, H5T_FLOAT);
    number_attr("dt_initial", H5T_NATIVE_DOUBLE, &scalars_.dt_initial, H5T_FLOAT);
    number_attr("step", H5T_NATIVE_INT64, &v, H5T_INTEGER);
    scalars_.steps = static_cast<long>(v);
    number_attr("list_builds", H5T_NATIVE_INT64, &v, H5T_INTEGER);
    scalars_.list_builds = static_cast<long>(v);
    scalars_.step_limit = string_attr("step_limit");
    number_attr("next_output_index", H5T_NATIVE_INT64, &v, H5T_INTEGER);
    info_.next_output_index = static_cast<long>(v);
    if (H5Aexists(id_, "threads") > 0) {
      number_attr("threads", H5T_NATIVE_INT64, &v, H5T_INTEGER);
      info_.threads = static_cast<int>(v);
    }
    if (H5Aexists(id_, "next_fluid_id") > 0) {
      number_attr("next_fluid_id", H5T_NATIVE_INT64, &v, H5T_INTEGER);
      scalars_.next_fluid_id = static_cast<std::int64_t>(v);
    }
    scalars_.heat_in = std::numeric_limits<double>::quiet_NaN();  // a checkpoint written before it was recorded
    if (H5Aexists(id_, "heat_in") > 0) number_attr("heat_in", H5T_NATIVE_DOUBLE, &scalars_.heat_in, H5T_FLOAT);
    for (int k = 0; k < BoilingTally::size; ++k)
      if (H5Aexists(id_, BoilingTally::names[k]) > 0)
        number_attr(BoilingTally::names[k], H5T_NATIVE_DOUBLE, &scalars_.boiling.v[static_cast<std::size_t>(k)], H5T_FLOAT);
    if (H5Lexists(id_, "parameters", H5P_DEFAULT) <= 0) fail("dataset 'parameters' is missing");
    Handle d(H5Dopen2(id_, "parameters", H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail("cannot open dataset 'parameters'");
    info_.parameters = read_string(*this, d.get(), false, "parameters");
  } catch (...) {
    H5Fclose(id_);
    throw;
  }
}

CheckpointReader::~CheckpointReader() {
  if (id_ >= 0) H5Fclose(id_);
}

void CheckpointReader::fail(const std::string& message) const {
  throw Error("checkpoint '" + file_.string() + "' " + message);
}

bool CheckpointReader::has(const std::string& group, const std::string& name) const {
  const QuietHdf5 quiet;
  const std::string path = group + "/" + name;
  return H5Lexists(id_, group.c_str(), H5P_DEFAULT) > 0 && H5Lexists(id_, path.c_str(), H5P_DEFAULT) > 0;
}

std::size_t CheckpointReader::rows(const std::string& group, const std::string& name) const {
  const QuietHdf5 quiet;
  const std::string path = group + "/" + name;
  if (H5Lexists(id_, group.c_str(), H5P_DEFAULT) <= 0 || H5Lexists(id_, path.c_str(), H5P_DEFAULT) <= 0)
    fail("lacks dataset '" + path + "'");
  Handle d(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
  Handle s(d.ok() ? H5Dget_space(d.get()) : -1, H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (!s.ok() || H5Sget_simple_extent_ndims(s.get()) < 1 || H5Sget_simple_extent_dims(s.get(), dims, nullptr) < 0)
    fail("cannot read the shape of '" + path + "'");
  return static_cast<std::size_t>(dims[0]);
}

void CheckpointReader::read(const std::string& group, const std::string& name, Element type, int components,
                            std::size_t count, void* out) const {
  const QuietHdf5 quiet;
  const std::string path = group + "/" + name;
  if (H5Lexists(id_, group.c_str(), H5P_DEFAULT) <= 0 || H5Lexists(id_, path.c_str(), H5P_DEFAULT) <= 0)
    fail("lacks dataset '" + path + "' (written by a different version of sphase?)");
  Handle d(H5Dopen2(id_, path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d.ok()) fail("cannot open dataset '" + path + "'");
  Handle t(H5Dget_type(d.get()), H5Tclose);
  const H5T_class_t cls = t.ok() ? H5Tget_class(t.get()) : H5T_NO_CLASS;
  const std::size_t size = t.ok() ? H5Tget_size(t.get()) : 0;
  const bool type_ok = type == Element::Float64 ? cls == H5T_FLOAT && size == 8
                                                : cls == H5T_INTEGER && size == (type == Element::Int32 ? 4u : 8u);
  if (!type_ok) fail("dataset '" + path + "' is not of " + element_name(type) + " values");
  Handle s(H5Dget_space(d.get()), H5Sclose);
  const int rank = s.ok() ? H5Sget_simple_extent_ndims(s.get()) : -1;
  hsize_t dims[2] = {0, 0};
  const bool shape_ok = (rank == (components == 1 ? 1 : 2)) && H5Sget_simple_extent_dims(s.get(), dims, nullptr) >= 0 &&
                        dims[0] == count && (components == 1 || dims[1] == static_cast<hsize_t>(components));
  if (!shape_ok)
    fail("dataset '" + path + "' has shape [" + std::to_string(dims[0]) + (rank == 2 ? "][" + std::to_string(dims[1]) : "") +
         "], expected [" + std::to_string(count) + (components == 1 ? "" : "][" + std::to_string(components)) + "]");
  if (count > 0 && H5Dread(d.get(), memory_type(type), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail("cannot read dataset '" + path + "' (damaged?)");
}

}  // namespace detail

CheckpointInfo read_checkpoint_info(const std::filesystem::path& file) {
  return detail::CheckpointReader(file).info();
}

}  // namespace sphase::io
