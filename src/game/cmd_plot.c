/*
 * Plots on command: the drag polar, the lift curve with its stall, the
 * power required and available against speed, the wing's spanload against
 * its sections' limits, the drag part by part, and a section's polars,
 * drawn by render/ and described in sentences (`plot ... --describe`, or
 * always with speech on). The points come from the same functions as the
 * figures.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "../model/design.h"
#include "../model/polar_file.h"
#include "../model/xalloc.h"
#include "../physics/atmo.h"
#include "../physics/mass.h"
#include "../physics/perf.h"
#include "../render/plot.h"
#include "flightrun.h"
#include "plots.h"
#include "commands.h"
#include "report.h"

#define PLOT_W 78
#define PLOT_W_MIN 30      /* --width's least */
#define PLOT_H 20
#define CURVE_POINTS 60
#define SECTION_RE 3e6     /* plot section's --re default, section's too */

struct plot_input {
	struct design d;
	struct airplane_def a;
	struct design_map map;
	const struct clmax_table *t;
	struct perf_conditions c;
	struct perf_figures f;
	struct aero_model m;
};

static bool input_for(struct session *s, const struct cmd_call *c,
    struct plot_input *in)
{
	const struct design *open = session_design(s);
	char err[1024], path[4096];
	const char *note;

	if (c->argc > 2) {
		if (!cmd_load_design(s, c->argv[2], &in->d, path, sizeof path))
			return false;
	} else if (open != NULL) {
		in->d = *open;
	} else {
		session_errorf(s, "no design is open: 'open trainer', or give one "
		    "('plot %s trainer')", c->argv[1]);
		return false;
	}
	if (!design_to_airplane(&in->d, &in->a, &in->map, err, sizeof err)) {
		session_errorf(s, "nothing to plot yet: %s", err);
		return false;
	}
	if ((in->t = session_clmax(s, &note)) == NULL) {
		session_errorf(s, "the section table is missing: %s", note);
		return false;
	}
	if (!cmd_load_asked_mass(s, c, &in->d, &in->a) ||
	    !cmd_conditions_of_call(s, c, &in->d, &in->c))
		return false;
	if (perf_figures(&in->a, in->t, &in->c, &in->f) != PHYS_OK ||
	    !in->f.trimmable || aero_build(&in->a, in->t, &in->m) != PHYS_OK) {
		session_errorf(s, "it cannot be trimmed to fly, so there is nothing "
		    "to plot ('analyze' says why)");
		return false;
	}
	return true;
}

/* Trimmed level flight at the cruise altitude over the speeds it flies. */
static int curve_of(struct plot_input *in, struct perf_point *pts)
{
	double lo = 1.02 * in->f.stall_speed_mps, hi;

	hi = fmax(in->f.max_speed_mps * 1.1, 2.5 * lo);
	return perf_curve(&in->m, &in->a, &in->c, in->c.cruise_altitude_m, lo,
	    hi, CURVE_POINTS, pts) == PHYS_OK ? CURVE_POINTS : 0;
}

/* The line from the origin whose slope is the best lift-to-drag ratio:
 * it touches the polar where C_L/C_D is greatest. Drawn up to the
 * polar's highest C_L. */
static void tangent(const struct plot_input *in, struct plot *p)
{
	const struct plot_series *r = &p->series[0];
	struct plot_series *t = &p->series[p->n_series];
	double top = 0.0;

	if (!isfinite(in->f.best_ld) || in->f.best_ld <= 0.0 || r->n == 0)
		return;
	for (int i = 0; i < r->n; i++)
		top = fmax(top, r->y[i]);
	t->name = "the line from the origin that touches it: best L/D";
	t->mark = '.';
	t->n = 0;
	for (int i = 0; i <= CURVE_POINTS; i++, t->n++) {
		t->y[t->n] = top * i / CURVE_POINTS;
		t->x[t->n] = t->y[t->n] / in->f.best_ld;
	}
	p->n_series++;
}

