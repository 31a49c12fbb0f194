/* The analysis's figures by key: see figures.h. */
#include "figures.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "derivatives.h"

/* Which airplanes have a figure. */
enum figure_needs {
	NEEDS_NOTHING,
	NEEDS_ENGINE,           /* a glider has no climb, takeoff or cruise */
	NEEDS_GLIDER,           /* the least sink is a glider's climb */
	NEEDS_FLAPS,
	NEEDS_POSITIVE,         /* 0 where the airplane has none of it */
	NEEDS_FINITE,           /* NAN where it cannot be found */
	NEEDS_SHORT_PERIOD, NEEDS_PHUGOID, NEEDS_ROLL, NEEDS_DUTCH_ROLL,
	NEEDS_SPIRAL, NEEDS_SPIRAL_DYING, NEEDS_SPIRAL_GROWING
};

#define PF(field) offsetof(struct perf_figures, field)

static const struct row {
	const char *key, *label;
	enum figure_kind kind;
	enum perf_figure group;      /* PERF_FIG_COUNT: always found */
	size_t at;                   /* of its double in struct perf_figures */
	double sign;
	enum figure_needs needs;
} rows[] = {
	{ "fuel_kg", "fuel", FK_MASS, PERF_FIG_COUNT, PF(fuel_kg), 1,
	  NEEDS_NOTHING },
	{ "cg_x_m", "centre of mass, aft of the datum", FK_LENGTH,
	  PERF_FIG_COUNT, PF(cg_m), 1, NEEDS_NOTHING },
	{ "neutral_point_x_m", "neutral point, aft of the datum", FK_LENGTH,
	  PERF_FIG_COUNT, PF(neutral_point_m), 1, NEEDS_NOTHING },
	{ "neutral_point_surfaces_x_m", "neutral point, surfaces alone",
	  FK_LENGTH, PERF_FIG_COUNT, PF(stability.x_np_surfaces_m), 1,
	  NEEDS_NOTHING },
	{ "cm_alpha_per_rad", "pitching moment slope", FK_SLOPE,
	  PERF_FIG_COUNT, PF(stability.cm_alpha_per_rad), 1, NEEDS_NOTHING },
	{ "downwash_gradient", "downwash gradient at the tail", FK_COEFF,
	  PERF_FIG_COUNT, PF(stability.downwash_gradient), 1, NEEDS_NOTHING },
	{ "mac_m", "mean aerodynamic chord", FK_LENGTH, PERF_FIG_COUNT,
	  PF(mac_m), 1, NEEDS_NOTHING },
	{ "wing_area_m2", "wing area", FK_AREA, PERF_FIG_COUNT,
	  PF(wing_area_m2), 1, NEEDS_NOTHING },
	{ "span_m", "span", FK_LENGTH, PERF_FIG_COUNT, PF(span_m), 1,
	  NEEDS_NOTHING },
	{ "aspect_ratio", "aspect ratio", FK_RATIO, PERF_FIG_COUNT,
	  PF(aspect_ratio), 1, NEEDS_NOTHING },
	{ "taper", "taper ratio", FK_COEFF, PERF_FIG_COUNT, PF(taper), 1,
	  NEEDS_NOTHING },
	{ "sweep_rad", "quarter-chord sweep", FK_ANGLE, PERF_FIG_COUNT,
	  PF(sweep_qc_rad), 1, NEEDS_NOTHING },
	{ "wing_loading_n_m2", "wing loading", FK_WING_LOADING,
	  PERF_FIG_COUNT, PF(wing_loading_npm2), 1, NEEDS_NOTHING },
	{ "cl_alpha_per_rad", "lift slope, whole airplane", FK_SLOPE,
	  PERF_FIG_LIFT_SLOPE, PF(cl_alpha_per_rad), 1, NEEDS_NOTHING },
	{ "cl_max_clean", "maximum lift coefficient, flaps up", FK_COEFF,
	  PERF_FIG_STALL, PF(cl_max_clean), 1, NEEDS_NOTHING },
	{ "cl_max_flaps", "maximum lift coefficient, landing flaps", FK_COEFF,
	  PERF_FIG_STALL_FLAPS, PF(cl_max_flaps), 1, NEEDS_FLAPS },
	{ "cl_max_wing", "maximum lift coefficient of the wing", FK_COEFF,
	  PERF_FIG_STALL, PF(stall_onset.cl_max), 1, NEEDS_NOTHING },
	{ "best_ld_speed_m_s", "best lift-to-drag speed", FK_SPEED,
	  PERF_FIG_BEST_LD, PF(best_ld_speed_mps), 1, NEEDS_NOTHING },
	{ "best_climb_speed_m_s", "best climb speed", FK_SPEED, PERF_FIG_CLIMB,
	  PF(best_climb_speed_mps), 1, NEEDS_ENGINE },
	{ "min_sink_rate_m_s", "least sink rate", FK_CLIMB, PERF_FIG_CLIMB,
	  PF(best_climb_mps), -1, NEEDS_GLIDER },
	{ "min_sink_speed_m_s", "least sink speed", FK_SPEED, PERF_FIG_CLIMB,
	  PF(best_climb_speed_mps), 1, NEEDS_GLIDER },
	{ "landing_ground_roll_m", "landing ground roll", FK_GROUND,
	  PERF_FIG_LANDING, PF(landing.roll_m), 1, NEEDS_NOTHING },
	{ "touchdown_speed_m_s", "touchdown speed", FK_SPEED, PERF_FIG_LANDING,
	  PF(landing.touchdown_mps), 1, NEEDS_NOTHING },
	{ "takeoff_speed_m_s", "lift-off speed", FK_SPEED, PERF_FIG_TAKEOFF,
	  PF(takeoff_speed_mps), 1, NEEDS_ENGINE },
	{ "absolute_ceiling_m", "absolute ceiling", FK_ALTITUDE,
	  PERF_FIG_ABSOLUTE_CEILING, PF(absolute_ceiling_m), 1, NEEDS_ENGINE },
	{ "crosswind_max_m_s", "largest crosswind on the approach", FK_SPEED,
	  PERF_FIG_CRUISE, PF(crosswind_mps), 1, NEEDS_FINITE },
	{ "power_to_weight_w_kg", "power to weight", FK_POWER_LOADING,
	  PERF_FIG_COUNT, PF(power_to_weight_wpkg), 1, NEEDS_POSITIVE },
	{ "thrust_to_weight", "thrust to weight", FK_COEFF, PERF_FIG_COUNT,
	  PF(thrust_to_weight), 1, NEEDS_POSITIVE },
	{ "cruise_speed_m_s", "cruise true airspeed", FK_SPEED,
	  PERF_FIG_CRUISE, PF(cruise_speed_mps), 1, NEEDS_NOTHING },
	{ "cruise_mach", "cruise Mach number", FK_MACH, PERF_FIG_CRUISE,
	  PF(cruise_mach), 1, NEEDS_NOTHING },
	{ "cruise_wing_cf", "skin-friction coefficient of the wing",
	  FK_DRAG_COEFF, PERF_FIG_CRUISE_CF, PF(cruise_wing_cf), 1,
	  NEEDS_NOTHING },
	{ "span_efficiency", "span efficiency of the wing", FK_COEFF,
	  PERF_FIG_CRUISE, PF(span_efficiency), 1, NEEDS_NOTHING },
	{ "oswald_e", "Oswald factor", FK_COEFF, PERF_FIG_CRUISE,
	  PF(drag.oswald), 1, NEEDS_NOTHING },
	{ "reserve_fuel_kg", "reserve fuel", FK_MASS, PERF_FIG_RANGE_RESERVE,
	  PF(reserve_fuel_kg), 1, NEEDS_ENGINE },
	{ "endurance_speed_m_s", "endurance speed", FK_SPEED,
	  PERF_FIG_ENDURANCE, PF(endurance_speed_mps), 1, NEEDS_ENGINE },
	{ "min_power_speed_m_s", "least-power speed", FK_SPEED,
	  PERF_FIG_ENDURANCE, PF(min_power_speed_mps), 1, NEEDS_ENGINE },
	{ "yaw_moment_beta_bodies_per_rad", "C_n_beta of the bodies",
	  FK_DERIV, PERF_FIG_CRUISE, PF(cn_beta_bodies), 1, NEEDS_NOTHING },
	{ "side_force_beta_bodies_per_rad", "C_Y_beta of the bodies",
	  FK_DERIV, PERF_FIG_CRUISE, PF(cy_beta_bodies), 1, NEEDS_NOTHING },
	{ "roll_moment_beta_bodies_per_rad", "C_l_beta of the wing's height "
	  "on the body", FK_DERIV, PERF_FIG_CRUISE, PF(cl_beta_bodies), 1,
	  NEEDS_NOTHING },
	{ "short_period_frequency_rad_s", "short period, natural frequency",
	  FK_FREQ, PERF_FIG_MODES, PF(modes.short_period_frequency_rad_s), 1,
	  NEEDS_SHORT_PERIOD },
	{ "short_period_damping", "short period, damping ratio", FK_COEFF,
	  PERF_FIG_MODES, PF(modes.short_period_damping), 1,
	  NEEDS_SHORT_PERIOD },
	{ "phugoid_period_s", "phugoid, period", FK_TIME, PERF_FIG_MODES,
	  PF(modes.phugoid_period_s), 1, NEEDS_PHUGOID },
	{ "phugoid_damping", "phugoid, damping ratio", FK_COEFF,
	  PERF_FIG_MODES, PF(modes.phugoid_damping), 1, NEEDS_PHUGOID },
	{ "roll_time_constant_s", "roll subsidence, time constant", FK_TIME,
	  PERF_FIG_MODES, PF(modes.roll_time_constant_s), 1, NEEDS_ROLL },
	{ "spiral_rate_per_s", "spiral, its rate (above 0 a bank grows)",
	  FK_RATE, PERF_FIG_MODES, PF(modes.spiral_root_per_s), 1,
	  NEEDS_SPIRAL },
	{ "spiral_time_to_half_s", "spiral, time to half", FK_TIME,
	  PERF_FIG_MODES, PF(modes.spiral_time_to_half_s), 1,
	  NEEDS_SPIRAL_DYING },
	{ "spiral_time_to_double_s", "spiral, time to double", FK_TIME,
	  PERF_FIG_MODES, PF(modes.spiral_time_to_double_s), 1,
	  NEEDS_SPIRAL_GROWING },
	{ "dutch_roll_period_s", "dutch roll, period", FK_TIME,
	  PERF_FIG_MODES, PF(modes.dutch_roll_period_s), 1, NEEDS_DUTCH_ROLL },
	{ "dutch_roll_damping", "dutch roll, damping ratio", FK_COEFF,
	  PERF_FIG_MODES, PF(modes.dutch_roll_damping), 1, NEEDS_DUTCH_ROLL },
};

