#include "bemt/bemt_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "bemt/inflow.hpp"

namespace bemt {

namespace {

constexpr double pi = std::numbers::pi;

void check_propeller(const flight::Propeller& p) {
  const bool usable = p.radius_m > 0.0 && p.hub_radius_m >= 0.0 && p.hub_radius_m < p.radius_m &&
                      p.blade_count >= 1 && p.root_chord_m > 0.0 && p.tip_chord_m > 0.0;
  if (!usable) {
    throw std::invalid_argument(
        "propeller '" + p.name +
        "': needs 0 <= hub radius < radius, at least one blade and positive chords");
  }
}

// A unit vector in the disk plane of `axis`, fixed for the rotor (azimuth origin in still air).
Eigen::Vector3d perpendicular_unit(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d seed =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return (seed - seed.dot(axis) * axis).normalized();
}

double linear(double root_value, double tip_value, double fraction) {
  return root_value + (tip_value - root_value) * fraction;
}

// arctan(t) for |t| <= 1/4 by its Taylor series to t^15 (error below 3.5e-12 rad): the
// attached-flow elements, where the library atan2 would dominate the cost of the model.
double small_arctan(double t) {
  const double t2 = t * t;
  const double high = 1.0 / 9.0 + t2 * (-1.0 / 11.0 + t2 * (1.0 / 13.0 - t2 * (1.0 / 15.0)));
  return t * (1.0 + t2 * (-1.0 / 3.0 + t2 * (1.0 / 5.0 + t2 * (-1.0 / 7.0 + t2 * high))));
}

// Incidence from zero lift, theta' - phi, in [-pi/2, pi/2), of an element with pitch theta'
// above zero lift (given by its cosine and sine) in the flow U_T, U_P whose inflow angle is
// phi = atan2(U_P, U_T): the flow components in chord axes are
// U cos(theta' - phi) = cos theta' U_T + sin theta' U_P and U sin(theta' - phi) = sin theta' U_T -
// cos theta' U_P.
double incidence_from_zero_lift(double pitch_cos, double pitch_sin, double ut, double up) {
  const double along_chord = pitch_cos * ut + pitch_sin * up;
  const double across_chord = pitch_sin * ut - pitch_cos * up;
  if (along_chord > 0.0 && std::abs(across_chord) <= 0.25 * along_chord)
    return small_arctan(across_chord / along_chord);
  const double incidence = std::atan2(across_chord, along_chord);  // (-pi, pi]
  // A section repeats every half turn beyond attached flow (airfoil.hpp).
  if (incidence >= 0.5 * pi) return incidence - pi;
  if (incidence < -0.5 * pi) return incidence + pi;
  return incidence;
}

struct ResidualAndSlope {
  double residual = 0.0;
  double slope = 0.0;
};

// Root of an increasing function by Newton steps kept inside the bracket that the signs seen
// so far define (bisection when a step leaves it, doubling search steps while one side is
// open). Stops when a step is below `tolerance` and returns the last point evaluated, so the
// caller's state from that evaluation belongs to the returned root. Counts evaluations.
template <class Function>
double solve_increasing(Function&& evaluate, double start, double search_step, double tolerance,
                        int max_evaluations, int& evaluations) {
  double x = start;
  double below = -std::numeric_limits<double>::infinity();
  double above = std::numeric_limits<double>::infinity();
  evaluations = 0;
  while (evaluations < max_evaluations) {
    const ResidualAndSlope f = evaluate(x);
    ++evaluations;
    if (f.residual == 0.0) break;
    (f.residual > 0.0 ? above : below) = x;
    double next =
        f.slope > 0.0 ? x - f.residual / f.slope : std::numeric_limits<double>::quiet_NaN();
    if (!(std::isfinite(next) && next > below && next < above)) {
      if (std::isfinite(below) && std::isfinite(above)) {
        next = 0.5 * (below + above);
      } else {
        next = x + (f.residual > 0.0 ? -search_step : search_step);
        search_step *= 2.0;
      }
    }
    if (std::abs(next - x) <= tolerance) break;
    x = next;
  }
  return x;
}

}  // namespace

BemtModel::BemtModel(const flight::Vehicle& vehicle, double air_density_kg_m3,
                     BemtSettings settings)
    : vehicle_(vehicle), air_density_(air_density_kg_m3), settings_(settings) {
  if (!(air_density_ > 0.0)) throw std::invalid_argument("bemt: air density must be positive");
  if (settings_.radial_stations < 1 || settings_.azimuth_stations < 1 ||
      settings_.max_inflow_iterations < 1) {
    throw std::invalid_argument("bemt: station and iteration counts must be positive");
  }
  const SectionConstants& section = settings_.section;
  if (!(section.lift_slope_per_rad > 0.0 && section.max_lift_coefficient > 0.0 &&
        section.max_lift_coefficient / section.lift_slope_per_rad < 0.25 * pi)) {
    throw std::invalid_argument(
        "bemt: section needs a positive lift slope and stall (cl_max / slope) below 45 deg");
  }
  group_azimuth_stations(settings_.azimuth_stations);

  for (std::size_t k = 0; k < vehicle_.rotors.size(); ++k) rotors_.push_back(make_disk(k));
  if (settings_.coaxial_interference) pair_coaxial_rotors();
}

// One rotor's blade discretised once: midpoint stations from hub to tip, linear chord and twist.
BemtModel::RotorDisk BemtModel::make_disk(std::size_t rotor_index) const {
  const int azimuths = settings_.azimuth_stations;
  const flight::Rotor& rotor = vehicle_.rotors.at(rotor_index);
  const flight::Propeller& propeller = vehicle_.propeller_of(rotor);
  check_propeller(propeller);
  if (rotor.axis.norm() == 0.0)
    throw std::invalid_argument("rotor '" + rotor.name + "': zero axis");
  RotorDisk disk;
  disk.axis_body = rotor.axis.normalized();
  disk.in_plane_reference = perpendicular_unit(disk.axis_body);
  disk.hub_body_m = vehicle_.rotor_position_body(rotor_index);
  disk.spin = rotor.spin >= 0 ? 1 : -1;
  disk.radius_m = propeller.radius_m;
  disk.disk_area_m2 = pi * propeller.radius_m * propeller.radius_m;
  disk.polar = naca_four_digit_polar(propeller.section, settings_.section);

  const int stations = settings_.radial_stations;
  const double span = propeller.radius_m - propeller.hub_radius_m;
  const double width = span / stations;  // [m] dr
  for (int i = 0; i < stations; ++i) {
    const double fraction = (i + 0.5) / stations;  // from hub to tip
    const double chord = linear(propeller.root_chord_m, propeller.tip_chord_m, fraction);
    const double twist = linear(propeller.root_twist_deg, propeller.tip_twist_deg, fraction);
    disk.station_radius_m.push_back(propeller.hub_radius_m + fraction * span);
    disk.station_pitch_rad.push_back((propeller.collective_deg + twist) * pi / 180.0);
    disk.station_load_scale.push_back(0.5 * air_density_ * chord * width * propeller.blade_count /
                                      azimuths);
    const double r = disk.station_radius_m.back();
    const double q = disk.station_load_scale.back();
    const double pitch_above_zero_lift =
        disk.station_pitch_rad.back() - disk.polar.zero_lift_angle_rad();
    disk.station_pitch_cos.push_back(std::cos(pitch_above_zero_lift));
    disk.station_pitch_sin.push_back(std::sin(pitch_above_zero_lift));
    disk.guess_pitch_r2 += q * pitch_above_zero_lift * r * r;
    disk.guess_pitch += q * pitch_above_zero_lift;
    disk.guess_r += q * r;
  }
  return disk;
}

// Midpoint stations psi_j = (j + 1/2) 2 pi / N. For even N, psi_j and pi - psi_j (station
// N/2 - 1 - j) share their sine and have opposite cosines, so they form one group.
void BemtModel::group_azimuth_stations(int azimuths) {
  auto azimuth = [azimuths](int j) { return (j + 0.5) * 2.0 * pi / azimuths; };
  std::vector<bool> taken(static_cast<std::size_t>(azimuths), false);
  for (int j = 0; j < azimuths; ++j) {
    if (taken[static_cast<std::size_t>(j)]) continue;
    const int mirror =
        azimuths % 2 == 0 ? ((azimuths / 2 - 1 - j) % azimuths + azimuths) % azimuths : j;
    AzimuthGroup group;
    group.sine = std::sin(azimuth(j));
    group.stations = mirror == j ? 1.0 : 2.0;
    group.cosine_sum = std::cos(azimuth(j)) + (mirror == j ? 0.0 : std::cos(azimuth(mirror)));
    taken[static_cast<std::size_t>(j)] = taken[static_cast<std::size_t>(mirror)] = true;
    azimuth_groups_.push_back(group);
  }
  axisymmetric_group_ = AzimuthGroup{0.0, static_cast<double>(azimuths), 0.0};
}

void BemtModel::pair_coaxial_rotors() {
  const std::vector<flight::Rotor>& rotors = vehicle_.rotors;
  for (std::size_t lower = 0; lower < rotors.size(); ++lower) {
    if (rotors[lower].level != 1) continue;
    for (std::size_t upper = 0; upper < rotors.size(); ++upper) {
      if (rotors[upper].unit != rotors[lower].unit || rotors[upper].level != 0) continue;
      const RotorDisk& top = rotors_[upper];
      RotorDisk& bottom = rotors_[lower];
      const double spacing = (top.hub_body_m - bottom.hub_body_m).dot(top.axis_body);  // [m]
      const bool coaxial = top.axis_body.dot(bottom.axis_body) > 0.999 && spacing > 0.0;
      if (!coaxial) continue;
      bottom.upper_rotor = static_cast<int>(upper);
      bottom.spacing_below_upper_m = spacing;
    }
  }
}

BemtModel::HubFlow BemtModel::hub_flow(const RotorDisk& disk,
                                       const fluid::BodyMotion& motion) const {
  // Still air: the air moves relative to the hub at minus the hub's own velocity.
  const Eigen::Vector3d body_velocity = motion.orientation.conjugate() * motion.velocity_world;
  const Eigen::Vector3d hub_velocity =
      body_velocity + motion.angular_velocity_body.cross(disk.hub_body_m);
  const Eigen::Vector3d air = -hub_velocity;
  HubFlow flow;
  flow.axial_m_s = -air.dot(disk.axis_body);
  const Eigen::Vector3d edgewise = air + flow.axial_m_s * disk.axis_body;
  flow.in_plane_m_s = edgewise.norm();
  flow.in_plane_direction = flow.in_plane_m_s > 0.0 ? Eigen::Vector3d(edgewise / flow.in_plane_m_s)
                                                    : disk.in_plane_reference;
  return flow;
}

// Blade elements at uniform axial inflow U_P (free stream + induced + slipstream). With the
// azimuth psi measured from the edgewise flow direction e1 and e2 = axis x e1, an element at
// radius r sees U_T = Omega r + spin V_t sin(psi) and U_P; lift and drag per unit span
// rho/2 U^2 c (cl, cd) give dT = q U (cl U_T - cd U_P) along the axis and the in-plane force
// dF = q U (cl U_P + cd U_T) against the blade's motion, q = rho/2 c dr blades / azimuths.
BemtModel::DiskSums BemtModel::integrate_disk(const RotorDisk& disk, double speed_rad_s,
                                              const HubFlow& flow, double axial_inflow_m_s) const {
  DiskSums sums;
  const double up = axial_inflow_m_s;
  const std::size_t stations = disk.station_radius_m.size();
  // In still air every azimuth sees the same flow; otherwise an element's loads depend on the
  // azimuth only through sin(psi), so each group of stations with one sine is done once.
  const bool edgewise_flow = flow.in_plane_m_s > 0.0;
  const std::size_t groups = edgewise_flow ? azimuth_groups_.size() : 1;
  for (std::size_t g = 0; g < groups; ++g) {
    const AzimuthGroup& group = edgewise_flow ? azimuth_groups_[g] : axisymmetric_group_;
    const double edgewise = disk.spin * flow.in_plane_m_s * group.sine;
    double thrust = 0.0, thrust_per_inflow = 0.0, moment_arm_thrust = 0.0, drag = 0.0, torque = 0.0;
    for (std::size_t i = 0; i < stations; ++i) {
      const double r = disk.station_radius_m[i];
      const double ut = speed_rad_s * r + edgewise;
      const double speed_squared = ut * ut + up * up;
      if (speed_squared == 0.0) continue;
      const double speed = std::sqrt(speed_squared);
      const double inverse_speed = 1.0 / speed;
      const SectionCoefficients c = disk.polar.at_incidence(
          incidence_from_zero_lift(disk.station_pitch_cos[i], disk.station_pitch_sin[i], ut, up));
      const double q = disk.station_load_scale[i];
      const double axial_coefficient = c.lift * ut - c.drag * up;
      const double element_thrust = q * speed * axial_coefficient;
      const double element_drag = q * speed * (c.lift * up + c.drag * ut);
      // d alpha / d U_P = -U_T / U^2.
      const double angle_per_inflow = -ut * inverse_speed * inverse_speed;
      const double coefficient_per_inflow =
          angle_per_inflow * (c.lift_per_angle * ut - c.drag_per_angle * up) - c.drag;
      thrust += element_thrust;
      thrust_per_inflow +=
          q * (up * inverse_speed * axial_coefficient + speed * coefficient_per_inflow);
      moment_arm_thrust += element_thrust * r;
      drag += element_drag;
      torque += element_drag * r;
    }
    const double w = group.stations;
    sums.thrust_N += w * thrust;
    sums.thrust_per_inflow += w * thrust_per_inflow;
    sums.shaft_torque_Nm += w * torque;
    // Lift-asymmetry moment sum dT r (sin psi e1 - cos psi e2); drag force sum -dF t, with the
    // blade's direction of motion t = spin (cos psi e2 - sin psi e1).
    sums.hub_moment_along_flow += w * group.sine * moment_arm_thrust;
    sums.hub_moment_across_flow -= group.cosine_sum * moment_arm_thrust;
    sums.in_plane_force_along_flow += disk.spin * w * group.sine * drag;
    sums.in_plane_force_across_flow -= disk.spin * group.cosine_sum * drag;
  }
  return sums;
}

// Start of the inflow Newton: the same momentum balance against the small-angle, drag-free
// blade-element thrust, which is linear in U_P (see RotorDisk). Cheap: no blade elements.
double BemtModel::first_inflow_guess(const RotorDisk& disk, double speed_rad_s, const HubFlow& flow,
                                     double axial_m_s) const {
  const double scale = disk.polar.constants().lift_slope_per_rad * settings_.azimuth_stations;
  const double thrust_at_zero_inflow =
      scale * (speed_rad_s * speed_rad_s * disk.guess_pitch_r2 +
               0.5 * flow.in_plane_m_s * flow.in_plane_m_s * disk.guess_pitch);
  const double thrust_per_inflow = scale * std::abs(speed_rad_s) * disk.guess_r;
  const double momentum_scale = 2.0 * air_density_ * disk.disk_area_m2;
  auto balance = [&](double induced) {
    const double mass_flow = mass_flow_velocity(flow.in_plane_m_s, axial_m_s, induced);
    const double thrust = thrust_at_zero_inflow - thrust_per_inflow * (axial_m_s + induced);
    return ResidualAndSlope{
        momentum_scale * induced * mass_flow - thrust,
        momentum_scale * (mass_flow + induced * mass_flow_velocity_per_induced(
                                                    flow.in_plane_m_s, axial_m_s, induced)) +
            thrust_per_inflow};
  };
  const double reference_speed =
      std::abs(speed_rad_s) * disk.radius_m + std::abs(axial_m_s) + flow.in_plane_m_s;
  int evaluations = 0;
  return solve_increasing(balance, 0.0, 0.05 * reference_speed + 1e-3,
                          1e-6 * (reference_speed + 1e-3), 60, evaluations);
}

RotorSolution BemtModel::solve_rotor(const RotorDisk& disk, double speed_rad_s, const HubFlow& flow,
                                     double slipstream_m_s, double overlap_fraction) const {
  // The slipstream of an upper rotor enters like a climb velocity (README.md).
  const double axial = flow.axial_m_s + slipstream_m_s;
  const double momentum_scale = 2.0 * air_density_ * disk.disk_area_m2;  // [kg/m] T = 2 rho A v V'
  const double reference_speed =
      std::abs(speed_rad_s) * disk.radius_m + std::abs(axial) + flow.in_plane_m_s;

  // F(v) = 2 rho A v V'(v) - T_BET(v) increases with v: the momentum side strictly
  // (inflow.hpp), the blade side falls as inflow unloads the blades.
  DiskSums sums;
  auto balance = [&](double induced) {
    sums = integrate_disk(disk, speed_rad_s, flow, axial + induced);
    const double mass_flow = mass_flow_velocity(flow.in_plane_m_s, axial, induced);
    return ResidualAndSlope{
        momentum_scale * induced * mass_flow - sums.thrust_N,
        momentum_scale * (mass_flow + induced * mass_flow_velocity_per_induced(flow.in_plane_m_s,
                                                                               axial, induced)) -
            sums.thrust_per_inflow};
  };
  const double start = first_inflow_guess(disk, speed_rad_s, flow, axial);
  int passes = 0;
  const double induced =
      solve_increasing(balance, start, std::max(std::abs(start), 0.05 * reference_speed + 1e-3),
                       settings_.inflow_tolerance * std::max(reference_speed, 1e-6),
                       settings_.max_inflow_iterations, passes);

  RotorSolution solution;
  solution.thrust_N = sums.thrust_N;
  solution.shaft_torque_Nm = sums.shaft_torque_Nm;
  solution.induced_velocity_m_s = induced;
  solution.slipstream_velocity_m_s = slipstream_m_s;
  solution.overlap_fraction = overlap_fraction;
  solution.axial_velocity_m_s = flow.axial_m_s;
  solution.in_plane_velocity_m_s = flow.in_plane_m_s;
  const Eigen::Vector3d along = flow.in_plane_direction;
  const Eigen::Vector3d across = disk.axis_body.cross(along);
  solution.in_plane_force_body =
      sums.in_plane_force_along_flow * along + sums.in_plane_force_across_flow * across;
  solution.hub_moment_body =
      sums.hub_moment_along_flow * along + sums.hub_moment_across_flow * across;
  solution.inflow_iterations = passes;
  return solution;
}

std::vector<RotorSolution> BemtModel::solve_rotors(
    const fluid::BodyMotion& motion, std::span<const double> rotor_speed_rad_s) const {
  if (rotor_speed_rad_s.size() != rotors_.size()) {
    throw std::invalid_argument("bemt: got " + std::to_string(rotor_speed_rad_s.size()) +
                                " rotor speeds for " + std::to_string(rotors_.size()) + " rotors");
  }
  std::vector<RotorSolution> solutions(rotors_.size());
  std::vector<HubFlow> flows;
  flows.reserve(rotors_.size());
  for (const RotorDisk& disk : rotors_) flows.push_back(hub_flow(disk, motion));
  // Isolated and upper rotors first, then the lower rotors in their wakes.
  for (std::size_t k = 0; k < rotors_.size(); ++k) {
    if (rotors_[k].upper_rotor >= 0) continue;
    solutions[k] = solve_rotor(rotors_[k], rotor_speed_rad_s[k], flows[k], 0.0, 0.0);
  }
  for (std::size_t k = 0; k < rotors_.size(); ++k) {
    const RotorDisk& disk = rotors_[k];
    if (disk.upper_rotor < 0) continue;
    const std::size_t upper = static_cast<std::size_t>(disk.upper_rotor);
    const double upper_induced = solutions[upper].induced_velocity_m_s;
    const double displacement =
        wake_displacement(disk.spacing_below_upper_m, flows[upper].in_plane_m_s,
                          flows[upper].axial_m_s, upper_induced);
    const double overlap =
        coaxial_overlap_fraction(rotors_[upper].radius_m, disk.radius_m, displacement);
    const double reach = upper_wake_reach(flows[upper].axial_m_s, upper_induced);
    // Fully contracted upper wake: twice the upper induced velocity, averaged over the lower disk.
    const double slipstream = overlap * reach * 2.0 * upper_induced;
    solutions[k] = solve_rotor(disk, rotor_speed_rad_s[k], flows[k], slipstream, overlap);
  }
  return solutions;
}

Eigen::Vector3d BemtModel::fuselage_drag_body(const Eigen::Vector3d& velocity_body_m_s) const {
  const flight::FuselageDrag& drag = vehicle_.fuselage_drag;
  const double speed = velocity_body_m_s.norm();
  return (-0.5 * air_density_ * speed) *
         velocity_body_m_s.cwiseProduct(drag.drag_coefficient).cwiseProduct(drag.area_m2);
}

fluid::AeroLoads BemtModel::compute(const fluid::BodyMotion& motion,
                                    std::span<const double> rotor_speed_rad_s) const {
  const std::vector<RotorSolution> solutions = solve_rotors(motion, rotor_speed_rad_s);
  const Eigen::Matrix3d body_to_world = motion.orientation.normalized().toRotationMatrix();
  fluid::AeroLoads loads;

  const Eigen::Vector3d velocity_body = body_to_world.transpose() * motion.velocity_world;
  loads.fuselage_force_world = body_to_world * fuselage_drag_body(velocity_body);
  loads.fuselage_torque_body = Eigen::Vector3d::Zero();  // applied at the centre of mass
  loads.force_world = loads.fuselage_force_world;
  loads.torque_body = loads.fuselage_torque_body;

  for (std::size_t k = 0; k < rotors_.size(); ++k) {
    const RotorDisk& disk = rotors_[k];
    const RotorSolution& rotor = solutions[k];
    const Eigen::Vector3d force_body = rotor.thrust_N * disk.axis_body + rotor.in_plane_force_body;
    // Reaction of the shaft torque on the airframe: the aerodynamic torque -spin Q axis that
    // resists the rotor's spin reaches the body through the motor.
    const Eigen::Vector3d torque_body = disk.hub_body_m.cross(force_body) + rotor.hub_moment_body -
                                        disk.spin * rotor.shaft_torque_Nm * disk.axis_body;
    loads.rotor_force_world.push_back(body_to_world * force_body);
    loads.rotor_torque_body.push_back(torque_body);
    loads.rotor_thrust_N.push_back(rotor.thrust_N);
    loads.rotor_shaft_torque_Nm.push_back(rotor.shaft_torque_Nm);
    loads.force_world += loads.rotor_force_world.back();
    loads.torque_body += torque_body;
  }
  return loads;
}

}  // namespace bemt
