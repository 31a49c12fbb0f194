/*
 * Drawings on command: the whole airplane from above, the side or ahead,
 * and a wing section, as ASCII art; and each of them described in
 * sentences (`describe`), which is what `view` says instead when speech is
 * on. The drawings come from render/, which knows nothing of terminals.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "../model/design.h"
#include "../render/views.h"
#include "commands.h"
#include "report.h"

#define VIEW_W 78
#define VIEW_H 22

/* The airplane of the open design (or the design named, or only one part
 * of the open design), with its marks. */
static bool airplane_for(struct session *s, const struct cmd_call *c,
    int design_arg, struct airplane_def *a, struct view_marks *marks,
    char *name, size_t name_size)
{
	static struct design d;
	struct design_map map;
	char err[1024], path[4096];
	const struct design *open = session_design(s);
	int part = -1;

	if (c->argc > design_arg && open != NULL &&
	    (part = design_find_part(open, c->argv[design_arg])) >= 0) {
		if (!design_to_airplane(open, a, &map, err, sizeof err)) {
			session_errorf(s, "nothing to draw yet: %s", err);
			return false;
		}
		cmd_conditions_airplane(s, open, a);
		design_airplane_keep_part(a, &map, part);
		if (a->n_surfaces + a->n_bodies + a->n_engines == 0) {
			session_errorf(s, "'%s' is a %s: it has no shape to draw (it is "
			    "a mass; 'design' says where it is)", open->parts[part].id,
			    design_part_type_name(open->parts[part].type));
			return false;
		}
		if (snprintf(name, name_size, "%s's %s", open->name,
		    open->parts[part].id) >= (int)name_size)
			name[name_size - 1] = '\0';
		memset(marks, 0, sizeof *marks);
		return true;
	}
	if (c->argc > design_arg) {
		if (!cmd_load_design(s, c->argv[design_arg], &d, path, sizeof path))
			return false;
		open = &d;
	} else if (open == NULL) {
		session_errorf(s, "no design is open: 'open trainer', or give one "
		    "('%s %s trainer')", c->argv[0], c->argv[1]);
		return false;
	}
	if (!design_to_airplane(open, a, NULL, err, sizeof err)) {
		session_errorf(s, "nothing to draw yet: %s", err);
		return false;
	}
	cmd_conditions_airplane(s, open, a);
	snprintf(name, name_size, "%s", open->name);
	if (!view_marks_of(a, marks))
		memset(marks, 0, sizeof *marks);
	return true;
}

static int view_or_say(struct session *s, const char *word)
{
	int v = view_from_name(word);

	if (v < 0 && strcmp(word, "section") != 0)
		session_errorf(s, "views are top, side, front or section, got '%s'",
		    word);
	return strcmp(word, "section") == 0 ? 3 : v;
}

/* A wing section: the NACA code given, or the open wing's root section. */
static bool section_for(struct session *s, const struct cmd_call *c,
    struct naca_section *sec)
{
	const struct design *d = session_design(s);
	const char *code = c->argc > 2 ? c->argv[2] : NULL;
	int w;

	if (code == NULL && d != NULL) {
		for (w = 0; w < d->n_parts && d->parts[w].type != PART_WING; w++)
			;
		if (w < d->n_parts)
			code = d->parts[w].panels[SIDE_RIGHT][0].naca;
	}
	if (code == NULL) {
		session_errorf(s, "which section? 'view section 2412', or open a "
		    "design with a wing");
		return false;
	}
	if (airfoil_parse_naca(code, sec) != PHYS_OK) {
		session_errorf(s, "'%s' is not a NACA 4- or 5-digit code", code);
		return false;
	}
	return true;
}

/* The drawing's key: only the marks it holds ("Key: C centre of mass, N
 * neutral point. "), or "" for none. */
