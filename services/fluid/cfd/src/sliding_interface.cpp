// The multi-axis sliding mesh; see cfd/sliding_interface.hpp for the method and its reasons.

#include "cfd/sliding_interface.hpp"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace cfd {

// --- A multi-zone mesh --------------------------------------------------------------------

MeshElements join_zone_elements(const std::vector<MeshElements>& zones) {
  MeshElements joined;
  std::map<std::string, Index> zone_index, patch_index;
  for (const MeshElements& part : zones) {
    const Index node_offset = joined.node_position.size() > 0 ? static_cast<Index>(joined.node_position.size()) : 0;
    joined.node_position.insert(joined.node_position.end(), part.node_position.begin(), part.node_position.end());
    std::vector<Index> zone_of(part.zone_names.size());
    for (std::size_t z = 0; z < part.zone_names.size(); ++z) {
      auto [it, added] = zone_index.try_emplace(part.zone_names[z], static_cast<Index>(joined.zone_names.size()));
      if (added) joined.zone_names.push_back(part.zone_names[z]);
      zone_of[z] = it->second;
    }
    std::vector<Index> patch_of(part.patches.size());
    for (std::size_t p = 0; p < part.patches.size(); ++p) {
      const PatchSpec& spec = part.patches[p];
      auto [it, added] = patch_index.try_emplace(spec.name, static_cast<Index>(joined.patches.size()));
      if (added) joined.patches.push_back(spec);
      else if (joined.patches[static_cast<std::size_t>(it->second)].kind != spec.kind)
        throw std::invalid_argument("join_zone_elements: patch '" + spec.name + "' has different kinds in two zones");
      patch_of[p] = it->second;
    }
    std::vector<Index> nodes;
    for (Index c = 0; c < part.cell_count(); ++c) {
      nodes.assign(part.cell_node.begin() + part.cell_node_offset[c], part.cell_node.begin() + part.cell_node_offset[c + 1]);
      for (Index& n : nodes) n += node_offset;
      joined.add_cell(part.cell_type[c], nodes, zone_of[static_cast<std::size_t>(part.cell_zone[c])]);
    }
    for (Index b = 0; b < part.boundary_face_count(); ++b) {
      nodes.assign(part.boundary_face_node.begin() + part.boundary_face_node_offset[b],
                   part.boundary_face_node.begin() + part.boundary_face_node_offset[b + 1]);
      for (Index& n : nodes) n += node_offset;
      joined.add_boundary_face(nodes, patch_of[static_cast<std::size_t>(part.boundary_face_patch[b])]);
    }
  }
  return joined;
}

namespace {

using FaceKey = std::array<Index, 4>;  // sorted node indices, -1 padded

FaceKey face_key(std::span<const Index> nodes) {
  FaceKey key{-1, -1, -1, -1};
  for (std::size_t i = 0; i < nodes.size() && i < key.size(); ++i) key[i] = nodes[i];
  std::sort(key.begin(), key.end());  // the -1 padding sorts first, the same for every copy
  return key;
}

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const {
    std::size_t h = 0;
    for (const Index n : key) h = h * 1000003u ^ static_cast<std::size_t>(n + 1);
    return h;
  }
};

}  // namespace

void separate_zones_at_interfaces(MeshElements& elements) {
  const Index cells = elements.cell_count();
  // Zones of each node; the first zone keeps the node, every other zone gets a copy.
  std::vector<std::vector<Index>> node_zones(elements.node_position.size());
  for (Index c = 0; c < cells; ++c)
    for (Index k = elements.cell_node_offset[c]; k < elements.cell_node_offset[c + 1]; ++k) {
      auto& zones = node_zones[static_cast<std::size_t>(elements.cell_node[k])];
      if (std::find(zones.begin(), zones.end(), elements.cell_zone[c]) == zones.end())
        zones.push_back(elements.cell_zone[c]);
    }
  std::map<std::pair<Index, Index>, Index> copy_of;  // (node, zone) -> node of that zone
  const Index original_nodes = static_cast<Index>(elements.node_position.size());
  for (Index n = 0; n < original_nodes; ++n) {
    const auto& zones = node_zones[static_cast<std::size_t>(n)];
    for (std::size_t z = 1; z < zones.size(); ++z)
      copy_of[{n, zones[z]}] = elements.add_node(elements.node_position[static_cast<std::size_t>(n)]);
  }
  auto node_in_zone = [&](Index node, Index zone) {
    const auto it = copy_of.find({node, zone});
    return it == copy_of.end() ? node : it->second;
  };
  // The cells of every face of the original numbering, to find the sides of interface faces.
  std::unordered_map<FaceKey, std::vector<Index>, FaceKeyHash> cells_of_face;
  for (Index c = 0; c < cells; ++c) {
    const Index* cell_nodes = elements.cell_node.data() + elements.cell_node_offset[c];
    for (const LocalFace& local : local_faces(elements.cell_type[c])) {
      std::array<Index, 4> nodes{};
      for (int i = 0; i < local.node_count; ++i) nodes[static_cast<std::size_t>(i)] = cell_nodes[local.node[static_cast<std::size_t>(i)]];
      cells_of_face[face_key(std::span<const Index>(nodes.data(), static_cast<std::size_t>(local.node_count)))].push_back(c);
    }
  }
  // Boundary faces: renumbered into the zone of their cell; an interface face between two
  // zones becomes one face per side.
  MeshElements out_faces;
  std::vector<Index> nodes;
  const Index boundary_faces = elements.boundary_face_count();
  std::vector<Index> new_offset{0}, new_node, new_patch;
  for (Index b = 0; b < boundary_faces; ++b) {
    const std::span<const Index> face_nodes(elements.boundary_face_node.data() + elements.boundary_face_node_offset[b],
                                            static_cast<std::size_t>(elements.boundary_face_node_offset[b + 1] -
                                                                     elements.boundary_face_node_offset[b]));
    const auto found = cells_of_face.find(face_key(face_nodes));
    if (found == cells_of_face.end()) throw std::invalid_argument("separate_zones_at_interfaces: a boundary face is no cell's face");
    std::vector<Index> side_zones;
    for (const Index c : found->second)
      if (std::find(side_zones.begin(), side_zones.end(), elements.cell_zone[c]) == side_zones.end())
        side_zones.push_back(elements.cell_zone[c]);
    for (const Index zone : side_zones) {
      for (const Index n : face_nodes) new_node.push_back(node_in_zone(n, zone));
      new_offset.push_back(static_cast<Index>(new_node.size()));
      new_patch.push_back(elements.boundary_face_patch[b]);
    }
  }
  elements.boundary_face_node_offset = std::move(new_offset);
  elements.boundary_face_node = std::move(new_node);
  elements.boundary_face_patch = std::move(new_patch);
  for (Index c = 0; c < cells; ++c)
    for (Index k = elements.cell_node_offset[c]; k < elements.cell_node_offset[c + 1]; ++k)
      elements.cell_node[k] = node_in_zone(elements.cell_node[k], elements.cell_zone[c]);
}

