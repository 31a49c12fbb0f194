/*
 * A part's designer: every parameter of the part as a slider with its
 * typed value, unit and limits, the part drawn alone as it changes (a wing
 * from above and ahead with its section; a fuselage from the side), and the
 * figures it moves.
 *
 * The designer works on a copy: a session of its own, read-only, holding
 * the design. Every step of a slider and every typed value is a `set`
 * command run on that copy, so the copy changes exactly as the design would
 * (ranges, the mass that follows the area, the same refusals in the same
 * words). Enter runs the last command of each parameter on the real
 * session, and so does a stop from outside (SIGHUP, SIGTERM, the terminal
 * gone) before the game keeps the unsaved work; Esc drops the copy.
 *
 *   +- Wing designer: wing, panel 2 of 2 ----------+- from above ------+
 *   | > span       [====|------]  5.20 m  0.05-40   |                   |
 *   |   ...                                         +- from ahead ------+
 *   +- figures -------------------------------------+- section ---------+
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../game/command.h"
#include "../game/report.h"
#include "../game/sensitivity.h"
#include "../game/summary.h"
#include "../game/plots.h"
#include "../render/plot.h"
#include "../mission/mission.h"
#include "../model/design.h"
#include "../physics/airfoil.h"
#include "../render/grid.h"
#include "tui_int.h"

#define ROWS_MAX 48
#define DONE_MAX 64
#define LEFT_W 47
#define ABOUT_ROWS 3      /* the selected row's limits and meaning, and
                           * what a step of it does */
#define SLIDER_W 9
#define LABEL_W 17
/* Where a row's value starts: "> ", the label, the slider. */
#define VALUE_X (1 + 2 + LABEL_W + 1 + SLIDER_W + 2 + 1)

/* A row: a number of the parameter table, or a word ("naca", "flap",
 * "nose_shape", "fixed_pitch"...). */
struct row {
	const struct design_param *param;
	const char *word;
	double step;    /* of its slider, set when the designer opens: even */
	double step_all;   /* the same with all panels (of the spans' total) */
};

struct designer {
	struct tui *t;
	struct session *copy;
	char id[DESIGN_ID_SIZE];
	bool surface;
	struct row rows[ROWS_MAX];
	int n_rows, sel;
	int panel, n_panels;          /* panel == n_panels: all of them */
	bool spanload;                /* the spanload in the section's place */
	/* Each view's scale, set to fit the part when the designer opens and
	 * again only when the part would leave its box: a change is seen. */
	struct view_camera cams[VIEW_COUNT];
	int cam_cols[VIEW_COUNT], cam_rows[VIEW_COUNT];
	/* The last command of each parameter (and panel), in the order they
	 * were first changed: what Enter runs on the real design. */
	struct {
		char key[64];
		char line[TUI_PROMPT_MAX];
	} done[DONE_MAX];
	int n_done;
	/* What the copy said to the last step. */
	char said[512];
	bool said_error;
	bool typing;
	char typed[64];
	WINDOW *win;
};

static void on_copy_line(void *user, enum session_line kind,
    const char *line)
{
	struct designer *g = user;

	/* The first line is what was done (or why not); the figures that
	 * follow it are in the figures box. */
	if (g->said[0] == '\0' || (kind == SESSION_LINE_ERROR &&
	    !g->said_error)) {
		snprintf(g->said, sizeof g->said, "%s", line);
		g->said_error = kind == SESSION_LINE_ERROR;
	}
}

static const struct design_part *part_of(const struct designer *g)
{
	const struct design *d = session_design(g->copy);
	int i = d != NULL ? design_find_part(d, g->id) : -1;

	return i >= 0 ? &d->parts[i] : NULL;
}

/* The size of parameter q on part p: its value, or on a surface's
 * panels the largest, which a step is a tenth of. */
static double size_of(const struct design_param *q,
    const struct design_part *p)
{
	double size = 0.0;

	if (q->scope == PARAM_PART)
		return design_param_get(q, p);
	for (int k = 0; k < p->n_panels[SIDE_RIGHT]; k++)
		size = fmax(size, fabs(design_param_get(q,
		    &p->panels[SIDE_RIGHT][k])));
	return size;
}

static void add_row(struct designer *g, const struct design_part *p,
    const struct design_param *q, const char *word)
{
	double total = 0.0, step;

	if (g->n_rows >= ROWS_MAX)
		return;
	step = q != NULL ? design_param_step(q, size_of(q, p)) : 0.0;
	if (q != NULL && strcmp(q->key, "span_m") == 0)
		for (int k = 0; k < p->n_panels[SIDE_RIGHT]; k++)
			total += p->panels[SIDE_RIGHT][k].span_m;
	g->rows[g->n_rows++] = (struct row){ q, word, step, total > 0.0 ?
		design_param_step(q, total) : step };
}

/* The part's rows: its own numbers, its panels' numbers, then its words. */
static void build_rows(struct designer *g, const struct design_part *p)
{
	size_t n;
	const struct design_param *t = design_params(&n);

	g->n_rows = 0;
	for (size_t i = 0; i < n; i++)
		if (t[i].scope == PARAM_PART && design_param_applies(&t[i], p))
			add_row(g, p, &t[i], NULL);
	if (g->surface) {
		for (size_t i = 0; i < n; i++)
			if (t[i].scope == PARAM_PANEL && design_param_applies(&t[i], p))
				add_row(g, p, &t[i], NULL);
		add_row(g, p, NULL, "naca");
		if (p->type != PART_VTAIL)
			add_row(g, p, NULL, "flap");
	}
	if (p->type == PART_FUSELAGE) {
		add_row(g, p, NULL, "nose_shape");
		add_row(g, p, NULL, "tail_shape");
	}
	if (p->type == PART_ENGINE)
		add_row(g, p, NULL, "fixed_pitch");
	if (p->type == PART_GEAR)
		add_row(g, p, NULL, "retractable");
}

