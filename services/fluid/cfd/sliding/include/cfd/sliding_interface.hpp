#pragma once
// The multi-axis sliding mesh (issue 4 item 4, the paper's section 2.3): several zones in one
// Mesh, each rotating zone (a rotor's cylinder) turning rigidly about its own axis every
// physical step, and non-conforming interfaces between zones that exchange fluxes over the
// overlaps of their faces, recomputed every step.
//
// Its parts, each in its own file and tested on its own:
//   zone assembly      this file's SlidingMesh constructor: rotating zones, interfaces paired and
//                      split into surfaces of revolution (cfd/multi_zone.hpp joins the zones)
//   rotation           cfd/zone_rotation.hpp: every zone turned rigidly by its angle
//   overlap clipping   cfd/overlap_clipping.hpp: faces as polygons on the common surface, clipped
//   closure            cfd/interface_closure.hpp: the pieces corrected so that every face closes
// and update_interfaces, which runs them per step in phases (grid speeds, clipping, closure).
//
// How to use it (the solver does the per-step work itself):
//
//   // flight_mesh's zone files, in the order of the zone manifest (geometry/zone_manifest.hpp):
//   Mesh mesh = read_zone_files({"fuselage_zone.msh", "rotor_0.msh", ...}, manifest.patch_kinds());
//   // one RotatingZone per rotor, placed as the manifest says (resolved/vehicle_zones.hpp):
//   //   {"rotor_<i>", zone.hub_m, zone.axis, |omega_i|, sense}
//   SlidingMesh sliding(std::move(mesh), zones, manifest.interface_pairs());
//   Solver solver(sliding, config);         // refers to sliding.mesh(); `sliding` must outlive it
//   solver.set_zone_angular_speeds(w);      // any time, e.g. the commanded rotor speeds [rad per time unit]
//   solver.set_rigid_motion(V, omega);      // the whole domain's motion, as for a single zone
//   solver.step(dt);                        // turns every zone by omega_i dt, recomputes overlaps, marches
//
// Once a solver works on it, the mesh changes only through the solver (set_zone_angular_speeds,
// step, restore_flow_state), which then refreshes what depends on it; the mutators below
// (set_angular_speed, rotate, set_angles, update_interfaces) are for a mesh without a solver,
// or for tests and benchmarks that call Solver::refresh_sliding_geometry after them.
//
// Units: lengths are those of the mesh files, and the axis points must be in the same units.
// flight_mesh writes metres while the solver's lengths are in L (DESIGN.md section 4), so scale
// the node positions (and hub_m) by 1/L, or the speeds, consistently: omega [rad per time
// unit] with time in L/c.
//
// A single Gmsh file whose physical volumes are the zones and whose interface surfaces are
// shared (conforming at the start) works too: read_gmsh_elements, separate_zones_at_interfaces,
// build_mesh.
//
// Interfaces. A patch of BoundaryKind::interface holds the faces of both of its sides (a patch
// name like interface_rotor_0 appears in both zone files; the side of a face is the zone of its
// cell), or one side only: two one-sided patches are the two sides of one interface when an
// InterfacePair given to the constructor names them (flight_mesh meshes a coaxial pair's common
// disc in both rotors' files, and its zones.json says which patches face each other:
// ZoneManifest::interface_pairs). Each interface is split into its surfaces of revolution about the rotating
// zone's axis: planar discs or annuli (all nodes of a face at one axial position) and one
// cylinder (the other faces). The faces of the two sides are mapped onto the common surface,
// (u, v) in the plane for a disc, (R theta, axial) for the cylinder, clipped against each
// other (Sutherland-Hodgman; faces are convex triangles and quadrilaterals) into overlap
// pieces. Each piece is an extra face between a cell of side A and a cell of side B: one
// flux, added to one and subtracted from the other, so mass, momentum and energy are
// conserved to round-off by construction.
//
// Free-stream preservation. The two sides' facets are different polygons on the same curved
// surface, so no piece area vector can be at once the share of face f of side A and of face h
// of side B. We want both: conservation (one vector per piece) and closure (the pieces of
// every interface face sum to that face's area vector, so every cell's surface stays closed
// and a uniform flow stays uniform). Start from the average of the two shares,
//   g_p = (a_p/a_f S_f - a_p/a_h S_h) / 2          (a_p the overlap area, S outward of each cell)
// and take the smallest correction, in the norm sum_p |s_p - g_p|^2 / a_p, that makes every
// face close: with the incidence B (+1 at the A face, -1 at the B face of each piece) the
// constraint is B s = S, and the minimiser is s_p = g_p + a_p (lambda_f - lambda_h) with the
// graph Laplacian solve B W B^T lambda = S - B g (W = diag a_p), by a sparse LDL^T
// factorisation that serves the four right-hand sides (the three area components and the grid
// flux, below) at once. The system is singular (constants per connected
// component) and consistent when each component's demands sum to zero, which holds when its
// faces make closed surfaces on both sides: all the interfaces around a rotor zone together.
// A disc and the cylinder of one interface only touch at the rim, so the components of one
// group (the surfaces that bound one set of rotating zones) whose demands do not sum to zero
// on their own are joined by "rim links": zero-area pieces between nearly the nearest faces
// of two components across the interface, which carry only the small mismatch of the two
// sides' rims (one link per joined component; on the coarse sd03 mesh 4 links in all). Where
// the sides conform, every face pair closes on its own area and needs no link, but spinning
// zones still link their pairs for the grid flux (a facet of the cylinder sweeps volume, the
// fixed facet over it does not). Why a least-squares correction and not
// an exact elimination along a spanning tree: the tree would pile the whole mismatch onto a
// few pieces; the Laplacian spreads it smoothly and in proportion to the piece sizes, and the
// correction vanishes where the faces conform (then g_p = S_f = -S_h exactly).
// The grid-speed flux (the swept volume per unit time, x_dot.S) gets the same treatment with
// a fourth right-hand side, so the geometric conservation law holds with spinning zones: the
// rate of volume swept by the pieces of a face equals that of the face, and every cell's
// volume stays constant as it must under rigid motion.
//
// Gradients (first version): the least-squares stencil of a cell keeps one entry per
// interface face, with the overlap-weighted mean of the values and centroids of the cells
// across it (solver.cpp); the MUSCL state on a piece is the cell's limited gradient taken to
// the piece centroid. The limiter is not re-checked at the piece centroids.
//
// Where one side has fluid and the other has none (on the coarse sd03 mesh, the end of each arm
// touches the lower rotor zone's cylinder: about 0.007 L^2 of it has no fuselage-zone face), a
// face whose uncovered part is larger than twice the largest sliver that two polygonal rims can
// leave (L^3/(8r) for longest edge L at radius r) keeps that remainder as a slip wall
// (OverlapPiece with cell_b = -1). What is left uncovered below that bound and is no rim
// sliver cannot be closed consistently: InterfaceDiagnostics::consistency_defect and
// closure_defect then show it, spread evenly over the component's faces.
//
// Not handled: more than one cylinder per interface.

