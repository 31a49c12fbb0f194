/*
 * The live figures: see summary.h.
 */
#include "summary.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../model/design.h"
#include "../physics/perf.h"
#include "commands.h"
#include "report.h"

const char *summary_key_of(const struct summary_row *r)
{
	static const char *const keys[][2] = {
		{ "mass", "mass_kg" }, { "static margin", "static_margin" },
		{ "wing loading", "wing_loading_n_m2" },
		{ "power/weight", "power_to_weight_w_kg" },
		{ "thrust/weight", "thrust_to_weight" }, { "C_D0", "cd0" },
		{ "Oswald e", "oswald_e" }, { "stall speed", "stall_speed_m_s" },
		{ "best L/D", "best_ld" }, { "  at", "best_ld_speed_m_s" },
		{ "best climb", "max_climb_rate_m_s" }, { "range", "range_m" },
		{ "takeoff roll", "takeoff_ground_roll_m" },
		{ "wing area", "wing_area_m2" }, { "span", "span_m" },
		{ "aspect ratio", "aspect_ratio" }, { "mean chord", "mac_m" },
		{ "C_L,max", "cl_max_clean" }, { "top speed", "max_level_speed_m_s" },
		{ "C_L,max flaps", "cl_max_flaps" },
		{ "stall, flaps", "stall_speed_flaps_m_s" },
		{ "stall starts", "stall_starts_span_fraction" },
		{ "cruise Mach", "cruise_mach" },
	};

	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
		if (strcmp(r->label, keys[i][0]) == 0)
			return keys[i][1];
	return NULL;
}

static struct summary_row *add(struct session *s, struct summary_row *rows,
    int *n, const char *label, double si, enum qty q, const char *why)
{
	struct summary_row *r = &rows[*n];

	r->label = label;
	r->why = why;
	r->cue = NULL;
	r->missing[0] = '\0';
	if (isfinite(si))
		report_format_cell(s, si, q, r->value, sizeof r->value);
	else
		snprintf(r->value, sizeof r->value, "none");
	(*n)++;
	return r;
}

/* A figure of group g: its value, or "not found" and why. */
static struct summary_row *add_fig(struct session *s, struct summary_row *rows,
    int *n, const char *label, const struct perf_figures *f,
    enum perf_figure g, double si, enum qty q, const char *why)
{
	struct summary_row *r = add(s, rows, n, label, si, q, why);

	if (!perf_found(f, g)) {
		snprintf(r->value, sizeof r->value, "not found");
		report_missing_text(f->missing[g], r->missing, sizeof r->missing);
	}
	return r;
}

static const char *margin_cue(double sm)
{
	if (sm < 0.0)
		return "UNSTABLE";
	if (sm < 0.05)
		return "twitchy";
	if (sm > 0.35)
		return "nose-heavy";
	return NULL;
}

