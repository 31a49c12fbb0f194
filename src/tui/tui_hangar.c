/*
 * The hangar's panes: the title, the design's parts, the drawing, the live
 * figures, what the last command said, the command line and the help bar.
 *
 *   +--------------------------------------------------------------+
 *   | title                                                        |
 *   | parts      | drawing (top, side, front)       | figures       |
 *   | status: what the last command said (2 rows)                  |
 *   | the mission, or the command line                             |
 *   | help bar                                                     |
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../game/command.h"
#include "../mission/mission.h"
#include "../mission/require.h"
#include "../model/design.h"
#include "../render/grid.h"
#include "tui_int.h"

#define PARTS_W 20
#define FIGURES_W 30
#define BOTTOM_ROWS 4      /* status (2), line, bar */
#define MISSING_W (FIGURES_W - 5)   /* why a figure is missing, under it */
#define FIGURE_LABEL_W 13           /* a figure's label column */

void hangar_free(struct tui *t)
{
	WINDOW **all[] = { &t->title, &t->parts, &t->drawing, &t->figures,
		&t->status, &t->line, &t->bar };

	for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
		if (*all[i] != NULL) {
			delwin(*all[i]);
			*all[i] = NULL;
		}
}

void hangar_layout(struct tui *t)
{
	int mid_h, view_w;

	hangar_free(t);
	getmaxyx(stdscr, t->h, t->w);
	t->too_small = t->w < TUI_MIN_W || t->h < TUI_MIN_H;
	t->dirty = true;
	if (t->too_small)
		return;
	mid_h = t->h - 1 - BOTTOM_ROWS;
	view_w = t->w - PARTS_W - FIGURES_W;
	t->title = newwin(1, t->w, 0, 0);
	t->parts = newwin(mid_h, PARTS_W, 1, 0);
	t->drawing = newwin(mid_h, view_w, 1, PARTS_W);
	t->figures = newwin(mid_h, FIGURES_W, 1, PARTS_W + view_w);
	t->status = newwin(2, t->w, 1 + mid_h, 0);
	t->line = newwin(1, t->w, 3 + mid_h, 0);
	t->bar = newwin(1, t->w, 4 + mid_h, 0);
	/* Keys are read in the window that holds the cursor, so reading
	 * does not repaint another over it. */
	{
		WINDOW *all[] = { t->title, t->parts, t->drawing, t->figures,
			t->status, t->line, t->bar };
		for (size_t i = 0; i < sizeof all / sizeof all[0]; i++) {
			keypad(all[i], TRUE);
			wtimeout(all[i], TUI_KEY_WAIT_MS);
		}
	}
}

void tui_box(const struct tui *t, WINDOW *w)
{
	/* Line drawing as UTF-8 characters, not the alternate character set,
	 * which PuTTY ignores in UTF-8 mode; plain ASCII otherwise. */
	if (t->ascii)
		wborder(w, '|', '|', '-', '-', '+', '+', '+', '+');
	else
		box_set(w, WACS_VLINE, WACS_HLINE);
}

/* A pane's frame with its title; the focused one is marked with '>'. */
static void frame(struct tui *t, WINDOW *w, const char *title,
    bool focused)
{
	char shown[160];

	tui_box(t, w);
	if (focused)
		wattron(w, A_BOLD);
	snprintf(shown, sizeof shown, "%s%s ", focused ? "> " : " ", title);
	tui_cell(t, w, 0, 1, getmaxx(w) - 2, shown);
	if (focused)
		wattroff(w, A_BOLD);
}

/* A one-row window as a band in reverse video holding text. */
static void draw_band(struct tui *t, WINDOW *w, const char *text)
{
	werase(w);
	wattron(w, A_REVERSE);
	mvwhline(w, 0, 0, ' ', t->w);
	tui_cell(t, w, 0, 0, t->w, text);
	wattroff(w, A_REVERSE);
	wnoutrefresh(w);
}

static void draw_title(struct tui *t)
{
	static const char head[] = " Remove Before Takeoff - hangar - ";
	const struct design *d = session_design(t->s);
	const char *dirty = d != NULL && session_design_dirty(t->s) ?
	    " (not saved)" : "";
	char name[TUI_SHOWN_NAME_SIZE], cut[sizeof name], text[sizeof name + 64];

	/* The name cut to leave room for whether it is saved. */
	if (d != NULL)
		tui_cut(tui_shown(t, d->name, name, sizeof name), t->w - (int)(
		    sizeof head - 1 + strlen(dirty)), cut, sizeof cut);
	snprintf(text, sizeof text, "%s%s%s", head, d != NULL ? cut :
	    "no design open (':' then 'open trainer')", dirty);
	draw_band(t, t->title, text);
}

