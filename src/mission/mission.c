/* Mission files: see mission.h. */
#include "mission.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "../model/design_file.h"
#include "../model/fileio.h"
#include "../model/msg.h"
#include "../model/names.h"
#include "../physics/perf.h"
#include "../model/words.h"
#include "figures.h"

#define FORMAT_NAME "rbt-mission"
#define MISSION_DEPTH_MAX 10    /* root, design, parts, part, panels, panel,
                                 * and the changes' own four */

/* The analysis searches speeds below Mach 0.88: 300 m/s at sea level. */
#define SPEEDS "the analysis searches speeds below Mach 0.88, 300 m/s at " \
	"sea level"

/* Each figure's key and words, and the limits a requirement may set on it
 * (SI): what any airplane the physics flies can reach, so that a limit of
 * 1e308 is refused at load rather than never met. */
static const struct {
	const char *key, *label;
	double min, max;
	const char *unit, *why;
} figures[REQ_FIGURE_COUNT] = {
	[REQ_STALL_SPEED] = { "stall_speed_m_s", "stall speed", 0.0, 300.0,
		"m/s", SPEEDS },
	[REQ_STALL_SPEED_FLAPS] = { "stall_speed_flaps_m_s",
		"stall speed with flaps", 0.0, 300.0, "m/s", SPEEDS },
	[REQ_TAKEOFF_ROLL] = { "takeoff_ground_roll_m", "takeoff ground roll",
		0.0, 20000.0, "m", "the simulator rolls for at most two minutes, "
		"below 300 m/s" },
	[REQ_CLIMB_RATE] = { "max_climb_rate_m_s", "best rate of climb", 0.0,
		300.0, "m/s", "no airplane climbs faster than it flies: " SPEEDS },
	[REQ_MAX_SPEED] = { "max_level_speed_m_s", "top speed", 0.0, 300.0,
		"m/s", SPEEDS },
	[REQ_BEST_LD] = { "best_ld", "best lift-to-drag ratio", 0.0, 100.0, "",
		"the best sailplanes reach about 70" },
	[REQ_RANGE] = { "range_m", "range", 0.0, 4e7, "m",
		"once around the Earth" },
	[REQ_RANGE_RESERVE] = { "range_reserve_m", "range with reserves", 0.0,
		4e7, "m", "once around the Earth" },
	[REQ_ENDURANCE] = { "endurance_s", "endurance", 0.0, 864000.0, "s",
		"ten days aloft" },
	[REQ_CRUISE_CL] = { "cruise_cl", "cruise lift coefficient", 0.0, 5.0,
		"", "beyond any wing's maximum lift, flaps and all" },
	[REQ_STATIC_MARGIN] = { "static_margin", "static margin", -1.0, 1.0,
		"", "a whole mean aerodynamic chord either way" },
	[REQ_STATIC_MARGIN_EMPTY] = { "static_margin_empty",
		"static margin with the tanks empty", -1.0, 1.0, "",
		"a whole mean aerodynamic chord either way" },
	[REQ_CRITICAL_MACH] = { "critical_mach", "critical Mach number", 0.0,
		1.0, "", "it is below Mach 1 by what it means" },
	[REQ_MASS] = { "mass_kg", "mass", 0.0, 1e6, "kg",
		"more than the heaviest airplane flown, 640 t" },
	[REQ_CLIMB_TIME] = { "climb_time_s", "time to climb", 0.0, 1800.0, "s",
		"the climb-out autopilot flies for at most 30 minutes" },
	[REQ_CD0] = { "cd0", "zero-lift drag coefficient", 0.0, 1.0, "",
		"thirty times a trainer's" },
	[REQ_STALL_ONSET] = { "stall_starts_span_fraction",
		"where the stall starts, share of the half-span", 0.0, 1.0, "",
		"0 at the root, 1 at the tip" },
	[REQ_BANK_DRIFT] = { "bank_after_20_s_rad",
		"bank 20 s after letting go of the ailerons", 0.0, M_PI, "rad",
		"upside down is pi" },
	[REQ_STALL_REYNOLDS] = { "stall_reynolds",
		"Reynolds number of the wing at the stall speed", 0.0, 1e9, "",
		"a 15 m chord at 300 m/s is 3e8" },
	[REQ_CRUISE_REYNOLDS] = { "cruise_reynolds",
		"Reynolds number of the wing at cruise", 0.0, 1e9, "",
		"a 15 m chord at 300 m/s is 3e8" },
	[REQ_SERVICE_CEILING] = { "service_ceiling_m",
		"service ceiling (100 ft/min)", 0.0, PERF_CEILING_TOP_M, "m",
		"the search stops below the model's atmosphere's top" },
	[REQ_LANDING_DISTANCE] = { "landing_distance_m",
		"landing distance from 15 m", 0.0, 50000.0, "m",
		"the landing autopilot flies for at most five minutes, below "
		"300 m/s" },
	[REQ_TAKEOFF_DISTANCE] = { "takeoff_distance_m",
		"takeoff distance to 15 m", 0.0, 50000.0, "m",
		"the takeoff is flown for at most three minutes, below 300 m/s" },
};

/* The analysis's other figures follow the enum's, from REQ_FIGURE_COUNT
 * (figures.h). */
static int analysis_index(enum req_figure f)
{
	int i = (int)f - REQ_FIGURE_COUNT;

	return i >= 0 && i < analysis_figure_count() ? i : -1;
}

const char *mission_figure_key(enum req_figure f)
{
	if ((int)f >= 0 && f < REQ_FIGURE_COUNT)
		return figures[f].key;
	return analysis_index(f) >= 0 ?
	    analysis_figure_key(analysis_index(f)) : "unknown";
}

const char *mission_figure_label(enum req_figure f)
{
	if ((int)f >= 0 && f < REQ_FIGURE_COUNT)
		return figures[f].label;
	return analysis_index(f) >= 0 ?
	    analysis_figure_label(analysis_index(f)) : "unknown";
}

int mission_figure_from_key(const char *key)
{
	int i;

	for (i = 0; i < REQ_FIGURE_COUNT; i++)
		if (strcmp(figures[i].key, key) == 0)
			return i;
	i = analysis_figure_of(key);
	return i >= 0 ? REQ_FIGURE_COUNT + i : -1;
}

/* The limits any airplane's figure f lies within (SI), its unit and why:
 * the enum's own, or its kind's (figures.h). */
static void figure_limits(enum req_figure f, double *min, double *max,
    const char **unit, const char **why)
{
	if ((int)f >= 0 && f < REQ_FIGURE_COUNT) {
		*min = figures[f].min;
		*max = figures[f].max;
		*unit = figures[f].unit;
		*why = figures[f].why;
	} else if (analysis_index(f) >= 0) {
		figure_kind_limits(analysis_figure_kind(analysis_index(f)), min,
		    max, unit, why);
	} else {
		*min = *max = 0.0;
		*unit = *why = "";
	}
}

