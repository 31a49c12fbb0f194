/* A flight being flown: see flightrun.h. */
#include "flightrun.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../mission/mission.h"
#include "../mission/require.h"
#include "../model/xalloc.h"
#include "report.h"

#define DEG (180.0 / M_PI)
#define TOUCHDOWN_HEIGHT_M 3.0
/* Skims and bounces closer together than this are one line. */
#define GROUND_QUIET_S 2.0
/* On the ground this long after a contact, it is rolling. */
#define ROLLING_AFTER_S 1.0
/* Rolling faster than the rotation speed this long is said, with why. */
#define FAST_ROLL_S 10.0

struct flight_run *flightrun_start(const struct design *d,
    const struct airplane_def *a, const struct clmax_table *table,
    const struct flight_start *start, char *err, size_t err_size)
{
	struct flight_run *r = xcalloc(1, sizeof *r);
	struct perf_conditions limits;
	enum phys_status st;

	if ((st = flight_init(&r->sim, a, table, start)) != PHYS_OK) {
		if (st == PHYS_ERR_GEAR)
			snprintf(err, err_size, "the simulator cannot start this "
			    "airplane: %s", phys_status_text(st));
		else
			snprintf(err, err_size, "the simulator cannot start this "
			    "airplane: it cannot be trimmed%s", start->airborne ?
			    " for a glide" : "");
		flightrun_free(r);
		return NULL;
	}
	r->design = *d;
	design_conditions(d, &limits);
	r->vfe_eas_mps = limits.vfe_eas_mps;
	r->vmo_eas_mps = limits.vmo_eas_mps;
	r->glider = start->airborne;
	r->liftoff_seen = start->airborne;   /* launched: no lift-off to say */
	r->sim.controls.throttle = 0.0;
	r->last = r->sim.s;
	r->max_altitude_m = r->sim.s.altitude_m;
	r->t_s[0] = 0.0;
	r->height_m[0] = r->sim.s.altitude_m - r->sim.field_elevation_m;
	r->airspeed_mps[0] = r->sim.s.airspeed_mps;
	r->alpha_rad[0] = r->sim.s.alpha_rad;
	r->x_m[0] = 0.0;
	r->n_samples = 1;
	r->warp = 1.0;
	r->max_load = r->min_load = 1.0;
	r->sample_every_s = FLIGHTRUN_SAMPLE_S;
	r->left_said = true;
	r->fast_roll_since_t_s = -1.0;
	return r;
}

/* Keeps a sample of the state; when full, every other one goes and the
 * interval doubles, so a long flight keeps its whole shape. */
static void sample(struct flight_run *r)
{
	const struct flight_state *s = &r->sim.s;
	int n = r->n_samples;

	if (n > 0 && s->t_s < r->t_s[n - 1] + r->sample_every_s - 1e-9 &&
	    s->end == FLIGHT_RUNNING)
		return;
	if (n == FLIGHTRUN_SAMPLES_MAX) {
		for (int i = 0; i < n / 2; i++) {
			r->t_s[i] = r->t_s[2 * i];
			r->height_m[i] = r->height_m[2 * i];
			r->airspeed_mps[i] = r->airspeed_mps[2 * i];
			r->alpha_rad[i] = r->alpha_rad[2 * i];
			r->x_m[i] = r->x_m[2 * i];
		}
		n = r->n_samples = n / 2;
		r->sample_every_s *= 2.0;
	}
	r->t_s[n] = s->t_s;
	r->height_m[n] = s->altitude_m - r->sim.field_elevation_m;
	r->airspeed_mps[n] = s->airspeed_mps;
	r->alpha_rad[n] = s->alpha_rad;
	r->x_m[n] = hypot(s->x_m, s->y_m);
	r->n_samples = n + 1;
}

/* A value in the units and words of the session the flight speaks to
 * (metric without one), in one of a few buffers used in turn: enough for
 * the numbers of one sentence. */