/* The first row of the parts list shown, so the selection is in sight. */
static int parts_top(const struct tui *t, int rows)
{
	return t->part_sel < rows ? 0 : t->part_sel - rows + 1;
}

/* The rows a figure takes: its own, its cue's, and those of why it
 * cannot be found, wrapped. */
static int figure_rows(const struct summary_row *r)
{
	int n = 1 + (r->cue != NULL) + (r->was[0] != '\0');

	for (const char *p = r->missing; *p != '\0'; n++) {
		p += tui_wrap(p, MISSING_W);
		while (*p == ' ')
			p++;
	}
	return n;
}

/* The row (from 0) figure i starts on. */
static int figure_row(const struct tui *t, int i)
{
	int y = 0;

	for (int k = 0; k < i && k < t->n_figs; k++)
		y += figure_rows(&t->figs[k]);
	return y;
}

/* The first row shown of rows, so the selected figure is in sight. */
static int figures_top(const struct tui *t, int rows)
{
	int end = figure_row(t, t->fig_sel + 1);

	return end > rows ? end - rows : 0;
}

static void draw_parts(struct tui *t)
{
	const struct design *d = session_design(t->s);
	int rows = getmaxy(t->parts) - 2, top;

	werase(t->parts);
	frame(t, t->parts, "Parts", t->focus == AREA_PARTS);
	if (d == NULL || d->n_parts == 0) {
		mvwaddstr(t->parts, 1, 2, d == NULL ? "(no design)" : "(no parts:");
		if (d != NULL)
			mvwaddstr(t->parts, 2, 2, " 'a' adds one)");
		wnoutrefresh(t->parts);
		return;
	}
	top = parts_top(t, rows);
	for (int i = top; i < d->n_parts && i - top < rows; i++) {
		bool sel = i == t->part_sel;
		if (sel)
			wattron(t->parts, A_REVERSE);
		mvwprintw(t->parts, 1 + i - top, 1, "%c %-*s", sel ? '>' : ' ',
		    PARTS_W - 5, "");
		tui_cell(t, t->parts, 1 + i - top, 3, PARTS_W - 5, d->parts[i].id);
		if (sel)
			wattroff(t->parts, A_REVERSE);
	}
	wnoutrefresh(t->parts);
}

static void draw_drawing(struct tui *t)
{
	const struct design *d = session_design(t->s);
	int h = getmaxy(t->drawing) - 2, w = getmaxx(t->drawing) - 2;
	static struct airplane_def a;
	struct view_marks marks;
	struct grid *g;
	char err[256], title[64], *row;
	size_t row_size = (size_t)w * 4 + 1;

	werase(t->drawing);
	snprintf(title, sizeof title, "%c%s view (v), zoom %gx",
	    view_name(t->view)[0] - 'a' + 'A', view_name(t->view) + 1,
	    t->cam.zoom);
	frame(t, t->drawing, title, t->focus == AREA_VIEW);
	if (d == NULL || !design_to_airplane(d, &a, NULL, err, sizeof err)) {
		mvwaddnstr(t->drawing, 1, 2, d == NULL ? "Nothing to draw yet." :
		    "Not an airplane yet:", w - 2);
		if (d != NULL) {
			/* Why, wrapped in the pane: it may name a part. */
			char *why = tui_shown_dup(t, err);
			tui_paragraph(t, t->drawing, 2, 2, w - 2, h - 1, why, NULL);
			free(why);
		}
		wnoutrefresh(t->drawing);
		return;
	}
	g = grid_create(w, h);
	row = malloc(row_size);
	render_airplane_camera(g, &a, t->view, view_marks_of(&a, &marks) ?
	    &marks : NULL, &t->cam);
	for (int y = 0; y < h && row != NULL; y++) {
		if (session_draw_utf8(t->s))
			grid_row_utf8(g, y, row, row_size);
		else
			grid_row(g, y, row);
		mvwaddstr(t->drawing, 1 + y, 1, row);
		/* C, N and T in colour too, where there is colour. */
		for (int x = 0; t->colour && x < w; x++) {
			char c = grid_get(g, x, y);
			if ((c == 'C' || c == 'N' || c == 'T') && y < h - 1)
				mvwchgat(t->drawing, 1 + y, 1 + x, 1, A_BOLD, COL_MARK,
				    NULL);
		}
	}
	free(row);
	grid_free(g);
	tui_cell(t, t->drawing, h + 1, 2, w - 1, " C mass N neutral T thrust ");
	wnoutrefresh(t->drawing);
}