Mesh read_zone_files(const std::vector<std::string>& msh_paths, const PatchKinds& kinds) {
  std::vector<MeshElements> parts;
  parts.reserve(msh_paths.size());
  for (const std::string& path : msh_paths) parts.push_back(read_gmsh_elements(path, kinds));
  return build_mesh(join_zone_elements(parts));
}

Vec3 RotatingZone::angular_velocity() const {
  const double sign = sense == RotationSense::counter_clockwise ? 1.0 : -1.0;
  return sign * angular_speed * axis.normalized();
}

// --- Geometry on the common surface -------------------------------------------------------

namespace {

using Vec2 = Eigen::Vector2d;
constexpr double two_pi = 2.0 * std::numbers::pi;

// A convex polygon on the common surface, counter-clockwise. Faces have 3 or 4 nodes; a clip
// of two of them has at most 8 corners.
struct Polygon {
  std::array<Vec2, 12> corner;
  int count = 0;
};

double signed_area(const Polygon& p) {
  double twice = 0.0;
  for (int i = 0; i < p.count; ++i) {
    const Vec2& a = p.corner[static_cast<std::size_t>(i)];
    const Vec2& b = p.corner[static_cast<std::size_t>((i + 1) % p.count)];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

Vec2 polygon_centroid(const Polygon& p, double area) {
  Vec2 sum = Vec2::Zero();
  for (int i = 0; i < p.count; ++i) {
    const Vec2& a = p.corner[static_cast<std::size_t>(i)];
    const Vec2& b = p.corner[static_cast<std::size_t>((i + 1) % p.count)];
    sum += (a + b) * (a.x() * b.y() - b.x() * a.y());
  }
  return sum / (6.0 * area);
}

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Sutherland-Hodgman: the part of `subject` inside the convex counter-clockwise `clip`.
Polygon clip_polygon(const Polygon& subject, const Polygon& clip) {
  Polygon current = subject;
  for (int e = 0; e < clip.count && current.count > 0; ++e) {
    const Vec2& a = clip.corner[static_cast<std::size_t>(e)];
    const Vec2 edge = clip.corner[static_cast<std::size_t>((e + 1) % clip.count)] - a;
    Polygon next;
    for (int i = 0; i < current.count; ++i) {
      const Vec2& p = current.corner[static_cast<std::size_t>(i)];
      const Vec2& q = current.corner[static_cast<std::size_t>((i + 1) % current.count)];
      const double sp = cross2(edge, p - a), sq = cross2(edge, q - a);
      if (sp >= 0.0) next.corner[static_cast<std::size_t>(next.count++)] = p;
      if ((sp >= 0.0) != (sq >= 0.0) && next.count < static_cast<int>(next.corner.size()))
        next.corner[static_cast<std::size_t>(next.count++)] = p + (q - p) * (sp / (sp - sq));
      if (next.count >= static_cast<int>(next.corner.size()) - 1) break;
    }
    current = next;
  }
  return current;
}

struct Box2 {
  Vec2 lo, hi;
};

Box2 bounds(const Polygon& p) {
  Box2 box{p.corner[0], p.corner[0]};
  for (int i = 1; i < p.count; ++i) {
    box.lo = box.lo.cwiseMin(p.corner[static_cast<std::size_t>(i)]);
    box.hi = box.hi.cwiseMax(p.corner[static_cast<std::size_t>(i)]);
  }
  return box;
}

// Uniform bins over the side-B polygons (the broad phase of the clipping).
class Bins {
 public:
  Bins(const std::vector<Box2>& boxes) {
    lo_ = Vec2::Constant(std::numeric_limits<double>::infinity());
    Vec2 hi = -lo_;
    for (const Box2& b : boxes) {
      lo_ = lo_.cwiseMin(b.lo);
      hi = hi.cwiseMax(b.hi);
    }
    const int per_side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(boxes.size()))));
    n_ = per_side;
    size_ = ((hi - lo_) / per_side).cwiseMax(Vec2::Constant(1e-300));
    items_.resize(static_cast<std::size_t>(n_ * n_));
    for (std::size_t i = 0; i < boxes.size(); ++i) visit(boxes[i], [&](std::vector<Index>& bin) { bin.push_back(static_cast<Index>(i)); });
  }
  template <class Visit>
  void visit(const Box2& box, Visit&& f) {
    const int x0 = cell(box.lo.x(), 0), x1 = cell(box.hi.x(), 0);
    const int y0 = cell(box.lo.y(), 1), y1 = cell(box.hi.y(), 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) f(items_[static_cast<std::size_t>(y * n_ + x)]);
  }