/* The panel shown: the one selected, or the first when all are. */
static const struct design_panel *panel_of(const struct designer *g,
    const struct design_part *p)
{
	int k = g->panel < g->n_panels ? g->panel : 0;

	return &p->panels[SIDE_RIGHT][k];
}

/* Whether row r is the span of all the panels together: their total. */
static bool total_span(const struct designer *g, const struct row *r)
{
	return r->param != NULL && g->panel == g->n_panels && g->n_panels > 1 &&
	    strcmp(r->param->key, "span_m") == 0;
}

/* A number row's value: the part's, the selected panel's, or with all
 * panels the first's (the spans' total). */
static double row_number(const struct designer *g, const struct row *r,
    const struct design_part *p)
{
	double v = 0.0;

	if (r->param->scope != PARAM_PANEL)
		return design_param_get(r->param, p);
	if (!total_span(g, r))
		return design_param_get(r->param, panel_of(g, p));
	for (int k = 0; k < p->n_panels[SIDE_RIGHT]; k++)
		v += design_param_get(r->param, &p->panels[SIDE_RIGHT][k]);
	return v;
}

/* A row's value as words: "5.20 m", "NACA 2412", "slotted", "yes". */
static void row_value(const struct designer *g, const struct row *r,
    char *buf, size_t size)
{
	const struct design_part *p = part_of(g);
	const struct design_panel *pn;

	if (p == NULL) {
		snprintf(buf, size, "?");
		return;
	}
	pn = panel_of(g, p);
	if (r->param != NULL) {
		double v = row_number(g, r, p);
		snprintf(buf, size, "%.4g%s%s%s", v, r->param->unit[0] ? " " : "",
		    r->param->unit, total_span(g, r) ? " in all" : "");
	} else if (strcmp(r->word, "naca") == 0) {
		snprintf(buf, size, "NACA %s", pn->naca);
	} else if (strcmp(r->word, "flap") == 0) {
		snprintf(buf, size, "%s", design_flap_name(pn->flap));
	} else if (strcmp(r->word, "nose_shape") == 0) {
		snprintf(buf, size, "%s", design_end_shape_name(p->nose_shape));
	} else if (strcmp(r->word, "tail_shape") == 0) {
		snprintf(buf, size, "%s", design_end_shape_name(p->tail_shape));
	} else if (strcmp(r->word, "fixed_pitch") == 0) {
		snprintf(buf, size, "%s", p->fixed_pitch ? "yes" : "no");
	} else {
		snprintf(buf, size, "%s", p->retractable ? "yes" : "no");
	}
}

static const char *row_label(const struct row *r)
{
	/* The parameters whose words are longer than the label's column. */
	static const char *const shorter[][2] = {
		{ "propeller diameter", "prop diameter" },
		{ "propeller efficiency", "prop efficiency" },
		{ "propeller design speed", "prop design speed" },
		{ "static figure of merit", "figure of merit" },
		{ "power lapse exponent", "lapse exponent" },
	};

	for (size_t i = 0; r->param != NULL &&
	    i < sizeof shorter / sizeof shorter[0]; i++)
		if (strcmp(r->param->label, shorter[i][0]) == 0)
			return shorter[i][1];
	if (r->param != NULL)
		return r->param->label;
	if (strcmp(r->word, "naca") == 0)
		return "section";
	if (strcmp(r->word, "flap") == 0)
		return "flap";
	if (strcmp(r->word, "nose_shape") == 0)
		return "nose shape";
	if (strcmp(r->word, "tail_shape") == 0)
		return "tail shape";
	if (strcmp(r->word, "fixed_pitch") == 0)
		return "fixed pitch";
	return "retractable";
}

/* Where v sits on the slider, 0..1: along a log scale when the range is
 * positive and spans more than a factor of 100 (a span of 0.05 to 40 m),
 * else straight. */
static double slider_at(const struct design_param *p, double v)
{
	if (p->min > 0.0 && p->max / p->min > 100.0)
		return log(v / p->min) / log(p->max / p->min);
	return (v - p->min) / (p->max - p->min);
}

/* --- Running commands on the copy ------------------------------------------ */

/* The command that sets row r to value, for the panel selected. */
static void command_for(const struct designer *g, const struct row *r,
    const char *value, char *line, size_t size, char *key, size_t key_size)
{
	const char *k = r->param != NULL ? r->param->key : r->word;
	bool panelled = g->surface && ((r->param != NULL &&
	    r->param->scope == PARAM_PANEL) || (r->word != NULL &&
	    (strcmp(r->word, "naca") == 0 || strcmp(r->word, "flap") == 0)));
	char panel[16];

	if (g->panel < g->n_panels)
		snprintf(panel, sizeof panel, "%d", g->panel + 1);
	else
		snprintf(panel, sizeof panel, "all");
	if (panelled && r->param != NULL && g->panel == g->n_panels &&
	    g->n_panels > 1) {
		/* All panels: moved as one, their differences kept. */
		snprintf(line, size, "set %s %s %s --panel all --together", g->id, k,
		    value);
		snprintf(key, key_size, "%s@%s", k, panel);
	} else if (panelled) {
		snprintf(line, size, "set %s %s %s --panel %s", g->id, k, value,
		    panel);
		snprintf(key, key_size, "%s@%s", k, panel);
	} else {
		snprintf(line, size, "set %s %s %s", g->id, k, value);
		snprintf(key, key_size, "%s", k);
	}
}

/* Runs line on the copy; kept for Enter when it worked. */
/* Forgets the change kept for key, if any. */
static void forget_change(struct designer *g, const char *key)
{
	for (int i = 0; i < g->n_done; i++)
		if (strcmp(g->done[i].key, key) == 0) {
			memmove(&g->done[i], &g->done[i + 1], (size_t)(g->n_done - i -
			    1) * sizeof g->done[0]);
			g->n_done--;
			return;
		}
}

