/*
 * Flying in the text mode: `fly` pulls the REMOVE BEFORE TAKEOFF tag (after
 * the preflight warnings), the controls set throttle, pitch, bank, flaps,
 * gear and the helper autopilot, and time moves only on command (`wait`,
 * `until`), each answering with the events on the way and a short reading.
 * The simulator is the same one `simulate` and the figures use.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../mission/mission.h"
#include "../mission/require.h"
#include "../model/design.h"
#include "../physics/atmo.h"
#include "../physics/lattice.h"
#include "../physics/lift.h"
#include "../physics/perf.h"
#include "commands.h"
#include "flightrun.h"
#include "report.h"

#define DEG (M_PI / 180.0)
#define WAIT_MAX_S 3600.0
#define UNTIL_DEFAULT_S 600.0
#define GLIDER_LAUNCH_HEIGHT_M 500.0

static struct flight_run *flight_or_say(struct session *s, bool running)
{
	struct flight_run *r = session_flight(s);

	if (r == NULL) {
		session_errorf(s, "no flight: 'fly' pulls the tag and starts one");
		return NULL;
	}
	if (running && r->sim.s.end != FLIGHT_RUNNING) {
		session_errorf(s, "the flight is over; 'debrief' says how it went, "
		    "'fly' starts another");
		return NULL;
	}
	return r;
}

/* An event of the flight: a line for the text mode, then an event for
 * faces that listen (and for a tutorial's next step: T.B.D.'s remark comes
 * after what it remarks on). */
static void say_event(void *user, enum session_event_kind kind, double t_s,
    const char *text)
{
	session_printf(user, "At %.1f %s: %s.", t_s, report_unit(user, "s"),
	    text);
	session_emit(user, kind, t_s, text);
}

/* The warnings a pilot should hear before the tag comes off. */
static int preflight(struct session *s, const struct airplane_def *a,
    const struct clmax_table *t)
{
	struct perf_conditions pc;
	struct perf_figures f;
	int n = 0;

	cmd_conditions_for(s, session_design(s), &pc);
	if (perf_figures(a, t, &pc, &f) != PHYS_OK)
		return 0;
	n = !f.trimmable || f.static_margin < 0.0 || a->n_engines == 0 ||
	    (f.fuel_kg <= 0.0 && a->n_batteries == 0) || !f.takeoff_ok;
	if (!f.trimmable) {
		char why[256];
		report_missing_text(f.why_untrimmable, why, sizeof why);
		session_printf(s, "Preflight: it cannot be trimmed to fly: %s.", why);
	} else if (f.static_margin < 0.0)
		session_printf(s, "Preflight: unstable in pitch (static margin "
		    "%.1f %% of the MAC): it will pitch away.", 100.0 *
		    f.static_margin);
	if (a->n_engines == 0)
		session_printf(s, "Preflight: no engine; it will be launched at "
		    "%.0f m to glide.", GLIDER_LAUNCH_HEIGHT_M);
	else if (f.fuel_kg <= 0.0 && a->n_batteries == 0)
		session_printf(s, "Preflight: the tanks are empty.");
	else if (f.trimmable && !f.takeoff_ok)
		session_printf(s, "Preflight: it will not lift off at full "
		    "throttle.");
	if (lattice_aileron_span_share(a) < LATTICE_AILERON_SPAN_MIN) {
		session_printf(s, "Preflight: the flaps leave the ailerons %.0f %% "
		    "of the half-span: it can hardly be rolled.", 100.0 *
		    lattice_aileron_span_share(a));
		n++;
	}
	return n;
}

/* A few labelled readings: what a pilot glances at. */
static void brief_reading(struct session *s, const struct flight_run *r)
{
	const struct flight_state *st = &r->sim.s;
	struct report *rep = report_begin(s, NULL);
	char v[3][64], line[320];

	report_format(rep, st->airspeed_mps, Q_SPEED, v[0], sizeof v[0]);
	report_format(rep, st->altitude_m - r->sim.field_elevation_m, Q_ALTITUDE,
	    v[1], sizeof v[1]);
	report_format(rep, st->airspeed_mps * sin(st->gamma_rad), Q_CLIMB, v[2],
	    sizeof v[2]);
	report_end(rep);
	snprintf(line, sizeof line, "Time %.1f %s: airspeed %s, height %s, "
	    "climbing %s, pitch %.1f degrees, %s.", st->t_s, report_unit(s, "s"),
	    v[0], v[1], v[2],
	    /* Rounded first, plus zero: a nose a hair below level on its
	     * spring reads 0.0, not -0.0. */
	    round(st->theta_rad / DEG * 10.0) / 10.0 + 0.0,
	    st->on_ground ? "on the ground" :
	    st->stalled ? "STALLED" : st->stall_warning ? "stall warning" :
	    "flying");
	session_printf(s, "%s", line);
}

static bool advance_on(struct session *s, struct flight_run *r,
    double seconds, enum flightrun_until until, double value);

/* The mission's verdict on each requirement this flight can judge, said
 * once, when it is decided. */
static void say_verdict(struct session *s, struct flight_run *r)
{
	char why[256];
	enum flown_verdict k;

	while ((k = flightrun_next_verdict(r, session_mission(s), why,
	    sizeof why)) != FLOWN_UNDECIDED)
		session_printf(s, "Mission: %s in flight (%s). 'mission "
		    "requirements' has the rest.", k == FLOWN_MET ? "met" : "failed",
		    why);
}

/* Flies on as flightrun_advance() does, with a reading every announce
 * interval on the way when the player asked for them. */
static bool advance(struct session *s, struct flight_run *r, double seconds,
    enum flightrun_until until, double value)
{
	bool met = advance_on(s, r, seconds, until, value);

	say_verdict(s, r);
	return met;
}

