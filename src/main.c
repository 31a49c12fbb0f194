/*
 * rbt: parses the command line and picks a face. With a COMMAND it runs that
 * one command headless and exits; otherwise it starts the game: the
 * full-screen hangar on a terminal that can hold it, the text mode when
 * asked for (--text, ACCESSIBLE), on a pipe, or on a terminal that cannot.
 */
#include <langinfo.h>
#include <locale.h>
#include <signal.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "game/command.h"
#include "game/session.h"
#include "model/datadir.h"
#include "model/sanitize.h"
#include "model/settings.h"
#include "text/text.h"
#include "tui/tui.h"
#include "version.h"

enum {
	EXIT_COMMAND_FAILED = 1,
	EXIT_USAGE = 2,
};

/* Whether the terminal's locale takes UTF-8 (only LC_CTYPE follows the
 * locale: numbers are read and written the C way whatever it is). */
static bool charset_utf8;

/* "rbt: MESSAGE" on stderr, the message shown by the rule for text from
 * outside (it may quote what was typed or a file). */
static void say_error(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));
static void say_error(const char *fmt, ...)
{
	char buf[8192], *shown;
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	shown = sanitize_dup(buf, charset_utf8 ? 0 : SANITIZE_ASCII);
	fprintf(stderr, "rbt: %s\n", shown);
	free(shown);
}

static void print_plain(void *user, const char *text)
{
	(void)user;
	printf("%s\n", text);
}

static void print_help(void)
{
	size_t n;
	const struct cmd_entry *t = cmd_table(&n);

	printf("Usage: rbt [OPTION]... [COMMAND [ARGUMENT]...]\n"
	    "Remove Before Takeoff: design an airplane, pull the tag, fly it.\n"
	    "\n"
	    "Without a COMMAND, starts the game: the full-screen hangar on a\n"
	    "terminal that can place the cursor (it needs 80x24), else the\n"
	    "text mode. With a COMMAND, runs it, prints its result and exits,\n"
	    "as a script or a teacher would.\n"
	    "Options of a command (--alt M, --json...) follow it; numbers are\n"
	    "SI, named by their unit, whatever --units says, or followed by a\n"
	    "unit of the same kind: --alt 10000ft, 200hp, 120kt, 1min.\n"
	    "\n"
	    "Options:\n"
	    "  --text           play in the text mode (plain lines, for screen\n"
	    "                   readers and pipes); also when ACCESSIBLE is set,\n"
	    "                   on a pipe, or when TERM cannot place the cursor\n"
	    "  --tui            the full-screen hangar even when ACCESSIBLE is\n"
	    "                   set\n"
	    "  --ascii          draw lines in plain ASCII in the hangar\n"
	    "  --mouse          in the hangar, a click picks and the wheel\n"
	    "                   scrolls (the terminal's own selection then\n"
	    "                   needs Shift)\n"
	    "  --fps N          frames a second of the flight display (1 to 30,\n"
	    "                   default 10)\n"
	    "  --low-bandwidth  the flight display at 3 frames a second, for a\n"
	    "                   slow link\n"
	    "  --data-dir DIR   read parts, designs and tables from DIR\n"
	    "  --json           commands answer with one JSON document, in SI\n"
	    "                   units, keys ending in their unit\n"
	    "  --units metric|aviation\n"
	    "                   units of text answers (default metric)\n"
	    "  --help           print this help and exit\n"
	    "  --version        print the version and exit\n"
	    "\n"
	    "Commands:\n");
	for (size_t i = 0; i < n; i++) {
		if (strcmp(t[i].name, "quit") != 0)
			cmd_list_entry(&t[i], print_plain, NULL);
	}
	printf("\n"
	    "'rbt help COMMAND' explains one command and its options.\n"
	    "DESIGN is a design file, or one by name: yours first, from\n"
	    "$XDG_DATA_HOME/rbt/designs, then the starters (trainer).\n"
	    "\n"
	    "Environment: RBT_DATA_DIR (the data directory), XDG_DATA_HOME\n"
	    "(your designs, progress and missions, default ~/.local/share/rbt),\n"
	    "XDG_DATA_DIRS (rbt/missions in each: a lab's missions),\n"
	    "XDG_CONFIG_HOME (your settings, default ~/.config/rbt),\n"
	    "XDG_STATE_HOME (the text mode's history and the work kept when\n"
	    "the game is stopped, default ~/.local/state/rbt), ACCESSIBLE (set\n"
	    "and not empty: the text mode, units said in words unless your\n"
	    "settings say otherwise), NO_COLOR (the same: no colour in\n"
	    "the hangar), TERM (the terminal; dumb or unknown: the text mode),\n"
	    "LC_ALL, LC_CTYPE, LANG (the character set only: UTF-8 lines or\n"
	    "ASCII), ESCDELAY (ms the hangar waits to tell Esc from a key).\n"
	    "Exit status: 0 done, 1 the request failed (a bad file, a value out\n"
	    "of range), 2 bad usage (an unknown command or option), 128+N\n"
	    "stopped by signal N (unsaved work is kept: see 'help recover').\n"
	    "Results go to standard output, messages to standard error.\n");
}

