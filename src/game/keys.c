/*
 * The key bindings of the full-screen face: see keys.h.
 */
#include "keys.h"

#include <stdio.h>
#include <string.h>

#include "../model/xalloc.h"
#include "command.h"

static const struct key_binding bindings[] = {
	/* The parts list: pick a part, then move, turn, edit or remove it. */
	{ AREA_PARTS, "Up", ACT_PREV, NULL, "the part above", NULL },
	{ AREA_PARTS, "Down", ACT_NEXT, NULL, "the part below", NULL },
	{ AREA_PARTS, "Left", ACT_COMMAND, "move %p -0.1",
	  "move the part 0.1 m forward", "fwd" },
	{ AREA_PARTS, "Right", ACT_COMMAND, "move %p 0.1",
	  "move the part 0.1 m aft", "aft" },
	{ AREA_PARTS, ",", ACT_COMMAND, "move %p 0 -0.05",
	  "move the part 0.05 m left", NULL },
	{ AREA_PARTS, ".", ACT_COMMAND, "move %p 0 0.05",
	  "move the part 0.05 m right", NULL },
	{ AREA_PARTS, "PgUp", ACT_COMMAND, "move %p 0 0 0.05",
	  "move the part 0.05 m up", NULL },
	{ AREA_PARTS, "PgDn", ACT_COMMAND, "move %p 0 0 -0.05",
	  "move the part 0.05 m down", NULL },
	{ AREA_PARTS, "[", ACT_COMMAND, "rotate %p -1",
	  "turn the part 1 deg nose down", NULL },
	{ AREA_PARTS, "]", ACT_COMMAND, "rotate %p 1",
	  "turn the part 1 deg nose up", NULL },
	{ AREA_PARTS, "Enter", ACT_COMMAND, "show %p",
	  "the part's parameters", "show" },
	{ AREA_PARTS, "e", ACT_PROMPT, "set %p ",
	  "set one of the part's parameters", NULL },
	{ AREA_PARTS, "x", ACT_COMMAND, "remove %p", "remove the part", NULL },
	{ AREA_PARTS, "w", ACT_DESIGNER, NULL,
	  "the part's designer: sliders and typed values, live views and "
	  "figures", "design" },

	/* The drawing: look around it. */
	{ AREA_VIEW, "Left", ACT_PAN_LEFT, NULL, "look left", NULL },
	{ AREA_VIEW, "Right", ACT_PAN_RIGHT, NULL, "look right", NULL },
	{ AREA_VIEW, "Up", ACT_PAN_UP, NULL, "look up", NULL },
	{ AREA_VIEW, "Down", ACT_PAN_DOWN, NULL, "look down", NULL },
	{ AREA_VIEW, "a", ACT_PAN_LEFT, NULL, "look left", NULL },
	{ AREA_VIEW, "d", ACT_PAN_RIGHT, NULL, "look right", NULL },
	{ AREA_VIEW, "w", ACT_PAN_UP, NULL, "look up", NULL },
	{ AREA_VIEW, "s", ACT_PAN_DOWN, NULL, "look down", NULL },
	{ AREA_VIEW, "+", ACT_ZOOM_IN, NULL, "zoom in", "zoom" },
	{ AREA_VIEW, "-", ACT_ZOOM_OUT, NULL, "zoom out", "out" },
	{ AREA_VIEW, "0", ACT_ZOOM_RESET, NULL, "the whole airplane", "whole" },
	{ AREA_VIEW, "Enter", ACT_COMMAND, "describe %v", "the view in words",
	  "describe" },

	/* The figures: ask why one is what it is. */
	{ AREA_FIGURES, "Up", ACT_PREV, NULL, "the figure above", NULL },
	{ AREA_FIGURES, "Down", ACT_NEXT, NULL, "the figure below", NULL },
	{ AREA_FIGURES, "Enter", ACT_COMMAND, "why %f",
	  "why the figure is what it is", "why" },

	/* The catalog's grid: look the parts over, then add one. */
	{ AREA_CATALOG, "Up", ACT_PREV, NULL, "the part above", NULL },
	{ AREA_CATALOG, "Down", ACT_NEXT, NULL, "the part below", NULL },
	{ AREA_CATALOG, "Left", ACT_LEFT, NULL, "the column to the left", NULL },
	{ AREA_CATALOG, "Right", ACT_RIGHT, NULL, "the column to the right",
	  NULL },
	{ AREA_CATALOG, "Enter", ACT_PIN, NULL,
	  "pin the part's card, to compare it with others; again to unpin",
	  "pin" },
	{ AREA_CATALOG, "a", ACT_COMMAND, "add %c", "add the part to the design",
	  "add" },
	{ AREA_CATALOG, "Esc", ACT_CLOSE, NULL, "back to the hangar", "back" },
	{ AREA_CATALOG, "q", ACT_CLOSE, NULL, "back to the hangar", NULL },
	{ AREA_CATALOG, "?", ACT_HELP, NULL, "every key", "keys" },

	/* A part's designer: every parameter a slider and a typed value. */
	{ AREA_DESIGNER, "Up", ACT_PREV, NULL, "the parameter above", NULL },
	{ AREA_DESIGNER, "Down", ACT_NEXT, NULL, "the parameter below", NULL },
	{ AREA_DESIGNER, "Left", ACT_LEFT, NULL, "the slider one step down",
	  "less" },
	{ AREA_DESIGNER, "Right", ACT_RIGHT, NULL, "the slider one step up",
	  "more" },
	{ AREA_DESIGNER, "Shift-Left", ACT_MUCH_LESS, NULL,
	  "the slider ten steps down", NULL },
	{ AREA_DESIGNER, "Shift-Right", ACT_MUCH_MORE, NULL,
	  "the slider ten steps up", NULL },
	{ AREA_DESIGNER, "PgUp", ACT_PREV_PANEL, NULL,
	  "the panel toward the root", NULL },
	{ AREA_DESIGNER, "PgDn", ACT_NEXT_PANEL, NULL,
	  "the panel toward the tip, then all panels at once", "panel" },
	{ AREA_DESIGNER, "L", ACT_SPANLOAD, NULL, "the wing's spanload (c_l "
	  "along the span against each section's c_l,max) in the section's "
	  "place, or back", NULL },
	{ AREA_DESIGNER, "e", ACT_TYPE, NULL,
	  "type the value (a digit, '-' or '.' starts typing too)", "type" },
	{ AREA_DESIGNER, "Enter", ACT_APPLY, NULL,
	  "keep the changes (each one a 'set' command) and go back", "apply" },
	{ AREA_DESIGNER, "Esc", ACT_CLOSE, NULL,
	  "go back without the changes, saying which ('u' in the hangar "
	  "then brings them back)", "cancel" },
	{ AREA_DESIGNER, "?", ACT_HELP, NULL, "every key", "keys" },

	/* The tag: pulled a notch at a time, the warnings read first. */
	{ AREA_TAG, "Down", ACT_PULL, NULL,
	  "pull the tag a notch (five take it off and start the flight)",
	  "pull" },
	{ AREA_TAG, "Esc", ACT_CLOSE, NULL, "back to the hangar", "back" },
	{ AREA_TAG, "?", ACT_HELP, NULL, "every key", "keys" },

	/* The flight display: the controls are commands. */
	{ AREA_FLIGHT, "PgUp", ACT_COMMAND, "throttle %T+",
	  "throttle 10 % more", "throttle" },
	{ AREA_FLIGHT, "PgDn", ACT_COMMAND, "throttle %T-",
	  "throttle 10 % less", NULL },
	/* For keyboards without PgUp and PgDn (a laptop's, a terminal's). */
	{ AREA_FLIGHT, "+", ACT_COMMAND, "throttle %T+",
	  "throttle 10 % more, as PgUp", NULL },
	{ AREA_FLIGHT, "=", ACT_COMMAND, "throttle %T+",
	  "throttle 10 % more: the + key unshifted", NULL },
	{ AREA_FLIGHT, "-", ACT_COMMAND, "throttle %T-",
	  "throttle 10 % less, as PgDn", NULL },
	{ AREA_FLIGHT, "Up", ACT_COMMAND, "pitch %P+",
	  "the pitch the autopilot holds 1 deg up", "pitch" },
	{ AREA_FLIGHT, "Down", ACT_COMMAND, "pitch %P-",
	  "the pitch 1 deg down", NULL },
	{ AREA_FLIGHT, "Left", ACT_COMMAND, "bank %B-",
	  "bank 5 deg more to the left", "bank" },
	{ AREA_FLIGHT, "Right", ACT_COMMAND, "bank %B+",
	  "bank 5 deg more to the right", NULL },
	{ AREA_FLIGHT, ",", ACT_COMMAND, "rudder %R-",
	  "rudder 10 % more to the left", "rudder" },
	{ AREA_FLIGHT, ".", ACT_COMMAND, "rudder %R+",
	  "rudder 10 % more to the right", NULL },
	{ AREA_FLIGHT, "/", ACT_COMMAND, "rudder free",
	  "feet off the pedals: the rudder trails at neutral", NULL },
	{ AREA_FLIGHT, "f", ACT_COMMAND, "flaps %F+", "flaps a quarter more",
	  "flaps" },
	{ AREA_FLIGHT, "F", ACT_COMMAND, "flaps %F-", "flaps a quarter less",
	  NULL },
	{ AREA_FLIGHT, "g", ACT_COMMAND, "gear %G", "the gear up or down",
	  "gear" },
	{ AREA_FLIGHT, "c", ACT_COMMAND, "autopilot climb",
	  "the helper climbs at full throttle", "climb" },
	{ AREA_FLIGHT, "l", ACT_COMMAND, "autopilot level %L",
	  "the helper levels off 300 m above where it is", NULL },
	{ AREA_FLIGHT, "o", ACT_COMMAND, "autopilot off",
	  "the helper hands back the controls", NULL },
	{ AREA_FLIGHT, "h", ACT_COMMAND, "free",
	  "hands and feet off: let go of every control", NULL },
	{ AREA_FLIGHT, "Space", ACT_COMMAND, "pause", "hold the flight, or go on",
	  "pause" },
	{ AREA_FLIGHT, "w", ACT_COMMAND, "warp %W+", "time twice as fast",
	  "warp" },
	{ AREA_FLIGHT, "W", ACT_COMMAND, "warp %W-", "time half as fast", NULL },
	{ AREA_FLIGHT, "i", ACT_COMMAND, "instruments", "every reading, in "
	  "words", NULL },
	{ AREA_FLIGHT, "x", ACT_COMMAND, "abort", "end the flight now",
	  "abort" },
	{ AREA_FLIGHT, "Esc", ACT_END, NULL,
	  "leave the flight: the debrief", "debrief" },
	{ AREA_FLIGHT, ":", ACT_PROMPT, "", "type any command (the flight "
	  "holds while you type)", NULL },
	{ AREA_FLIGHT, "?", ACT_HELP, NULL, "every key", NULL },

	/* Everywhere. */
	{ AREA_ANY, "Tab", ACT_NEXT_AREA, NULL,
	  "the next area: parts, drawing, figures", "area" },
	{ AREA_ANY, ":", ACT_PROMPT, "", "type any command", "cmd" },
	{ AREA_ANY, "a", ACT_CATALOG, NULL, "add a part from the catalog", "add" },
	{ AREA_ANY, "v", ACT_NEXT_VIEW, NULL, "top, side or front view", NULL },
	{ AREA_ANY, "u", ACT_COMMAND, "undo", "undo the last change", "undo" },
	{ AREA_ANY, "r", ACT_COMMAND, "redo", "put it back", NULL },
	{ AREA_ANY, "s", ACT_COMMAND, "save", "save the design", "save" },
	{ AREA_ANY, "A", ACT_COMMAND, "analyze", "every figure, in full", NULL },
	{ AREA_ANY, "p", ACT_COMMAND, "plot polar --width %w --height %h",
	  "the drag polar", NULL },
	{ AREA_ANY, "l", ACT_COMMAND, "plot lift --width %w --height %h",
	  "the lift curve, with the stall", NULL },
	{ AREA_ANY, "P", ACT_COMMAND, "plot power --width %w --height %h",
	  "power required and available against speed", NULL },
	{ AREA_ANY, "b", ACT_COMMAND, "plot drag --width %w --height %h",
	  "the drag part by part", NULL },
	{ AREA_ANY, "L", ACT_COMMAND, "plot spanload --width %w --height %h",
	  "the wing's lift along its span, against its sections' maximum",
	  NULL },
	{ AREA_ANY, "m", ACT_COMMAND, "mission requirements",
	  "the mission's requirements now", NULL },
	{ AREA_ANY, "o", ACT_OUTPUT, NULL, "the last answer in full", NULL },
	{ AREA_ANY, "t", ACT_FLY, NULL,
	  "the REMOVE BEFORE TAKEOFF tag, then the flight", "fly" },
	{ AREA_ANY, "D", ACT_COMPARE, NULL, "under each figure that differs, "
	  "its value in the saved file (or the mission's start); again: not",
	  "diff" },
	{ AREA_ANY, "B", ACT_BIG, NULL,
	  "big digits for the selected figure, or small again", NULL },
	{ AREA_ANY, "?", ACT_HELP, NULL, "every key", "keys" },
	{ AREA_ANY, "Ctrl-L", ACT_REDRAW, NULL, "draw the screen again", NULL },
	{ AREA_ANY, "q", ACT_COMMAND, "quit", "leave the game", "quit" },
};

