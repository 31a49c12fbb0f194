/*
 * The conditions the figures are found at (session.h's struct
 * session_conditions): the `conditions` command, and how every figure
 * command builds its perf_conditions from the design, the session and its
 * own options, so that the same figure at the same conditions is the same
 * number in every answer.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "../mission/mission.h"
#include "../physics/atmo.h"
#include "../physics/lift.h"
#include "../physics/mass.h"
#include "commands.h"
#include "report.h"

#define DEG (M_PI / 180.0)

void cmd_conditions_for(struct session *s, const struct design *d,
    struct perf_conditions *pc)
{
	const struct session_conditions *sc = session_conditions(s);

	double full = lift_flap_full_rad(design_flap_kind(d)) / DEG;

	design_conditions(d, pc);
	pc->field_elevation_m = sc->field_m;
	pc->isa_offset_k = sc->isa_dt_k;
	pc->wind_mps = sc->wind_mps;
	pc->wind_from_rad = sc->wind_from_rad;
	if (sc->cruise_set)
		pc->cruise_altitude_m = sc->cruise_m;
	/* Flaps in degrees, as a setting of this design's own travel. */
	if (sc->takeoff_flaps_set && full > 0.0)
		pc->takeoff_flap_setting = fmin(sc->takeoff_flaps_deg / full, 1.0);
	if (sc->landing_flaps_set && full > 0.0)
		pc->landing_flap_setting = fmin(sc->landing_flaps_deg / full, 1.0);
}

bool cmd_conditions_of_call(struct session *s, const struct cmd_call *c,
    const struct design *d, struct perf_conditions *pc)
{
	const char *surface;

	cmd_conditions_for(s, d, pc);
	pc->cruise_altitude_m = cmd_number(c, "alt", pc->cruise_altitude_m);
	pc->cruise_speed_mps = cmd_number(c, "speed", pc->cruise_speed_mps);
	pc->isa_offset_k = cmd_number(c, "isa-dt", pc->isa_offset_k);
	pc->field_elevation_m = cmd_number(c, "field", pc->field_elevation_m);
	pc->wind_mps = cmd_number(c, "wind", pc->wind_mps);
	if (cmd_given(c, "wind-from"))
		pc->wind_from_rad = cmd_number(c, "wind-from", 0.0) * DEG;
	if ((surface = cmd_text(c, "surface")) != NULL) {
		if (strcmp(surface, "clean") != 0 && strcmp(surface, "rough") != 0) {
			session_errorf(s, "--surface is clean or rough, not '%s'",
			    surface);
			return false;
		}
		pc->rough_surface = strcmp(surface, "rough") == 0;
	}
	return true;
}

void cmd_field_words(struct session *s, const struct perf_conditions *pc,
    char *buf, size_t size)
{
	char field[64], wind[160];

	report_format_in(s, pc->field_elevation_m, Q_ALTITUDE, field,
	    sizeof field);
	report_wind_words(s, pc->wind_mps, pc->wind_from_rad, wind, sizeof wind);
	snprintf(buf, size, "from a field at %s, ISA %+.0f K%s", field,
	    pc->isa_offset_k, wind);
}

void cmd_conditions_words(struct session *s, const struct perf_conditions *pc,
    char *buf, size_t size)
{
	char cruise[64], field[256];

	report_format_in(s, pc->cruise_altitude_m, Q_ALTITUDE, cruise,
	    sizeof cruise);
	cmd_field_words(s, pc, field, sizeof field);
	snprintf(buf, size, "cruising at %s, %s", cruise, field);
}

struct cJSON *cmd_conditions_json(const struct perf_conditions *pc)
{
	cJSON *o = cJSON_CreateObject();

	if (o == NULL)
		return NULL;
	cJSON_AddNumberToObject(o, "cruise_altitude_m", pc->cruise_altitude_m);
	cJSON_AddNumberToObject(o, "field_elevation_m", pc->field_elevation_m);
	cJSON_AddNumberToObject(o, "isa_offset_k", pc->isa_offset_k);
	cJSON_AddNumberToObject(o, "wind_m_s", pc->wind_mps);
	cJSON_AddNumberToObject(o, "wind_from_rad", pc->wind_from_rad);
	cJSON_AddBoolToObject(o, "rough_surface", pc->rough_surface);
	cJSON_AddNumberToObject(o, "takeoff_flap_setting",
	    pc->takeoff_flap_setting);
	cJSON_AddNumberToObject(o, "landing_flap_setting",
	    pc->landing_flap_setting);
	return o;
}

/* The field and day a mission's requirements are judged at: those of the
 * first that states either (a mission judges all at one field). */
