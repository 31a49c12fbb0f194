/*
 * Commands that show the physics directly: the atmosphere and the NACA
 * sections. Every reading is a labelled line with its unit, so it reads the
 * same aloud as on the screen.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../model/numbers.h"
#include "../model/polar_file.h"
#include "../physics/airfoil.h"
#include "../physics/atmo.h"
#include "../physics/clmax.h"
#include "commands.h"
#include "report.h"

#define DEFAULT_REYNOLDS 3.0e6
#define DEFAULT_COORD_POINTS 161

void cmd_plain_number(double v, char *buf, size_t size)
{
	numbers_plain(v, 4, buf, size);
}

/* The units a number may be typed in after it, for each unit a command
 * takes: how many of that unit one of them is. A closed table: a unit of
 * another kind is refused, naming these. */
static const struct {
	const char *unit, *suffix;
	double factor;
} unit_aliases[] = {
	{ "m", "m", 1.0 }, { "m", "ft", 0.3048 }, { "m", "km", 1000.0 },
	{ "m", "nm", 1852.0 }, { "m", "NM", 1852.0 },
	{ "m/s", "m/s", 1.0 }, { "m/s", "kt", 1852.0 / 3600.0 },
	{ "m/s", "km/h", 1.0 / 3.6 },
	{ "kg", "kg", 1.0 }, { "kg", "lb", 0.45359237 },
	{ "kW", "kW", 1.0 }, { "kW", "hp", 0.74569987158 }, { "kW", "W", 0.001 },
	{ "deg", "deg", 1.0 }, { "deg", "rad", 180.0 / M_PI },
	{ "%", "%", 1.0 },
	{ "s", "s", 1.0 }, { "s", "min", 60.0 }, { "s", "h", 3600.0 },
	{ "m2", "m2", 1.0 }, { "m2", "ft2", 0.09290304 },
	{ "K", "K", 1.0 },
};
#define N_UNIT_ALIASES (sizeof unit_aliases / sizeof unit_aliases[0])

/* The units unit may be typed in, "m, ft, km or nm". */
static void units_taken(const char *unit, char *buf, size_t size)
{
	size_t n = 0, k = 0;

	for (size_t i = 0; i < N_UNIT_ALIASES; i++)
		n += strcmp(unit_aliases[i].unit, unit) == 0 &&
		    strcmp(unit_aliases[i].suffix, "NM") != 0;
	buf[0] = '\0';
	for (size_t i = 0; i < N_UNIT_ALIASES; i++) {
		size_t used = strlen(buf);
		if (strcmp(unit_aliases[i].unit, unit) != 0 ||
		    strcmp(unit_aliases[i].suffix, "NM") == 0)
			continue;
		k++;
		snprintf(buf + used, size - used, "%s%s", k == 1 ? "" : k == n ?
		    " or " : ", ", unit_aliases[i].suffix);
	}
}

/* The factor of a number typed with suffix for unit, or 0 when unit does
 * not take it. */
static double alias_factor(const char *unit, const char *suffix)
{
	for (size_t i = 0; i < N_UNIT_ALIASES; i++)
		if (strcmp(unit_aliases[i].unit, unit) == 0 &&
		    strcmp(unit_aliases[i].suffix, suffix) == 0)
			return unit_aliases[i].factor;
	return 0.0;
}

bool cmd_arg_number(struct session *s, const char *text, const char *what,
    double min, double max, const char *unit, double *out)
{
	char *end, lo[32], hi[32], taken[96], as[48] = "";
	double v, factor = 1.0;

	errno = 0;
	v = strtod(text, &end);
	while (*end == ' ')
		end++;
	if (end != text && *end != '\0' && (factor = alias_factor(unit,
	    end)) == 0.0) {
		units_taken(unit, taken, sizeof taken);
		if (taken[0] != '\0')
			session_errorf(s, "%s takes a number in %s (%s after it), not "
			    "'%s'", what, unit, taken, end);
		else
			session_errorf(s, "%s takes a bare number%s%s, not '%s'", what,
			    unit[0] ? " of " : "", unit, end);
		return false;
	}
	v *= factor;
	if (factor != 1.0) {
		cmd_plain_number(v, as, sizeof as - 8);
		snprintf(as + strlen(as), sizeof as - strlen(as), " %s", unit);
	}
	if (end == text || errno == ERANGE || !isfinite(v) || v < min ||
	    v > max) {
		cmd_plain_number(min, lo, sizeof lo);
		cmd_plain_number(max, hi, sizeof hi);
		session_errorf(s, "%s must be a number from %s to %s%s%s, got '%s'%s"
		    "%s%s", what, lo, hi, unit[0] ? " " : "", unit, text,
		    as[0] ? " (" : "", as, as[0] ? ")" : "");
		return false;
	}
	/* Both units, when they differ (JSON is in SI already). */
	if (as[0] != '\0' && !session_json(s))
		session_printf(s, "%s: %s is %s.", what, text, as);
	*out = v;
	return true;
}