static bool advance_on(struct session *s, struct flight_run *r,
    double seconds, enum flightrun_until until, double value)
{
	double every = session_announce(s), left = seconds;

	if (!(every > 0.0) || seconds <= every)
		return flightrun_advance(r, seconds, until, value, say_event, s);
	while (left > 1e-9 && r->sim.s.end == FLIGHT_RUNNING) {
		double chunk = fmin(every, left);
		bool met = flightrun_advance(r, chunk, until, value, say_event, s);
		left -= chunk;
		if (until != UNTIL_TIME && met)
			return true;
		if (left > 1e-9 && r->sim.s.end == FLIGHT_RUNNING)
			brief_reading(s, r);
	}
	return until == UNTIL_TIME && left <= 1e-9;
}

/* Where and on what day the flight starts: as asked, else where the
 * mission's flown requirements are judged (its takeoff from a hot and
 * high field, with their surface where they state one), else sea level
 * on a standard day. */
static void field_and_day(struct session *s, const struct cmd_call *c,
    struct flight_start *start)
{
	const struct mission *m = session_mission(s);
	const struct session_conditions *sc = session_conditions(s);
	const struct requirement *judged = NULL;

	for (int i = 0; m != NULL && i < m->n_requirements && !judged; i++)
		if (mission_in_flight(m->requirements[i].figure))
			judged = &m->requirements[i];
	if (judged != NULL && judged->surface_stated)
		start->rough_surface = judged->rough_surface;
	/* The session's conditions (a mission's start set them to where it
	 * is judged), unless the command gives its own. */
	start->field_elevation_m = cmd_number(c, "field", sc->field_m);
	start->isa_offset_k = cmd_number(c, "isa-dt", sc->isa_dt_k);
	start->wind_mps = cmd_number(c, "wind", sc->wind_mps);
	start->wind_from_rad = cmd_given(c, "wind-from") ? cmd_number(c,
	    "wind-from", 0.0) * DEG : sc->wind_from_rad;
	if (judged != NULL && (judged->field_m != start->field_elevation_m ||
	    judged->isa_dt_k != start->isa_offset_k || start->wind_mps > 0.0))
		session_printf(s, "The mission's flown requirements are judged "
		    "from its own field and day, in calm air: this flight does not "
		    "count for them.");
}

/* How the takeoff will go: the rotation, and the lift-off speed the
 * analysis finds at this field and day (the flight's own physics: full
 * throttle, it lifts off there). */
static void say_takeoff_plan(struct session *s, const struct airplane_def *a,
    const struct clmax_table *t, const struct flight_start *start,
    struct perf_conditions *pc)
{
	struct perf_figures f;
	char v[64], lift_off[256] = "";

	pc->field_elevation_m = start->field_elevation_m;
	pc->isa_offset_k = start->isa_offset_k;
	pc->wind_mps = start->wind_mps;
	pc->wind_from_rad = start->wind_from_rad;
	pc->rough_surface = start->rough_surface;
	if (perf_figures(a, t, pc, &f) == PHYS_OK && f.takeoff_ok &&
	    f.stall_speed_mps > 0.0) {
		report_format_in(s, f.takeoff_speed_mps, Q_SPEED, v, sizeof v);
		snprintf(lift_off, sizeof lift_off, " and at full throttle lifts "
		    "off near %s (%.2f times the flaps-up stall speed, analyze's "
		    "lift-off speed)", v, f.takeoff_speed_mps / f.stall_speed_mps);
	}
	session_printf(s, "REMOVE BEFORE TAKEOFF: the tag is off. On the "
	    "runway, throttle closed, brakes off. 'throttle 100' then 'until "
	    "liftoff'; the autopilot rotates at 1.05 times the stall speed%s, "
	    "then holds the pitch you set ('pitch 8').", lift_off);
}

enum cmd_status cmd_fly(struct session *s, const struct cmd_call *c)
{
	const struct design *d = session_design(s);
	const struct clmax_table *t;
	struct airplane_def a;
	struct flight_start start;
	struct flight_run *r;
	struct perf_conditions pc;
	const char *note;
	char err[1024];

