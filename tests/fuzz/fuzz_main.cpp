// capkit_fuzz: a mutation fuzzer of capkit's file readers (readers.hpp lists them and what counts as
// a clear error, a usable model or a finding; mutator.hpp the mutations). Deterministic for a seed.
//
//   capkit_fuzz [--reader NAME]... [--seeds PATH]... [--iterations N] [--seed S] [--timeout-ms T]
//               [--max-seed-bytes B] [--out DIR]
//
// Per reader: every seed file is read once unmutated (it must be accepted), then N mutated inputs
// cycle through the seeds. Each input is written to DIR/fuzz-input<ext> before it is read, so a
// crash leaves it there; an input taking longer than T ms ends the run (exit 3) as a hang. Findings
// (the first 20 of each reader) are kept as DIR/<reader>-finding-<k><ext>. Exit 0 when nothing was
// found, 1 on findings, 2 on bad arguments.
#include "mutator.hpp"
#include "readers.hpp"

#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace capkit::fuzz;

namespace {

struct Options {
  std::vector<std::string> readers;
  std::vector<fs::path> seeds;
  long iterations = 1000;
  std::uint64_t seed = 1;
  long timeout_ms = 10000;
  std::uintmax_t max_seed_bytes = 256 * 1024;
  fs::path out = "fuzz-out";
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "capkit_fuzz: " << problem
            << "\nusage: capkit_fuzz [--reader yaml|urdf|case|osim|mot|sto]... [--seeds PATH]... [--iterations N] [--seed S]"
               " [--timeout-ms T] [--max-seed-bytes B] [--out DIR]\n";
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage("option " + a + " needs a value");
    const std::string v = argv[++i];
    try {
      if (a == "--reader") o.readers.push_back(v);
      else if (a == "--seeds") o.seeds.emplace_back(v);
      else if (a == "--iterations") o.iterations = std::stol(v);
      else if (a == "--seed") o.seed = std::stoull(v);
      else if (a == "--timeout-ms") o.timeout_ms = std::stol(v);
      else if (a == "--max-seed-bytes") o.max_seed_bytes = std::stoull(v);
      else if (a == "--out") o.out = v;
      else usage("unknown option " + a);
    } catch (const std::logic_error&) {
      usage("option " + a + ": '" + v + "' is not a number");
    }
  }
  if (o.iterations < 0 || o.timeout_ms <= 0) usage("--iterations must be >= 0 and --timeout-ms > 0");
  return o;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The seed files of a reader: the given paths (files, or folders searched recursively) or its
// default folders; files with one of its extensions, at most max_bytes, sorted.
std::vector<fs::path> seed_files(const Reader& r, const Options& o) {
  std::vector<fs::path> out;
  const auto take = [&](const fs::path& f) {
    if (std::find(r.extensions.begin(), r.extensions.end(), f.extension().string()) != r.extensions.end() &&
        fs::file_size(f) <= o.max_seed_bytes)
      out.push_back(f);
  };
  for (const fs::path& p : o.seeds.empty() ? r.seed_dirs : o.seeds) {
    if (fs::is_regular_file(p)) take(p);
    if (!fs::is_directory(p)) continue;
    for (const auto& e : fs::recursive_directory_iterator(p))
      if (e.is_regular_file()) take(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Async-signal-safe reports of a hang (SIGALRM) or a crash (without AddressSanitizer, which reports
// crashes itself): the message names the file holding the input.
char g_hang_message[1024], g_crash_message[1024];

extern "C" void on_alarm(int) {
  (void)!write(2, g_hang_message, std::strlen(g_hang_message));
  _exit(3);
}

extern "C" void on_crash(int sig) {
  (void)!write(2, g_crash_message, std::strlen(g_crash_message));
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void arm_timer(long ms) {
  itimerval t{};
  t.it_value.tv_sec = ms / 1000;
  t.it_value.tv_usec = (ms % 1000) * 1000;
  setitimer(ITIMER_REAL, &t, nullptr);
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

struct Tally {
  long inputs = 0, accepted = 0, rejected = 0, findings = 0;
  double slowest_ms = 0;
  std::map<std::string, long> kinds;  // finding detail (first 100 characters) → count
};

// Runs one reader; returns its number of findings.
long fuzz(const Reader& r, const Options& o) {
  const std::vector<fs::path> seeds = seed_files(r, o);
  if (seeds.empty()) {
    std::cout << "reader " << r.name << ": no seed files, skipped\n";
    return 0;
  }
  std::vector<std::string> texts;
  for (const fs::path& s : seeds) texts.push_back(slurp(s));
  const fs::path input = fs::absolute(o.out / ("fuzz-input" + r.extensions.front()));
  std::snprintf(g_hang_message, sizeof g_hang_message,
                "capkit_fuzz: HANG: reader %s took longer than %ld ms on the input kept in %s\n", r.name.c_str(),
                o.timeout_ms, input.c_str());
  std::snprintf(g_crash_message, sizeof g_crash_message, "capkit_fuzz: CRASH: reader %s, input kept in %s\n",
                r.name.c_str(), input.c_str());
  Tally t;
  Mutator mutator(o.seed);
  const auto run = [&](const std::string& text, bool is_seed, const fs::path& origin) {
    write_file(input, text);
    arm_timer(o.timeout_ms);
    const auto start = std::chrono::steady_clock::now();
    const Outcome outcome = r.read(text, input);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    arm_timer(0);
    t.slowest_ms = std::max(t.slowest_ms, ms);
    ++t.inputs;
    if (outcome.verdict == Verdict::accepted) ++t.accepted;
    if (outcome.verdict == Verdict::rejected) ++t.rejected;
    if (outcome.verdict == Verdict::rejected && is_seed)
      std::cout << "  seed " << origin.string() << " is rejected: " << outcome.detail << "\n";
    if (outcome.verdict != Verdict::finding) return;
    if (t.findings < 20) {
      const fs::path kept = o.out / (r.name + "-finding-" + std::to_string(t.findings) + r.extensions.front());
      write_file(kept, text);
      std::cout << "  FINDING (" << kept.string() << ", from " << origin.filename().string()
                << "): " << outcome.detail.substr(0, 400) << "\n";
    }
    ++t.findings;
    ++t.kinds[outcome.detail.substr(0, 100)];
  };
  for (std::size_t k = 0; k < seeds.size(); ++k) run(texts[k], true, seeds[k]);
  for (long i = 0; i < o.iterations; ++i) {
    const std::size_t k = static_cast<std::size_t>(i) % texts.size();
    run(mutator.mutate(texts[k]), false, seeds[k]);
    if ((i + 1) % 10000 == 0)
      std::cout << "  " << r.name << ": " << i + 1 << " mutations, " << t.findings << " findings so far" << std::endl;
  }
  std::cout << "reader " << r.name << ": " << t.inputs << " inputs (" << seeds.size() << " seeds + " << o.iterations
            << " mutations, seed " << o.seed << "): " << t.rejected << " rejected with a clear error, " << t.accepted
            << " accepted and usable, " << t.findings << " findings; slowest input " << t.slowest_ms << " ms\n";
  for (const auto& [kind, count] : t.kinds) std::cout << "  " << count << " x " << kind << "\n";
  return t.findings;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  for (const std::string& name : o.readers)
    if (std::none_of(readers().begin(), readers().end(), [&](const Reader& r) { return r.name == name; }))
      usage("unknown reader '" + name + "'");
  fs::create_directories(o.out);
  std::signal(SIGALRM, on_alarm);
#if !defined(__SANITIZE_ADDRESS__)
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, on_crash);
#endif
  long findings = 0;
  for (const Reader& r : readers())
    if (o.readers.empty() || std::count(o.readers.begin(), o.readers.end(), r.name)) findings += fuzz(r, o);
  return findings == 0 ? 0 : 1;
}