void cmd_conditions_from_mission(struct session *s, const struct mission *m)
{
	struct session_conditions c;

	memset(&c, 0, sizeof c);
	for (int i = 0; m != NULL && i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		if (q->field_m != 0.0 || q->isa_dt_k != 0.0) {
			c.field_m = q->field_m;
			c.isa_dt_k = q->isa_dt_k;
			c.from_mission = true;
			snprintf(c.source, sizeof c.source, "the mission's: its "
			    "requirement '%s' is judged there", q->id);
			break;
		}
	}
	session_set_conditions(s, &c);
}

/* The mass line of `conditions`: the mass asked and what it comes to on
 * the open design. */
static void say_mass(struct session *s, struct report *r,
    const struct design *d)
{
	const char *asked = session_conditions(s)->mass;
	struct airplane_def a;
	struct mass_props mp;
	char err[256], words[256];

	if (d == NULL || !design_to_airplane(d, &a, NULL, err, sizeof err)) {
		report_string(r, "mass", "mass", asked[0] ? asked :
		    "the maximum takeoff mass where the design states one");
		return;
	}
	cmd_conditions_airplane(s, d, &a);
	if (mass_properties(&a, &mp) != PHYS_OK)
		return;
	cmd_mass_words(s, d, &a, mp.mass_kg, words, sizeof words);
	report_value(r, "mass_kg", asked[0] ? "mass, asked" : "mass (the game's)",
	    mp.mass_kg, Q_MASS);
	report_note(r, "mass, in words", words);
}

/* A flap line of `conditions`: the session's degrees, or the design's. */
static void say_flaps(struct report *r, const struct design *d,
    const char *key, const char *label, bool set, double deg, double setting)
{
	char mine[64];

	if (set) {
		report_value(r, key, label, deg * DEG, Q_ANGLE);
	} else if (d != NULL) {
		snprintf(mine, sizeof mine, "%s (the design's)", label);
		report_value(r, key, mine, lift_flap_deflection_rad(
		    design_flap_kind(d), setting), Q_ANGLE);
	}
}

/* Says the session's conditions, as `conditions` does. */
static enum cmd_status say_conditions(struct session *s)
{
	const struct session_conditions *sc = session_conditions(s);
	const struct design *d = session_design(s);
	struct perf_conditions pc;
	struct report *r;
	char wind[160];

	if (d != NULL)
		cmd_conditions_for(s, d, &pc);
	r = report_begin(s, "The conditions the figures are found at:");
	report_value(r, "field_elevation_m", "field elevation", sc->field_m,
	    Q_ALTITUDE);
	report_value(r, "isa_offset_k", "the day, from the standard atmosphere",
	    sc->isa_dt_k, Q_TEMP_DIFF);
	if (sc->wind_mps > 0.0) {
		report_wind_words(s, sc->wind_mps, sc->wind_from_rad, wind,
		    sizeof wind);
		report_value(r, "wind_m_s", "wind", sc->wind_mps, Q_SPEED);
		report_value(r, "wind_from_rad", "blowing from, off the runway's "
		    "heading", sc->wind_from_rad, Q_ANGLE);
		report_note(r, "wind, in words", wind + 2);   /* past ", " */
	} else {
		report_value(r, "wind_m_s", "wind", 0.0, Q_SPEED);
	}
	say_mass(s, r, d);
	say_flaps(r, d, "takeoff_flaps_rad", "takeoff flaps",
	    sc->takeoff_flaps_set, sc->takeoff_flaps_deg,
	    d != NULL ? pc.takeoff_flap_setting : 0.0);
	say_flaps(r, d, "landing_flaps_rad", "landing flaps",
	    sc->landing_flaps_set, sc->landing_flaps_deg,
	    d != NULL ? pc.landing_flap_setting : 0.0);
	if (sc->cruise_set)
		report_value(r, "cruise_altitude_m", "cruise altitude",
		    sc->cruise_m, Q_ALTITUDE);
	else if (d != NULL)
		report_value(r, "cruise_altitude_m", "cruise altitude (the "
		    "design's)", pc.cruise_altitude_m, Q_ALTITUDE);
	else
		report_none(r, "cruise_altitude_m", "cruise altitude",
		    "the design's own");
	report_string(r, "source", "whose", sc->source[0] != '\0' ? sc->source :
	    "the game's: sea level, a standard day, calm air");
	report_note(r, "how", "'conditions field M', 'conditions isa-dt K', "
	    "'conditions wind V [FROM_DEG]', 'conditions alt M', 'conditions "
	    "mass design|max|KG', 'conditions takeoff-flaps DEG', 'conditions "
	    "landing-flaps DEG' set one; 'conditions reset' the game's. A "
	    "requirement is judged at its own.");
	return report_end(r);
}