void hangar_pick_row(struct tui *t, int row)
{
	const struct design *d = session_design(t->s);

	if (row < 0)
		return;
	if (t->focus == AREA_PARTS && d != NULL) {
		int i = parts_top(t, getmaxy(t->parts) - 2) + row;
		if (i < d->n_parts)
			t->part_sel = i;
	} else if (t->focus == AREA_FIGURES && !t->big) {
		/* Rows of cues and reasons belong to the figure above them. */
		row += figures_top(t, getmaxy(t->figures) - 2);
		for (int i = 0, y = 0; i < t->n_figs; i++) {
			int rows = figure_rows(&t->figs[i]);
			if (row < y + rows) {
				t->fig_sel = i;
				break;
			}
			y += rows;
		}
	}
	t->dirty = true;
}

void hangar_select_newest(struct tui *t)
{
	const struct design *d = session_design(t->s);

	if (d != NULL && d->n_parts > 0)
		t->part_sel = d->n_parts - 1;
	t->focus = AREA_PARTS;
	t->dirty = true;
}

/* The design the figures are compared with: the open one's file as
 * last opened or saved, else the mission's start; NULL for none, its
 * name in words into what. */
const struct design *hangar_compared_design(const struct tui *t,
    const char **what)
{
	const char *path;
	const struct design *d = session_design_as_filed(t->s, &path);
	const struct mission *m = session_mission(t->s);

	*what = "saved";
	if (d == NULL && m != NULL) {
		*what = "start";
		d = &m->start;
	}
	return d;
}

/* Under each figure, its value in the design compared with, where the
 * two differ as shown. */
static void compare_figures(struct tui *t)
{
	static struct summary_row was[SUMMARY_ROWS_MAX];
	const char *what;
	const struct design *base = hangar_compared_design(t, &what);
	char why[256];
	int n;

	t->compare_what = what;
	for (int i = 0; i < t->n_figs; i++)
		t->figs[i].was[0] = '\0';
	if (!t->compare || base == NULL)
		return;
	n = summary_rows(t->s, base, was, why, sizeof why);
	for (int i = 0; i < t->n_figs; i++)
		for (int k = 0; k < n; k++)
			if (strcmp(t->figs[i].label, was[k].label) == 0 &&
			    strcmp(t->figs[i].value, was[k].value) != 0)
				snprintf(t->figs[i].was, sizeof t->figs[i].was, "%s",
				    was[k].value);
}

void hangar_refresh_figures(struct tui *t)
{
	const struct mission *m = session_mission(t->s);

	t->n_figs = summary_rows(t->s, NULL, t->figs, t->figs_why,
	    sizeof t->figs_why);
	compare_figures(t);
	t->mission_met = -1;
	if (m != NULL && session_design(t->s) != NULL) {
		static struct req_result res[MISSION_REQUIREMENTS_MAX];
		const struct clmax_table *table = session_clmax(t->s, NULL);
		char why[512];
		t->mission_met = mission_judge(m, session_design(t->s), table, res);
		t->mission_fair = mission_changes_allowed(m, session_design(t->s),
		    why, sizeof why);
		/* The first not met, to say what is left. */
		t->mission_next[0] = '\0';
		for (int i = 0; i < m->n_requirements; i++)
			if (!res[i].met) {
				snprintf(t->mission_next, sizeof t->mission_next, "%s",
				    m->requirements[i].id);
				break;
			}
	}
	if (t->fig_sel >= t->n_figs)
		t->fig_sel = t->n_figs > 0 ? t->n_figs - 1 : 0;
}

/* Digits five rows tall, for a player who finds the text too small:
 * three columns each, '#' for a lit cell. */
static const char *const big_glyphs[][5] = {
	['0'] = { "###", "# #", "# #", "# #", "###" },
	['1'] = { " # ", "## ", " # ", " # ", "###" },
	['2'] = { "###", "  #", "###", "#  ", "###" },
	['3'] = { "###", "  #", " ##", "  #", "###" },
	['4'] = { "# #", "# #", "###", "  #", "  #" },
	['5'] = { "###", "#  ", "###", "  #", "###" },
	['6'] = { "###", "#  ", "###", "# #", "###" },
	['7'] = { "###", "  #", "  #", "  #", "  #" },
	['8'] = { "###", "# #", "###", "# #", "###" },
	['9'] = { "###", "# #", "###", "  #", "###" },
	['.'] = { "   ", "   ", "   ", "   ", " # " },
	['-'] = { "   ", "   ", "###", "   ", "   " },
};