static const char *said(const struct session *s, double si, enum qty q)
{
	static char bufs[8][64];
	static int next;
	char *b = bufs[next++ % 8];

	report_format_in((struct session *)s, si, q, b, sizeof bufs[0]);
	return b;
}

void flightrun_free(struct flight_run *r)
{
	free(r);
}

const char *flightrun_end_reason(const struct session *ses,
    const struct flight_state *s, char *buf, size_t size)
{
	switch (s->end) {
	case FLIGHT_STOPPED:
		snprintf(buf, size, "landed and rolled to a stop");
		break;
	case FLIGHT_ABORTED:
		if (s->on_ground)
			snprintf(buf, size, "aborted on the ground at %s",
			    said(ses, s->airspeed_mps, Q_SPEED));
		else
			snprintf(buf, size, "aborted in the air, %s above the field "
			    "at %s", said(ses, s->end_value, Q_ALTITUDE),
			    said(ses, s->airspeed_mps, Q_SPEED));
		break;
	case FLIGHT_CRASHED:
		/* The simulator gives the number of the criterion that ended it:
		 * the bank or the pitch itself, or else the sink rate. */
		if (s->struck != FLIGHT_STRUCK_NOTHING)
			snprintf(buf, size, "crashed: %s hit the ground before the "
			    "wheels, banked %.0f degrees at %.0f degrees of pitch",
			    s->struck == FLIGHT_STRUCK_FIN ? "the fin" : "a wing tip",
			    fabs(s->phi_rad) * DEG,
			    s->theta_rad * DEG);
		else if (s->end_value == s->phi_rad && fabs(s->phi_rad) >
		    FLIGHT_CRASH_BANK_RAD)
			snprintf(buf, size, "crashed: it touched down banked %.0f "
			    "degrees (a wing tip hit the ground)", fabs(s->phi_rad) *
			    DEG);
		else if (s->end_value == s->theta_rad && s->theta_rad > 0.0 &&
		    s->theta_rad <= FLIGHT_CRASH_PITCH_MAX_RAD)
			snprintf(buf, size, "crashed: the tail struck the runway at "
			    "%.0f degrees of pitch on the main wheels",
			    s->theta_rad * DEG);
		else if (s->end_value == s->theta_rad &&
		    (s->theta_rad < FLIGHT_CRASH_PITCH_MIN_RAD ||
		    s->theta_rad > FLIGHT_CRASH_PITCH_MAX_RAD))
			snprintf(buf, size, "crashed: it touched down at %.0f degrees "
			    "of pitch (%s)", s->theta_rad * DEG, s->theta_rad < 0.0 ?
			    "nose first" : "the tail hit the ground");
		else {
			/* The sink is judged first; a bank or a pitch beyond the
			 * limits as well is said too. */
			bool banked = fabs(s->phi_rad) > FLIGHT_CRASH_BANK_RAD;
			bool pitched = s->theta_rad < FLIGHT_CRASH_PITCH_MIN_RAD ||
			    s->theta_rad > FLIGHT_CRASH_PITCH_MAX_RAD;
			size_t n;
			snprintf(buf, size, "crashed: it hit the ground sinking at "
			    "%s (more than %s breaks the gear)", said(ses, s->end_value,
			    Q_CLIMB), said(ses, FLIGHT_CRASH_SINK_MPS, Q_CLIMB));
			n = strlen(buf);
			if (banked && n < size)
				n += (size_t)snprintf(buf + n, size - n, ", banked %.0f "
				    "degrees", fabs(s->phi_rad) * DEG);
			if (pitched && n < size)
				snprintf(buf + n, size - n, ", at %.0f degrees of pitch",
				    s->theta_rad * DEG);
		}
		break;
	case FLIGHT_OVERSTRESSED:
		snprintf(buf, size, "overstressed: load factor %.2f, beyond %.2f to "
		    "%.2f", s->end_value, FLIGHT_LOAD_MIN, FLIGHT_LOAD_MAX);
		break;
	case FLIGHT_CEILING:
		snprintf(buf, size, "reached the model's ceiling, %s",
		    said(ses, s->end_value, Q_ALTITUDE));
		break;
	case FLIGHT_TOO_FAST:
		snprintf(buf, size, "beyond Mach 0.9, where the model stops");
		break;
	case FLIGHT_MODEL_LIMIT:
		snprintf(buf, size, "left what the aerodynamic model can evaluate");
		break;
	case FLIGHT_RUNNING:
		snprintf(buf, size, "still flying");
		break;
	}
	return buf;
}

