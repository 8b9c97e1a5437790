#include "flight/scenario.hpp"

#include "flight/frames.hpp"
#include "flight/json_config.hpp"

#include <cmath>

namespace flight {

unsigned long long Scenario::step_count() const {
  return static_cast<unsigned long long>(std::llround(end_time_s / time_step_s));
}

namespace {

FlightPlan read_plan(ConfigNode node) {
  FlightPlan plan;
  const std::string kind = node.choice("kind", {"turn", "hover"});
  plan.kind = kind == "turn" ? FlightPlan::Kind::turn : FlightPlan::Kind::hover;
  if (plan.kind == FlightPlan::Kind::turn) {
    plan.target_speed_m_s = kmh_to_ms(node.number("target_speed_kmh", 1.0, 300.0, "km/h"));
    plan.speed_tolerance_m_s = kmh_to_ms(node.number("speed_tolerance_kmh", 0.01, 50.0, "km/h"));
    plan.bank_rad = deg_to_rad(node.number("bank_deg", -89.0, 89.0, "deg"));
    if (plan.bank_rad == 0.0) node.fail("bank_deg", "a turn needs a non-zero bank angle");
    plan.turn_heading_rad = deg_to_rad(node.number("turn_heading_deg", 1.0, 360.0, "deg"));
  }
  plan.pitch_limit_rad = deg_to_rad(node.number_or("pitch_limit_deg", 15.0, 1.0, 60.0, "deg"));
  node.finish();
  return plan;
}

}  // namespace

Scenario load_scenario(const std::string& path) {
  ConfigNode root = ConfigNode::load_file(path);
  Scenario s;
  s.source_file = path;
  s.name = root.string("name");
  if (s.name.empty() || s.name.size() > 64) root.fail("name", "expected 1 to 64 characters");
  root.string_or("description", "");  // for people: why the scenario is what it is
  s.time_step_s = root.number("time_step_s", 1e-6, 0.1, "s");
  s.end_time_s = root.number("end_time_s", 0.0, 3600.0, "s");
  s.air_density_kg_m3 = root.number_or("air_density_kg_m3", 1.2, 0.1, 2.0, "kg/m^3");
  s.gravity_m_s2 = root.number_or("gravity_m_s2", standard_gravity, 0.0, 30.0, "m/s^2");
  if (root.has("initial_position_m")) {
    const auto p = root.vector3("initial_position_m", -1e6, 1e6, "m");
    s.initial_position_m = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  s.plan = read_plan(root.object("plan"));
  root.finish();
  return s;
}

}  // namespace flight
