#include "cli/output/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace capkit::cli {

void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write) {
  const auto fail = [&](const std::string& reason) {
    throw std::runtime_error(file.string() + ": cannot write the file (" + reason + ")");
  };
  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) fail("cannot create the directory " + file.parent_path().string() + ": " + ec.message());
  }
  std::filesystem::path temporary = file;
  temporary += ".tmp-" + std::to_string(::getpid());
  try {
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out) fail(std::strerror(errno));
      write(out);
      out.flush();
      if (!out) fail("write error");
    }
    std::filesystem::rename(temporary, file, ec);
    if (ec) fail(ec.message());
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text) {
  write_file_atomically(file, [&](std::ostream& out) { out << text; });
}

}  // namespace capkit::cli