static void polar(struct plot_input *in, struct plot *p)
{
	static struct perf_point pts[CURVE_POINTS];
	int n = curve_of(in, pts);
	struct plot_series *r = &p->series[0];

	p->title = "The drag polar, trimmed level at the cruise altitude";
	p->x_label = "C_D";
	p->y_label = "C_L";
	p->n_series = 1;
	r->name = "trimmed";
	r->mark = '*';
	for (int i = 0; i < n; i++)
		if (pts[i].trimmed) {
			r->x[r->n] = pts[i].cd;
			r->y[r->n++] = pts[i].cl;
		}
	tangent(in, p);
}

static void power(struct plot_input *in, struct plot *p)
{
	static struct perf_point pts[CURVE_POINTS];
	int n = curve_of(in, pts);

	p->title = "Power required and available at the cruise altitude";
	p->x_label = "true airspeed (m/s)";
	p->y_label = "power (kW)";
	p->n_series = 2;
	p->series[0].name = "required";
	p->series[0].mark = '*';
	p->series[1].name = "available";
	p->series[1].mark = '+';
	for (int i = 0; i < n; i++) {
		int k = p->series[0].n;
		if (!pts[i].trimmed)
			continue;
		p->series[0].x[k] = p->series[1].x[k] = pts[i].airspeed_mps;
		p->series[0].y[k] = pts[i].power_required_w / 1000.0;
		p->series[1].y[k] = pts[i].power_available_w / 1000.0;
		p->series[0].n = p->series[1].n = k + 1;
	}
	p->x_mark = in->f.best_ld_speed_mps;
	p->x_mark_name = "the best lift-to-drag speed";
}

/* The wing's local c_l along the span at the cruise and where the stall
 * starts, and each strip's c_l,max: the lattice's strips, left tip to
 * right. */
/* Which flaps a spanload is drawn with: up, or the conditions' takeoff
 * or landing setting. */
enum spanload_flaps { FLAPS_UP, FLAPS_TAKEOFF, FLAPS_LANDING };

static void spanload(struct plot_input *in, enum spanload_flaps which,
    struct plot *p)
{
	static char title[128];
	const struct airplane_lattice *l = &in->a.lattice;
	double limits[AIRPLANE_SPAN_STRIPS_MAX], re_per_m, setting = 0.0, fa;
	struct stall_onset onset;
	const char *said = which == FLAPS_LANDING ? "landing" : "takeoff";

	p->x_label = "across the span, left to right (m)";
	p->y_label = "c_l";
	if (which != FLAPS_UP)
		setting = which == FLAPS_LANDING ? in->c.landing_flap_setting :
		    in->c.takeoff_flap_setting;
	if (l->flap_kind == FLAP_NONE)
		setting = 0.0;
	if (which == FLAPS_UP) {
		p->title = "Spanload of the wing: local c_l along the span";
	} else {
		snprintf(title, sizeof title, "Spanload of the wing with the %s "
		    "flaps (%.0f deg%s): local c_l along the span", said,
		    lift_flap_deflection_rad(l->flap_kind, setting) * 180.0 / M_PI,
		    l->flap_kind == FLAP_NONE ? ": it has none" : "");
		p->title = title;
	}
	/* The flapped stall comes slower, at a lower Reynolds number. */
	re_per_m = in->f.stall_reynolds / in->f.mac_m;
	if (which == FLAPS_LANDING && setting > 0.0 &&
	    in->f.stall_speed_mps > 0.0 && in->f.stall_speed_flaps_mps > 0.0)
		re_per_m *= in->f.stall_speed_flaps_mps / in->f.stall_speed_mps;
	fa = aero_flaps_at(&in->m, setting).angle_rad;
	if (aero_strip_limits(&in->m, re_per_m, setting, limits) != PHYS_OK ||
	    (which != FLAPS_UP && aero_stall_onset(&in->m, re_per_m, setting,
	    &onset) != PHYS_OK))
		return;
	p->n_series = 3;
	p->series[0].name = which == FLAPS_UP ? "at the cruise" :
	    "clean stall";
	p->series[0].mark = which == FLAPS_UP ? '*' : '.';
	if (which == FLAPS_UP) {
		p->series[1].name = "where the stall starts";
		p->series[2].name = "the sections' c_l,max";
	} else {
		p->series[1].name = "stall with flaps";
		p->series[2].name = "c_l,max with flaps";
	}
	p->series[1].mark = 'o';
	p->series[2].mark = '-';
	for (int i = 0; i < l->n_strips && i < PLOT_POINTS_MAX; i++) {
		const struct airplane_lattice_strip *s = &l->strips[i];
		double clean = s->cl_basic + s->cl_per_cl * in->f.stall_onset.cl;
		for (int k = 0; k < 3; k++)
			p->series[k].x[i] = s->y_m;
		p->series[0].y[i] = which == FLAPS_UP ? s->cl_basic + s->cl_per_cl *
		    in->f.cruise_cl_wing : clean;
		p->series[1].y[i] = which == FLAPS_UP ? clean :
		    aero_strip_cl(s, onset.cl, fa);
		p->series[2].y[i] = limits[i];
		for (int k = 0; k < 3; k++)
			p->series[k].n = i + 1;
	}
	/* Where o meets -, said: the lesson in words too. */
	{
		const struct stall_onset *c = &in->f.stall_onset;
		char clean[160];
		snprintf(clean, sizeof clean, "at the %s, %.0f %% of the half-span "
		    "out, at a wing C_L of %.3f", c->where, 100.0 * c->eta, c->cl);
		if (which == FLAPS_UP)
			snprintf(p->note, sizeof p->note, "The stall starts where o "
			    "meets -: %s.", clean);
		else
			snprintf(p->note, sizeof p->note, "With the flaps the stall "
			    "starts where o meets -: at the %s, %.0f %% of the "
			    "half-span out, at a wing C_L of %.3f; clean, %s.",
			    onset.where, 100.0 * onset.eta, onset.cl, clean);
	}
}