/* Keeps line as the change of key for Enter's replay. */
static void keep_change(struct designer *g, const char *line, const char *key)
{
	/* A parameter changed again moves to the end: the replay must follow
	 * the order of the last changes ("all panels" then "panel 1" is not
	 * "panel 1" then "all panels"). */
	forget_change(g, key);
	if (g->n_done < DONE_MAX) {
		snprintf(g->done[g->n_done].key, sizeof g->done[0].key, "%s", key);
		snprintf(g->done[g->n_done++].line, sizeof g->done[0].line, "%s",
		    line);
	}
}

static void run_on_copy(struct designer *g, const char *line, const char *key)
{
	const struct design_part *p;
	const struct design_param *q;
	char k[48], *at;

	g->said[0] = '\0';
	g->said_error = false;
	if (cmd_run_line(g->copy, line) != CMD_OK)
		return;
	if (strstr(line, "--together") == NULL || (p = part_of(g)) == NULL) {
		keep_change(g, line, key);
		return;
	}
	/* All panels moved as one depends on where each panel was: kept as
	 * each panel's value it came to, so the replay ends where the copy
	 * is, whatever came before. */
	snprintf(k, sizeof k, "%.47s", key);
	if ((at = strchr(k, '@')) != NULL)
		*at = '\0';
	q = design_param_find(k, PARAM_PANEL, p->type, p->engine_kind);
	for (int i = 0; q != NULL && i < p->n_panels[SIDE_RIGHT]; i++) {
		char one[TUI_PROMPT_MAX], one_key[64];
		snprintf(one, sizeof one, "set %s %s %.17g --panel %d", g->id, k,
		    design_param_get(q, &p->panels[SIDE_RIGHT][i]), i + 1);
		snprintf(one_key, sizeof one_key, "%s@%d", k, i + 1);
		keep_change(g, one, one_key);
	}
	forget_change(g, key);
}

/* Forgets the kept changes of parameters that no longer apply to p. */
static void drop_inapplicable(struct designer *g, const struct design_part *p)
{
	int kept = 0;

	for (int i = 0; i < g->n_done; i++) {
		const struct design_param *t = design_param_find(g->done[i].key,
		    PARAM_PART, p->type, p->engine_kind);
		if (t == NULL || design_param_applies(t, p))
			g->done[kept++] = g->done[i];
	}
	g->n_done = kept;
}

static void set_row(struct designer *g, const struct row *r, const char *value)
{
	char line[TUI_PROMPT_MAX], key[64];
	const struct design_part *p;
	bool pitch = r->word != NULL && strcmp(r->word, "fixed_pitch") == 0;

	command_for(g, r, value, line, sizeof line, key, sizeof key);
	run_on_copy(g, line, key);
	/* A propeller's pitch decides its other rows: rebuilt, the
	 * selection staying on the pitch's; and the changes kept for Enter
	 * lose those of the other pitch, which the design would refuse. */
	if (pitch && (p = part_of(g)) != NULL) {
		drop_inapplicable(g, p);
		build_rows(g, p);
		for (int i = 0; i < g->n_rows; i++)
			if (g->rows[i].word != NULL &&
			    strcmp(g->rows[i].word, "fixed_pitch") == 0)
				g->sel = i;
	}
}

/* The next (by +1) or previous choice of a word row. */
static const char *next_choice(const struct designer *g, const struct row *r,
    int by)
{
	static const char *const yes_no[] = { "no", "yes" };
	const struct design_part *p = part_of(g);
	const char *const *names;
	int n, at;

	if (p == NULL)
		return NULL;
	if (strcmp(r->word, "flap") == 0) {
		names = design_flap_names();
		n = FLAP_KIND_COUNT;
		at = (int)panel_of(g, p)->flap;
	} else if (strcmp(r->word, "nose_shape") == 0 ||
	    strcmp(r->word, "tail_shape") == 0) {
		names = design_end_shape_names();
		n = 2;
		at = (int)(r->word[0] == 'n' ? p->nose_shape : p->tail_shape);
	} else if (strcmp(r->word, "naca") == 0) {
		return NULL;          /* typed, not chosen */
	} else {
		names = yes_no;
		n = 2;
		at = strcmp(r->word, "fixed_pitch") == 0 ? p->fixed_pitch :
		    p->retractable;
	}
	return names[((at + by) % n + n) % n];
}

/* A slider moved by steps (or a word's choice turned). */
static void nudge(struct designer *g, int steps)
{
	const struct row *r = &g->rows[g->sel];
	const struct design_part *p = part_of(g);
	char value[64];

	if (p == NULL)
		return;
	if (r->param == NULL) {
		const char *c = next_choice(g, r, steps > 0 ? 1 : -1);
		if (c == NULL) {
			snprintf(g->said, sizeof g->said, "Type the section's code: a "
			    "digit starts it, or 'e'.");
			g->said_error = false;
			return;
		}
		set_row(g, r, c);
		return;
	}
	{
		double v = row_number(g, r, p);
		double step = total_span(g, r) ? r->step_all : r->step;
		double next = v + steps * step;
		/* Round to the step, so steps land on tidy values. */
		next = round(next / step) * step;
		next = fmin(fmax(next, r->param->min), r->param->max);
		snprintf(value, sizeof value, "%.6g", next);
	}
	set_row(g, r, value);
}

/* --- Drawing ----------------------------------------------------------- */

