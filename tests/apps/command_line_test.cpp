// The command line as a whole: `capkit COMMAND --help` for every command of the table, with every
// option of its usage line documented; a posture outside a coordinate's range refused with one
// line naming it (or clamped with a warning where the model clamps the coordinate); outputs
// written whole through a temporary file; and CommandLine, the declaration of a command's options:
// parsing in command-line order, the usage errors, the usage line and the help it generates.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include "analysis_results.hpp"
#include "cli/command.hpp"
#include "cli/command_line.hpp"
#include "cli/output/atomic_file.hpp"
#include "command_outcome.hpp"
#include "shared_data.hpp"

namespace fs = std::filesystem;

namespace {

using capkit::testing::Outcome;
const auto run = capkit::testing::run_capkit;

const std::string kArm = (capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml").string();

}  // namespace

TEST(CommandLine, EveryCommandHasHelpDocumentingEveryOption) {
  const std::vector<std::string> names = capkit::cli::command_names();
  ASSERT_GE(names.size(), 5u);
  for (const std::string& name : names) {
    for (const char* flag : {"--help", "-h"}) {
      const Outcome r = run({name, flag});
      EXPECT_EQ(r.code, 0) << name;
      EXPECT_EQ(r.err, "") << name;
      EXPECT_EQ(r.out.rfind("usage: capkit " + name, 0), 0u) << r.out;
    }
    const char* help = capkit::cli::command_help(name);
    ASSERT_NE(help, nullptr) << "command '" << name << "' has no options";
    // Every --option of the usage line starts a line of the options, and each line says something.
    const Outcome r = run({name, "--help"});
    const std::string usage = r.out.substr(0, r.out.find('\n'));
    const std::regex option("--[a-z][a-z0-9-]*");
    for (std::sregex_iterator it(usage.begin(), usage.end(), option), end; it != end; ++it)
      EXPECT_TRUE(std::regex_search(help, std::regex("(^|\n)  (--[a-z-]+ [^\n]*)?" + it->str() + "[ \n]")))
          << name << ": option " << it->str() << " is not documented in its --help";
  }
  // `--help` after other options, even ones that take values, still prints the help.
  EXPECT_EQ(run({"analyse", "--model", kArm, "--help"}).code, 0);
  EXPECT_NE(run({"analyse", "--help"}).out.find("  --q \"v1 v2 ...\"            the independent coordinates, rad"),
            std::string::npos);
  EXPECT_NE(run({"--help"}).out.find("'capkit COMMAND --help' lists the options"), std::string::npos);
}

TEST(CommandLine, APostureOutsideTheRangesIsRefused) {
  const fs::path out = capkit::testing::analysis_dir("out_of_range");
  const Outcome r = run({"analyse", "--model", kArm, "--q", "10 0 0 0 0 0 0", "--out", out.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "capkit analyse: error: --q: posture 'q': coordinate 'elv_angle' = 10 rad is outside its range [-1.5708, "
            "2.2689] rad; give a posture inside the ranges (q_min, q_max of the model)\n");
  EXPECT_FALSE(fs::exists(out / "result.json"));
}

TEST(CommandLine, AClampedCoordinateIsClampedWithAWarning) {
  std::ifstream in(capkit::testing::source_dir() / "data/models/planar_arm.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string elbow = "range: [0.0000, 2.6180], default: 1.5708}";
  ASSERT_NE(text.find(elbow), std::string::npos);
  text.replace(text.find(elbow), elbow.size(), "range: [0.0000, 2.6180], default: 1.5708, clamped: true}");
  const fs::path model = fs::temp_directory_path() / "capkit_clamped_planar_arm.yaml";
  std::ofstream(model) << text;
  const fs::path out = capkit::testing::analysis_dir("clamped");
  const Outcome r = run({"analyse", "--model", model.string(), "--q", "0.5 3", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "capkit: warning: --q: posture 'q': coordinate 'elbow_flexion' = 3 rad is outside its range [0, "
                   "2.618] rad, clamped to 2.618 rad (the model clamps it)\n");
  std::ifstream result(out / "result.json");
  std::stringstream json;
  json << result.rdbuf();
  EXPECT_NE(json.str().find("2.618"), std::string::npos);
}

TEST(CommandLine, OutputsAreWrittenWholeOrNotAtAll) {
  const fs::path dir = fs::temp_directory_path() / "capkit_atomic_file_test";
  fs::remove_all(dir);
  const fs::path file = dir / "sub" / "out.txt";
  capkit::cli::write_file_atomically(file, std::string("first\n"));
  EXPECT_EQ(fs::file_size(file), 6u);
  // A writer that fails half-way leaves the old file as it was and no temporary file.
  EXPECT_THROW(capkit::cli::write_file_atomically(file,
                                                  [](std::ostream& os) {
                                                    os << "half";
                                                    throw std::runtime_error("stopped");
                                                  }),
               std::runtime_error);
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "first");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "sub"), fs::directory_iterator()), 1);
  // An unwritable place is one clear error naming the file.
  try {
    capkit::cli::write_file_atomically("/proc/capkit/out.txt", std::string("x"));
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/proc/capkit/out.txt: cannot write the file (", 0), 0u) << e.what();
  }
}