/* The --flaps word of a spanload: up (none given), takeoff or landing;
 * false, said, for another. */
static bool spanload_flaps_of(struct session *s, const struct cmd_call *c,
    enum spanload_flaps *out)
{
	const char *w = cmd_text(c, "flaps");

	*out = FLAPS_UP;
	if (w == NULL || strcmp(w, "up") == 0)
		return true;
	if (strcmp(w, "takeoff") == 0 || strcmp(w, "landing") == 0) {
		*out = w[0] == 't' ? FLAPS_TAKEOFF : FLAPS_LANDING;
		return true;
	}
	session_errorf(s, "--flaps is up, takeoff or landing (the settings "
	    "'conditions' holds), got '%s'", w);
	return false;
}

/* The lift curve's peak, C_L,max with the elevator neutral, as a point
 * of its own. */
static void peak_mark(struct plot *p)
{
	const struct plot_series *r = &p->series[0];
	struct plot_series *m = &p->series[p->n_series];
	int top = 0;

	if (r->n == 0)
		return;
	for (int i = 1; i < r->n; i++)
		if (r->y[i] > r->y[top])
			top = i;
	m->name = "its peak: C_L,max, elevator neutral";
	m->mark = 'X';
	m->x[0] = r->x[top];
	m->y[0] = r->y[top];
	m->n = 1;
	p->n_series++;
}

bool plots_spanload(struct session *s, const struct design *d,
    bool landing_flaps, struct plot *p, char *why, size_t size)
{
	static struct plot_input in;

	memset(p, 0, sizeof *p);
	p->x_mark = NAN;
	in.d = *d;
	if (!design_to_airplane(&in.d, &in.a, &in.map, why, size))
		return false;
	if ((in.t = session_clmax(s, NULL)) == NULL) {
		snprintf(why, size, "the section table is missing");
		return false;
	}
	cmd_conditions_airplane(s, &in.d, &in.a);
	cmd_conditions_for(s, &in.d, &in.c);
	if (perf_figures(&in.a, in.t, &in.c, &in.f) != PHYS_OK ||
	    !in.f.trimmable || aero_build(&in.a, in.t, &in.m) != PHYS_OK) {
		snprintf(why, size, "it cannot be trimmed to fly");
		return false;
	}
	spanload(&in, landing_flaps ? FLAPS_LANDING : FLAPS_UP, p);
	return p->n_series > 0;
}