enum cmd_status cmd_atmosphere(struct session *s, const struct cmd_call *c)
{
	struct atmo_state a;
	struct report *r;
	double h, dt = cmd_number(c, "isa-dt", 0.0);
	char title[256], at[160];

	if (!cmd_arg_number(s, c->argv[1], "ALTITUDE_M", ATMO_ALTITUDE_MIN_M,
	    ATMO_ALTITUDE_MAX_M, "m", &h))
		return CMD_ERROR;
	if (atmo_at(h, dt, &a) != PHYS_OK) {
		session_errorf(s, "no atmosphere there");
		return CMD_ERROR;
	}
	report_typed_pair(s, h, "m", true, at, sizeof at);
	snprintf(title, sizeof title, "Atmosphere at %s, ISA %+.0f K:", at, dt);
	r = report_begin(s, title);
	report_value(r, "altitude_m", "altitude", h, Q_ALTITUDE);
	report_value(r, "isa_offset_k", "ISA offset", dt, Q_TEMP_DIFF);
	report_value(r, "temperature_k", "temperature", a.temperature_k,
	    Q_TEMPERATURE);
	report_value(r, "pressure_pa", "pressure", a.pressure_pa, Q_PRESSURE);
	report_value(r, "density_kg_m3", "density", a.density_kgpm3, Q_DENSITY);
	report_value(r, "density_ratio", "density ratio", a.density_ratio,
	    Q_FRACTION);
	report_value(r, "speed_of_sound_m_s", "speed of sound",
	    a.speed_of_sound_mps, Q_SPEED);
	report_value(r, "viscosity_pa_s", "dynamic viscosity", a.viscosity_pas,
	    Q_VISCOSITY);
	report_value(r, "density_altitude_m", "density altitude",
	    a.density_altitude_m, Q_ALTITUDE);
	return report_end(r);
}

/* Parses argv's NACA code, or says why not. */
static bool parse_section(struct session *s, const char *text,
    struct naca_section *out)
{
	enum phys_status st = airfoil_parse_naca(text, out);

	if (st != PHYS_OK) {
		session_errorf(s, "'%s' is %s", text, phys_status_text(st));
		return false;
	}
	return true;
}

/* The section's shape and thin-airfoil figures, in a report. */
static void report_shape(struct report *r, const struct naca_section *sec)
{
	report_string(r, "code", "NACA code", sec->code);
	report_value(r, "thickness", "thickness", sec->thickness, Q_FRACTION);
	report_value(r, "max_camber", "maximum camber", sec->max_camber,
	    Q_FRACTION);
	if (sec->max_camber > 0.0)
		report_value(r, "max_camber_x", "maximum camber at",
		    sec->max_camber_x, Q_FRACTION);
	if (sec->digits == 5)
		report_value(r, "design_cl", "design lift coefficient",
		    sec->design_cl, Q_COEFF);
	report_value(r, "zero_lift_angle_rad", "zero-lift angle (thin airfoil)",
	    airfoil_zero_lift_angle(sec), Q_ANGLE);
	report_value(r, "cm_ac", "moment about the aerodynamic centre",
	    airfoil_cm_ac(sec), Q_DRAG_COEFF);
}

static void report_cl_max(struct session *s, struct report *r,
    const struct naca_section *sec, double re)
{
	const char *note;
	const struct clmax_table *t = session_clmax(s, &note);
	struct clmax_result res;

	report_value(r, "reynolds", "Reynolds number", re, Q_NUMBER);
	if (t == NULL) {
		report_warning(r, "maximum lift coefficient unknown: %s", note);
		return;
	}
	if (clmax_lookup(t, sec, re, &res) != PHYS_OK) {
		report_warning(r, "maximum lift coefficient unknown: the table has "
		    "no usable rows");
		return;
	}
	report_value(r, "cl_max", "maximum lift coefficient", res.cl_max,
	    Q_COEFF);
	report_string(r, "cl_max_basis", "from",
	    res.basis == CLMAX_FROM_ROW ? "the section table" :
	    "similar 4-digit sections, by thickness and camber");
	if (res.re_clamped)
		report_warning(r, "%s", res.basis == CLMAX_FROM_ROW ?
		    "the Reynolds number is outside the table's, so this is its "
		    "nearest value" : "some of the similar sections have no data at "
		    "this Reynolds number, so their nearest values were used");
}