/* The selected figure's number in big digits from row y, its label and
 * unit above; the rows it took. */
static int draw_big(struct tui *t, int y)
{
	const struct summary_row *r = &t->figs[t->fig_sel];
	const char *unit = r->value, *missing = r->missing;
	int glyphs = 0, room = (FIGURES_W - 3) / 4;

	while (*unit != '\0' && strchr("0123456789.-", *unit) != NULL)
		unit++;
	if (*unit == ' ') {
		char label[128];
		snprintf(label, sizeof label, "%s (%s)", r->label, unit + 1);
		tui_cell(t, t->figures, y, 2, FIGURES_W - 4, label);
	} else {
		tui_cell(t, t->figures, y, 2, FIGURES_W - 4, r->label);
	}
	for (const char *c = r->value; c < unit && glyphs < room; c++, glyphs++)
		for (int k = 0; k < 5; k++) {
			const char *g = big_glyphs[(unsigned char)*c][k];
			for (int x = 0; x < 3; x++)
				if (g[x] == '#') {
					if (t->ascii)
						mvwaddch(t->figures, y + 1 + k, 2 + 4 * glyphs + x,
						    '#');
					else
						mvwaddstr(t->figures, y + 1 + k, 2 + 4 * glyphs + x,
						    "\u2588");
				}
		}
	/* A figure not found has no digits: why, in their place. */
	for (int k = 1; k <= 5 && *missing != '\0'; k++) {
		int cut = tui_wrap(missing, FIGURES_W - 4);
		mvwaddnstr(t->figures, y + k, 2, missing, cut);
		missing += cut;
		while (*missing == ' ')
			missing++;
	}
	if (r->cue != NULL) {
		mvwaddstr(t->figures, y + 6, 2, "! ");
		tui_cell(t, t->figures, y + 6, 4, FIGURES_W - 6, r->cue);
	}
	return 7;
}

/* A figure's row: its label in its column, its value after. */
static void figure_line(struct tui *t, int y, bool sel,
    const struct summary_row *r)
{
	mvwprintw(t->figures, y, 1, "%c%-*s", sel ? '>' : ' ', FIGURES_W - 3,
	    "");
	tui_cell(t, t->figures, y, 2, FIGURE_LABEL_W, r->label);
	tui_cell(t, t->figures, y, 3 + FIGURE_LABEL_W, FIGURES_W - 4 -
	    FIGURE_LABEL_W, r->value);
}

static void draw_figures(struct tui *t)
{
	int rows = getmaxy(t->figures) - 2;

	werase(t->figures);
	frame(t, t->figures, !t->compare ? "Figures" :
	    strcmp(t->compare_what, "saved") == 0 ? "Figures, and saved" :
	    "Figures, and at start", t->focus == AREA_FIGURES);
	if (t->big && t->n_figs > 0) {
		int used = draw_big(t, 1);
		for (int i = 0, y = 1 + used; i < t->n_figs && y <= rows; i++, y++)
			figure_line(t, y, i == t->fig_sel, &t->figs[i]);
		wnoutrefresh(t->figures);
		return;
	}
	if (t->n_figs == 0) {
		/* Why there are none, wrapped at words in the pane's rows. */
		char why[sizeof t->figs_why * 9];
		tui_paragraph(t, t->figures, 1, 2, FIGURES_W - 4, rows,
		    tui_shown(t, t->figs_why, why, sizeof why), NULL);
	}
	for (int i = 0, y = 1 - figures_top(t, rows); i < t->n_figs && y <= rows;
	    i++) {
		const struct summary_row *r = &t->figs[i];
		bool sel = t->focus == AREA_FIGURES && i == t->fig_sel;
		if (sel)
			wattron(t->figures, A_REVERSE);
		if (y >= 1)
			figure_line(t, y, sel, r);
		y++;
		if (sel)
			wattroff(t->figures, A_REVERSE);
		if (r->was[0] != '\0') {
			if (y >= 1 && y <= rows) {
				tui_cell(t, t->figures, y, 3, FIGURE_LABEL_W - 1,
				    t->compare_what);
				tui_cell(t, t->figures, y, 3 + FIGURE_LABEL_W,
				    FIGURES_W - 4 - FIGURE_LABEL_W, r->was);
			}
			y++;
		}
		if (r->cue != NULL && y < 1) {
			y++;
		} else if (r->cue != NULL && y <= rows) {
			/* The cue is words on a row of its own: colour only adds
			 * to it. */
			attr_t a = A_BOLD | (t->colour ? COLOR_PAIR(COL_TROUBLE) : 0);
			wattron(t->figures, a);
			mvwaddstr(t->figures, y, 3, "! ");
			tui_cell(t, t->figures, y++, 5, FIGURES_W - 7, r->cue);
			wattroff(t->figures, a);
		}
		for (const char *p = r->missing; *p != '\0' && y <= rows;) {
			int cut = tui_wrap(p, MISSING_W);
			if (y >= 1)
				mvwaddnstr(t->figures, y, 3, p, cut);
			y++;
			p += cut;
			while (*p == ' ')
				p++;
		}
	}
	wnoutrefresh(t->figures);
}

