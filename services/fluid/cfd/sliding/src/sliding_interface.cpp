// The multi-axis sliding mesh; see cfd/sliding_interface.hpp for the method and its reasons.
// Its parts: zone assembly (the constructor: rotating zones, interfaces split into surfaces of
// revolution), rotation (cfd/zone_rotation.hpp), overlap clipping (cfd/overlap_clipping.hpp) and
// the closure of the pieces (cfd/interface_closure.hpp); update_interfaces runs them in phases.

#include "cfd/sliding_interface.hpp"

#include "cfd/interface_closure.hpp"
#include "cfd/overlap_clipping.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

namespace cfd {

Vec3 RotatingZone::angular_velocity() const {
  const double sign = sense == RotationSense::counter_clockwise ? 1.0 : -1.0;
  return sign * angular_speed * axis.normalized();
}

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;
}  // namespace

// A surface of revolution of one interface (a disc or the cylinder) with the faces of its two
// sides, in the fixed frame of the rotating zone's axis.
struct SurfaceOfRevolution {
  bool cylinder = false;
  Vec3 centre = Vec3::Zero(), axis = Vec3::UnitZ(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY();
  double radius = 0.0;  // cylinder [L]
  double axial = 0.0;   // disc: position along the axis [L]
  std::array<std::vector<Index>, 2> faces;  // side A (rotating), side B
};

struct SlidingMesh::Surfaces {
  std::vector<SurfaceOfRevolution> list;
  std::vector<char> interface_face;  // per face
  std::vector<Index> face_zone;      // mesh zone of each face's owner
  std::vector<int> zone_rotating;    // per mesh zone: rotating zone index, -1 if fixed
};

namespace {

Index zone_of_cell(const Mesh& mesh, Index cell) {
  for (std::size_t z = 0; z < mesh.zones.size(); ++z)
    if (cell >= mesh.zones[z].first_cell && cell < mesh.zones[z].first_cell + mesh.zones[z].cell_count)
      return static_cast<Index>(z);
  throw std::logic_error("cell in no zone");
}

std::span<const Index> nodes_of_face(const Mesh& mesh, Index f) {
  return {mesh.face_node.data() + mesh.face_node_offset[f],
          static_cast<std::size_t>(mesh.face_node_offset[f + 1] - mesh.face_node_offset[f])};
}

// The face's corners on the common surface, counter-clockwise; for the cylinder (R theta,
// axial) with theta unwrapped from the first corner, so a face never straddles the seam.
Polygon surface_polygon(const Mesh& mesh, const SurfaceOfRevolution& s, Index f) {
  Polygon p;
  double first_theta = 0.0;
  for (const Index n : nodes_of_face(mesh, f)) {
    const Vec3 r = mesh.node_position[static_cast<std::size_t>(n)] - s.centre;
    const double u = r.dot(s.e1), v = r.dot(s.e2);
    Vec2 point(u, v);
    if (s.cylinder) {
      double theta = std::atan2(v, u);
      if (p.count == 0) first_theta = theta;
      else theta = first_theta + std::remainder(theta - first_theta, two_pi);
      point = Vec2(s.radius * theta, r.dot(s.axis));
    }
    p.corner[static_cast<std::size_t>(p.count++)] = point;
  }
  if (signed_area(p) < 0.0) std::reverse(p.corner.begin(), p.corner.begin() + p.count);
  return p;
}

Vec3 lift_to_surface(const SurfaceOfRevolution& s, const Vec2& point) {
  if (!s.cylinder) return s.centre + point.x() * s.e1 + point.y() * s.e2 + s.axial * s.axis;
  const double theta = point.x() / s.radius;
  return s.centre + s.radius * (std::cos(theta) * s.e1 + std::sin(theta) * s.e2) + point.y() * s.axis;
}


// The interfaces of a mesh: each interface patch whose faces lie in two zones is one, and so is
// each of the given pairs of patches whose faces lie in one zone each (one zone file's side and
// the other's, geometry/zone_manifest.hpp: interface_pairs). Pairs of patches that the mesh
// does not have are skipped (a manifest lists every pair its vehicle could have).
struct Interface {
  std::string name;
  std::vector<Index> zones;  // the two sides' zones
  std::vector<Index> faces;
};

Interface interface_of_patch(const Patch& patch, const std::vector<Index>& face_zone) {
  Interface interface{patch.name, {}, {}};
  for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
    interface.faces.push_back(f);
    const Index zone = face_zone[static_cast<std::size_t>(f)];
    if (std::find(interface.zones.begin(), interface.zones.end(), zone) == interface.zones.end()) interface.zones.push_back(zone);
  }
  if (interface.zones.size() > 2)
    throw std::invalid_argument("interface patch '" + patch.name + "': its faces belong to " +
                                std::to_string(interface.zones.size()) + " zones, at most 2 expected (one per side)");
  return interface;
}

std::vector<Interface> pair_interface_patches(const Mesh& mesh, const std::vector<Index>& face_zone,
                                              const std::vector<InterfacePair>& pairs) {
  std::vector<Interface> complete;
  std::map<std::string, Interface> one_sided;
  for (const Patch& patch : mesh.patches) {
    if (patch.kind != BoundaryKind::interface || patch.face_count == 0) continue;
    Interface interface = interface_of_patch(patch, face_zone);
    if (interface.zones.size() == 2) complete.push_back(std::move(interface));
    else one_sided.emplace(patch.name, std::move(interface));
  }
  for (const InterfacePair& pair : pairs) {
    const auto a = one_sided.find(pair.side_a), b = one_sided.find(pair.side_b);
    if (a == one_sided.end() && b == one_sided.end()) continue;
    if (a == one_sided.end() || b == one_sided.end())
      throw std::invalid_argument("interface patch '" + (a == one_sided.end() ? b : a)->first + "': its other side '" +
                                  (a == one_sided.end() ? pair.side_a : pair.side_b) +
                                  "' is not a one-sided interface patch of the mesh");
    if (a->second.zones[0] == b->second.zones[0])
      throw std::invalid_argument("interface patches '" + pair.side_a + "' and '" + pair.side_b + "': both in zone '" +
                                  mesh.zones[static_cast<std::size_t>(a->second.zones[0])].name + "'");
    Interface joined{pair.side_a + " + " + pair.side_b, {a->second.zones[0], b->second.zones[0]}, a->second.faces};
    joined.faces.insert(joined.faces.end(), b->second.faces.begin(), b->second.faces.end());
    complete.push_back(std::move(joined));
    one_sided.erase(a);
    one_sided.erase(b);
  }
  if (!one_sided.empty())
    throw std::invalid_argument("interface patch '" + one_sided.begin()->first +
                                "': all its faces are in one zone and no interface pair names its other side");
  return complete;
}

// The surfaces of revolution of one interface about the rotating side's axis: planar discs or
// annuli (all nodes of a face at one axial position, to a fraction of the face's size) and one
// cylinder (the other faces); side 0 is the rotating side.
std::vector<SurfaceOfRevolution> surfaces_of(const Mesh& mesh, const Interface& interface, Index rotating_zone_of_side,
                                             const RotatingZone& axis_zone, const std::vector<Index>& face_zone) {
  SurfaceOfRevolution frame;
  frame.centre = axis_zone.axis_point;
  frame.axis = axis_zone.axis;
  frame.e1 = frame.axis.unitOrthogonal();
  frame.e2 = frame.axis.cross(frame.e1);
  std::vector<SurfaceOfRevolution> discs;
  SurfaceOfRevolution cylinder = frame;
  cylinder.cylinder = true;
  double radius_sum = 0.0;
  int radius_count = 0;
  for (const Index f : interface.faces) {
    const int side = face_zone[f] == rotating_zone_of_side ? 0 : 1;
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const Index n : nodes_of_face(mesh, f)) {
      const double t = (mesh.node_position[n] - frame.centre).dot(frame.axis);
      low = std::min(low, t);
      high = std::max(high, t);
    }
    const double size = std::sqrt(mesh.face_area_vector[f].norm());
    if (high - low < 1e-6 * size) {
      const double t = 0.5 * (low + high);
      auto disc = std::find_if(discs.begin(), discs.end(), [&](const SurfaceOfRevolution& d) { return std::abs(d.axial - t) < 1e-4 * size; });
      if (disc == discs.end()) {
        discs.push_back(frame);
        discs.back().axial = t;
        disc = discs.end() - 1;
      }
      disc->faces[static_cast<std::size_t>(side)].push_back(f);
    } else {
      cylinder.faces[static_cast<std::size_t>(side)].push_back(f);
      for (const Index n : nodes_of_face(mesh, f)) {
        const Vec3 r = mesh.node_position[n] - frame.centre;
        radius_sum += (r - r.dot(frame.axis) * frame.axis).norm();
        ++radius_count;
      }
    }
  }
  if (radius_count > 0) {
    cylinder.radius = radius_sum / radius_count;
    discs.push_back(cylinder);
  }
  for (const SurfaceOfRevolution& surface : discs)
    if (surface.faces[0].empty() || surface.faces[1].empty())
      throw std::invalid_argument("interface '" + interface.name + "': a " + (surface.cylinder ? "cylinder" : "disc") +
                                  " has faces on one side only");
  return discs;
}

}  // namespace