#include "cfd/interface_closure.hpp"
#include "cfd/mesh.hpp"
#include "cfd/multi_zone.hpp"
#include "cfd/zone_rotation.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace cfd {

// --- Rotating zones -------------------------------------------------------------------------

enum class RotationSense { counter_clockwise, clockwise };  // seen from the tip of the axis

struct RotatingZone {
  std::string zone;                   // a Zone::name of the mesh
  Vec3 axis_point = Vec3::Zero();     // a point on the axis [L]
  Vec3 axis = Vec3::UnitZ();          // unit axis (normalised on construction)
  double angular_speed = 0.0;         // |omega| [rad per time unit]
  RotationSense sense = RotationSense::counter_clockwise;

  Vec3 angular_velocity() const;      // the signed omega vector [rad per time unit]
};

// One overlap of an interface face of side A with one of side B: an extra face of the flux
// loop between cell_a and cell_b. With cell_b = face_b = -1 it is the uncovered remainder of
// face_a (the other side is not fluid there, e.g. the end of an arm touching a rotor zone): a
// slip wall of cell_a.
struct OverlapPiece {
  Index cell_a = 0, cell_b = 0;
  Index face_a = 0, face_b = 0;    // the mesh faces whose overlap this is
  Vec3 area_vector = Vec3::Zero(); // closure-corrected, out of cell_a into cell_b [L^2]
  Vec3 centroid = Vec3::Zero();    // on the common surface [L]
  double grid_flux = 0.0;          // x_dot . S, the swept volume per unit time [c L^2]
  double overlap_area = 0.0;       // clipped area on the common surface; 0 for a rim link [L^2]
};


