// flight_mesh: meshes a vehicle file for the resolved fluid fidelity (issue 4, item 1).
//
//   flight_mesh --vehicle vehicles/sd03.json --preset coarse --output meshes/sd03_coarse
//
// writes <output>/<zone>.msh (MSH 4.1) for every zone ("fuselage_zone", "rotor_0" ...; or only
// those given with --zone), <output>/zones.json (the zone manifest that the resolved flow reads:
// vehicle, preset and geometry as meshed, rotor zone placement, what every patch is;
// geometry/zone_manifest.hpp) and <output>/mesh_report.txt, and prints the cells per zone, the
// geometry and meshing wall times, and the mass properties of the meshed airframe against the
// simple-solid estimate, and on stderr its progress per zone with the time left
// (flight/progress.hpp; --no-progress: none). Each zone is meshed in its own child process
// (Gmsh keeps global state, and Gmsh 4.8 may assert when one process meshes several
// geometries), --jobs at a time.
// The vehicle file is read through flight::load_vehicle (1..8 rotors), which refuses bad files
// naming the file, the key and what was expected; the exit status is then 2.

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/vehicle_geometry.hpp"
#include "geometry/zone_manifest.hpp"
#include "flight/json_config.hpp"
#include "flight/progress.hpp"
#include "flight/vehicle.hpp"

namespace {

struct Options {
  std::string vehicle_path;
  std::string preset = "coarse";
  std::string output_dir;
  std::vector<std::string> zones;
  int jobs = 2;
  bool mass_properties = true;
  bool check = false;
  bool progress = true;  // progress per zone on stderr (flight/progress.hpp)
  // Overrides of the preset's sizes [m] (0: keep the preset's), for mesh studies.
  cfd::MeshSizes size_overrides{0, 0, 0, 0, 0, 0};
  std::optional<double> blade_edge_m;  // [m] override of sizes.blade_edge_m (0: off)
};

void apply_overrides(const cfd::MeshSizes& o, cfd::MeshSizes& sizes) {
  if (o.blade_m > 0) sizes.blade_m = o.blade_m;
  if (o.hub_m > 0) sizes.hub_m = o.hub_m;
  if (o.rotor_zone_m > 0) sizes.rotor_zone_m = o.rotor_zone_m;
  if (o.fuselage_m > 0) sizes.fuselage_m = o.fuselage_m;
  if (o.farfield_m > 0) sizes.farfield_m = o.farfield_m;
}

// A running child that meshes one zone and reports through a pipe.
struct Child {
  pid_t pid = -1;
  int read_fd = -1;
  std::string zone;
};

// In the child: mesh, write one report line (or the error) to the pipe, exit.
[[noreturn]] void mesh_in_child(const flight::Vehicle& vehicle, const cfd::MeshPreset& preset,
                                const std::string& zone, const std::string& msh_path,
                                int write_fd) {
  std::ostringstream line;
  int status = 0;
  try {
    const cfd::ZoneMeshReport r = cfd::mesh_zone(vehicle, preset, zone, msh_path);
    line << "ok " << r.tetrahedra << ' ' << r.boundary_triangles << ' ' << r.geometry_seconds << ' '
         << r.mesh_seconds;
  } catch (const std::exception& e) {
    line << "error " << e.what();
    status = 1;
  }
  const std::string text = line.str();
  if (::write(write_fd, text.data(), text.size()) < 0) status = 1;
  ::close(write_fd);
  std::_Exit(status);
}

Child start_child(const flight::Vehicle& vehicle, const cfd::MeshPreset& preset,
                  const std::string& zone, const std::string& msh_path) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe() failed");
  std::cout.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork() failed");
  if (pid == 0) {
    ::close(fds[0]);
    mesh_in_child(vehicle, preset, zone, msh_path, fds[1]);
  }
  ::close(fds[1]);
  return {pid, fds[0], zone};
}