/* A wing's or tail's figures: its shape, and what it does to the stall. */
static int surface_rows(struct session *s, const struct perf_figures *f,
    struct summary_row *rows, int n, bool flaps)
{
	add(s, rows, &n, "wing area", f->wing_area_m2, Q_AREA, "wing_loading");
	add(s, rows, &n, "span", f->span_m, Q_LENGTH, "aspect_ratio");
	add(s, rows, &n, "aspect ratio", f->aspect_ratio, Q_RATIO,
	    "aspect_ratio");
	add(s, rows, &n, "mean chord", f->mac_m, Q_LENGTH, "reynolds");
	if (flaps) {
		/* What a flap's sliders move: the figures with them down. */
		add_fig(s, rows, &n, "C_L,max flaps", f, PERF_FIG_STALL,
		    f->cl_max_flaps, Q_COEFF, "stall");
		add_fig(s, rows, &n, "stall, flaps", f, PERF_FIG_STALL,
		    f->stall_speed_flaps_mps, Q_SPEED, "stall");
	} else {
		struct summary_row *r = add_fig(s, rows, &n, "C_L,max", f,
		    PERF_FIG_STALL, f->cl_max_clean, Q_COEFF, "stall");
		if (r != NULL && perf_found(f, PERF_FIG_STALL) &&
		    f->cl_max_trim_limited)
			r->cue = "TRIM-LIMITED";
		add_fig(s, rows, &n, "stall speed", f, PERF_FIG_STALL,
		    f->stall_speed_mps, Q_SPEED, "stall");
	}
	{
		struct summary_row *r = add(s, rows, &n, "stall starts", NAN,
		    Q_NUMBER, NULL);
		snprintf(r->value, sizeof r->value, "%s, %.0f %%",
		    f->stall_onset.where, 100.0 * f->stall_onset.eta);
		r->cue = strcmp(f->stall_onset.where, "tip") == 0 ? "AT THE TIPS" :
		    NULL;
	}
	add_fig(s, rows, &n, "best L/D", f, PERF_FIG_BEST_LD, f->best_ld,
	    Q_RATIO, "best_ld");
	add_fig(s, rows, &n, "Oswald e", f, PERF_FIG_CRUISE, f->drag.oswald,
	    Q_COEFF, "best_ld");
	return n;
}

/* A fuselage's figures: its drag, and what it does to speed and range. */
static int body_rows(struct session *s, const struct airplane_def *a,
    const struct perf_figures *f, struct summary_row *rows, int n)
{
	add_fig(s, rows, &n, "C_D0", f, PERF_FIG_CRUISE, f->drag.parasite,
	    Q_DRAG_COEFF, "cd0");
	add_fig(s, rows, &n, "best L/D", f, PERF_FIG_BEST_LD, f->best_ld,
	    Q_RATIO, "best_ld");
	if (a->n_engines > 0) {
		add_fig(s, rows, &n, "top speed", f, PERF_FIG_MAX_SPEED,
		    f->max_speed_mps, Q_SPEED, "max_speed");
		add_fig(s, rows, &n, "range", f, PERF_FIG_RANGE, f->range_m,
		    Q_DISTANCE, "range");
	}
	add_fig(s, rows, &n, "stall speed", f, PERF_FIG_STALL,
	    f->stall_speed_mps, Q_SPEED, "stall");
	return n;
}

int summary_rows(struct session *s, const struct design *d,
    struct summary_row *rows, char *why, size_t size)
{
	return summary_rows_of(s, d, SUMMARY_HANGAR, rows, why, size);
}

int summary_rows_of(struct session *s, const struct design *d,
    enum summary_set set, struct summary_row *rows, char *why, size_t size)
{
	static struct airplane_def a;
	struct perf_conditions pc;
	struct perf_figures f;
	const struct clmax_table *t = session_clmax(s, NULL);
	int n = 0;
	enum phys_status st;