// --- Zone assembly ---------------------------------------------------------------------------

SlidingMesh::~SlidingMesh() = default;

SlidingMesh::SlidingMesh(Mesh mesh, std::vector<RotatingZone> zones, const std::vector<InterfacePair>& pairs)
    : mesh_(std::move(mesh)), zones_(std::move(zones)), surfaces_(std::make_unique<Surfaces>()) {
  assign_zones();
  std::vector<Vec3> axis_points, axes;
  for (const RotatingZone& zone : zones_) {
    axis_points.push_back(zone.axis_point);
    axes.push_back(zone.axis);
  }
  rotation_ = std::make_unique<ZoneRotation>(mesh_, cell_rotating_zone_, axis_points, axes);
  // The interfaces: sides by zone, surfaces of revolution by the nodes' axial positions.
  Surfaces& s = *surfaces_;
  s.interface_face.assign(static_cast<std::size_t>(mesh_.face_count()), 0);
  for (const Interface& interface : pair_interface_patches(mesh_, s.face_zone, pairs)) {
    const std::vector<Index>& side_zone = interface.zones;
    const int rotating_side = s.zone_rotating[side_zone[0]] >= 0 ? 0 : 1;
    const Index rotating_zone_of_side = side_zone[static_cast<std::size_t>(rotating_side)];
    if (s.zone_rotating[rotating_zone_of_side] < 0)
      throw std::invalid_argument("interface '" + interface.name + "': neither side is a rotating zone");
    for (const Index f : interface.faces) s.interface_face[f] = 1;
    const RotatingZone& axis_zone = zones_[static_cast<std::size_t>(s.zone_rotating[rotating_zone_of_side])];
    for (SurfaceOfRevolution& surface : surfaces_of(mesh_, interface, rotating_zone_of_side, axis_zone, s.face_zone))
      s.list.push_back(std::move(surface));
  }
}

