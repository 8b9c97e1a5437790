/* external_autopilot: an autopilot written outside the project's C++ code, on Cyclone DDS's
 * C API and the C types that idlc generates from idl/flight.idl (nothing else of the project).
 * It meets the contract of docs/external_autopilot.md:
 *   - subscribe to VehicleState, publish RotorCommand, both reliable, transient-local,
 *     keep-all within 1000 samples (a write blocks up to 5 s for a reader that has not
 *     acknowledged, so a slow recorder slows the flight instead of losing a step), plain CDR
 *     (XCDR1);
 *   - answer every VehicleState step k with one RotorCommand carrying the same step and time;
 *   - before going on from the first command, wait until the readers of RotorCommand (the
 *     fluid, and the monitor and recorder of deploy/flight.sh: --readers, default 3) are
 *     matched and have acknowledged it, so that no reader joins after the first steps left
 *     the history;
 *   - stop after the state marked `last`.
 * It flies the paper's turn (accelerate to 60 km/h, bank 30 deg, turn 90 deg, straight) or a
 * hover (--plan hover) with a simple cascade whose gains come from pole placement on the SISO
 * models of the paper's eqs. 9-12, for the default vehicle (vehicles/sd03.json: the numbers
 * below are those `vehicle_info` prints).
 *
 *   external_autopilot [--domain ID] [--readers N] [--plan turn|hover] [--hover-speed RAD_S]
 *                      [--bank-deg DEG] [--speed-kmh KMH]
 * The domain is --domain, else FLIGHT_DDS_DOMAIN (deploy/flight.sh sets it), else 0.
 * Cyclone reads its configuration from CYCLONEDDS_URI (deploy/dds/cyclonedds.xml).
 *
 * SIGINT and SIGTERM: while waiting for the flight (until its first command is acknowledged),
 * it leaves at once; while flying, it asks for a clean end (a FlightControl stop request:
 * dynamics ends the flight at its next step) and answers the states up to the one marked
 * last; while finishing, it leaves at once. A second signal, or no last state within 10 s of
 * the request, makes it leave at once.
 * Exit status: 0 answered the last state (the flight ended at the scenario's end or on a stop
 * request, its own after a signal included); 1 a DDS call failed; 2 bad usage; 3 the flight
 * went away or never acknowledged; 128 + N left on signal N before the last state (130 SIGINT,
 * 143 SIGTERM).
 */
#define _POSIX_C_SOURCE 200809L /* sigaction */

#include "flight.h"

#include <dds/dds.h>

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ROTORS 8
#define PI 3.14159265358979323846
#define GRAVITY 9.80665 /* [m/s^2] */
#define SLICE DDS_MSECS(100) /* every wait is cut into slices, to look at the signals */

/* The default vehicle (vehicles/sd03.json and its bemt rotor model, as vehicle_info prints
 * them): mass, principal inertia, lever arm of each rotor about the roll and pitch axes, and
 * the rotor model linearised at hover (K_T = dT/dOmega, K_A = dQ/dOmega per rotor). */
static double mass_kg = 400.0;
static double inertia_roll = 96.55, inertia_yaw = 210.67, inertia_pitch = 202.14; /* [kg m^2] */
static double arm_m = 1.3;
static double k_thrust = 4.68;   /* [N/(rad/s)] */
static double k_torque = 0.379;  /* [N m/(rad/s)] */
static double hover_speed = 209.68; /* [rad/s] */
static double min_speed = 60.0, max_speed = 320.0; /* [rad/s] */

/* Mixer signs of the coaxial X8 (rotor order of idl/flight.idl: FL upper, FL lower, FR upper,
 * FR lower, RR upper, RR lower, RL upper, RL lower). Roll and pitch: the sign of the rotor's
 * thrust moment about body x and z. Yaw: spin +1 (angular velocity along +axis, up) pushes the
 * airframe about -y, so yaw_sign = -spin (spins of vehicles/sd03.json: + - - + + - - +). */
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

/* Signals only set these (async-signal-safe); the waits below look at them every slice. */
static volatile sig_atomic_t last_signal = 0, signal_count = 0;
static void on_signal(int sig) {
  last_signal = sig;
  signal_count = signal_count + 1;
}