static void lift(struct plot_input *in, struct plot *p)
{
	struct atmo_state at;
	struct mass_props mp;
	struct aero_condition c;
	struct plot_series *r = &p->series[0];
	double v = in->f.best_ld_speed_mps;

	p->title = "Lift coefficient against angle of attack, elevator neutral";
	p->x_label = "angle of attack (deg)";
	p->y_label = "C_L";
	p->n_series = 1;
	r->name = "whole airplane";
	r->mark = '*';
	if (atmo_at(in->c.cruise_altitude_m, 0.0, &at) != PHYS_OK ||
	    mass_properties(&in->a, &mp) != PHYS_OK)
		return;
	memset(&c, 0, sizeof c);
	c.airspeed_mps = v;
	c.density_kgpm3 = at.density_kgpm3;
	c.viscosity_pas = at.viscosity_pas;
	c.mach = v / at.speed_of_sound_mps;
	memcpy(c.cg_m, mp.cg_m, sizeof c.cg_m);
	p->x_mark = NAN;
	for (int i = 0; i < CURVE_POINTS; i++) {
		struct aero_result res;
		double deg = -6.0 + 30.0 * i / (CURVE_POINTS - 1);
		c.alpha_rad = deg * M_PI / 180.0;
		if (aero_evaluate(&in->m, &c, &res) != PHYS_OK)
			continue;
		r->x[r->n] = deg;
		r->y[r->n++] = res.cl;
		if (!isfinite(p->x_mark) && deg > 0.0)   /* the positive stall */
			p->x_mark = res.alpha_stall_rad * 180.0 / M_PI;
	}
	p->x_mark_name = "the wing's stall angle";
	peak_mark(p);
}

static void drag_bars(struct plot_input *in, struct bars *b)
{
	const struct aero_drag *dr = &in->f.drag;

	b->title = "Drag coefficients at cruise, by part";
	b->unit = "";
	for (int i = 0; i < in->a.n_surfaces && b->n < PLOT_BARS_MAX; i++) {
		b->names[b->n] = in->d.parts[in->map.surface_part[i]].id;
		b->values[b->n++] = dr->surfaces[i];
	}
	for (int i = 0; i < in->a.n_bodies && b->n < PLOT_BARS_MAX; i++) {
		b->names[b->n] = in->d.parts[in->map.body_part[i]].id;
		b->values[b->n++] = dr->bodies[i];
	}
	b->names[b->n] = "drag areas";
	b->values[b->n++] = dr->drag_areas;
	b->names[b->n] = "leaks";
	b->values[b->n++] = dr->excrescence;
	if (dr->profile_lift != 0.0) {
		b->names[b->n] = "profile of lift";
		b->values[b->n++] = dr->profile_lift;
	}
	b->names[b->n] = "induced";
	b->values[b->n++] = dr->induced;
	if (dr->wave > 0.0) {
		b->names[b->n] = "wave";
		b->values[b->n++] = dr->wave;
	}
}

/* A section's polars at a Reynolds number: c_l against c_d, clean and
 * rough, along their attached branches. */
static bool section_plot(struct session *s, const struct cmd_call *c,
    struct plot *p, const struct section_polar **found)
{
	static char title[160];
	static const char *const names[POLAR_TRANSITIONS] = {
		"clean (free transition)", "rough (tripped at 5 % chord)" };
	static const char marks[POLAR_TRANSITIONS] = { '*', 'o' };
	struct naca_section sec;
	const struct section_polar *polar;
	const char *why;
	double re = cmd_number(c, "re", SECTION_RE);
	enum phys_status st;