static void draw_rows(struct designer *g, int top, int height)
{
	const struct design_part *p = part_of(g);
	int first = g->sel >= height ? g->sel - height + 1 : 0;

	for (int i = first; i < g->n_rows && i - first < height; i++) {
		const struct row *r = &g->rows[i];
		bool sel = i == g->sel;
		char value[80], bar[SLIDER_W + 8];
		int y = top + i - first;

		row_value(g, r, value, sizeof value);
		if (r->param != NULL && p != NULL) {
			const void *where = r->param->scope == PARAM_PANEL ?
			    (const void *)panel_of(g, p) : (const void *)p;
			double at = slider_at(r->param, design_param_get(r->param,
			    where));
			int knob = (int)lround(fmin(fmax(at, 0.0), 1.0) * (SLIDER_W - 1));
			bar[0] = '[';
			for (int k = 0; k < SLIDER_W; k++)
				bar[1 + k] = k < knob ? '=' : k == knob ? '|' : '-';
			bar[SLIDER_W + 1] = ']';
			bar[SLIDER_W + 2] = '\0';
		} else {
			snprintf(bar, sizeof bar, "%-*s", SLIDER_W + 2,
			    r->word != NULL && strcmp(r->word, "naca") == 0 ?
			    "(type it)" : "(choose)");
		}
		if (sel && g->typing)
			snprintf(value, sizeof value, "%s_", g->typed);
		if (sel)
			wattron(g->win, A_REVERSE);
		mvwprintw(g->win, y, 1, "%c %-*s %s %-*s", sel ? '>' : ' ', LABEL_W,
		    "", bar, LEFT_W - VALUE_X, "");
		tui_cell(g->t, g->win, y, 3, LABEL_W, row_label(r));
		tui_cell(g->t, g->win, y, VALUE_X, LEFT_W - VALUE_X, value);
		if (sel)
			wattroff(g->win, A_REVERSE);
	}
}

/* Whether row r sets a flap: its chord, span or kind. */
static bool flap_row(const struct row *r)
{
	return (r->param != NULL && strncmp(r->param->key, "flap_", 5) == 0) ||
	    (r->word != NULL && strcmp(r->word, "flap") == 0);
}

/* What one step of the selected row does to the figure selected in the
 * hangar (the stall speed while the selection is on the mass, where it
 * starts, or on a row that is not one figure), into
 * buf: "step +0.1 m: stall speed -0.21 m/s". Found again only when the
 * row, the panel or the copy changed. */
static void step_effect(struct designer *g, const struct row *r, char *buf,
    size_t size)
{
	static char said[160];
	static int at_sel = -1, at_panel = -1;
	static unsigned long at_generation;
	static const struct design_param *at_param;
	const struct design *d = session_design(g->copy);
	struct tui *t = g->t;
	/* The first row, the mass, is where the selection starts: not a
	 * choice of the player's. */
	const char *key = t->n_figs > 0 && t->fig_sel > 0 ?
	    summary_key_of(&t->figs[t->fig_sel]) : NULL;
	const char *fallback = flap_row(r) ? "stall_speed_flaps_m_s" :
	    "stall_speed_m_s";
	int part = d != NULL ? design_find_part(d, g->id) : -1;

	buf[0] = '\0';
	if (r->param == NULL || part < 0)
		return;
	if (at_sel == g->sel && at_panel == g->panel && at_param == r->param &&
	    at_generation == session_generation(g->copy)) {
		snprintf(buf, size, "%s", said);
		return;
	}
	at_sel = g->sel;
	at_panel = g->panel;
	at_param = r->param;
	at_generation = session_generation(g->copy);
	if (!sensitivity_step_words(t->s, d, part, r->param->scope == PARAM_PART ?
	    -1 : g->panel < g->n_panels ? g->panel : SENSITIVITY_ALL_PANELS,
	    r->param, total_span(g, r) ? r->step_all : r->step, key != NULL ?
	    key : fallback, said, sizeof said))
		said[0] = '\0';
	snprintf(buf, size, "%s", said);
}

/* The selected row's limits and meaning, on the line under the list. */
static void draw_about(struct designer *g, int y)
{
	const struct row *r = &g->rows[g->sel];
	const struct mission *m = session_mission(g->t->s);
	char text[256], leeway[96] = "", effect[200];
	double lo = 0.0, hi = 0.0;

	/* The mission's range first: it is the one that counts here. */
	if (m != NULL && r->param != NULL) {
		int panel = r->param->scope == PARAM_PANEL && g->panel < g->n_panels ?
		    g->panel + 1 : 0;
		switch (mission_leeway_of(m, g->id, panel, r->param->key, &lo,
		    &hi)) {
		case LEEWAY_NONE:
			snprintf(leeway, sizeof leeway, "the mission: not this; ");
			break;
		case LEEWAY_RANGE:
			snprintf(leeway, sizeof leeway, "the mission: %g to %g; ", lo, hi);
			break;
		case LEEWAY_FREE:
			break;
		}
	}
	if (r->param != NULL)
		snprintf(text, sizeof text, "%s%g to %g%s%s: %s", leeway,
		    r->param->min, r->param->max, r->param->unit[0] ? " " : "",
		    r->param->unit, r->param->help);
	else
		snprintf(text, sizeof text, "%s", r->word[0] == 'n' &&
		    r->word[1] == 'a' ? "a NACA 4- or 5-digit code: type it" :
		    "Left and Right choose");
	mvwhline(g->win, y, 1, '-', LEFT_W - 1);
	step_effect(g, r, effect, sizeof effect);
	if (effect[0] != '\0')
		tui_cell(g->t, g->win, y + ABOUT_ROWS, 1, LEFT_W - 2, effect);
	/* Wrapped over the rows under the line (all but the last when a step
	 * is said there); what does not fit ends at a word with where the
	 * whole of it is said. */
	{
		char more[64];
		snprintf(more, sizeof more, "... ('show %.20s %.24s')", g->id,
		    r->param != NULL ? r->param->key : r->word);
		tui_paragraph(g->t, g->win, y + 1, 1, LEFT_W - 2, effect[0] != '\0' ?
		    ABOUT_ROWS - 1 : ABOUT_ROWS, text, more);
	}
}

