/*
 * The figures of the analysis a requirement may name beyond those
 * require.c works out itself (the flown ones, the margin with the tanks
 * empty): every other number `analyze --json` gives, by the same key, read
 * from the same performance figures, so a requirement and the analysis
 * never disagree (tests/test_command.c holds them to each other).
 */
#ifndef RBT_FIGURES_H
#define RBT_FIGURES_H

#include <stdbool.h>

#include "../physics/airplane.h"
#include "../physics/perf.h"

/* What a figure measures, for its units and for the limits a requirement
 * may set on it. */
enum figure_kind {
	FK_SPEED, FK_CLIMB, FK_GROUND, FK_ALTITUDE, FK_LENGTH, FK_AREA,
	FK_MASS, FK_TIME, FK_COEFF, FK_RATIO, FK_DRAG_COEFF, FK_DERIV,
	FK_SLOPE, FK_ANGLE, FK_FREQ, FK_WING_LOADING, FK_POWER_LOADING,
	FK_MACH, FK_RATE, FK_KIND_COUNT
};

/* How many there are; figure i's key, label and kind (i from 0). */
int analysis_figure_count(void);
const char *analysis_figure_key(int i);
const char *analysis_figure_label(int i);
enum figure_kind analysis_figure_kind(int i);

/* The index of key, or -1. */
int analysis_figure_of(const char *key);

/* The limits any airplane's figure of kind k lies within (SI), its unit
 * ("" for none) and why, for the loader's error. */
void figure_kind_limits(enum figure_kind k, double *min, double *max,
    const char **unit, const char **why);

/* Figure i of airplane a in figures f, and the group of f that must be
 * found for it (PERF_FIG_COUNT: always); known false when a has no such
 * figure (a glider's top speed, a mode that does not exist at the trim). */
double analysis_figure_value(int i, const struct perf_figures *f,
    const struct airplane_def *a, bool *known, enum perf_figure *group);

#endif
