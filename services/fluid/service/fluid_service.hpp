#pragma once
// The fluid role. Driven by RotorCommand (STYLE.md 3); the VehicleState of the same step
// comes first in the lock-step and is taken with it.
//   in:  VehicleState (dynamics), RotorCommand (autopilot)
//   out: BodyLoads (every step), FluidStatus (every step)
#include "service/service.hpp"

#include "fluid/loads.hpp"
#include "resolved/resolved_flow.hpp"
#include "flight/vehicle.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <span>

namespace flight::fluid_service {

// One fidelity of the fluid (DESIGN.md section 5): loads for a state and rotor speeds.
class Fidelity {
 public:
  virtual ~Fidelity() = default;
  virtual fluid::AeroLoads compute(const fluid::BodyMotion& motion,
                                   std::span<const double> rotor_speed_rad_s, double time_s) = 0;
  virtual const char* name() const = 0;
  virtual std::uint32_t inner_iterations() const { return 0; }
  virtual double residual_initial() const { return 0.0; }
  virtual double residual_final() const { return 0.0; }
  // A line for the end of the flight's log (the resolved flow's inner iterations), "" for none.
  virtual std::string summary() const { return ""; }
  // What a checkpoint holds to continue the flow from a step (service/checkpoint.hpp);
  // a stateless fidelity (bemt) saves nothing.
  // blob_path: where a fidelity with much state (the resolved flow) may write it in binary.
  virtual nlohmann::json save(const std::string& /*blob_path*/) const { return nlohmann::json::object(); }
  virtual void restore(const nlohmann::json& /*saved*/, const std::string& /*blob_path*/) {}
};

// --fidelity bemt or resolved (with the CFD options, resolved/resolved_flow.hpp).
std::unique_ptr<Fidelity> make_fidelity(const service::ServiceOptions& options, const resolved::ResolvedOptions& cfd = {});

// The fluid's own flags: the CFD options of --fidelity resolved.
void add_resolved_flags(CLI::App& app, resolved::ResolvedOptions& options);

// Refuses a command whose speeds lie outside each rotor's propeller limits (ConfigError-free:
// a LockstepError naming the rotor, the speed and the limits), so it is never flown.
void check_rotor_speeds(const Vehicle& vehicle, const msg::RotorCommand& command);

// Copies loads into the message (rotor arrays in RotorCommand order).
msg::BodyLoads to_message(std::uint64_t step, double time_s, const fluid::AeroLoads& loads);

std::uint64_t run(const service::ServiceOptions& options, bus::Participant& participant,
                  const resolved::ResolvedOptions& cfd = {});

}  // namespace flight::fluid_service
