/*
 * The catalog's grid, over the whole hangar: the parts in columns (the
 * menu library), and a card about the highlighted one beside them, or
 * under them where that gives the names two columns (at 80 columns). The card
 * is a part of the grid's window, so the cursor can stay on the item (where
 * a braille display reads) while the card changes.
 * Enter pins the card, so it stays on that part, above, while the cursor
 * looks at others, each on a card under it with its mass beside the
 * pinned one's: two parts compared; Enter again unpins it. 'a' adds the highlighted part with the
 * `add` command, and the hangar selects it.
 */
#include <math.h>
#include <menu.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../game/command.h"
#include "../game/report.h"
#include "../model/catalog.h"
#include "../model/design.h"
#include "tui_int.h"

#define CARD_W 34

/* An entry's mass, its tanks' fuel in. */
static double entry_mass(const struct catalog_entry *e)
{
	double mass = 0.0;

	for (int i = 0; i < e->n_parts; i++)
		mass += e->parts[i].mass_kg + (e->parts[i].type == PART_TANK ?
		    e->parts[i].fuel_kg : 0.0);
	return mass;
}

/* The card: a part's name, kind, mass (and how it stands to the pinned
 * part's, when one is: against) and what it is, wrapped. */
static void draw_card(struct tui *t, WINDOW *w, const struct catalog_entry *e,
    const char *title, const struct catalog_entry *against)
{
	int inner = getmaxx(w) - 4, y = 1, h = getmaxy(w);
	double mass = entry_mass(e);
	char value[48];
	/* The catalog's words, shown by the rule for text from outside. */
	char *name = tui_shown_dup(t, e->name);
	char *about = tui_shown_dup(t, e->description);

	werase(w);
	tui_box(t, w);
	{
		char shown[96];
		snprintf(shown, sizeof shown, " %s ", title);
		tui_cell(t, w, 0, 2, inner, shown);
	}
	wattron(w, A_BOLD);
	y += tui_paragraph(t, w, y, 2, inner, h - 1 - y, name, NULL);
	wattroff(w, A_BOLD);
	report_format_cell(t->s, mass, Q_MASS, value, sizeof value);
	if (y < h - 1)
	{
		char line[96];
		snprintf(line, sizeof line, "%s, %s",
		    catalog_category_name(e->category), value);
		tui_cell(t, w, y++, 2, inner, line);
	}
	if (against != NULL && y < h - 1) {
		double by = mass - entry_mass(against);
		char diff[48], line[96];
		report_format_cell(t->s, fabs(by), Q_MASS, diff, sizeof diff);
		if (by == 0.0)
			snprintf(line, sizeof line, "as heavy as the pinned one");
		else
			snprintf(line, sizeof line, "%s %s than pinned", diff,
			    by > 0.0 ? "heavier" : "lighter");
		tui_cell(t, w, y++, 2, inner, line);
	}
	y++;
	if (y < h - 1) {
		char more[96];
		snprintf(more, sizeof more, "... ('part %s')", e->id);
		tui_paragraph(t, w, y, 2, inner, h - 1 - y, about, more);
	}
	{
		char id[96];
		snprintf(id, sizeof id, " id %s ", e->id);
		tui_cell(t, w, h - 1, 2, inner, id);
	}
	free(name);
	free(about);
}

static void draw_frame(struct tui *t, WINDOW *w, int n, int shown)
{
	char bar[512] = "", title[96];
	size_t count;
	const struct key_binding *k = key_bindings(&count);

	werase(w);
	tui_box(t, w);
	snprintf(title, sizeof title, " The catalog: %d parts%s ", n, shown < n ?
	    ", Up and Down scroll" : "");
	tui_cell(t, w, 0, 2, getmaxx(w) - 4, title);
	for (size_t i = 0; i < count; i++)
		if (k[i].area == AREA_CATALOG && k[i].bar != NULL)
			snprintf(bar + strlen(bar), sizeof bar - strlen(bar), "%s%s %s",
			    bar[0] ? "  " : " ", k[i].key, k[i].bar);
	strncat(bar, " ", sizeof bar - strlen(bar) - 1);
	tui_cell(t, w, getmaxy(w) - 1, 2, getmaxx(w) - 4, bar);
}

