// `capkit sweep-merge OUT.csv SHARD.csv...`: joins the outputs of `capkit sweep --shard K/N`
// (K = 0 … N−1, each complete) into the output one machine would have written, byte for byte:
// the rows interleaved back into posture order (row i of the whole = row i / N of shard i mod N),
// and its manifest (shard 0/1). The shards must agree on everything but their shard index.
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <system_error>

#include "cli/command.hpp"
#include "cli/output/atomic_file.hpp"
#include "cli/output/sweep_file.hpp"

namespace capkit::cli {
namespace {

using nlohmann::json;

struct Shard {
  std::filesystem::path file;
  json manifest;
  SweepRows rows;
};

// The shards in index order, each checked against the first and complete.
std::vector<Shard> read_shards(const std::vector<std::filesystem::path>& files) {
  std::vector<Shard> shards(files.size());
  const std::size_t n = files.size();
  for (const std::filesystem::path& file : files) {
    json manifest = read_manifest(file);
    const std::size_t index = manifest["shard"]["index"], count = manifest["shard"]["count"];
    if (index >= count) throw std::runtime_error(manifest_path(file).string() + ": shard index " + std::to_string(index) + " >= count " + std::to_string(count));
    if (count != n)
      throw std::runtime_error(file.string() + ": is shard " + std::to_string(index) + "/" + std::to_string(count) +
                               ", but " + std::to_string(n) + " shards are given (give all " + std::to_string(count) +
                               ", each once)");
    if (!shards[index].file.empty())
      throw std::runtime_error(file.string() + ": shard " + std::to_string(index) + " is also " +
                               shards[index].file.string());
    shards[index] = {file, std::move(manifest), read_sweep_rows(file)};
  }
  const std::size_t total = shards[0].manifest["postures"]["count"];
  for (std::size_t k = 0; k < n; ++k) {
    const Shard& s = shards[k];
    const std::string field = manifest_difference(shards[0].manifest, s.manifest, {"/shard/index"});
    if (!field.empty())
      throw std::runtime_error(s.file.string() + ": differs from " + shards[0].file.string() + " in " + field +
                               " (shards of one sweep differ only in their index)");
    const std::size_t expected = total > k ? (total - k + n - 1) / n : 0;
    if (s.rows.header != s.manifest["header"].get<std::string>())
      throw std::runtime_error(s.file.string() + ":1: the header differs from its manifest's");
    if (s.rows.lines.size() != expected || s.rows.torn_bytes > 0)
      throw std::runtime_error(s.file.string() + ": has " + std::to_string(s.rows.lines.size()) + " complete rows of " +
                               std::to_string(expected) + (s.rows.torn_bytes ? " and an unfinished last row" : "") +
                               ": finish it first (capkit sweep --resume with the same options)");
  }
  return shards;
}

struct Arguments {
  std::string out;
  std::vector<std::string> shards;
};

void declare(CommandLine& line, Arguments& a) {
  const std::string missing = "needs the output file and at least one shard";
  line.positional("OUT.csv", "the joined output (and OUT.csv.json), the same bytes as one machine's run", a.out)
      .required(missing);
  line.positionals("SHARD.csv...", "every shard of one sweep (--shard K/N, K = 0 ... N-1), each complete", a.shards)
      .required(missing);
}

}  // namespace

void sweep_merge_options(CommandLine& line) { declare(line, line.keep(Arguments{})); }

int sweep_merge(const std::vector<std::string>& args) {
  Arguments a;
  CommandLine line("sweep-merge");
  declare(line, a);
  line.parse(args);
  const std::filesystem::path out = a.out;
  const std::vector<std::filesystem::path> files(a.shards.begin(), a.shards.end());
  for (const std::filesystem::path& f : files) {
    std::error_code ec;
    if (f == out || std::filesystem::equivalent(out, f, ec))
      throw UsageError("the output " + out.string() + " is also a shard");
  }
  const std::vector<Shard> shards = read_shards(files);
  const std::size_t n = shards.size(), total = shards[0].manifest["postures"]["count"];
  json manifest = shards[0].manifest;
  manifest["shard"] = {{"index", 0}, {"count", 1}};
  write_file_atomically(manifest_path(out), manifest.dump(1) + "\n");
  write_file_atomically(out, [&](std::ostream& os) {
    os << shards[0].rows.header;
    for (std::size_t i = 0; i < total; ++i) os << shards[i % n].rows.lines[i / n];
  });
  std::cout << "sweep-merge: " << total << " postures from " << n << " shards\n  wrote " << out.string() << "\n";
  return 0;
}

}  // namespace capkit::cli