class SlidingMesh {
 public:
  // Takes the mesh (its interface patches hold both sides' faces, one zone per side) and the
  // rotating zones. Every interface must have a rotating zone on at least one side; it gives
  // the axis that the interface's surfaces are surfaces of revolution of. An interface patch
  // with faces in one zone only must be one side of a pair (its zone file's side; the manifest
  // of the meshes says which, ZoneManifest::interface_pairs).
  SlidingMesh(Mesh mesh, std::vector<RotatingZone> zones, const std::vector<InterfacePair>& pairs = {});
  ~SlidingMesh();
  SlidingMesh(const SlidingMesh&) = delete;
  SlidingMesh& operator=(const SlidingMesh&) = delete;

  const Mesh& mesh() const { return mesh_; }
  const std::vector<RotatingZone>& rotating_zones() const { return zones_; }
  void set_angular_speed(std::size_t rotating_zone, double angular_speed);
  double angle(std::size_t rotating_zone) const;  // [rad], signed

  // Turns every rotating zone by its omega dt (or to the given angles, for tests): node
  // positions, face centroids and area vectors, cell centroids. Volumes do not change.
  void rotate(double dt);
  void set_angles(std::span<const double> angles);

  // Rotating zone of a cell, -1 if it does not rotate; rotation matrix of a rotating zone
  // from the mesh as given.
  int rotating_zone_of_cell(Index cell) const { return cell_rotating_zone_[cell]; }
  const Eigen::Matrix3d& rotation(std::size_t rotating_zone) const;
  Vec3 zone_angular_velocity(std::size_t rotating_zone) const { return zones_[rotating_zone].angular_velocity(); }

  // Grid speed x_dot.n of every face [c] for the whole domain's rigid motion (V + Omega x x_f)
  // plus each rotating zone's own omega_i x (x_f - c_i); then the overlap pieces of every
  // interface with their closure-corrected area vectors and grid fluxes.
  void update_interfaces(const Vec3& velocity, const Vec3& angular_velocity, std::span<double> face_grid_speed);

  const std::vector<OverlapPiece>& pieces() const { return pieces_; }
  const InterfaceDiagnostics& diagnostics() const { return diagnostics_; }
  // True for the boundary faces of interface patches.
  bool is_interface_face(Index face) const;

 private:
  struct Surfaces;  // the interfaces' surfaces of revolution and the work arrays (.cpp)

  // Zone assembly: the rotating zone of every mesh zone and cell, the mesh zone of every face.
  void assign_zones();
  // The phases of update_interfaces.
  void update_grid_speeds(const Vec3& velocity, const Vec3& angular_velocity, std::span<double> face_grid_speed) const;
  OverlapGraph clip_interfaces(std::span<const double> face_grid_speed, std::vector<Index>& face_of_node) const;
  void clip_surface(std::size_t surface, Index base, std::span<const double> face_grid_speed, OverlapGraph& graph,
                    std::vector<Index>& face_of_node, std::vector<GraphEdge>& edges) const;

  Mesh mesh_;
  std::vector<RotatingZone> zones_;
  std::unique_ptr<Surfaces> surfaces_;
  std::vector<int> cell_rotating_zone_;
  std::unique_ptr<ZoneRotation> rotation_;
  std::vector<OverlapPiece> pieces_;
  InterfaceDiagnostics diagnostics_;
};

}  // namespace cfd