	if (c->argc < 3) {
		session_errorf(s, "which section? 'plot section 2412'");
		return false;
	}
	if ((st = airfoil_parse_naca(c->argv[2], &sec)) != PHYS_OK) {
		session_errorf(s, "'%s' is %s", c->argv[2], phys_status_text(st));
		return false;
	}
	if ((polar = polars_find(&sec, &why)) == NULL) {
		session_errorf(s, "NACA %s has no polars to plot: %s", sec.code, why);
		return false;
	}
	if (re >= 1e6)
		snprintf(title, sizeof title, "NACA %s at a Reynolds number of %.3g "
		    "million: lift against drag", sec.code, re / 1e6);
	else
		snprintf(title, sizeof title, "NACA %s at a Reynolds number of %.0f: "
		    "lift against drag", sec.code, re);
	p->title = title;
	p->x_label = "c_d";
	p->y_label = "c_l";
	for (int t = 0; t < POLAR_TRANSITIONS; t++) {
		struct plot_series *r = &p->series[p->n_series];
		struct polar_re_pick k;
		double lo, hi;
		if (!polar_pick_re(polar, (enum polar_transition)t, re, &k))
			continue;
		polar_pick_cl_range(&k, &lo, &hi);
		r->name = names[t];
		r->mark = marks[t];
		for (int i = 0; i < CURVE_POINTS; i++) {
			struct polar_point pt;
			double cl = lo + (hi - lo) * i / (CURVE_POINTS - 1);
			polar_pick_at(&k, cl, &pt);
			r->x[r->n] = pt.cd;
			r->y[r->n++] = cl;
		}
		p->n_series++;
	}
	*found = polar;
	return true;
}

/* The section's drag buckets in words, after the plot's: where each is
 * and what roughness costs there. */
static void section_buckets(const struct section_polar *polar, double re,
    char *text, size_t size)
{
	struct polar_bucket b[POLAR_TRANSITIONS];
	size_t n = strlen(text);

	if (!polar_bucket_at(polar, POLAR_FREE, re, &b[POLAR_FREE]) ||
	    !polar_bucket_at(polar, POLAR_FORCED, re, &b[POLAR_FORCED]))
		return;
	snprintf(text + n, size - n, " Clean, the least drag is c_d %.4f at "
	    "c_l %.2f, and it stays within %.0f %% of that from c_l %.2f to "
	    "%.2f: the drag bucket, where the boundary layer is laminar "
	    "furthest back. Rough, the least is %.4f, %.0f %% more.",
	    b[POLAR_FREE].cd_min, b[POLAR_FREE].cl_at_min,
	    100.0 * POLAR_BUCKET_MARGIN, b[POLAR_FREE].cl_lo, b[POLAR_FREE].cl_hi,
	    b[POLAR_FORCED].cd_min, 100.0 * (b[POLAR_FORCED].cd_min /
	    b[POLAR_FREE].cd_min - 1.0));
}

/* A quantity of the flight against time, at most PLOT_POINTS_MAX points
 * spread over the whole flight. */
static bool flight_plot(struct session *s, const char *what, struct plot *p)
{
	struct flight_run *r = session_flight(s);
	const double *y, *x;
	double scale = 1.0;
	struct plot_series *ser = &p->series[0];
	int n, step;

	if (r == NULL) {
		session_errorf(s, "no flight to plot: 'fly' first");
		return false;
	}
	x = r->t_s;
	p->x_label = "time (s)";
	if (strcmp(what, "path") == 0) {
		x = r->x_m;
		y = r->height_m;
		p->title = "The flight path seen from the side: height against "
		    "distance";
		p->x_label = "distance (m)";
		p->y_label = "height (m)";
		p->x_span_min = 100.0;
		p->y_span_min = 10.0;
	} else if (strcmp(what, "altitude") == 0) {
		y = r->height_m;
		p->title = "Height above the field against time";
		p->y_label = "height (m)";
		p->y_span_min = 10.0;     /* a roll is not drawn in millimetres */
	} else if (strcmp(what, "airspeed") == 0) {
		y = r->airspeed_mps;
		p->title = "True airspeed against time";
		p->y_label = "airspeed (m/s)";
	} else {
		y = r->alpha_rad;
		scale = 180.0 / M_PI;
		p->title = "Angle of attack against time";
		p->y_label = "angle of attack (deg)";
	}
	p->n_series = 1;
	ser->name = r->design.name;
	ser->mark = '*';
	n = r->n_samples;
	step = (n + PLOT_POINTS_MAX - 1) / PLOT_POINTS_MAX;
	for (int i = 0; i < n && ser->n < PLOT_POINTS_MAX; i += step) {
		ser->x[ser->n] = x[i];
		ser->y[ser->n++] = y[i] * scale;
	}
	return true;
}

