/*
 * Commands on a whole design: analyze (every figure of the physics spec's
 * section 8, the drag by part, warnings in words) and simulate (a flight
 * from the runway with the climb-out autopilot).
 */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../model/design_file.h"
#include "../model/polar_file.h"
#include "../model/userdir.h"
#include "../model/xalloc.h"
#include "../physics/lattice.h"
#include "../physics/lift.h"
#include "../physics/mass.h"
#include "../physics/perf.h"
#include "../physics/stability.h"
#include "commands.h"
#include "../mission/derivatives.h"
#include "../mission/require.h"
#include "flightrun.h"
#include "../physics/pilot.h"
#include "report.h"

#define POLAR_POINTS 100
/* A C_n_beta this close to 0 (per radian) is said to be neutral: the
 * shown figure's last decimal. */
#define CN_BETA_NEUTRAL 0.0005
#define SIM_DEFAULT_DURATION_S 600.0
#define SIM_TRACE_EVERY 12              /* steps: 0.1 s */
#define GLIDER_LAUNCH_HEIGHT_M 500.0
#define G 9.80665

static int compare_names(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

void cmd_starter_names(struct session *s, char *buf, size_t size)
{
	char dir[4096], *names[64];
	int n = 0;
	DIR *d;
	struct dirent *e;

	buf[0] = '\0';
	snprintf(dir, sizeof dir, "%s/designs", session_data_dir(s));
	d = opendir(dir);
	if (d == NULL)
		return;
	while ((e = readdir(d)) != NULL && n < 64) {
		size_t len = strlen(e->d_name);
		if (len > 5 && strcmp(e->d_name + len - 5, ".json") == 0) {
			names[n] = xstrdup(e->d_name);
			names[n++][len - 5] = '\0';
		}
	}
	closedir(d);
	qsort(names, (size_t)n, sizeof names[0], compare_names);
	for (int i = 0; i < n; i++) {
		size_t used = strlen(buf);
		snprintf(buf + used, size - used, "%s%s", i ? ", " : "", names[i]);
		free(names[i]);
	}
}

/* path = DIR/NAME.json (NAME as given when it ends in .json); false when
 * it does not fit or nothing is there (a dangling link is there). */
static bool named_file(const char *dir, const char *name, char *path,
    size_t size)
{
	size_t n = strlen(name);
	const char *ext = n > 5 && strcmp(name + n - 5, ".json") == 0 ? "" :
	    ".json";
	struct stat st;

	return snprintf(path, size, "%s/%s%s", dir, name, ext) < (int)size &&
	    lstat(path, &st) == 0;
}

/* Whether name is one a folder's file may have: not empty, not hidden, no
 * '/'. */
static bool plain_name(const char *name)
{
	return name[0] != '\0' && name[0] != '.' && strchr(name, '/') == NULL;
}

/* A line that is neither the answer nor why it failed: said with the
 * answer, but on stderr when the answer is a JSON document. */
static void say_note(struct session *s, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void say_note(struct session *s, const char *fmt, ...)
{
	char line[1200];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(line, sizeof line, fmt, ap);
	va_end(ap);
	if (session_json(s))
		session_errorf(s, "%s", line);
	else
		session_printf(s, "%s", line);
}

/* Where a design's name (not a path) is found: the player's own designs
 * first, then the starters ("starter:NAME" only those). Says so when the
 * player's file hides a starter of that name. */
static bool find_named_design(struct session *s, const char *arg,
    char *path, size_t path_size, enum fileio_origin *origin)
{
	char own[4096], starters[4096], starter[4200];
	bool only_starter = strncmp(arg, "starter:", 8) == 0;
	const char *name = only_starter ? arg + 8 : arg;

	if (!plain_name(name))
		return false;
	snprintf(starters, sizeof starters, "%s/designs", session_data_dir(s));
	if (!only_starter && userdir_path("designs", own, sizeof own) &&
	    named_file(own, name, path, path_size)) {
		*origin = FILEIO_OWN;
		if (named_file(starters, name, starter, sizeof starter))
			say_note(s, "Note: '%s' is your own %s, not the starter of that "
			    "name; 'starter:%s' names the starter.", name, path, name);
		return true;
	}
	*origin = FILEIO_FOUND;
	return named_file(starters, name, path, path_size);
}

bool cmd_design_path(struct session *s, const char *arg, char *path,
    size_t path_size, enum fileio_origin *origin, char *err, size_t err_size)
{
	char names[512];
	struct stat st;

	*origin = FILEIO_TYPED;
	snprintf(path, path_size, "%s", arg);
	if ((strncmp(arg, "starter:", 8) == 0 || (lstat(arg, &st) != 0 &&
	    errno == ENOENT && strchr(arg, '/') == NULL)) &&
	    !find_named_design(s, arg, path, path_size, origin)) {
		cmd_starter_names(s, names, sizeof names);
		snprintf(err, err_size, "%s: no such file, and no %sdesign of that "
		    "name%s%s%s", arg, strncmp(arg, "starter:", 8) == 0 ?
		    "starter " : "design of yours or starter ",
		    names[0] ? " (the starters: " : "", names, names[0] ? ")" : "");
		return false;
	}
	return true;
}

bool cmd_load_design(struct session *s, const char *arg, struct design *d,
    char *path, size_t path_size)
{
	enum fileio_origin origin;
	char err[1024];
	struct stat st;

	if (!cmd_design_path(s, arg, path, path_size, &origin, err, sizeof err)) {
		session_errorf(s, "%s", err);
		return false;
	}
	if (!design_load_from(path, origin, d, err, sizeof err)) {
		session_errorf(s, "%s", err);
		if (stat(path, &st) == 0)
			session_note_failed_load(s, path);
		return false;
	}
	session_forget_failed_load(s, path);
	return true;
}

/* The design a command works on: the file or name given, or else the one
 * open in the session. where says which, for the title. */
static bool design_of_call(struct session *s, const struct cmd_call *c,
    struct design *d, char *where, size_t where_size)
{
	const struct design *open = session_design(s);

	if (c->argc > 1)
		return cmd_load_design(s, c->argv[1], d, where, where_size);
	if (open == NULL) {
		session_errorf(s, "no design is open: give one ('%s trainer'), or "
		    "'open' or 'new' one first", c->argv[0]);
		return false;
	}
	*d = *open;
	snprintf(where, where_size, "%s%s", session_design_path(s)[0] ?
	    session_design_path(s) : "not saved yet",
	    session_design_dirty(s) && session_design_path(s)[0] ?
	    ", changed since" : "");
	return true;
}

/* The design as an airplane, with the section table. */
static bool airplane_of(struct session *s, const struct design *d,
    const char *path, struct airplane_def *a, struct design_map *map,
    const struct clmax_table **table)
{
	char err[1024];
	const char *note;

	if (!design_to_airplane(d, a, map, err, sizeof err)) {
		session_errorf(s, "%s: %s", path, err);
		return false;
	}
	*table = session_clmax(s, &note);
	if (*table == NULL) {
		session_errorf(s, "the section table is missing, so no lift can be "
		    "worked out: %s", note);
		return false;
	}
	return true;
}

/* --- analyze --------------------------------------------------------------- */

/* Loads a (from design d) to the mass asked for: the parts' as loaded
 * ("design"), the maximum takeoff mass ("max", design_to_airplane()'s
 * where d states one; also NULL or "") or kilograms. False for a word or
 * number it cannot take, said unless quiet (a's mass then unchanged). */
bool cmd_load_mass(struct session *s, const struct design *d,
    struct airplane_def *a, const char *asked, bool quiet)
{
	const struct design_operations *o = &d->operations;
	struct point_mass_def was = a->load;
	char *end;
	double kg;

	if (asked == NULL || asked[0] == '\0' || strcmp(asked, "max") == 0) {
		if (asked != NULL && asked[0] != '\0' &&
		    !o->stated[DESIGN_OP_MAX_MASS]) {
			if (!quiet)
				session_errorf(s, "%s states no maximum takeoff mass: "
				    "'operations max_takeoff_mass_kg KG' states one, or ask "
				    "for 'design' or a mass in kg", d->name);
			return false;
		}
		return true;
	}
	if (strcmp(asked, "design") == 0) {
		mass_load_to(a, 0.0);
		return true;
	}
	kg = strtod(asked, &end);
	if (end == asked || *end != '\0' || !isfinite(kg) || kg <= 0.0 ||
	    kg > design_operation_info(DESIGN_OP_MAX_MASS)->max) {
		if (!quiet)
			session_errorf(s, "the mass is design, max or a mass in kg above "
			    "0, not '%s'", asked);
		return false;
	}
	if (mass_load_to(a, kg) <= 0.0) {
		struct mass_props parts;
		if (mass_properties(a, &parts) == PHYS_OK &&
		    parts.mass_kg > kg + 0.05) {
			char have[64];
			a->load = was;   /* only the load moved: the mass as it was */
			if (quiet)
				return false;
			report_format_in(s, parts.mass_kg, Q_MASS, have, sizeof have);
			session_errorf(s, "a mass of %g kg: its parts alone weigh %s; "
			    "take payload or fuel out to fly it lighter", kg, have);
			return false;
		}
	}
	return true;
}

bool cmd_load_asked_mass(struct session *s, const struct cmd_call *c,
    const struct design *d, struct airplane_def *a)
{
	const char *asked = cmd_text(c, "mass");

	if (asked != NULL)
		return cmd_load_mass(s, d, a, asked, false);
	cmd_conditions_airplane(s, d, a);
	return true;
}

void cmd_conditions_airplane(struct session *s, const struct design *d,
    struct airplane_def *a)
{
	/* Another design than the one the mass was asked for may not take it
	 * (its parts heavier): then its own, as the header says. */
	cmd_load_mass(s, d, a, session_conditions(s)->mass, true);
}

bool cmd_figures_at(struct session *s, const struct cmd_call *c,
    const struct design *d, const enum req_figure *f, int n, double *out,
    struct perf_conditions *pc)
{
	static struct perf_figures figs;
	const struct clmax_table *t = session_clmax(s, NULL);
	struct airplane_def a;
	char err[256];
	bool found, asked = true;

	if (d != NULL)
		cmd_conditions_for(s, d, pc);
	found = d != NULL && t != NULL && design_to_airplane(d, &a, NULL, err,
	    sizeof err);
	if (found && c != NULL)
		asked = cmd_load_asked_mass(s, c, d, &a) &&
		    cmd_conditions_of_call(s, c, d, pc);
	else if (found)
		cmd_conditions_airplane(s, d, &a);
	found = found && asked && perf_figures(&a, t, pc, &figs) == PHYS_OK;
	for (int i = 0; i < n; i++)
		out[i] = found ? mission_figure_value(f[i], &figs, &a) : NAN;
	return asked;
}

void cmd_slug_of(const char *name, char *out, size_t size)
{
	size_t n = 0;

	for (const char *p = name; *p != '\0' && n + 1 < size; p++) {
		char ch = *p;
		if (ch >= 'A' && ch <= 'Z')
			ch = (char)(ch - 'A' + 'a');
		if ((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9'))
			out[n++] = ch;
		else if (n > 0 && out[n - 1] != '-')
			out[n++] = '-';
	}
	while (n > 0 && out[n - 1] == '-')
		n--;
	out[n] = '\0';
}

void cmd_figures_now(struct session *s, const struct design *d,
    const enum req_figure *f, int n, double *out)
{
	struct perf_conditions pc;

	cmd_figures_at(s, NULL, d, f, n, out, &pc);
}

double cmd_figure_now(struct session *s, const struct design *d,
    enum req_figure f)
{
	double v;

	cmd_figures_now(s, d, &f, 1, &v);
	return v;
}

/* Words for the mass the figures are at: "1157 kg (its maximum takeoff
 * mass)", "978 kg (as loaded)", with any excess over the maximum. */
void cmd_mass_words(struct session *s, const struct design *d,
    const struct airplane_def *a, double mass_kg, char *buf, size_t size)
{
	double max = design_max_takeoff_mass(d);
	char at[64], limit[64];

	report_format_in(s, mass_kg, Q_MASS, at, sizeof at);
	report_format_in(s, max, Q_MASS, limit, sizeof limit);
	if (a->load.mass_kg > 0.0)
		snprintf(buf, size, "%s (%s)", at, fabs(mass_kg - max) < 0.05 ?
		    "its maximum takeoff mass" : "loaded to it");
	else if (max > 0.0 && mass_kg > max + 0.05)
		snprintf(buf, size, "%s (as loaded: over its maximum takeoff mass "
		    "of %s)", at, limit);
	else
		snprintf(buf, size, "%s (as loaded)", at);
}

/* The static margin with every tank empty, or NAN without fuel. */
static double margin_empty(const struct airplane_def *a)
{
	double sm;

	return stab_margin_dry(a, &sm) == PHYS_OK ? sm : NAN;
}

static void report_mass(struct report *r, const struct perf_figures *f,
    double load_kg, double empty_margin)
{
	report_group(r, NULL, "Mass and balance");
	report_value(r, "mass_kg", "mass", f->mass_kg, Q_MASS);
	if (load_kg > 0.0)
		report_value(r, "load_kg", "load to that mass",
		    load_kg, Q_MASS);
	report_value(r, "fuel_kg", "fuel", f->fuel_kg, Q_MASS);
	report_value(r, "cg_x_m", "centre of mass, aft of the datum", f->cg_m[0],
	    Q_LENGTH);
	report_value(r, "neutral_point_x_m", "neutral point, aft of the datum",
	    f->neutral_point_m, Q_LENGTH);
	report_value(r, "neutral_point_surfaces_x_m",
	    "neutral point, surfaces alone",
	    f->stability.x_np_surfaces_m, Q_LENGTH);
	report_value(r, "cm_alpha_per_rad", "pitching moment slope",
	    f->stability.cm_alpha_per_rad, Q_SLOPE);
	report_value(r, "downwash_gradient", "downwash gradient at the tail",
	    f->stability.downwash_gradient, Q_COEFF);
	report_value(r, "static_margin", "static margin", f->static_margin,
	    Q_MARGIN);
	if (isfinite(empty_margin))
		report_value(r, "static_margin_empty", "static margin, tanks empty",
		    empty_margin, Q_MARGIN);
	report_value(r, "mac_m", "mean aerodynamic chord", f->mac_m, Q_LENGTH);
}

/* A figure of group g: its value, or why it cannot be found. */
static void figure(struct report *r, const struct perf_figures *f,
    enum perf_figure g, const char *key, const char *label, double si,
    enum qty q)
{
	if (perf_found(f, g))
		report_value(r, key, label, si, q);
	else
		report_missing(r, key, label, f->missing[g]);
}

static void report_wing(struct report *r, const struct perf_figures *f,
    const struct perf_conditions *c, enum flap_kind flaps)
{
	report_group(r, NULL, "The wing");
	report_value(r, "wing_area_m2", "area", f->wing_area_m2, Q_AREA);
	report_value(r, "span_m", "span", f->span_m, Q_LENGTH);
	report_value(r, "aspect_ratio", "aspect ratio", f->aspect_ratio, Q_RATIO);
	report_value(r, "taper", "taper ratio", f->taper, Q_COEFF);
	report_value(r, "sweep_rad", "quarter-chord sweep", f->sweep_qc_rad,
	    Q_ANGLE);
	report_value(r, "wing_loading_n_m2", "wing loading",
	    f->wing_loading_npm2, Q_WING_LOADING);
	figure(r, f, PERF_FIG_LIFT_SLOPE, "cl_alpha_per_rad",
	    "lift slope, whole airplane", f->cl_alpha_per_rad, Q_SLOPE);
	figure(r, f, PERF_FIG_STALL, "cl_max_clean",
	    "maximum lift coefficient, flaps up", f->cl_max_clean, Q_COEFF);
	if (flaps != FLAP_NONE) {
		report_value(r, "landing_flaps_rad", "landing flaps",
		    lift_flap_deflection_rad(flaps, c->landing_flap_setting),
		    Q_ANGLE);
		report_value(r, "takeoff_flaps_rad", "takeoff flaps",
		    lift_flap_deflection_rad(flaps, c->takeoff_flap_setting),
		    Q_ANGLE);
		figure(r, f, PERF_FIG_STALL_FLAPS, "cl_max_flaps",
		    "maximum lift coefficient, landing flaps", f->cl_max_flaps,
		    Q_COEFF);
	}
	if (perf_found(f, PERF_FIG_STALL)) {
		report_string(r, "cl_max_limited_by", "maximum lift, flaps up, set by",
		    f->cl_max_trim_limited ? "trim" : "stall");
		report_value(r, "cl_max_wing", "maximum lift coefficient of the wing",
		    f->stall_onset.cl_max, Q_COEFF);
	}
	report_string(r, "stall_starts_at", "stall starts at the",
	    f->stall_onset.where);
	report_value(r, "stall_starts_span_fraction", "stall starts, share of half-span",
	    f->stall_onset.eta, Q_FRACTION);
	figure(r, f, PERF_FIG_STALL, "stall_reynolds",
	    "Reynolds number at the stall speed", f->stall_reynolds, Q_NUMBER);
}

static void report_speeds(struct report *r, const struct perf_figures *f,
    bool glider, bool flaps)
{
	report_group(r, NULL, "Speeds and climb");
	figure(r, f, PERF_FIG_STALL, "stall_speed_m_s", "stall speed, flaps up",
	    f->stall_speed_mps, Q_SPEED);
	if (flaps)
		figure(r, f, PERF_FIG_STALL_FLAPS, "stall_speed_flaps_m_s",
		    "stall speed, landing flaps", f->stall_speed_flaps_mps,
		    Q_SPEED);
	figure(r, f, PERF_FIG_BEST_LD, "best_ld", "best lift-to-drag ratio",
	    f->best_ld, Q_RATIO);
	figure(r, f, PERF_FIG_BEST_LD, "best_ld_speed_m_s",
	    "best lift-to-drag speed", f->best_ld_speed_mps, Q_SPEED);
	if (!glider)
		figure(r, f, PERF_FIG_MAX_SPEED, "max_level_speed_m_s",
		    "top speed in level flight", f->max_speed_mps, Q_SPEED);
	if (!glider && perf_found(f, PERF_FIG_MAX_SPEED))
		report_string(r, "max_speed_limited_by", "top speed set by",
		    f->max_speed_at_vmo ? "the maximum operating speed (VMO), "
		    "not the thrust" : "the thrust");
	if (!glider) {
		figure(r, f, PERF_FIG_CLIMB, "max_climb_rate_m_s",
		    "best rate of climb", f->best_climb_mps, Q_CLIMB);
		figure(r, f, PERF_FIG_CLIMB, "best_climb_speed_m_s",
		    "best climb speed", f->best_climb_speed_mps, Q_SPEED);
	} else {
		/* Without an engine the best "climb" is the least sink. */
		figure(r, f, PERF_FIG_CLIMB, "min_sink_rate_m_s", "least sink rate",
		    -f->best_climb_mps, Q_CLIMB);
		figure(r, f, PERF_FIG_CLIMB, "min_sink_speed_m_s",
		    "least sink speed", f->best_climb_speed_mps, Q_SPEED);
	}
	figure(r, f, PERF_FIG_LANDING, "landing_distance_m",
	    "landing from 15 m (50 ft)", f->landing.distance_m,
	    Q_GROUND);
	figure(r, f, PERF_FIG_LANDING, "landing_ground_roll_m",
	    "landing ground roll", f->landing.roll_m, Q_GROUND);
	figure(r, f, PERF_FIG_LANDING, "touchdown_speed_m_s", "touchdown speed",
	    f->landing.touchdown_mps, Q_SPEED);
	if (isfinite(f->crosswind_mps)) {
		report_value(r, "crosswind_max_m_s", "largest crosswind",
		    f->crosswind_mps, Q_SPEED);
		report_string(r, "crosswind_limited_by", "crosswind set by",
		    f->crosswind_limit == CROSSWIND_BY_RUDDER ?
		    "the rudder at its stop" : f->crosswind_limit ==
		    CROSSWIND_BY_AILERONS ? "the ailerons at their stop" :
		    "the model's 20 degrees of sideslip");
	} else
		report_unknown(r, "crosswind_max_m_s", "largest crosswind",
		    "it needs the derivatives at cruise and the stall "
		    "speed with flaps, and a rudder and ailerons to hold it");
	if (glider)
		return;
	figure(r, f, PERF_FIG_TAKEOFF, "takeoff_ground_roll_m",
	    "takeoff ground roll", f->takeoff_roll_m, Q_GROUND);
	figure(r, f, PERF_FIG_TAKEOFF, "takeoff_speed_m_s", "lift-off speed",
	    f->takeoff_speed_mps, Q_SPEED);
	figure(r, f, PERF_FIG_TAKEOFF_DISTANCE, "takeoff_distance_m",
	    "takeoff to 15 m (50 ft)", f->takeoff_distance_m, Q_GROUND);
	if (!glider) {
		figure(r, f, PERF_FIG_CEILING, "service_ceiling_m",
		    "service ceiling", f->service_ceiling_m,
		    Q_ALTITUDE);
		figure(r, f, PERF_FIG_ABSOLUTE_CEILING, "absolute_ceiling_m",
		    "absolute ceiling", f->absolute_ceiling_m, Q_ALTITUDE);
	}
	if (f->power_to_weight_wpkg > 0.0)
		report_value(r, "power_to_weight_w_kg", "power to weight",
		    f->power_to_weight_wpkg, Q_POWER_LOADING);
	if (f->thrust_to_weight > 0.0)
		report_value(r, "thrust_to_weight", "thrust to weight",
		    f->thrust_to_weight, Q_COEFF);
}

static void report_cruise(struct report *r, const struct perf_figures *f,
    const struct perf_conditions *c, bool glider)
{
	report_group(r, NULL, "Cruise");
	report_value(r, "cruise_altitude_m", "altitude", c->cruise_altitude_m,
	    Q_ALTITUDE);
	report_value(r, "cruise_speed_m_s", "true airspeed", f->cruise_speed_mps,
	    Q_SPEED);
	figure(r, f, PERF_FIG_CRUISE, "cruise_cl", "lift coefficient",
	    f->cruise_cl, Q_COEFF);
	report_value(r, "cruise_mach", "Mach number", f->cruise_mach, Q_MACH);
	figure(r, f, PERF_FIG_CRITICAL_MACH, "critical_mach",
	    "critical Mach number", f->critical_mach, Q_MACH);
	report_value(r, "cruise_reynolds", "Reynolds number of the wing",
	    f->cruise_reynolds, Q_NUMBER);
	figure(r, f, PERF_FIG_CRUISE_CF, "cruise_wing_cf",
	    "skin-friction coefficient of the wing", f->cruise_wing_cf,
	    Q_DRAG_COEFF);
	figure(r, f, PERF_FIG_CRUISE, "cd0", "zero-lift drag coefficient",
	    f->drag.parasite, Q_DRAG_COEFF);
	figure(r, f, PERF_FIG_CRUISE, "span_efficiency",
	    "span efficiency of the wing", f->span_efficiency, Q_COEFF);
	figure(r, f, PERF_FIG_CRUISE, "oswald_e", "Oswald factor",
	    f->drag.oswald, Q_COEFF);
	if (glider)
		return;       /* it glides as far as its height takes it */
	figure(r, f, PERF_FIG_RANGE, "range_m", "range", f->range_m, Q_DISTANCE);
	figure(r, f, PERF_FIG_RANGE_RESERVE, "range_reserve_m",
	    "range with reserves", f->range_reserve_m, Q_DISTANCE);
	if (perf_found(f, PERF_FIG_RANGE_RESERVE))   /* one word on why not */
		figure(r, f, PERF_FIG_RANGE_RESERVE, "reserve_fuel_kg",
		    "reserve fuel", f->reserve_fuel_kg, Q_MASS);
	figure(r, f, PERF_FIG_ENDURANCE, "endurance_s", "endurance",
	    f->endurance_s, Q_DURATION);
	figure(r, f, PERF_FIG_ENDURANCE, "endurance_speed_m_s",
	    "endurance speed", f->endurance_speed_mps, Q_SPEED);
	figure(r, f, PERF_FIG_ENDURANCE, "min_power_speed_m_s",
	    "least-power speed", f->min_power_speed_mps, Q_SPEED);
}

/* The drag at the cruise point, part by part. */
static void report_drag(struct report *r, const struct design *d,
    const struct design_map *map, const struct airplane_def *a,
    const struct perf_figures *f)
{
	static const char *const keys[] = { "cd", "share" };
	static const char *const labels[] = { "C_D", "share" };
	static const enum qty q[] = { Q_DRAG_COEFF, Q_FRACTION };
	const struct aero_drag *dr = &f->drag;
	double total = dr->total > 0.0 ? dr->total : 1.0, fixed = 0.0;
	char name[DESIGN_ID_SIZE + 32];

	if (!perf_found(f, PERF_FIG_CRUISE)) {
		report_group(r, NULL, "Drag at cruise");
		report_missing(r, "drag_breakdown", "by part", f->missing[PERF_FIG_CRUISE]);
		return;
	}
	report_table(r, "drag_breakdown", "Drag at cruise, by part", "part",
	    "part", 2, keys, labels, q);
	for (int i = 0; i < a->n_surfaces; i++)
		report_row(r, d->parts[map->surface_part[i]].id,
		    (const double[]){ dr->surfaces[i], dr->surfaces[i] / total });
	for (int i = 0; i < a->n_bodies; i++)
		report_row(r, d->parts[map->body_part[i]].id,
		    (const double[]){ dr->bodies[i], dr->bodies[i] / total });
	/* The physics sums the drag areas; each part's share is its own. */
	for (int i = 0; i < a->n_drag_areas; i++)
		if (!a->drag_areas[i].retractable)
			fixed += a->drag_areas[i].area_m2;
	for (int i = 0; i < a->n_drag_areas; i++) {
		double cd = a->drag_areas[i].retractable ? 0.0 :
		    dr->drag_areas * a->drag_areas[i].area_m2 / fmax(fixed, 1e-12);
		snprintf(name, sizeof name, "%s (drag area)",
		    d->parts[map->drag_area_part[i]].id);
		report_row(r, name, (const double[]){ cd, cd / total });
	}
	report_row(r, "leaks and interference", (const double[]){
	    dr->excrescence, dr->excrescence / total });
	if (dr->profile_lift != 0.0)
		report_row(r, "profile drag of lift", (const double[]){
		    dr->profile_lift, dr->profile_lift / total });
	report_row(r, "induced", (const double[]){ dr->induced,
	    dr->induced / total });
	if (dr->wave > 0.0)
		report_row(r, "wave", (const double[]){ dr->wave, dr->wave / total });
	report_row(r, "total", (const double[]){ dr->total, 1.0 });
}

static void report_polar(struct report *r, const struct airplane_def *a,
    const struct clmax_table *t, const struct perf_conditions *c,
    const struct perf_figures *f)
{
	static const char *const keys[] = { "speed_m_s", "cl", "cd", "ld" };
	static const char *const labels[] = { "speed", "C_L", "C_D", "L/D" };
	static const enum qty q[] = { Q_SPEED, Q_COEFF, Q_DRAG_COEFF, Q_RATIO };
	static struct perf_point pts[POLAR_POINTS];
	struct aero_model m;
	double lo = f->best_ld_speed_mps * 0.55, hi;

	hi = fmax(f->max_speed_mps, 2.0 * f->best_ld_speed_mps);
	if (!perf_found(f, PERF_FIG_BEST_LD) || !(lo > 0.0) || aero_build(a, t, &m) != PHYS_OK ||
	    perf_curve(&m, a, c, c->cruise_altitude_m, lo, hi, POLAR_POINTS,
	    pts) != PHYS_OK)
		return;
	report_table(r, "polar", "Drag polar, trimmed level at the cruise "
	    "altitude", NULL, NULL, 4, keys, labels, q);
	for (int i = 0; i < POLAR_POINTS; i++)
		if (pts[i].trimmed)
			report_row(r, NULL, (const double[]){ pts[i].airspeed_mps,
			    pts[i].cl, pts[i].cd, pts[i].lift_to_drag });
}

/* Below this the sections' maximum lift falls away in the table (XFOIL's
 * NACA 23012: 1.38 at 200 000, 1.28 at 100 000, 0.86 at 50 000). */
#define LOW_REYNOLDS 120000.0

/* A wing section without polars: the whole wing's profile drag is then
 * the build-up's, a flat plate with its transition at a Reynolds number
 * of 500,000 (at the leading edge when rough); said once. */
static void warn_no_polars(struct report *r, const struct airplane_def *a)
{
	const char *why;
	const struct naca_section *sec = polars_missing_on(
	    &a->surfaces[airplane_main_wing(a)], &why);

	if (sec != NULL)
		report_warning(r, "the wing's NACA %s has no polars (%s): the "
		    "wing's profile drag comes from the build-up, a flat plate with "
		    "a fixed transition (at a Reynolds number of 500,000 clean, at "
		    "the leading edge rough), and has no drag bucket ('why "
		    "profile_drag')", sec->code, why);
}

static void warn(struct report *r, const struct design *d,
    const struct airplane_def *a, const struct perf_figures *f,
    double empty_margin)
{
	double gap = f->cg_m[0] - f->neutral_point_m;

	if (f->static_margin >= 0.0 && isfinite(empty_margin) &&
	    empty_margin < 0.0)
		report_warning(r, "stable as loaded, but as the tanks empty the "
		    "centre of mass moves aft past the neutral point: with them "
		    "dry the static margin is %.1f %% of the MAC (put the tanks near "
		    "the centre of mass, so burning them does not move it)",
		    100.0 * empty_margin);

	warn_no_polars(r, a);
	if (design_max_takeoff_mass(d) > 0.0 &&
	    f->mass_kg > design_max_takeoff_mass(d) + 0.05)
		report_warning(r, "at %.1f kg it is %.1f kg over its maximum takeoff "
		    "mass of %.1f kg: its structure and its certificate are for no "
		    "more (take payload or fuel out, or state the mass it is built "
		    "for: 'operations max_takeoff_mass_kg KG')", f->mass_kg,
		    f->mass_kg - design_max_takeoff_mass(d),
		    design_max_takeoff_mass(d));
	if (lattice_aileron_span_share(a) < LATTICE_AILERON_SPAN_MIN)
		report_warning(r, "the flaps run out to the outer panel's tip: the "
		    "ailerons, outboard of them, keep %.0f %% of the half-span, "
		    "too little to roll it (shorten the outer flap: "
		    "'set wing flap_span_fraction 0.6 --panel %d')",
		    100.0 * lattice_aileron_span_share(a),
		    a->surfaces[airplane_main_wing(a)].n_panels[SIDE_RIGHT]);
	if (!f->trimmable) {
		char why[256];
		report_missing_text(f->why_untrimmable, why, sizeof why);
		if (f->why_untrimmable == PERF_NO_POSITIVE_LIFT)
			report_warning(r, "it cannot be trimmed to fly: %s, as the "
			    "centre of mass is %.2f m %s the neutral point; no flight "
			    "figure exists", why, fabs(gap), gap > 0.0 ? "behind" :
			    "ahead of");
		else if (f->why_untrimmable == PERF_STALL_PAST_MACH)
			report_warning(r, "it cannot be trimmed to fly: %s; no flight "
			    "figure exists", why);
		else
			report_warning(r, "it cannot be trimmed to fly: %s; the centre "
			    "of mass is %.2f m %s the neutral point, and no flight figure "
			    "exists", why, fabs(gap), gap > 0.0 ? "behind" : "ahead of");
		return;
	}
	if (f->missing[PERF_FIG_STALL_FLAPS] == PERF_NO_POSITIVE_LIFT)
		report_warning(r, "with the flaps down it cannot be trimmed: the "
		    "elevator cannot balance their extra lift");
	else if (!perf_found(f, PERF_FIG_STALL_FLAPS)) {
		char why[256];
		report_missing_text(f->missing[PERF_FIG_STALL_FLAPS], why,
		    sizeof why);
		report_warning(r, "with the flaps down it cannot be trimmed: %s",
		    why);
	}
	if (f->static_margin < 0.0)
		report_warning(r, "the centre of mass is %.2f m behind the neutral "
		    "point: the airplane is unstable in pitch (move weight forward, "
		    "or the wing aft, or enlarge the tail)", gap);
	else if (f->static_margin < 0.05)
		report_warning(r, "the static margin is only %.1f %% of the MAC: "
		    "stable, but twitchy and hard to trim", 100.0 *
		    f->static_margin);
	else if (f->static_margin > 0.35)
		report_warning(r, "the static margin is %.0f %% of the MAC: so "
		    "nose-heavy that the tail may not raise the nose to take off "
		    "or flare", 100.0 * f->static_margin);
	if (a->n_engines == 0)
		report_warning(r, "no engine: it can only glide");
	else if (!perf_found(f, PERF_FIG_TAKEOFF)) {
		char why[256];
		report_missing_text(f->missing[PERF_FIG_TAKEOFF], why, sizeof why);
		report_warning(r, "%s", why);
	}
	if (a->n_engines > 0 && f->best_climb_mps <= 0.0)
		report_warning(r, "it cannot climb at the field: not enough power "
		    "for its weight and drag");
	if (a->n_engines > 0 && f->fuel_kg <= 0.0 && a->n_batteries == 0)
		report_warning(r, "the tanks are empty");
	if (strcmp(f->stall_onset.where, "tip") == 0)
		report_warning(r, "the wing stalls first near its tips: a stall "
		    "will drop a wing (add washout, or less taper)");
	if (perf_found(f, PERF_FIG_CRUISE) &&
	    f->derivatives.cn_beta <= -CN_BETA_NEUTRAL)
		report_warning(r, "it is directionally unstable: C_n_beta is %.4f "
		    "per radian, so a sideslip grows instead of the nose turning "
		    "into the wind (add a fin, or a bigger one further aft)",
		    f->derivatives.cn_beta);
	else if (perf_found(f, PERF_FIG_CRUISE) &&
	    f->derivatives.cn_beta < CN_BETA_NEUTRAL)
		report_warning(r, "it is directionally neutral: C_n_beta is about "
		    "0 (under %.4f either way), so nothing turns the nose into the "
		    "wind and a sideslip stays (add a fin, or a bigger one further "
		    "aft)", CN_BETA_NEUTRAL);
	if (perf_found(f, PERF_FIG_STALL) && f->cl_max_trim_limited)
		report_warning(r, "C_L,max %.2f is limited by trim: the tail "
		    "cannot hold the nose up at more, with the elevator at its stop "
		    "(the wing could give %.2f; the centre of mass is %.2f m %s the "
		    "neutral point)", f->cl_max_clean, f->stall_onset.cl_max,
		    fabs(gap), gap > 0.0 ? "behind" : "ahead of");
	if (perf_found(f, PERF_FIG_STALL) && f->stall_reynolds < LOW_REYNOLDS) {
		char re[32];
		report_format(r, f->stall_reynolds, Q_NUMBER, re, sizeof re);
		report_warning(r, "near the stall the wing is at a Reynolds number "
		    "of only %s: its boundary layer is thick and easily "
		    "separated, so the section gives less lift than on a big "
		    "wing, and more friction (a longer chord, or a section with "
		    "more camber, helps)", re);
	}
	if (perf_found(f, PERF_FIG_CRITICAL_MACH) &&
	    f->cruise_mach > f->critical_mach)
		report_warning(r, "the cruise Mach number %.2f is past the critical "
		    "%.2f: wave drag is building", f->cruise_mach, f->critical_mach);
	(void)d;
}

/* The wing's spanload from the lattice, strip by strip from the left tip
 * to the right: the local c_l at the cruise's wing C_L and where the stall
 * starts, and each strip's limit at the stall speed's Reynolds number. */
static void report_spanload(struct report *r, const struct airplane_def *a,
    const struct clmax_table *t, const struct perf_figures *f)
{
	static const char *const keys[] = { "y_m", "chord_m", "cl", "cl_stall",
		"cl_max" };
	static const char *const labels[] = { "y", "chord", "c_l at cruise",
		"at the stall", "c_l,max" };
	static const enum qty q[] = { Q_LENGTH, Q_LENGTH, Q_COEFF, Q_COEFF,
		Q_COEFF };
	const struct airplane_lattice *l = &a->lattice;
	double limits[AIRPLANE_SPAN_STRIPS_MAX];
	struct aero_model m;

	if (!perf_found(f, PERF_FIG_CRUISE) || !perf_found(f, PERF_FIG_STALL) ||
	    aero_build(a, t, &m) != PHYS_OK ||
	    aero_strip_limits(&m, f->stall_reynolds / f->mac_m, 0.0, limits) !=
	    PHYS_OK)
		return;
	report_table(r, "spanload", "Spanload of the wing, left tip to right "
	    "tip (the vortex lattice's): local c_l at the cruise, where the "
	    "stall starts, and each strip's c_l,max", NULL, NULL, 5, keys,
	    labels, q);
	for (int i = 0; i < l->n_strips; i++) {
		const struct airplane_lattice_strip *s = &l->strips[i];
		report_row(r, NULL, (const double[]){ s->y_m, s->chord_m,
		    s->cl_basic + s->cl_per_cl * f->cruise_cl_wing,
		    s->cl_basic + s->cl_per_cl * f->stall_onset.cl, limits[i] });
	}
}

/* The stability derivatives at the cruise trim, about the centre of mass,
 * in stability axes: per radian of sideslip, per unit of p b/2V, q c/2V
 * and r b/2V. */
static void report_derivatives(struct report *r, const struct perf_figures *f)
{
	size_t n;
	const struct derivative_row *rows = derivative_rows(&n);

	report_group(r, NULL, "Stability derivatives (at the cruise, about the "
	    "centre of mass, stability axes; per radian of sideslip and per "
	    "p b/2V, q c/2V, r b/2V)");
	if (!perf_found(f, PERF_FIG_CRUISE)) {
		report_missing(r, rows[0].key, "derivatives",
		    f->missing[PERF_FIG_CRUISE]);
		return;
	}
	for (size_t i = 0; i < n; i++) {
		report_value(r, rows[i].key, rows[i].label,
		    derivative_value(&rows[i], f), Q_DERIV);
		if (rows[i].at == offsetof(struct lattice_stability, cn_beta))
			report_value(r, "yaw_moment_beta_bodies_per_rad", "of which "
			    "the bodies' (Munk's, Raymer's factor)", f->cn_beta_bodies,
			    Q_DERIV);
		if (rows[i].at == offsetof(struct lattice_stability, cy_beta))
			report_value(r, "side_force_beta_bodies_per_rad", "of which "
			    "the bodies' (DATCOM)", f->cy_beta_bodies, Q_DERIV);
		if (rows[i].at == offsetof(struct lattice_stability, cl_beta))
			report_value(r, "roll_moment_beta_bodies_per_rad", "of which "
			    "the wing's height on the body", f->cl_beta_bodies,
			    Q_DERIV);
	}
}

/* A mode's figure, or why the mode does not exist at this trim. */
static void mode_value(struct report *r, bool found, const char *key,
    const char *label, double si, enum qty q, const char *why)
{
	if (found)
		report_value(r, key, label, si, q);
	else
		report_unknown(r, key, label, why);
}

/* How many cycles an oscillation of damping ratio zeta takes to halve
 * (or, below 0, to double). */
static double cycles_to_half(double zeta)
{
	return M_LN2 * sqrt(fmax(1.0 - zeta * zeta, 1e-12)) /
	    (2.0 * M_PI * fabs(zeta));
}

/* What an oscillation of damping ratio zeta does to a pilot's hands,
 * into buf. */
static void swing_words(char *buf, size_t size, const char *what,
    double period_s, double zeta)
{
	if (zeta >= 0.5)
		snprintf(buf, size, "%s settles at once, with hardly a swing past",
		    what);
	else if (zeta > 0.0)
		snprintf(buf, size, "%s swings every %.1f s, each swing half the "
		    "last after %.1f of them", what, period_s, cycles_to_half(zeta));
	else
		snprintf(buf, size, "%s swings every %.1f s and grows, doubling "
		    "in %.1f swings: it must be flown", what, period_s,
		    cycles_to_half(zeta));
}

/* The dynamic modes at the cruise trim, stick fixed, in numbers and in
 * what a pilot feels of each. */
static void report_modes(struct report *r, const struct perf_figures *f)
{
	const struct modes *m = &f->modes;
	char feel[256], speed[48], heading[160];

	report_format(r, f->cruise_speed_mps, Q_SPEED, speed, sizeof speed);
	snprintf(heading, sizeof heading, "Dynamic modes (trimmed level at the "
	    "cruise, %s, stick fixed and hands off)", speed);
	report_group(r, NULL, heading);
	if (!perf_found(f, PERF_FIG_MODES)) {
		report_missing(r, "short_period_frequency_rad_s", "modes",
		    f->missing[PERF_FIG_MODES]);
		return;
	}
	mode_value(r, m->short_period, "short_period_frequency_rad_s",
	    "short period, natural frequency", m->short_period_frequency_rad_s,
	    Q_FREQ, m->why_no_short_period);
	mode_value(r, m->short_period, "short_period_damping",
	    "short period, damping ratio", m->short_period_damping, Q_COEFF,
	    m->why_no_short_period);
	if (m->short_period) {
		swing_words(feel, sizeof feel, "after a gust the nose",
		    2.0 * M_PI / (m->short_period_frequency_rad_s *
		    sqrt(fmax(1.0 - m->short_period_damping *
		    m->short_period_damping, 1e-12))), m->short_period_damping);
		report_string(r, "short_period_feel", "short period, felt", feel);
	}
	mode_value(r, m->phugoid, "phugoid_period_s", "phugoid, period",
	    m->phugoid_period_s, Q_TIME, m->why_no_phugoid);
	mode_value(r, m->phugoid, "phugoid_damping", "phugoid, damping ratio",
	    m->phugoid_damping, Q_COEFF, m->why_no_phugoid);
	if (m->phugoid) {
		swing_words(feel, sizeof feel, "left alone after a change of "
		    "speed, the airplane trades height for speed and back: it",
		    m->phugoid_period_s, m->phugoid_damping);
		report_string(r, "phugoid_feel", "phugoid, felt", feel);
	}
	mode_value(r, m->roll, "roll_time_constant_s", "roll subsidence, time "
	    "constant", m->roll_time_constant_s, Q_TIME, m->why_no_roll);
	if (m->roll) {
		snprintf(feel, sizeof feel, "%s", m->roll_time_constant_s > 1.4 ?
		    "the roll rate lags the ailerons: sluggish" :
		    "the roll rate follows the ailerons at once");
		report_string(r, "roll_feel", "roll, felt", feel);
	}
	mode_value(r, m->spiral, "spiral_rate_per_s", "spiral, its rate (above "
	    "0 a bank grows, below 0 it dies away)", m->spiral_root_per_s,
	    Q_NUMBER, m->why_no_spiral);
	mode_value(r, m->spiral && m->spiral_root_per_s < 0.0,
	    "spiral_time_to_half_s", "spiral, time to half",
	    m->spiral_time_to_half_s, Q_TIME, m->spiral ?
	    "the spiral does not die away at this trim" : m->why_no_spiral);
	mode_value(r, m->spiral && m->spiral_root_per_s > 0.0,
	    "spiral_time_to_double_s", "spiral, time to double",
	    m->spiral_time_to_double_s, Q_TIME, m->spiral ?
	    "the spiral does not grow at this trim" : m->why_no_spiral);
	if (m->spiral) {
		if (m->spiral_root_per_s < 0.0)
			snprintf(feel, sizeof feel, "a bank left alone dies away, "
			    "halving in %.1f s: the wings come level by themselves",
			    m->spiral_time_to_half_s);
		else if (m->spiral_root_per_s > 0.0)
			snprintf(feel, sizeof feel, "a bank left alone grows, "
			    "doubling in %.1f s: it tightens into a spiral dive unless "
			    "flown", m->spiral_time_to_double_s);
		else
			snprintf(feel, sizeof feel, "a bank left alone stays");
		report_string(r, "spiral_feel", "spiral, felt", feel);
	}
	mode_value(r, m->dutch_roll, "dutch_roll_period_s", "dutch roll, period",
	    m->dutch_roll_period_s, Q_TIME, m->why_no_dutch_roll);
	mode_value(r, m->dutch_roll, "dutch_roll_damping",
	    "dutch roll, damping ratio", m->dutch_roll_damping, Q_COEFF,
	    m->why_no_dutch_roll);
	if (m->dutch_roll) {
		swing_words(feel, sizeof feel, "after a gust from the side the "
		    "nose wags and the wings rock together: it",
		    m->dutch_roll_period_s, m->dutch_roll_damping);
		report_string(r, "dutch_roll_feel", "dutch roll, felt", feel);
	}
}

/* The groups of figures, for `figures GROUP`. */
enum {
	FIG_MASS = 1u << 0, FIG_WING = 1u << 1, FIG_SPEEDS = 1u << 2,
	FIG_CRUISE = 1u << 3, FIG_DRAG = 1u << 4, FIG_POLAR = 1u << 5,
	FIG_SPANLOAD = 1u << 6, FIG_STABILITY = 1u << 7, FIG_MODES = 1u << 8,
	FIG_ALL = FIG_MASS | FIG_WING | FIG_SPEEDS | FIG_CRUISE | FIG_DRAG,
	FIG_HEADLINE = 1u << 9,   /* verbosity brief: the figures that matter most */
};

/* The figures that matter most, for `verbosity brief`: a screenful read
 * in half a minute. */
static void report_headline(struct report *r, const struct airplane_def *a,
    const struct perf_figures *f)
{
	report_value(r, "mass_kg", "mass", f->mass_kg, Q_MASS);
	report_value(r, "static_margin", "static margin", f->static_margin,
	    Q_MARGIN);
	if (!f->trimmable) {
		char why[256];
		report_missing_text(f->why_untrimmable, why, sizeof why);
		report_string(r, "untrimmable", "it cannot be trimmed to fly", why);
		return;
	}
	figure(r, f, PERF_FIG_STALL, "stall_speed_m_s", "stall speed, flaps up",
	    f->stall_speed_mps, Q_SPEED);
	figure(r, f, PERF_FIG_BEST_LD, "best_ld", "best lift-to-drag ratio",
	    f->best_ld, Q_RATIO);
	if (a->n_engines > 0) {
		figure(r, f, PERF_FIG_CLIMB, "max_climb_rate_m_s", "best rate of "
		    "climb", f->best_climb_mps, Q_CLIMB);
		figure(r, f, PERF_FIG_TAKEOFF, "takeoff_ground_roll_m", "takeoff "
		    "ground roll", f->takeoff_roll_m, Q_GROUND);
	} else {
		figure(r, f, PERF_FIG_CLIMB, "min_sink_rate_m_s", "least sink rate",
		    -f->best_climb_mps, Q_CLIMB);
	}
	report_note(r, "the rest", "'figures speeds' (or mass, wing, cruise, "
	    "drag...) one group; 'verbosity normal' every figure");
}

/* The figures of the design that which names (its argument, or the open
 * one), under the conditions of opts. */
static enum cmd_status figures(struct session *s, const struct cmd_call *which,
    const struct cmd_call *c, unsigned groups)
{
	static struct design d;
	struct airplane_def a;
	struct design_map map;
	const struct clmax_table *table;
	struct perf_conditions pc;
	struct perf_figures f;
	struct report *r;
	char path[4096], title[DESIGN_NAME_SIZE + 4700], where[320];
	char mass[200];
	enum phys_status st;

	if (!design_of_call(s, which, &d, path, sizeof path) ||
	    !airplane_of(s, &d, path, &a, &map, &table) ||
	    !cmd_load_asked_mass(s, c, &d, &a))
		return CMD_ERROR;
	if (!cmd_conditions_of_call(s, c, &d, &pc))
		return CMD_ERROR;
	st = perf_figures(&a, table, &pc, &f);
	if (st != PHYS_OK) {
		session_errorf(s, "%s: the figures cannot be worked out (%s): does "
		    "it have a wing, mass and a tail?", path, phys_status_text(st));
		return CMD_ERROR;
	}
	cmd_conditions_words(s, &pc, where, sizeof where);
	cmd_mass_words(s, &d, &a, f.mass_kg, mass, sizeof mass);
	snprintf(title, sizeof title, "%s (%s), at %s, %s, its surface %s:",
	    d.name, path, mass, where, pc.rough_surface ? "rough" : "clean");
	r = report_begin(s, title);
	report_json(r, "conditions", cmd_conditions_json(&pc));
	if (groups == FIG_HEADLINE) {
		report_headline(r, &a, &f);
		return report_end(r);
	}
	report_string(r, "design", "design", d.name);
	report_string(r, "file", "file", path);
	report_string(r, "surface", "surface", pc.rough_surface ? "rough" :
	    "clean");
	report_bool(r, "trimmable", "can be trimmed to fly", f.trimmable);
	if (groups & FIG_MASS)
		report_mass(r, &f, a.load.mass_kg, margin_empty(&a));
	if (f.trimmable) {
		if (groups & FIG_WING)
			report_wing(r, &f, &pc, a.lattice.flap_kind);
		if (groups & FIG_SPEEDS)
			report_speeds(r, &f, a.n_engines == 0,
			    a.lattice.flap_kind != FLAP_NONE);
		if (groups & FIG_CRUISE)
			report_cruise(r, &f, &pc, a.n_engines == 0);
		if (groups & FIG_DRAG)
			report_drag(r, &d, &map, &a, &f);
		if ((groups & FIG_POLAR) || (groups == FIG_ALL &&
		    (cmd_given(c, "polar") || session_json(s))))
			report_polar(r, &a, table, &pc, &f);
		if ((groups & FIG_SPANLOAD) || (groups == FIG_ALL &&
		    session_json(s)))
			report_spanload(r, &a, table, &f);
		if ((groups & FIG_STABILITY) || (groups == FIG_ALL &&
		    session_json(s)))
			report_derivatives(r, &f);
		if ((groups & FIG_MODES) || (groups == FIG_ALL &&
		    session_json(s)))
			report_modes(r, &f);
	}
	warn(r, &d, &a, &f, margin_empty(&a));
	return report_end(r);
}

enum cmd_status cmd_analyze(struct session *s, const struct cmd_call *c)
{
	return figures(s, c, c, FIG_ALL);
}

static const char *const group_names[] = { "mass", "wing", "speeds",
	"cruise", "drag", "polar", "spanload", "stability", "modes" };
#define N_GROUPS ((int)(sizeof group_names / sizeof group_names[0]))

enum cmd_status cmd_figures(struct session *s, const struct cmd_call *c)
{
	struct cmd_call open = *c;

	open.argc = 1;       /* the open design, never a file */
	if (c->argc > 1) {
		for (int i = 0; i < N_GROUPS; i++)
			if (strcmp(c->argv[1], group_names[i]) == 0)
				return figures(s, &open, c, 1u << i);
		session_errorf(s, "no group of figures '%s'; the groups are mass, "
		    "wing, speeds, cruise, drag, polar, spanload, stability and "
		    "modes", c->argv[1]);
		return CMD_ERROR;
	}
	return figures(s, &open, c, session_verbosity(s) == 0 &&
	    !session_json(s) ? FIG_HEADLINE : FIG_ALL);
}

/* --- simulate -------------------------------------------------------------- */

struct sim_log {
	double liftoff_x_m, liftoff_t_s, liftoff_v_mps;
	double clear_x_m;            /* where it passed 15 m above the field */
	double max_altitude_m, max_climb_mps;
	double level_t_s;            /* reached the --alt target */
	double fuel0_kg;
};

static FILE *open_trace(struct session *s, const char *path)
{
	FILE *f = fopen(path, "w");

	if (f == NULL) {
		session_errorf(s, "%s: cannot write the trace: %s", path,
		    strerror(errno));
		return NULL;
	}
	fprintf(f, "t_s,x_m,altitude_m,airspeed_m_s,climb_m_s,pitch_deg,"
	    "alpha_deg,bank_deg,heading_deg,throttle,thrust_n,drag_n,lift_n,"
	    "load_factor,fuel_kg,on_ground,stall_warning\n");
	return f;
}

static void trace_line(FILE *f, const struct flight_sim *sim)
{
	const struct flight_state *s = &sim->s;
	const double deg = 180.0 / M_PI;

	fprintf(f, "%.2f,%.1f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.3f,%.1f,%.1f,"
	    "%.1f,%.3f,%.2f,%d,%d\n", s->t_s, s->x_m, s->altitude_m,
	    s->airspeed_mps, s->airspeed_mps * sin(s->gamma_rad),
	    s->theta_rad * deg, s->alpha_rad * deg, s->phi_rad * deg,
	    s->psi_rad * deg, sim->controls.throttle, s->thrust_n, s->drag_n,
	    s->lift_n, s->load_factor, s->fuel_kg, s->on_ground,
	    s->stall_warning);
}

/* Flies the plan until the end or the duration; fills the log. */
static void fly(struct flight_sim *sim, const struct pilot_plan *plan,
    double duration_s, FILE *trace, struct sim_log *log)
{
	double field = sim->field_elevation_m;

	log->max_altitude_m = sim->s.altitude_m;
	log->fuel0_kg = sim->s.fuel_kg;
	while (sim->s.end == FLIGHT_RUNNING && sim->s.t_s < duration_s &&
	    (sim->s.lifted_off || !sim->s.on_ground || sim->s.t_s < 120.0)) {
		const struct flight_state *s = &sim->s;
		bool was_on_ground = s->on_ground;
		pilot_fly(sim, plan);
		if (trace != NULL && sim->steps % SIM_TRACE_EVERY == 0)
			trace_line(trace, sim);
		flight_step(sim);
		if (was_on_ground && !s->on_ground && log->liftoff_t_s == 0.0 &&
		    !s->touched_down) {
			log->liftoff_x_m = s->x_m;
			log->liftoff_t_s = s->t_s;
			log->liftoff_v_mps = s->airspeed_mps;
		}
		if (log->clear_x_m == 0.0 && s->lifted_off &&
		    s->altitude_m - field >= 15.0)
			log->clear_x_m = s->x_m;
		log->max_altitude_m = fmax(log->max_altitude_m, s->altitude_m);
		if (!s->on_ground)
			log->max_climb_mps = fmax(log->max_climb_mps,
			    s->airspeed_mps * sin(s->gamma_rad));
		if (plan->level_off && log->level_t_s == 0.0 &&
		    fabs(s->altitude_m - plan->cruise_altitude_m) < 10.0)
			log->level_t_s = s->t_s;
	}
	if (trace != NULL)
		trace_line(trace, sim);
}

static void report_flight(struct session *session, struct report *r,
    const struct flight_sim *sim, const struct sim_log *log,
    const struct pilot_plan *plan, double duration_s)
{
	const struct flight_state *s = &sim->s;
	char why[320];

	if (!plan->glide) {
		report_group(r, NULL, "Takeoff");
		report_value(r, "liftoff_distance_m", "lift-off after",
		    log->liftoff_t_s > 0.0 ? log->liftoff_x_m : NAN, Q_GROUND);
		report_value(r, "liftoff_time_s", "lift-off at",
		    log->liftoff_t_s > 0.0 ? log->liftoff_t_s : NAN, Q_TIME);
		report_value(r, "liftoff_speed_m_s", "lift-off speed",
		    log->liftoff_t_s > 0.0 ? log->liftoff_v_mps : NAN, Q_SPEED);
		report_value(r, "distance_to_15m_m", "distance to 15 m (50 ft) "
		    "high", log->clear_x_m > 0.0 ? log->clear_x_m : NAN, Q_GROUND);
	}
	report_group(r, NULL, plan->glide ? "Glide" : "Climb and cruise");
	report_value(r, "max_altitude_m", "highest altitude", log->max_altitude_m,
	    Q_ALTITUDE);
	if (!plan->glide)
		report_value(r, "max_climb_rate_m_s", "best climb rate seen",
		    log->max_climb_mps, Q_CLIMB);
	if (plan->level_off)
		report_value(r, "time_to_altitude_s", "levelled off at",
		    log->level_t_s > 0.0 ? log->level_t_s : NAN, Q_TIME);
	report_value(r, "fuel_used_kg", "fuel used", log->fuel0_kg - s->fuel_kg,
	    Q_MASS);
	report_group(r, NULL, "End");
	if (s->end == FLIGHT_RUNNING)
		snprintf(why, sizeof why, s->t_s >= duration_s - 1e-9 ?
		    "flew the whole time asked for" : "did not lift off within two "
		    "minutes");
	else
		flightrun_end_reason(session, s, why, sizeof why);
	report_string(r, "end_reason", "why it ended", why);
	report_value(r, "end_time_s", "time", s->t_s, Q_TIME);
	report_value(r, "end_altitude_m", "altitude", s->altitude_m, Q_ALTITUDE);
	report_value(r, "end_airspeed_m_s", "airspeed", s->airspeed_mps, Q_SPEED);
	report_value(r, "ground_distance_m", "ground distance flown",
	    hypot(s->x_m, s->y_m), Q_DISTANCE);
	if (plan->glide && s->x_m > 0.0)
		report_value(r, "glide_ratio", "distance over height lost",
		    s->x_m / fmax(1.0, sim->field_elevation_m +
		    GLIDER_LAUNCH_HEIGHT_M - s->altitude_m), Q_RATIO);
}

enum cmd_status cmd_simulate(struct session *s, const struct cmd_call *c)
{
	static struct design d;
	static struct flight_sim sim;
	struct airplane_def a;
	struct design_map map;
	const struct clmax_table *table;
	struct flight_start start;
	struct perf_conditions pc;
	struct pilot_plan plan;
	struct sim_log log;
	struct report *r;
	enum phys_status st;
	char path[4096], title[DESIGN_NAME_SIZE + 4600], wind[160], mass[200];
	struct mass_props m0;
	const char *trace_path = cmd_text(c, "trace");
	double duration = cmd_number(c, "duration", SIM_DEFAULT_DURATION_S);
	FILE *trace = NULL;

	if (!design_of_call(s, c, &d, path, sizeof path) ||
	    !airplane_of(s, &d, path, &a, &map, &table))
		return CMD_ERROR;
	cmd_conditions_airplane(s, &d, &a);
	memset(&start, 0, sizeof start);
	memset(&plan, 0, sizeof plan);
	memset(&log, 0, sizeof log);
	/* The session's field, day and wind unless the command gives its
	 * own (its --alt is where to level off, not the cruise's); the
	 * design's takeoff flaps, up once clear (pilot_fly()), and its
	 * surface. */
	cmd_conditions_for(s, &d, &pc);
	start.field_elevation_m = cmd_number(c, "field", pc.field_elevation_m);
	start.isa_offset_k = cmd_number(c, "isa-dt", pc.isa_offset_k);
	start.wind_mps = cmd_number(c, "wind", pc.wind_mps);
	start.wind_from_rad = cmd_given(c, "wind-from") ? cmd_number(c,
	    "wind-from", 0.0) * M_PI / 180.0 : pc.wind_from_rad;
	start.flap_setting = a.n_engines > 0 ? pc.takeoff_flap_setting : 0.0;
	start.rough_surface = pc.rough_surface;
	plan.flaps_up_when_clear = true;
	plan.climb_throttle = cmd_number(c, "throttle", 100.0) / 100.0;
	plan.climb_pitch_rad = cmd_number(c, "pitch", 8.0) * M_PI / 180.0;
	plan.level_off = cmd_given(c, "alt");
	plan.cruise_altitude_m = cmd_number(c, "alt", 0.0);
	plan.glide = a.n_engines == 0;
	if (plan.glide) {
		/* A glider is launched, level, at 1.4 times its stall speed. */
		struct perf_figures f;
		pc.field_elevation_m = start.field_elevation_m;
		pc.isa_offset_k = start.isa_offset_k;
		if (perf_figures(&a, table, &pc, &f) != PHYS_OK || !f.trimmable) {
			session_errorf(s, "%s: cannot be trimmed for a glide; 'analyze' "
			    "says why", path);
			return CMD_ERROR;
		}
		start.airborne = true;
		start.altitude_m = start.field_elevation_m + GLIDER_LAUNCH_HEIGHT_M;
		start.airspeed_mps = 1.4 * f.stall_speed_mps;
	}
	if ((st = flight_init(&sim, &a, table, &start)) != PHYS_OK) {
		session_errorf(s, "%s: the simulator cannot start this airplane "
		    "(%s)", path, st == PHYS_ERR_GEAR ? phys_status_text(st) :
		    "can it be trimmed?");
		return CMD_ERROR;
	}
	if (plan.glide)
		plan.climb_pitch_rad = sim.s.theta_rad;
	if (trace_path != NULL && session_read_only(s)) {
		session_errorf(s, "this session writes no files: no --trace");
		return CMD_ERROR;
	}
	if (trace_path != NULL && (trace = open_trace(s, trace_path)) == NULL)
		return CMD_ERROR;
	fly(&sim, &plan, duration, trace, &log);
	if (trace != NULL && fclose(trace) != 0) {
		session_errorf(s, "%s: the trace was not written whole: %s",
		    trace_path, strerror(errno));
		return CMD_ERROR;
	}
	report_wind_words(s, start.wind_mps, start.wind_from_rad, wind,
	    sizeof wind);
	if (mass_properties(&a, &m0) != PHYS_OK)
		m0.mass_kg = 0.0;
	cmd_mass_words(s, &d, &a, m0.mass_kg, mass, sizeof mass);
	snprintf(title, sizeof title, "%s (%s), at %s, %s%s:", d.name, path,
	    mass, plan.glide ? "launched at 500 m above the field" :
	    "from the runway with the climb-out autopilot", wind);
	r = report_begin(s, title);
	report_string(r, "design", "design", d.name);
	report_flight(s, r, &sim, &log, &plan, duration);
	if (trace_path != NULL)
		report_string(r, "trace_file", "trace written to", trace_path);
	return report_end(r);
}
