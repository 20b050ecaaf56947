// Write-to-temporary-then-rename; see atomic_file.hpp.
#include "sphase/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "sphase/core/error.hpp"

namespace sphase::io {

namespace {

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(static_cast<long long>(::getpid()));
  return tmp;
}

void remove_quietly(const std::filesystem::path& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& writer) {
  SPHASE_REQUIRE(!path.empty(), "write_file_atomic: empty file name");
  SPHASE_REQUIRE(path.has_filename(), "write_file_atomic: '" << path.string() << "' is not a file name");

  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    SPHASE_REQUIRE(!ec, "cannot create directory '" << parent.string() << "' for '" << path.string()
                                                    << "': " << ec.message());
  }

  const std::filesystem::path tmp = temporary_sibling(path);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    SPHASE_REQUIRE(out.is_open(), "cannot open '" << tmp.string() << "' for writing (target '"
                                                  << path.string() << "'): " << std::strerror(errno));
    // The stream keeps no reason for a failure: errno, set by the write(2) that failed, has it
    // ("No space left on device", "File too large", "Disk quota exceeded").
    errno = 0;
    writer(out);
    out.flush();
    const int write_errno = errno;
    SPHASE_REQUIRE(out.good(), "cannot write '" << path.string() << "': "
                                   << (write_errno ? std::strerror(write_errno) : "write error"));
    errno = 0;
    out.close();
    const int close_errno = errno;
    SPHASE_REQUIRE(!out.fail(), "cannot write '" << path.string() << "' (on closing): "
                                    << (close_errno ? std::strerror(close_errno) : "write error"));
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }

  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    SPHASE_REQUIRE(false, "cannot rename '" << tmp.string() << "' to '" << path.string()
                                            << "': " << ec.message());
  }
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  write_file_atomic(path, [content](std::ostream& out) {
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  });
}

}  // namespace sphase::io