void SlidingMesh::assign_zones() {
  Surfaces& s = *surfaces_;
  s.zone_rotating.assign(mesh_.zones.size(), -1);
  for (std::size_t i = 0; i < zones_.size(); ++i) {
    RotatingZone& zone = zones_[i];
    if (!(zone.axis.norm() > 0.0)) throw std::invalid_argument("rotating zone '" + zone.zone + "': zero axis");
    zone.axis.normalize();
    const auto found = std::find_if(mesh_.zones.begin(), mesh_.zones.end(), [&](const Zone& z) { return z.name == zone.zone; });
    if (found == mesh_.zones.end()) throw std::invalid_argument("rotating zone '" + zone.zone + "': no such zone in the mesh");
    s.zone_rotating[static_cast<std::size_t>(found - mesh_.zones.begin())] = static_cast<int>(i);
  }
  const Index cells = mesh_.cell_count(), faces = mesh_.face_count();
  std::vector<Index> cell_zone(static_cast<std::size_t>(cells));
  cell_rotating_zone_.assign(static_cast<std::size_t>(cells), -1);
  for (Index c = 0; c < cells; ++c) {
    cell_zone[c] = zone_of_cell(mesh_, c);
    cell_rotating_zone_[c] = s.zone_rotating[static_cast<std::size_t>(cell_zone[c])];
  }
  s.face_zone.resize(static_cast<std::size_t>(faces));
  for (Index f = 0; f < faces; ++f) {
    s.face_zone[f] = cell_zone[mesh_.face_owner[f]];
    if (f < mesh_.interior_face_count && cell_zone[mesh_.face_neighbour[f]] != s.face_zone[f])
      throw std::invalid_argument("zones '" + mesh_.zones[s.face_zone[f]].name + "' and '" +
                                  mesh_.zones[cell_zone[mesh_.face_neighbour[f]]].name +
                                  "' share interior faces: separate them (separate_zones_at_interfaces)");
  }
}

bool SlidingMesh::is_interface_face(Index face) const { return surfaces_->interface_face[face] != 0; }

// --- Rotation ---------------------------------------------------------------------------------

double SlidingMesh::angle(std::size_t rotating_zone) const { return rotation_->angle(rotating_zone); }