/* The section's drag bucket at re, clean and rough, from its polars; a
 * warning when it has none. */
static void report_drag_bucket(struct report *r,
    const struct naca_section *sec, double re)
{
	static const char *const keys[POLAR_TRANSITIONS][4] = {
		{ "cd_min", "cl_at_cd_min", "bucket_cl_low", "bucket_cl_high" },
		{ "cd_min_rough", "cl_at_cd_min_rough", "bucket_cl_low_rough",
		  "bucket_cl_high_rough" } };
	static const char *const labels[POLAR_TRANSITIONS][4] = {
		{ "least drag coefficient, clean", "at a lift coefficient of",
		  "drag bucket from c_l", "to c_l" },
		{ "least drag coefficient, rough", "at a lift coefficient of",
		  "drag bucket from c_l", "to c_l" } };
	const char *why;
	const struct section_polar *p = polars_find(sec, &why);
	struct polar_bucket b;

	if (p == NULL) {
		report_warning(r, "no polars: %s; a wing of it takes its drag from "
		    "the build-up", why);
		return;
	}
	for (int t = 0; t < POLAR_TRANSITIONS; t++) {
		if (!polar_bucket_at(p, (enum polar_transition)t, re, &b))
			continue;
		report_value(r, keys[t][0], labels[t][0], b.cd_min, Q_DRAG_COEFF);
		report_value(r, keys[t][1], labels[t][1], b.cl_at_min, Q_COEFF);
		report_value(r, keys[t][2], labels[t][2], b.cl_lo, Q_COEFF);
		report_value(r, keys[t][3], labels[t][3], b.cl_hi, Q_COEFF);
	}
	report_string(r, "polar_source", "drag from", polars_source(sec));
}

enum cmd_status cmd_section(struct session *s, const struct cmd_call *c)
{
	struct naca_section sec;
	struct report *r;
	char title[64];

	if (!parse_section(s, c->argv[1], &sec))
		return CMD_ERROR;
	snprintf(title, sizeof title, "NACA %s, a %d-digit section:", sec.code,
	    sec.digits);
	r = report_begin(s, title);
	report_shape(r, &sec);
	report_cl_max(s, r, &sec, cmd_number(c, "re", DEFAULT_REYNOLDS));
	report_drag_bucket(r, &sec, cmd_number(c, "re", DEFAULT_REYNOLDS));
	return report_end(r);
}

enum cmd_status cmd_airfoil(struct session *s, const struct cmd_call *c)
{
	static struct airfoil_point pts[AIRFOIL_POINTS_MAX];
	static const char *const keys[] = { "x", "y" };
	static const enum qty q[] = { Q_COORD, Q_COORD };
	struct naca_section sec;
	double n = cmd_number(c, "points", DEFAULT_COORD_POINTS);
	struct report *r;
	char name[32];

	if (!parse_section(s, c->argv[1], &sec))
		return CMD_ERROR;
	if (n != floor(n)) {
		session_errorf(s, "--points must be a whole number, got %g", n);
		return CMD_ERROR;
	}
	airfoil_coordinates(&sec, (int)n, pts);
	if (!session_json(s)) {
		/* Selig's format: the name, then the points, nothing else. */
		session_printf(s, "NACA %s", sec.code);
		for (int i = 0; i < (int)n; i++)
			session_printf(s, "%9.6f %9.6f", pts[i].x, pts[i].y);
		return CMD_OK;
	}
	snprintf(name, sizeof name, "NACA %s", sec.code);
	r = report_begin(s, NULL);
	report_string(r, "name", "name", name);
	report_shape(r, &sec);
	report_table(r, "coordinates", "Coordinates", NULL, NULL, 2, keys, keys,
	    q);
	for (int i = 0; i < (int)n; i++)
		report_row(r, NULL, (const double[]){ pts[i].x, pts[i].y });
	return report_end(r);
}
