/*
 * The climb-out autopilot that `simulate` (and later the flight screen's
 * climb and cruise helpers) flies with: full throttle on the runway, the
 * simulator's own rotation (flight.h), then a held pitch attitude and
 * the climb throttle (the gear up once clear of the ground, and the
 * flaps if the plan says so), and level cruise at a target altitude if
 * one is set.
 * It only sets the simulator's controls, once per step; the physics stays
 * in physics/.
 */
#ifndef RBT_PILOT_H
#define RBT_PILOT_H

#include <stdbool.h>

#include "flight.h"

struct pilot_plan {
	double climb_throttle;      /* 0..1, after lift-off */
	double climb_pitch_rad;     /* attitude held in the climb (or glide) */
	bool glide;                 /* no engine: hold that attitude down to
	                             * the ground */
	bool level_off;             /* level at cruise_altitude_m */
	double cruise_altitude_m;   /* above mean sea level */
	bool flaps_up_when_clear;   /* the takeoff flaps up with the gear */
	double bank_rad;            /* the bank held once airborne (+ right):
	                             * 0 wings level, or the player's turn */
};

/* Sets sim's controls for the next step of the plan. */
void pilot_fly(struct flight_sim *sim, const struct pilot_plan *plan);

/* The landing autopilot, power off with the flaps as set, from a steady
 * glide (flight_start.glide): the glide's attitude held, then, once the
 * height is less than PILOT_FLARE_TIME_S times the sink rate, the flare:
 * a sink asked for in proportion to the height (an exponential path, to
 * PILOT_TOUCHDOWN_SINK_MPS at the runway), the nose not lowered again
 * unless the airplane floats above that path (a balloon);
 * on the wheels the nose down, the flaps up and the brakes on (throttle
 * closed). Sets sim's controls for the next step. */
#define PILOT_FLARE_TIME_S 3.0
#define PILOT_TOUCHDOWN_SINK_MPS 0.3
void pilot_land(struct flight_sim *sim);

#endif
