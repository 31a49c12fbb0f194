/* Judging designs against requirements: see require.h. */
#include "require.h"

#include <math.h>
#include <string.h>

#include "../physics/mass.h"
#include "../physics/perf.h"
#include "../physics/pilot.h"
#include "../physics/stability.h"
#include "figures.h"

#define CLIMB_REACHED_M 10.0          /* within this of the height asked */
#define CLIMB_PITCH_RAD (8.0 * M_PI / 180.0)

bool mission_meets(const struct requirement *r, double v)
{
	if (!isfinite(v))
		return false;
	switch (r->compare) {
	case REQ_AT_MOST:
		return v <= r->value;
	case REQ_AT_LEAST:
		return v >= r->value;
	case REQ_BETWEEN:
		break;
	}
	return v >= r->value && v <= r->value2;
}

bool mission_in_flight(enum req_figure f)
{
	return f == REQ_CLIMB_TIME || f == REQ_TAKEOFF_ROLL ||
	    f == REQ_BANK_DRIFT;
}

#define DRIFT_TIME_S 20.0

/* The bank (rad, its size) 20 s after the ailerons are let go, from wings
 * level and trimmed at the cruise speed and altitude, the pitch autopilot
 * holding the attitude: what an asymmetric airplane does by itself. */
static double bank_drift(const struct airplane_def *a,
    const struct clmax_table *t, const struct perf_figures *f,
    const struct requirement *r, const struct perf_conditions *c)
{
	static struct flight_sim sim;
	struct flight_start start;

	memset(&start, 0, sizeof start);
	start.rough_surface = c->rough_surface;
	start.airborne = true;
	start.field_elevation_m = r->field_m;
	start.isa_offset_k = r->isa_dt_k;
	start.altitude_m = r->field_m + (r->altitude_m > 0.0 ? r->altitude_m :
	    1000.0);
	start.airspeed_mps = r->speed_m_s > 0.0 ? r->speed_m_s :
	    fmax(f->best_ld_speed_mps, 1.3 * f->stall_speed_mps);
	if (flight_init(&sim, a, t, &start) != PHYS_OK)
		return NAN;
	flight_let_go(&sim, false, true, true);
	flight_run_until(&sim, DRIFT_TIME_S);
	return sim.s.end == FLIGHT_RUNNING || sim.s.end == FLIGHT_STOPPED ?
	    fabs(sim.s.phi_rad) : M_PI;
}

/* Seconds from brakes off to within CLIMB_REACHED_M of height_m above the
 * field, flown by the climb-out autopilot at full throttle from the
 * takeoff flaps (up once clear of the ground); NAN when not within the
 * limit. */
static double climb_time(const struct airplane_def *a,
    const struct clmax_table *t, const struct requirement *r,
    const struct perf_conditions *c)
{
	static struct flight_sim sim;
	struct flight_start start;
	struct pilot_plan plan = { .climb_throttle = 1.0,
		.climb_pitch_rad = CLIMB_PITCH_RAD, .level_off = true,
		.flaps_up_when_clear = true };

	memset(&start, 0, sizeof start);
	start.flap_setting = c->takeoff_flap_setting;
	start.rough_surface = c->rough_surface;
	start.field_elevation_m = r->field_m;
	start.isa_offset_k = r->isa_dt_k;
	plan.cruise_altitude_m = r->field_m + r->altitude_m;
	if (flight_init(&sim, a, t, &start) != PHYS_OK)
		return NAN;
	while (sim.s.end == FLIGHT_RUNNING && sim.s.t_s < MISSION_CLIMB_TIME_LIMIT_S) {
		pilot_fly(&sim, &plan);
		flight_step(&sim);
		if (sim.s.altitude_m >= plan.cruise_altitude_m - CLIMB_REACHED_M)
			return sim.s.t_s;
	}
	return NAN;
}

/* The figure fig of f, and the group that says whether it was found
 * (PERF_FIG_COUNT: always, as the mass and balance are). known false for a
 * figure that is flown, not analysed. */
static double figure_of(const struct perf_figures *f,
    const struct airplane_def *a, enum req_figure fig, bool *known,
    enum perf_figure *group)
{
	double sm;

