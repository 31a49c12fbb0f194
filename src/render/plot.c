/* Plots: see plot.h. */
#include "plot.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "../model/numbers.h"

#define LEFT 9                  /* columns for the y axis's numbers */

/* v in four significant figures, plain digits (numbers.h), in one of a few
 * buffers used in turn: enough for one sentence's numbers. */
static const char *n4(double v)
{
	static char bufs[10][32];
	static int next;
	char *b = bufs[next++ % 10];

	numbers_plain(v, 4, b, sizeof bufs[0]);
	return b;
}

/* v for an axis, in at most width characters: plain digits to four
 * figures, fewer when they do not fit, else in the exponent's form. */
static void axis_number(double v, int width, char *buf, size_t size)
{
	for (int figures = 4; figures >= 2; figures--) {
		numbers_plain(v, figures, buf, size);
		if ((int)strlen(buf) <= width)
			return;
	}
	snprintf(buf, size, "%.3g", v);
	if ((int)strlen(buf) > width)
		snprintf(buf, size, "%.1g", v);
}

static void add(char *buf, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void add(char *buf, size_t size, const char *fmt, ...)
{
	size_t n = strlen(buf);
	va_list ap;

	if (n >= size)
		return;
	va_start(ap, fmt);
	vsnprintf(buf + n, size - n, fmt, ap);
	va_end(ap);
}

static void ranges(const struct plot *p, double *x0, double *x1, double *y0,
    double *y1)
{
	*x0 = *y0 = INFINITY;
	*x1 = *y1 = -INFINITY;
	for (int s = 0; s < p->n_series; s++)
		for (int i = 0; i < p->series[s].n; i++) {
			double x = p->series[s].x[i], y = p->series[s].y[i];
			if (!isfinite(x) || !isfinite(y))
				continue;
			*x0 = fmin(*x0, x);
			*x1 = fmax(*x1, x);
			*y0 = fmin(*y0, y);
			*y1 = fmax(*y1, y);
		}
	if (*x1 - *x0 < p->x_span_min)
		*x1 = *x0 + p->x_span_min;
	if (*y1 - *y0 < p->y_span_min)
		*y1 = *y0 + p->y_span_min;
	if (*x1 <= *x0)
		*x1 = *x0 + 1.0;
	if (*y1 <= *y0)
		*y1 = *y0 + 1.0;
}

void render_plot(struct grid *g, const struct plot *p)
{
	double x0, x1, y0, y1;
	int w = g->w - LEFT - 1, h = g->h - 3;
	char num[32];

	grid_clear(g);
	ranges(p, &x0, &x1, &y0, &y1);
	if (w < 4 || h < 3 || !isfinite(x0)) {
		grid_text(g, 0, 0, "(nothing to plot)");
		return;
	}
	/* Axes and their ranges. */
	grid_line(g, LEFT, 0, LEFT, h, '|');
	grid_line(g, LEFT, h, LEFT + w, h, '-');
	grid_put(g, LEFT, h, '+');
	axis_number(y1, LEFT - 1, num, sizeof num);
	grid_text(g, LEFT - 1 - (int)strlen(num), 0, num);
	axis_number(y0, LEFT - 1, num, sizeof num);
	grid_text(g, LEFT - 1 - (int)strlen(num), h, num);
	{
		/* The x axis: its ends' numbers, and its name between them only
		 * where it fits clear of both. */
		char hi[32];
		int label = (int)strlen(p->x_label), at = LEFT + w / 2 - label / 2;
		axis_number(x0, w / 3, num, sizeof num);
		axis_number(x1, w / 3, hi, sizeof hi);
		grid_text(g, LEFT, h + 1, num);
		grid_text(g, LEFT + w - (int)strlen(hi) + 1, h + 1, hi);
		if (at > LEFT + (int)strlen(num) && at + label < LEFT + w -
		    (int)strlen(hi) + 1)
			grid_text(g, at, h + 1, p->x_label);
	}
	grid_text(g, 0, h + 2, p->y_label);
	if (isfinite(p->x_mark) && p->x_mark >= x0 && p->x_mark <= x1) {
		int x = LEFT + (int)lround((p->x_mark - x0) / (x1 - x0) * w);
		grid_line(g, x, 0, x, h - 1, ':');
	}
	for (int s = 0; s < p->n_series; s++)
		for (int i = 0; i < p->series[s].n; i++) {
			double x = p->series[s].x[i], y = p->series[s].y[i];
			if (!isfinite(x) || !isfinite(y))
				continue;
			grid_put(g, LEFT + (int)lround((x - x0) / (x1 - x0) * w),
			    h - (int)lround((y - y0) / (y1 - y0) * h),
			    p->series[s].mark);
		}
	/* The legend, after the y axis's label under the plot, where no
	 * point can hide it. */
	{
		int x = (int)strlen(p->y_label) + 3;
		for (int s = 0; s < p->n_series; s++) {
			char key[64];
			snprintf(key, sizeof key, "%c %s", p->series[s].mark,
			    p->series[s].name);
			grid_text(g, x, h + 2, key);
			x += (int)strlen(key) + 3;
		}
	}
}

/* The unit an axis's label ends with, "speed (m/s)": "m/s"; "" for none. */
static void axis_unit(const char *label, char *buf, size_t size)
{
	const char *open = strrchr(label, '(');
	size_t n = strlen(label);

	buf[0] = '\0';
	if (open != NULL && n > 0 && label[n - 1] == ')')
		snprintf(buf, size, "%.*s", (int)(label + n - 1 - open - 1),
		    open + 1);
}

/* v as n4() writes it, then its unit if it has one. */
static const char *with_unit(double v, const char *unit)
{
	static char bufs[10][64];
	static int next;
	char *b = bufs[next++ % 10];

	snprintf(b, sizeof bufs[0], "%s%s%s", n4(v), unit[0] ? " " : "", unit);
	return b;
}

void describe_plot(const struct plot *p, char *buf, size_t size)
{
	char xu[32], yu[32];

	axis_unit(p->x_label, xu, sizeof xu);
	axis_unit(p->y_label, yu, sizeof yu);
	buf[0] = '\0';
	add(buf, size, "%s: %s across, %s up.", p->title, p->x_label,
	    p->y_label);
	for (int s = 0; s < p->n_series; s++) {
		const struct plot_series *r = &p->series[s];
		int first = -1, last = -1, hi = -1, lo = -1;
		for (int i = 0; i < r->n; i++) {
			if (!isfinite(r->x[i]) || !isfinite(r->y[i]))
				continue;
			if (first < 0)
				first = i;
			last = i;
			if (hi < 0 || r->y[i] > r->y[hi])
				hi = i;
			if (lo < 0 || r->y[i] < r->y[lo])
				lo = i;
		}
		if (first < 0)
			continue;
		if (first == last) {
			add(buf, size, " %s (%c): %s at %s.", r->name, r->mark,
			    with_unit(r->y[first], yu), with_unit(r->x[first], xu));
			continue;
		}
		add(buf, size, " %s (%c) runs from %s at %s to %s at %s; highest "
		    "%s at %s, lowest %s at %s.", r->name, r->mark,
		    with_unit(r->y[first], yu), with_unit(r->x[first], xu),
		    with_unit(r->y[last], yu), with_unit(r->x[last], xu),
		    with_unit(r->y[hi], yu), with_unit(r->x[hi], xu),
		    with_unit(r->y[lo], yu), with_unit(r->x[lo], xu));
	}
	if (isfinite(p->x_mark) && p->x_mark_name != NULL)
		add(buf, size, " The dotted line is %s, at %s.", p->x_mark_name,
		    with_unit(p->x_mark, xu));
	if (p->note[0] != '\0')
		add(buf, size, " %s", p->note);
}

void render_bars(struct grid *g, const struct bars *b)
{
	int name_w = 0, w;
	double top = 0.0;

	grid_clear(g);
	for (int i = 0; i < b->n; i++) {
		int n = (int)strlen(b->names[i]);
		name_w = n > name_w ? n : name_w;
		top = fmax(top, fabs(b->values[i]));
	}
	if (name_w > g->w / 3)
		name_w = g->w / 3;
	w = g->w - name_w - 12;
	for (int i = 0; i < b->n && i < g->h; i++) {
		char num[32];
		int len = top > 0.0 ? (int)lround(fabs(b->values[i]) / top * w) : 0;
		char name[64];
		snprintf(name, sizeof name, "%.*s", name_w, b->names[i]);
		grid_text(g, 0, i, name);
		grid_line(g, name_w + 1, i, name_w + len, i, '#');
		if (len == 0)
			grid_put(g, name_w + 1, i, '|');
		snprintf(num, sizeof num, " %s", n4(b->values[i]));
		grid_text(g, name_w + 1 + (len > 0 ? len : 1), i, num);
	}
}

void describe_bars(const struct bars *b, char *buf, size_t size)
{
	double total = 0.0;
	int big = -1;

	buf[0] = '\0';
	for (int i = 0; i < b->n; i++) {
		total += b->values[i];
		if (big < 0 || b->values[i] > b->values[big])
			big = i;
	}
	add(buf, size, "%s, %d bars.", b->title, b->n);
	if (big >= 0)
		add(buf, size, " The largest is %s, %s%s%s (%.0f %% of the "
		    "sum).", b->names[big], n4(b->values[big]), b->unit[0] ? " " : "",
		    b->unit, total > 0.0 ? 100.0 * b->values[big] / total : 0.0);
	for (int i = 0; i < b->n; i++)
		add(buf, size, " %s %s%s%s.", b->names[i], n4(b->values[i]),
		    b->unit[0] ? " " : "", b->unit);
}