/* How the designer's views are drawn: in characters, or in cells split
 * into sx x sy places (half blocks 1 x 2, braille 2 x 4), for the eye
 * only (never with speech on). */
struct dots {
	int sx, sy;
};

static struct dots dots_of(const struct designer *g)
{
	if (session_speech(g->t->s) || !session_draw_utf8(g->t->s))
		return (struct dots){ 1, 1 };
	if (session_draw_braille(g->t->s))
		return (struct dots){ 2, 4 };
	return (struct dots){ 1, 2 };
}

/* Row y of a grid of places as the screen shows it. */
static const char *dots_row(const struct designer *g, struct dots d,
    const struct grid *grid, int y, char *buf, size_t size)
{
	if (d.sy == 4)
		return render_braille(grid, y, buf, size);
	if (d.sy == 2)
		return render_half_blocks(grid, y, buf, size);
	if (session_draw_utf8(g->t->s))
		return grid_row_utf8(grid, y, buf, size);
	return grid_row(grid, y, buf);
}

/* The part alone in grid g, as view v. */
static void draw_part_view(struct designer *g, WINDOW *w, int y0, int x0,
    int rows, int cols, enum view v, const char *title)
{
	const struct design *d = session_design(g->copy);
	static struct airplane_def a;
	struct design_map map;
	char err[256], *row;
	struct grid *grid;
	size_t row_size = (size_t)cols * 4 + 1;
	struct dots dots = dots_of(g);
	/* In places, a grid whose rows of drawing fill all but the last of
	 * the view's rows; that last row is the scale, in characters. */
	bool fine = dots.sy > 1;
	int grid_cols = dots.sx * cols;
	int grid_rows = fine ? dots.sy * (rows - 1) + 2 : rows;

	tui_cell(g->t, w, y0, x0, cols, title);
	if (d == NULL || !design_to_airplane(d, &a, &map, err, sizeof err)) {
		tui_cell(g->t, w, y0 + 1, x0, cols, "(not an airplane yet)");
		return;
	}
	design_airplane_keep_part(&a, &map, design_find_part(d, g->id));
	/* Room for the part to grow by half before the scale moves. */
	if (g->cam_cols[v] != grid_cols || g->cam_rows[v] != grid_rows ||
	    !view_camera_holds(&a, v, grid_cols, grid_rows, &g->cams[v])) {
		view_fit_camera(&a, v, grid_cols, grid_rows, 0.66,
		    fine ? 2.0 * dots.sx / dots.sy : 0.0, &g->cams[v]);
		g->cam_cols[v] = grid_cols;
		g->cam_rows[v] = grid_rows;
	}
	grid = grid_create(grid_cols, grid_rows);
	row = malloc(row_size);
	render_airplane_camera(grid, &a, v, NULL, &g->cams[v]);
	for (int y = 0; y < rows - (fine ? 1 : 0) && row != NULL; y++)
		mvwaddstr(w, y0 + 1 + y, x0, dots_row(g, dots, grid, y, row,
		    row_size));
	grid_free(grid);
	if (fine && row != NULL) {
		/* The scale, as the same camera draws it in characters. */
		struct view_camera cam = g->cams[v];
		cam.fixed_m_per_col *= dots.sx;
		cam.cell_aspect = 0.0;
		grid = grid_create(cols, rows);
		render_airplane_camera(grid, &a, v, NULL, &cam);
		mvwaddstr(w, y0 + rows, x0, grid_row(grid, rows - 1, row));
		grid_free(grid);
	}
	free(row);
}

/* The whole airplane's wing spanload, live, as `plot spanload` draws it
 * (with the copy's changes): where the stall starts is where the o's
 * reach the dashes. */
static void draw_spanload(struct designer *g, WINDOW *w, int y0, int x0,
    int rows, int cols)
{
	static struct plot p;
	const struct design *d = session_design(g->copy);
	struct grid *grid;
	char why[256], *row;

	/* On a flap's row, the landing flaps' (`plot spanload --flaps
	 * landing`). The plot's own legend is wider than the column: its
	 * marks said in the title instead. */
	bool flaps = g->sel < g->n_rows && flap_row(&g->rows[g->sel]);

	tui_cell(g->t, w, y0, x0, cols, flaps ? "flaps down: .clean ostall -max" :
	    "c_l: *cruise ostall -max (L)");
	if (d == NULL || !plots_spanload(g->t->s, d, flaps, &p, why,
	    sizeof why)) {
		tui_cell(g->t, w, y0 + 1, x0, cols, d == NULL ? "no design" : why);
		return;
	}
	grid = grid_create(cols, rows);
	row = malloc((size_t)cols + 1);
	render_plot(grid, &p);
	for (int y = 0; y < rows - 1 && row != NULL; y++)
		mvwaddnstr(w, y0 + 1 + y, x0, grid_row(grid, y, row), cols);
	free(row);
	grid_free(grid);
}

static void draw_section(struct designer *g, WINDOW *w, int y0, int x0,
    int rows, int cols)
{
	const struct design_part *p = part_of(g);
	struct naca_section sec;
	struct grid *grid;
	char *row;

	if (p == NULL || airfoil_parse_naca(panel_of(g, p)->naca, &sec) !=
	    PHYS_OK)
		return;
	{
		char title[48];
		snprintf(title, sizeof title, "section NACA %s", sec.code);
		tui_cell(g->t, w, y0, x0, cols, title);
	}
	{
		/* In places as the views have them. */
		struct dots dots = dots_of(g);
		size_t row_size = (size_t)cols * 4 + 1;
		grid = grid_create(dots.sx * cols, dots.sy * rows);
		row = malloc(row_size);
		render_section_cells(grid, &sec, 2.0 * dots.sx / dots.sy);
		for (int y = 0; y < rows && row != NULL; y++)
			mvwaddstr(w, y0 + 1 + y, x0, dots_row(g, dots, grid, y, row,
			    row_size));
	}
	free(row);
	grid_free(grid);
}

