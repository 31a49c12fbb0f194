/*
 * `sensitivity [FIGURE]`: what one step of each parameter the player may
 * change does to the figures that matter, ranked, by finite differences
 * on the design: each parameter moved one slider step (a tenth of the
 * mission's range where it sets one), the figures found again at the same
 * conditions. Simulated figures are their estimates (the takeoff roll
 * from the analysis, not a flight), so the differences are smooth.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "commands.h"
#include "sensitivity.h"
#include "../mission/mission.h"
#include "../model/design.h"
#include "../model/names.h"

#define FIGS_MAX MISSION_REQUIREMENTS_MAX

/* Whether part-wide parameter q is worth a step on part p: a symmetric
 * part's side position moves nothing the figures see, nor does a mass
 * item's rotation. */
static bool worth_a_step(const struct design_param *q,
    const struct design_part *p)
{
	bool turns = (PART_SURFACES & PART_BIT(p->type)) || p->type ==
	    PART_ENGINE || p->type == PART_FUSELAGE;

	if (strcmp(q->key, "y_m") == 0)
		return false;
	return strcmp(q->key, "rotation_deg") != 0 || turns;
}

static void add_knob(struct sensitivity *out, const struct design *d,
    int part, int panel, const struct design_param *q, double lo, double hi)
{
	const struct design_part *p = &d->parts[part];
	struct sensitivity_knob *k;
	double v;

	if (out->n_knobs >= SENSITIVITY_KNOBS_MAX)
		return;
	v = design_param_get(q, panel < 0 ? (const void *)p :
	    (const void *)&p->panels[SIDE_RIGHT][panel]);
	k = &out->knobs[out->n_knobs++];
	memset(k, 0, sizeof *k);
	k->part = part;
	k->panel = panel;
	k->param = q;
	k->value = v;
	k->lo = fmax(lo, q->min);
	k->hi = fmin(hi, q->max);
	/* A tenth of the range the mission allows, else the slider's. */
	k->step = isfinite(lo) && isfinite(hi) && hi > lo ? (hi - lo) / 10.0 :
	    design_param_step(q, v);
}

/* The numbers of part i the player may step: listed (NULL: all), on panel
 * (from 1; 0: every panel), within [lo, hi] of each key. */
static void part_knobs(struct sensitivity *out, const struct design *d,
    int i, const struct allowed_change *a)
{
	size_t n;
	const struct design_param *t = design_params(&n);
	const struct design_part *p = &d->parts[i];

	for (size_t k = 0; k < n; k++) {
		double lo = -INFINITY, hi = INFINITY;
		if (!design_param_applies(&t[k], p))
			continue;
		if (a != NULL && a->n_params > 0) {
			int at = -1;
			for (int j = 0; j < a->n_params; j++)
				if (strcmp(a->params[j], t[k].key) == 0)
					at = j;
			if (at < 0)
				continue;
			lo = a->min[at];
			hi = a->max[at];
		} else if (a == NULL && !worth_a_step(&t[k], p)) {
			continue;
		}
		if (t[k].scope == PARAM_PART) {
			if (a == NULL || a->panel == 0)
				add_knob(out, d, i, -1, &t[k], lo, hi);
			continue;
		}
		for (int j = 0; j < p->n_panels[SIDE_RIGHT]; j++)
			if (a == NULL || a->panel == 0 || a->panel == j + 1)
				add_knob(out, d, i, j, &t[k], lo, hi);
	}
}

/* Every number the design (or the mission) lets the player change. */
static void collect_knobs(struct sensitivity *out, const struct design *d,
    const struct mission *m)
{
	out->n_knobs = 0;
	if (m == NULL) {
		for (int i = 0; i < d->n_parts; i++)
			part_knobs(out, d, i, NULL);
		return;
	}
	for (int k = 0; k < m->n_allowed; k++) {
		int i = design_find_part(d, m->allowed[k].part);
		if (i >= 0)
			part_knobs(out, d, i, &m->allowed[k]);
	}
}

