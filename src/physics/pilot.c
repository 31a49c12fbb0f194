/* The climb-out autopilot: see pilot.h. */
#include "pilot.h"

#include <math.h>

/* Below this height above the field the climb attitude is the rotation
 * attitude: a pilot does not pitch up hard just off the ground. */
#define PILOT_CLEAR_HEIGHT_M 15.0
/* Altitude hold: the flight-path angle asked for per metre of height
 * error, and its limits. */
#define PILOT_GAMMA_PER_M (0.1 * M_PI / 180.0)
#define PILOT_GAMMA_MAX_RAD (5.0 * M_PI / 180.0)

/* Just off the ground: the lift-off's pitch held, or if the tail kept
 * the rotation lower, the plan's climb pitch up to the helper's. */
static double near_ground_pitch(const struct flight_sim *sim,
    const struct pilot_plan *plan)
{
	return fmax(sim->rotation_pitch_rad, fmin(plan->climb_pitch_rad,
	    FLIGHT_CLIMB_PITCH_RAD));
}

void pilot_fly(struct flight_sim *sim, const struct pilot_plan *plan)
{
	struct flight_controls *c = &sim->controls;
	const struct flight_state *s = &sim->s;
	double height = s->altitude_m - sim->field_elevation_m;

	c->pitch_autopilot = true;
	c->bank_autopilot = true;
	c->rudder_helper = true;
	c->bank_target_rad = s->on_ground ? 0.0 : plan->bank_rad;
	if (plan->glide) {
		/* Down to the ground at the launch attitude, then the nose down
		 * to roll out. */
		c->throttle = 0.0;
		c->pitch_target_rad = s->touched_down ? 0.0 : plan->climb_pitch_rad;
		return;
	}
	/* A climb-out that touches the runway again just after lift-off goes
	 * on: the throttle stays up (a touch and go). */
	if (s->on_ground) {
		c->throttle = 1.0;
		c->pitch_target_rad = near_ground_pitch(sim, plan);
		return;
	}
	c->throttle = plan->climb_throttle;
	/* The gear comes up once clear, where it folds away: a fixed gear
	 * stays down, and says so. */
	c->gear_down = height < PILOT_CLEAR_HEIGHT_M ||
	    !airplane_gear_retracts(&sim->def);
	/* The takeoff flaps come up with the gear, if the plan says so (the
	 * player's flaps are the player's). */
	if (plan->flaps_up_when_clear && height >= PILOT_CLEAR_HEIGHT_M)
		c->flap_setting = 0.0;
	if (plan->level_off &&
	    fabs(plan->cruise_altitude_m - s->altitude_m) <
	    PILOT_GAMMA_MAX_RAD / PILOT_GAMMA_PER_M) {
		/* Near the target: the attitude that gives the flight path that
		 * closes the error, at the angle of attack flown now. */
		double gamma = PILOT_GAMMA_PER_M *
		    (plan->cruise_altitude_m - s->altitude_m);
		c->pitch_target_rad = s->alpha_rad + fmax(-PILOT_GAMMA_MAX_RAD,
		    fmin(PILOT_GAMMA_MAX_RAD, gamma));
		if (c->pitch_target_rad > plan->climb_pitch_rad)
			c->pitch_target_rad = plan->climb_pitch_rad;
		return;
	}
	if (plan->level_off && s->altitude_m > plan->cruise_altitude_m) {
		c->pitch_target_rad = s->alpha_rad - PILOT_GAMMA_MAX_RAD;
		return;
	}
	c->pitch_target_rad = height < PILOT_CLEAR_HEIGHT_M ?
	    near_ground_pitch(sim, plan) : plan->climb_pitch_rad;
}

#define PILOT_FLARE_LEAD 1.0

void pilot_land(struct flight_sim *sim)
{
	struct flight_controls *c = &sim->controls;
	const struct flight_state *s = &sim->s;
	double height = s->altitude_m - sim->field_elevation_m;
	double v = fmax(s->airspeed_mps, 1.0), sink = -v * sin(s->gamma_rad);
	double gamma;

	c->throttle = 0.0;
	c->gear_down = true;
	c->pitch_autopilot = true;
	c->bank_autopilot = true;
	c->rudder_helper = true;
	c->bank_target_rad = 0.0;
	/* On the wheels, the nose down and the flaps up, their lift off the
	 * brakes (the 172S handbook's short-field landing: "for maximum
	 * brake effectiveness, retract the flaps"). */
	if (s->on_ground) {
		c->pitch_target_rad = 0.0;
		c->flap_setting = 0.0;
		return;
	}
	/* The approach: the attitude of the glide held (the trim gives the
	 * speed); the flare once the height is less than a few seconds of
	 * the sink; and an airplane that floats up out of the flare (the
	 * ground effect's lift and speed to spare: a balloon) is put back
	 * on the path asked for. */
	if (sink > 0.0 && height > PILOT_FLARE_TIME_S * sink)
		return;
	gamma = -asin(fmin((height / PILOT_FLARE_TIME_S +
	    PILOT_TOUCHDOWN_SINK_MPS) / v, 1.0));
	/* The attitude of that path, and as much again of the path's error:
	 * a pilot leads the flare, the airplane's path lagging its nose. The
	 * nose is not lowered again in the flare, but in a balloon. */
	{
		double want = s->alpha_rad + gamma + PILOT_FLARE_LEAD * (gamma -
		    s->gamma_rad);
		c->pitch_target_rad = sink <= 0.0 ? want :
		    fmax(c->pitch_target_rad, want);
	}
}