 private:
  int cell(double value, int axis) const {
    const int i = static_cast<int>(std::floor((value - lo_[axis]) / size_[axis]));
    return std::clamp(i, 0, n_ - 1);
  }
  Vec2 lo_, size_;
  int n_ = 1;
  std::vector<std::vector<Index>> items_;
};

// Union-find over graph nodes.
struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::vector<std::size_t> parent;
};

using Demand = Eigen::Vector4d;  // area vector (3) and grid flux x_dot.S (1) of a face

// The largest area that two polygonal rims of radius >= r can leave uncovered on a disc face of
// longest edge L: a sliver between two chords, L times the sagitta L^2/(8r). Twice that is no
// sliver but a part of the interface that the other side lacks (see update_interfaces). On the
// cylinder the two sides tile the same band in (R theta, axial) exactly, rims included, so
// anything beyond round-off uncovered there is such a part.
double largest_rim_sliver(const Polygon& p, bool cylinder) {
  if (cylinder) return 1e-9 * signed_area(p);
  double longest = 0.0, nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < p.count; ++i) {
    const Vec2& a = p.corner[static_cast<std::size_t>(i)];
    longest = std::max(longest, (p.corner[static_cast<std::size_t>((i + 1) % p.count)] - a).norm());
    nearest = std::min(nearest, a.norm());
  }
  return longest * longest * longest / (8.0 * std::max(nearest, 1e-300));
}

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


// The interfaces of a mesh: each interface patch whose faces lie in two zones is one; two
// patches whose faces lie in one zone each are one interface when each one's name ends with
// "_" and the other's zone name (flight_mesh names the common disc of a coaxial pair
// interface_rotor_i_rotor_j in rotor_i's file and interface_rotor_j_rotor_i in rotor_j's).
struct Interface {
  std::string name;
  std::vector<Index> zones;  // the two sides' zones
  std::vector<Index> faces;
};

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

std::vector<Interface> pair_interface_patches(const Mesh& mesh, const std::vector<Index>& face_zone) {
  std::vector<Interface> complete, one_sided;
  for (const Patch& patch : mesh.patches) {
    if (patch.kind != BoundaryKind::interface || patch.face_count == 0) continue;
    Interface interface{patch.name, {}, {}};
    for (Index f = patch.first_face; f < patch.first_face + patch.face_count; ++f) {
      interface.faces.push_back(f);
      const Index zone = face_zone[static_cast<std::size_t>(f)];
      if (std::find(interface.zones.begin(), interface.zones.end(), zone) == interface.zones.end()) interface.zones.push_back(zone);
    }
    if (interface.zones.size() > 2)
      throw std::invalid_argument("interface patch '" + patch.name + "': its faces belong to " +
                                  std::to_string(interface.zones.size()) + " zones, at most 2 expected (one per side)");
    (interface.zones.size() == 2 ? complete : one_sided).push_back(std::move(interface));
  }
  std::vector<char> paired(one_sided.size(), 0);
  for (std::size_t i = 0; i < one_sided.size(); ++i) {
    if (paired[i]) continue;
    for (std::size_t j = i + 1; j < one_sided.size() && !paired[i]; ++j) {
      if (paired[j] || one_sided[j].zones[0] == one_sided[i].zones[0]) continue;
      const std::string& zone_i = mesh.zones[static_cast<std::size_t>(one_sided[i].zones[0])].name;
      const std::string& zone_j = mesh.zones[static_cast<std::size_t>(one_sided[j].zones[0])].name;
      if (!ends_with(one_sided[i].name, "_" + zone_j) || !ends_with(one_sided[j].name, "_" + zone_i)) continue;
      Interface joined{one_sided[i].name + " + " + one_sided[j].name, {one_sided[i].zones[0], one_sided[j].zones[0]},
                       one_sided[i].faces};
      joined.faces.insert(joined.faces.end(), one_sided[j].faces.begin(), one_sided[j].faces.end());
      complete.push_back(std::move(joined));
      paired[i] = paired[j] = 1;
    }
    if (!paired[i])
      throw std::invalid_argument("interface patch '" + one_sided[i].name +
                                  "': all its faces are in one zone and no other interface patch is its other side");
  }
  return complete;
}

}  // namespace

// --- SlidingMesh ----------------------------------------------------------------------------

SlidingMesh::~SlidingMesh() = default;

