/*
 * `compare A B` and `diff`: two designs side by side, every figure of both
 * at the same conditions with the difference, then every value that
 * differs between them (design_diff.h), in words and in JSON.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "commands.h"
#include "../mission/mission.h"
#include "../model/design.h"
#include "../model/design_diff.h"
#include "../physics/perf.h"

/* One of the two designs: which it is, in words and for JSON. */
struct compared {
	struct design d;
	char path[4096];
	const char *what;        /* "open", "saved", "start" or "file" */
	char words[4400];        /* "the open design 'trainer'" */
};

static bool open_side(struct session *s, struct compared *out)
{
	const struct design *d = session_design(s);

	if (d == NULL) {
		session_errorf(s, "no design is open to compare: 'open DESIGN' "
		    "opens one, or give two designs");
		return false;
	}
	out->d = *d;
	snprintf(out->path, sizeof out->path, "%s", session_design_path(s));
	out->what = "open";
	snprintf(out->words, sizeof out->words, "the open design '%s'%s",
	    d->name, session_design_dirty(s) ? ", unsaved" : "");
	return true;
}

/* The design a compare argument names: open, saved (the open design's
 * file), start (the mission's) or a design file or name; false, said,
 * when there is none. */
static bool side_of(struct session *s, const char *arg, struct compared *out)
{
	const struct mission *m = session_mission(s);

	if (strcmp(arg, "open") == 0)
		return open_side(s, out);
	if (strcmp(arg, "start") == 0) {
		if (m == NULL) {
			session_errorf(s, "no mission is on, so there is no start to "
			    "compare with: 'mission start ID' begins one");
			return false;
		}
		out->d = m->start;
		out->path[0] = '\0';
		out->what = "start";
		snprintf(out->words, sizeof out->words, "the start of the mission "
		    "'%s'", m->title);
		return true;
	}
	if (strcmp(arg, "saved") == 0) {
		const char *path;
		const struct design *filed = session_design_as_filed(s, &path);
		if (session_design(s) == NULL) {
			session_errorf(s, "no design is open, so none is saved");
			return false;
		}
		if (filed == NULL) {
			session_errorf(s, "the open design has no file yet (it is new, "
			    "a mission's start or a recovered copy), so there is no "
			    "saved version to compare with: 'save' writes it%s",
			    m != NULL ? ", 'compare start' compares with the mission's "
			    "start" : "");
			return false;
		}
		out->d = *filed;
		snprintf(out->path, sizeof out->path, "%s", path);
		out->what = "saved";
		snprintf(out->words, sizeof out->words, "its file as %s (%s)",
		    session_design_path(s)[0] ? "last saved" : "opened", path);
		return true;
	}
	if (!cmd_load_design(s, arg, &out->d, out->path, sizeof out->path))
		return false;
	out->what = "file";
	snprintf(out->words, sizeof out->words, "'%s' (%s)", out->d.name,
	    out->path);
	return true;
}

static cJSON *side_json(const struct compared *x)
{
	cJSON *o = cJSON_CreateObject();

	cJSON_AddStringToObject(o, "design", x->d.name);
	cJSON_AddStringToObject(o, "is", x->what);
	if (x->path[0])
		cJSON_AddStringToObject(o, "file", x->path);
	else
		cJSON_AddNullToObject(o, "file");
	return o;
}

/* "+0.7 m/s (+2.8 %)", "the same", or why one cannot be compared. */
static void difference_words(const struct report *r, double a, double b,
    enum qty q, char *buf, size_t size)
{
	char d[96];

	if (!isfinite(a) || !isfinite(b)) {
		snprintf(buf, size, "%s", "");
		return;
	}
	report_format(r, fabs(b - a), q, d, sizeof d);
	if (a != 0.0 && q != Q_MARGIN && q != Q_FRACTION)
		snprintf(buf, size, ", %s%s (%+.1f %%)", b > a ? "+" : "-", d,
		    100.0 * (b - a) / fabs(a));
	else
		snprintf(buf, size, ", %s%s", b > a ? "+" : "-", d);
}

static void value_words(const struct report *r, double v, enum qty q,
    char *buf, size_t size)
{
	if (isfinite(v))
		report_format(r, v, q, buf, size);
	else
		snprintf(buf, size, "cannot be found");
}

/* Every figure of both: a line for each that differs as shown (all with
 * --all), a count of the rest; all of them in JSON. */