/* Leaves the DDS domain (peers notice at once, not after the lease) and exits. */
static dds_entity_t participant = 0;
static void leave(int status) {
  if (participant > 0) dds_delete(participant);
  exit(status);
}
static void leave_on_signal(const char* stage) {
  fprintf(stderr, "external_autopilot: signal %d while %s: leaving\n", (int)last_signal, stage);
  leave(128 + last_signal);
}

static void check(dds_return_t rc, const char* what) {
  if (rc < 0) {
    fprintf(stderr, "external_autopilot: %s failed: %s\n", what, dds_strretcode(rc));
    leave(1);
  }
}

/* Waits up to 60 s until `wanted` readers are matched with the writer. */
static void wait_for_readers(dds_entity_t writer, int wanted) {
  for (int slices = 0; slices < 600; ++slices) {
    dds_publication_matched_status_t status;
    check(dds_get_publication_matched_status(writer, &status), "dds_get_publication_matched_status");
    if ((int)status.current_count >= wanted) return;
    if (last_signal) leave_on_signal("waiting for the RotorCommand readers");
    dds_sleepfor(SLICE);
  }
  fprintf(stderr, "external_autopilot: fewer than %d RotorCommand readers matched within 60 s\n", wanted);
  leave(3);
}

/* Waits up to `seconds` until every matched reader has acknowledged what was written; a
 * signal that arrives meanwhile makes it leave. */
static int wait_for_acks(dds_entity_t writer, int seconds, const char* stage) {
  const sig_atomic_t signals_before = signal_count;
  for (int slices = 0; slices < 10 * seconds; ++slices) {
    const dds_return_t rc = dds_wait_for_acks(writer, SLICE);
    if (rc == DDS_RETCODE_OK) return 1;
    if (rc != DDS_RETCODE_TIMEOUT) check(rc, "dds_wait_for_acks");
    if (signal_count != signals_before) leave_on_signal(stage);
  }
  return 0;
}

/* True once the flight's VehicleState writer (dynamics) was matched and is not any more. */
static int flight_gone(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  check(dds_get_subscription_matched_status(reader, &status), "dds_get_subscription_matched_status");
  return status.total_count > 0 && status.current_count == 0;
}

static int parse_int(const char* text, const char* what, long lo, long hi) {
  char* end = NULL;
  errno = 0;
  const long value = strtol(text, &end, 10);
  if (errno || end == text || *end || value < lo || value > hi) {
    fprintf(stderr, "external_autopilot: %s: expected an integer in [%ld, %ld], found \"%s\"\n", what, lo, hi, text);
    exit(2);
  }
  return (int)value;
}

static double parse_double(const char* text, const char* what, double lo, double hi) {
  char* end = NULL;
  errno = 0;
  const double value = strtod(text, &end);
  if (errno || end == text || *end || !(value >= lo && value <= hi)) {
    fprintf(stderr, "external_autopilot: %s: expected a number in [%g, %g], found \"%s\"\n", what, lo, hi, text);
    exit(2);
  }
  return value;
}

/* The command line: the DDS domain, the readers of RotorCommand, the plan and its targets. */
typedef struct {
  int domain, readers, hover;
  double bank, target_speed, tolerance; /* [rad], [m/s], [m/s] */
} options;

/* Exits with status 2, naming the option, on anything it does not know. */
static options parse_options(int argc, char** argv) {
  const char* domain_env = getenv("FLIGHT_DDS_DOMAIN");
  options o = {domain_env ? parse_int(domain_env, "FLIGHT_DDS_DOMAIN", 0, 232) : 0, 3 /* fluid, monitor, recorder */,
               0, 30.0 * PI / 180.0, 60.0 / 3.6, 2.0 / 3.6};
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 >= argc) {
      fprintf(stderr, "external_autopilot: option %s needs a value\n", argv[i]);
      exit(2);
    }
    if (!strcmp(argv[i], "--domain")) o.domain = parse_int(argv[i + 1], "--domain", 0, 232);
    else if (!strcmp(argv[i], "--readers")) o.readers = parse_int(argv[i + 1], "--readers", 1, 100);
    else if (!strcmp(argv[i], "--hover-speed")) hover_speed = parse_double(argv[i + 1], "--hover-speed [rad/s]", min_speed, max_speed);
    else if (!strcmp(argv[i], "--bank-deg")) o.bank = parse_double(argv[i + 1], "--bank-deg", -89.0, 89.0) * PI / 180.0;
    else if (!strcmp(argv[i], "--speed-kmh")) o.target_speed = parse_double(argv[i + 1], "--speed-kmh", 1.0, 300.0) / 3.6;
    else if (!strcmp(argv[i], "--plan") && !strcmp(argv[i + 1], "hover")) o.hover = 1;
    else if (!strcmp(argv[i], "--plan") && !strcmp(argv[i + 1], "turn")) o.hover = 0;
    else {
      fprintf(stderr, "external_autopilot: unknown option %s %s\n", argv[i], argv[i + 1]);
      exit(2);
    }
  }
  return o;
}