	if (d == NULL) {
		session_errorf(s, "no design is open to fly: 'open trainer', or "
		    "'new' and 'add' parts");
		return CMD_ERROR;
	}
	if (!design_to_airplane(d, &a, NULL, err, sizeof err)) {
		session_errorf(s, "it cannot fly yet: %s", err);
		return CMD_ERROR;
	}
	cmd_conditions_airplane(s, d, &a);
	if ((t = session_clmax(s, &note)) == NULL) {
		session_errorf(s, "the section table is missing: %s", note);
		return CMD_ERROR;
	}
	if (cmd_given(c, "check")) {
		if (preflight(s, &a, t) == 0)
			session_printf(s, "Preflight: nothing to report.");
		return CMD_OK;
	}
	preflight(s, &a, t);
	memset(&start, 0, sizeof start);
	cmd_conditions_for(s, d, &pc);
	start.rough_surface = pc.rough_surface;
	field_and_day(s, c, &start);
	/* The conditions' takeoff flaps set, as the figures take off with (a
	 * glider is launched clean). */
	start.flap_setting = a.n_engines > 0 && a.lattice.flap_kind !=
	    FLAP_NONE ? pc.takeoff_flap_setting : 0.0;
	if (a.n_engines == 0) {
		struct perf_figures f;
		if (perf_figures(&a, t, &pc, &f) != PHYS_OK) {
			session_errorf(s, "it cannot be trimmed for a glide");
			return CMD_ERROR;
		}
		if (!f.trimmable) {
			char why[256];
			report_missing_text(f.why_untrimmable, why, sizeof why);
			session_errorf(s, "it cannot be trimmed for a glide: %s", why);
			return CMD_ERROR;
		}
		start.airborne = true;
		start.altitude_m = start.field_elevation_m + GLIDER_LAUNCH_HEIGHT_M;
		start.airspeed_mps = 1.4 * f.stall_speed_mps;
	}
	if ((r = flightrun_start(d, &a, t, &start, err, sizeof err)) == NULL) {
		session_errorf(s, "%s", err);
		return CMD_ERROR;
	}
	r->session = s;   /* its events in the player's units */
	r->conditions = pc;
	r->conditions.field_elevation_m = start.field_elevation_m;
	r->conditions.isa_offset_k = start.isa_offset_k;
	r->conditions.wind_mps = start.wind_mps;
	r->conditions.wind_from_rad = start.wind_from_rad;
	snprintf(r->mass_asked, sizeof r->mass_asked, "%s",
	    session_conditions(s)->mass);
	if (!start.airborne)
		/* The lift-off's pitch in whole degrees, to climb away at. */
		r->sim.controls.pitch_target_rad = fmax(FLIGHT_CLIMB_PITCH_RAD,
		    round(r->sim.rotation_pitch_rad / DEG) * DEG);
	session_set_flight(s, r);
	if (start.field_elevation_m != 0.0 || start.isa_offset_k != 0.0) {
		char field[64];
		report_format_in(s, start.field_elevation_m, Q_ALTITUDE, field,
		    sizeof field);
		session_printf(s, "From a field %s above sea level, on a day ISA "
		    "%+.0f K%s.", field, start.isa_offset_k,
		    cmd_given(c, "field") || cmd_given(c, "isa-dt") ? "" :
		    session_conditions(s)->from_mission ?
		    ", where the mission is judged" : ", the session's conditions "
		    "('conditions' shows them)");
	}
	if (start.wind_mps > 0.0) {
		char wind[160];
		report_wind_words(s, start.wind_mps, start.wind_from_rad, wind,
		    sizeof wind);
		/* Past the leading ", ". */
		session_printf(s, "Over the field: %s; the same at every "
		    "height.", wind + 2);
	}
	if (start.airborne)
		session_printf(s, "REMOVE BEFORE TAKEOFF: the tag is off. Released "
		    "at 500 m; gliding, the autopilot holds the attitude.");
	else
		say_takeoff_plan(s, &a, t, &start, &pc);
	if (!start.airborne && start.flap_setting > 0.0)
		session_printf(s, "Flaps %.0f degrees, the %s takeoff flaps "
		    "('flaps 0' raises them).", lift_flap_deflection_rad(
		    a.lattice.flap_kind, start.flap_setting) * 180.0 / M_PI,
		    session_conditions(s)->takeoff_flaps_set ? "conditions'" :
		    "design's");
	brief_reading(s, r);
	return CMD_OK;
}

/* A control's number from its argument, in range, or say why. */
static bool control_arg(struct session *s, const struct cmd_call *c,
    const char *what, double min, double max, const char *unit, double *v)
{
	return cmd_arg_number(s, c->argv[1], what, min, max, unit, v);
}

enum cmd_status cmd_throttle(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double p;

	if (r == NULL || !control_arg(s, c, "PERCENT", 0.0, 100.0, "%", &p))
		return CMD_ERROR;
	r->sim.controls.throttle = p / 100.0;
	r->plan.climb_throttle = p / 100.0;
	session_printf(s, "Throttle %.0f %s.", p, report_unit(s, "%"));
	return CMD_OK;
}

/* Hands off the pitch, the bank, the feet off the pedals, or all: said
 * with what stays. */
static void let_go(struct session *s, struct flight_run *r, bool pitch,
    bool bank, bool yaw)
{
	r->helper = r->helper && !pitch && !bank;
	flight_let_go(&r->sim, pitch, bank, yaw);
	if (pitch)
		session_printf(s, "Hands off the pitch: the elevator stays at %.1f "
		    "degrees (trailing edge %s) and the airplane pitches as it "
		    "will; 'pitch DEGREES' takes it back.",
		    fabs(r->sim.s.elevator_rad) * 180.0 / M_PI,
		    r->sim.s.elevator_rad < 0.0 ? "up" : "down");
	if (bank)
		session_printf(s, "Hands off the bank and feet off the pedals: "
		    "the ailerons and the rudder stay neutral and the airplane "
		    "rolls and yaws as it will; 'bank DEGREES' takes them back.");
	else if (yaw)
		session_printf(s, "Feet off the pedals: the rudder trails at "
		    "neutral and the nose yaws as it will (the propeller's swirl, "
		    "the fin's rig, the wind); 'rudder PERCENT' or 'bank DEGREES' "
		    "takes them back.");
}

static bool is_free(const struct cmd_call *c)
{
	return c->argc > 1 && strcmp(c->argv[1], "free") == 0;
}

enum cmd_status cmd_free(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	let_go(s, r, true, true, true);
	return CMD_OK;
}

enum cmd_status cmd_pitch(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double deg;

	if (r != NULL && is_free(c)) {
		let_go(s, r, true, false, false);
		return CMD_OK;
	}
	if (r == NULL || !control_arg(s, c, "DEGREES", -20.0, 30.0, "deg", &deg))
		return CMD_ERROR;
	r->helper = false;
	r->sim.controls.pitch_autopilot = true;
	r->sim.controls.pitch_target_rad = deg * DEG;
	session_printf(s, "The autopilot holds %.1f degrees of pitch%s.", deg,
	    r->sim.s.on_ground ? " after rotation" : "");
	return CMD_OK;
}

