#pragma once
/// The ICHM metrics of `capkit solve` / `capkit cases`, listed under their names in the table of
/// case_metrics.cpp: human.force_polytope, human.velocity_polytope, human.acceleration_polytope with
/// algorithm "ichm", robot.reachable_space_approximation and the generic `ichm` case. Each reads the
/// file's options `tolerance` and `max_lps` (IchmOptions' defaults when absent).

#include "cli/cases/case_file.hpp"
#include "cli/cases/case_metrics.hpp"

namespace capkit::cli {

[[nodiscard]] CaseResult human_force_polytope_case(const CaseFile& c);
[[nodiscard]] CaseResult human_velocity_polytope_case(const CaseFile& c);
[[nodiscard]] CaseResult human_acceleration_polytope_ichm_case(const CaseFile& c);
[[nodiscard]] CaseResult robot_reachable_space_approximation_case(const CaseFile& c);
[[nodiscard]] CaseResult ichm_case(const CaseFile& c);

}  // namespace capkit::cli
