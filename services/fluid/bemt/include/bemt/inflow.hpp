#pragma once
// Momentum-theory pieces of the inflow model (README.md, "Inflow" and "Coaxial interference").
// Velocities are in rotor axes: `axial` is the free stream through the disk, positive when it
// flows in the thrust-producing direction (climb: V_n > 0), `in_plane` its edgewise magnitude
// V_t >= 0, `induced` the uniform induced velocity v_i, positive when thrust is positive.

namespace bemt {

// The velocity that carries mass through the disk in Glauert's forward-flight momentum
// theory, V' = sqrt(V_t^2 + (V_n + v_i)^2), so that T = 2 rho A v_i V'. Where the free stream
// opposes the induced flow (descent with positive thrust, or climb with negative thrust) the
// edgewise term is floored at |V_n| / sqrt(6): that keeps v_i V' strictly increasing in v_i (it
// needs a floor above |V_n| / sqrt(8)), so the inflow has one root that moves continuously
// through the vortex-ring state and joins the windmill branch. Exact Glauert everywhere else.
double mass_flow_velocity(double in_plane_m_s, double axial_m_s, double induced_m_s);

// d V' / d v_i at fixed V_t and V_n (the floor does not depend on v_i).
double mass_flow_velocity_per_induced(double in_plane_m_s, double axial_m_s, double induced_m_s);

// Area [m^2] common to two circles of radii r1, r2 [m] whose centres are `distance` [m] apart.
double circle_overlap_area(double radius1_m, double radius2_m, double distance_m);

// How far [m] the upper rotor's wake centre has moved in the disk plane when it reaches a
// plane `spacing` [m] below: spacing * tan(chi), wake skew chi = atan(V_t / (V_n + v_i)).
// Infinite when the upper wake does not travel towards the lower rotor (V_n + v_i <= 0).
double wake_displacement(double spacing_m, double in_plane_m_s, double axial_m_s,
                         double upper_induced_m_s);

// How much of the upper rotor's slipstream reaches the lower plane, in [0, 1]: all of it while
// the flow through the upper disk, V_n + v_i, is at least |v_i| (hover, climb, level flight),
// fading linearly to none when that flow stops (descent at V_n = -v_i, the vortex-ring state,
// where the upper wake no longer travels downstream). Keeps the interference continuous.
double upper_wake_reach(double axial_m_s, double upper_induced_m_s);

// Fraction of the lower disk (radius lower_radius) covered by the upper rotor's fully
// contracted wake (radius upper_radius / sqrt(2), area half the upper disk) displaced by
// `displacement` [m]: between 0 and 1/2 for equal radii.
double coaxial_overlap_fraction(double upper_radius_m, double lower_radius_m,
                                double displacement_m);

}  // namespace bemt