enum cmd_status cmd_bank(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double deg;

	if (r != NULL && is_free(c)) {
		let_go(s, r, false, true, true);
		return CMD_OK;
	}
	if (r == NULL || !control_arg(s, c, "DEGREES", -60.0, 60.0, "deg", &deg))
		return CMD_ERROR;
	r->sim.controls.bank_autopilot = true;
	r->sim.controls.rudder_helper = true;
	r->sim.controls.bank_target_rad = deg * DEG;
	/* The helper, if it flies, turns as asked and keeps its climb or
	 * height: the bank is the player's. */
	r->plan.bank_rad = deg * DEG;
	session_printf(s, "The autopilot holds %.0f degrees of bank%s%s.",
	    fabs(deg), deg > 0.0 ? " to the right" : deg < 0.0 ? " to the left" :
	    ": wings level", !r->helper ? "" : r->plan.level_off ?
	    ", the helper keeping its level-off" : ", the helper keeping its "
	    "climb");
	return CMD_OK;
}

enum cmd_status cmd_rudder(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double p;

	if (r != NULL && is_free(c)) {
		let_go(s, r, false, false, true);
		return CMD_OK;
	}
	if (r == NULL || !control_arg(s, c, "PERCENT", -100.0, 100.0, "%", &p))
		return CMD_ERROR;
	r->sim.controls.rudder = p / 100.0;
	r->sim.controls.rudder_helper = true;
	if (p == 0.0)
		session_printf(s, "Pedals at rest: the helper's feet keep the "
		    "ball centred (on the runway, the centre line).");
	else
		session_printf(s, "Rudder %.0f %% to the %s (the nose yaws %s).",
		    fabs(p), p > 0.0 ? "right" : "left", p > 0.0 ? "right" : "left");
	return CMD_OK;
}

/* How long the flaps take from where they stand to want, in words. */
static const char *flaps_running(const struct flight_run *r, double want)
{
	static char text[96];

	snprintf(text, sizeof text, ": they run there in %.1f %s, from %.0f "
	    "degrees", fabs(want - r->sim.s.flap_setting) * FLIGHT_FLAP_TRAVEL_S,
	    report_unit(r->session, "s"),
	    lift_flap_deflection_rad(r->sim.def.lattice.flap_kind,
	    r->sim.s.flap_setting) * 180.0 / M_PI);
	return text;
}

enum cmd_status cmd_flaps(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double p;

	if (r == NULL || !control_arg(s, c, "PERCENT", 0.0, 100.0, "%", &p))
		return CMD_ERROR;
	r->sim.controls.flap_setting = p / 100.0;
	session_printf(s, "Flaps %.0f %s down (%.0f degrees)%s.", p,
	    report_unit(s, "%"),
	    lift_flap_deflection_rad(r->sim.def.lattice.flap_kind, p / 100.0) *
	    180.0 / M_PI,
	    p / 100.0 != r->sim.s.flap_setting ? flaps_running(r, p / 100.0) : "");
	return CMD_OK;
}

enum cmd_status cmd_gear(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	bool down;

	if (r == NULL)
		return CMD_ERROR;
	if (strcmp(c->argv[1], "up") != 0 && strcmp(c->argv[1], "down") != 0) {
		session_errorf(s, "gear must be up or down, got '%s'", c->argv[1]);
		return CMD_ERROR;
	}
	down = strcmp(c->argv[1], "down") == 0;
	if (!airplane_gear_retracts(&r->sim.def)) {
		session_errorf(s, "the gear is fixed: it stays down (a part's "
		    "'retractable' makes it one that folds away)");
		return CMD_ERROR;
	}
	if (!down && r->sim.s.on_ground) {
		session_errorf(s, "the gear stays down on the ground: it holds the "
		    "airplane up (raise it once airborne)");
		return CMD_ERROR;
	}
	r->sim.controls.gear_down = down;
	session_printf(s, "Gear %s.", down ? "down" : "up");
	return CMD_OK;
}

enum cmd_status cmd_autopilot(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double alt;

	if (r == NULL)
		return CMD_ERROR;
	if (strcmp(c->argv[1], "off") == 0) {
		r->helper = false;
		session_printf(s, "The helper is off; the autopilot still holds "
		    "the pitch and bank you set.");
		return CMD_OK;
	}
	if (strcmp(c->argv[1], "climb") != 0 && strcmp(c->argv[1], "level") != 0) {
		session_errorf(s, "autopilot takes climb, level ALTITUDE_M or off, "
		    "got '%s'", c->argv[1]);
		return CMD_ERROR;
	}
	r->plan.glide = r->glider;
	r->plan.climb_pitch_rad = r->glider ? r->sim.s.theta_rad :
	    fmax(r->sim.controls.pitch_target_rad, 5.0 * DEG);
	if (!r->glider && r->plan.climb_throttle <= 0.0)
		r->plan.climb_throttle = fmax(r->sim.controls.throttle, 1.0);
	r->plan.level_off = strcmp(c->argv[1], "level") == 0;
	r->plan.bank_rad = 0.0;      /* the helper takes over wings level */
	if (r->plan.level_off) {
		if (c->argc < 3) {
			session_errorf(s, "autopilot level needs an altitude: 'autopilot "
			    "level 1500'");
			return CMD_USAGE;
		}
		if (!cmd_arg_number(s, c->argv[2], "ALTITUDE_M", 0.0, 15000.0, "m",
		    &alt))
			return CMD_ERROR;
		r->plan.cruise_altitude_m = r->sim.field_elevation_m + alt;
	}
	r->helper = true;
	if (r->plan.level_off)
	{
		char at[160];
		report_typed_pair(s, alt, "m", true, at, sizeof at);
		session_printf(s, "The helper climbs at %.0f %% throttle and levels "
		    "off at %s above the field.", 100.0 * r->plan.climb_throttle, at);
	}
	else
		session_printf(s, "The helper climbs at %.1f degrees of pitch and "
		    "%.0f %% throttle.", r->plan.climb_pitch_rad / DEG,
		    100.0 * r->plan.climb_throttle);
	return CMD_OK;
}