// Waits for the child; returns its report line.
std::string finish_child(const Child& child) {
  std::string text;
  char buffer[512];
  ssize_t n = 0;
  while ((n = ::read(child.read_fd, buffer, sizeof buffer)) > 0)
    text.append(buffer, static_cast<std::size_t>(n));
  ::close(child.read_fd);
  int status = 0;
  ::waitpid(child.pid, &status, 0);
  if (text.empty() && WIFSIGNALED(status))
    text = "error the meshing process crashed (signal " + std::to_string(WTERMSIG(status)) +
           "; Gmsh 4.8 does this on some size combinations, try other sizes)";
  if (text.empty())
    text =
        "error the meshing process ended without a report (status " + std::to_string(status) + ")";
  return text;
}

cfd::ZoneMeshReport parse_report(const std::string& zone, const std::string& msh_path,
                                 const std::string& line) {
  std::istringstream in(line);
  std::string word;
  in >> word;
  if (word != "ok")
    throw std::runtime_error(zone + ": " + line.substr(std::min<std::size_t>(line.size(), 6)));
  cfd::ZoneMeshReport r;
  r.zone = zone;
  r.msh_path = msh_path;
  in >> r.tetrahedra >> r.boundary_triangles >> r.geometry_seconds >> r.mesh_seconds;
  return r;
}

// The zone's line of the table on stdout, as soon as it is meshed.
void print_zone(const cfd::ZoneMeshReport& r) {
  std::cout << std::left << std::setw(16) << r.zone << std::right << std::setw(10) << r.tetrahedra
            << std::setw(12) << r.boundary_triangles << std::fixed << std::setprecision(2)
            << std::setw(10) << r.geometry_seconds << std::setw(10) << r.mesh_seconds << '\n'
            << std::flush;
}

// Waits up to a second for one of the children to end; returns its index, or nothing when the
// second passed first (the caller's progress then shows the time moving).
std::optional<std::size_t> next_finished(const std::vector<Child>& running) {
  std::vector<pollfd> fds;
  for (const Child& c : running) fds.push_back({c.read_fd, POLLIN, 0});
  if (::poll(fds.data(), fds.size(), 1000) <= 0) return std::nullopt;
  for (std::size_t i = 0; i < fds.size(); ++i)
    if (fds[i].revents != 0) return i;
  return std::nullopt;
}

// Meshes the zones, --jobs at a time, taking each child's report as it ends (a small rotor
// zone need not wait for the fuselage zone started before it). The reports come back in the
// zones' order, whatever order they finished in.
std::vector<cfd::ZoneMeshReport> mesh_all(const flight::Vehicle& vehicle,
                                          const cfd::MeshPreset& preset,
                                          const std::vector<std::string>& zones,
                                          const std::string& dir, int jobs, flight::Progress& progress) {
  std::vector<cfd::ZoneMeshReport> reports;
  std::vector<Child> running;
  std::size_t next = 0;
  long long cells = 0;
  std::string first_error;
  while (next < zones.size() || !running.empty()) {
    while (next < zones.size() && static_cast<int>(running.size()) < jobs) {
      running.push_back(
          start_child(vehicle, preset, zones[next], dir + "/" + zones[next] + ".msh"));
      ++next;
    }
    const auto finished = next_finished(running);
    if (!finished) {
      progress.tick();
      continue;
    }
    const Child child = running[*finished];
    running.erase(running.begin() + static_cast<std::ptrdiff_t>(*finished));
    try {
      reports.push_back(
          parse_report(child.zone, dir + "/" + child.zone + ".msh", finish_child(child)));
      print_zone(reports.back());
      cells += reports.back().tetrahedra;
      progress.update(static_cast<double>(reports.size()),
                      child.zone + ": " + std::to_string(reports.back().tetrahedra) + " cells (" +
                          std::to_string(cells) + " so far)");
    } catch (const std::exception& e) {
      if (first_error.empty()) first_error = e.what();
      std::cerr << "flight_mesh: " << e.what() << '\n';
    }
  }
  if (!first_error.empty()) throw std::runtime_error("not every zone was meshed (errors above)");
  const auto order = [&](const cfd::ZoneMeshReport& r) {
    return std::find(zones.begin(), zones.end(), r.zone) - zones.begin();
  };
  std::sort(reports.begin(), reports.end(),
            [&](const auto& a, const auto& b) { return order(a) < order(b); });
  progress.finish(std::to_string(zones.size()) + " zones, " + std::to_string(cells) + " cells");
  return reports;
}

