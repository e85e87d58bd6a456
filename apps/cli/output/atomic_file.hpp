#pragma once
/// Every file a command writes is written whole or not at all: the text goes to a temporary file
/// beside it ("<name>.tmp-<pid>", same directory, so the rename stays on one file system), which is
/// renamed over the target only when every byte was written. A reader, or a command killed half-way,
/// never sees a half-written output. (The one exception, by design, is the rows `capkit sweep`
/// appends to its CSV as they finish.)

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

namespace capkit::cli {

/// Writes `file` through write(stream): creates the parent directories, writes a temporary file,
/// renames it over `file`. The temporary file is removed when write throws or the write fails.
/// @throws std::runtime_error "<file>: cannot write the file (<reason>)", and what write throws.
void write_file_atomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

/// The same for a text.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

}  // namespace capkit::cli
