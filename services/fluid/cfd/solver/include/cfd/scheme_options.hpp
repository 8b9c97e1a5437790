#pragma once
// Command-line options for the spatial scheme's named choices (the limiter, the slip-wall
// gradient ghosts), written straight into the caller's field, so that a tool's result file
// names what ran (cfd::limiter_name, cfd::wall_gradient_ghost_name). Header-only: the tools
// that include it (fluid_rig, sphere_low_mach_study) link CLI11; the solver does not.
#include "cfd/limiter.hpp"
#include "cfd/residual.hpp"

#include <CLI/CLI.hpp>

#include <iterator>
#include <map>
#include <string>

namespace cfd {

// --limiter NAME into `limiter`; its current value is the shown default.
inline CLI::Option* add_limiter_option(CLI::App& app, LimiterKind& limiter) {
  const std::map<std::string, LimiterKind> names(std::begin(limiter_names), std::end(limiter_names));
  return app
      .add_option("--limiter", limiter,
                  "slope limiter: none, barth_jespersen, van_albada_smooth, venkatakrishnan, michalak_ollivier_gooch or "
                  "michalak_ollivier_gooch_switched (cfd/limiter.hpp limiter_names)")
      ->transform(CLI::CheckedTransformer(names).description(""))
      ->type_name("NAME")
      ->default_str(std::string(limiter_name(limiter)));
}

// --wall-ghost NAME into `ghost`; its current value is the shown default.
inline CLI::Option* add_wall_ghost_option(CLI::App& app, WallGradientGhost& ghost) {
  const std::map<std::string, WallGradientGhost> names(std::begin(wall_gradient_ghost_names),
                                                       std::end(wall_gradient_ghost_names));
  return app
      .add_option("--wall-ghost", ghost, "slip-wall ghosts of the gradients: mirror or tangential (cfd/residual.hpp)")
      ->transform(CLI::CheckedTransformer(names).description(""))
      ->type_name("NAME")
      ->default_str(std::string(wall_gradient_ghost_name(ghost)));
}

}  // namespace cfd