// Reads every written zone back through cfd::read_gmsh (which builds the cfd::Mesh and refuses
// bad cells) and prints its volume and patches with their face counts and areas.
void check_meshes(std::ostream& out, const flight::Vehicle& vehicle,
                  const std::vector<cfd::ZoneMeshReport>& reports) {
  for (const auto& r : reports) {
    const cfd::Mesh mesh = cfd::read_gmsh(r.msh_path, cfd::vehicle_patch_kinds(vehicle));
    double volume_m3 = 0.0;
    for (const double v : mesh.cell_volume) volume_m3 += v;
    out << "check " << r.zone << ": " << mesh.cell_count() << " cells, " << mesh.face_count()
        << " faces, volume " << std::setprecision(4) << volume_m3 << " m^3; patches:";
    for (const cfd::Patch& p : mesh.patches) {
      double area_m2 = 0.0;
      for (cfd::Index f = p.first_face; f < p.first_face + p.face_count; ++f)
        area_m2 += mesh.face_area_vector[f].norm();
      out << ' ' << p.name << " (" << p.face_count << " faces, " << area_m2 << " m^2)";
    }
    out << '\n';
  }
}

void print_matrix(std::ostream& out, const Eigen::Matrix3d& m) {
  for (int r = 0; r < 3; ++r)
    out << "    [" << std::setw(10) << m(r, 0) << ' ' << std::setw(10) << m(r, 1) << ' '
        << std::setw(10) << m(r, 2) << "]\n";
}

void print_mass_properties(std::ostream& out, const flight::Vehicle& vehicle,
                           const cfd::MeshPreset& preset) {
  const flight::MassProperties geometry = cfd::geometry_mass_properties(vehicle, preset.geometry);
  const flight::MassProperties& simple = vehicle.mass_properties;
  out << std::fixed << std::setprecision(4) << "mass properties at " << vehicle.mass_kg
      << " kg (geometry frame):\n  meshed airframe: volume " << geometry.volume_m3
      << " m^3, centre of mass [" << geometry.center_of_mass_m.transpose()
      << "] m, inertia [kg m^2]:\n";
  print_matrix(out, geometry.inertia_kg_m2);
  out << "  simple solids:   volume " << simple.volume_m3 << " m^3, centre of mass ["
      << simple.center_of_mass_m.transpose() << "] m, inertia [kg m^2]:\n";
  print_matrix(out, simple.inertia_kg_m2);
}