	*known = true;
	*group = PERF_FIG_COUNT;
	switch (fig) {
	case REQ_STALL_SPEED:
		*group = PERF_FIG_STALL;
		return f->stall_speed_mps;
	case REQ_STALL_SPEED_FLAPS:
		*group = PERF_FIG_STALL_FLAPS;
		return f->stall_speed_flaps_mps;
	case REQ_TAKEOFF_ROLL:
		*group = PERF_FIG_TAKEOFF;
		return f->takeoff_roll_m;
	case REQ_CLIMB_RATE:
		*group = PERF_FIG_CLIMB;
		return f->best_climb_mps;
	case REQ_MAX_SPEED:
		*group = PERF_FIG_MAX_SPEED;
		return f->max_speed_mps;
	case REQ_BEST_LD:
		*group = PERF_FIG_BEST_LD;
		return f->best_ld;
	case REQ_RANGE:
		*group = PERF_FIG_RANGE;
		return f->range_m;
	case REQ_RANGE_RESERVE:
		*group = PERF_FIG_RANGE_RESERVE;
		return f->range_reserve_m;
	case REQ_ENDURANCE:
		*group = PERF_FIG_ENDURANCE;
		return f->endurance_s;
	case REQ_CRUISE_CL:
		*group = PERF_FIG_CRUISE;
		return f->cruise_cl;
	case REQ_STATIC_MARGIN:
		return f->static_margin;
	case REQ_STATIC_MARGIN_EMPTY:
		/* With no fuel to burn, the margin as loaded is the dry one. */
		return stab_margin_dry(a, &sm) == PHYS_OK ? sm : f->static_margin;
	case REQ_CRITICAL_MACH:
		*group = PERF_FIG_CRITICAL_MACH;
		return f->critical_mach;
	case REQ_MASS:
		return f->mass_kg;
	case REQ_CD0:
		*group = PERF_FIG_CRUISE;
		return f->drag.parasite;
	case REQ_STALL_ONSET:
		*group = PERF_FIG_STALL;
		return f->stall_onset.eta;
	case REQ_STALL_REYNOLDS:
		*group = PERF_FIG_STALL;
		return f->stall_reynolds;
	case REQ_LANDING_DISTANCE:
		*group = PERF_FIG_LANDING;
		return f->landing.distance_m;
	case REQ_SERVICE_CEILING:
		*group = PERF_FIG_CEILING;
		return f->service_ceiling_m;
	case REQ_TAKEOFF_DISTANCE:
		*group = PERF_FIG_TAKEOFF_DISTANCE;
		return f->takeoff_distance_m;
	case REQ_CRUISE_REYNOLDS:
		/* From the cruise speed alone, found whenever it trims. */
		*group = PERF_FIG_BEST_LD;
		return f->cruise_reynolds;
	case REQ_CLIMB_TIME:
	case REQ_BANK_DRIFT:
	case REQ_FIGURE_COUNT:
		break;
	}
	if ((int)fig >= REQ_FIGURE_COUNT)
		return analysis_figure_value((int)fig - REQ_FIGURE_COUNT, f, a,
		    known, group);
	*known = false;
	return NAN;
}

double mission_figure_value(enum req_figure fig, const struct perf_figures *f,
    const struct airplane_def *a)
{
	enum perf_figure group;
	bool known;
	double v = figure_of(f, a, fig, &known, &group);

	if (!known || (group != PERF_FIG_COUNT && !perf_found(f, group)) ||
	    !isfinite(v))
		return NAN;
	return v;
}

int mission_judge(const struct mission *m, const struct design *d,
    const struct clmax_table *table, struct req_result *out)
{
	static struct perf_figures f;
	struct airplane_def a;
	char err[256];
	int met = 0;
	bool airplane = table != NULL &&
	    design_to_airplane(d, &a, NULL, err, sizeof err);

	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *r = &m->requirements[i];
		struct perf_conditions c;
		struct req_result res = { false, NAN, false, PERF_FOUND };
		enum perf_figure group;
		design_conditions(d, &c);
		if (r->altitude_m > 0.0 && r->figure != REQ_CLIMB_TIME)
			c.cruise_altitude_m = r->altitude_m;
		c.cruise_speed_mps = r->speed_m_s;
		c.isa_offset_k = r->isa_dt_k;
		c.field_elevation_m = r->field_m;
		if (r->surface_stated)
			c.rough_surface = r->rough_surface;
		if (airplane)
			mass_load_to(&a, r->mass_stated ? r->mass_kg :
			    design_max_takeoff_mass(d));
		if (airplane && r->figure == REQ_CLIMB_TIME) {
			res.value = climb_time(&a, table, r, &c);
			res.known = isfinite(res.value);
		} else if (airplane && r->figure == REQ_BANK_DRIFT) {
			if (perf_figures(&a, table, &c, &f) == PHYS_OK) {
				if (f.trimmable)
					res.value = bank_drift(&a, table, &f, r, &c);
				else
					res.missing = f.why_untrimmable;
			}
			res.known = isfinite(res.value);
		} else if (airplane && perf_figures(&a, table, &c, &f) == PHYS_OK) {
			/* A figure that cannot be found is not known, whatever the
			 * 0 in its place would say against the bound. */
			res.value = figure_of(&f, &a, r->figure, &res.known, &group);
			if (group != PERF_FIG_COUNT && !perf_found(&f, group))
				res.missing = f.missing[group];
			res.known = res.known && res.missing == PERF_FOUND &&
			    isfinite(res.value);
			if (!res.known)
				res.value = NAN;
		}
		res.met = res.known && mission_meets(r, res.value);
		met += res.met;
		out[i] = res;
	}
	return met;
}
