#pragma once
// The airframe's wall loads per component (issue 10 item 6, the airframe study): the mesh has
// the whole airframe as one wall patch ("fuselage", the fused union of the airframe solids:
// geometry/vehicle_geometry.hpp), so each of its faces is given to the airframe solid whose
// analytic surface lies nearest to the face's centroid, and the faces' gauge pressure forces
// are summed per solid and per group of solids (fuselage body, arms, nacelles, skids, others).
// A study tool's split, not the flight's: the flight's loads stay the patch's total.
//   in:  the vehicle's airframe solids (body frame: the file's shifted by the centre of mass),
//        the wall faces' centroids [m] and forces [N] (body frame)
//   out: each solid's and each group's force [N] and face count, and the total [N]
//
// The groups come from the solids' names in the vehicle file: an ellipsoid is "fuselage", a name
// with "arm" is "arms", with "nacelle" "nacelles", with "skid" "skids"; any other solid is a
// group of its own name (or "solid <i>"). Nearest by the unsigned distance to each solid's
// surface (exact for the box and the capped cylinder, the first-order distance |f| / |grad f|
// of f = |x / a| - 1 for the ellipsoid, exact on its surface). A face nearer to no solid than
// max_distance_m is refused: the patch is not that airframe.

#include "flight/vehicle.hpp"

#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

namespace flight::resolved {

// Unsigned distance [m] from point_m to the surface of the solid (both in one frame).
double distance_to_surface(const Solid& solid, const Eigen::Vector3d& point_m);

// The group a solid's loads are summed into (above).
std::string component_group(const Solid& solid, std::size_t index);

struct WallFaceForce {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();  // [m] body frame
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();     // [N] body frame, the fluid on the wall
};

struct ComponentForce {
  std::string name;                                   // the solid's name, or the group's
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // [N] body frame
  std::size_t faces = 0;
};

struct AirframeSplit {
  std::vector<ComponentForce> solids;  // one per solid, in the order given
  std::vector<ComponentForce> groups;  // in order of first appearance among the solids
  std::vector<int> face_solid;         // per face, the solid it was given to
  Eigen::Vector3d total_N = Eigen::Vector3d::Zero();  // the faces' sum in face order
  double worst_distance_m = 0.0;       // [m] the largest face-to-its-solid distance
};

// Throws std::invalid_argument with no solids, or naming the first face farther than
// max_distance_m [m] from every solid.
AirframeSplit split_airframe(std::span<const Solid> solids_body, std::span<const WallFaceForce> faces,
                             double max_distance_m);

// The solids shifted into the body frame (origin at the centre of mass), as the mesh has them.
std::vector<Solid> solids_in_body_frame(std::span<const Solid> solids, const Eigen::Vector3d& center_of_mass_m);

// Steady criterion of a signal with no period (the rotors stopped): steady once at least
// `window` values have come and the last `window` of them span at most tolerance times the
// larger of |their mean| and floor (a unit floor, so that a signal near zero is judged in its
// units, not relatively). Throws std::invalid_argument for window < 2, tolerance <= 0 or
// floor <= 0.
class SteadyWindow {
 public:
  SteadyWindow(int window, double tolerance, double floor);
  void add(double value);
  bool steady() const;
  // The span (max - min) of the last window values relative to max(|mean|, floor); infinity
  // before a full window.
  double relative_span() const;
  double mean() const;  // of the last window values (of all, before a full window)
  std::size_t count() const { return values_.size(); }

 private:
  int window_;
  double tolerance_, floor_;
  std::vector<double> values_;
};

}  // namespace flight::resolved