#define N_BINDINGS (sizeof bindings / sizeof bindings[0])

const struct key_binding *key_bindings(size_t *n)
{
	*n = N_BINDINGS;
	return bindings;
}

const char *key_area_name(enum key_area a)
{
	static const char *const names[AREA_COUNT] = {
		[AREA_ANY] = "any part of the hangar",
		[AREA_PARTS] = "the parts list",
		[AREA_VIEW] = "the drawing",
		[AREA_FIGURES] = "the figures",
		[AREA_CATALOG] = "the catalog",
		[AREA_DESIGNER] = "a part's designer",
		[AREA_TAG] = "the tag",
		[AREA_FLIGHT] = "the flight",
	};
	return (int)a >= 0 && a < AREA_COUNT ? names[a] : "nowhere";
}

const struct key_binding *key_find(enum key_area area, const char *key)
{
	for (size_t i = 0; i < N_BINDINGS; i++)
		if (bindings[i].area == area && strcmp(bindings[i].key, key) == 0)
			return &bindings[i];
	/* The hangar's keys work in each of its areas, not in the screens
	 * over it. */
	for (size_t i = 0; area < AREA_CATALOG && i < N_BINDINGS; i++)
		if (bindings[i].area == AREA_ANY && strcmp(bindings[i].key, key) == 0)
			return &bindings[i];
	return NULL;
}

