/*
 * The open design's key figures as short labelled rows, each with a cue in
 * words when it is in trouble ("UNSTABLE"), and the `why` figure that
 * explains it: what the hangar's live figures panel shows after every
 * change. The values are in the session's units, as symbols whatever the
 * speech setting: cells that must fit (a screen reader has the text
 * mode).
 */
#ifndef RBT_SUMMARY_H
#define RBT_SUMMARY_H

#include <stddef.h>

#include "session.h"

#define SUMMARY_ROWS_MAX 20

struct summary_row {
	const char *label;      /* "stall speed" */
	char value[48];         /* "24.6 m/s" */
	const char *cue;        /* NULL, or the trouble in a word or two */
	const char *why;        /* the `why` figure, or NULL */
	char missing[200];      /* "" or, when the figure cannot be found
	                         * (its value says "not found"), why in words:
	                         * the same as `analyze` says */
	char was[48];           /* "" or, for the hangar's comparison, the
	                         * value in the design compared with where it
	                         * differs */
};

/* Which figures: the hangar's, or those a designer of a wing or tail, or
 * of a fuselage, watches. */
enum summary_set { SUMMARY_HANGAR, SUMMARY_SURFACE, SUMMARY_BODY,
	SUMMARY_SURFACE_FLAPS   /* the surface's with its flaps down: the
	                         * landing flaps' C_L,max and stall speed */
};

/* The rows of design d (NULL: the open one). 0 with the reason in why
 * when there is none to show (no design, not an airplane yet). */
int summary_rows(struct session *s, const struct design *d,
    struct summary_row *rows, char *why, size_t why_size);
int summary_rows_of(struct session *s, const struct design *d,
    enum summary_set set, struct summary_row *rows, char *why,
    size_t why_size);

/* The key of `analyze` (and of `mission figures`) row r shows, or NULL
 * for a row that is not one figure ("trim", "engine", "day"). */
const char *summary_key_of(const struct summary_row *r);

#endif