const char *mission_figure_unit(enum req_figure f)
{
	double min, max;
	const char *unit, *why;

	figure_limits(f, &min, &max, &unit, &why);
	return unit;
}

int mission_figure_count(void)
{
	return REQ_FIGURE_COUNT + analysis_figure_count();
}

static const char *const commands[] = { "add", "remove", "move", "rotate",
	"set", "undo", "redo", NULL };

const char *const *mission_commands(void)
{
	return commands;
}

bool mission_command_allowed(const char *name)
{
	for (int i = 0; commands[i] != NULL; i++)
		if (strcmp(commands[i], name) == 0)
			return true;
	return false;
}

static const char *const step_events[] = { "design_changed", "liftoff",
	"touchdown", "stall_warning", "flight_over", "passed", "predicted",
	NULL };

const char *const *mission_step_events(void)
{
	return step_events;
}

/* --- Reading --------------------------------------------------------------- */

static bool read_lines(const cJSON *root, const char *key, bool required,
    char lines[][MISSION_LINE_SIZE], int *n, char *err, size_t size)
{
	const cJSON *list = cJSON_GetObjectItemCaseSensitive(root, key);
	const cJSON *item;
	char path[64];
	int k = 0;

	*n = 0;
	if (list == NULL && !required)
		return true;
	if (!cJSON_IsArray(list) || cJSON_GetArraySize(list) < 1 ||
	    cJSON_GetArraySize(list) > MISSION_LINES_MAX)
		return msg_fail(err, size, "%s: %s (a list of 1 to %d lines of text)",
		    key, list == NULL ? "missing" : "must be", MISSION_LINES_MAX);
	cJSON_ArrayForEach(item, list) {
		snprintf(path, sizeof path, "%s[%d]", key, k);
		if (!design_json_text(item, path, 400, lines[k], MISSION_LINE_SIZE,
		    err, size))
			return false;
		k++;
	}
	*n = k;
	return true;
}

static bool read_number(const cJSON *obj, const char *key, const char *path,
    double min, double max, double *out, char *err, size_t size)
{
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(obj, key);

	if (v == NULL)
		return true;
	if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble) ||
	    v->valuedouble < min || v->valuedouble > max)
		return msg_fail(err, size, "%s.%s: must be a number from %g to %g%s",
		    path, key, min, max, cJSON_IsNumber(v) ? "" : ", got another kind");
	*out = v->valuedouble;
	return true;
}

/* Whether v, a requirement's limit at path.key, is one an airplane's
 * figure f can reach (figures[].min to .max). */
static bool limit_in_reach(enum req_figure f, double v, const char *path,
    const char *key, char *err, size_t size)
{
	char hint[96] = "";
	double min, max;
	const char *unit, *why;

	figure_limits(f, &min, &max, &unit, &why);
	if (v >= min && v <= max)
		return true;
	/* 5 for a static margin of 0.05: a percent where a fraction is. */
	if (max <= 1.0 && v / 100.0 >= min && v / 100.0 <= max)
		snprintf(hint, sizeof hint, "; did you mean %g, a fraction, not a "
		    "percent?", v / 100.0);
	return msg_fail(err, size, "%s.%s: %g is out of any airplane's reach: a "
	    "%s is from %g to %g%s%s (%s)%s", path, key, v,
	    mission_figure_label(f), min, max, unit[0] ? " " : "", unit, why,
	    hint);
}

static bool read_requirement(const cJSON *o, int i, struct requirement *r,
    char *err, size_t size)
{
	static const char *const keys[] = { "id", "figure", "at_most",
		"at_least", "between", "altitude_m", "speed_m_s", "isa_dt_k",
		"field_m", "surface", "mass", "hint" };
	char path[48], figure[64] = "";
	const cJSON *most, *least, *between, *surface, *mass;
	int f, given;

	snprintf(path, sizeof path, "requirements[%d]", i);
	memset(r, 0, sizeof *r);
	if (!cJSON_IsObject(o))
		return msg_fail(err, size, "%s: must be an object {...}", path);
	if (!design_json_known_keys(o, path, keys, 12, err, size) ||
	    !design_json_string(o, "id", path, true, DESIGN_NAME_MAX, r->id,
	    sizeof r->id, err, size) ||
	    !design_json_string(o, "figure", path, true, 60, figure,
	    sizeof figure, err, size) ||
	    !design_json_string(o, "hint", path, false, 400, r->hint,
	    sizeof r->hint, err, size))
		return false;
	if ((f = mission_figure_from_key(figure)) < 0) {
		const char *names[MISSION_FIGURES_MAX], *near;
		int n = mission_figure_count();
		for (int k = 0; k < n && k < MISSION_FIGURES_MAX; k++)
			names[k] = mission_figure_key((enum req_figure)k);
		near = names_nearest(figure, names, n < MISSION_FIGURES_MAX ? n :
		    MISSION_FIGURES_MAX, 4);
		return msg_fail(err, size, "%s.figure: '%s' is not a figure%s%s%s "
		    "(a figure is any number 'rbt analyze --json' gives, or one "
		    "flown: %s, %s, %s; 'mission figures' lists them all)", path,
		    figure, near ? "; did you mean '" : "", near ? near : "",
		    near ? "'?" : "", figures[REQ_TAKEOFF_ROLL].key,
		    figures[REQ_CLIMB_TIME].key, figures[REQ_BANK_DRIFT].key);
	}
	r->figure = (enum req_figure)f;
	most = cJSON_GetObjectItemCaseSensitive(o, "at_most");
	least = cJSON_GetObjectItemCaseSensitive(o, "at_least");
	between = cJSON_GetObjectItemCaseSensitive(o, "between");
	given = (most != NULL) + (least != NULL) + (between != NULL);
	if (given != 1)
		return msg_fail(err, size, "%s: needs exactly one of at_most, "
		    "at_least or between", path);
	if (between != NULL) {
		if (!cJSON_IsArray(between) || cJSON_GetArraySize(between) != 2 ||
		    !cJSON_IsNumber(cJSON_GetArrayItem(between, 0)) ||
		    !cJSON_IsNumber(cJSON_GetArrayItem(between, 1)) ||
		    !(cJSON_GetArrayItem(between, 0)->valuedouble <=
		    cJSON_GetArrayItem(between, 1)->valuedouble))
			return msg_fail(err, size, "%s.between: must be [LOW, HIGH], two "
			    "numbers, low first", path);
		r->compare = REQ_BETWEEN;
		r->value = cJSON_GetArrayItem(between, 0)->valuedouble;
		r->value2 = cJSON_GetArrayItem(between, 1)->valuedouble;
	} else {
		const cJSON *v = most != NULL ? most : least;
		if (!cJSON_IsNumber(v) || !isfinite(v->valuedouble))
			return msg_fail(err, size, "%s.%s: must be a number", path,
			    most != NULL ? "at_most" : "at_least");
		r->compare = most != NULL ? REQ_AT_MOST : REQ_AT_LEAST;
		r->value = v->valuedouble;
	}
	if (!limit_in_reach(r->figure, r->value, path, between != NULL ?
	    "between[0]" : most != NULL ? "at_most" : "at_least", err, size) ||
	    (between != NULL && !limit_in_reach(r->figure, r->value2, path,
	    "between[1]", err, size)))
		return false;
	if (!read_number(o, "altitude_m", path, 0.0, 15000.0, &r->altitude_m,
	    err, size) ||
	    !read_number(o, "speed_m_s", path, 0.0, 300.0, &r->speed_m_s, err,
	    size) ||
	    !read_number(o, "isa_dt_k", path, -60.0, 60.0, &r->isa_dt_k, err,
	    size) ||
	    !read_number(o, "field_m", path, -400.0, 5000.0, &r->field_m, err,
	    size))
		return false;
	if ((surface = cJSON_GetObjectItemCaseSensitive(o, "surface")) != NULL) {
		if (!cJSON_IsString(surface) || (strcmp(surface->valuestring,
		    "clean") != 0 && strcmp(surface->valuestring, "rough") != 0))
			return msg_fail(err, size, "%s.surface: must be \"clean\" or "
			    "\"rough\" (bugs, rain: the boundary layer turbulent from "
			    "the leading edge)", path);
		r->surface_stated = true;
		r->rough_surface = strcmp(surface->valuestring, "rough") == 0;
	}
	if ((mass = cJSON_GetObjectItemCaseSensitive(o, "mass")) != NULL) {
		const struct design_operation_info *limit =
		    design_operation_info(DESIGN_OP_MAX_MASS);
		bool word = cJSON_IsString(mass);
		if (word && strcmp(mass->valuestring, "max") == 0)
			;   /* the design's own, as when not given */
		else if (word && strcmp(mass->valuestring, "design") == 0)
			r->mass_stated = true;
		else if (cJSON_IsNumber(mass) && mass->valuedouble > 0.0 &&
		    mass->valuedouble <= limit->max) {
			r->mass_stated = true;
			r->mass_kg = mass->valuedouble;
		} else
			return msg_fail(err, size, "%s.mass: must be \"design\" (the "
			    "parts' as loaded), \"max\" (its maximum takeoff mass) or "
			    "kilograms from 0 to %g", path, limit->max);
	}
	if (r->figure == REQ_CLIMB_TIME && !(r->altitude_m > 0.0))
		return msg_fail(err, size, "%s.altitude_m: a climb_time_s needs the "
		    "height to climb to (above the field)", path);
	return true;
}

