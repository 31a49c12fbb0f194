/* Commands about the program itself: help, version, quit. */
#include <stdio.h>
#include <string.h>

#include "../model/numbers.h"
#include "../model/settings.h"
#include "commands.h"
#include "keys.h"
#include "recovery.h"
#include "report.h"

static void say_options(struct session *s, const struct cmd_option *o)
{
	for (; o != NULL && o->name != NULL; o++) {
		char range[96] = "", lo[32], hi[32];
		if (o->value != NULL && !o->text) {
			/* Plain digits, as a refusal gives them: 0.008333, not
			 * 0.00833333 or 1e+08. */
			numbers_plain(o->min, 4, lo, sizeof lo);
			numbers_plain(o->max, 4, hi, sizeof hi);
			snprintf(range, sizeof range, " (%s to %s%s%s)", lo, hi,
			    o->unit[0] ? " " : "", o->unit);
		}
		session_printf(s, "  --%s%s%s  %s%s", o->name, o->value ? " " : "",
		    o->value ? o->value : "", o->help, range);
	}
}

static void say_line(void *user, const char *text)
{
	session_printf(user, "%s", text);
}

enum cmd_status cmd_help(struct session *s, const struct cmd_call *c)
{
	size_t n;
	const struct cmd_entry *t = cmd_table(&n);

	if (c->argc == 2 && strcmp(c->argv[1], "all") != 0) {
		char err[256];
		const struct cmd_entry *e = cmd_find(c->argv[1], err, sizeof err);
		if (e == NULL) {
			session_errorf(s, "%s", err);
			return CMD_ERROR;
		}
		session_printf(s, "%s%s%s%s", e->name, e->usage[0] ? " " : "",
		    e->usage, e->options != NULL ? " [OPTION]..." : "");
		session_printf(s, "  %s", e->help);
		if (e->options != NULL) {
			session_printf(s, "Options:");
			say_options(s, e->options);
		}
		session_printf(s, "Every command also takes:");
		say_options(s, cmd_common_options());
		return CMD_OK;
	}
	if (c->argc == 1) {
		/* Grouped, a line a group: fits a screen and a listener's memory. */
		static const char *const groups[] = { "missions", "designing",
			"looking at it", "flying", "reference", "the game" };
		session_printf(s, "Commands ('help COMMAND' explains one, 'help all' "
		    "lists each with what it does):");
		for (size_t g = 0; g < sizeof groups / sizeof groups[0]; g++) {
			char line[1024];
			size_t used = (size_t)snprintf(line, sizeof line, "  %c%s:",
			    groups[g][0] - 'a' + 'A', groups[g] + 1);
			bool first = true;
			for (size_t i = 0; i < n; i++)
				if (strcmp(t[i].group, groups[g]) == 0 && used < sizeof line) {
					used += (size_t)snprintf(line + used, sizeof line - used,
					    "%s %s", first ? "" : ",", t[i].name);
					first = false;
				}
			session_printf(s, "%s.", line);
		}
		session_printf(s, "At the prompt a command may be shortened to any "
		    "unique beginning.");
		return CMD_OK;
	}
	session_printf(s, "Every command, and what it does:");
	for (size_t i = 0; i < n; i++)
		cmd_list_entry(&t[i], say_line, s);
	return CMD_OK;
}

enum cmd_status cmd_version(struct session *s, const struct cmd_call *c)
{
	struct report *r;

	(void)c;
	if (!session_json(s)) {
		session_printf(s, "rbt (Remove Before Takeoff) %s", RBT_VERSION);
		return CMD_OK;
	}
	r = report_begin(s, NULL);
	report_string(r, "program", "program", "rbt (Remove Before Takeoff)");
	report_string(r, "version", "version", RBT_VERSION);
	return report_end(r);
}

enum cmd_status cmd_quit(struct session *s, const struct cmd_call *c)
{
	(void)c;
	if (!session_may_replace(s)) {
		session_printf(s, "The design has changes that are not saved: 'save' "
		    "keeps them; 'quit' again leaves (%s).", recovery_enabled() ?
		    "they are then kept: 'recover list' shows them at the next "
		    "start" : "and loses them: the game keeps no copies for root");
		return CMD_OK;
	}
	recovery_set_aside(s, RECOVERY_LEFT, NULL);
	return CMD_QUIT;
}