/* SIGINT and SIGTERM from here on only set a flag that every wait looks at. */
static void install_signal_handlers(void) {
  struct sigaction action;
  memset(&action, 0, sizeof action);
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  if (sigaction(SIGINT, &action, NULL) != 0 || sigaction(SIGTERM, &action, NULL) != 0) {
    perror("external_autopilot: sigaction");
    exit(1);
  }
}

/* What the flight is flown through: the states in, the commands and the stop request out, and
 * a waitset on new states. */
typedef struct {
  dds_entity_t reader, writer, control, waitset;
} flight_io;

/* The participant (global, for leave()), the three topics and their QoS (the project's
 * step_stream profile), and the waitset. */
static flight_io open_flight_io(int domain) {
  participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  check(participant, "dds_create_participant");
  const dds_entity_t state_topic =
      dds_create_topic(participant, &flight_VehicleState_desc, "VehicleState", NULL, NULL);
  check(state_topic, "dds_create_topic(VehicleState)");
  const dds_entity_t command_topic =
      dds_create_topic(participant, &flight_RotorCommand_desc, "RotorCommand", NULL, NULL);
  check(command_topic, "dds_create_topic(RotorCommand)");
  const dds_entity_t control_topic =
      dds_create_topic(participant, &flight_FlightControl_desc, "FlightControl", NULL, NULL);
  check(control_topic, "dds_create_topic(FlightControl)");
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(5));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_resource_limits(qos, 1000, 1, 1000);
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos, 1, &xcdr1);
  flight_io io;
  io.reader = dds_create_reader(participant, state_topic, qos, NULL);
  check(io.reader, "dds_create_reader(VehicleState)");
  io.writer = dds_create_writer(participant, command_topic, qos, NULL);
  check(io.writer, "dds_create_writer(RotorCommand)");
  io.control = dds_create_writer(participant, control_topic, qos, NULL);
  check(io.control, "dds_create_writer(FlightControl)");
  dds_delete_qos(qos);
  io.waitset = dds_create_waitset(participant);
  check(io.waitset, "dds_create_waitset");
  const dds_entity_t new_state = dds_create_readcondition(io.reader, DDS_ANY_STATE);
  check(new_state, "dds_create_readcondition");
  check(dds_waitset_attach(io.waitset, new_state, 0), "dds_waitset_attach");
  return io;
}

/* The cascade: its loops, the plan's targets and what it remembers from step to step. */
typedef struct {
  pi_controller roll_rate, pitch_rate, yaw_rate, vertical, forward;
  double b_vy, attitude_gain, altitude_gain; /* [m/s^2 per rad/s], outer loops [1/s] */
  double bank, target_speed, tolerance;
  int phase;   /* 0 accelerate, 1 turn, 2 straight, 3 hold (the IDL's phases) */
  int started; /* the first state came */
  double target_altitude, target_yaw, previous_yaw, heading_change, dt, previous_time;
} cascade;