/* The part's settings that are not numbers in the parameter table, as
 * numbers to compare: the key the mission names them by. */
static const char *const choice_keys[] = { "nose_shape", "tail_shape",
	"fixed_pitch", "retractable" };
#define N_CHOICES (sizeof choice_keys / sizeof choice_keys[0])

/* Whether a mission may name key among a part's params: a row of the
 * parameter table, one of the settings above, or naca, flap, panels. */
static bool known_change_key(const char *key)
{
	size_t n;
	const struct design_param *t = design_params(&n);

	if (strcmp(key, "naca") == 0 || strcmp(key, "flap") == 0 ||
	    strcmp(key, "panels") == 0)
		return true;
	for (size_t k = 0; k < N_CHOICES; k++)
		if (strcmp(key, choice_keys[k]) == 0)
			return true;
	for (size_t k = 0; k < n; k++)
		if (strcmp(key, t[k].key) == 0)
			return true;
	return false;
}

/* Whether [lo, hi], the range a mission allows key in, is one: low first,
 * within what the parameter table accepts (a number of panels from 1 to
 * DESIGN_PANELS_MAX); naca, flap and the settings that are not numbers
 * take only true. */
static bool range_fits(const char *key, double lo, double hi,
    const char *path, char *err, size_t size)
{
	size_t n;
	const struct design_param *t = design_params(&n);
	double min = 1.0, max = DESIGN_PANELS_MAX;
	const char *unit = "";
	bool number = strcmp(key, "panels") == 0;

	for (size_t k = 0; k < n; k++)
		if (strcmp(t[k].key, key) == 0) {
			min = t[k].min;
			max = t[k].max;
			unit = t[k].unit;
			number = true;
		}
	if (!number)
		return msg_fail(err, size, "%s.params.%s: takes only true (it is "
		    "not a number to keep within a range)", path, key);
	if (!(lo <= hi) || lo < min || hi > max)
		return msg_fail(err, size, "%s.params.%s: [%g, %g] must be [MIN, "
		    "MAX], low first, within %g to %g%s%s", path, key, lo, hi, min,
		    max, unit[0] ? " " : "", unit);
	return true;
}

/* changes.budget: {"changes": N, "added_mass_kg": X}, either or both. */
static bool read_budget(const cJSON *ch, struct mission *m, char *err,
    size_t size)
{
	static const char *const keys[] = { "changes", "added_mass_kg" };
	const cJSON *b = cJSON_GetObjectItemCaseSensitive(ch, "budget");
	double changes = -1.0;

	if (b == NULL)
		return true;
	if (!cJSON_IsObject(b))
		return msg_fail(err, size, "changes.budget: must be an object "
		    "{\"changes\": N, \"added_mass_kg\": X}");
	if (!design_json_known_keys(b, "changes.budget", keys, 2, err, size) ||
	    !read_number(b, "changes", "changes.budget", 1.0, 100.0, &changes,
	    err, size) ||
	    !read_number(b, "added_mass_kg", "changes.budget", 0.0, 1e6,
	    &m->budget_added_mass_kg, err, size))
		return false;
	if (changes >= 1.0) {
		if (changes != floor(changes))
			return msg_fail(err, size, "changes.budget.changes: must be a "
			    "whole number, got %g", changes);
		m->budget_changes = (int)changes;
	}
	return true;
}