SlidingMesh::SlidingMesh(Mesh mesh, std::vector<RotatingZone> zones)
    : mesh_(std::move(mesh)), zones_(std::move(zones)), surfaces_(std::make_unique<Surfaces>()) {
  const std::size_t rotating = zones_.size();
  angle_.assign(rotating, 0.0);
  rotation_.assign(rotating, Eigen::Matrix3d::Identity());
  Surfaces& s = *surfaces_;
  s.zone_rotating.assign(mesh_.zones.size(), -1);
  for (std::size_t i = 0; i < rotating; ++i) {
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

  // Nodes, faces and cells of each rotating zone, and their geometry as given.
  std::vector<std::vector<Index>> nodes_of(rotating), faces_of(rotating), cells_of(rotating);
  std::vector<int> node_zone(mesh_.node_position.size(), -1);
  for (Index c = 0; c < cells; ++c) {
    const int z = cell_rotating_zone_[c];
    if (z < 0) continue;
    cells_of[static_cast<std::size_t>(z)].push_back(c);
    for (Index k = mesh_.cell_node_offset[c]; k < mesh_.cell_node_offset[c + 1]; ++k) {
      const Index n = mesh_.cell_node[k];
      if (node_zone[n] == z) continue;
      if (node_zone[n] >= 0) throw std::invalid_argument("a node is shared by two rotating zones");
      node_zone[n] = z;
      nodes_of[static_cast<std::size_t>(z)].push_back(n);
    }
  }
  for (Index f = 0; f < faces; ++f)
    if (const int z = cell_rotating_zone_[mesh_.face_owner[f]]; z >= 0) faces_of[static_cast<std::size_t>(z)].push_back(f);
  auto flatten = [](const std::vector<std::vector<Index>>& lists, std::vector<Index>& items, std::vector<Index>& offset) {
    offset.assign(1, 0);
    for (const auto& list : lists) {
      items.insert(items.end(), list.begin(), list.end());
      offset.push_back(static_cast<Index>(items.size()));
    }
  };
  flatten(nodes_of, zone_nodes_, zone_nodes_offset_);
  flatten(faces_of, zone_faces_, zone_faces_offset_);
  flatten(cells_of, zone_cells_, zone_cells_offset_);
  initial_node_ = mesh_.node_position;
  initial_face_centroid_ = mesh_.face_centroid;
  initial_face_area_ = mesh_.face_area_vector;
  initial_cell_centroid_ = mesh_.cell_centroid;

  // The interfaces: sides by zone, surfaces of revolution by the nodes' axial positions.
  s.interface_face.assign(static_cast<std::size_t>(faces), 0);
  for (const Interface& interface : pair_interface_patches(mesh_, s.face_zone)) {
    const std::string& name = interface.name;
    const std::vector<Index>& side_zone = interface.zones;
    int rotating_side = s.zone_rotating[side_zone[0]] >= 0 ? 0 : 1;
    if (s.zone_rotating[side_zone[static_cast<std::size_t>(rotating_side)]] < 0)
      throw std::invalid_argument("interface '" + name + "': neither side is a rotating zone");
    const RotatingZone& axis_zone = zones_[static_cast<std::size_t>(s.zone_rotating[side_zone[static_cast<std::size_t>(rotating_side)]])];
    SurfaceOfRevolution frame;
    frame.centre = axis_zone.axis_point;
    frame.axis = axis_zone.axis;
    frame.e1 = frame.axis.unitOrthogonal();
    frame.e2 = frame.axis.cross(frame.e1);

    // Disc faces: all nodes at one axial position (to a fraction of the face's size).
    std::vector<SurfaceOfRevolution> discs;
    SurfaceOfRevolution cylinder = frame;
    cylinder.cylinder = true;
    double radius_sum = 0.0;
    int radius_count = 0;
    for (const Index f : interface.faces) {
      s.interface_face[f] = 1;
      const int side = s.face_zone[f] == side_zone[static_cast<std::size_t>(rotating_side)] ? 0 : 1;
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const Index n : nodes_of_face(mesh_, f)) {
        const double t = (mesh_.node_position[n] - frame.centre).dot(frame.axis);
        low = std::min(low, t);
        high = std::max(high, t);
      }
      const double size = std::sqrt(mesh_.face_area_vector[f].norm());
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
        for (const Index n : nodes_of_face(mesh_, f)) {
          const Vec3 r = mesh_.node_position[n] - frame.centre;
          radius_sum += (r - r.dot(frame.axis) * frame.axis).norm();
          ++radius_count;
        }
      }
    }
    if (radius_count > 0) {
      cylinder.radius = radius_sum / radius_count;
      discs.push_back(cylinder);
    }
    for (SurfaceOfRevolution& surface : discs) {
      if (surface.faces[0].empty() || surface.faces[1].empty())
        throw std::invalid_argument("interface '" + name + "': a " + (surface.cylinder ? "cylinder" : "disc") +
                                    " has faces on one side only");
      s.list.push_back(std::move(surface));
    }
  }
}

bool SlidingMesh::is_interface_face(Index face) const { return surfaces_->interface_face[face] != 0; }

void SlidingMesh::set_angular_speed(std::size_t rotating_zone, double angular_speed) {
  zones_.at(rotating_zone).angular_speed = angular_speed;
}

void SlidingMesh::rotate(double dt) {
  for (std::size_t i = 0; i < zones_.size(); ++i) {
    const double sign = zones_[i].sense == RotationSense::counter_clockwise ? 1.0 : -1.0;
    // Kept within (-pi, pi] so that long runs do not lose digits of the angle.
    angle_[i] = std::remainder(angle_[i] + sign * zones_[i].angular_speed * dt, two_pi);
  }
  apply_rotation();
}