#define N_ROWS ((int)(sizeof rows / sizeof rows[0]))

/* The stability derivatives follow the rows, from their own table. */
int analysis_figure_count(void)
{
	size_t n;

	derivative_rows(&n);
	return N_ROWS + (int)n;
}

static const struct derivative_row *derivative_at(int i)
{
	size_t n;
	const struct derivative_row *d = derivative_rows(&n);

	return i >= N_ROWS && (size_t)(i - N_ROWS) < n ? &d[i - N_ROWS] : NULL;
}

const char *analysis_figure_key(int i)
{
	return i < N_ROWS ? rows[i].key : derivative_at(i)->key;
}

const char *analysis_figure_label(int i)
{
	return i < N_ROWS ? rows[i].label : derivative_at(i)->label;
}

enum figure_kind analysis_figure_kind(int i)
{
	return i < N_ROWS ? rows[i].kind : FK_DERIV;
}

int analysis_figure_of(const char *key)
{
	int n = analysis_figure_count();

	for (int i = 0; i < n; i++)
		if (strcmp(analysis_figure_key(i), key) == 0)
			return i;
	return -1;
}

void figure_kind_limits(enum figure_kind k, double *min, double *max,
    const char **unit, const char **why)
{
	static const struct {
		double min, max;
		const char *unit, *why;
	} limits[FK_KIND_COUNT] = {
		[FK_SPEED] = { 0.0, 300.0, "m/s", "the analysis searches speeds "
			"below Mach 0.88, 300 m/s at sea level" },
		[FK_CLIMB] = { 0.0, 300.0, "m/s", "no airplane climbs or sinks "
			"faster than it flies" },
		[FK_GROUND] = { 0.0, 50000.0, "m", "the autopilot flies for at "
			"most five minutes on the ground" },
		[FK_ALTITUDE] = { 0.0, PERF_CEILING_TOP_M, "m", "the search stops "
			"below the model's atmosphere's top" },
		[FK_LENGTH] = { -1000.0, 1000.0, "m", "no airplane is a kilometre "
			"long" },
		[FK_AREA] = { 0.0, 10000.0, "m2", "ten times the largest wing "
			"built" },
		[FK_MASS] = { 0.0, 1e6, "kg", "more than the heaviest airplane "
			"flown, 640 t" },
		[FK_TIME] = { 0.0, 1e5, "s", "more than a day" },
		[FK_COEFF] = { -100.0, 100.0, "", "far beyond any airplane's" },
		[FK_RATIO] = { 0.0, 1000.0, "", "far beyond any airplane's" },
		[FK_DRAG_COEFF] = { 0.0, 1.0, "", "thirty times a trainer's" },
		[FK_DERIV] = { -100.0, 100.0, "per rad", "far beyond any "
			"airplane's" },
		[FK_SLOPE] = { -100.0, 100.0, "per rad", "far beyond any "
			"airplane's" },
		[FK_ANGLE] = { -M_PI, M_PI, "rad", "half a turn either way" },
		[FK_FREQ] = { 0.0, 1000.0, "rad/s", "far beyond any airplane's" },
		[FK_WING_LOADING] = { 0.0, 1e5, "N/m2", "ten times an airliner's" },
		[FK_POWER_LOADING] = { 0.0, 1e5, "W/kg", "far beyond any engine's" },
		[FK_MACH] = { 0.0, 1.0, "", "the analysis stays below Mach 1" },
		[FK_RATE] = { -100.0, 100.0, "1/s", "far beyond any airplane's" },
	};

	*min = limits[k].min;
	*max = limits[k].max;
	*unit = limits[k].unit;
	*why = limits[k].why;
}

