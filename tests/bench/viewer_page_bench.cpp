// Writing the viewer pages (apps/cli/view/): the scene of the 7-DOF arm's analysis at its reference
// posture from its result.json, the page around it (three.js inlined), and the motion scene of a
// sweep over the bundled reach motion (101 postures: a skeleton and a force polytope each). The
// inputs are made once, by `capkit analyse` and `capkit sweep` into a temporary directory. Without
// three.js (Debian's libjs-three) the page benchmark is skipped, saying so. (Loading the pages in a
// browser: tests/bench/viewer_page_load.py.)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/command.hpp"
#include "cli/view/motion_scene.hpp"
#include "cli/view/viewer_page.hpp"
#include "cli/view/viewer_scene.hpp"

namespace {

const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / "capkit_viewer_page_bench";
    std::filesystem::remove_all(d);
    const std::filesystem::path source(CAPKIT_SOURCE_DIR);
    std::ostringstream quiet;  // the commands' summaries
    std::streambuf* out = std::cout.rdbuf(quiet.rdbuf());
    capkit::cli::run_main({"analyse", "--model", (source / "data/models/upper_limb_7dof.yaml").string(), "--posture",
                           "reference", "--html", "off", "--svg", "off", "--out", (d / "human").string()});
    capkit::cli::run_main({"sweep", "--model", (source / "data/models/upper_limb_7dof.yaml").string(), "--postures",
                           (source / "data/datasets/upper_limb_7dof_reach.mot").string(), "--out",
                           (d / "reach.csv").string()});
    std::cout.rdbuf(out);
    return d;
  }();
  return dir;
}

const nlohmann::json& human_result() {
  static const nlohmann::json result = [] {
    std::ifstream in(work_dir() / "human" / "result.json");
    return nlohmann::json::parse(in);
  }();
  return result;
}

void BM_ViewerScene_Human7Dof(benchmark::State& state) {
  const nlohmann::json& result = human_result();
  for (auto _ : state) benchmark::DoNotOptimize(capkit::cli::viewer_scene(result, "result.json"));
}
BENCHMARK(BM_ViewerScene_Human7Dof)->Unit(benchmark::kMillisecond);

void BM_ViewerPage_Human7Dof(benchmark::State& state) {
  capkit::cli::ViewerLibrary library;
  try {
    library = capkit::cli::find_viewer_library();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const nlohmann::json scene = capkit::cli::viewer_scene(human_result(), "result.json");
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string page = capkit::cli::viewer_page(scene, library);
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["page_MB"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_ViewerPage_Human7Dof)->Unit(benchmark::kMillisecond);

void BM_MotionScene_Reach(benchmark::State& state) {
  const std::filesystem::path sweep = work_dir() / "reach.csv";
  std::size_t frames = 0;
  for (auto _ : state) {
    const nlohmann::json scene = capkit::cli::motion_scene(sweep, "force_max_+z_N");
    frames = scene["frames"].size();
  }
  state.counters["frames"] = static_cast<double>(frames);
}
BENCHMARK(BM_MotionScene_Reach)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