/* What the last command said, wrapped into the status's two rows: from
 * its first error, or else from T.B.D.'s last line (the next step, which a
 * long answer would push out of sight), or else from its first line. */
static void draw_status(struct tui *t)
{
	int width = t->w - 2, from = -1, rows = 0;
	struct { int line, offset, len; } row[64];

	werase(t->status);
	for (int i = 0; i < t->n_out && from < 0; i++)
		if (t->out_error[i])
			from = i;
	for (int i = t->n_out - 1; i >= 0 && from < 0; i--)
		if (strncmp(t->out[i], "T.B.D.: ", 8) == 0)
			from = i;
	if (from < 0)
		from = 0;
	for (int i = from; i < t->n_out && rows < 64; i++) {
		const char *p = t->out[i];
		do {
			/* The second row keeps room for the "(o: all of it)". */
			int w = rows == 0 ? width : width - 16;
			row[rows].line = i;
			row[rows].offset = (int)(p - t->out[i]);
			row[rows++].len = tui_wrap(p, w);
			p += tui_wrap(p, w);
			while (*p == ' ')
				p++;
		} while (*p != '\0' && rows < 64);
	}
	/* From the start: what was done comes first, and the figures it
	 * moved are in their pane too. */
	for (int r = 0, y = 0; r < rows && y < 2; r++, y++) {
		int i = row[r].line;
		if (t->out_error[i] && t->colour)
			wattron(t->status, COLOR_PAIR(COL_TROUBLE));
		mvwprintw(t->status, y, 0, "%s%.*s", t->out_error[i] &&
		    row[r].offset == 0 ? "! " : "  ", row[r].len, t->out[i] +
		    row[r].offset);
		if (t->out_error[i] && t->colour)
			wattroff(t->status, COLOR_PAIR(COL_TROUBLE));
	}
	if (rows > 2 || from > 0)
		mvwaddstr(t->status, 1, t->w - 16, " (o: all of it) ");
	wnoutrefresh(t->status);
}

/* The mission's state in a line, or how to start one: the state whole,
 * the title cut to the room left (at least 12 columns), the line to the
 * row's columns. */
static void draw_line(struct tui *t)
{
	const struct mission *m = session_mission(t->s);
	char state[TUI_SHOWN_NAME_SIZE + 96], next[TUI_SHOWN_NAME_SIZE];
	char title[TUI_SHOWN_NAME_SIZE], line[sizeof title + 16];
	int room;

	werase(t->line);
	if (m == NULL) {
		tui_cell(t, t->line, 0, 0, t->w,
		    "No mission: ':mission list' lists them.");
		wnoutrefresh(t->line);
		return;
	}
	if (t->mission_met >= 0 && t->mission_met == m->n_requirements &&
	    !t->mission_fair)
		snprintf(state, sizeof state, ": all %d met, but outside what it "
		    "allows ('m' says)", m->n_requirements);
	else if (t->mission_met >= 0 && t->mission_met == m->n_requirements)
		snprintf(state, sizeof state, ": all %d met; ':mission submit' "
		    "hands it in", m->n_requirements);
	else if (t->mission_met >= 0)
		snprintf(state, sizeof state, ": %d of %d met, not yet '%s' ('m' "
		    "says)", t->mission_met, m->n_requirements, tui_shown(t,
		    t->mission_next, next, sizeof next));
	else
		snprintf(state, sizeof state, " ('m': its requirements)");
	room = t->w - 8 - tui_width(state);
	if (room < 12)
		room = 12;
	/* The title gives way to the mission's id where both do not fit. */
	snprintf(line, sizeof line, "Mission %s", tui_shown(t, m->title, title,
	    sizeof title));
	if (tui_width(line) > 8 + room)
		snprintf(line, sizeof line, "Mission %s", tui_shown(t, m->id, title,
		    sizeof title));
	room = tui_cell(t, t->line, 0, 0, 8 + room, line);
	tui_cell(t, t->line, 0, room, t->w - room, state);
	wnoutrefresh(t->line);
}

