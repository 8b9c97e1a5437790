/* external_autopilot: an autopilot written outside the project's C++ code, on Cyclone DDS's
 * C API and the C types that idlc generates from idl/flight.idl (nothing else of the project).
 * It shows the contract an external autopilot meets (README "External autopilot"):
 *   - subscribe to VehicleState, publish RotorCommand, both reliable, transient-local,
 *     keep-last 1000, plain CDR (XCDR1);
 *   - answer every VehicleState step k with one RotorCommand carrying the same step and time;
 *   - before going on from the first command, wait until the readers of RotorCommand (the
 *     fluid, and the monitor and recorder of deploy/flight.sh: --readers, default 3) are
 *     matched and have acknowledged it, so that no reader joins after the first steps left
 *     the keep-last history;
 *   - stop after the state marked `last`.
 * It flies the paper's turn (accelerate to 60 km/h, bank 30 deg, turn 90 deg, straight) with a
 * simple cascade whose gains come from pole placement on the SISO models of the paper's eqs.
 * 9-12, for the default vehicle (vehicles/sd03.json; its constants below, overridable).
 *
 *   external_autopilot [--domain ID] [--readers N] [--hover-speed RAD_S] [--bank-deg DEG]
 *                      [--speed-kmh KMH]
 * Cyclone reads its configuration from CYCLONEDDS_URI (deploy/dds/cyclonedds.xml).
 */
#include "flight.h"

#include <dds/dds.h>

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ROTORS 8
#define PI 3.14159265358979323846
#define GRAVITY 9.80665 /* [m/s^2] */

/* The default vehicle (vehicles/sd03.json and its rotor model): mass, principal inertia,
 * lever arm of each rotor about the roll and pitch axes, and the rotor model linearised at
 * hover (K_T = dT/dOmega, K_A = dQ/dOmega per rotor). */
static double mass_kg = 400.0;
static double inertia_roll = 96.55, inertia_yaw = 210.67, inertia_pitch = 202.14; /* [kg m^2] */
static double arm_m = 1.3;
static double k_thrust = 4.68;   /* [N/(rad/s)] */
static double k_torque = 0.379;  /* [N m/(rad/s)] */
static double hover_speed = 209.68; /* [rad/s] */
static double min_speed = 60.0, max_speed = 320.0; /* [rad/s] */

/* Mixer signs of the coaxial X8 (rotor order of idl/flight.idl: FL upper, FL lower, FR upper,
 * FR lower, RR upper, RR lower, RL upper, RL lower; spin senses of vehicles/sd03.json). */
static const double roll_sign[ROTORS] = {+1, +1, -1, -1, -1, -1, +1, +1};
static const double pitch_sign[ROTORS] = {+1, +1, +1, +1, -1, -1, -1, -1};
static const double yaw_sign[ROTORS] = {-1, +1, +1, -1, -1, +1, +1, -1};

/* A PI controller with output limits and conditional integration (no windup). */
typedef struct {
  double kp, ki, integral, min, max;
} pi_controller;

static pi_controller pi_design(double plant_gain, double bandwidth, double damping, double limit) {
  /* Closed loop of PI on b/s: s^2 + b kp s + b ki, so kp = 2 zeta wn / b, ki = wn^2 / b. */
  pi_controller c = {2.0 * damping * bandwidth / plant_gain, bandwidth * bandwidth / plant_gain,
                     0.0, -limit, limit};
  return c;
}

static double pi_update(pi_controller* c, double error, double dt) {
  const double candidate = c->integral + error * dt;
  double u = c->kp * error + c->ki * candidate;
  if (u > c->max) u = c->max;
  else if (u < c->min) u = c->min;
  else c->integral = candidate;
  return u;
}

static double clamp(double v, double lo, double hi) { return v < lo ? lo : (v > hi ? hi : v); }
static double wrap(double a) { return atan2(sin(a), cos(a)); }

/* Euler angles of the project's convention: R = Ry(yaw) Rz(pitch) Rx(roll). */
static void euler(const double q[4], double* roll, double* pitch, double* yaw) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r00 = 1 - 2 * (y * y + z * z), r10 = 2 * (x * y + w * z);
  const double r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - w * x);
  const double r20 = 2 * (x * z - w * y);
  *pitch = asin(clamp(r10, -1.0, 1.0));
  *roll = atan2(-r12, r11);
  *yaw = atan2(-r20, r00);
}

