#pragma once
// `capkit analyse --model ROBOT.urdf …`: the URDF branch of `capkit analyse` (docs/robots.md).
//
//   capkit analyse --model ROBOT.urdf [--q "v1 v2 ..."] [--base LINK] [--tip LINK]
//                  [--tool "x y z"] [--horizon T] --out DIR
//
// Prints a short summary and writes DIR/result.json: the posture (`coordinates`, `q`), the model
// quantities at q (`position`, `J` 3 × n, `J6` 6 × n angular rows first, `M`, `gravity`), the limits
// (`q_min`, `q_max`, `dq_min`, `dq_max`, `t_min`, `t_max`; ±∞ as null) and the robot metrics
// (`metrics`: each a polytope with `vertices` dim × n, `H`, `d`, `faces` and its report, or an
// ellipsoid with `center`, `radii`, `rotation` as `capkit solve` writes them). Matrices are lists of
// rows. Without --q the robot's default posture is used.

#include <string>
#include <vector>

namespace capkit::cli {

/// Whether a --model argument names a URDF file (extension .urdf, any case).
[[nodiscard]] bool is_urdf_model(const std::string& path);

/// Runs the URDF branch with the arguments after `analyse`; returns the exit code. Throws UsageError
/// for a bad command line, capkit's exceptions for bad files and postures.
int analyse_robot(const std::vector<std::string>& args);

}  // namespace capkit::cli