static bool read_changes(const cJSON *root, struct mission *m, char *err,
    size_t size)
{
	static const char *const keys[] = { "parts", "add_parts",
		"remove_parts", "budget" };
	const cJSON *ch = cJSON_GetObjectItemCaseSensitive(root, "changes");
	const cJSON *parts, *item, *flag;
	char path[64];
	int i = 0;

	m->budget_changes = -1;
	m->budget_added_mass_kg = INFINITY;
	if (ch == NULL)
		return true;          /* nothing may change: a quiz of figures */
	if (!cJSON_IsObject(ch) ||
	    !design_json_known_keys(ch, "changes", keys, 4, err, size))
		return cJSON_IsObject(ch) ? false :
		    msg_fail(err, size, "changes: must be an object {...}");
	flag = cJSON_GetObjectItemCaseSensitive(ch, "add_parts");
	m->may_add_parts = cJSON_IsTrue(flag);
	flag = cJSON_GetObjectItemCaseSensitive(ch, "remove_parts");
	m->may_remove_parts = cJSON_IsTrue(flag);
	if (!read_budget(ch, m, err, size))
		return false;
	parts = cJSON_GetObjectItemCaseSensitive(ch, "parts");
	if (parts == NULL)
		return true;
	if (!cJSON_IsArray(parts) || cJSON_GetArraySize(parts) >
	    MISSION_ALLOWED_MAX)
		return msg_fail(err, size, "changes.parts: must be a list of up to %d",
		    MISSION_ALLOWED_MAX);
	cJSON_ArrayForEach(item, parts) {
		struct allowed_change *a = &m->allowed[i];
		const cJSON *params, *p;
		static const char *const pkeys[] = { "part", "params", "panel" };
		const cJSON *panel;
		snprintf(path, sizeof path, "changes.parts[%d]", i);
		memset(a, 0, sizeof *a);
		if (!cJSON_IsObject(item))
			return msg_fail(err, size, "%s: must be an object", path);
		if (!design_json_known_keys(item, path, pkeys, 3, err, size) ||
		    !design_json_string(item, "part", path, true, DESIGN_NAME_MAX,
		    a->part, sizeof a->part, err, size))
			return false;
		panel = cJSON_GetObjectItemCaseSensitive(item, "panel");
		if (panel != NULL && (!cJSON_IsNumber(panel) || panel->valuedouble !=
		    floor(panel->valuedouble) || panel->valuedouble < 1 ||
		    panel->valuedouble > DESIGN_PANELS_MAX))
			return msg_fail(err, size, "%s.panel: must be a panel's number, "
			    "1 to %d (leave it out for every panel)", path,
			    DESIGN_PANELS_MAX);
		a->panel = panel != NULL ? (int)panel->valuedouble : 0;
		for (int k = 0; k < i; k++)
			if (strcmp(m->allowed[k].part, a->part) == 0 &&
			    m->allowed[k].panel == a->panel)
				return msg_fail(err, size, "%s: '%s'%s is already listed, at "
				    "changes.parts[%d]: list each part (or each of its panels) "
				    "once", path, a->part, a->panel ? " on that panel" : "", k);
		if (m->n_prepare == 0 && a->panel > 0 &&
		    design_find_part(&m->start, a->part) >= 0 && a->panel >
		    m->start.parts[design_find_part(&m->start, a->part)].n_panels[
		    SIDE_RIGHT])
			return msg_fail(err, size, "%s.panel: '%s' has no panel %d",
			    path, a->part, a->panel);
		/* With prepare commands the part may come from them; the game
		 * checks it once they have run. */
		if (m->n_prepare == 0 && design_find_part(&m->start, a->part) < 0)
			return msg_fail(err, size, "%s.part: the start design has no "
			    "part '%s'", path, a->part);
		params = cJSON_GetObjectItemCaseSensitive(item, "params");
		if (params != NULL && !cJSON_IsObject(params))
			return msg_fail(err, size, "%s.params: must be an object of "
			    "\"key\": [MIN, MAX] or true", path);
		cJSON_ArrayForEach(p, params) {
			int k = a->n_params;
			if (k == MISSION_PARAMS_MAX)
				return msg_fail(err, size, "%s.params: at most %d", path,
				    MISSION_PARAMS_MAX);
			if (!known_change_key(p->string))
				return msg_fail(err, size, "%s.params.%s: no such parameter "
				    "('show PART' lists a part's)", path, p->string);
			snprintf(a->params[k], sizeof a->params[k], "%s", p->string);
			a->min[k] = -INFINITY;
			a->max[k] = INFINITY;
			if (cJSON_IsArray(p) && cJSON_GetArraySize(p) == 2 &&
			    cJSON_IsNumber(cJSON_GetArrayItem(p, 0)) &&
			    cJSON_IsNumber(cJSON_GetArrayItem(p, 1))) {
				a->min[k] = cJSON_GetArrayItem(p, 0)->valuedouble;
				a->max[k] = cJSON_GetArrayItem(p, 1)->valuedouble;
				if (!range_fits(p->string, a->min[k], a->max[k], path, err,
				    size))
					return false;
			} else if (!cJSON_IsTrue(p)) {
				return msg_fail(err, size, "%s.params.%s: must be [MIN, MAX] "
				    "or true", path, p->string);
			}
			a->n_params++;
		}
		i++;
	}
	m->n_allowed = i;
	return true;
}

/* The start design: "designs/..." under the data directory, or
 * "./NAME.json" beside the mission file (name), never leaving its folder;
 * or a design object. */
static bool read_start(const cJSON *root, const char *name,
    const char *data_dir, struct mission *m, char *err, size_t size)
{
	const cJSON *d = cJSON_GetObjectItemCaseSensitive(root, "design");
	char path[4096], inner[1200];

	if (cJSON_IsString(d)) {
		const char *p = d->valuestring, *slash = strrchr(name, '/');
		bool beside = strncmp(p, "./", 2) == 0;
		if (strstr(p, "..") != NULL || p[0] == '/')
			return msg_fail(err, size, "design: a path under the data "
			    "directory, like \"designs/trainer.json\", or beside the "
			    "mission, like \"./start.json\" (never '..' or from '/')");
		if (beside)
			snprintf(path, sizeof path, "%.*s/%s", slash != NULL ?
			    (int)(slash - name) : 1, slash != NULL ? name : ".", p + 2);
		else
			snprintf(path, sizeof path, "%s/%s", data_dir, p);
		if (!design_load_from(path, FILEIO_FOUND, &m->start, inner,
		    sizeof inner))
			return msg_fail(err, size, "design: %s", inner);
		return true;
	}
	if (cJSON_IsObject(d))
		return design_from_json(d, "design", &m->start, err, size);
	return msg_fail(err, size, "design: %s (a path under the data "
	    "directory, or a design object)", d == NULL ? "missing" :
	    "must be a text or an object");
}

/* Whether line, at path, runs only what a mission may: split as it will
 * be run, its first word one of commands[] in full. */
static bool check_command(const char *path, const char *line, char *err,
    size_t size)
{
	struct words w;
	char why[128], list[128] = "";

	if (!words_split(line, &w, why, sizeof why))
		return msg_fail(err, size, "%s: '%s': %s", path, line, why);
	if (w.n == 0 || mission_command_allowed(w.word[0]))
		return true;
	for (int i = 0; commands[i] != NULL; i++)
		snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
		    i > 0 ? ", " : "", commands[i]);
	return msg_fail(err, size, "%s: '%s' is not a command a mission may run "
	    "(they are: %s, each written in full)", path, line, list);
}