static void view_key(const struct grid *g, char *buf, size_t size)
{
	static const struct { char mark; const char *words; } marks[] = {
		{ 'C', "C centre of mass" }, { 'N', "N neutral point" },
		{ 'T', "T centre of thrust" }, { '*', "* propeller" },
		{ '=', "= flaps" }, { '@', "@ a load: crew, payload, fuel, battery" },
	};
	char row[VIEW_W + 1];
	size_t n = 0;

	buf[0] = '\0';
	for (size_t i = 0; i < sizeof marks / sizeof marks[0]; i++) {
		bool found = false;
		for (int y = 0; y < grid_used_rows(g) && !found; y++)
			found = strchr(grid_row(g, y, row), marks[i].mark) != NULL;
		if (found && n < size)
			n += (size_t)snprintf(buf + n, size - n, "%s%s", n == 0 ?
			    "Key: " : ", ", marks[i].words);
	}
	if (n > 0 && n < size)
		snprintf(buf + n, size - n, ". ");
}

static enum cmd_status show(struct session *s, const struct cmd_call *c,
    bool words)
{
	struct airplane_def a;
	struct view_marks marks;
	struct naca_section sec;
	struct grid *g;
	struct report *r;
	char name[DESIGN_NAME_SIZE + DESIGN_ID_SIZE + 8], text[4096];
	char title[sizeof name + 64];
	char row[VIEW_W + 1], wide[4 * VIEW_W + 1], key[160];
	cJSON *rows;
	int v = view_or_say(s, c->argv[1]);

	if (v < 0)
		return CMD_ERROR;
	g = grid_create(VIEW_W, v == 3 ? 9 : VIEW_H);
	if (v == 3) {
		if (!section_for(s, c, &sec)) {
			grid_free(g);
			return CMD_ERROR;
		}
		render_section(g, &sec);
		describe_section(&sec, text, sizeof text);
		snprintf(title, sizeof title, "NACA %s:", sec.code);
	} else {
		if (!airplane_for(s, c, 2, &a, &marks, name, sizeof name)) {
			grid_free(g);
			return CMD_ERROR;
		}
		render_airplane(g, &a, (enum view)v, &marks);
		describe_airplane(&a, (enum view)v, &marks, text, sizeof text);
		snprintf(title, sizeof title, "%s, %s view%s:", name,
		    view_name((enum view)v), words ? ", described" : "");
	}
	if (session_json(s) || words || session_speech(s)) {
		r = report_begin(s, title);
		report_string(r, "view", "view", v == 3 ? "section" :
		    view_name((enum view)v));
		if (session_json(s)) {
			report_string(r, "description", "in words", text);
		} else {
			char *said = report_text_in(s, text);
			report_string(r, "description", "in words", said);
			free(said);
		}
		rows = cJSON_CreateArray();
		for (int y = 0; y < grid_used_rows(g); y++)
			cJSON_AddItemToArray(rows, cJSON_CreateString(grid_row(g, y,
			    row)));
		report_json(r, "rows", rows);
		report_end(r);
		grid_free(g);
		return CMD_OK;
	}
	/* The picture itself, its rows as they are, then the key. */
	session_printf(s, "%s", title);
	for (int y = 0; y < grid_used_rows(g); y++) {
		/* The scale bar's length in the player's units. */
		char *shown = report_text_in(s, session_draw_utf8(s) ?
		    grid_row_utf8(g, y, wide, sizeof wide) : grid_row(g, y, row));
		session_printf(s, "%s", shown);
		free(shown);
	}
	if (v != 3)
		view_key(g, key, sizeof key);
	session_printf(s, "%s'describe %s' says it in words.", v == 3 ? "" : key,
	    v == 3 ? "section" : view_name((enum view)v));
	grid_free(g);
	return CMD_OK;
}

enum cmd_status cmd_view(struct session *s, const struct cmd_call *c)
{
	return show(s, c, false);
}

enum cmd_status cmd_describe(struct session *s, const struct cmd_call *c)
{
	static const char *const views[] = { "top", "side", "front" };
	enum cmd_status st = CMD_OK;

	if (c->argc > 1)
		return show(s, c, true);
	/* With no view named, the three of the airplane, one after another. */
	for (size_t i = 0; i < 3 && st == CMD_OK; i++) {
		struct cmd_call one = *c;
		char *argv[3] = { c->argv[0], (char *)views[i], NULL };
		one.argc = 2;
		one.argv = argv;
		st = show(s, &one, true);
	}
	return st;
}
