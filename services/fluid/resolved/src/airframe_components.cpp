// The airframe's wall loads per component; see resolved/airframe_components.hpp.

#include "resolved/airframe_components.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace flight::resolved {

namespace {

// Distance of a point from a convex solid's surface given its per-axis excesses (negative
// inside): the exact distance of an axis-aligned box or a capped cylinder in its local axes.
template <class Excess>
double box_like_distance(const Excess& excess) {
  const double outside = excess.cwiseMax(0.0).norm();
  return outside > 0.0 ? outside : -excess.maxCoeff();
}

}  // namespace

double distance_to_surface(const Solid& solid, const Eigen::Vector3d& point_m) {
  const Eigen::Vector3d d = point_m - solid.center_m;
  switch (solid.kind) {
    case Solid::Kind::box: {
      return box_like_distance(Eigen::Vector3d(d.cwiseAbs() - 0.5 * solid.size_m));
    }
    case Solid::Kind::cylinder: {
      const Eigen::Vector3d axis = solid.axis.normalized();
      const double along = d.dot(axis);
      const double radial = (d - along * axis).norm();
      return box_like_distance(Eigen::Vector2d(radial - solid.size_m.x(), std::abs(along) - 0.5 * solid.size_m.y()));
    }
    case Solid::Kind::ellipsoid: {
      const Eigen::Vector3d scaled = d.cwiseQuotient(solid.size_m);
      const double k = scaled.norm();
      if (k == 0.0) return solid.size_m.minCoeff();  // the centre: its nearest surface point
      // f = k - 1, grad f = x / (a^2 k): the first-order distance |f| / |grad f|.
      const double gradient = d.cwiseQuotient(solid.size_m.cwiseProduct(solid.size_m)).norm() / k;
      return std::abs(k - 1.0) / gradient;
    }
  }
  throw std::invalid_argument("distance_to_surface: unknown solid kind");
}

std::string component_group(const Solid& solid, std::size_t index) {
  if (solid.kind == Solid::Kind::ellipsoid) return "fuselage";
  std::string lower = solid.name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("nacelle") != std::string::npos) return "nacelles";
  if (lower.find("skid") != std::string::npos) return "skids";
  if (lower.find("arm") != std::string::npos) return "arms";
  return solid.name.empty() ? "solid " + std::to_string(index) : solid.name;
}

std::vector<Solid> solids_in_body_frame(std::span<const Solid> solids, const Eigen::Vector3d& center_of_mass_m) {
  std::vector<Solid> body(solids.begin(), solids.end());
  for (Solid& s : body) s.center_m -= center_of_mass_m;
  return body;
}

AirframeSplit split_airframe(std::span<const Solid> solids, std::span<const WallFaceForce> faces,
                             double max_distance_m) {
  if (solids.empty()) throw std::invalid_argument("split_airframe: no airframe solids");
  AirframeSplit split;
  std::map<std::string, std::size_t> group_of_name;
  std::vector<std::size_t> group_of_solid;
  for (std::size_t s = 0; s < solids.size(); ++s) {
    split.solids.push_back({solids[s].name.empty() ? "solid " + std::to_string(s) : solids[s].name, {}, 0});
    const std::string group = component_group(solids[s], s);
    const auto [it, added] = group_of_name.emplace(group, split.groups.size());
    if (added) split.groups.push_back({group, {}, 0});
    group_of_solid.push_back(it->second);
  }
  split.face_solid.reserve(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t which = 0;
    for (std::size_t s = 0; s < solids.size(); ++s) {
      const double d = distance_to_surface(solids[s], faces[f].centroid_m);
      if (d < nearest) {
        nearest = d;
        which = s;
      }
    }
    if (!(nearest <= max_distance_m)) {
      std::ostringstream message;
      message << "split_airframe: wall face " << f << " at [" << faces[f].centroid_m.transpose() << "] m lies "
              << nearest << " m from the nearest airframe solid (\"" << split.solids[which].name
              << "\"), more than " << max_distance_m << " m: not this airframe's wall";
      throw std::invalid_argument(message.str());
    }
    split.worst_distance_m = std::max(split.worst_distance_m, nearest);
    split.face_solid.push_back(static_cast<int>(which));
    split.solids[which].force_N += faces[f].force_N;
    ++split.solids[which].faces;
    split.total_N += faces[f].force_N;
  }
  for (std::size_t s = 0; s < solids.size(); ++s) {
    split.groups[group_of_solid[s]].force_N += split.solids[s].force_N;
    split.groups[group_of_solid[s]].faces += split.solids[s].faces;
  }
  return split;
}

SteadyWindow::SteadyWindow(int window, double tolerance, double floor)
    : window_(window), tolerance_(tolerance), floor_(floor) {
  if (window < 2) throw std::invalid_argument("steady window: expected at least 2 values, found " + std::to_string(window));
  if (!(tolerance > 0.0)) throw std::invalid_argument("steady tolerance: expected > 0, found " + std::to_string(tolerance));
  if (!(floor > 0.0)) throw std::invalid_argument("steady floor: expected > 0, found " + std::to_string(floor));
}

void SteadyWindow::add(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("steady window: a value that is not finite");
  values_.push_back(value);
}

double SteadyWindow::mean() const {
  const std::size_t n = std::min(values_.size(), static_cast<std::size_t>(window_));
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t i = values_.size() - n; i < values_.size(); ++i) sum += values_[i];
  return sum / static_cast<double>(n);
}

double SteadyWindow::relative_span() const {
  if (values_.size() < static_cast<std::size_t>(window_)) return std::numeric_limits<double>::infinity();
  const auto first = values_.end() - window_;
  const auto [lo, hi] = std::minmax_element(first, values_.end());
  return (*hi - *lo) / std::max(std::abs(mean()), floor_);
}

bool SteadyWindow::steady() const { return relative_span() <= tolerance_; }

}  // namespace flight::resolved