/* The figures that matter: the mission's requirements', else the
 * headline's (a glider's sink for its climb). */
static void collect_figures(struct sensitivity *out, const struct design *d,
    const struct mission *m)
{
	static const char *const powered[] = { "stall_speed_m_s", "best_ld",
		"max_climb_rate_m_s", "takeoff_ground_roll_m", "range_m",
		"max_level_speed_m_s", "static_margin" };
	static const char *const glider[] = { "stall_speed_m_s", "best_ld",
		"min_sink_rate_m_s", "static_margin" };
	bool engine = false;

	out->n_figures = 0;
	if (m != NULL) {
		for (int i = 0; i < m->n_requirements; i++) {
			enum req_figure f = m->requirements[i].figure;
			bool have = false;
			for (int k = 0; k < out->n_figures; k++)
				have |= out->figures[k] == f;
			if (!have && out->n_figures < FIGS_MAX)
				out->figures[out->n_figures++] = f;
		}
		return;
	}
	for (int i = 0; i < d->n_parts; i++)
		engine |= d->parts[i].type == PART_ENGINE;
	for (size_t k = 0; k < (engine ? 7u : 4u); k++)
		out->figures[out->n_figures++] = (enum req_figure)
		    mission_figure_from_key(engine ? powered[k] : glider[k]);
}

/* d with knob k moved by h: a panel's value on both sides, the surface's
 * mass following its area as `set` has it. */
static bool moved(const struct design *d, const struct sensitivity_knob *k,
    double h, struct design *out)
{
	struct design_part *p;
	double to;
	int bad;

	*out = *d;
	p = &out->parts[k->part];
	/* Every panel as one, as `set --panel all --together` moves them. */
	if (k->panel == SENSITIVITY_ALL_PANELS)
		return design_set_panels_together(p, k->param, SIDE_LEFT,
		    SIDE_RIGHT, k->value + h, &bad, &to);
	if (k->panel < 0) {
		*design_param_ref(k->param, p) = k->value + h;
		return true;
	}
	for (int side = SIDE_LEFT; side <= SIDE_RIGHT; side++)
		if (k->panel < p->n_panels[side])
			design_set_panels(p, k->param, side, side, k->panel, k->panel,
			    design_param_get(k->param, &p->panels[side][k->panel]) +
			    h);
	return true;
}

/* Figure i's change relative to its size, to rank changes of different
 * units: a margin (a share of the MAC) against a tenth. */
static double relative(const struct sensitivity *sv, int i, double change)
{
	enum qty q = cmd_figure_qty(sv->figures[i]);
	double floor = q == Q_MARGIN || q == Q_FRACTION ? 0.1 : 1e-9;

	return fabs(change) / fmax(fabs(sv->base[i]), floor);
}

static int by_rank(const void *x, const void *y)
{
	const struct sensitivity_knob *a = x, *b = y;

	return (a->rank < b->rank) - (a->rank > b->rank);
}

bool sensitivity_find(struct session *s, const struct cmd_call *c,
    const struct design *d, int only, bool mission, struct sensitivity *out)
{
	static struct design step;
	const struct mission *m = mission ? session_mission(s) : NULL;
	double now[FIGS_MAX];

	collect_knobs(out, d, m);
	if (only >= 0) {
		out->n_figures = 1;
		out->figures[0] = (enum req_figure)only;
	} else {
		collect_figures(out, d, m);
	}
	if (!cmd_figures_at(s, c, d, out->figures, out->n_figures, out->base,
	    &out->conditions))
		return false;
	for (int i = 0; i < out->n_knobs; i++) {
		struct sensitivity_knob *k = &out->knobs[i];
		char err[256];
		/* A step down where a step up would leave the range. */
		double h = k->value + k->step <= k->hi ? k->step : -k->step;
		k->rank = 0.0;
		k->found = false;
		k->h = h;
		if (!moved(d, k, h, &step) || !design_check(&step, err, sizeof err))
			continue;
		cmd_figures_at(s, c, &step, out->figures, out->n_figures, now,
		    &out->conditions);
		for (int f = 0; f < out->n_figures; f++) {
			k->change[f] = now[f] - out->base[f];
			if (isfinite(k->change[f])) {
				k->found = true;
				k->rank = fmax(k->rank, relative(out, f, k->change[f]));
			}
		}
	}
	qsort(out->knobs, (size_t)out->n_knobs, sizeof out->knobs[0], by_rank);
	return true;
}