enum cmd_status cmd_wait(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double secs;

	if (r == NULL || !control_arg(s, c, "SECONDS", FLIGHT_DT_S, WAIT_MAX_S,
	    "s", &secs))
		return CMD_ERROR;
	advance(s, r, secs, UNTIL_TIME, 0.0);
	brief_reading(s, r);
	return CMD_OK;
}

enum cmd_status cmd_step(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	flightrun_advance(r, FLIGHT_DT_S, UNTIL_TIME, 0.0, say_event, s);
	brief_reading(s, r);
	return CMD_OK;
}

/* `until stall` from where the flight is: stalled already is said, and
 * with the warning on the stall itself is what it flies on to. */
static bool until_stall_can_start(struct session *s, struct flight_run *r)
{
	if (r->sim.s.stalled) {
		session_errorf(s, "it is stalled already (angle of attack %.1f "
		    "degrees): lower the nose ('pitch 0') to fly again",
		    r->sim.s.alpha_rad * 180.0 / M_PI);
		return false;
	}
	if (r->sim.s.stall_warning)
		session_printf(s, "The stall warning is on: flying on to the stall "
		    "itself.");
	return true;
}

enum cmd_status cmd_until(struct session *s, const struct cmd_call *c)
{
	static const struct {
		const char *word;
		enum flightrun_until until;
		bool value;
		const char *label, *unit;   /* of its value, which may carry one */
	} conds[] = {
		{ "liftoff", UNTIL_LIFTOFF, false, "", "" },
		{ "landed", UNTIL_LANDED, false, "", "" },
		{ "stall", UNTIL_STALL, false, "", "" },
		{ "altitude", UNTIL_ALTITUDE, true, "M", "m" },
		{ "speed", UNTIL_SPEED, true, "V", "m/s" },
		{ "time", UNTIL_TIME, true, "S", "s" },
	};
	struct flight_run *r = flight_or_say(s, true);
	double value = 0.0, limit = cmd_number(c, "max", UNTIL_DEFAULT_S);
	size_t k;
	bool warned;

	if (r == NULL)
		return CMD_ERROR;
	for (k = 0; k < sizeof conds / sizeof conds[0]; k++)
		if (strcmp(conds[k].word, c->argv[1]) == 0)
			break;
	if (k == sizeof conds / sizeof conds[0]) {
		session_errorf(s, "until takes liftoff, landed, stall, altitude M "
		    "(above the field), speed V or time S; got '%s'", c->argv[1]);
		return CMD_ERROR;
	}
	if (conds[k].value != (c->argc > 2)) {
		session_errorf(s, "until %s %s", conds[k].word, conds[k].value ?
		    "needs a number after it" : "takes nothing after it");
		return CMD_USAGE;
	}
	if (conds[k].value && !cmd_arg_number(s, c->argv[2], conds[k].label,
	    0.0, conds[k].until == UNTIL_TIME ? WAIT_MAX_S : 100000.0,
	    conds[k].unit, &value))
		return CMD_ERROR;
	if (conds[k].until == UNTIL_ALTITUDE)
		value += r->sim.field_elevation_m;
	if (conds[k].until == UNTIL_TIME) {
		limit = value - r->sim.s.t_s;
		if (limit <= 0.0) {
			session_errorf(s, "it is already %.1f s into the flight",
			    r->sim.s.t_s);
			return CMD_ERROR;
		}
	}
	if (conds[k].until == UNTIL_STALL && !until_stall_can_start(s, r))
		return CMD_ERROR;
	warned = r->sim.s.stall_warning;
	if (!advance(s, r, limit, conds[k].until, value) &&
	    r->sim.s.end == FLIGHT_RUNNING) {
		if (conds[k].until == UNTIL_STALL && warned)
			session_printf(s, "The wing has not stalled in %.0f s more: the "
			    "angle of attack holds at %.1f degrees, just under the stall "
			    "(the pitch held, %.1f degrees, less the path's climb of %.1f). "
			    "Raise the pitch ('pitch 15') or close the throttle to slow "
			    "it.", limit, r->sim.s.alpha_rad * 180.0 / M_PI,
			    r->sim.controls.pitch_target_rad * 180.0 / M_PI,
			    r->sim.s.gamma_rad * 180.0 / M_PI);
		else
			session_printf(s, "Not yet after %.0f s more (--max sets how "
			    "long to wait).", limit);
	}
	brief_reading(s, r);
	return CMD_OK;
}