/* Runs the grid until the player adds a part or goes back. */
/* The grid's windows for the screen as it is now, the menu posted in
 * them with keep (NULL: the first part) highlighted; false (windows made
 * all the same) when a name is too long for the grid. */
struct grid_wins {
	WINDOW *frame, *sub, *card;
	bool below;          /* the card under the grid, not beside it */
};

#define CARD_BELOW_H 10   /* the card's rows when it is under the grid */

static bool lay_out(struct tui *t, MENU *menu, int n, int widest,
    ITEM *keep, struct grid_wins *g)
{
	int rows = t->h - 4, grid_w = t->w - CARD_W - 5;
	int cols = grid_w / (widest + 3);

	/* Where the names take one column beside the card, two fit with the
	 * card under them (at 80 columns), when there are rows for it. */
	g->below = cols < 2 && (t->w - 4) / (widest + 3) >= 2 &&
	    rows - CARD_BELOW_H >= 6;
	if (g->below) {
		grid_w = t->w - 4;
		rows -= CARD_BELOW_H;
		cols = grid_w / (widest + 3);
	}
	cols = cols < 1 ? 1 : cols;     /* as many as the longest name lets */
	g->frame = newwin(t->h, t->w, 0, 0);
	g->sub = derwin(g->frame, rows, grid_w, 2, 2);
	g->card = g->below ? derwin(g->frame, CARD_BELOW_H, t->w - 4, 2 + rows,
	    2) : derwin(g->frame, rows, CARD_W, 2, t->w - CARD_W - 2);
	keypad(g->frame, TRUE);
	wtimeout(g->frame, TUI_KEY_WAIT_MS);
	set_menu_win(menu, g->frame);
	set_menu_sub(menu, g->sub);
	set_menu_format(menu, rows, cols);
	draw_frame(t, g->frame, n, rows * cols);
	if (post_menu(menu) != E_OK)
		return false;
	/* The format put the highlight back on the first part. */
	if (keep != NULL)
		set_current_item(menu, keep);
	return true;
}

static void free_wins(struct grid_wins *g)
{
	delwin(g->card);
	delwin(g->sub);
	delwin(g->frame);
}

/* After a resize: the hangar below laid out, and the grid again at the
 * new size with the same part highlighted; on a screen too small it
 * waits. False when the grid cannot be had (the player left, or a name
 * does not fit). */
static bool lay_out_again(struct tui *t, MENU *menu, ITEM **items, int n,
    int widest, int cur, struct grid_wins *g)
{
	unpost_menu(menu);
	free_wins(g);
	hangar_layout(t);
	if (!tui_wait_for_room(t, "(the catalog waits: make the window "
	    "larger)")) {
		g->frame = g->sub = g->card = NULL;
		return false;
	}
	hangar_draw(t);
	return lay_out(t, menu, n, widest, items[cur], g);
}