/* Appends "KEY word" for the bar's bindings of area, while they fit in
 * room columns; of the keys of everywhere, those the focused area does not
 * take for its own. */
static void bar_items(enum key_area area, enum key_area focus, char *buf,
    size_t size, int room)
{
	size_t n, used = strlen(buf);
	const struct key_binding *k = key_bindings(&n);

	for (size_t i = 0; i < n; i++) {
		char item[64];
		if (k[i].area != area || k[i].bar == NULL ||
		    key_find(focus, k[i].key) != &k[i])
			continue;
		snprintf(item, sizeof item, "%s%s %s", used ? "  " : "", k[i].key,
		    k[i].bar);
		if ((int)(used + strlen(item)) > room || used + strlen(item) + 1 >
		    size)
			return;
		memcpy(buf + used, item, strlen(item) + 1);
		used += strlen(item);
	}
}

void hangar_bar_text(const struct tui *t, char *buf, size_t size)
{
	char any[512] = "";

	/* The keys of everywhere always show; the area's as many as fit
	 * before them. */
	bar_items(AREA_ANY, t->focus, any, sizeof any, t->w);
	buf[0] = '\0';
	bar_items(t->focus, t->focus, buf, size, t->w - (int)strlen(any) - 2);
	snprintf(buf + strlen(buf), size - strlen(buf), "%s%s", buf[0] ? "  " :
	    "", any);
}

static void draw_bar(struct tui *t)
{
	char text[1024];

	hangar_bar_text(t, text, sizeof text);
	draw_band(t, t->bar, text);
}

WINDOW *hangar_place_cursor(struct tui *t)
{
	WINDOW *w = t->parts;
	int y = 1, x = 1;

	if (t->too_small)
		return stdscr;
	switch (t->focus) {
	case AREA_PARTS:
		y = 1 + t->part_sel - parts_top(t, getmaxy(t->parts) - 2);
		break;
	case AREA_FIGURES:
		w = t->figures;
		y = 1 + figure_row(t, t->fig_sel) - figures_top(t,
		    getmaxy(t->figures) - 2);
		if (t->big)
			y = 1;           /* on the big figure's label */
		break;
	default:
		w = t->drawing;
		break;
	}
	wmove(w, y, x);
	wnoutrefresh(w);
	return w;
}

void tui_draw_too_small(struct tui *t, WINDOW *w, const char *waiting)
{
	char text[80];

	werase(w);
	snprintf(text, sizeof text, "needs %dx%d, have %dx%d", TUI_MIN_W,
	    TUI_MIN_H, t->w, t->h);
	mvwaddnstr(w, t->h / 2, 0, text, t->w);
	mvwaddnstr(w, t->h / 2 + 1, 0, waiting, t->w);
	wmove(w, t->h / 2, 0);
	wnoutrefresh(w);
}

bool tui_wait_for_room(struct tui *t, const char *waiting)
{
	while (t->too_small && !t->quit) {
		wint_t ch;
		char name[32];
		int kind;
		tui_draw_too_small(t, stdscr, waiting);
		doupdate();
		if ((kind = tui_get_key(t, stdscr, &ch)) == ERR)
			continue;
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Resize") == 0)
			hangar_layout(t);
		else if (strcmp(name, "Esc") == 0 || strcmp(name, "q") == 0)
			return false;
	}
	return !t->quit;
}

WINDOW *tui_full_window(struct tui *t, WINDOW *old, int delay_ms)
{
	WINDOW *w;

	hangar_layout(t);
	if (old != NULL)
		delwin(old);
	w = newwin(t->h, t->w, 0, 0);
	keypad(w, TRUE);
	wtimeout(w, delay_ms);
	return w;
}

void hangar_draw(struct tui *t)
{
	if (t->too_small) {
		tui_draw_too_small(t, stdscr, "(make the window larger, or 'q' to quit)");
		return;
	}
	draw_title(t);
	draw_parts(t);
	draw_drawing(t);
	draw_figures(t);
	draw_status(t);
	draw_line(t);
	draw_bar(t);
	t->dirty = false;
}