/* The cascade's loops from the SISO plants b = d(rate)/d(handling value). */
static cascade design_cascade(const options* o) {
  const double b_roll = ROTORS * arm_m * k_thrust / inertia_roll;
  const double b_pitch = ROTORS * arm_m * k_thrust / inertia_pitch;
  const double b_yaw = ROTORS * k_torque / inertia_yaw;
  cascade c;
  memset(&c, 0, sizeof c);
  c.b_vy = ROTORS * k_thrust / mass_kg;
  c.roll_rate = pi_design(b_roll, 10.0, 0.8, 40.0);
  c.pitch_rate = pi_design(b_pitch, 10.0, 0.8, 40.0);
  c.yaw_rate = pi_design(b_yaw, 4.0, 0.8, 60.0);
  c.vertical = pi_design(c.b_vy, 2.0, 1.0, 80.0);
  c.forward = pi_design(-GRAVITY, 0.5, 1.0, 15.0 * PI / 180.0); /* pitch -> v: -g/s */
  c.attitude_gain = 2.5, c.altitude_gain = 0.8; /* ~1/4 of the inner loops */
  c.bank = o->bank;
  c.target_speed = o->hover ? 0.0 : o->target_speed;
  c.tolerance = o->tolerance;
  c.phase = o->hover ? 3 : 0;
  c.dt = 1e-3;
  return c;
}

/* One state's command: plan, attitude and rate loops, mixer. */
static void fly_cascade(cascade* c, const flight_VehicleState* state, flight_RotorCommand* command) {
  /* Attitude and speeds from the state. */
  double roll, pitch, yaw;
  euler(state->orientation, &roll, &pitch, &yaw);
  if (!c->started) {
    c->target_altitude = state->position[1];
    c->target_yaw = c->previous_yaw = yaw;
    c->started = 1;
  } else if (state->time > c->previous_time) {
    c->dt = state->time - c->previous_time;
  }
  c->previous_time = state->time;
  const double dt = c->dt;
  const double vx = state->velocity[0], vy = state->velocity[1], vz = state->velocity[2];
  const double forward_speed = vx * cos(yaw) - vz * sin(yaw);
  const double horizontal_speed = hypot(vx, vz);

  /* Flight plan (the paper's section 3.3), or hold for a hover. */
  c->heading_change += wrap(yaw - c->previous_yaw);
  c->previous_yaw = yaw;
  if (c->phase == 0 && fabs(forward_speed - c->target_speed) < c->tolerance) {
    c->phase = 1;
    c->heading_change = 0;
  } else if (c->phase == 1 && fabs(c->heading_change) >= PI / 2) {
    c->phase = 2;
  }
  const double target_roll = c->phase == 1 ? c->bank : 0.0;

  /* Coordinated turn: the nose follows the velocity, which turns at -g tan(roll) / v. */
  const double coordinated = c->phase == 0 || c->phase == 3 ? 0.0 : -GRAVITY * tan(roll) / fmax(horizontal_speed, 5.0);
  c->target_yaw = wrap(c->target_yaw + coordinated * dt);
  const double target_pitch = pi_update(&c->forward, c->target_speed - forward_speed, dt);

  /* Target Euler rates, then body rates (w = E(roll, pitch) * Euler rates). */
  const double roll_dot = c->attitude_gain * (target_roll - roll);
  const double pitch_dot = c->attitude_gain * (target_pitch - pitch);
  const double yaw_dot = coordinated + c->attitude_gain * wrap(c->target_yaw - yaw);
  const double wx = roll_dot + yaw_dot * sin(pitch);
  const double wy = pitch_dot * sin(roll) + yaw_dot * cos(pitch) * cos(roll);
  const double wz = pitch_dot * cos(roll) - yaw_dot * cos(pitch) * sin(roll);

  /* Handling values from the rate and vertical-speed loops. */
  const double aileron = pi_update(&c->roll_rate, wx - state->angular_velocity[0], dt);
  const double rudder = pi_update(&c->yaw_rate, wy - state->angular_velocity[1], dt);
  const double elevator = pi_update(&c->pitch_rate, wz - state->angular_velocity[2], dt);
  const double target_vy = clamp(c->altitude_gain * (c->target_altitude - state->position[1]), -3.0, 3.0);
  const double tilt = GRAVITY * (1.0 / (cos(roll) * cos(pitch)) - 1.0) / c->b_vy;
  const double throttle = pi_update(&c->vertical, target_vy - vy, dt) + tilt;

  /* Mixed onto the eight rotors, within the vehicle's speed limits (a speed outside them
   * stops the flight). */
  command->step = state->step;
  command->time = state->time;
  for (int i = 0; i < ROTORS; ++i)
    command->rotor_speed[i] = clamp(hover_speed + throttle + roll_sign[i] * aileron +
                                        pitch_sign[i] * elevator + yaw_sign[i] * rudder,
                                    min_speed, max_speed);
}