enum cmd_status cmd_instruments(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, false);
	const struct flight_state *st;
	const struct flight_controls *k;
	struct report *rep;
	char title[64];

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	st = &r->sim.s;
	k = &r->sim.controls;
	snprintf(title, sizeof title, "Instruments at %.1f s:", st->t_s);
	rep = report_begin(s, title);
	report_value(rep, "time_s", "time", st->t_s, Q_TIME);
	report_value(rep, "airspeed_m_s", "airspeed", st->airspeed_mps, Q_SPEED);
	report_value(rep, "ground_speed_m_s", "ground speed", st->ground_speed_mps,
	    Q_SPEED);
	report_value(rep, "height_m", "height above the field",
	    st->altitude_m - r->sim.field_elevation_m, Q_ALTITUDE);
	report_value(rep, "altitude_m", "altitude", st->altitude_m, Q_ALTITUDE);
	report_value(rep, "climb_m_s", "vertical speed",
	    st->airspeed_mps * sin(st->gamma_rad), Q_CLIMB);
	report_value(rep, "pitch_rad", "pitch", st->theta_rad, Q_ANGLE);
	report_value(rep, "bank_rad", "bank, right wing down", st->phi_rad,
	    Q_ANGLE);
	report_value(rep, "heading_rad", "heading from the runway", st->psi_rad,
	    Q_ANGLE);
	report_value(rep, "alpha_rad", "angle of attack", st->alpha_rad, Q_ANGLE);
	report_value(rep, "sideslip_rad", "sideslip, wind from the right",
	    st->beta_rad, Q_ANGLE);
	report_value(rep, "slip_ball", "slip ball, side force over weight",
	    st->slip_ball, Q_COEFF);
	report_string(rep, "ball", "the ball", flightrun_ball_words(st->slip_ball));
	report_string(rep, "stall", "stall", st->stalled ? "stalled" :
	    st->stall_warning ? "warning" : "no");
	report_value(rep, "load_factor", "load factor", st->load_factor,
	    Q_COEFF);
	report_value(rep, "throttle", "throttle", k->throttle, Q_FRACTION);
	report_value(rep, "thrust_n", "net thrust", st->thrust_n, Q_FORCE);
	report_value(rep, "flaps", "flaps as they stand", st->flap_setting,
	    Q_FRACTION);
	report_value(rep, "flap_deflection_rad", "flap deflection",
	    lift_flap_deflection_rad(r->sim.def.lattice.flap_kind,
	    st->flap_setting), Q_ANGLE);
	if (k->flap_setting != st->flap_setting)
		report_value(rep, "flap_lever_rad", "flap lever, they run to",
		    lift_flap_deflection_rad(r->sim.def.lattice.flap_kind,
		    k->flap_setting), Q_ANGLE);
	report_string(rep, "gear", "gear", k->gear_down ? "down" : "up");
	report_value(rep, "fuel_kg", "fuel", st->fuel_kg, Q_MASS);
	if (r->sim.battery_capacity_j > 0.0)
		report_value(rep, "battery", "battery", st->battery_j /
		    r->sim.battery_capacity_j, Q_FRACTION);
	report_value(rep, "distance_m", "distance from the start",
	    hypot(st->x_m, st->y_m), Q_DISTANCE);
	report_string(rep, "autopilot", "helper autopilot", !r->helper ? "off" :
	    r->plan.level_off ? "level off" : "climb");
	report_string(rep, "pitch_helper", "pitch helper", k->pitch_autopilot ?
	    "held by the helper" : "free (hands off)");
	if (k->pitch_autopilot)
		report_value(rep, "pitch_held_rad", "pitch held", k->pitch_target_rad,
		    Q_ANGLE);
	report_string(rep, "bank_helper", "bank helper", k->bank_autopilot ?
	    "held by the helper" : "free (hands off)");
	if (k->bank_autopilot)
		report_value(rep, "bank_held_rad", "bank held", k->bank_target_rad,
		    Q_ANGLE);
	report_value(rep, "elevator_rad", "elevator, trailing edge down",
	    st->elevator_rad, Q_ANGLE);
	/* The rudder as it stands: the pedals', or the helper's steering. */
	report_value(rep, "rudder", "rudder, + nose right", st->rudder,
	    Q_FRACTION);
	report_string(rep, "rudder_helper", "pedals", k->rudder != 0.0 ?
	    "your feet" : !k->rudder_helper ? "free (feet off)" :
	    st->on_ground ? "the helper's feet, along the runway" :
	    "the helper's feet, the ball centred");
	if (st->on_ground)
		report_string(rep, "nose_wheel", "nose wheel", k->rudder == 0.0 &&
		    k->rudder_helper ? "steered by the helper along the runway "
		    "(pedals at rest)" : k->rudder_helper ? "steered by your pedals" :
		    "free, straight ahead");
	return report_end(rep);
}

enum cmd_status cmd_abort(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	r->sim.s.end = FLIGHT_ABORTED;
	r->sim.s.end_value = r->sim.s.altitude_m - r->sim.field_elevation_m;
	session_printf(s, "Aborted at %.1f s. 'debrief' says how it went.",
	    r->sim.s.t_s);
	return CMD_OK;
}

/* The climb's window: long enough that a zoom, and the push-over after
 * it (less lift, so less induced drag), average out. */
#define CLIMB_WINDOW_S 10.0

/* The best climb flown, like for like with the analysis's steady one: the
 * fastest rise of the energy height h + V^2 / (2 g) over CLIMB_WINDOW_S
 * or more after the lift-off, so that height bought with speed (a zoom)
 * does not count and speed gained level does. */
static double best_climb_flown(const struct flight_run *r)
{
	double best = NAN;
	int j = 0;

	for (int i = 1; i < r->n_samples; i++) {
		double dt, rise;
		if (r->t_s[i] < r->liftoff_t_s)
			continue;
		while (j < i && r->t_s[j] < r->liftoff_t_s)
			j++;
		while (j + 1 < i && r->t_s[i] - r->t_s[j + 1] >= CLIMB_WINDOW_S)
			j++;
		dt = r->t_s[i] - r->t_s[j];
		if (dt < CLIMB_WINDOW_S)
			continue;
		rise = r->height_m[i] - r->height_m[j] + (r->airspeed_mps[i] *
		    r->airspeed_mps[i] - r->airspeed_mps[j] * r->airspeed_mps[j]) /
		    (2.0 * ATMO_G0_MPS2);
		if (!isfinite(best) || rise / dt > best)
			best = rise / dt;
	}
	return best;
}

/* What the analysis predicted beside what was flown: the physics is one,
 * so they differ only by how it was flown (the pitch held, the throttle,
 * the gear). */