void SlidingMesh::set_angles(std::span<const double> angles) {
  if (angles.size() != zones_.size()) throw std::invalid_argument("SlidingMesh::set_angles: one angle per rotating zone");
  std::copy(angles.begin(), angles.end(), angle_.begin());
  apply_rotation();
}

void SlidingMesh::apply_rotation() {
  // From the geometry as given, by the total angle: no drift however many steps.
  for (std::size_t i = 0; i < zones_.size(); ++i) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle_[i], zones_[i].axis).toRotationMatrix();
    rotation_[i] = r;
    const Vec3& c = zones_[i].axis_point;
    for (Index k = zone_nodes_offset_[i]; k < zone_nodes_offset_[i + 1]; ++k) {
      const Index n = zone_nodes_[k];
      mesh_.node_position[n] = c + r * (initial_node_[n] - c);
    }
    for (Index k = zone_faces_offset_[i]; k < zone_faces_offset_[i + 1]; ++k) {
      const Index f = zone_faces_[k];
      mesh_.face_centroid[f] = c + r * (initial_face_centroid_[f] - c);
      mesh_.face_area_vector[f] = r * initial_face_area_[f];
    }
    for (Index k = zone_cells_offset_[i]; k < zone_cells_offset_[i + 1]; ++k) {
      const Index cell = zone_cells_[k];
      mesh_.cell_centroid[cell] = c + r * (initial_cell_centroid_[cell] - c);
    }
  }
}