bool sensitivity_step(struct session *s, const struct design *d, int part,
    int panel, const struct design_param *q, double step, enum req_figure f,
    double *h, double *change)
{
	static struct design stepped;
	struct sensitivity_knob k;
	struct perf_conditions pc;
	const struct design_part *p = &d->parts[part];
	double base, now;
	char err[256];

	memset(&k, 0, sizeof k);
	k.part = part;
	k.panel = panel;
	k.param = q;
	k.step = step;
	k.value = panel == SENSITIVITY_ALL_PANELS ?
	    design_panels_together_value(p, q) : design_param_get(q, panel < 0 ?
	    (const void *)p : (const void *)&p->panels[SIDE_RIGHT][panel]);
	*h = k.value + step <= q->max ? step : -step;
	if (!moved(d, &k, *h, &stepped) ||
	    !design_check(&stepped, err, sizeof err))
		return false;
	cmd_figures_at(s, NULL, d, &f, 1, &base, &pc);
	cmd_figures_at(s, NULL, &stepped, &f, 1, &now, &pc);
	*change = now - base;
	return isfinite(*change);
}

bool sensitivity_step_words(struct session *s, const struct design *d,
    int part, int panel, const struct design_param *q, double step,
    const char *key, char *buf, size_t size)
{
	int f = mission_figure_from_key(key);
	double h, change;
	char by[64], typed[96];

	if (f < 0 || !sensitivity_step(s, d, part, panel, q, step,
	    (enum req_figure)f, &h, &change))
		return false;
	/* For a designer's cell: the step in the slider's own unit, as its
	 * row shows it, the change in symbols. */
	snprintf(typed, sizeof typed, "%g%s%s", fabs(h), q->unit[0] ? " " : "",
	    q->unit);
	report_format_cell(s, fabs(change), cmd_figure_qty((enum req_figure)f),
	    by, sizeof by);
	if (strspn(by, "0.") == strcspn(by, " "))
		snprintf(buf, size, "step %c%s: %s unchanged", h > 0 ? '+' : '-',
		    typed, mission_figure_label((enum req_figure)f));
	else
		snprintf(buf, size, "step %c%s: %s %c%s", h > 0 ? '+' : '-', typed,
		    mission_figure_label((enum req_figure)f), change < 0 ? '-' : '+',
		    by);
	return true;
}

/* --- The command ------------------------------------------------------- */

/* "wing, panel 2 span", "engine rated power". */
static void knob_words(const struct design *d, const struct sensitivity_knob *k,
    char *buf, size_t size)
{
	const char *id = d->parts[k->part].id;

	if (k->panel >= 0)
		snprintf(buf, size, "%s, panel %d %s", id, k->panel + 1,
		    k->param->label);
	else
		snprintf(buf, size, "%s %s", id, k->param->label);
}

/* "-0.21 m/s", with its sign. */
static void change_words(const struct report *r, double v, enum qty q,
    char *buf, size_t size)
{
	char a[96];

	report_format(r, fabs(v), q, a, sizeof a);
	snprintf(buf, size, "%c%s", v < 0.0 ? '-' : '+', a);
}

/* Whether a change shows at the figure's rounding: not a string of
 * zeros. */