static bool read_commands(const cJSON *root, const char *key,
    char lines[][MISSION_COMMAND_SIZE], int *n, char *err, size_t size)
{
	const cJSON *list = cJSON_GetObjectItemCaseSensitive(root, key);
	const cJSON *item;
	char path[48];
	int k = 0;

	*n = 0;
	if (list == NULL)
		return true;
	if (!cJSON_IsArray(list) || cJSON_GetArraySize(list) >
	    MISSION_SOLUTION_MAX)
		return msg_fail(err, size, "%s: a list of up to %d commands", key,
		    MISSION_SOLUTION_MAX);
	cJSON_ArrayForEach(item, list) {
		snprintf(path, sizeof path, "%s[%d]", key, k);
		if (!design_json_text(item, path, MISSION_COMMAND_SIZE / 4 - 1,
		    lines[k], MISSION_COMMAND_SIZE, err, size) ||
		    !check_command(path, lines[k], err, size))
			return false;
		k++;
	}
	*n = k;
	return true;
}

/* A step's "predict": {"figure", "kind": "direction"|"value",
 * "tolerance"} at path, into p. */
static bool read_predict(const cJSON *o, const char *path,
    struct mission_predict *p, char *err, size_t size)
{
	static const char *const keys[] = { "figure", "kind", "tolerance" };
	char at[64], figure[64] = "", kind[16] = "";
	int f;

	snprintf(at, sizeof at, "%s.predict", path);
	if (!cJSON_IsObject(o))
		return msg_fail(err, size, "%s: must be an object {\"figure\", "
		    "\"kind\"}", at);
	if (!design_json_known_keys(o, at, keys, 3, err, size) ||
	    !design_json_string(o, "figure", at, true, 60, figure,
	    sizeof figure, err, size) ||
	    !design_json_string(o, "kind", at, true, 12, kind, sizeof kind, err,
	    size))
		return false;
	f = mission_figure_from_key(figure);
	if (f < 0 || f == REQ_CLIMB_TIME || f == REQ_BANK_DRIFT)
		return msg_fail(err, size, "%s.figure: '%s' is not a figure the "
		    "analysis gives ('mission figures' lists them; the time to "
		    "climb and the bank drift are only flown)", at, figure);
	if (strcmp(kind, "direction") != 0 && strcmp(kind, "value") != 0)
		return msg_fail(err, size, "%s.kind: must be \"direction\" (up, "
		    "down or the same) or \"value\" (a number), got '%s'", at,
		    kind);
	p->asked = true;
	p->figure = (enum req_figure)f;
	p->value = strcmp(kind, "value") == 0;
	p->tolerance = 0.1;
	if (!read_number(o, "tolerance", at, 0.005, 1.0, &p->tolerance, err,
	    size))
		return false;
	if (!p->value && cJSON_GetObjectItemCaseSensitive(o, "tolerance"))
		return msg_fail(err, size, "%s.tolerance: only a \"value\" has one",
		    at);
	return true;
}

static bool read_steps(const cJSON *root, struct mission *m, char *err,
    size_t size)
{
	static const char *const keys[] = { "say", "say_keys", "until",
		"predict" };
	const cJSON *list = cJSON_GetObjectItemCaseSensitive(root, "steps");
	const cJSON *item;
	char path[48];
	int k = 0;

	if (list == NULL)
		return true;
	if (!cJSON_IsArray(list) || cJSON_GetArraySize(list) >
	    MISSION_STEPS_MAX)
		return msg_fail(err, size, "steps: a list of up to %d steps",
		    MISSION_STEPS_MAX);
	cJSON_ArrayForEach(item, list) {
		struct mission_step *st = &m->steps[k];
		bool known = false;
		snprintf(path, sizeof path, "steps[%d]", k);
		if (!cJSON_IsObject(item))
			return msg_fail(err, size, "%s: must be an object {\"say\", "
			    "\"until\"}", path);
		memset(st, 0, sizeof *st);
		if (!design_json_known_keys(item, path, keys, 4, err, size) ||
		    !design_json_string(item, "say", path, true, 400, st->say,
		    sizeof st->say, err, size) ||
		    !design_json_string(item, "say_keys", path, false, 400,
		    st->say_keys, sizeof st->say_keys, err, size) ||
		    !design_json_string(item, "until", path, true, 60, st->until,
		    sizeof st->until, err, size))
			return false;
		for (int e = 0; step_events[e] != NULL; e++)
			known |= strcmp(step_events[e], st->until) == 0;
		if (!known && (strncmp(st->until, "command ", 8) != 0 ||
		    st->until[8] == '\0'))
			return msg_fail(err, size, "%s.until: '%s' is not \"command "
			    "NAME\" or one of design_changed, liftoff, touchdown, "
			    "stall_warning, flight_over, passed, predicted", path,
			    st->until);
		if (cJSON_GetObjectItemCaseSensitive(item, "predict") != NULL &&
		    !read_predict(cJSON_GetObjectItemCaseSensitive(item, "predict"),
		    path, &st->predict, err, size))
			return false;
		if (st->predict.asked != (strcmp(st->until, "predicted") == 0))
			return msg_fail(err, size, "%s: a step that asks for a "
			    "prediction waits until \"predicted\", and only such a "
			    "step does", path);
		k++;
	}
	m->n_steps = k;
	return true;
}

static bool read_mission(const cJSON *root, const char *name,
    const char *data_dir, struct mission *m, char *err, size_t size)
{
	static const char *const keys[] = { "format", "version", "id", "title",
		"goal", "briefing", "story", "success", "design", "prepare",
		"changes", "requirements", "solution", "steps", "min_changes",
		"reading" };
	const cJSON *reqs, *item;
	int i = 0;

	if (!cJSON_IsObject(root))
		return msg_fail(err, size, "must be a JSON object {...}");
	if (!design_json_format(root, FORMAT_NAME, "a mission file",
	    MISSION_FORMAT_VERSION, err, size) ||
	    !design_json_known_keys(root, "", keys, 16, err, size) ||
	    !design_json_string(root, "id", "", true, DESIGN_NAME_MAX, m->id,
	    sizeof m->id, err, size) ||
	    !design_json_string(root, "title", "", true, DESIGN_NAME_MAX,
	    m->title, sizeof m->title, err, size) ||
	    !design_json_string(root, "goal", "", true, 400, m->goal,
	    sizeof m->goal, err, size) ||
	    !design_json_string(root, "success", "", false, 400, m->success,
	    sizeof m->success, err, size) ||
	    !design_json_string(root, "reading", "", false, 400, m->reading,
	    sizeof m->reading, err, size) ||
	    !read_lines(root, "briefing", true, m->briefing, &m->n_briefing, err,
	    size) ||
	    !read_lines(root, "story", false, m->story, &m->n_story, err, size))
		return false;
	if (!design_id_valid(m->id))
		return msg_fail(err, size, "id: must be 1 to %d of a-z, 0-9, '_' and "
		    "'-', got '%s'", DESIGN_NAME_MAX, m->id);
	{
		const cJSON *mc = cJSON_GetObjectItemCaseSensitive(root,
		    "min_changes");
		if (mc != NULL && (!cJSON_IsNumber(mc) || mc->valuedouble < 2 ||
		    mc->valuedouble > 8 || mc->valuedouble != floor(mc->valuedouble)))
			return msg_fail(err, size, "min_changes: must be a whole number "
			    "from 2 to 8 (the changes the lesson needs)");
		m->min_changes = mc != NULL ? (int)mc->valuedouble : 0;
	}
	if (!read_start(root, name, data_dir, m, err, size) ||
	    !read_commands(root, "prepare", m->prepare, &m->n_prepare, err,
	    size) ||
	    !read_changes(root, m, err, size) ||
	    !read_commands(root, "solution", m->solution, &m->n_solution, err,
	    size) ||
	    !read_steps(root, m, err, size))
		return false;
	reqs = cJSON_GetObjectItemCaseSensitive(root, "requirements");
	if (!cJSON_IsArray(reqs) || cJSON_GetArraySize(reqs) < 1 ||
	    cJSON_GetArraySize(reqs) > MISSION_REQUIREMENTS_MAX)
		return msg_fail(err, size, "requirements: %s (a list of 1 to %d)",
		    reqs == NULL ? "missing" : "must be", MISSION_REQUIREMENTS_MAX);
	cJSON_ArrayForEach(item, reqs) {
		if (!read_requirement(item, i, &m->requirements[i], err, size))
			return false;
		for (int k = 0; k < i; k++)
			if (strcmp(m->requirements[k].id, m->requirements[i].id) == 0)
				return msg_fail(err, size, "requirements[%d].id: '%s' is "
				    "already the id of requirements[%d]", i,
				    m->requirements[i].id, k);
		i++;
	}
	m->n_requirements = i;
	return true;
}

