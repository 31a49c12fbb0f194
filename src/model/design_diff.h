/*
 * What differs between two designs, value by value: each part matched by
 * its id, each panel by its place, the operations and stated inertias.
 * `compare` and `diff` say them; the walk is here so that every face reads
 * the same list. No I/O.
 */
#ifndef RBT_DESIGN_DIFF_H
#define RBT_DESIGN_DIFF_H

#include <stdbool.h>

#include "design.h"

enum design_diff_what {
	DIFF_PART_ONLY_A,   /* a part only the first design has */
	DIFF_PART_ONLY_B,   /* a part only the second has */
	DIFF_VALUE,         /* a number of the parameter table, of a part or a
	                     * panel */
	DIFF_WORD,          /* a setting in words: section, flap, shapes... */
	DIFF_PANELS,        /* how many panels a side has */
	DIFF_OPERATION,     /* how the design is flown (design.h) */
	DIFF_INERTIA        /* a stated moment of inertia */
};

struct design_diff {
	enum design_diff_what what;
	const char *part;       /* its id; "" for the design's own */
	const char *part_name;  /* its name in the design that has it */
	int side;               /* enum side, or -1: both sides alike */
	int panel;              /* from 1; 0 for the part's own values */
	const char *key;        /* in files and `set`: "span_m", "naca" */
	const char *label;      /* in sentences: "span" */
	const char *unit;       /* "m", "" for a pure number or words */
	double a, b;            /* the values (NAN: none, or words) */
	const char *a_text, *b_text;   /* words; NULL for numbers */
	/* A surface's mass that only follows its area (the wing's structure
	 * growing with it), which no budget counts as a change. */
	bool follows_area;
};

/* Calls each(user, diff) for every difference from a to b, in the order
 * of b's parts (then the parts only a has), and returns how many. */
int design_diff(const struct design *a, const struct design *b,
    void (*each)(void *user, const struct design_diff *diff), void *user);

#endif