static bool shows(const struct report *r, double change, enum qty q)
{
	char a[96];

	if (!isfinite(change))
		return false;
	report_format(r, fabs(change), q, a, sizeof a);
	for (const char *p = a; *p != '\0' && *p != ' '; p++)
		if (*p >= '1' && *p <= '9')
			return true;
	return false;
}

static cJSON *knob_json(const struct design *d, const struct sensitivity *sv,
    const struct sensitivity_knob *k)
{
	cJSON *o = cJSON_CreateObject(), *e = cJSON_AddArrayToObject(o,
	    "effects");

	cJSON_AddStringToObject(o, "part", d->parts[k->part].id);
	if (k->panel >= 0)
		cJSON_AddNumberToObject(o, "panel", k->panel + 1);
	cJSON_AddStringToObject(o, "key", k->param->key);
	cJSON_AddStringToObject(o, "unit", k->param->unit);
	cJSON_AddNumberToObject(o, "value", k->value);
	cJSON_AddNumberToObject(o, "step", k->h);
	for (int f = 0; f < sv->n_figures; f++) {
		cJSON *x = cJSON_CreateObject();
		cJSON_AddStringToObject(x, "figure",
		    mission_figure_key(sv->figures[f]));
		cJSON_AddItemToObject(x, "per_step", cmd_json_number(k->change[f]));
		cJSON_AddItemToObject(x, "per_unit", cmd_json_number(k->change[f] /
		    k->h));
		cJSON_AddItemToArray(e, x);
	}
	return o;
}

/* One figure: each parameter's step, with its rate per unit and its
 * sense in words. */
static void one_figure_line(struct report *r, const struct design *d,
    const struct sensitivity *sv, const struct sensitivity_knob *k)
{
	enum qty q = cmd_figure_qty(sv->figures[0]);
	char label[200], step[96], ch[100], rate[240], text[900];
	double v = k->change[0];

	knob_words(d, k, label, sizeof label);
	report_typed_pair(report_session(r), fabs(k->h), k->param->unit, false,
	    step, sizeof step);
	change_words(r, v, q, ch, sizeof ch);
	rate[0] = '\0';
	if (k->param->unit[0]) {
		char per[96];
		report_format(r, fabs(v / k->h), q, per, sizeof per);
		snprintf(rate, sizeof rate, " (%s%s per %s)", (v / k->h) < 0.0 ?
		    "-" : "+", per, k->param->unit);
	}
	snprintf(text, sizeof text, "a step %s, %c%s: %s%s; more of it %s the "
	    "%s", k->h > 0 ? "up" : "down", k->h > 0 ? '+' : '-', step, ch, rate,
	    (v / k->h) > 0.0 ? "raises" : "lowers",
	    mission_figure_label(sv->figures[0]));
	report_note(r, label, text);
}

/* Every figure: each parameter's step and what it does to each. */
static void all_figures_line(struct report *r, const struct design *d,
    const struct sensitivity *sv, const struct sensitivity_knob *k)
{
	char label[300], step[96], text[1200];
	size_t used;

	knob_words(d, k, label, sizeof label);
	report_typed_pair(report_session(r), fabs(k->h), k->param->unit, false,
	    step, sizeof step);
	snprintf(label + strlen(label), sizeof label - strlen(label), ", %s%s",
	    k->h > 0 ? "+" : "-", step);
	text[0] = '\0';
	for (int f = 0; f < sv->n_figures; f++) {
		enum qty q = cmd_figure_qty(sv->figures[f]);
		char ch[100];
		if (!shows(r, k->change[f], q))
			continue;
		change_words(r, k->change[f], q, ch, sizeof ch);
		used = strlen(text);
		snprintf(text + used, sizeof text - used, "%s%s %s", used ? ", " :
		    "", mission_figure_label(sv->figures[f]), ch);
	}
	report_note(r, label, text);
}

/* Whether knob k changes any figure as shown. */
static bool knob_shows(const struct report *r, const struct sensitivity *sv,
    const struct sensitivity_knob *k)
{
	for (int f = 0; f < sv->n_figures; f++)
		if (shows(r, k->change[f], cmd_figure_qty(sv->figures[f])))
			return true;
	return false;
}