/* ACCESSIBLE set and not empty: the player uses a screen reader. */
static bool accessible(void)
{
	const char *acc = getenv("ACCESSIBLE");

	return acc != NULL && acc[0] != '\0';
}

/* The player's settings, from their file; a bad file is left alone (the
 * defaults hold, and it is not written over) and said by the face once it
 * can say it (in the hangar, not on a terminal it is about to cover). */
static void load_settings(struct session *s)
{
	char path[4096], err[4400], note[4500];
	struct settings st;
	bool missing;

	session_set_speech(s, accessible());
	if (!settings_path(path, sizeof path)) {
		session_set_settings_file(s, "", false);
		return;
	}
	if (!settings_load(path, &st, &missing, err, sizeof err)) {
		snprintf(note, sizeof note, "%s; going on with the default settings",
		    err);
		session_note(s, note);
		session_set_settings_file(s, path, false);
		return;
	}
	session_set_settings_file(s, path, true);
	session_set_units(s, st.aviation_units ? UNITS_AVIATION : UNITS_METRIC);
	/* ACCESSIBLE asks for a screen reader's game: units in words, unless
	 * the player's saved settings say otherwise. */
	session_set_speech(s, st.speech_stated || !accessible() ? st.speech :
	    true);
	session_set_verbosity(s, (int)st.verbosity);
	session_set_bell(s, st.bell);
	session_set_announce(s, st.announce_s);
	session_set_drawing(s, st.drawing);
}

/* Headless output: results to stdout, the reasons for failure to stderr. */
static void print_headless(void *user, enum session_line kind, const char *line)
{
	FILE *f = kind == SESSION_LINE_ERROR ? stderr : stdout;

	(void)user;
	fprintf(f, "%s%s\n", kind == SESSION_LINE_ERROR ? "rbt: " : "", line);
}