static void say(flightrun_event_fn event, void *user,
    enum session_event_kind kind, double t, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

static void say(flightrun_event_fn event, void *user,
    enum session_event_kind kind, double t, const char *fmt, ...)
{
	char buf[800];
	va_list ap;

	if (event == NULL)
		return;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	event(user, kind, t, buf);
}

/* Why an airplane rolls on faster than it could fly: what holds its
 * nose down. */
static void fast_roll_reason(const struct flight_run *r, char *buf,
    size_t size)
{
	const struct flight_controls *c = &r->sim.controls;

	if (!c->pitch_autopilot)
		snprintf(buf, size, "the pitch is free and the elevator, left at "
		    "%.1f degrees, holds the nose down; 'pitch 8' flies, 'throttle 0' "
		    "stops", r->sim.s.elevator_rad * DEG);
	else
		snprintf(buf, size, "the pitch held is %.1f degrees, so the nose "
		    "stays down and the wing does not lift the weight; 'pitch 8' "
		    "flies, 'throttle 0' stops", c->pitch_target_rad * DEG);
}

/* The wheels after lift-off, each contact in a line, but as a screen
 * reader's ear wants it: contacts closer together than GROUND_QUIET_S
 * (a wheel skipping along the runway) are one line with their count;
 * leaving the ground again is said once it has stayed off that long, the
 * roll once it has stayed on ROLLING_AFTER_S; a touchdown from a height
 * is said by events_of_step(). A roll faster than the rotation speed that
 * goes on FAST_ROLL_S is said with what holds the nose down. */
static void ground_events(struct flight_run *r, flightrun_event_fn event,
    void *user)
{
	const struct flight_state *o = &r->last, *s = &r->sim.s;
	char why[300];

	/* The takeoff is the lift-off's line until the airplane has first
	 * stood clear of the runway: the wheels skimming it as the nose
	 * settles after rotation are part of it. */
	if (!o->lifted_off || !r->cleared_runway)
		return;
	if (s->on_ground && !o->on_ground) {
		bool skim = r->clear_since_contact_m <= TOUCHDOWN_HEIGHT_M;
		bool apart = s->t_s - fmax(r->contact_t_s, r->liftoff_t_s) >=
		    GROUND_QUIET_S;
		r->contact_t_s = s->t_s;
		/* The roll is said again only after it had left the ground: a
		 * wheel skipping along is still the same roll. */
		if (r->left_said)
			r->rolling_said = false;
		r->contacts++;
		if (skim && apart && r->left_said) {
			say(event, user, EVENT_GROUND, s->t_s, "the wheels touch the "
			    "runway at %s", said(r->session, s->airspeed_mps, Q_SPEED));
			r->contacts = 0;
		}
		r->left_said = false;
	}
	if (!s->on_ground && o->on_ground)
		r->left_t_s = s->t_s;
	if (!s->on_ground && !r->left_said &&
	    s->t_s - r->left_t_s >= GROUND_QUIET_S) {
		r->left_said = true;
		if (r->contacts > 0)
			say(event, user, EVENT_GROUND, s->t_s, "off the ground again at "
			    "%s, after %d touch%s of the wheels: the wing lifts the "
			    "weight", said(r->session, s->airspeed_mps, Q_SPEED),
			    r->contacts, r->contacts == 1 ? "" : "es");
		r->contacts = 0;
	}
	if (s->on_ground && s->touched_down && !r->rolling_said &&
	    s->t_s - r->contact_t_s >= ROLLING_AFTER_S) {
		r->rolling_said = true;
		r->contacts = 0;
		say(event, user, EVENT_GROUND, s->t_s, "rolling on the runway at "
		    "%s", said(r->session, s->airspeed_mps, Q_SPEED));
	}
	/* With the throttle closed it is a landing roll, slowing. */
	if (!s->on_ground || !s->touched_down ||
	    r->sim.controls.throttle <= 0.0 ||
	    s->airspeed_mps <= r->sim.v_rotate_mps) {
		r->fast_roll_since_t_s = -1.0;
		r->fast_roll_said = false;
	} else if (r->fast_roll_since_t_s < 0.0) {
		r->fast_roll_since_t_s = s->t_s;
	} else if (!r->fast_roll_said &&
	    s->t_s - r->fast_roll_since_t_s >= FAST_ROLL_S) {
		r->fast_roll_said = true;
		fast_roll_reason(r, why, sizeof why);
		say(event, user, EVENT_GROUND, s->t_s, "rolling at %s for %.0f s, "
		    "faster than the rotation speed (%s): %s", said(r->session,
		    s->airspeed_mps, Q_SPEED), FAST_ROLL_S, said(r->session,
		    r->sim.v_rotate_mps, Q_SPEED), why);
	}
}

/* What changed in the last step, in sentences. */
/* Below this share of a limit speed, a flight past it is over. */
#define LIMIT_CLEAR 0.97

/* The flaps out above VFE, or the airplane beyond VMO: said once each
 * time, when it starts. */
static void limit_events(struct flight_run *r, flightrun_event_fn event,
    void *user)
{
	const struct flight_state *s = &r->sim.s;
	double eas = s->airspeed_mps * sqrt(r->sim.air.density_ratio);
	bool flaps = s->flap_setting > 0.0 && r->vfe_eas_mps > 0.0;

	if (flaps && eas > r->vfe_eas_mps && !r->vfe_said) {
		r->vfe_said = true;
		say(event, user, EVENT_OVERSPEED, s->t_s, "the flaps are out "
		    "above their limit speed: %s equivalent against VFE %s; the "
		    "air loads them past what they are built for: slow down or "
		    "raise them ('flaps 0')", said(r->session, eas, Q_SPEED),
		    said(r->session, r->vfe_eas_mps, Q_SPEED));
	} else if (r->vfe_said && (!flaps || eas < LIMIT_CLEAR *
	    r->vfe_eas_mps))
		r->vfe_said = false;
	if (r->vmo_eas_mps > 0.0 && eas > r->vmo_eas_mps && !r->vmo_said) {
		r->vmo_said = true;
		say(event, user, EVENT_OVERSPEED, s->t_s, "beyond the maximum "
		    "operating speed: %s equivalent against VMO %s; ease the power "
		    "or the nose down", said(r->session, eas, Q_SPEED),
		    said(r->session, r->vmo_eas_mps, Q_SPEED));
	} else if (r->vmo_said && eas < LIMIT_CLEAR * r->vmo_eas_mps)
		r->vmo_said = false;
}

static void events_of_step(struct flight_run *r, flightrun_event_fn event,
    void *user)
{
	const struct flight_state *o = &r->last, *s = &r->sim.s;
	char why[200];

	if (!r->liftoff_seen && s->lifted_off && !s->on_ground) {
		r->liftoff_seen = true;
		r->liftoff_x_m = s->x_m;
		r->liftoff_t_s = s->t_s;
		say(event, user, EVENT_LIFTOFF, s->t_s, "lift-off at %s, %s down "
		    "the runway", said(r->session, s->airspeed_mps, Q_SPEED),
		    said(r->session, s->x_m, Q_GROUND));
	}
	/* Said when it comes; its end only once it has stayed away a while,
	 * so a wing rocking at the edge of the stall is not a line a second
	 * in a screen reader's ear. */
	if (s->stall_warning && !r->warning_said) {
		r->warning_said = true;
		say(event, user, EVENT_STALL_WARNING, s->t_s,
		    "stall warning: angle of attack %.1f "
		    "degrees", s->alpha_rad * DEG);
	}
	if (s->stall_warning || s->stalled)
		r->warning_clear_t_s = s->t_s;
	else if (r->warning_said &&
	    s->t_s - r->warning_clear_t_s >= FLIGHTRUN_ALL_CLEAR_S) {
		r->warning_said = false;
		say(event, user, EVENT_STALL_WARNING_OFF, s->t_s,
		    "stall warning off");
	}
	if (s->stalled && !r->stall_said) {
		r->stall_said = true;
		say(event, user, EVENT_STALLED, s->t_s,
		    "stalled: the wing has stopped lifting "
		    "more, angle of attack %.1f degrees", s->alpha_rad * DEG);
	}
	if (s->stalled)
		r->stall_clear_t_s = s->t_s;
	else if (r->stall_said &&
	    s->t_s - r->stall_clear_t_s >= FLIGHTRUN_ALL_CLEAR_S) {
		r->stall_said = false;
		say(event, user, EVENT_UNSTALLED, s->t_s,
		    "flying again: the wing is unstalled");
	}
	/* A touch of the runway just after lift-off is not a landing, nor is
	 * each bounce of a wheel skimming it: only a contact after it has been
	 * clear of the ground since the last one. */
	if (s->on_ground && !o->on_ground && o->lifted_off &&
	    r->clear_since_contact_m > TOUCHDOWN_HEIGHT_M) {
		r->touchdown_seen = true;
		say(event, user, EVENT_TOUCHDOWN, s->t_s, "touchdown at %s, sinking "
		    "%s", said(r->session, s->airspeed_mps, Q_SPEED),
		    said(r->session, -o->airspeed_mps * sin(o->gamma_rad), Q_CLIMB));
	}
	if (s->lifted_off && s->altitude_m - r->sim.field_elevation_m >
	    TOUCHDOWN_HEIGHT_M)
		r->cleared_runway = true;
	ground_events(r, event, user);
	limit_events(r, event, user);
	r->clear_since_contact_m = s->on_ground ? 0.0 :
	    fmax(r->clear_since_contact_m, s->altitude_m -
	    r->sim.field_elevation_m);
	if (!r->fuel_out_seen && o->fuel_kg > 0.0 && s->fuel_kg <= 0.0) {
		r->fuel_out_seen = true;
		r->fuel_out_t_s = s->t_s;
		r->fuel_out_x_m = s->x_m;
		r->ran_dry = "fuel";
		say(event, user, EVENT_ENGINE_OUT, s->t_s, "the fuel is out %s "
		    "from the start: the engines stop; glide it down",
		    said(r->session, s->x_m, Q_DISTANCE));
	}
	if (!r->fuel_out_seen && o->battery_j > 0.0 && s->battery_j <= 0.0 &&
	    r->sim.battery_capacity_j > 0.0) {
		r->fuel_out_seen = true;
		r->fuel_out_t_s = s->t_s;
		r->fuel_out_x_m = s->x_m;
		r->ran_dry = "battery";
		say(event, user, EVENT_ENGINE_OUT, s->t_s, "the battery is empty %s "
		    "from the start: the motors stop; glide it down",
		    said(r->session, s->x_m, Q_DISTANCE));
	}
	if (s->end != FLIGHT_RUNNING && o->end == FLIGHT_RUNNING) {
		char cause[400];
		flightrun_ending_cause(r, cause, sizeof cause);
		say(event, user, EVENT_FLIGHT_OVER, s->t_s,
		    "the flight is over: %s%s%s", flightrun_ending(r, why,
		    sizeof why), cause[0] ? ". " : "", cause);
	}
}

static bool passed(double before, double after, double mark)
{
	return (before < mark && after >= mark) || (before > mark && after <= mark);
}

bool flightrun_advance(struct flight_run *r, double seconds,
    enum flightrun_until until, double value, flightrun_event_fn event,
    void *user)
{
	double end_t = r->sim.s.t_s + seconds;
	/* With the warning already on, the stall itself is what is waited
	 * for. */
	bool warned = r->sim.s.stall_warning;

	while (r->sim.s.end == FLIGHT_RUNNING && r->sim.s.t_s + 1e-9 < end_t) {
		const struct flight_state *s = &r->sim.s;
		r->last = *s;
		if (r->sim.controls.flap_setting != r->flaps_last) {
			if (r->sim.controls.flap_setting > r->flaps_last) {
				r->flaps_moved_t_s = s->t_s;
				r->flaps_moved_mps = s->airspeed_mps;
			}
			r->flaps_last = r->sim.controls.flap_setting;
		}
		if (r->helper)
			pilot_fly(&r->sim, &r->plan);
		flight_step(&r->sim);
		r->max_altitude_m = fmax(r->max_altitude_m, s->altitude_m);
		r->max_airspeed_mps = fmax(r->max_airspeed_mps, s->airspeed_mps);
		if (!s->on_ground) {
			r->max_load = fmax(r->max_load, s->load_factor);
			r->min_load = fmin(r->min_load, s->load_factor);
		}
		events_of_step(r, event, user);
		sample(r);
		switch (until) {
		case UNTIL_TIME:
			break;
		case UNTIL_LIFTOFF:
			if (s->lifted_off && !s->on_ground)
				return true;
			break;
		case UNTIL_LANDED:
			if (s->on_ground && r->last.lifted_off && !r->last.on_ground &&
			    r->max_altitude_m - r->sim.field_elevation_m >
			    TOUCHDOWN_HEIGHT_M)
				return true;
			break;
		case UNTIL_STALL:
			if (warned ? s->stalled : s->stall_warning)
				return true;
			break;
		case UNTIL_ALTITUDE:
			if (passed(r->last.altitude_m, s->altitude_m, value))
				return true;
			break;
		case UNTIL_SPEED:
			if (passed(r->last.airspeed_mps, s->airspeed_mps, value))
				return true;
			break;
		}
	}
	return until == UNTIL_TIME && r->sim.s.t_s + 1e-9 >= end_t;
}

/* When the flight first stood height_m above the field, from its samples
 * and now; NAN when it has not. */
static double time_reaching(const struct flight_run *r, double height_m)
{
	for (int i = 0; i < r->n_samples; i++)
		if (r->height_m[i] >= height_m)
			return r->t_s[i];
	return r->sim.s.altitude_m - r->sim.field_elevation_m >= height_m ?
	    r->sim.s.t_s : NAN;
}

const char *flightrun_ending(const struct flight_run *r, char *buf,
    size_t size)
{
	size_t n;

	if (r->sim.s.end == FLIGHT_RUNNING)
		return snprintf(buf, size, "still flying"), buf;
	flightrun_end_reason(r->session, &r->sim.s, buf, size);
	n = strlen(buf);
	if (r->fuel_out_seen && n < size)
		snprintf(buf + n, size - n, "; the %s ran out %.0f min into the "
		    "flight, %s from the start", r->ran_dry, r->fuel_out_t_s / 60.0,
		    said(r->session, r->fuel_out_x_m, Q_DISTANCE));
	return buf;
}

/* Seconds before the end within which lowering the flaps counts as the
 * cause of an overstress. */
#define FLAPS_CAUSE_S 5.0

static void overstress_cause(const struct flight_run *r, char *buf,
    size_t size)
{
	const struct flight_state *s = &r->sim.s;
	const struct flight_controls *c = &r->sim.controls;
	double n = s->end_value, v_stall = r->sim.v_rotate_mps /
	    FLIGHT_ROTATE_OVER_STALL;
	double v_a = v_stall * sqrt(FLIGHT_LOAD_MAX);

	if (n < 0.0) {
		snprintf(buf, size, "It was pushed over: at %s the nose went down so "
		    "fast that the wing lifted downwards, %.2f g; push gently "
		    "('pitch' a few degrees at a time)", said(r->session,
		    s->airspeed_mps, Q_SPEED), n);
	} else if (r->flaps_moved_mps > 0.0 &&
	    s->t_s - r->flaps_moved_t_s <= FLAPS_CAUSE_S) {
		double ago = s->t_s - r->flaps_moved_t_s;
		char when[40];
		if (ago < 0.1)
			snprintf(when, sizeof when, "the moment before");
		else
			snprintf(when, sizeof when, "%.1f s before", ago);
		snprintf(buf, size, "The flaps came down ('flaps %.0f') at %s, %s: "
		    "their extra lift at that speed loaded the wing to %.2f g, past "
		    "its %.2f. Lower them below %s, the manoeuvring speed (the stall "
		    "speed %s times the square root of %.2f), and less than that "
		    "with flaps", 100.0 * c->flap_setting, said(r->session,
		    r->flaps_moved_mps, Q_SPEED), when, n, FLIGHT_LOAD_MAX,
		    said(r->session, v_a, Q_SPEED), said(r->session, v_stall,
		    Q_SPEED), FLIGHT_LOAD_MAX);
	} else if (c->pitch_autopilot && fabs(s->phi_rad) > 45.0 / DEG) {
		snprintf(buf, size, "Banked %.0f degrees, the pitch helper still "
		    "held %.1f degrees of pitch: to keep the nose up in the bank it "
		    "pulled the wing to %.2f g, past its %.2f. Level the wings first "
		    "('bank 0'), or let go of the pitch too ('free')",
		    fabs(s->phi_rad) * DEG, c->pitch_target_rad * DEG, n,
		    FLIGHT_LOAD_MAX);
	} else if (v_stall > 0.0 && s->airspeed_mps > v_a) {
		snprintf(buf, size, "At %s, above the manoeuvring speed %s (the "
		    "stall speed %s times the square root of %.2f), a pull (%s) "
		    "loads the wing past its limit before it can stall. Pull gently, "
		    "or slow down first", said(r->session, s->airspeed_mps, Q_SPEED),
		    said(r->session, v_a, Q_SPEED), said(r->session, v_stall,
		    Q_SPEED), FLIGHT_LOAD_MAX, c->pitch_autopilot ?
		    "a higher 'pitch'" : "the elevator left trailing edge up");
	} else {
		buf[0] = '\0';
	}
}

static void crash_cause(const struct flight_run *r, char *buf, size_t size)
{
	const struct flight_state *s = &r->sim.s;

	if (s->struck == FLIGHT_STRUCK_WING_TIP && fabs(s->phi_rad) <=
	    FLIGHT_CRASH_BANK_RAD)
		snprintf(buf, size, "Near the ground even a small bank puts a long "
		    "or drooping wing's tip on the runway first: level the wings "
		    "('bank 0') before it, or give the wing more dihedral");
	else if (s->struck != FLIGHT_STRUCK_NOTHING ||
	    fabs(s->phi_rad) > FLIGHT_CRASH_BANK_RAD)
		snprintf(buf, size, "Level the wings ('bank 0') before the wheels "
		    "meet the runway");
	else if (s->theta_rad < FLIGHT_CRASH_PITCH_MIN_RAD)
		snprintf(buf, size, "The nosewheel came first: raise the nose a "
		    "few degrees above the horizon for the touchdown ('pitch 4')");
	else if (s->theta_rad > FLIGHT_CRASH_PITCH_MAX_RAD)
		snprintf(buf, size, "The tail came first: touch down with the nose "
		    "less high ('pitch 6')");
	else if (s->end_value == s->theta_rad && s->theta_rad > 0.0)
		snprintf(buf, size, "On the wheels the nose went past the %.0f "
		    "degrees at which the tail meets the runway: rotate less ('pitch "
		    "%.0f'), or give the gear longer legs (wheel_drop_m)",
		    r->sim.gear.tail_strike_rad * DEG,
		    floor(r->sim.gear.tail_strike_rad * DEG - 2.0));
	else
		snprintf(buf, size, "Coming down at %s, it met the runway sinking "
		    "%s: raise the nose a little above it (the flare, 'pitch 6') or "
		    "keep some power ('throttle 30') to touch down gently",
		    said(r->session, s->airspeed_mps, Q_SPEED), said(r->session,
		    s->end_value, Q_CLIMB));
}

const char *flightrun_ending_cause(const struct flight_run *r, char *buf,
    size_t size)
{
	buf[0] = '\0';
	if (r->sim.s.end == FLIGHT_OVERSTRESSED)
		overstress_cause(r, buf, size);
	else if (r->sim.s.end == FLIGHT_CRASHED)
		crash_cause(r, buf, size);
	return buf;
}

enum flown_verdict flightrun_requirement(const struct flight_run *r,
    const struct requirement *q, double *value, char *why, size_t size)
{
	const struct flight_state *s = &r->sim.s;
	double bound = q->compare == REQ_BETWEEN ? q->value2 : q->value;
	double v;
	bool decided = false, met = false;
	enum qty kind;

	why[0] = '\0';
	*value = NAN;
	/* Judged only at the requirement's own field and day, in calm air,
	 * as the analysis judges it. */
	if ((q->figure != REQ_TAKEOFF_ROLL && q->figure != REQ_CLIMB_TIME) ||
	    fabs(q->field_m - r->sim.field_elevation_m) > 0.5 ||
	    fabs(q->isa_dt_k - r->sim.isa_offset_k) > 0.05 ||
	    r->sim.wind_mps > 0.0)
		return FLOWN_ELSEWHERE;
	if (q->figure == REQ_TAKEOFF_ROLL) {
		v = r->liftoff_x_m;
		if (r->liftoff_seen)
			decided = true, met = mission_meets(q, v);
		else if (q->compare != REQ_AT_LEAST && s->x_m > bound)
			decided = true, v = s->x_m;   /* already rolled too far */
	} else {
		v = time_reaching(r, q->altitude_m - 10.0);
		if (isfinite(v))
			decided = true, met = mission_meets(q, v);
		else if (q->compare != REQ_AT_LEAST && s->t_s > bound)
			decided = true, v = s->t_s;
	}
	if (!decided && s->end != FLIGHT_RUNNING) {
		snprintf(why, size, "%s: the flight ended before it %s", q->id,
		    q->figure == REQ_TAKEOFF_ROLL ? "lifted off" :
		    "climbed that high");
		return FLOWN_FAILED;
	}
	if (!decided)
		return FLOWN_UNDECIDED;
	*value = v;
	kind = q->figure == REQ_TAKEOFF_ROLL ? Q_GROUND : Q_TIME;
	snprintf(why, size, "%s: %s %s, needs %s %s", q->id,
	    q->figure == REQ_TAKEOFF_ROLL ? "the ground roll" :
	    "the climb took", said(r->session, isfinite(v) ? v : 0.0, kind),
	    q->compare == REQ_AT_LEAST ? "at least" : "at most",
	    said(r->session, bound, kind));
	return met ? FLOWN_MET : FLOWN_FAILED;
}

enum flown_verdict flightrun_next_verdict(struct flight_run *r,
    const struct mission *m, char *why, size_t size)
{
	double v;

	for (int i = 0; m != NULL && i < m->n_requirements; i++) {
		enum flown_verdict k;
		if (r->verdict_said[i])
			continue;
		k = flightrun_requirement(r, &m->requirements[i], &v, why, size);
		if (k == FLOWN_MET || k == FLOWN_FAILED) {
			r->verdict_said[i] = true;
			return k;
		}
	}
	return FLOWN_UNDECIDED;
}

const char *flightrun_ball_words(double slip_ball)
{
	if (slip_ball > FLIGHTRUN_BALL_CENTRED)
		return "right of centre: right pedal centres it";
	if (slip_ball < -FLIGHTRUN_BALL_CENTRED)
		return "left of centre: left pedal centres it";
	return "centred";
}