enum cmd_status cmd_sensitivity(struct session *s, const struct cmd_call *c)
{
	static struct sensitivity sv;
	static struct design file;
	const struct design *d = session_design(s);
	const struct mission *m = session_mission(s);
	struct report *r;
	cJSON *list, *none;
	char where[320], title[800], value[96], path[4096];
	int only = -1, quiet = 0;

	/* A figure's key, and a design to load (a file or a name): either
	 * order. */
	for (int i = 1; i < c->argc; i++) {
		int f = mission_figure_from_key(c->argv[i]);
		if (f >= 0 && only < 0) {
			only = f;
			continue;
		}
		if (d != session_design(s) || strchr(c->argv[i], '_') != NULL) {
			session_errorf(s, "no figure '%s' ('mission figures' lists "
			    "them: stall_speed_m_s, best_ld, static_margin...)",
			    c->argv[i]);
			return CMD_ERROR;
		}
		if (!cmd_load_design(s, c->argv[i], &file, path, sizeof path))
			return CMD_ERROR;
		d = &file;
		m = NULL;       /* a file's own parameters, not the mission's */
	}
	if (d == NULL) {
		session_errorf(s, "no design is open: 'open DESIGN' opens one, or "
		    "name one: 'sensitivity trainer'");
		return CMD_ERROR;
	}
	if (!sensitivity_find(s, c, d, only, m != NULL, &sv))
		return CMD_ERROR;
	cmd_conditions_words(s, &sv.conditions, where, sizeof where);
	snprintf(title, sizeof title, "What one step of each %s does to %s%s, %s, "
	    "the largest first:", m != NULL ? "change the mission allows" :
	    "parameter", only >= 0 ? "the " : "", only >= 0 ?
	    mission_figure_label((enum req_figure)only)
	    : m != NULL ? "the figures it requires" : "the headline figures",
	    where);
	r = report_begin(s, title);
	report_json(r, "conditions", cmd_conditions_json(&sv.conditions));
	report_group(r, NULL, "Now");
	list = cJSON_CreateArray();
	for (int f = 0; f < sv.n_figures; f++) {
		cJSON *o = cJSON_CreateObject();
		enum req_figure fig = sv.figures[f];
		if (isfinite(sv.base[f]))
			report_format(r, sv.base[f], cmd_figure_qty(fig), value,
			    sizeof value);
		else
			snprintf(value, sizeof value, "cannot be found");
		report_note(r, mission_figure_label(fig), value);
		cJSON_AddStringToObject(o, "key", mission_figure_key(fig));
		cJSON_AddItemToObject(o, "value", cmd_json_number(sv.base[f]));
		cJSON_AddItemToArray(list, o);
	}
	report_json(r, "figures", list);
	report_group(r, NULL, "Each step");
	list = cJSON_CreateArray();
	none = cJSON_CreateArray();
	for (int i = 0; i < sv.n_knobs; i++) {
		const struct sensitivity_knob *k = &sv.knobs[i];
		char label[200];
		if (!k->found || !knob_shows(r, &sv, k)) {
			knob_words(d, k, label, sizeof label);
			cJSON_AddItemToArray(none, cJSON_CreateString(label));
			quiet++;
			continue;
		}
		cJSON_AddItemToArray(list, knob_json(d, &sv, k));
		if (only >= 0)
			one_figure_line(r, d, &sv, k);
		else
			all_figures_line(r, d, &sv, k);
	}
	report_json(r, "parameters", list);
	report_json(r, "no_effect", none);
	if (quiet > 0) {
		char text[160];
		snprintf(text, sizeof text, "%d more change%s nothing as shown "
		    "(listed in --json)", quiet, quiet == 1 ? "" : "s");
		report_note(r, "the rest", text);
	}
	return report_end(r);
}