static void predicted_against_flown(struct session *s, struct report *rep,
    const struct flight_run *r)
{
	static const char *const keys[] = { "predicted", "flown" };
	static const char *const labels[] = { "predicted", "flown" };
	const enum qty q_ground[] = { Q_GROUND, Q_GROUND };
	const enum qty q_climb[] = { Q_CLIMB, Q_CLIMB };
	struct perf_conditions pc;
	const struct clmax_table *t = session_clmax(s, NULL);
	struct airplane_def a;
	struct perf_figures f;
	char err[256];

	/* At the flight's own field, day, wind, mass and flaps. */
	pc = r->conditions;
	if (r->glider || t == NULL || !design_to_airplane(&r->design, &a, NULL,
	    err, sizeof err) || !cmd_load_mass(s, &r->design, &a, r->mass_asked,
	    true) || perf_figures(&a, t, &pc, &f) != PHYS_OK || !f.trimmable)
		return;
	report_table(rep, "takeoff_roll", "Takeoff ground roll, predicted by "
	    "the analysis and flown", NULL, NULL, 2, keys, labels, q_ground);
	report_row(rep, NULL, (const double[]){ f.takeoff_ok ? f.takeoff_roll_m :
	    NAN, r->liftoff_seen ? r->liftoff_x_m : NAN });
	report_table(rep, "best_climb", "Best rate of climb at the field, "
	    "predicted (steady) and flown (the best 10 s of height and speed "
	    "together, h + V^2 / (2 g): a zoom does not count)", NULL, NULL, 2,
	    keys, labels, q_climb);
	report_row(rep, NULL, (const double[]){ f.best_climb_mps,
	    r->liftoff_seen ? best_climb_flown(r) : NAN });
}

/* The player's predictions beside what happened: the takeoff roll as
 * flown, any other figure as the analysis has it for the design flown. */
static void your_predictions(struct session *s, struct report *rep,
    const struct flight_run *r)
{
	char label[32], line[800];
	double now[SESSION_PREDICTIONS_MAX];

	if (session_prediction_count(s) == 0)
		return;
	report_group(rep, NULL, "Your predictions, beside what happened");
	cmd_predictions_now(s, &r->design, now);
	for (int i = 0; i < session_prediction_count(s); i++) {
		const struct prediction *p = session_prediction(s, i);
		bool flown = p->figure == REQ_TAKEOFF_ROLL && r->liftoff_seen;
		snprintf(label, sizeof label, "step %d", p->step + 1);
		cmd_prediction_words(s, p, flown ? r->liftoff_x_m : now[i], flown ?
		    "it rolled" : "the analysis gives", line, sizeof line);
		report_note(rep, label, line);
	}
}

/* T.B.D. on the first requirement of the mission not met, if any. */
static void say_mission_hint(struct session *s)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	const struct mission *m = session_mission(s);
	const struct clmax_table *t = session_clmax(s, NULL);

	if (m == NULL || session_design(s) == NULL || t == NULL ||
	    session_json(s))
		return;
	mission_judge(m, session_design(s), t, res);
	for (int i = 0; i < m->n_requirements; i++)
		if (!res[i].met) {
			char line[1024];
			snprintf(line, sizeof line, "'%s' is not met yet. %s",
			    m->requirements[i].id, m->requirements[i].hint);
			report_tbd(s, line);
			return;
		}
	{
		char why[512];
		if (!mission_changes_allowed(m, session_design(s), why, sizeof why)) {
			char line[700];
			snprintf(line, sizeof line, "every requirement is met, but not "
			    "within what the mission allows: %s.", why);
			report_tbd(s, line);
			return;
		}
	}
	report_tbd(s, "every requirement is met by the design; 'mission submit' "
	    "hands it in.");
}

enum cmd_status cmd_debrief(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, false);
	const struct flight_state *st;
	struct report *rep;
	char why[200], title[DESIGN_NAME_SIZE + 320];

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	st = &r->sim.s;
	{
		/* Its headline first: how it ended, and when. */
		char t_s[64];
		report_format_in(s, st->t_s, Q_TIME, t_s, sizeof t_s);
		snprintf(title, sizeof title, "Debrief of the %s flight: %s, after "
		    "%s:", r->design.name, flightrun_ending(r, why, sizeof why), t_s);
	}
	rep = report_begin(s, title);
	report_string(rep, "design", "design", r->design.name);
	report_string(rep, "end_reason", "how it ended",
	    flightrun_ending(r, why, sizeof why));
	{
		char cause[400];
		if (flightrun_ending_cause(r, cause, sizeof cause)[0] != '\0')
			report_string(rep, "end_cause", "what led to it", cause);
	}
	report_value(rep, "time_s", "time flown", st->t_s, Q_TIME);
	if (!r->glider)
		report_value(rep, "liftoff_distance_m", "lift-off after",
		    r->liftoff_seen ? r->liftoff_x_m : NAN, Q_GROUND);
	report_value(rep, "max_height_m", "highest above the field",
	    r->max_altitude_m - r->sim.field_elevation_m, Q_ALTITUDE);
	report_value(rep, "max_airspeed_m_s", "fastest", r->max_airspeed_mps,
	    Q_SPEED);
	report_value(rep, "max_load_factor", "load factor, most", r->max_load,
	    Q_COEFF);
	report_value(rep, "min_load_factor", "load factor, least", r->min_load,
	    Q_COEFF);
	report_value(rep, "distance_m", "distance from the start",
	    hypot(st->x_m, st->y_m), Q_DISTANCE);
	predicted_against_flown(s, rep, r);
	your_predictions(s, rep, r);
	if (st->end == FLIGHT_CRASHED || st->end == FLIGHT_OVERSTRESSED) {
		char cause[400];
		/* The cause is the flight's, said above; without one, the
		 * design's figures are where to look. */
		if (flightrun_ending_cause(r, cause, sizeof cause)[0] == '\0')
			report_warning(rep, "the airframe did not survive: 'analyze' "
			    "shows the stall speed and the static margin it flew with");
		else
			report_warning(rep, "the airframe did not survive: see what led "
			    "to it, above");
	}
	report_end(rep);
	say_mission_hint(s);
	if (!session_json(s))
		session_printf(s, "'plot altitude', 'plot airspeed' and 'plot "
		    "alpha' show the flight against time.");
	return CMD_OK;
}