// CommandLine, the declaration every command's options come from: parsing in command-line order,
// capkit's messages for CLI11's errors, the rules, the usage line and the help.
namespace {

struct Declared {
  std::string model, posture, frame;
  std::vector<std::string> forces, files;
  std::vector<std::string> order;  // the values parsed, in the order their callbacks ran
  bool flag = false;
};

void declare(capkit::cli::CommandLine& line, Declared& d) {
  line.positionals("FILE...", "input files", d.files);
  line.text("--model", "FILE", "the model", d.model).required();
  line.text("--posture", "NAME", "a posture", d.posture);
  line.option("--q", "\"v1 ...\"", "coordinates", [&d](const std::string& v) {
        if (v == "bad") throw capkit::cli::UsageError("--q: expected numbers, got 'bad'");
        d.order.push_back("q=" + v);
      })
      .excludes("--posture", "give --posture or --q, not both");
  line.text("--frame", "NAME", "a frame", d.frame);
  line.option("--scale", "S", "a scale", [&d](const std::string& v) { d.order.push_back("scale=" + v); })
      .needs("--frame", "--scale needs --frame NAME");
  line.option("--force", "\"fx fy fz\"", "a force", [&d](const std::string& v) { d.forces.push_back(v); }, true);
  line.flag("--json", "as JSON", d.flag);
}

std::string usage_error(const std::vector<std::string>& args) {
  Declared d;
  capkit::cli::CommandLine line("demo");
  declare(line, d);
  try {
    line.parse(args);
  } catch (const capkit::cli::UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CommandLineDeclaration, ParsesInCommandLineOrder) {
  Declared d;
  capkit::cli::CommandLine line("demo");
  declare(line, d);
  line.parse({"a.json", "--scale", "2", "--frame", "hand", "--model", "m.yaml", "--q", "-0.5 1", "--force", "1 2 3",
              "--json", "b.json", "--force", "4 5 6", "--model", "n.yaml"});
  EXPECT_EQ(d.model, "n.yaml");  // the last occurrence of an option given twice
  EXPECT_EQ(d.frame, "hand");
  EXPECT_EQ(d.order, (std::vector<std::string>{"scale=2", "q=-0.5 1"}));  // a value starting with '-' is a value
  EXPECT_EQ(d.forces, (std::vector<std::string>{"1 2 3", "4 5 6"}));
  EXPECT_EQ(d.files, (std::vector<std::string>{"a.json", "b.json"}));
  EXPECT_TRUE(d.flag);
  EXPECT_TRUE(line.given("--frame"));
  EXPECT_FALSE(line.given("--posture"));
}

TEST(CommandLineDeclaration, UsageErrorsNameTheOption) {
  EXPECT_EQ(usage_error({"--posture", "p"}), "--model is required");
  EXPECT_EQ(usage_error({"--model"}), "--model needs a value");
  EXPECT_EQ(usage_error({"--model", "m", "--bogus", "1"}), "unknown option '--bogus'");
  EXPECT_EQ(usage_error({"--bogus"}), "unknown option '--bogus'");  // before the missing --model
  EXPECT_EQ(usage_error({"--model", "m", "--q", "bad"}), "--q: expected numbers, got 'bad'");
  EXPECT_EQ(usage_error({"--model", "m", "--q", "1", "--posture", "p"}), "give --posture or --q, not both");
  EXPECT_EQ(usage_error({"--model", "m", "--scale", "1"}), "--scale needs --frame NAME");
  EXPECT_EQ(usage_error({"--model", "m", "--frame", "f", "--scale", "1"}), "");
}

TEST(CommandLineDeclaration, UsageAndHelpComeFromTheDeclaration) {
  capkit::cli::CommandLine line("demo");
  declare(line, line.keep(Declared{}));
  EXPECT_EQ(line.usage(),
            "demo [FILE...] --model FILE [--posture NAME | --q \"v1 ...\"] [--frame NAME [--scale S]] "
            "[--force \"fx fy fz\"]... [--json]");
  EXPECT_EQ(line.help(),
            "  FILE...             input files\n"
            "  --model FILE        the model; required\n"
            "  --posture NAME      a posture\n"
            "  --q \"v1 ...\"        coordinates\n"
            "  --frame NAME        a frame\n"
            "  --scale S           a scale\n"
            "  --force \"fx fy fz\"  a force (repeatable)\n"
            "  --json              as JSON\n");
}