int main(int argc, char **argv)
{
	const char *data_dir_opt = NULL, *units = "metric";
	bool json = false, units_given = false;
	struct tui_options tui = { false, false, 0 };
	enum { FACE_CHOOSE, FACE_TEXT, FACE_TUI } face = FACE_CHOOSE;
	char data_dir[4096], err[4200], no_data[4200] = "";
	struct session *s;
	int i, status;

	/* A file-size limit (a lab's quota) makes a save fail with a reason,
	 * as a full disk does, instead of killing the game. */
	signal(SIGXFSZ, SIG_IGN);
	setlocale(LC_CTYPE, "");
	{
		const char *cs = nl_langinfo(CODESET);
		charset_utf8 = cs != NULL && strcmp(cs, "UTF-8") == 0;
	}
	for (i = 1; i < argc && argv[i][0] == '-'; i++) {
		if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
			print_help();
			return 0;
		} else if (strcmp(argv[i], "--version") == 0) {
			printf("rbt (Remove Before Takeoff) %s\n", RBT_VERSION);
			return 0;
		} else if (strcmp(argv[i], "--text") == 0) {
			face = FACE_TEXT;
		} else if (strcmp(argv[i], "--tui") == 0) {
			face = FACE_TUI;
		} else if (strcmp(argv[i], "--ascii") == 0) {
			tui.ascii = true;
		} else if (strcmp(argv[i], "--mouse") == 0) {
			tui.mouse = true;
		} else if (strcmp(argv[i], "--low-bandwidth") == 0) {
			tui.fps = TUI_FLIGHT_FPS_LOW;
		} else if (strcmp(argv[i], "--fps") == 0 && i + 1 < argc) {
			char *end;
			long fps = strtol(argv[++i], &end, 10);
			if (*end != '\0' || fps < 1 || fps > 30) {
				say_error("--fps must be a whole number from 1 to 30, got "
				    "'%s'", argv[i]);
				return EXIT_USAGE;
			}
			tui.fps = (int)fps;
		} else if (strcmp(argv[i], "--json") == 0) {
			json = true;
		} else if (strcmp(argv[i], "--units") == 0 && i + 1 < argc) {
			units = argv[++i];
			units_given = true;
		} else if (strncmp(argv[i], "--units=", 8) == 0) {
			units = argv[i] + 8;
			units_given = true;
		} else if (strcmp(argv[i], "--data-dir") == 0 && i + 1 < argc) {
			data_dir_opt = argv[++i];
		} else if (strncmp(argv[i], "--data-dir=", 11) == 0) {
			data_dir_opt = argv[i] + 11;
		} else if (strcmp(argv[i], "--") == 0) {
			i++;
			break;
		} else {
			say_error("unknown option '%s'; 'rbt --help' lists them",
			    argv[i]);
			return EXIT_USAGE;
		}
	}

	if (!datadir_find(data_dir_opt, data_dir, sizeof data_dir, err,
	    sizeof err)) {
		/* An explicit directory that is not there is a usage error; a
		 * missing install only costs what needs the data, and is said by
		 * the face. */
		if (data_dir_opt != NULL || getenv("RBT_DATA_DIR") != NULL) {
			say_error("%s", err);
			return EXIT_USAGE;
		}
		snprintf(no_data, sizeof no_data, "%s", err);
		snprintf(data_dir, sizeof data_dir, "%s", datadir_installed());
	}
	if (strcmp(units, "metric") != 0 && strcmp(units, "aviation") != 0) {
		say_error("--units must be metric or aviation, got '%s'", units);
		return EXIT_USAGE;
	}
	s = session_create(data_dir);
	session_set_charset_utf8(s, charset_utf8);
	if (no_data[0] != '\0') {
		session_note(s, no_data);
		session_note(s, "going on without it: airfoil tables, parts and "
		    "designs are missing");
	}
	load_settings(s);
	session_set_json(s, json);
	if (units_given)
		session_set_units(s, strcmp(units, "aviation") == 0 ?
		    UNITS_AVIATION : UNITS_METRIC);

	if (i < argc) {
		/* Headless: the exact command name, no prefixes (scripts must not
		 * change meaning when a command is added). */
		const struct cmd_entry *e;
		session_set_output(s, print_headless, NULL);
		session_set_full_words(s, true);
		session_say_notes(s);
		e = cmd_find(argv[i], err, sizeof err);
		if (e != NULL && strcmp(e->name, argv[i]) != 0)
			snprintf(err, sizeof err, "no command '%s'; did you mean "
			    "'%s'? (on the command line, write names in full)",
			    argv[i], e->name);
		if (e == NULL || strcmp(e->name, argv[i]) != 0) {
			say_error("%s", err);
			session_destroy(s);
			return EXIT_USAGE;
		}
		switch (cmd_run_argv(s, argc - i, argv + i)) {
		case CMD_ERROR:
			status = EXIT_COMMAND_FAILED;
			break;
		case CMD_USAGE:
			status = EXIT_USAGE;
			break;
		default:
			status = 0;
			break;
		}
	} else {
		status = -1;
		if (face == FACE_TUI || (face == FACE_CHOOSE && !accessible()))
			status = tui_run(s, &tui);
		if (status < 0)
			status = txt_run(s);
	}
	session_destroy(s);
	return status;
}