static int compare_figures(struct report *r, const struct cmd_call *c,
    const double *fa, const double *fb, int n)
{
	cJSON *list = cJSON_CreateArray();
	bool all = cmd_given(c, "all");
	int differ = 0;

	report_group(r, NULL, all ? "Every figure, the first to the second" :
	    "The figures that differ, the first to the second");
	/* Brief: the figures of the requirements alone, as `figures` gives
	 * its headline. */
	int shown = session_verbosity(report_session(r)) == 0 && !all ?
	    REQ_FIGURE_COUNT : n;

	for (int i = 0; i < n; i++) {
		enum req_figure f = (enum req_figure)i;
		enum qty q = cmd_figure_qty(f);
		char va[96], vb[96], dw[128], text[400];
		cJSON *o;
		bool same;
		if (!isfinite(fa[i]) && !isfinite(fb[i]))
			continue;
		value_words(r, fa[i], q, va, sizeof va);
		value_words(r, fb[i], q, vb, sizeof vb);
		same = strcmp(va, vb) == 0;
		differ += !same;
		o = cJSON_CreateObject();
		cJSON_AddStringToObject(o, "key", mission_figure_key(f));
		cJSON_AddStringToObject(o, "label", mission_figure_label(f));
		cJSON_AddItemToObject(o, "first", cmd_json_number(fa[i]));
		cJSON_AddItemToObject(o, "second", cmd_json_number(fb[i]));
		cJSON_AddItemToObject(o, "difference", cmd_json_number(fb[i] -
		    fa[i]));
		cJSON_AddBoolToObject(o, "same_as_shown", same);
		cJSON_AddItemToArray(list, o);
		if ((same && !all) || i >= shown)
			continue;
		difference_words(r, fa[i], fb[i], q, dw, sizeof dw);
		snprintf(text, sizeof text, "%s to %s%s", va, vb, same ? ", the same" :
		    dw);
		report_note(r, mission_figure_label(f), text);
	}
	report_json(r, "figures", list);
	return differ;
}

struct param_walk {
	struct report *r;
	struct session *s;
	cJSON *list;
};

/* "wing", "wing, panel 2", "wing, left panel 2", "operations". */
static void where_words(const struct design_diff *d, char *buf, size_t size)
{
	const char *side = d->side < 0 ? "" : d->side == SIDE_LEFT ? "left " :
	    "right ";

	if (d->what == DIFF_OPERATION)
		snprintf(buf, size, "operations");
	else if (d->what == DIFF_INERTIA)
		snprintf(buf, size, "stated inertia");
	else if (d->panel > 0)
		snprintf(buf, size, "%s, %spanel %d", d->part, side, d->panel);
	else if (d->what == DIFF_PANELS && d->side >= 0)
		snprintf(buf, size, "%s, %sside", d->part, side);
	else
		snprintf(buf, size, "%s", d->part);
}

static void number_words(struct session *s, double v, const char *unit,
    char *buf, size_t size)
{
	if (isfinite(v))
		report_typed_pair(s, v, unit, false, buf, size);
	else
		snprintf(buf, size, "not stated");
}

/* v to digits significant figures, as a number to print with %g. */
static double significant(double v, int digits)
{
	char buf[64];

	if (!isfinite(v))
		return v;
	snprintf(buf, sizeof buf, "%.*g", digits, v);
	return strtod(buf, NULL);
}

static void one_param(void *user, const struct design_diff *d)
{
	struct param_walk *w = user;
	char where[160], label[300], a[128], b[300], text[800];
	cJSON *o = cJSON_CreateObject();
	int digits;

	where_words(d, where, sizeof where);
	cJSON_AddStringToObject(o, "part", d->part);
	if (d->side >= 0)
		cJSON_AddStringToObject(o, "side", d->side == SIDE_LEFT ? "left" :
		    "right");
	if (d->panel > 0)
		cJSON_AddNumberToObject(o, "panel", d->panel);
	cJSON_AddStringToObject(o, "key", d->key);
	switch (d->what) {
	case DIFF_PART_ONLY_A:
	case DIFF_PART_ONLY_B:
		snprintf(label, sizeof label, "%s", d->part);
		snprintf(text, sizeof text, "%s %s, %s, only in the %s",
		    strchr("aeiou", d->label[0]) ? "an" : "a", d->label, d->part_name, d->what == DIFF_PART_ONLY_A ? "first" : "second");
		cJSON_AddStringToObject(o, "only_in", d->what == DIFF_PART_ONLY_A ?
		    "first" : "second");
		cJSON_AddStringToObject(o, "type", d->label);
		break;
	case DIFF_WORD:
		snprintf(label, sizeof label, "%s %s (%s)", where, d->label, d->key);
		snprintf(text, sizeof text, "%s to %s", d->a_text, d->b_text);
		cJSON_AddStringToObject(o, "first", d->a_text);
		cJSON_AddStringToObject(o, "second", d->b_text);
		break;
	default:
		snprintf(label, sizeof label, "%s %s (%s)", where, d->label, d->key);
		if (d->a_text != NULL) {
			snprintf(text, sizeof text, "%s to %s", d->a_text, d->b_text);
			cJSON_AddStringToObject(o, "first", d->a_text);
			cJSON_AddStringToObject(o, "second", d->b_text);
			break;
		}
		/* Four figures, as `show` gives them, unless that hides the
		 * difference. */
		digits = significant(d->a, 4) == significant(d->b, 4) ? 6 : 4;
		number_words(w->s, significant(d->a, digits), d->unit, a, sizeof a);
		number_words(w->s, significant(d->b, digits), d->unit, b, sizeof b);
		if (isfinite(d->a) && isfinite(d->b)) {
			char by[128];
			report_typed_pair(w->s, significant(fabs(d->b - d->a), 3),
			    d->unit, false, by, sizeof by);
			snprintf(b + strlen(b), sizeof b - strlen(b), ", %s%s",
			    d->b > d->a ? "+" : "-", by);
		}
		snprintf(text, sizeof text, "%s to %s%s", a, b, d->follows_area ?
		    " (its structure following its area: no change of its own)" :
		    "");
		cJSON_AddItemToObject(o, "first", cmd_json_number(d->a));
		cJSON_AddItemToObject(o, "second", cmd_json_number(d->b));
		cJSON_AddItemToObject(o, "difference", cmd_json_number(d->b -
		    d->a));
		if (d->unit[0])
			cJSON_AddStringToObject(o, "unit", d->unit);
		cJSON_AddBoolToObject(o, "follows_area", d->follows_area);
		break;
	}
	report_note(w->r, label, text);
	cJSON_AddItemToArray(w->list, o);
}