/* A figure's label in the 12 columns a designer's half-row gives it. */
#define FIG_CELL_W 22     /* a figure's cell, two to a row, a column apart */
#define FIG_LABEL_W 11

/* A figure's label in room columns: itself, or its shorter form where
 * it has one (a cue takes the value's place and more). */
static const char *label_in(const char *label, int room)
{
	static const char *const shorter[][3] = {
		{ "static margin", "stat. margin", "margin" },
		{ "thrust/weight", "thrust/wt", "T/W" },
		{ "power/weight", "power/wt", "P/W" },
		{ "stall starts", "stall at", "onset" },
		{ "takeoff roll", "takeoff", "takeoff" },
		{ "best climb", "climb", "climb" },
		{ "cruise Mach", "Mach", "Mach" },
		{ "aspect ratio", "aspect", "AR" },
		{ "C_L,max flaps", "CLmax flaps", "CLmax fl" },
		{ "stall, flaps", "stall flaps", "stall fl" },
		{ "wing loading", "wing load", "W/S" },
		{ "stall speed", "stall", "stall" },
	};

	for (size_t i = 0; i < sizeof shorter / sizeof shorter[0]; i++)
		if (strcmp(label, shorter[i][0]) == 0)
			for (int k = 0; k < 3; k++)
				if (tui_width(shorter[i][k]) <= room)
					return shorter[i][k];
	return label;
}

/* One figure in its cell at (y, x): its label and value, or, in trouble,
 * "!", its label and the trouble in words. */
static void figure_cell(struct designer *g, int y, int x,
    const struct summary_row *r)
{
	if (r->cue != NULL) {
		attr_t a = A_BOLD | (g->t->colour ? COLOR_PAIR(COL_TROUBLE) : 0);
		int room = FIG_CELL_W - 2 - tui_width(r->cue);
		wattron(g->win, a);
		mvwaddch(g->win, y, x, '!');
		tui_cell(g->t, g->win, y, x + 1, room, label_in(r->label, room));
		tui_cell(g->t, g->win, y, x + 2 + room, FIG_CELL_W - 2 - room,
		    r->cue);
		wattroff(g->win, a);
		return;
	}
	{
		/* A long value takes room from the label. */
		int value_w = tui_width(r->value) > FIG_CELL_W - 1 - FIG_LABEL_W ?
		    tui_width(r->value) : FIG_CELL_W - 1 - FIG_LABEL_W;
		int label_w = FIG_CELL_W - 1 - value_w;
		tui_cell(g->t, g->win, y, x, label_w, label_in(r->label, label_w));
		tui_cell(g->t, g->win, y, x + label_w + 1, value_w, r->value);
	}
}

static void draw_figures(struct designer *g, int top, int bottom)
{
	struct summary_row rows[SUMMARY_ROWS_MAX];
	char why[256];
	int n = summary_rows_of(g->copy, NULL, !g->surface ? SUMMARY_BODY :
	    flap_row(&g->rows[g->sel]) ? SUMMARY_SURFACE_FLAPS : SUMMARY_SURFACE,
	    rows, why, sizeof why);

	if (n == 0) {
		/* Why there are none: it may name a part. */
		char shown[sizeof why * 9];
		tui_shown(g->t, why, shown, sizeof shown);
		tui_cell(g->t, g->win, top, 2, LEFT_W - 3, shown);
	}
	/* Two columns of figures, each with its cue in words. */
	for (int i = 0; i < n; i++) {
		int y = top + i / 2, x = 1 + (i % 2) * (FIG_CELL_W + 1);
		if (y > bottom)
			break;
		figure_cell(g, y, x, &rows[i]);
	}
}