static bool from_root(const char *name, const cJSON *root,
    const char *data_dir, struct mission *out, char *err, size_t size)
{
	struct mission *m = calloc(1, sizeof *m);
	char inner[1400];
	bool ok;

	if (m == NULL)
		return msg_fail(err, size, "%s: out of memory", name);
	ok = read_mission(root, name, data_dir, m, inner, sizeof inner);
	if (ok)
		*out = *m;
	else {
		msg_fail(err, size, "%s: %s", name, inner[0] == '.' ? inner + 1 :
		    inner);
		snprintf(out->id, sizeof out->id, "%s", m->id);
	}
	free(m);
	return ok;
}

bool mission_parse(const char *name, const char *text, size_t len,
    const char *data_dir, struct mission *out, char *err, size_t size)
{
	cJSON *root;
	bool ok;

	out->id[0] = '\0';
	if (len > MISSION_FILE_MAX_BYTES)
		return msg_fail(err, size, "%s: larger than %u bytes", name,
		    MISSION_FILE_MAX_BYTES);
	root = fileio_parse_json(name, text, len, MISSION_DEPTH_MAX, err, size);
	if (root == NULL)
		return false;
	ok = from_root(name, root, data_dir, out, err, size);
	cJSON_Delete(root);
	return ok;
}

bool mission_load(const char *path, const char *data_dir, struct mission *out,
    char *err, size_t size)
{
	return mission_load_from(path, FILEIO_FOUND, data_dir, out, err, size);
}

bool mission_load_from(const char *path, enum fileio_origin origin,
    const char *data_dir, struct mission *out, char *err, size_t size)
{
	cJSON *root;
	bool ok;

	out->id[0] = '\0';
	root = fileio_read_json(path, origin, MISSION_FILE_MAX_BYTES,
	    MISSION_DEPTH_MAX, err, size);
	if (root == NULL)
		return false;
	ok = from_root(path, root, data_dir, out, err, size);
	cJSON_Delete(root);
	return ok;
}

/* --- What the player may change -------------------------------------------- */

bool mission_entry_lists(const struct allowed_change *a, const char *key)
{
	if (a->n_params == 0)
		return true;
	for (int k = 0; k < a->n_params; k++)
		if (strcmp(a->params[k], key) == 0)
			return true;
	return false;
}

/* The entry that rules part id's key: on panel (from 1) its own entry,
 * then the part's entry for every panel; for a part-wide key (panel 0)
 * the entry for every panel, then any that lists the key, then the
 * part's first. NULL when the part may not change. */
static const struct allowed_change *allowance_of(const struct mission *m,
    const char *id, int panel, const char *key)
{
	const struct allowed_change *every = NULL, *first = NULL, *listing = NULL;

	for (int i = 0; i < m->n_allowed; i++) {
		const struct allowed_change *a = &m->allowed[i];
		if (strcmp(a->part, id) != 0)
			continue;
		if (panel > 0 && a->panel == panel)
			return a;
		if (a->panel == 0 && every == NULL)
			every = a;
		if (first == NULL)
			first = a;
		if (listing == NULL && key != NULL && mission_entry_lists(a, key))
			listing = a;
	}
	if (every != NULL || panel > 0)
		return every;
	return listing != NULL ? listing : first;
}

static const struct allowed_change *allowance(const struct mission *m,
    const char *id)
{
	return allowance_of(m, id, 0, NULL);
}

/* The panels part id may change on alone, as "2" or "1 and 2", into buf;
 * "" when an entry covers every panel or there is none. */
static void panels_allowed(const struct mission *m, const char *id,
    char *buf, size_t size)
{
	buf[0] = '\0';
	for (int i = 0; i < m->n_allowed; i++) {
		if (strcmp(m->allowed[i].part, id) != 0)
			continue;
		if (m->allowed[i].panel == 0) {
			buf[0] = '\0';
			return;
		}
		snprintf(buf + strlen(buf), size - strlen(buf), "%s%d",
		    buf[0] ? ", " : "", m->allowed[i].panel);
	}
}

enum mission_leeway mission_leeway_of(const struct mission *m,
    const char *part, int panel, const char *key, double *lo, double *hi)
{
	const struct allowed_change *a = allowance_of(m, part, panel, key);

	if (a == NULL)
		return LEEWAY_NONE;
	if (a->n_params == 0)
		return LEEWAY_FREE;
	for (int k = 0; k < a->n_params; k++)
		if (strcmp(a->params[k], key) == 0) {
			*lo = a->min[k];
			*hi = a->max[k];
			/* true in the file: any value, the table's range. */
			return isfinite(*lo) && isfinite(*hi) ? LEEWAY_RANGE :
			    LEEWAY_FREE;
		}
	return LEEWAY_NONE;
}