namespace {

// A piece before the closure correction (or a rim link, with zero overlap).
struct RawPiece {
  Index from, to;  // graph nodes: the side-A face, the side-B face
  double weight;   // a_p, the overlap area on the common surface
  Demand first_guess;
  Vec3 centroid;
};

// The weighted graph Laplacian B W B^T solved for several right-hand sides (each summing to
// zero on every connected component). The matrix is singular by the constants of each
// component, so one node per component is held at lambda = 0 (any solution will do: only
// differences of lambda enter the pieces). A sparse LDL^T factorisation (AMD ordering) serves
// all right-hand sides at once, and one step of iterative refinement takes the residual to
// round-off. Conjugate gradients were tried first: on the coarse vehicle mesh a component has
// about 2,000 faces and Jacobi-CG needed about 1,800 iterations per right-hand side to reach
// round-off, some 1.4 s per step for the eight rotors; the factorisation of these
// planar-graph matrices costs a few milliseconds.
//
// Grounded nodes are rows of the identity (their lambda is 0), so the matrix falls apart into
// the components that edges between free nodes join; each is factorised on its own, in
// parallel (one matrix of the whole interface cost 17 ms a step on the coarse vehicle mesh).
void solve_laplacian(const std::vector<RawPiece>& edges, const std::vector<char>& grounded,
                     std::array<std::vector<double>, 4>& rhs_to_solution) {
  const std::size_t n = grounded.size();
  DisjointSets joined(n);
  for (const RawPiece& e : edges)
    if (!grounded[static_cast<std::size_t>(e.from)] && !grounded[static_cast<std::size_t>(e.to)])
      joined.unite(static_cast<std::size_t>(e.from), static_cast<std::size_t>(e.to));
  // Components in order of their first node; each node's place in its component.
  std::vector<int> component_of(n, -1);
  std::vector<Eigen::Index> local(n, 0);
  std::vector<std::vector<std::size_t>> members;
  std::vector<int> component_of_root(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (grounded[i]) continue;
    int& c = component_of_root[joined.find(i)];
    if (c < 0) {
      c = static_cast<int>(members.size());
      members.emplace_back();
    }
    component_of[i] = c;
    local[i] = static_cast<Eigen::Index>(members[static_cast<std::size_t>(c)].size());
    members[static_cast<std::size_t>(c)].push_back(i);
  }
  std::vector<std::vector<Eigen::Triplet<double>>> entries(members.size());
  for (const RawPiece& e : edges) {
    const std::size_t u = static_cast<std::size_t>(e.from), v = static_cast<std::size_t>(e.to);
    const bool free_u = !grounded[u], free_v = !grounded[v];
    if (free_u) entries[static_cast<std::size_t>(component_of[u])].emplace_back(local[u], local[u], e.weight);
    if (free_v) entries[static_cast<std::size_t>(component_of[v])].emplace_back(local[v], local[v], e.weight);
    if (free_u && free_v) {
      auto& list = entries[static_cast<std::size_t>(component_of[u])];
      list.emplace_back(local[u], local[v], -e.weight);
      list.emplace_back(local[v], local[u], -e.weight);
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (grounded[i])
      for (std::vector<double>& values : rhs_to_solution) values[i] = 0.0;
  const int components = static_cast<int>(members.size());
  bool failed = false;
#pragma omp parallel for schedule(dynamic) reduction(|| : failed)
  for (int c = 0; c < components; ++c) {
    const std::vector<std::size_t>& nodes = members[static_cast<std::size_t>(c)];
    const Eigen::Index size = static_cast<Eigen::Index>(nodes.size());
    Eigen::SparseMatrix<double> laplacian(size, size);
    laplacian.setFromTriplets(entries[static_cast<std::size_t>(c)].begin(), entries[static_cast<std::size_t>(c)].end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(laplacian);
    if (factor.info() != Eigen::Success) {
      failed = true;
      continue;
    }
    for (std::vector<double>& values : rhs_to_solution) {
      Eigen::VectorXd b(size);
      for (Eigen::Index i = 0; i < size; ++i) b[i] = values[nodes[static_cast<std::size_t>(i)]];
      Eigen::VectorXd x = factor.solve(b);
      x += factor.solve(b - laplacian * x);
      for (Eigen::Index i = 0; i < size; ++i) values[nodes[static_cast<std::size_t>(i)]] = x[i];
    }
  }
  if (failed) throw std::runtime_error("sliding interfaces: the overlap graph's Laplacian did not factorise");
}

// The pair of faces, one from each list and on different zones, whose centroids are nearly the
// nearest (two alternating nearest-neighbour passes: linear cost, enough to find the rim).
struct NearPair {
  Index first = -1, second = -1;
  double distance = std::numeric_limits<double>::infinity();
};

NearPair near_pair(const Mesh& mesh, const std::vector<Index>& face_of_node, const std::vector<Index>& zone_of_node,
                   const std::vector<Index>& a, const std::vector<Index>& b) {
  auto nearest = [&](Index from, const std::vector<Index>& candidates) {
    NearPair best;
    best.first = from;
    const Vec3& x = mesh.face_centroid[face_of_node[static_cast<std::size_t>(from)]];
    for (const Index c : candidates) {
      if (zone_of_node[static_cast<std::size_t>(c)] == zone_of_node[static_cast<std::size_t>(from)]) continue;
      const double d = (mesh.face_centroid[face_of_node[static_cast<std::size_t>(c)]] - x).norm();
      if (d < best.distance) {
        best.distance = d;
        best.second = c;
      }
    }
    return best;
  };
  NearPair pair = nearest(a.front(), b);
  for (int pass = 0; pass < 2 && pair.second >= 0; ++pass) {
    const NearPair back = nearest(pair.second, a);
    if (back.second < 0) break;
    pair = nearest(back.second, b);
  }
  return pair;
}

}  // namespace

void SlidingMesh::update_interfaces(const Vec3& velocity, const Vec3& angular_velocity, std::span<double> face_grid_speed) {
  const Index faces = mesh_.face_count();
  if (face_grid_speed.size() != static_cast<std::size_t>(faces))
    throw std::invalid_argument("SlidingMesh::update_interfaces: one grid speed per face expected");
  const Surfaces& s = *surfaces_;
  // Grid speeds: the domain's rigid motion plus the zone's own rotation.
#pragma omp parallel for schedule(static)
  for (Index f = 0; f < faces; ++f) {
    const Vec3& x = mesh_.face_centroid[f];
    Vec3 grid_velocity = velocity + angular_velocity.cross(x);
    if (const int z = cell_rotating_zone_[mesh_.face_owner[f]]; z >= 0)
      grid_velocity += zones_[static_cast<std::size_t>(z)].angular_velocity().cross(x - zones_[static_cast<std::size_t>(z)].axis_point);
    face_grid_speed[f] = grid_velocity.dot(mesh_.face_area_vector[f].normalized());
  }

  // Graph nodes: the interface faces of every surface, side A then side B. The surfaces are
  // clipped in parallel (each fills its own slice of the node arrays and its own edge list),
  // then their edges are joined in surface order, so the result does not depend on threads.
  std::vector<Index> surface_base(s.list.size() + 1, 0);
  for (std::size_t k = 0; k < s.list.size(); ++k)
    surface_base[k + 1] = surface_base[k] + static_cast<Index>(s.list[k].faces[0].size() + s.list[k].faces[1].size());
  const std::size_t node_count = static_cast<std::size_t>(surface_base.back());
  std::vector<Index> face_of_node(node_count), zone_of_node(node_count);
  std::vector<Demand> demand(node_count);
  std::vector<double> surface_area(node_count);  // of each node's polygon on the common surface
  std::vector<double> sliver_bound(node_count);  // largest_rim_sliver of each node's polygon
  std::vector<std::vector<RawPiece>> surface_edges(s.list.size());
  const int surface_count = static_cast<int>(s.list.size());
#pragma omp parallel for schedule(dynamic)
  for (int surface_index = 0; surface_index < surface_count; ++surface_index) {
    const SurfaceOfRevolution& surface = s.list[static_cast<std::size_t>(surface_index)];
    std::vector<RawPiece>& edges = surface_edges[static_cast<std::size_t>(surface_index)];
    const Index base = surface_base[static_cast<std::size_t>(surface_index)];
    Index node = base;
    std::array<std::vector<Polygon>, 2> polygons;
    for (int side = 0; side < 2; ++side)
      for (const Index f : surface.faces[static_cast<std::size_t>(side)]) {
        const std::size_t i = static_cast<std::size_t>(node++);
        face_of_node[i] = f;
        zone_of_node[i] = s.face_zone[f];
        const Vec3& area = mesh_.face_area_vector[f];
        demand[i] = Demand(area.x(), area.y(), area.z(), face_grid_speed[f] * area.norm());
        polygons[static_cast<std::size_t>(side)].push_back(surface_polygon(mesh_, surface, f));
        surface_area[i] = signed_area(polygons[static_cast<std::size_t>(side)].back());
        sliver_bound[i] = largest_rim_sliver(polygons[static_cast<std::size_t>(side)].back(), surface.cylinder);
      }
    const Index side_b_base = base + static_cast<Index>(surface.faces[0].size());
    std::vector<Box2> boxes;
    for (const Polygon& p : polygons[1]) boxes.push_back(bounds(p));
    Bins bins(boxes);
    std::vector<Index> seen(polygons[1].size(), -1);
    const double period = two_pi * surface.radius;
    const std::array<double, 3> shifts{0.0, -period, period};
    for (std::size_t a = 0; a < polygons[0].size(); ++a) {
      const Index node_a = base + static_cast<Index>(a);
      const double area_a = surface_area[static_cast<std::size_t>(node_a)];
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
            const double area_b = surface_area[static_cast<std::size_t>(node_b)];
            if (!(area > 1e-12 * std::min(area_a, area_b))) continue;  // slivers of round-off
            RawPiece piece;
            piece.from = node_a;
            piece.to = node_b;
            piece.weight = area;
            piece.first_guess = 0.5 * (area / area_a * demand[static_cast<std::size_t>(node_a)] -
                                       area / area_b * demand[static_cast<std::size_t>(node_b)]);
            piece.centroid = lift_to_surface(surface, polygon_centroid(overlap, area));
            edges.push_back(piece);
          }
        });
      }
    }
  }
  std::vector<RawPiece> edges;
  for (std::vector<RawPiece>& list : surface_edges) edges.insert(edges.end(), list.begin(), list.end());
  double total_face_area = 0.0;
  for (const Index f : face_of_node) total_face_area += mesh_.face_area_vector[f].norm();
  const std::size_t nodes = face_of_node.size();
  const std::size_t real_pieces = edges.size();
  // A face whose uncovered part exceeds twice the largest rim sliver borders a part of the
  // interface where the other side is not fluid (the end of an arm against a rotor zone): its
  // uncovered remainder is a slip wall, an edge of the graph to one extra "wall" node that has
  // no closure of its own to meet, so it also takes up the small curvature mismatch of the
  // partly covered faces around such a part. Rim slivers stay with the closure correction (a
  // wall there would stop a free stream).
  std::vector<double> covered(nodes, 0.0), wall_share(nodes, 0.0);
  for (const RawPiece& e : edges) {
    covered[static_cast<std::size_t>(e.from)] += e.weight;
    covered[static_cast<std::size_t>(e.to)] += e.weight;
  }
  for (std::size_t i = 0; i < nodes; ++i) {
    const double uncovered = std::max(0.0, surface_area[i] - covered[i]);
    if (uncovered > 2.0 * sliver_bound[i]) wall_share[i] = uncovered / surface_area[i];
  }
  diagnostics_ = InterfaceDiagnostics{};
  pieces_.clear();
  if (nodes == 0) return;
  const double mean_face_area = total_face_area / static_cast<double>(nodes);

  // Components of the overlap graph, and groups of components that bound the same rotating
  // zones; the components of a group are joined by rim links.
  DisjointSets components(nodes);
  for (const RawPiece& e : edges) components.unite(static_cast<std::size_t>(e.from), static_cast<std::size_t>(e.to));
  std::map<std::size_t, std::vector<Index>> members;
  for (std::size_t i = 0; i < nodes; ++i) members[components.find(i)].push_back(static_cast<Index>(i));
  diagnostics_.components = members.size();
  std::vector<std::size_t> roots;
  for (const auto& [root, list] : members) roots.push_back(root);
  DisjointSets groups(roots.size());
  std::map<int, std::size_t> component_of_rotating_zone;
  for (std::size_t c = 0; c < roots.size(); ++c)
    for (const Index i : members[roots[c]]) {
      const int z = s.zone_rotating[static_cast<std::size_t>(zone_of_node[static_cast<std::size_t>(i)])];
      if (z < 0) continue;
      const auto [it, added] = component_of_rotating_zone.try_emplace(z, c);
      if (!added) groups.unite(c, it->second);
    }
  // Only components whose demands do not add up to zero need links (where the two sides
  // conform, every face pair is a component of its own that closes by itself).
  std::vector<char> inconsistent(roots.size(), 0);
  for (std::size_t c = 0; c < roots.size(); ++c) {
    Demand sum = Demand::Zero(), size = Demand::Zero();
    for (const Index i : members[roots[c]]) {
      sum += demand[static_cast<std::size_t>(i)];
      size += demand[static_cast<std::size_t>(i)].cwiseAbs();
    }
    for (int k = 0; k < 4; ++k) inconsistent[c] = inconsistent[c] || std::abs(sum[k]) > 1e-11 * size[k];
  }
  const double link_weight = real_pieces > 0 ? mean_face_area : 1.0;
  std::map<std::size_t, std::vector<std::size_t>> group_members;
  for (std::size_t c = 0; c < roots.size(); ++c)
    if (inconsistent[c]) group_members[groups.find(c)].push_back(c);
  // A group with one inconsistent component links it to its nearest consistent neighbour.
  for (auto& [group, list] : group_members) {
    if (list.size() != 1) continue;
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t partner = list.front();
    for (std::size_t c = 0; c < roots.size(); ++c) {
      if (c == list.front() || groups.find(c) != group) continue;
      const NearPair pair = near_pair(mesh_, face_of_node, zone_of_node, members[roots[list.front()]], members[roots[c]]);
      if (pair.distance < nearest) {
        nearest = pair.distance;
        partner = c;
      }
    }
    if (partner != list.front()) list.push_back(partner);
  }
  for (const auto& [group, list] : group_members) {
    for (std::size_t j = 1; j < list.size(); ++j) {
      NearPair best;
      for (std::size_t i = 0; i < j; ++i) {
        const NearPair pair = near_pair(mesh_, face_of_node, zone_of_node, members[roots[list[j]]], members[roots[list[i]]]);
        if (pair.distance < best.distance) best = pair;
      }
      if (best.second < 0) continue;
      // Orient the link like the pieces: from the rotating side (or the lower zone) to the other.
      Index from = best.first, to = best.second;
      const auto rank = [&](Index node) {
        const int z = s.zone_rotating[static_cast<std::size_t>(zone_of_node[static_cast<std::size_t>(node)])];
        return z >= 0 ? z : std::numeric_limits<int>::max();
      };
      if (rank(to) < rank(from)) std::swap(from, to);
      RawPiece link{from, to, link_weight, Demand::Zero(),
                    0.5 * (mesh_.face_centroid[face_of_node[static_cast<std::size_t>(from)]] +
                           mesh_.face_centroid[face_of_node[static_cast<std::size_t>(to)]])};
      edges.push_back(link);
      components.unite(static_cast<std::size_t>(from), static_cast<std::size_t>(to));
    }
  }
  const std::size_t links_end = edges.size();
  diagnostics_.rim_links = links_end - real_pieces;
  const Index wall_node = static_cast<Index>(nodes);
  for (std::size_t i = 0; i < nodes; ++i)
    if (wall_share[i] > 0.0)
      edges.push_back({static_cast<Index>(i), wall_node, wall_share[i] * surface_area[i], wall_share[i] * demand[i],
                       mesh_.face_centroid[face_of_node[i]]});
  diagnostics_.wall_remainders = edges.size() - links_end;
  const std::size_t graph_nodes = nodes + 1;
  DisjointSets joined(graph_nodes);
  for (const RawPiece& e : edges) joined.unite(static_cast<std::size_t>(e.from), static_cast<std::size_t>(e.to));

  // Right-hand sides r = S - B g, made consistent per joined component: the part that is not
  // is the closure the interface cannot have (reported, then spread evenly). The wall node's
  // component needs no such step: the wall node takes up whatever is left.
  std::vector<Demand> rhs(graph_nodes, Demand::Zero());
  std::copy(demand.begin(), demand.end(), rhs.begin());
  for (const RawPiece& e : edges) {
    rhs[static_cast<std::size_t>(e.from)] -= e.first_guess;
    rhs[static_cast<std::size_t>(e.to)] += e.first_guess;
  }
  const std::size_t wall_component = joined.find(static_cast<std::size_t>(wall_node));
  std::map<std::size_t, std::pair<Demand, int>> component_sum;
  for (std::size_t i = 0; i < nodes; ++i) {
    auto& [sum, count] = component_sum.try_emplace(joined.find(i), Demand::Zero(), 0).first->second;
    sum += rhs[i];
    ++count;
  }
  std::vector<char> grounded(graph_nodes, 0);
  grounded[static_cast<std::size_t>(wall_node)] = 1;
  for (const auto& [root, entry] : component_sum) {
    if (root == wall_component) continue;
    grounded[root] = 1;
    diagnostics_.consistency_defect = std::max(diagnostics_.consistency_defect, entry.first.head<3>().norm() / mean_face_area);
  }
  for (std::size_t i = 0; i < nodes; ++i) {
    const std::size_t root = joined.find(i);
    if (root == wall_component) continue;
    const auto& [sum, count] = component_sum[root];
    rhs[i] -= sum / count;
  }
  std::array<std::vector<double>, 4> lambda;
  for (int k = 0; k < 4; ++k) {
    lambda[static_cast<std::size_t>(k)].resize(graph_nodes);
    for (std::size_t i = 0; i < graph_nodes; ++i) lambda[static_cast<std::size_t>(k)][i] = rhs[i][k];
  }
  solve_laplacian(edges, grounded, lambda);

  // The corrected pieces, and what closure is left.
  std::vector<Demand> closure(graph_nodes, Demand::Zero());
  std::copy(demand.begin(), demand.end(), closure.begin());
  pieces_.reserve(edges.size());
  for (std::size_t p = 0; p < edges.size(); ++p) {
    const RawPiece& e = edges[p];
    Demand corrected = e.first_guess;
    for (int k = 0; k < 4; ++k)
      corrected[k] += e.weight * (lambda[static_cast<std::size_t>(k)][static_cast<std::size_t>(e.from)] -
                                  lambda[static_cast<std::size_t>(k)][static_cast<std::size_t>(e.to)]);
    closure[static_cast<std::size_t>(e.from)] -= corrected;
    closure[static_cast<std::size_t>(e.to)] += corrected;
    if (p < real_pieces)
      diagnostics_.largest_correction =
          std::max(diagnostics_.largest_correction, (corrected - e.first_guess).head<3>().norm() / e.weight);
    OverlapPiece piece;
    piece.face_a = face_of_node[static_cast<std::size_t>(e.from)];
    piece.face_b = e.to == wall_node ? -1 : face_of_node[static_cast<std::size_t>(e.to)];
    piece.cell_a = mesh_.face_owner[piece.face_a];
    piece.cell_b = e.to == wall_node ? -1 : mesh_.face_owner[piece.face_b];
    piece.area_vector = corrected.head<3>();
    piece.grid_flux = corrected[3];
    piece.centroid = e.centroid;
    piece.overlap_area = p < real_pieces ? e.weight : 0.0;
    pieces_.push_back(piece);
  }
  for (std::size_t i = 0; i < nodes; ++i)
    diagnostics_.closure_defect = std::max(diagnostics_.closure_defect, closure[i].head<3>().norm() / mean_face_area);
  diagnostics_.pieces = real_pieces;
}

}  // namespace cfd