/* Where a jet's bypass ratio places it among Mattingly's classes, in
 * words. */
static const char *jet_class_words(double bypass_ratio, char *buf,
    size_t size)
{
	double w = prop_high_bypass_share(bypass_ratio);

	if (w > 0.0 && w < 1.0 && bypass_ratio >= PROP_BYPASS_FAN_MIN)
		snprintf(buf, size, "turbofan, %.0f %% of the way from the low- "
		    "to the high-bypass class", 100.0 * w);
	else
		snprintf(buf, size, "%s", prop_jet_class_name(bypass_ratio));
	return buf;
}

enum cmd_status cmd_engine(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, false);
	const struct flight_state *st;
	struct atmo_state at;
	struct report *rep;
	char heading[64], cls[80];

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	st = &r->sim.s;
	if (r->sim.def.n_engines == 0) {
		session_printf(s, "No engine: it glides.");
		return CMD_OK;
	}
	if (atmo_at(st->altitude_m, r->sim.isa_offset_k, &at) != PHYS_OK)
		return CMD_ERROR;
	rep = report_begin(s, "Engines:");
	report_value(rep, "throttle", "throttle", r->sim.controls.throttle,
	    Q_FRACTION);
	report_value(rep, "fuel_kg", "fuel on board", st->fuel_kg, Q_MASS);
	if (r->sim.battery_capacity_j > 0.0)
		report_value(rep, "battery", "battery left", st->battery_j /
		    r->sim.battery_capacity_j, Q_FRACTION);
	for (int i = 0; i < r->sim.def.n_engines; i++) {
		const struct engine_def *e = &r->sim.def.engines[i];
		struct prop_output out;
		bool dry = (e->prop.kind == PROP_ELECTRIC && st->battery_j <= 0.0) ||
		    (e->prop.kind != PROP_ELECTRIC && st->fuel_kg <= 0.0);
		snprintf(heading, sizeof heading, "Engine %d, %s", i + 1,
		    prop_kind_name(e->prop.kind));
		report_group(rep, NULL, heading);
		struct prop_air air = prop_air_of(&at);
		if (dry || prop_engine_output(&e->prop, r->sim.controls.throttle,
		    &air, st->airspeed_mps, &out) != PHYS_OK) {
			report_string(rep, "state", "state", "stopped: nothing to burn");
			continue;
		}
		if (e->prop.kind != PROP_JET) {
			report_value(rep, "propeller_rps", out.rpm_limited ?
			    "propeller, at its rated rpm" : "propeller",
			    out.rpm / 60.0, Q_RPM);
			report_value(rep, "shaft_power_w", "shaft power",
			    out.shaft_power_w, Q_POWER);
			report_value(rep, "propeller_efficiency", "propeller efficiency",
			    out.efficiency, Q_FRACTION);
		}
		if (e->prop.kind == PROP_JET)
			report_string(rep, "class", "class", jet_class_words(
			    e->prop.bypass_ratio, cls, sizeof cls));
		if (e->prop.kind == PROP_JET) {
			report_value(rep, "thrust_n", "thrust", out.thrust_n, Q_FORCE);
		} else {
			double scrub = flight_scrubbing_drag_n(e, at.density_kgpm3,
			    st->airspeed_mps, out.thrust_n);
			report_value(rep, "thrust_n", "propeller thrust", out.thrust_n,
			    Q_FORCE);
			report_value(rep, "scrubbing_drag_n", "its slipstream's drag on "
			    "the airframe", scrub, Q_FORCE);
			report_value(rep, "net_thrust_n", "net thrust", out.thrust_n -
			    scrub, Q_FORCE);
		}
		report_value(rep, "lapse", e->prop.kind == PROP_JET ?
		    "of its sea-level static thrust" : "of its sea-level rating",
		    out.lapse, Q_FRACTION);
		if (e->prop.kind == PROP_ELECTRIC)
			report_value(rep, "battery_power_w", "from the battery",
			    out.battery_power_w, Q_POWER);
		else
			report_value(rep, "fuel_flow_kg_s", "fuel flow",
			    out.fuel_flow_kgps, Q_FUEL_FLOW);
	}
	return report_end(rep);
}

enum cmd_status cmd_pause(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);

	(void)c;
	if (r == NULL)
		return CMD_ERROR;
	r->paused = !r->paused;
	if (session_full_screen(s))
		session_printf(s, "%s at %.1f s%s.", r->paused ? "Held" :
		    "Running again", r->sim.s.t_s, r->paused ? ": Space flies on" :
		    "");
	else
		session_printf(s, "%s at %.1f s. (Here time moves only when you say: "
		    "wait, step, until.)", r->paused ? "Held" : "Running again",
		    r->sim.s.t_s);
	return CMD_OK;
}

enum cmd_status cmd_warp(struct session *s, const struct cmd_call *c)
{
	struct flight_run *r = flight_or_say(s, true);
	double times;

	if (r == NULL || !control_arg(s, c, "TIMES", 1.0, 100.0, "", &times))
		return CMD_ERROR;
	r->warp = times;
	if (session_full_screen(s) && times == 1.0)
		session_printf(s, "Time warp off: real time.");
	else if (session_full_screen(s))
		session_printf(s, "Time warp %g: %g times faster than real time, at "
		    "the same physics step ('W' halves it).", times, times);
	else if (times == 1.0)
		session_printf(s, "Time warp off: a real-time flight runs at real "
		    "time. (Here 'wait' takes any length.)");
	else
		session_printf(s, "Time warp %g: a real-time flight runs %g times "
		    "faster, at the same physics step. (Here 'wait' takes any "
		    "length.)", times, times);
	return CMD_OK;
}
