/*
 * What one step of each parameter does to the figures that matter: the
 * finite differences `sensitivity` says, found on the design as it is, at
 * the session's conditions (or a command's options over them). Faces may
 * read it to show what a slider's step does.
 */
#ifndef RBT_SENSITIVITY_H
#define RBT_SENSITIVITY_H

#include <stdbool.h>

#include "command.h"
#include "../mission/mission.h"
#include "../model/design.h"
#include "../physics/perf.h"

#define SENSITIVITY_KNOBS_MAX 256

/* One parameter stepped: which, its value, its step and the change of
 * each figure. */
struct sensitivity_knob {
	int part;                     /* index in the design */
	int panel;                    /* from 0 (both sides); -1 the part's */
	const struct design_param *param;
	double value, step, lo, hi;   /* in its unit; lo and hi the range */
	double h;                     /* the step taken: -step at the top */
	double change[MISSION_REQUIREMENTS_MAX];   /* SI, of each figure */
	double rank;                  /* its largest change, relative */
	bool found;                   /* some figure could be found */
};

struct sensitivity {
	int n_figures;
	enum req_figure figures[MISSION_REQUIREMENTS_MAX];
	double base[MISSION_REQUIREMENTS_MAX];    /* SI; NAN: not found */
	struct perf_conditions conditions;
	int n_knobs;
	struct sensitivity_knob knobs[SENSITIVITY_KNOBS_MAX];
};

/* Every parameter of d the mission on (when mission is true and one is
 * on; else the design) lets change, each stepped once (a tenth of the mission's range, else the
 * slider's step: design_param_step()), against figure only (-1: the
 * mission's required figures, else the headline's), largest first; c's
 * options over the session's conditions (c may be NULL). False, said,
 * for an option d cannot take. */
bool sensitivity_find(struct session *s, const struct cmd_call *c,
    const struct design *d, int only, bool mission, struct sensitivity *out);

/* In a knob's panel: every panel at once, moved as `set --panel all
 * --together` moves them. */
#define SENSITIVITY_ALL_PANELS (-2)

/* What one step of parameter q of d's part (on panel, from 0; -1 the
 * part's own; SENSITIVITY_ALL_PANELS) does to figure f at the session's
 * conditions: the step taken into *h (down at the top of the range) and
 * the change (SI) into *change; false when it cannot be found. */
bool sensitivity_step(struct session *s, const struct design *d, int part,
    int panel, const struct design_param *q, double step, enum req_figure f,
    double *h, double *change);
/* The same in words for the figure of key (mission_figure_from_key()),
 * for a designer's cell (the step in its slider's unit, the change in s's
 * units as symbols): "step +0.1 m: stall speed -0.21 m/s", "step -1 deg:
 * stall speed unchanged" (as shown); false when it cannot be found. */
bool sensitivity_step_words(struct session *s, const struct design *d,
    int part, int panel, const struct design_param *q, double step,
    const char *key, char *buf, size_t size);

#endif