/* Whether the open design (if any) can be flown at the mass asked. */
static bool mass_or_say(struct session *s, const char *asked)
{
	const struct design *d = session_design(s);
	struct airplane_def a;
	char err[256];

	if (d == NULL || !design_to_airplane(d, &a, NULL, err, sizeof err)) {
		/* No design to try it on: only the word or number is checked. */
		char *end;
		double kg = strtod(asked, &end);
		if (strcmp(asked, "design") == 0 || strcmp(asked, "max") == 0 ||
		    (end != asked && *end == '\0' && isfinite(kg) && kg > 0.0))
			return true;
		session_errorf(s, "the mass is design, max or a mass in kg above 0, "
		    "not '%s'", asked);
		return false;
	}
	return cmd_load_mass(s, d, &a, asked, false);
}

/* Flaps in degrees, within what the open design's flaps travel. */
static bool flaps_or_say(struct session *s, const char *text, double *deg)
{
	const struct design *d = session_design(s);
	double full = d != NULL ? lift_flap_full_rad(design_flap_kind(d)) / DEG :
	    LIFT_FLAP_TRAVEL_MAX_RAD / DEG;

	if (d != NULL && design_flap_kind(d) == FLAP_NONE) {
		session_errorf(s, "%s has no flaps", d->name);
		return false;
	}
	return cmd_arg_number(s, text, "DEG", 0.0, round(full), "deg", deg);
}

static enum cmd_status conditions_usage(struct session *s)
{
	session_errorf(s, "usage: %s", CONDITIONS_USAGE);
	return CMD_USAGE;
}

enum cmd_status cmd_conditions(struct session *s, const struct cmd_call *c)
{
	struct session_conditions n = *session_conditions(s);
	const char *what = c->argc > 1 ? c->argv[1] : NULL;
	double v, from = 0.0;
	bool ok = true;

	if (what == NULL)
		return say_conditions(s);
	if (strcmp(what, "reset") == 0) {
		if (c->argc != 2)
			return conditions_usage(s);
		memset(&n, 0, sizeof n);
		session_set_conditions(s, &n);
		return say_conditions(s);
	}
	if (c->argc < 3 || (c->argc > 3 && strcmp(what, "wind") != 0) ||
	    c->argc > 4)
		return conditions_usage(s);
	if (strcmp(what, "field") == 0) {
		ok = cmd_arg_number(s, c->argv[2], "M", -400.0, 5000.0, "m", &v);
		n.field_m = v;
	} else if (strcmp(what, "isa-dt") == 0) {
		ok = cmd_arg_number(s, c->argv[2], "K", ATMO_ISA_OFFSET_MIN_K,
		    ATMO_ISA_OFFSET_MAX_K, "K", &v);
		n.isa_dt_k = v;
	} else if (strcmp(what, "wind") == 0) {
		ok = cmd_arg_number(s, c->argv[2], "V", 0.0, 20.0, "m/s", &v) &&
		    (c->argc < 4 || cmd_arg_number(s, c->argv[3], "FROM_DEG",
		    -180.0, 180.0, "deg", &from));
		n.wind_mps = v;
		n.wind_from_rad = from * DEG;
	} else if (strcmp(what, "alt") == 0) {
		ok = cmd_arg_number(s, c->argv[2], "M", 0.0, 15000.0, "m", &v);
		n.cruise_set = true;
		n.cruise_m = v;
	} else if (strcmp(what, "mass") == 0) {
		ok = mass_or_say(s, c->argv[2]);
		snprintf(n.mass, sizeof n.mass, "%s", strcmp(c->argv[2], "max") == 0 ?
		    "" : c->argv[2]);
	} else if (strcmp(what, "takeoff-flaps") == 0 ||
	    strcmp(what, "landing-flaps") == 0) {
		bool takeoff = what[0] == 't';
		ok = flaps_or_say(s, c->argv[2], &v);
		*(takeoff ? &n.takeoff_flaps_set : &n.landing_flaps_set) = true;
		*(takeoff ? &n.takeoff_flaps_deg : &n.landing_flaps_deg) = v;
	} else {
		return conditions_usage(s);
	}
	if (!ok)
		return CMD_ERROR;
	n.from_mission = false;
	snprintf(n.source, sizeof n.source, "yours ('conditions reset' gives "
	    "back the game's)");
	session_set_conditions(s, &n);
	return say_conditions(s);
}