int run(const Options& o) {
  const flight::Vehicle vehicle =
      flight::load_vehicle(o.vehicle_path, flight::RotorCountRule::one_to_eight);
  cfd::MeshPreset preset = cfd::mesh_preset(o.preset);
  apply_overrides(o.size_overrides, preset.sizes);
  if (o.blade_edge_m) preset.sizes.blade_edge_m = *o.blade_edge_m;
  if (const std::string problem = cfd::blade_edge_size_problem(preset.sizes); !problem.empty())
    throw std::invalid_argument("--blade-edge-size: " + problem);
  std::vector<std::string> zones = o.zones.empty() ? cfd::zone_names(vehicle) : o.zones;
  cfd::rotor_zones(vehicle, preset.geometry);  // refuses overlapping zones before any meshing
  std::filesystem::create_directories(o.output_dir);
  std::cout << "flight_mesh: " << vehicle.name << " (" << o.vehicle_path << "), preset "
            << preset.name << " (sizes [m]: blades " << preset.sizes.blade_m << ", hubs "
            << preset.sizes.hub_m << ", interfaces " << preset.sizes.rotor_zone_m << ", fuselage "
            << preset.sizes.fuselage_m << ", far field " << preset.sizes.farfield_m
            << (preset.sizes.blade_edge_m > 0 ? ", blade edges " + std::to_string(preset.sizes.blade_edge_m) : "")
            << ")"
            << ", " << zones.size() << " zones, " << o.jobs << " at a time, into " << o.output_dir
            << "/\n"
            << std::left << std::setw(16) << "zone" << std::right << std::setw(10) << "tets"
            << std::setw(12) << "triangles" << std::setw(10) << "occ [s]" << std::setw(10)
            << "mesh [s]" << '\n';
  // Progress per zone done; the time left is the zones' mean rate so far times the zones left
  // (the cells of a zone are known only once it is meshed, so they cannot weigh the estimate).
  // The fuselage zone (half the cells of the coarse sd03) takes one job for most of the run
  // while the rotor zones, alike, pass through the other; the estimate errs long once it is
  // done. Coarse sd03, 2 jobs, loaded machine (2026-12-21): 1 min 27 s in all; "left ~1 min
  // 52 s" after the first zone (at 14 s), "~55 s" after the fifth (at 1 min 09 s, 18 s left).
  flight::Progress progress({"mesh", "zone", static_cast<double>(zones.size())},
                            {flight::progress_output(2, !o.progress)});
  const auto reports = mesh_all(vehicle, preset, zones, o.output_dir, o.jobs, progress);
  cfd::write_zone_manifest(o.output_dir + "/" + cfd::zone_manifest_file,
                           cfd::make_zone_manifest(vehicle, o.vehicle_path, preset));
  long long total = 0;
  double mesh_seconds = 0.0;
  std::ofstream report_file(o.output_dir + "/mesh_report.txt");
  report_file << "# vehicle " << o.vehicle_path << " preset " << preset.name
              << "\n# zone tetrahedra boundary_triangles geometry_s mesh_s file\n";
  for (const auto& r : reports) {
    total += r.tetrahedra;
    mesh_seconds += r.geometry_seconds + r.mesh_seconds;
    report_file << r.zone << ' ' << r.tetrahedra << ' ' << r.boundary_triangles << ' '
                << r.geometry_seconds << ' ' << r.mesh_seconds << ' ' << r.msh_path << '\n';
  }
  std::cout << std::left << std::setw(16) << "total" << std::right << std::setw(10) << total
            << "   (sum of zone wall times " << std::fixed << std::setprecision(1) << mesh_seconds
            << " s)\n";
  if (o.check) check_meshes(std::cout, vehicle, reports);
  if (o.mass_properties) print_mass_properties(std::cout, vehicle, preset);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "flight_mesh: mesh a vehicle file into one MSH 4.1 file per zone (fuselage zone, rotor "
      "zones)"};
  Options o;
  app.add_option("--vehicle", o.vehicle_path, "vehicle file (vehicles/*.json)")->required();
  std::string presets;
  for (const auto& name : cfd::mesh_preset_names()) presets += (presets.empty() ? "" : ", ") + name;
  app.add_option("--preset", o.preset, "mesh size preset: " + presets)->capture_default_str();
  app.add_option("--output", o.output_dir, "output folder for <zone>.msh and mesh_report.txt")
      ->required();
  app.add_option("--zone", o.zones, "only these zones (fuselage_zone, rotor_0 ...); default all");
  app.add_option("--jobs", o.jobs, "zones meshed at the same time")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_flag("!--no-mass-properties", o.mass_properties,
               "skip the mass properties of the meshed airframe");
  app.add_flag("!--no-progress", o.progress, "no progress per zone on stderr");
  app.add_flag("--check", o.check, "read every zone back into a cfd::Mesh and list its patches");
  app.add_option("--blade-size", o.size_overrides.blade_m,
                 "override: element size on the blades [m]");
  app.add_option("--blade-edge-size", o.blade_edge_m,
                 "override: element size at the blades' leading and trailing edges [m], growing "
                 "to the blade size away from them (0: none, the presets' default)");
  app.add_option("--hub-size", o.size_overrides.hub_m, "override: element size on the hubs [m]");
  app.add_option("--interface-size", o.size_overrides.rotor_zone_m,
                 "override: element size on the rotor zone boundaries [m]");
  app.add_option("--fuselage-size", o.size_overrides.fuselage_m,
                 "override: element size on the fuselage [m]");
  app.add_option("--farfield-size", o.size_overrides.farfield_m,
                 "override: element size on the far-field sphere [m]");
  CLI11_PARSE(app, argc, argv);
  try {
    return run(o);
  } catch (const flight::ConfigError& e) {
    std::cerr << "flight_mesh: bad vehicle file: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "flight_mesh: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "flight_mesh: " << e.what() << '\n';
    return 1;
  }
}
