/*
 * Plots in a character grid: one or more series of (x, y) points on shared
 * axes with their ranges written at the ends, and horizontal bars. Each has
 * a describe counterpart in sentences: where each series starts and ends,
 * its highest and lowest points. ASCII only, no curses.
 */
#ifndef RBT_PLOT_H
#define RBT_PLOT_H

#include <stddef.h>

#include "grid.h"

#define PLOT_SERIES_MAX 4
#define PLOT_POINTS_MAX 256
#define PLOT_BARS_MAX 24

struct plot_series {
	const char *name;           /* "power required" */
	char mark;                  /* '*', '+', ... */
	int n;
	double x[PLOT_POINTS_MAX], y[PLOT_POINTS_MAX];
};

struct plot {
	const char *title;
	const char *x_label, *y_label;   /* with their units: "speed (m/s)" */
	int n_series;
	struct plot_series series[PLOT_SERIES_MAX];
	double x_mark;              /* a vertical line there (NaN: none) */
	/* The least span an axis shows, from its lowest value up (0: the
	 * data's own): a flight's first metres are not drawn at a scale of
	 * millimetres. */
	double x_span_min, y_span_min;
	const char *x_mark_name;    /* what it is: "stall" */
	char note[512];             /* what carries the lesson, said after the
	                             * series ("They cross at ...: the top
	                             * speed."), or "" */
};

/* Draws p into g: the y axis on the left with its range, the x axis at the
 * bottom with its range, each series with its mark. Non-finite points are
 * skipped. */
void render_plot(struct grid *g, const struct plot *p);
void describe_plot(const struct plot *p, char *buf, size_t size);

struct bars {
	const char *title;
	const char *unit;           /* of the values: "" for coefficients */
	int n;
	const char *names[PLOT_BARS_MAX];
	double values[PLOT_BARS_MAX];
};

/* Horizontal bars, names on the left, the longest bar filling the width. */
void render_bars(struct grid *g, const struct bars *b);
void describe_bars(const struct bars *b, char *buf, size_t size);

#endif