const Eigen::Matrix3d& SlidingMesh::rotation(std::size_t rotating_zone) const {
  return rotation_->rotation(rotating_zone);
}

void SlidingMesh::set_angular_speed(std::size_t rotating_zone, double angular_speed) {
  zones_.at(rotating_zone).angular_speed = angular_speed;
}

void SlidingMesh::rotate(double dt) {
  std::vector<double> angles(zones_.size());
  for (std::size_t i = 0; i < zones_.size(); ++i) {
    const double sign = zones_[i].sense == RotationSense::counter_clockwise ? 1.0 : -1.0;
    angles[i] = advanced_angle(rotation_->angle(i), sign * zones_[i].angular_speed, dt);
  }
  rotation_->set_angles(angles, mesh_);
}

void SlidingMesh::set_angles(std::span<const double> angles) {
  if (angles.size() != zones_.size()) throw std::invalid_argument("SlidingMesh::set_angles: one angle per rotating zone");
  rotation_->set_angles(angles, mesh_);
}

// --- Interface update, in its phases ---------------------------------------------------------

void SlidingMesh::update_interfaces(const Vec3& velocity, const Vec3& angular_velocity, std::span<double> face_grid_speed) {
  if (face_grid_speed.size() != static_cast<std::size_t>(mesh_.face_count()))
    throw std::invalid_argument("SlidingMesh::update_interfaces: one grid speed per face expected");
  update_grid_speeds(velocity, angular_velocity, face_grid_speed);
  std::vector<Index> face_of_node;
  OverlapGraph graph = clip_interfaces(face_grid_speed, face_of_node);
  diagnostics_ = InterfaceDiagnostics{};
  pieces_.clear();
  if (face_of_node.empty()) return;
  const std::vector<ClosedEdge> closed = close_overlap_graph(std::move(graph), diagnostics_);
  pieces_.reserve(closed.size());
  for (const ClosedEdge& e : closed) {
    OverlapPiece piece;
    piece.face_a = face_of_node[static_cast<std::size_t>(e.from)];
    piece.face_b = e.to < 0 ? -1 : face_of_node[static_cast<std::size_t>(e.to)];
    piece.cell_a = mesh_.face_owner[piece.face_a];
    piece.cell_b = e.to < 0 ? -1 : mesh_.face_owner[piece.face_b];
    piece.area_vector = e.corrected.head<3>();
    piece.grid_flux = e.corrected[3];
    piece.centroid = e.centroid;
    piece.overlap_area = e.overlap_area;
    pieces_.push_back(piece);
  }
}

// Phase 1: grid speeds, the domain's rigid motion plus the zone's own rotation.
void SlidingMesh::update_grid_speeds(const Vec3& velocity, const Vec3& angular_velocity,
                                     std::span<double> face_grid_speed) const {
  const Index faces = mesh_.face_count();
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < faces; ++f) {
    const Vec3& x = mesh_.face_centroid[f];
    Vec3 grid_velocity = velocity + angular_velocity.cross(x);
    if (const int z = cell_rotating_zone_[mesh_.face_owner[f]]; z >= 0)
      grid_velocity += zones_[static_cast<std::size_t>(z)].angular_velocity().cross(x - zones_[static_cast<std::size_t>(z)].axis_point);
    face_grid_speed[f] = grid_velocity.dot(mesh_.face_area_vector[f].normalized());
  }
}

// Phase 2: the overlap graph. Its nodes are the interface faces of every surface, side A then
// side B. The surfaces are clipped in parallel (each fills its own slice of the node arrays and
// its own edge list), then their edges are joined in surface order, so the result does not
// depend on threads.
OverlapGraph SlidingMesh::clip_interfaces(std::span<const double> face_grid_speed, std::vector<Index>& face_of_node) const {
  const Surfaces& s = *surfaces_;
  std::vector<Index> surface_base(s.list.size() + 1, 0);
  for (std::size_t k = 0; k < s.list.size(); ++k)
    surface_base[k + 1] = surface_base[k] + static_cast<Index>(s.list[k].faces[0].size() + s.list[k].faces[1].size());
  OverlapGraph graph;
  graph.resize(static_cast<std::size_t>(surface_base.back()));
  face_of_node.resize(graph.node_count());
  std::vector<std::vector<GraphEdge>> surface_edges(s.list.size());
  const int surface_count = static_cast<int>(s.list.size());
#pragma omp parallel for schedule(dynamic)
  for (int surface_index = 0; surface_index < surface_count; ++surface_index)
    clip_surface(static_cast<std::size_t>(surface_index), surface_base[static_cast<std::size_t>(surface_index)],
                 face_grid_speed, graph, face_of_node, surface_edges[static_cast<std::size_t>(surface_index)]);
  for (std::vector<GraphEdge>& list : surface_edges) graph.edges.insert(graph.edges.end(), list.begin(), list.end());
  return graph;
}