static enum cmd_status compare(struct session *s, const struct cmd_call *c,
    struct compared *a, struct compared *b)
{
	static enum req_figure figs[MISSION_FIGURES_MAX];
	static double fa[MISSION_FIGURES_MAX], fb[MISSION_FIGURES_MAX];
	int n = mission_figure_count();
	struct perf_conditions pa, pb;
	struct param_walk w;
	struct report *r;
	char where_a[320], where_b[320], title[9600];
	int figures_differ, params_differ;

	for (int i = 0; i < n; i++)
		figs[i] = (enum req_figure)i;
	if (!cmd_figures_at(s, c, &a->d, figs, n, fa, &pa) ||
	    !cmd_figures_at(s, c, &b->d, figs, n, fb, &pb))
		return CMD_ERROR;
	cmd_conditions_words(s, &pa, where_a, sizeof where_a);
	cmd_conditions_words(s, &pb, where_b, sizeof where_b);
	if (strcmp(where_a, where_b) == 0)
		snprintf(title, sizeof title, "Comparing %s with %s, both %s, each "
		    "at %s:", a->words, b->words, where_a,
		    session_conditions(s)->mass[0] ? session_conditions(s)->mass :
		    "its maximum takeoff mass where it states one");
	else
		snprintf(title, sizeof title, "Comparing %s, %s, with %s, %s (each "
		    "at its own cruise and flaps):", a->words, where_a, b->words,
		    where_b);
	r = report_begin(s, title);
	report_json(r, "first", side_json(a));
	report_json(r, "second", side_json(b));
	report_json(r, "conditions", cmd_conditions_json(&pa));
	if (strcmp(where_a, where_b) != 0)
		report_json(r, "second_conditions", cmd_conditions_json(&pb));
	figures_differ = compare_figures(r, c, fa, fb, n);
	if (figures_differ == 0)
		report_note(r, "none", "every figure is the same as shown");
	w.r = r;
	w.s = s;
	w.list = cJSON_CreateArray();
	report_group(r, NULL, "What differs in the designs, the first to the "
	    "second");
	params_differ = design_diff(&a->d, &b->d, one_param, &w);
	if (params_differ == 0)
		report_note(r, "none", "the two are the same, value for value");
	report_json(r, "parameters", w.list);
	report_json(r, "figures_differ", cJSON_CreateNumber(figures_differ));
	report_json(r, "parameters_differ", cJSON_CreateNumber(params_differ));
	return report_end(r);
}

enum cmd_status cmd_compare(struct session *s, const struct cmd_call *c)
{
	static struct compared a, b;

	if (!side_of(s, c->argv[1], &a))
		return CMD_ERROR;
	if (c->argc > 2 ? !side_of(s, c->argv[2], &b) : !open_side(s, &b))
		return CMD_ERROR;
	return compare(s, c, &a, &b);
}

enum cmd_status cmd_diff(struct session *s, const struct cmd_call *c)
{
	static struct compared a, b;

	if (!side_of(s, "saved", &a) || !open_side(s, &b))
		return CMD_ERROR;
	return compare(s, c, &a, &b);
}
