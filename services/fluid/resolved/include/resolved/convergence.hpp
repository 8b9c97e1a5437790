#pragma once
// What the inner (pseudo-time) iterations of the resolved flow did (issue 10 item 3): per bus
// step, over the fluid sub-steps it took (resolved/resolved_flow.hpp, max_rotor_angle_deg), and
// as a summary over a run, for FluidStatus, fluid.log and the rig's output.
//   in:  cfd::IterationReport of every fluid sub-step
//   out: per bus step the iterations summed, the residual drop of the sub-step that fell least
//        and whether a sub-step ended at the cap; per run the totals, the mean, the steps at the
//        cap and the median and worst drop
//
// The residual drop of a sub-step is its last RMS density residual over its first
// (cfd/solver.hpp). A sub-step "hit the cap" when its march ran out of iterations before the
// drop it was asked for (IterationReport::converged false), so a step that hit the cap is
// exactly a step whose worst drop is above the requested one.

#include "cfd/solver.hpp"

#include <string>
#include <vector>

namespace flight::resolved {

struct StepConvergence {
  int sub_steps = 0;                // [-] fluid steps of this bus step
  int inner_iterations = 0;         // [-] pseudo-time iterations, summed over the sub-steps
  double residual_initial = 0.0;    // [-] first RMS density residual of the sub-step that fell least
  double residual_final = 0.0;      // [-] its last one
  bool hit_cap = false;             // a sub-step ended at the iteration cap short of its drop
  double interface_update_s = 0.0;  // [s] wall time of the sliding-interface updates, summed

  // residual_final / residual_initial (0 for a residual that was zero from the start).
  double drop() const;
  void add(const cfd::IterationReport& sub_step);
};

class ConvergenceSummary {
 public:
  void add(const StepConvergence& step);
  long steps() const { return static_cast<long>(drops_.size()); }
  long total_iterations() const { return total_iterations_; }
  long total_sub_steps() const { return total_sub_steps_; }
  long capped_steps() const { return capped_steps_; }
  double mean_iterations() const;  // [-] per bus step
  double median_drop() const;      // [-] of the steps' drops (StepConvergence::drop)
  double worst_drop() const;       // [-] the largest
  // One line: "N steps, T inner iterations (M per step, S sub-steps), C steps at the cap,
  // residual drop median X, worst Y".
  std::string text() const;

 private:
  long total_iterations_ = 0, total_sub_steps_ = 0, capped_steps_ = 0;
  std::vector<double> drops_;
};

}  // namespace flight::resolved