static void draw(struct designer *g)
{
	struct tui *t = g->t;
	const struct design_part *p = part_of(g);
	int h = t->h, w = t->w, right = w - LEFT_W - 1;
	int list_h = h - 10 - ABOUT_ROWS;
	char title[DESIGN_ID_SIZE + 256], panel[40] = "";

	if (t->too_small) {
		tui_draw_too_small(t, g->win, "(the designer waits, changes kept: "
		    "make the window larger)");
		return;
	}
	werase(g->win);
	tui_box(t, g->win);
	if (g->surface && g->panel < g->n_panels)
		snprintf(panel, sizeof panel, ", panel %d of %d", g->panel + 1,
		    g->n_panels);
	else if (g->surface)
		snprintf(panel, sizeof panel, ", all %d panels", g->n_panels);
	{
		/* Where its figures are found, when not at sea level on a
		 * standard day (the hangar's figures name them in rows). */
		const struct session_conditions *sc = session_conditions(g->copy);
		char field[48], day[48], at[128] = "";
		if (sc->field_m != 0.0 || sc->isa_dt_k != 0.0) {
			report_format_cell(t->s, sc->field_m, Q_ALTITUDE, field,
			    sizeof field);
			report_format_cell(t->s, sc->isa_dt_k, Q_TEMP_DIFF, day,
			    sizeof day);
			snprintf(at, sizeof at, "; field %s, ISA %s%s", field,
			    sc->isa_dt_k > 0.0 ? "+" : "", day);
		}
		snprintf(title, sizeof title, " %s designer: %s%s%s%s ", p == NULL ?
		    "Part" : p->type == PART_FUSELAGE ? "Fuselage" : g->surface ?
		    "Wing" : "Part", g->id, panel, g->n_done > 0 ? " (changed)" : "",
		    at);
	}
	tui_cell(t, g->win, 0, 2, w - 4, title);
	if (t->ascii)
		mvwvline(g->win, 1, LEFT_W, '|', h - 4);
	else
		mvwvline_set(g->win, 1, LEFT_W, WACS_VLINE, h - 4);
	draw_rows(g, 1, list_h);
	draw_about(g, list_h + 1);
	draw_figures(g, list_h + 2 + ABOUT_ROWS, h - 4);
	if (g->surface) {
		int top_rows = (h - 4) / 2 - 1, front_rows = (h - 4) / 4;
		draw_part_view(g, g->win, 1, LEFT_W + 2, top_rows - 1, right - 2,
		    VIEW_TOP, "from above");
		if (g->spanload) {
			/* The spanload takes the view from ahead's rows too. */
			draw_spanload(g, g->win, 1 + top_rows, LEFT_W + 2,
			    h - 5 - top_rows - 1, right - 2);
		} else {
			draw_part_view(g, g->win, 1 + top_rows, LEFT_W + 2,
			    front_rows - 1, right - 2, VIEW_FRONT, "from ahead");
			draw_section(g, g->win, 1 + top_rows + front_rows, LEFT_W + 2,
			    h - 5 - top_rows - front_rows - 1, right - 2);
		}
	} else {
		draw_part_view(g, g->win, 1, LEFT_W + 2, h - 7, right - 2,
		    VIEW_SIDE, "from the side");
	}
	/* What the last step did, over two rows, and the keys on the frame. */
	if (g->said_error && t->colour)
		wattron(g->win, COLOR_PAIR(COL_TROUBLE));
	{
		char said[sizeof g->said + 4];
		snprintf(said, sizeof said, "%s%s", g->said_error ? "! " : "",
		    g->said);
		tui_paragraph(t, g->win, h - 3, 2, w - 3, 2, said, NULL);
	}
	if (g->said_error && t->colour)
		wattroff(g->win, COLOR_PAIR(COL_TROUBLE));
	{
		size_t n;
		const struct key_binding *k = key_bindings(&n);
		char bar[512] = "";
		for (size_t i = 0; i < n; i++)
			if (k[i].area == AREA_DESIGNER && k[i].bar != NULL &&
			    (g->surface || (k[i].action != ACT_PREV_PANEL &&
			    k[i].action != ACT_NEXT_PANEL)))
				snprintf(bar + strlen(bar), sizeof bar - strlen(bar),
				    "%s%s %s", bar[0] ? "  " : " ", k[i].key, k[i].bar);
		tui_cell(t, g->win, h - 1, 2, w - 4, bar);
	}
	/* The cursor on the selected row's value: where it is being typed. */
	{
		int first = g->sel >= list_h ? g->sel - list_h + 1 : 0;
		wmove(g->win, 1 + g->sel - first, VALUE_X + (g->typing ?
		    (int)strlen(g->typed) : 0));
	}
	wnoutrefresh(g->win);
}

/* --- Typing a value ---------------------------------------------------- */

static void start_typing(struct designer *g, const char *first)
{
	g->typing = true;
	snprintf(g->typed, sizeof g->typed, "%s", first);
}

/* A key while typing: true when it was taken. */
static void type_key(struct designer *g, const char *name, int kind, wint_t ch)
{
	size_t len = strlen(g->typed);

	if (strcmp(name, "Esc") == 0) {
		g->typing = false;
	} else if (strcmp(name, "Enter") == 0) {
		g->typing = false;
		if (len > 0)
			set_row(g, &g->rows[g->sel], g->typed);
	} else if (strcmp(name, "Backspace") == 0) {
		if (len > 0)
			g->typed[len - 1] = '\0';
	} else if (kind != KEY_CODE_YES && ch > ' ' && ch < 127 &&
	    len + 1 < sizeof g->typed) {
		g->typed[len] = (char)ch;
		g->typed[len + 1] = '\0';
	}
}

/* --- The loop ----------------------------------------------------------- */

/* Enter: the changes made on the real design, one `set` each. */
/* Runs the n lines on the design as one undo step, part id's mass then
 * set to mass (the copy's, where a later change of area scaled a mass
 * set before it), saying text after. */
static void replay(struct tui *t, const char *id, char lines[][TUI_PROMPT_MAX],
    int n, double mass, const char *text)
{
	const struct design *d;
	int i;

	session_begin_batch(t->s);
	tui_run_quietly(t, lines, n, text);
	d = session_design(t->s);
	i = d != NULL ? design_find_part(d, id) : -1;
	if (i >= 0 && isfinite(mass) && fabs(d->parts[i].mass_kg - mass) >
	    1e-9 * fmax(mass, 1.0)) {
		char fix[1][TUI_PROMPT_MAX];
		snprintf(fix[0], sizeof fix[0], "set %s mass_kg %.9g", id, mass);
		tui_run_quietly(t, fix, 1, text);
	}
	session_end_batch(t->s);
}

static void apply(struct designer *g)
{
	const struct design_part *want = part_of(g);
	static char lines[DONE_MAX + 1][TUI_PROMPT_MAX];
	char text[128];

	if (g->n_done == 0)
		return;
	for (int i = 0; i < g->n_done; i++)
		snprintf(lines[i], sizeof lines[0], "%s", g->done[i].line);
	snprintf(text, sizeof text, "The designer's %d change%s kept: 'u' "
	    "takes %s back.", g->n_done, g->n_done == 1 ? "" : "s",
	    g->n_done == 1 ? "it" : "them all");
	replay(g->t, g->id, lines, g->n_done, want != NULL ? want->mass_kg : NAN,
	    text);
}

/* Esc: the changes kept aside for the hangar's 'u', and said, each by
 * what it changed ("span_m on panel 1, taper"). */