static volatile sig_atomic_t interrupted = 0;
static dds_entity_t waitset_for_signal = 0;
static void on_signal(int sig) {
  (void)sig;
  interrupted = 1;
  dds_waitset_set_trigger(waitset_for_signal, true);  /* wakes the wait below */
}

static void check(dds_return_t rc, const char* what) {
  if (rc < 0) {
    fprintf(stderr, "external_autopilot: %s failed: %s\n", what, dds_strretcode(rc));
    exit(1);
  }
}

/* Waits up to 60 s until `wanted` readers are matched with the writer. */
static void wait_for_readers(dds_entity_t writer, int wanted) {
  for (int tries = 0; tries < 6000; ++tries) {
    dds_publication_matched_status_t status;
    check(dds_get_publication_matched_status(writer, &status), "dds_get_publication_matched_status");
    if ((int)status.current_count >= wanted) return;
    dds_sleepfor(DDS_MSECS(10));
  }
  fprintf(stderr, "external_autopilot: fewer than %d RotorCommand readers matched within 60 s\n", wanted);
  exit(3);
}

int main(int argc, char** argv) {
  int domain = 0;
  int readers = 3; /* fluid, monitor, recorder */
  double bank = 30.0 * PI / 180.0, target_speed = 60.0 / 3.6, tolerance = 2.0 / 3.6;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!strcmp(argv[i], "--domain")) domain = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--readers")) readers = atoi(argv[i + 1]);
    else if (!strcmp(argv[i], "--hover-speed")) hover_speed = atof(argv[i + 1]);
    else if (!strcmp(argv[i], "--bank-deg")) bank = atof(argv[i + 1]) * PI / 180.0;
    else if (!strcmp(argv[i], "--speed-kmh")) target_speed = atof(argv[i + 1]) / 3.6;
    else {
      fprintf(stderr, "external_autopilot: unknown option %s\n", argv[i]);
      return 2;
    }
  }

  /* 1. A participant, the two topics and their QoS (the project's step_stream profile). */
  const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  check(participant, "dds_create_participant");
  const dds_entity_t state_topic =
      dds_create_topic(participant, &flight_VehicleState_desc, "VehicleState", NULL, NULL);
  check(state_topic, "dds_create_topic(VehicleState)");
  const dds_entity_t command_topic =
      dds_create_topic(participant, &flight_RotorCommand_desc, "RotorCommand", NULL, NULL);
  check(command_topic, "dds_create_topic(RotorCommand)");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1000);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  const dds_entity_t reader = dds_create_reader(participant, state_topic, qos, NULL);
  check(reader, "dds_create_reader(VehicleState)");
  const dds_entity_t writer = dds_create_writer(participant, command_topic, qos, NULL);
  check(writer, "dds_create_writer(RotorCommand)");
  dds_delete_qos(qos);

  /* 2. A waitset on new states, which Ctrl-C also triggers. */
  const dds_entity_t waitset = dds_create_waitset(participant);
  check(waitset, "dds_create_waitset");
  const dds_entity_t new_state = dds_create_readcondition(reader, DDS_ANY_STATE);
  check(new_state, "dds_create_readcondition");
  check(dds_waitset_attach(waitset, new_state, 0), "dds_waitset_attach");
  waitset_for_signal = waitset;
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);

  /* 3. The cascade's loops from the SISO plants b = d(rate)/d(handling value). */
  const double b_roll = ROTORS * arm_m * k_thrust / inertia_roll;
  const double b_pitch = ROTORS * arm_m * k_thrust / inertia_pitch;
  const double b_yaw = ROTORS * k_torque / inertia_yaw;
  const double b_vy = ROTORS * k_thrust / mass_kg;
  pi_controller roll_rate = pi_design(b_roll, 10.0, 0.8, 40.0);
  pi_controller pitch_rate = pi_design(b_pitch, 10.0, 0.8, 40.0);
  pi_controller yaw_rate = pi_design(b_yaw, 4.0, 0.8, 60.0);
  pi_controller vertical = pi_design(b_vy, 2.0, 1.0, 80.0);
  pi_controller forward = pi_design(-GRAVITY, 0.5, 1.0, 15.0 * PI / 180.0); /* pitch -> v: -g/s */
  const double attitude_gain = 2.5, altitude_gain = 0.8; /* [1/s] outer loops, ~1/4 inner */

  int phase = 0; /* 0 accelerate, 1 turn, 2 straight */
  int started = 0;
  double target_altitude = 0, target_yaw = 0, previous_yaw = 0, heading_change = 0, dt = 1e-3;
  double previous_time = 0;
  unsigned long long steps = 0;

  /* 4. One command per state, until the state marked last. */
  for (;;) {
    flight_VehicleState state;
    void* samples[1] = {&state};
    dds_sample_info_t info;
    const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
    check(n, "dds_take");
    if (n == 0) {
      if (interrupted) break;
      const dds_return_t woken = dds_waitset_wait(waitset, NULL, 0, DDS_SECS(60));
      check(woken, "dds_waitset_wait");
      if (woken == 0 && started) { /* before the first state it waits for the flight to start */
        fprintf(stderr, "external_autopilot: no VehicleState for 60 s after step %llu: the flight is gone\n", steps);
        return 3;
      }
      continue;
    }
    if (!info.valid_data) continue;

    double roll, pitch, yaw;
    euler(state.orientation, &roll, &pitch, &yaw);
    if (!started) {
      target_altitude = state.position[1];
      target_yaw = previous_yaw = yaw;
      started = 1;
    } else if (state.time > previous_time) {
      dt = state.time - previous_time;
    }
    previous_time = state.time;
    const double vx = state.velocity[0], vy = state.velocity[1], vz = state.velocity[2];
    const double forward_speed = vx * cos(yaw) - vz * sin(yaw);
    const double horizontal_speed = hypot(vx, vz);

    /* Flight plan (the paper's section 3.3). */
    heading_change += wrap(yaw - previous_yaw);
    previous_yaw = yaw;
    if (phase == 0 && fabs(forward_speed - target_speed) < tolerance) {
      phase = 1;
      heading_change = 0;
    } else if (phase == 1 && fabs(heading_change) >= PI / 2) {
      phase = 2;
    }
    const double target_roll = phase == 1 ? bank : 0.0;

    /* Coordinated turn: the nose follows the velocity, which turns at -g tan(roll) / v. */
    const double coordinated = phase == 0 ? 0.0 : -GRAVITY * tan(roll) / fmax(horizontal_speed, 5.0);
    target_yaw = wrap(target_yaw + coordinated * dt);
    const double target_pitch = pi_update(&forward, target_speed - forward_speed, dt);

    /* Target Euler rates, then body rates (w = E(roll, pitch) * Euler rates). */
    const double roll_dot = attitude_gain * (target_roll - roll);
    const double pitch_dot = attitude_gain * (target_pitch - pitch);
    const double yaw_dot = coordinated + attitude_gain * wrap(target_yaw - yaw);
    const double wx = roll_dot + yaw_dot * sin(pitch);
    const double wy = pitch_dot * sin(roll) + yaw_dot * cos(pitch) * cos(roll);
    const double wz = pitch_dot * cos(roll) - yaw_dot * cos(pitch) * sin(roll);

    const double aileron = pi_update(&roll_rate, wx - state.angular_velocity[0], dt);
    const double rudder = pi_update(&yaw_rate, wy - state.angular_velocity[1], dt);
    const double elevator = pi_update(&pitch_rate, wz - state.angular_velocity[2], dt);
    const double target_vy = clamp(altitude_gain * (target_altitude - state.position[1]), -3.0, 3.0);
    const double tilt = GRAVITY * (1.0 / (cos(roll) * cos(pitch)) - 1.0) / b_vy;
    const double throttle = pi_update(&vertical, target_vy - vy, dt) + tilt;

    flight_RotorCommand command;
    command.step = state.step;
    command.time = state.time;
    for (int i = 0; i < ROTORS; ++i)
      command.rotor_speed[i] = clamp(hover_speed + throttle + roll_sign[i] * aileron +
                                         pitch_sign[i] * elevator + yaw_sign[i] * rudder,
                                     min_speed, max_speed);
    if (steps == 0) wait_for_readers(writer, readers);
    check(dds_write(writer, &command), "dds_write(RotorCommand)");
    if (steps == 0 && dds_wait_for_acks(writer, DDS_SECS(60)) != DDS_RETCODE_OK) {
      fprintf(stderr, "external_autopilot: the first RotorCommand was not acknowledged within 60 s\n");
      return 3;
    }
    ++steps;
    if (state.last) break;
  }

  /* 5. Make sure the last command arrived, then clean up. */
  dds_wait_for_acks(writer, DDS_SECS(5));
  printf("external_autopilot: answered %llu states%s\n", steps, interrupted ? " (interrupted)" : "");
  check(dds_delete(participant), "dds_delete");
  return interrupted ? 130 : 0;
}