/* Whether a change of key to v is allowed on this part. */
static bool param_ok(const struct allowed_change *a, const char *key,
    double v, const char *id, char *why, size_t size)
{
	if (a == NULL)
		return msg_fail(why, size, "'%s' may not be changed in this "
		    "mission (its %s was)", id, key);
	if (a->n_params == 0)
		return true;
	for (int k = 0; k < a->n_params; k++)
		if (strcmp(a->params[k], key) == 0) {
			const char *u = design_param_unit(key), *gap = *u ? " " : "";
			if (v < a->min[k] || v > a->max[k])
				return msg_fail(why, size, "the %s of '%s' must stay from "
				    "%g%s%s to %g%s%s here, and is %g%s%s", key, id,
				    a->min[k], gap, u, a->max[k], gap, u, v, gap, u);
			return true;
		}
	return msg_fail(why, size, "only some of '%s' may change here, not its "
	    "%s", id, key);
}

/* Whether a change of key on panel k (from 0) of part id is allowed, by
 * the entry that rules it (allowance_of()); a part whose other panels
 * alone may change says which. */
static bool panel_param_ok(const struct mission *m, const char *id, int k,
    const char *key, double v, char *why, size_t size)
{
	const struct allowed_change *a = allowance_of(m, id, k + 1, key);
	char which[64];

	if (a == NULL && allowance(m, id) != NULL) {
		panels_allowed(m, id, which, sizeof which);
		return msg_fail(why, size, "only panel %s of '%s' may change here, "
		    "not panel %d (its %s was)", which, id, k + 1, key);
	}
	return param_ok(a, key, v, id, why, size);
}



static double choice_of(const struct design_part *p, size_t k)
{
	switch (k) {
	case 0:
		return p->nose_shape;
	case 1:
		return p->tail_shape;
	case 2:
		return p->fixed_pitch;
	default:
		return p->retractable;
	}
}

/* The part's panel settings that are not numbers: naca and flap. */
static bool panel_choice_differs(const struct design_panel *x,
    const struct design_panel *y, const char *key)
{
	return strcmp(key, "naca") == 0 ? strcmp(x->naca, y->naca) != 0 :
	    x->flap != y->flap;
}

/* Whether part-wide parameter t of p differs from its start s's: a change
 * of the player's (a surface's mass that only followed its area is none). */
static bool param_changed(const struct design_param *t,
    const struct design_part *s, const struct design_part *p)
{
	return t->scope == PARAM_PART && design_param_applies(t, p) &&
	    design_param_get(t, s) != design_param_get(t, p) &&
	    !(strcmp(t->key, "mass_kg") == 0 && design_mass_follows_area(s, p));
}

/* How many of part p's values differ from s's, each key once. */
static int part_changes(const struct design_part *s,
    const struct design_part *p)
{
	static const char *const panel_choices[] = { "naca", "flap" };
	size_t n;
	const struct design_param *t = design_params(&n);
	int count = 0;

	for (size_t k = 0; k < n; k++)
		count += param_changed(&t[k], s, p);
	for (size_t k = 0; k < N_CHOICES; k++)
		count += choice_of(s, k) != choice_of(p, k);
	if (!(PART_SURFACES & PART_BIT(p->type)))
		return count;
	for (int side = 0; side < 2; side++)
		if (s->n_panels[side] != p->n_panels[side]) {
			count++;
			break;
		}
	for (size_t k = 0; k < n + 2; k++) {
		bool differs = false;
		if (k < n && t[k].scope != PARAM_PANEL)
			continue;
		for (int side = 0; side < 2 && !differs; side++) {
			int panels = s->n_panels[side] < p->n_panels[side] ?
			    s->n_panels[side] : p->n_panels[side];
			for (int i = 0; i < panels && !differs; i++) {
				const struct design_panel *x = &s->panels[side][i];
				const struct design_panel *y = &p->panels[side][i];
				differs = k < n ? design_param_get(&t[k], x) !=
				    design_param_get(&t[k], y) :
				    panel_choice_differs(x, y, panel_choices[k - n]);
			}
		}
		count += differs;
	}
	return count;
}

/* Whether panel value k (a parameter, or "naca"/"flap" past the table)
 * of x and y differs anywhere both have the panel. */
static bool panels_differ(const struct design_part *x,
    const struct design_part *y, const struct design_param *t, size_t n,
    size_t k)
{
	static const char *const panel_choices[] = { "naca", "flap" };

	for (int side = 0; side < 2; side++) {
		int panels = x->n_panels[side] < y->n_panels[side] ?
		    x->n_panels[side] : y->n_panels[side];
		for (int i = 0; i < panels; i++) {
			const struct design_panel *a = &x->panels[side][i];
			const struct design_panel *b = &y->panels[side][i];
			if (k < n ? design_param_get(&t[k], a) != design_param_get(&t[k],
			    b) : panel_choice_differs(a, b, panel_choices[k - n]))
				return true;
		}
	}
	return false;
}

int mission_restorations(const struct design *original,
    const struct design *start, const struct design *after, int *others)
{
	size_t n;
	const struct design_param *t = design_params(&n);
	int restored = 0;

	*others = 0;
	for (int i = 0; i < after->n_parts; i++) {
		const struct design_part *a = &after->parts[i], *s, *o;
		int si = design_find_part(start, a->id);
		int oi = design_find_part(original, a->id);
		if (si < 0) {
			(*others)++;        /* a part added: not the file's */
			continue;
		}
		s = &start->parts[si];
		o = oi >= 0 ? &original->parts[oi] : NULL;
		for (size_t k = 0; k < n; k++) {
			if (!param_changed(&t[k], s, a))
				continue;
			if (o != NULL && design_param_get(&t[k], o) ==
			    design_param_get(&t[k], a))
				restored++;
			else
				(*others)++;
		}
		if (!(PART_SURFACES & PART_BIT(a->type)))
			continue;
		for (size_t k = 0; k < n + 2; k++) {
			if ((k < n && t[k].scope != PARAM_PANEL) ||
			    !panels_differ(s, a, t, n, k))
				continue;
			if (o != NULL && !panels_differ(o, a, t, n, k))
				restored++;
			else
				(*others)++;
		}
	}
	return restored;
}

/* The design's mass as loaded: every part, and the fuel in the tanks. */
static double loaded_mass(const struct design *d)
{
	double m = 0.0;

	for (int i = 0; i < d->n_parts; i++)
		m += d->parts[i].mass_kg + (d->parts[i].type == PART_TANK ?
		    d->parts[i].fuel_kg : 0.0);
	return m;
}

void mission_budget_spent(const struct mission *m, const struct design *d,
    struct mission_spent *out)
{
	const struct design *s = &m->start;

	out->changes = 0;
	for (int i = 0; i < s->n_parts; i++)
		out->changes += design_find_part(d, s->parts[i].id) < 0;
	for (int i = 0; i < d->n_parts; i++) {
		int j = design_find_part(s, d->parts[i].id);
		out->changes += j < 0 ? 1 : part_changes(&s->parts[j], &d->parts[i]);
	}
	out->added_mass_kg = loaded_mass(d) - loaded_mass(s);
}