/* An axis in the session's units: its label's unit and every value on it
 * (the dotted line and the least span too, for x). */
static void axis_in_units(struct session *s, const char **label, char *buf,
    size_t size, struct plot *p, bool x)
{
	/* An axis's metric unit, its quantity and its size in SI. */
	static const struct { const char *metric; enum qty q; double si; }
	    units[] = {
		{ "(m/s)", Q_SPEED, 1.0 }, { "(m)", Q_LENGTH, 1.0 },
		{ "(kW)", Q_POWER, 1000.0 },
	};
	size_t n = strlen(*label);

	if (session_units(s) != UNITS_AVIATION)
		return;
	for (size_t i = 0; i < sizeof units / sizeof units[0]; i++) {
		size_t m = strlen(units[i].metric);
		const char *unit;
		double f = units[i].si * report_factor_in(s, units[i].q, &unit);
		if (n < m || strcmp(*label + n - m, units[i].metric) != 0)
			continue;
		snprintf(buf, size, "%.*s(%s)", (int)(n - m), *label, unit);
		*label = buf;
		for (int k = 0; k < p->n_series; k++)
			for (int j = 0; j < p->series[k].n; j++)
				*(x ? &p->series[k].x[j] : &p->series[k].y[j]) *= f;
		if (x) {
			p->x_mark *= f;
			p->x_span_min *= f;
		} else {
			p->y_span_min *= f;
		}
		return;
	}
}

/* The points that carry a plot's lesson, in the figures' own numbers. */
static void plot_note(struct session *s, const char *what,
    const struct plot_input *in, struct plot *p)
{
	const struct perf_figures *f = &in->f;
	char a[64], b[64];

	if (strcmp(what, "power") == 0 && isfinite(f->max_speed_mps)) {
		/* The dotted line said here, rounded as the figures are. */
		report_format_in(s, f->best_ld_speed_mps, Q_SPEED, b, sizeof b);
		p->x_mark_name = NULL;
		report_format_in(s, f->max_speed_mps, Q_SPEED, a, sizeof a);
		snprintf(p->note, sizeof p->note, f->max_speed_at_vmo ?
		    "The dotted line is the best lift-to-drag speed, %s. The top "
		    "speed, %s, is the structure's limit (VMO): available power "
		    "still exceeds what is required there." :
		    "The dotted line is the best lift-to-drag speed, %s. Where "
		    "required and available cross, at %s, is the top speed in "
		    "level flight; the widest gap below it is the most power to "
		    "spare for climbing.", b, a);
	} else if (strcmp(what, "polar") == 0 && isfinite(f->best_ld)) {
		const struct plot_series *r = &p->series[0];
		int best = -1;
		for (int i = 0; i < r->n; i++)
			if (r->x[i] > 0.0 && (best < 0 ||
			    r->y[i] / r->x[i] > r->y[best] / r->x[best]))
				best = i;
		if (best < 0)
			return;
		report_format_in(s, f->best_ld, Q_RATIO, a, sizeof a);
		snprintf(p->note, sizeof p->note, "The steepest line from the "
		    "origin touches the polar near C_L %.3f, C_D %.4f: its slope is "
		    "the best lift-to-drag ratio, %s.", r->y[best], r->x[best], a);
	} else if (strcmp(what, "lift") == 0 && p->series[0].n > 0) {
		const struct plot_series *r = &p->series[0];
		int top = 0;
		for (int i = 1; i < r->n; i++)
			if (r->y[i] > r->y[top])
				top = i;
		report_format_in(s, r->x[top] * M_PI / 180.0, Q_ANGLE, a, sizeof a);
		report_format_in(s, f->cl_max_clean, Q_COEFF, b, sizeof b);
		snprintf(p->note, sizeof p->note, "C_L peaks at %.3f at %s with the "
		    "elevator neutral; trimmed, with the tail holding the nose, the "
		    "airplane's C_L,max is %s.", r->y[top], a, b);
	}
}