/* Saves the session's settings, when their file loaded (or was absent). */
static void save_settings(struct session *s)
{
	bool writable;
	const char *path = session_settings_file(s, &writable);
	struct settings st = settings_default();
	char err[4400];

	if (!writable) {
		session_printf(s, "(For this session only: %s.)", path[0] ?
		    "the settings file did not load, so it is not written over" :
		    "there is no home folder to keep settings in");
		return;
	}
	st.aviation_units = session_units(s) == UNITS_AVIATION;
	st.speech = session_speech(s);
	st.verbosity = (enum settings_verbosity)session_verbosity(s);
	st.bell = session_bell(s);
	st.announce_s = session_announce(s);
	st.drawing = session_drawing(s);
	if (!settings_save(path, &st, err, sizeof err))
		session_errorf(s, "not kept for next time: %s", err);
}

enum cmd_status cmd_units(struct session *s, const struct cmd_call *c)
{
	if (c->argc > 1) {
		if (strcmp(c->argv[1], "metric") == 0) {
			session_set_units(s, UNITS_METRIC);
		} else if (strcmp(c->argv[1], "aviation") == 0) {
			session_set_units(s, UNITS_AVIATION);
		} else {
			session_errorf(s, "units are metric or aviation, got '%s'",
			    c->argv[1]);
			return CMD_ERROR;
		}
	}
	session_printf(s, "Units: %s.", session_units(s) == UNITS_AVIATION ?
	    "aviation (feet, knots, feet per minute, pounds, horsepower)" :
	    "metric (metres, metres per second, kilograms, kilowatts)");
	if (c->argc > 1)
		save_settings(s);
	return CMD_OK;
}

enum cmd_status cmd_speech(struct session *s, const struct cmd_call *c)
{
	if (c->argc > 1) {
		if (strcmp(c->argv[1], "on") != 0 && strcmp(c->argv[1], "off") != 0) {
			session_errorf(s, "speech is on or off, got '%s'", c->argv[1]);
			return CMD_ERROR;
		}
		session_set_speech(s, strcmp(c->argv[1], "on") == 0);
	}
	session_printf(s, "Speech %s: units are %s.", session_speech(s) ? "on" :
	    "off", session_speech(s) ? "said in words (metres per second)" :
	    "written as symbols (m/s)");
	if (c->argc > 1)
		save_settings(s);
	return CMD_OK;
}

enum cmd_status cmd_history(struct session *s, const struct cmd_call *c)
{
	double n = 20.0;
	int count = session_history_count(s), from;

	if (c->argc > 1 && !cmd_arg_number(s, c->argv[1], "LINES", 1,
	    SESSION_HISTORY_LINES, "", &n))
		return CMD_ERROR;
	from = count - (int)n < 0 ? 0 : count - (int)n;
	if (count == 0) {
		session_printf(s, "Nothing has been said yet.");
		return CMD_OK;
	}
	session_printf(s, "The last %d lines said, oldest first:", count - from);
	for (int i = from; i < count; i++)
		session_printf(s, "  %d: %s", i - count, session_history_line(s, i));
	return CMD_OK;
}

enum cmd_status cmd_keys(struct session *s, const struct cmd_call *c)
{
	size_t n;
	const struct key_binding *t = key_bindings(&n);
	const struct key_context named = { .named = true };
	char line[512];

	(void)c;
	session_printf(s, "The keys of the full-screen hangar, by where they "
	    "work (Tab moves between the areas):");
	for (int a = AREA_PARTS; a <= AREA_COUNT; a++) {
		enum key_area area = a == AREA_COUNT ? AREA_ANY : (enum key_area)a;
		session_printf(s, "In %s:", key_area_name(area));
		for (size_t i = 0; i < n; i++) {
			if (t[i].area != area)
				continue;
			if (t[i].action == ACT_COMMAND &&
			    key_command_line(&t[i], &named, line, sizeof line))
				session_printf(s, "  %s: %s (the command '%s')", t[i].key,
				    t[i].note, line);
			else
				session_printf(s, "  %s: %s", t[i].key, t[i].note);
		}
	}
	session_printf(s, "In a command: PART is the selected part, FIGURE the "
	    "selected figure, CATALOG_ID the highlighted catalog part, COLUMNS "
	    "and ROWS the size of the page a drawing opens in; in a flight each "
	    "control's value is its next step, up or down as the key says.");
	return CMD_OK;
}