// One surface's nodes (from `base` on) and its overlap pieces: every side-A polygon (on the
// cylinder also shifted by a period either way) against the side-B polygons its box touches.
void SlidingMesh::clip_surface(std::size_t surface_index, Index base, std::span<const double> face_grid_speed,
                               OverlapGraph& graph, std::vector<Index>& face_of_node,
                               std::vector<GraphEdge>& edges) const {
  const Surfaces& s = *surfaces_;
  const SurfaceOfRevolution& surface = s.list[surface_index];
  Index node = base;
  std::array<std::vector<Polygon>, 2> polygons;
  for (int side = 0; side < 2; ++side)
    for (const Index f : surface.faces[static_cast<std::size_t>(side)]) {
      const std::size_t i = static_cast<std::size_t>(node++);
      face_of_node[i] = f;
      graph.zone[i] = s.face_zone[f];
      graph.rotating_zone[i] = s.zone_rotating[static_cast<std::size_t>(s.face_zone[f])];
      const Vec3& area = mesh_.face_area_vector[f];
      graph.demand[i] = Demand(area.x(), area.y(), area.z(), face_grid_speed[f] * area.norm());
      graph.face_area[i] = area.norm();
      graph.centroid[i] = mesh_.face_centroid[f];
      polygons[static_cast<std::size_t>(side)].push_back(surface_polygon(mesh_, surface, f));
      graph.surface_area[i] = signed_area(polygons[static_cast<std::size_t>(side)].back());
      graph.sliver_bound[i] = largest_rim_sliver(polygons[static_cast<std::size_t>(side)].back(), surface.cylinder);
    }
  const Index side_b_base = base + static_cast<Index>(surface.faces[0].size());
  std::vector<Box2> boxes;
  for (const Polygon& p : polygons[1]) boxes.push_back(bounds(p));
  OverlapBins bins(boxes);
  std::vector<Index> seen(polygons[1].size(), -1);
  const double period = two_pi * surface.radius;
  const std::array<double, 3> shifts{0.0, -period, period};
  for (std::size_t a = 0; a < polygons[0].size(); ++a) {
    const Index node_a = base + static_cast<Index>(a);
    const double area_a = graph.surface_area[static_cast<std::size_t>(node_a)];
    for (int k = 0; k < (surface.cylinder ? 3 : 1); ++k) {
      Polygon shifted = polygons[0][a];
      for (int i = 0; i < shifted.count; ++i) shifted.corner[static_cast<std::size_t>(i)].x() += shifts[static_cast<std::size_t>(k)];
      const Box2 box = bounds(shifted);
      const Index stamp = static_cast<Index>(a * 3 + static_cast<std::size_t>(k));
      bins.visit(box, [&](const std::vector<Index>& bin) {
        for (const Index b : bin) {
          if (seen[static_cast<std::size_t>(b)] == stamp) continue;
          seen[static_cast<std::size_t>(b)] = stamp;
          const Box2& other = boxes[static_cast<std::size_t>(b)];
          if (other.lo.x() > box.hi.x() || other.hi.x() < box.lo.x() || other.lo.y() > box.hi.y() || other.hi.y() < box.lo.y())
            continue;
          const Polygon overlap = clip_polygon(shifted, polygons[1][static_cast<std::size_t>(b)]);
          if (overlap.count < 3) continue;
          const double area = signed_area(overlap);
          const Index node_b = side_b_base + b;
          const double area_b = graph.surface_area[static_cast<std::size_t>(node_b)];
          if (!(area > 1e-12 * std::min(area_a, area_b))) continue;  // slivers of round-off
          GraphEdge piece;
          piece.from = node_a;
          piece.to = node_b;
          piece.weight = area;
          piece.first_guess = 0.5 * (area / area_a * graph.demand[static_cast<std::size_t>(node_a)] -
                                     area / area_b * graph.demand[static_cast<std::size_t>(node_b)]);
          piece.centroid = lift_to_surface(surface, polygon_centroid(overlap, area));
          edges.push_back(piece);
        }
      });
    }
  }
}

}  // namespace cfd