static void drop(struct designer *g)
{
	struct tui *t = g->t;
	const struct design_part *p = part_of(g);
	char what[600] = "", text[800];

	t->n_dropped = 0;
	if (g->n_done == 0)
		return;
	for (int i = 0; i < g->n_done && i < TUI_DROPPED_MAX; i++) {
		const char *at = strchr(g->done[i].key, '@');
		size_t used = strlen(what);
		snprintf(t->dropped[t->n_dropped++], TUI_PROMPT_MAX, "%s",
		    g->done[i].line);
		if (at != NULL)
			snprintf(what + used, sizeof what - used, "%s%.*s on panel %s",
			    used ? ", " : "", (int)(at - g->done[i].key),
			    g->done[i].key, at + 1);
		else
			snprintf(what + used, sizeof what - used, "%s%s", used ? ", " :
			    "", g->done[i].key);
	}
	snprintf(t->dropped_id, sizeof t->dropped_id, "%s", g->id);
	t->dropped_mass = p != NULL ? p->mass_kg : NAN;
	t->dropped_generation = session_generation(t->s);
	snprintf(text, sizeof text, "The designer's %d change%s dropped (%s): "
	    "'u' brings %s back.", g->n_done, g->n_done == 1 ? "" : "s", what,
	    g->n_done == 1 ? "it" : "them");
	tui_say(t, text);
}

bool designer_restore_dropped(struct tui *t)
{
	char text[128];
	int n = t->n_dropped;

	if (n == 0 || session_generation(t->s) != t->dropped_generation) {
		t->n_dropped = 0;
		return false;
	}
	t->n_dropped = 0;
	snprintf(text, sizeof text, "The designer's %d change%s put back: 'u' "
	    "takes %s away again.", n, n == 1 ? "" : "s", n == 1 ? "it" :
	    "them");
	replay(t, t->dropped_id, t->dropped, n, t->dropped_mass, text);
	return true;
}

void designer_screen(struct tui *t, const char *id)
{
	static struct designer g;
	const struct design *d = session_design(t->s);
	const struct design_part *p;
	bool done = false, redraw = true;

	if (d == NULL || id[0] == '\0' || design_find_part(d, id) < 0) {
		tui_say(t, "No part is selected: pick one in the parts list.");
		return;
	}
	memset(&g, 0, sizeof g);
	g.t = t;
	snprintf(g.id, sizeof g.id, "%s", id);
	g.copy = session_create(session_data_dir(t->s));
	session_set_read_only(g.copy, true);
	session_set_charset_utf8(g.copy, session_charset_utf8(t->s));
	session_set_units(g.copy, session_units(t->s));
	session_set_speech(g.copy, session_speech(t->s));
	session_set_verbosity(g.copy, 0);
	session_open_design(g.copy, d, "");
	/* Its figures at the hangar's conditions (a mission's field and
	 * day), so the two never disagree. */
	session_set_conditions(g.copy, session_conditions(t->s));
	session_set_output(g.copy, on_copy_line, &g);
	p = part_of(&g);
	g.surface = (PART_SURFACES & PART_BIT(p->type)) != 0;
	g.n_panels = p->n_panels[SIDE_RIGHT];
	build_rows(&g, p);
	g.win = newwin(t->h, t->w, 0, 0);
	keypad(g.win, TRUE);
	wtimeout(g.win, TUI_KEY_WAIT_MS);
	snprintf(g.said, sizeof g.said, "Left/Right move a slider, digits type a "
	    "value; Enter keeps the changes, Esc drops.");
	while (!done && !t->quit) {
		const struct key_binding *b;
		wint_t ch;
		int kind;
		char name[32];

		/* Drawn after a key, not on every wait: the figures cost. */
		if (redraw) {
			draw(&g);
			doupdate();
			redraw = false;
		}
		kind = tui_get_key(g.t, g.win, &ch);
		if (kind == ERR)
			continue;
		redraw = true;
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Resize") == 0) {
			/* Laid out again; on a screen too small it waits, the
			 * steps taken kept. */
			g.win = tui_full_window(t, g.win, TUI_KEY_WAIT_MS);
			continue;
		}
		if (t->too_small)
			continue;
		if (g.typing) {
			type_key(&g, name, kind, ch);
			continue;
		}
		if (kind != KEY_CODE_YES && ((ch >= '0' && ch <= '9') || ch == '-' ||
		    ch == '.')) {
			char first[2] = { (char)ch, '\0' };
			start_typing(&g, first);
			continue;
		}
		if ((b = key_find(AREA_DESIGNER, name)) == NULL)
			continue;
		switch (b->action) {
		case ACT_PREV:
			g.sel = g.sel > 0 ? g.sel - 1 : 0;
			break;
		case ACT_NEXT:
			g.sel = g.sel + 1 < g.n_rows ? g.sel + 1 : g.sel;
			break;
		case ACT_LEFT:
			nudge(&g, -1);
			break;
		case ACT_RIGHT:
			nudge(&g, 1);
			break;
		case ACT_MUCH_LESS:
			nudge(&g, -10);
			break;
		case ACT_MUCH_MORE:
			nudge(&g, 10);
			break;
		case ACT_PREV_PANEL:
			if (g.surface && g.panel > 0)
				g.panel--;
			break;
		case ACT_NEXT_PANEL:
			if (g.surface && g.panel < g.n_panels)
				g.panel++;
			break;
		case ACT_TYPE:
			start_typing(&g, "");
			break;
		case ACT_SPANLOAD:
			g.spanload = g.surface && !g.spanload;
			break;
		case ACT_APPLY:
			apply(&g);
			done = true;
			break;
		case ACT_HELP:
			tui_show_keys(t, AREA_DESIGNER);
			touchwin(g.win);    /* a resize meanwhile comes next */
			break;
		default:
			done = true;     /* Esc: the copy goes, unused */
			drop(&g);
			break;
		}
	}
	/* Stopped from outside (a kill, a hang-up, the terminal gone): the
	 * changes made on the design as Enter makes them, so the unsaved
	 * work the game then keeps has them too. */
	if (t->gone && !done)
		apply(&g);
	session_destroy(g.copy);
	delwin(g.win);
	t->dirty = true;
	touchwin(stdscr);
}