enum cmd_status cmd_plot(struct session *s, const struct cmd_call *c)
{
	static struct plot_input in;
	static struct plot p;
	static struct bars b;
	const struct section_polar *section_polar = NULL;
	const char *what = c->argv[1];
	bool words = cmd_given(c, "describe") || session_speech(s);
	struct grid *g;
	struct report *r;
	char text[4096], *row, *wide, x_label[64], y_label[64];
	int page = session_page_width(s);
	int width = (int)cmd_number(c, "width", page >= PLOT_W_MIN ?
	    (page < PLOT_W ? page : PLOT_W) : PLOT_W);
	int height = (int)cmd_number(c, "height", PLOT_H);
	cJSON *rows;

	bool flown = strcmp(what, "altitude") == 0 || strcmp(what, "path") == 0 ||
	    strcmp(what, "airspeed") == 0 || strcmp(what, "alpha") == 0;
	bool section = strcmp(what, "section") == 0;
	enum spanload_flaps flaps;

	if (strcmp(what, "polar") != 0 && strcmp(what, "lift") != 0 &&
	    strcmp(what, "power") != 0 && strcmp(what, "drag") != 0 &&
	    strcmp(what, "spanload") != 0 && !flown && !section) {
		session_errorf(s, "plots are polar, lift, power, drag, spanload, "
		    "section CODE, and of the last flight path, altitude, airspeed "
		    "or alpha; got '%s'", what);
		return CMD_ERROR;
	}
	if (cmd_given(c, "flaps") && strcmp(what, "spanload") != 0) {
		session_errorf(s, "--flaps is for 'plot spanload'");
		return CMD_ERROR;
	}
	if (!spanload_flaps_of(s, c, &flaps))
		return CMD_ERROR;
	memset(&p, 0, sizeof p);
	memset(&b, 0, sizeof b);
	p.x_mark = NAN;
	if (section ? !section_plot(s, c, &p, &section_polar) : flown ?
	    !flight_plot(s, what, &p) :
	    !input_for(s, c, &in))
		return CMD_ERROR;
	g = grid_create(width, height);
	row = xcalloc((size_t)width + 1, 1);
	wide = xcalloc(4 * (size_t)width + 1, 1);
	if (!section && strcmp(what, "drag") != 0) {
		if (!flown) {
			if (strcmp(what, "polar") == 0)
				polar(&in, &p);
			else if (strcmp(what, "lift") == 0)
				lift(&in, &p);
			else if (strcmp(what, "spanload") == 0)
				spanload(&in, flaps, &p);
			else
				power(&in, &p);
			plot_note(s, what, &in, &p);
		}
		axis_in_units(s, &p.x_label, x_label, sizeof x_label, &p, true);
		axis_in_units(s, &p.y_label, y_label, sizeof y_label, &p, false);
	}
	if (flown || section) {
		render_plot(g, &p);
		describe_plot(&p, text, sizeof text);
		if (section)
			section_buckets(section_polar, cmd_number(c, "re",
			    SECTION_RE), text, sizeof text);
	} else if (strcmp(what, "drag") == 0) {
		drag_bars(&in, &b);
		render_bars(g, &b);
		describe_bars(&b, text, sizeof text);
	} else {
		render_plot(g, &p);
		describe_plot(&p, text, sizeof text);
	}
	if (session_json(s) || words) {
		r = report_begin(s, NULL);
		report_string(r, "plot", "plot", what);
		report_string(r, "description", "in words", text);
		rows = cJSON_CreateArray();
		for (int y = 0; y < grid_used_rows(g); y++)
			cJSON_AddItemToArray(rows, cJSON_CreateString(grid_row(g, y,
			    row)));
		report_json(r, "rows", rows);
		report_end(r);
	} else {
		for (int y = 0; y < grid_used_rows(g); y++)
			session_printf(s, "%s", session_draw_utf8(s) ?
			    grid_row_utf8(g, y, wide, 4 * (size_t)width + 1) :
			    grid_row(g, y, row));
		/* Words beside the picture, always: what it shows. */
		session_printf(s, "In words: %s", text);
	}
	grid_free(g);
	free(row);
	free(wide);
	return CMD_OK;
}
