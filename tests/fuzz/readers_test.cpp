// The fuzzer's readers table: the bundled files are accepted and usable; broken files are rejected
// with a message naming the file, as a user must see them.
#include "readers.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "shared_data.hpp"

namespace capkit::fuzz {
namespace {

namespace fs = std::filesystem;

const Reader& reader(const std::string& name) {
  for (const Reader& r : readers())
    if (r.name == name) return r;
  throw std::runtime_error("no reader " + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to a scratch file named like the fuzzer's input and reads it. The file is in a
// folder of this process: ctest runs these tests in parallel processes, which would otherwise
// write one another's input.
Outcome read(const std::string& name, const std::string& text, const std::string& extension) {
  const fs::path folder = fs::temp_directory_path() / ("capkit-fuzz-test-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const fs::path file = folder / ("capkit-fuzz-test-input" + extension);
  std::ofstream(file) << text;
  return reader(name).read(text, file);
}

TEST(FuzzReaders, BundledFilesAreAcceptedAndUsable) {
  const fs::path data = testing::source_dir() / "data";
  for (const char* f : {"models/planar_arm.yaml", "models/upper_limb_7dof.yaml"}) {
    const Outcome o = read("yaml", slurp(data / f), ".yaml");
    EXPECT_EQ(o.verdict, Verdict::accepted) << f << ": " << o.detail;
  }
  for (const char* f : {"robots/panda.urdf", "robots/ur5e.urdf"}) {
    const Outcome o = read("urdf", slurp(data / f), ".urdf");
    EXPECT_EQ(o.verdict, Verdict::accepted) << f << ": " << o.detail;
  }
  for (const char* f : {"tests/musculoskeletal/data/nested_3x_arm.osim", "tests/musculoskeletal/data/pre_release_4_arm.osim",
                        "tests/musculoskeletal/data/double_pendulum_point_masses.osim",
                        "tests/musculoskeletal/data/imu_torso_kinematics.osim",
                        "tests/fuzz/seeds/pre_release_30505_connectors.osim"}) {
    const Outcome osim = read("osim", slurp(testing::source_dir() / f), ".osim");
    EXPECT_EQ(osim.verdict, Verdict::accepted) << f << ": " << osim.detail;
  }
  Outcome o = read("osim", slurp(testing::source_dir() / "tests/musculoskeletal/data/nested_3x_arm.osim"), ".osim");
  EXPECT_EQ(o.verdict, Verdict::accepted) << o.detail;
  o = read("mot", slurp(data / "datasets/upper_limb_7dof_reach.mot"), ".mot");
  EXPECT_EQ(o.verdict, Verdict::accepted) << o.detail;
  o = read("sto", slurp(testing::source_dir() / "tests/fuzz/seeds/upper_limb_7dof_states.sto"), ".sto");
  EXPECT_EQ(o.verdict, Verdict::accepted) << o.detail;
}

TEST(FuzzReaders, SharedOpenSimFilesAreAcceptedAndUsable) {
  CAPKIT_SHARED_FILE_OR_SKIP(arm26, "models/arm26/arm26.osim");
  CAPKIT_SHARED_FILE_OR_SKIP(motion, "datasets/arm26_elbow_flex/arm26_InverseKinematics.mot");
  Outcome o = read("osim", slurp(arm26), ".osim");
  EXPECT_EQ(o.verdict, Verdict::accepted) << o.detail;
  o = read("mot", slurp(motion), ".mot");
  EXPECT_EQ(o.verdict, Verdict::accepted) << o.detail;
}

TEST(FuzzReaders, BrokenFilesAreRejectedNamingTheFile) {
  std::string arm = slurp(testing::source_dir() / "data/models/planar_arm.yaml");
  arm.replace(arm.find("mass: "), 6, "mass: -");
  Outcome o = read("yaml", arm, ".yaml");
  EXPECT_EQ(o.verdict, Verdict::rejected);
  EXPECT_NE(o.detail.find("capkit-fuzz-test-input.yaml:"), std::string::npos) << o.detail;

  o = read("urdf", "<robot name='r'><link name='a'/>", ".urdf");
  EXPECT_EQ(o.verdict, Verdict::rejected) << o.detail;

  std::string osim = slurp(testing::source_dir() / "tests/musculoskeletal/data/nested_3x_arm.osim");
  osim.resize(osim.size() / 2);
  o = read("osim", osim, ".osim");
  EXPECT_EQ(o.verdict, Verdict::rejected) << o.detail;
  EXPECT_NE(o.detail.find("capkit-fuzz-test-input.osim"), std::string::npos) << o.detail;

  o = read("sto", "version=1\nendheader\ntime\t/jointset/elbow/elbow_flexion/value\n0\tabc\n", ".sto");
  EXPECT_EQ(o.verdict, Verdict::rejected) << o.detail;
  EXPECT_NE(o.detail.find("capkit-fuzz-test-input.sto:4"), std::string::npos) << o.detail;

  o = read("case", "{\"format\": \"capkit-case/1\", ", ".json");
  EXPECT_EQ(o.verdict, Verdict::rejected) << o.detail;
  EXPECT_NE(o.detail.find("capkit-fuzz-test-input.json"), std::string::npos) << o.detail;
}

}  // namespace
}  // namespace capkit::fuzz
