/*
 * The plots a face draws live, beside what `plot` draws on command: the
 * same points, from the same functions, so the two never disagree.
 */
#ifndef RBT_PLOTS_H
#define RBT_PLOTS_H

#include <stdbool.h>
#include <stddef.h>

#include "session.h"

struct design;
struct plot;

/* The wing's spanload of design d at the session's conditions, as `plot
 * spanload` draws it (local c_l at the cruise and where the stall starts,
 * and each strip's c_l,max; with landing_flaps, as `--flaps landing`: the
 * clean stall's, the flapped stall's and the flapped c_l,max), into p;
 * false with why when there is none. */
bool plots_spanload(struct session *s, const struct design *d,
    bool landing_flaps, struct plot *p, char *why, size_t size);

#endif