static bool within_budget(const struct mission *m, const struct design *d,
    char *why, size_t size)
{
	struct mission_spent sp;

	mission_budget_spent(m, d, &sp);
	if (m->budget_changes >= 0 && sp.changes > m->budget_changes)
		return msg_fail(why, size, "%d values were changed, and the budget "
		    "is %d", sp.changes, m->budget_changes);
	if (sp.added_mass_kg > m->budget_added_mass_kg + 1e-9)
		return msg_fail(why, size, "it is %.1f kg heavier than at the start, "
		    "and the budget is %g kg", sp.added_mass_kg,
		    m->budget_added_mass_kg);
	return true;
}

/* The breaches found so far, each said to the caller. */
struct breaches {
	void (*each)(void *user, const char *why);
	void *user;
	int n;
};

static void breach(struct breaches *b, const char *why)
{
	b->n++;
	if (b->each != NULL)
		b->each(b->user, why);
}

/* Each change of p's panels from s's that mission m does not allow, said
 * to b: every one, not only the first. */
static void panel_breaches(const struct mission *m,
    const struct design_part *s, const struct design_part *p,
    struct breaches *b)
{
	size_t n;
	const struct design_param *t = design_params(&n);
	char why[512];

	for (int side = 0; side < 2; side++) {
		/* A symmetric part's left side mirrors its right: its changes
		 * are said once. */
		if (side == SIDE_LEFT && !p->asymmetric && !s->asymmetric &&
		    p->type != PART_VTAIL)
			continue;
		if (s->n_panels[side] != p->n_panels[side]) {
			if (!param_ok(allowance_of(m, p->id, 0, "panels"), "panels",
			    (double)p->n_panels[side], p->id, why, sizeof why))
				breach(b, why);
			continue;
		}
		for (int k = 0; k < p->n_panels[side]; k++) {
			const struct design_panel *x = &s->panels[side][k];
			const struct design_panel *y = &p->panels[side][k];
			for (size_t i = 0; i < n; i++)
				if (t[i].scope == PARAM_PANEL &&
				    design_param_get(&t[i], x) != design_param_get(&t[i], y) &&
				    !panel_param_ok(m, p->id, k, t[i].key,
				    design_param_get(&t[i], y), why, sizeof why))
					breach(b, why);
			if (strcmp(x->naca, y->naca) != 0 &&
			    !panel_param_ok(m, p->id, k, "naca", 0.0, why, sizeof why))
				breach(b, why);
			if (x->flap != y->flap && !panel_param_ok(m, p->id, k, "flap",
			    0.0, why, sizeof why))
				breach(b, why);
		}
	}
}

/* Whether how d is flown for its figures is the start's. */
static void operations_breaches(const struct design *s, const struct design *d,
    struct breaches *b)
{
	char why[512];

	for (int k = 0; k < DESIGN_OP_COUNT; k++) {
		const struct design_operation_info *o =
		    design_operation_info((enum design_operation)k);
		char back[96];
		if (s->operations.stated[k] == d->operations.stated[k] &&
		    (!s->operations.stated[k] ||
		    s->operations.value[k] == d->operations.value[k]))
			continue;
		if (s->operations.stated[k] && o->words != NULL)
			snprintf(back, sizeof back, "%s",
			    o->words[(int)s->operations.value[k]]);
		else if (s->operations.stated[k])
			snprintf(back, sizeof back, "%g", s->operations.value[k]);
		else
			snprintf(back, sizeof back, "default");
		snprintf(why, sizeof why, "its %s changed, and a mission judges "
		    "the design as it is flown at the start ('operations %s %s' or "
		    "'undo' goes back)", o->label, o->key, back);
		breach(b, why);
	}
}

/* Part p of d against its start s, under m's allowances. */
static void part_breaches(const struct mission *m,
    const struct design_part *s, const struct design_part *p,
    struct breaches *b)
{
	size_t n;
	const struct design_param *t = design_params(&n);
	char why[512];

	if (s->type != p->type || s->engine_kind != p->engine_kind) {
		snprintf(why, sizeof why, "'%s' is another kind of part now", p->id);
		breach(b, why);
		return;
	}
	/* Panels first: a mass that only followed the area is not a change
	 * of its own (design_mass_follows_area()). */
	if (PART_SURFACES & PART_BIT(p->type))
		panel_breaches(m, s, p, b);
	for (size_t k = 0; k < n; k++)
		if (param_changed(&t[k], s, p) && !param_ok(allowance_of(m, p->id,
		    0, t[k].key), t[k].key, design_param_get(&t[k], p), p->id, why,
		    sizeof why))
			breach(b, why);
	for (size_t k = 0; k < N_CHOICES; k++)
		if (choice_of(s, k) != choice_of(p, k) &&
		    !param_ok(allowance_of(m, p->id, 0, choice_keys[k]),
		    choice_keys[k], choice_of(p, k), p->id, why, sizeof why))
			breach(b, why);
}

int mission_breaches(const struct mission *m, const struct design *d,
    void (*each)(void *user, const char *why), void *user)
{
	const struct design *s = &m->start;
	struct breaches b = { each, user, 0 };
	char why[512];

	/* Inertias are measured, not designed: a mission's airplane keeps
	 * the ones it came with. */
	if (memcmp(&s->inertia, &d->inertia, sizeof s->inertia) != 0) {
		snprintf(why, sizeof why, "its inertia was %s, and no mission "
		    "lets the inertia be stated ('inertia estimate' or 'undo' "
		    "goes back)", d->inertia.stated ? "stated" : "changed");
		breach(&b, why);
	}
	/* How it is flown for its figures is the mission's to judge at. */
	operations_breaches(s, d, &b);
	for (int i = 0; i < s->n_parts; i++)
		if (design_find_part(d, s->parts[i].id) < 0 && !m->may_remove_parts) {
			snprintf(why, sizeof why, "'%s' was removed, and no part may be "
			    "removed in this mission", s->parts[i].id);
			breach(&b, why);
		}
	for (int i = 0; i < d->n_parts; i++) {
		const struct design_part *p = &d->parts[i];
		int j = design_find_part(s, p->id);
		if (j >= 0)
			part_breaches(m, &s->parts[j], p, &b);
		else if (!m->may_add_parts) {
			snprintf(why, sizeof why, "'%s' was added, and no part may be "
			    "added in this mission", p->id);
			breach(&b, why);
		}
	}
	if (!within_budget(m, d, why, sizeof why))
		breach(&b, why);
	return b.n;
}

/* The first breach, for mission_changes_allowed(). */
struct first_breach {
	char *why;
	size_t size;
	bool kept;
};

static void keep_first(void *user, const char *why)
{
	struct first_breach *f = user;

	if (!f->kept)
		snprintf(f->why, f->size, "%s", why);
	f->kept = true;
}

bool mission_changes_allowed(const struct mission *m, const struct design *d,
    char *why, size_t size)
{
	struct first_breach f = { why, size, false };

	return mission_breaches(m, d, keep_first, &f) == 0;
}
