// The inner iterations' report and summary; see resolved/convergence.hpp.

#include "resolved/convergence.hpp"

#include <algorithm>
#include <cstdio>

namespace flight::resolved {
namespace {

double residual_ratio(double initial, double final_residual) {
  return initial > 0.0 ? final_residual / initial : 0.0;
}

}  // namespace

double StepConvergence::drop() const { return residual_ratio(residual_initial, residual_final); }

void StepConvergence::add(const cfd::IterationReport& r) {
  // The bus step is as converged as its least converged sub-step.
  if (sub_steps == 0 || residual_ratio(r.first_residual, r.last_residual) > drop()) {
    residual_initial = r.first_residual;
    residual_final = r.last_residual;
  }
  ++sub_steps;
  inner_iterations += r.iterations;
  hit_cap = hit_cap || !r.converged;
  interface_update_s += r.interface_update_s;
}

void ConvergenceSummary::add(const StepConvergence& step) {
  total_iterations_ += step.inner_iterations;
  total_sub_steps_ += step.sub_steps;
  if (step.hit_cap) ++capped_steps_;
  drops_.push_back(step.drop());
}

double ConvergenceSummary::mean_iterations() const {
  return drops_.empty() ? 0.0 : static_cast<double>(total_iterations_) / static_cast<double>(drops_.size());
}

double ConvergenceSummary::median_drop() const {
  if (drops_.empty()) return 0.0;
  std::vector<double> sorted = drops_;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

double ConvergenceSummary::worst_drop() const {
  return drops_.empty() ? 0.0 : *std::max_element(drops_.begin(), drops_.end());
}

std::string ConvergenceSummary::text() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "%ld steps, %ld inner iterations (%.1f per step, %.2f sub-steps per step), %ld steps at the cap, "
                "residual drop median %.2e, worst %.2e",
                steps(), total_iterations_, mean_iterations(),
                drops_.empty() ? 0.0 : static_cast<double>(total_sub_steps_) / static_cast<double>(drops_.size()),
                capped_steps_, median_drop(), worst_drop());
  return line;
}

}  // namespace flight::resolved
