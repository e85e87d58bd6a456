#include "cli/output/sweep_file.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "studies/csv.hpp"

namespace capkit::cli {

std::string file_hash(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the file");
  std::uint64_t h = 14695981039346656037ull;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
  }
  static const char* const digits = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) text[static_cast<std::size_t>(i)] = digits[h & 15];
  return text;
}

std::filesystem::path manifest_path(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  p += ".json";
  return p;
}

nlohmann::json read_manifest(const std::filesystem::path& out) {
  const std::filesystem::path file = manifest_path(out);
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error(file.string() + ": missing: " + out.string() +
                             " is not the output of capkit sweep (its manifest " + file.filename().string() +
                             " is written beside it)");
  nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
  if (manifest.is_discarded() || !manifest.is_object() || manifest.value("format", "") != "capkit-sweep/1")
    throw std::runtime_error(file.string() + ": is not a capkit-sweep/1 manifest");
  return manifest;
}

std::string manifest_difference(const nlohmann::json& a, const nlohmann::json& b, const std::vector<std::string>& ignore) {
  nlohmann::json fa = a.flatten(), fb = b.flatten();
  for (nlohmann::json* f : {&fa, &fb}) {
    f->erase("/model/file");
    f->erase("/postures/file");
    for (const std::string& key : ignore) f->erase(key);
  }
  for (auto it = fa.begin(); it != fa.end(); ++it)
    if (!fb.contains(it.key()) || fb[it.key()] != it.value()) return it.key();
  for (auto it = fb.begin(); it != fb.end(); ++it)
    if (!fa.contains(it.key())) return it.key();
  return "";
}

SweepRows read_sweep_rows(const std::filesystem::path& out) {
  std::ifstream in(out, std::ios::binary);
  if (!in) throw std::runtime_error(out.string() + ": cannot read the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SweepRows rows;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) {
      rows.torn_bytes = text.size() - begin;
      break;
    }
    std::string line = text.substr(begin, end + 1 - begin);
    if (rows.header.empty()) rows.header = std::move(line);
    else rows.lines.push_back(std::move(line));
    begin = end + 1;
  }
  return rows;
}

void repair_torn_line(const std::filesystem::path& out, const SweepRows& rows) {
  if (rows.torn_bytes == 0) return;
  std::filesystem::resize_file(out, std::filesystem::file_size(out) - rows.torn_bytes);
}

RowFields row_fields(const std::string& line, const std::string& where) {
  std::string text = line;
  if (!text.empty() && text.back() == '\n') text.pop_back();
  const std::vector<std::string> fields = studies::split_csv_line(text, where);
  if (fields.size() < 3) throw std::runtime_error(where + ": is not a sweep row (fewer than 3 fields)");
  return {fields.front(), fields[fields.size() - 2], fields.back()};
}

}  // namespace capkit::cli