/* Whether airplane a, with figures f, has figure row r at all. */
static bool has(const struct row *r, const struct perf_figures *f,
    const struct airplane_def *a, double v)
{
	const struct modes *m = &f->modes;

	switch (r->needs) {
	case NEEDS_NOTHING:
		return true;
	case NEEDS_ENGINE:
		return a->n_engines > 0;
	case NEEDS_GLIDER:
		return a->n_engines == 0;
	case NEEDS_FLAPS:
		return a->lattice.flap_kind != FLAP_NONE;
	case NEEDS_POSITIVE:
		return v > 0.0;
	case NEEDS_FINITE:
		return isfinite(v);
	case NEEDS_SHORT_PERIOD:
		return m->short_period;
	case NEEDS_PHUGOID:
		return m->phugoid;
	case NEEDS_ROLL:
		return m->roll;
	case NEEDS_DUTCH_ROLL:
		return m->dutch_roll;
	case NEEDS_SPIRAL:
		return m->spiral;
	case NEEDS_SPIRAL_DYING:
		return m->spiral && m->spiral_root_per_s < 0.0;
	case NEEDS_SPIRAL_GROWING:
		return m->spiral && m->spiral_root_per_s > 0.0;
	}
	return false;
}

double analysis_figure_value(int i, const struct perf_figures *f,
    const struct airplane_def *a, bool *known, enum perf_figure *group)
{
	const struct derivative_row *d;
	double v;

	*known = false;
	*group = PERF_FIG_CRUISE;     /* the derivatives are the cruise's */
	if (i >= 0 && i < N_ROWS) {
		memcpy(&v, (const char *)f + rows[i].at, sizeof v);
		v *= rows[i].sign;
		*group = rows[i].group;
		*known = has(&rows[i], f, a, v);
		return *known ? v : NAN;
	}
	if ((d = derivative_at(i)) == NULL)
		return NAN;
	*known = true;
	return derivative_value(d, f);
}
