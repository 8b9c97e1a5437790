#include "flight_log/history.hpp"

#include "flight/file_sync.hpp"
#include "flight/frames.hpp"
#include "flight/json_config.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace flight::flight_log {
namespace {

void put(std::ofstream& out, double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, ",%.17g", v);
  out << buffer;
}

}  // namespace

HistoryWriter::HistoryWriter(const std::string& path)
    : path_(path), temp_path_(path + ".partial"), out_(temp_path_) {
  if (!out_) throw_file_error("write", temp_path_, errno);
  out_ << "step,time_s,x_m,y_m,z_m,qw,qx,qy,qz,vx_m_s,vy_m_s,vz_m_s,p_rad_s,r_rad_s,q_rad_s,"
          "roll_deg,pitch_deg,yaw_deg,forward_speed_kmh,phase,target_altitude_m,"
          "target_vertical_speed_m_s,target_forward_speed_kmh,target_roll_deg,target_pitch_deg,"
          "target_yaw_deg,heading_change_deg,throttle,aileron,elevator,rudder";
  for (int i = 0; i < 8; ++i) out_ << ",rotor" << i << "_rad_s";
  out_ << ",fx_N,fy_N,fz_N,tx_Nm,ty_Nm,tz_Nm";
  for (int i = 0; i < 8; ++i) out_ << ",thrust" << i << "_N";
  // The force's split (the force balance's airframe and rotor terms): fx = airframe + rotors.
  out_ << ",airframe_fx_N,airframe_fy_N,airframe_fz_N,rotors_fx_N,rotors_fy_N,rotors_fz_N";
  out_ << "\n";
}

HistoryWriter::HistoryWriter(const std::string& path, std::uint64_t bytes)
    : path_(path), temp_path_(path + ".partial") {
  std::error_code error;
  const auto size = std::filesystem::file_size(temp_path_, error);
  if (error || size < bytes)
    throw ConfigError(temp_path_ + ": the history to resume has " + (error ? "gone" : std::to_string(size) + " bytes") +
                      ", the checkpoint expects at least " + std::to_string(bytes));
  std::filesystem::resize_file(temp_path_, bytes);
  out_.open(temp_path_, std::ios::app);
  if (!out_) throw_file_error("append to", temp_path_, errno);
}

std::uint64_t HistoryWriter::flush() {
  out_.flush();
  if (!out_) throw_file_error("write", temp_path_, errno);
  return static_cast<std::uint64_t>(out_.tellp());
}

void HistoryWriter::write(const msg::VehicleState& s, const msg::RotorCommand& c,
                          const msg::AutopilotStatus& a, const msg::BodyLoads& l) {
  out_ << s.step;
  put(out_, s.time);
  for (double v : s.position) put(out_, v);
  for (double v : s.orientation) put(out_, v);
  for (double v : s.velocity) put(out_, v);
  for (double v : s.angular_velocity) put(out_, v);
  put(out_, rad_to_deg(a.roll));
  put(out_, rad_to_deg(a.pitch));
  put(out_, rad_to_deg(a.yaw));
  put(out_, ms_to_kmh(a.forward_speed));
  out_ << "," << a.phase;
  put(out_, a.target_altitude);
  put(out_, a.target_vertical_speed);
  put(out_, ms_to_kmh(a.target_forward_speed));
  put(out_, rad_to_deg(a.target_roll));
  put(out_, rad_to_deg(a.target_pitch));
  put(out_, rad_to_deg(a.target_yaw));
  put(out_, rad_to_deg(a.heading_change));
  put(out_, a.throttle);
  put(out_, a.aileron);
  put(out_, a.elevator);
  put(out_, a.rudder);
  for (double v : c.rotor_speed) put(out_, v);
  for (double v : l.force) put(out_, v);
  for (double v : l.torque) put(out_, v);
  for (double v : l.rotor_thrust) put(out_, v);
  for (double v : l.fuselage_force) put(out_, v);
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0;
    for (const auto& rotor : l.rotor_force) sum += rotor[static_cast<std::size_t>(axis)];
    put(out_, sum);
  }
  out_ << "\n";
}

void HistoryWriter::close() {
  out_.close();
  if (!out_) throw_file_error("finish", temp_path_, errno);
  sync_file(temp_path_);  // on the disk before it is renamed into place
  std::filesystem::rename(temp_path_, path_);
}

}  // namespace flight::flight_log