/* An on|off word, or say what is accepted. */
static bool on_off(struct session *s, const char *what, const char *word,
    bool *on)
{
	if (strcmp(word, "on") != 0 && strcmp(word, "off") != 0) {
		session_errorf(s, "%s is on or off, got '%s'", what, word);
		return false;
	}
	*on = strcmp(word, "on") == 0;
	return true;
}

enum cmd_status cmd_verbosity(struct session *s, const struct cmd_call *c)
{
	static const char *const levels[] = { "brief", "normal", "full" };
	static const char *const meaning[] = {
		"what each command did and the events, nothing more",
		"and the key figures after each change",
		"and every figure a change moved, with its old and new values" };
	int k = -1;

	if (c->argc > 1) {
		for (int i = 0; i < 3; i++)
			if (strcmp(c->argv[1], levels[i]) == 0)
				k = i;
		if (k < 0) {
			session_errorf(s, "verbosity is brief, normal or full, got '%s'",
			    c->argv[1]);
			return CMD_ERROR;
		}
		session_set_verbosity(s, k);
	}
	k = session_verbosity(s);
	session_printf(s, "Verbosity %s: %s.", levels[k], meaning[k]);
	if (c->argc > 1)
		save_settings(s);
	return CMD_OK;
}

enum cmd_status cmd_bell(struct session *s, const struct cmd_call *c)
{
	bool on;

	if (c->argc > 1) {
		if (!on_off(s, "the bell", c->argv[1], &on))
			return CMD_ERROR;
		session_set_bell(s, on);
	}
	session_printf(s, "The bell is %s.", session_bell(s) ? "on: it rings at "
	    "the stall warning, a stall and the end of a flight" : "off");
	if (c->argc > 1)
		save_settings(s);
	return CMD_OK;
}

enum cmd_status cmd_announce(struct session *s, const struct cmd_call *c)
{
	double secs = 0.0;

	if (c->argc > 1 && strcmp(c->argv[1], "off") != 0 &&
	    !cmd_arg_number(s, c->argv[1], "SECONDS", 1.0,
	    SETTINGS_ANNOUNCE_MAX_S, "s", &secs))
		return CMD_ERROR;
	if (c->argc > 1)
		session_set_announce(s, secs);
	if (session_announce(s) > 0.0)
		session_printf(s, "A reading every %g s of flight during a wait.",
		    session_announce(s));
	else
		session_printf(s, "No readings during a wait, only its events and "
		    "the one at its end.");
	if (c->argc > 1)
		save_settings(s);
	return CMD_OK;
}

enum cmd_status cmd_drawing(struct session *s, const struct cmd_call *c)
{
	static const char *const said[] = {
		[DRAWING_ASCII] = "plain ASCII (- | / \\ *)",
		[DRAWING_UTF8] = "UTF-8 line characters, the designer's views in "
		    "half blocks",
		[DRAWING_BRAILLE] = "UTF-8 line characters, the designer's views "
		    "in braille dots (two by four to a cell)",
	};
	enum drawing_style d = session_drawing(s);

	if (c->argc > 1) {
		if (!drawing_style_parse(c->argv[1], &d)) {
			session_errorf(s, "drawing is ascii, utf8 or braille, got '%s'",
			    c->argv[1]);
			return CMD_ERROR;
		}
		session_set_drawing(s, d);
	}
	session_printf(s, "Pictures are drawn with %s.", said[d]);
	if (d != DRAWING_ASCII && !session_draw_utf8(s))
		session_printf(s, "Here they stay in ASCII all the same: this "
		    "terminal's locale is not UTF-8, or --ascii was asked for. The "
		    "setting holds where UTF-8 can be shown.");
	else if (d != DRAWING_ASCII)
		session_printf(s, "Half blocks and dots are for the eye: with speech "
		    "on, and in the text mode, the views are drawn in lines.");
	if (c->argc > 1)
		save_settings(s);
	return CMD_OK;
}