	if (d == NULL)
		d = session_design(s);
	if (d == NULL) {
		snprintf(why, size, "no design is open");
		return 0;
	}
	if (t == NULL) {
		snprintf(why, size, "the section table is missing");
		return 0;
	}
	if (!design_to_airplane(d, &a, NULL, why, size))
		return 0;
	cmd_conditions_airplane(s, d, &a);
	cmd_conditions_for(s, d, &pc);
	if ((st = perf_figures(&a, t, &pc, &f)) != PHYS_OK) {
		snprintf(why, size, "its figures cannot be worked out (%s)",
		    phys_status_text(st));
		return 0;
	}
	/* Where they are found, when it is not sea level on a standard day
	 * ('conditions'); a designer says it in its title. */
	if (set == SUMMARY_HANGAR && pc.field_elevation_m != 0.0)
		add(s, rows, &n, "field", pc.field_elevation_m, Q_ALTITUDE, NULL);
	if (set == SUMMARY_HANGAR && pc.isa_offset_k != 0.0) {
		char dt[40];
		report_format_cell(s, pc.isa_offset_k, Q_TEMP_DIFF, dt, sizeof dt);
		snprintf(add(s, rows, &n, "day", NAN, Q_NUMBER, NULL)->value,
		    sizeof rows[0].value, "ISA %s%s", pc.isa_offset_k > 0.0 ? "+" :
		    "", dt);
	}
	add(s, rows, &n, "mass", f.mass_kg, Q_MASS, NULL);
	if (a.load.mass_kg > 0.0)   /* what a heavier part takes off */
		add(s, rows, &n, "load to max", a.load.mass_kg, Q_MASS, NULL);
	add(s, rows, &n, "static margin", f.static_margin, Q_MARGIN,
	    "static_margin")->cue = margin_cue(f.static_margin);
	if (!f.trimmable) {
		struct summary_row *r = add(s, rows, &n, "trim", NAN, Q_NUMBER,
		    "static_margin");
		snprintf(r->value, sizeof r->value, "impossible");
		r->cue = "CANNOT TRIM";
		report_missing_text(f.why_untrimmable, r->missing,
		    sizeof r->missing);
		return n;
	}
	if (set == SUMMARY_SURFACE || set == SUMMARY_SURFACE_FLAPS)
		return surface_rows(s, &f, rows, n, set == SUMMARY_SURFACE_FLAPS);
	if (set == SUMMARY_BODY)
		return body_rows(s, &a, &f, rows, n);
	add(s, rows, &n, "wing loading", f.wing_loading_npm2, Q_WING_LOADING,
	    "wing_loading");
	if (f.thrust_to_weight > 0.0)
		add(s, rows, &n, "thrust/weight", f.thrust_to_weight, Q_COEFF, NULL);
	else if (f.power_to_weight_wpkg > 0.0)
		add(s, rows, &n, "power/weight", f.power_to_weight_wpkg,
		    Q_POWER_LOADING, NULL);
	else
		add(s, rows, &n, "engine", NAN, Q_NUMBER, NULL)->cue = "GLIDER";
	add_fig(s, rows, &n, "C_D0", &f, PERF_FIG_CRUISE, f.drag.parasite,
	    Q_DRAG_COEFF, "cd0");
	add_fig(s, rows, &n, "Oswald e", &f, PERF_FIG_CRUISE, f.drag.oswald,
	    Q_COEFF, "best_ld");
	add_fig(s, rows, &n, "stall speed", &f, PERF_FIG_STALL,
	    f.stall_speed_mps, Q_SPEED, "stall");
	add_fig(s, rows, &n, "best L/D", &f, PERF_FIG_BEST_LD, f.best_ld,
	    Q_RATIO, "best_ld");
	add_fig(s, rows, &n, "  at", &f, PERF_FIG_BEST_LD, f.best_ld_speed_mps,
	    Q_SPEED, "best_ld");
	if (a.n_engines > 0) {
		add_fig(s, rows, &n, "best climb", &f, PERF_FIG_CLIMB,
		    f.best_climb_mps, Q_CLIMB, "climb")->cue =
		    f.best_climb_mps > 0.0 ? NULL : "NO CLIMB";
		add_fig(s, rows, &n, "range", &f, PERF_FIG_RANGE, f.range_m,
		    Q_DISTANCE, "range");
		add_fig(s, rows, &n, "takeoff roll", &f, PERF_FIG_TAKEOFF,
		    f.takeoff_roll_m, Q_GROUND, "takeoff")->cue =
		    f.takeoff_ok ? NULL : "NO LIFT-OFF";
	}
	if (strcmp(f.stall_onset.where, "tip") == 0)
		add(s, rows, &n, "stall starts", f.stall_onset.eta, Q_FRACTION,
		    NULL)->cue = "AT THE TIPS";
	if (perf_found(&f, PERF_FIG_CRITICAL_MACH) &&
	    f.cruise_mach > f.critical_mach)
		add(s, rows, &n, "cruise Mach", f.cruise_mach, Q_MACH,
		    NULL)->cue = "WAVE DRAG";
	return n;
}
