/*
 * Judging a design against a mission's requirements: each figure worked
 * out by the same functions as `analyze` (the performance figures, the
 * neutral point with the tanks empty) or flown by the autopilot in the same
 * simulator (the time to climb), at the requirement's own conditions.
 * Values are SI; saying them in the player's units is the game's part.
 */
#ifndef RBT_REQUIRE_H
#define RBT_REQUIRE_H

#include <stdbool.h>

#include "../physics/clmax.h"
#include "../physics/perf.h"
#include "mission.h"

/* A climb not done within this long (s) of brakes off has no time. */
#define MISSION_CLIMB_TIME_LIMIT_S 1800.0

struct req_result {
	bool known;       /* the figure exists for this design */
	double value;     /* SI */
	bool met;         /* never when not known */
	enum perf_missing missing;   /* why an analysis figure is not known
	                  * (PERF_FOUND when it is, or when the design is not an
	                  * airplane or the figure is flown) */
};

/* Judges design d against every requirement of m into out (room for
 * m->n_requirements); the number met. A design that is not an airplane
 * yet, or no table (NULL), meets none, each with known false. */
int mission_judge(const struct mission *m, const struct design *d,
    const struct clmax_table *table, struct req_result *out);

/* Figure fig of airplane a (its figures f, at their conditions): NAN when
 * it is not found, or not one the analysis gives (the flown ones). */
double mission_figure_value(enum req_figure fig, const struct perf_figures *f,
    const struct airplane_def *a);

/* Whether value meets r (its comparison and bound or bounds). */
bool mission_meets(const struct requirement *r, double value);

/* Whether a requirement is checked in flight, not by analysis. */
bool mission_in_flight(enum req_figure f);

#endif