/* The word a placeholder's value is named by in the commands' usage. */
static const char *placeholder_word(char c)
{
	static const struct {
		char c;
		const char *word;
	} words[] = {
		{ 'p', "PART" }, { 'f', "FIGURE" }, { 'c', "CATALOG_ID" },
		{ 'w', "COLUMNS" }, { 'h', "ROWS" }, { 'T', "PERCENT" },
		{ 'P', "DEGREES" }, { 'B', "DEGREES" }, { 'F', "PERCENT" },
		{ 'G', "up|down" }, { 'L', "ALTITUDE_M" }, { 'W', "TIMES" },
		{ 'R', "PERCENT" }, { 'v', "top|side|front" },
	};

	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		if (words[i].c == c)
			return words[i].word;
	return "?";
}

/* The placeholders of a control's next value (see control_value() in the
 * flight screen): throttle, pitch, bank, rudder, flaps, gear, level-off
 * height and warp. */
#define CONTROL_PLACEHOLDERS "TPBRFGLW"

bool key_command_line(const struct key_binding *b,
    const struct key_context *on, char *buf, size_t size)
{
	const char *c = b->command != NULL ? b->command : "";
	size_t used = 0;

	for (; *c != '\0'; c++) {
		const char *put = NULL;
		char one[2] = { *c, '\0' };
		char number[16];
		if (on->named && c[0] == '%' && c[1] != '\0' &&
		    (strchr(CONTROL_PLACEHOLDERS, c[1]) != NULL ||
		    strchr("whpfcv", c[1]) != NULL)) {
			put = placeholder_word(*++c);
			if (c[1] == '+' || c[1] == '-')
				c++;        /* the step is the note's to say */
		} else if (c[0] == '%' && c[1] != '\0' &&
		    strchr(CONTROL_PLACEHOLDERS, c[1]) != NULL) {
			/* A control's next value, worked out by the face from the
			 * flight ("throttle %T+": the throttle 10 % up). */
			const char *v = on->control != NULL ? on->control(on->user,
			    c[1], c[2] == '+' ? 1 : c[2] == '-' ? -1 : 0) : NULL;
			if (v == NULL)
				return false;
			c += c[2] == '+' || c[2] == '-' ? 2 : 1;
			snprintf(number, sizeof number, "%s", v);
			put = number;
		} else if (c[0] == '%' && (c[1] == 'w' || c[1] == 'h')) {
			int v = *++c == 'w' ? on->page_w : on->page_h;
			if (v <= 0)
				return false;
			snprintf(number, sizeof number, "%d", v);
			put = number;
		} else if (c[0] == '%' && (c[1] == 'p' || c[1] == 'f' ||
		    c[1] == 'c' || c[1] == 'v')) {
			c++;
			put = *c == 'p' ? on->part : *c == 'f' ? on->figure :
			    *c == 'v' ? on->view : on->catalog;
			if (put == NULL || put[0] == '\0')
				return false;
		} else {
			put = one;
		}
		if (used + strlen(put) >= size)
			return false;
		memcpy(buf + used, put, strlen(put));
		used += strlen(put);
	}
	buf[used] = '\0';
	return true;
}

/* Whether the n bytes at word are a command's name, in full. */
static bool is_command_name(const char *word, size_t n)
{
	size_t count;
	const struct cmd_entry *t = cmd_table(&count);

	for (size_t i = 0; i < count; i++)
		if (strlen(t[i].name) == n && strncmp(t[i].name, word, n) == 0)
			return true;
	return false;
}

char *keys_typed_dup(const char *line)
{
	size_t n = 0;
	char *out;

	/* A line that speaks of the ':' key itself says how to type. */
	if (strstr(line, "':'") != NULL)
		return xstrdup(line);
	out = xcalloc(2 * strlen(line) + 1, 1);
	for (const char *p = line; *p != '\0'; p++) {
		out[n++] = *p;
		/* A quote opens after nothing, a blank or a bracket, as
		 * spoken.h's do; one typed at ':' already is left. */
		if (*p == '\'' && (p == line || p[-1] == ' ' || p[-1] == '(') &&
		    p[1] != ':') {
			size_t w = strcspn(p + 1, " '");
			if (w > 0 && is_command_name(p + 1, w))
				out[n++] = ':';
		}
	}
	out[n] = '\0';
	return out;
}