void catalog_screen(struct tui *t)
{
	const struct catalog *cat = session_catalog(t->s, NULL);
	int n = cat != NULL ? catalog_count(cat) : 0, pinned = -1, widest = 1;
	ITEM **items;
	char **names;        /* the items' names, as shown */
	MENU *menu;
	struct grid_wins g;
	bool done = false;

	if (n == 0) {
		tui_run_command(t, "parts");     /* it says why there is none */
		return;
	}
	items = calloc((size_t)n + 1, sizeof *items);
	names = calloc((size_t)n, sizeof *names);
	if (items == NULL || names == NULL) {
		free(items);
		free(names);
		return;
	}
	for (int i = 0, k = 0; i < n; i++) {
		const struct catalog_entry *e = catalog_entry_at(cat, i);
		names[k] = tui_shown_dup(t, e->name);
		if ((items[k] = new_item(names[k], "")) != NULL)
			set_item_userptr(items[k++], (void *)e);
		else
			free(names[k]);
	}
	while (n > 0 && items[n - 1] == NULL)
		n--;
	/* The grid's columns as wide as the widest name draws. */
	for (int i = 0; i < n; i++) {
		int cols = tui_width(names[i]);
		widest = cols > widest ? cols : widest;
	}
	menu = new_menu(items);
	set_menu_mark(menu, "> ");
	menu_opts_off(menu, O_SHOWDESC);
	if (!lay_out(t, menu, n, widest, NULL, &g)) {
		/* A name too long for the grid: the list in words instead. */
		done = true;
		tui_run_command(t, "parts");
	}
	while (!done && !t->quit) {
		const struct key_binding *b;
		const struct catalog_entry *e;
		int kind, cur = item_index(current_item(menu));
		wint_t ch;
		char name[32], line[TUI_PROMPT_MAX];

		e = item_userptr(items[cur]);
		if (pinned >= 0 && pinned != cur) {
			/* Two cards: the pinned part above (on the left, under the
			 * grid), the one looked at after it, compared. */
			int card_h = getmaxy(g.card), card_w = getmaxx(g.card);
			const struct catalog_entry *pin = item_userptr(items[pinned]);
			WINDOW *top = g.below ? derwin(g.card, card_h, card_w / 2, 0,
			    0) : derwin(g.card, card_h / 2, card_w, 0, 0);
			WINDOW *low = g.below ? derwin(g.card, card_h, card_w -
			    card_w / 2, 0, card_w / 2) : derwin(g.card, card_h -
			    card_h / 2, card_w, card_h / 2, 0);
			if (top != NULL && low != NULL) {
				draw_card(t, top, pin, "pinned (Enter unpins)", NULL);
				draw_card(t, low, e, "the part", pin);
				wsyncup(top);
				wsyncup(low);
			}
			if (top != NULL)
				delwin(top);
			if (low != NULL)
				delwin(low);
		} else {
			draw_card(t, g.card, e, pinned >= 0 ? "pinned (Enter unpins)" :
			    "the part", NULL);
		}
		wsyncup(g.card);      /* the card's changes reach the frame's rows */
		pos_menu_cursor(menu);
		wnoutrefresh(g.frame);
		doupdate();
		kind = tui_get_key(t, g.frame, &ch);
		if (kind == ERR)
			continue;
		if (kind == KEY_CODE_YES && ch == KEY_MOUSE) {
			/* A click picks the part under it; the wheel scrolls. */
			menu_driver(menu, KEY_MOUSE);
			continue;
		}
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Resize") == 0) {
			if (!lay_out_again(t, menu, items, n, widest, cur, &g))
				break;
			continue;
		}
		if ((b = key_find(AREA_CATALOG, name)) == NULL)
			continue;
		switch (b->action) {
		case ACT_PREV:
			menu_driver(menu, REQ_UP_ITEM);
			break;
		case ACT_NEXT:
			menu_driver(menu, REQ_DOWN_ITEM);
			break;
		case ACT_LEFT:
			menu_driver(menu, REQ_LEFT_ITEM);
			break;
		case ACT_RIGHT:
			menu_driver(menu, REQ_RIGHT_ITEM);
			break;
		case ACT_PIN:
			pinned = pinned >= 0 ? -1 : cur;
			break;
		case ACT_COMMAND:
			e = item_userptr(items[cur]);
			if (key_command_line(b, &(struct key_context){
			    .catalog = e->id }, line, sizeof line) &&
			    tui_run_command(t, line) ==
			    CMD_OK)
				hangar_select_newest(t);
			done = true;
			break;
		case ACT_HELP:
			tui_show_keys(t, AREA_CATALOG);
			touchwin(g.frame);
			break;
		default:
			done = true;
			break;
		}
	}
	unpost_menu(menu);
	free_menu(menu);
	for (int i = 0; i < n; i++) {
		free_item(items[i]);
		free(names[i]);
	}
	free(items);
	free(names);
	if (g.frame != NULL)
		free_wins(&g);
	t->dirty = true;
}