/* A signal: before the flight flies, leave; in flight, ask once for a clean end (and leave if
 * the last state does not come within 10 s of it). */
static void answer_signal(const flight_io* io, int flying, unsigned long long steps, dds_time_t* stop_requested_at) {
  if (last_signal && (!flying || signal_count > 1))
    leave_on_signal(flying ? "flying (second signal)" : "waiting for the flight");
  if (last_signal && !*stop_requested_at) {
    flight_FlightControl request;
    memset(&request, 0, sizeof request);
    snprintf(request.requester, sizeof request.requester, "external_autopilot");
    snprintf(request.reason, sizeof request.reason, "signal %d", (int)last_signal);
    check(dds_write(io->control, &request), "dds_write(FlightControl)");
    fprintf(stderr, "external_autopilot: signal %d after step %llu: asked for a clean end\n", (int)last_signal, steps);
    *stop_requested_at = dds_time();
  }
  if (*stop_requested_at && dds_time() - *stop_requested_at > DDS_SECS(10)) leave_on_signal("waiting for the last state");
}

/* The next state (1), or a slice of waiting for it (0); leaves when the flight is gone. */
static int take_state(const flight_io* io, int started, unsigned long long steps, dds_time_t* silent_since,
                      flight_VehicleState* state) {
  void* samples[1] = {state};
  dds_sample_info_t info;
  const dds_return_t n = dds_take(io->reader, samples, &info, 1, 1);
  check(n, "dds_take");
  if (n == 0) {
    if (flight_gone(io->reader)) {
      fprintf(stderr, "external_autopilot: the flight is gone (no VehicleState writer) after step %llu\n", steps);
      leave(3);
    }
    if (started && dds_time() - *silent_since > DDS_SECS(60)) {
      fprintf(stderr, "external_autopilot: no VehicleState for 60 s after step %llu: the flight is gone\n", steps);
      leave(3);
    }
    check(dds_waitset_wait(io->waitset, NULL, 0, SLICE), "dds_waitset_wait");
    return 0;
  }
  if (!info.valid_data) return 0;
  *silent_since = dds_time();
  return 1;
}

int main(int argc, char** argv) {
  /* 1. The options, and signals that only set a flag. */
  const options o = parse_options(argc, argv);
  install_signal_handlers();

  /* 2. A participant, the topics, their QoS and a waitset on new states. */
  const flight_io io = open_flight_io(o.domain);
  fprintf(stderr, "external_autopilot: DDS domain %d, plan %s, waiting for the flight\n", o.domain,
          o.hover ? "hover" : "turn");

  /* 3. The cascade's gains. */
  cascade pilot = design_cascade(&o);
  int flying = 0; /* the first command was acknowledged by its readers */
  unsigned long long steps = 0;
  dds_time_t silent_since = dds_time(), stop_requested_at = 0;

  /* 4. One command per state, until the state marked last; the first waits for its readers. */
  for (;;) {
    answer_signal(&io, flying, steps, &stop_requested_at);
    flight_VehicleState state;
    if (!take_state(&io, pilot.started, steps, &silent_since, &state)) continue;
    flight_RotorCommand command;
    fly_cascade(&pilot, &state, &command);
    if (steps == 0) wait_for_readers(io.writer, o.readers);
    check(dds_write(io.writer, &command), "dds_write(RotorCommand)");
    if (steps == 0 && !wait_for_acks(io.writer, 60, "waiting for the first acknowledgement")) {
      fprintf(stderr, "external_autopilot: the first RotorCommand was not acknowledged within 60 s\n");
      leave(3);
    }
    flying = 1;
    ++steps;
    if (state.last) break;
  }

  /* 5. Make sure the last command arrived, then leave. */
  if (!wait_for_acks(io.writer, 5, "finishing"))
    fprintf(stderr, "external_autopilot: the last RotorCommand was not acknowledged within 5 s\n");
  printf("external_autopilot: answered %llu states%s\n", steps, last_signal ? " (ended on a signal)" : "");
  check(dds_delete(participant), "dds_delete");
  return 0;
}
