/*
 * The command table: every action a player can take is one entry here, with
 * its name, arguments, help and handler. The text prompt, the headless
 * command line (`rbt NAME ARGS...`), and later the hangar's keys and the
 * tutorial's steps all run commands through cmd_run_argv()/cmd_run_line(),
 * so no face can do what another cannot.
 *
 * Handlers speak only through session_printf(); a handler that fails says
 * one line of why and changes nothing.
 */
#ifndef RBT_COMMAND_H
#define RBT_COMMAND_H

#include <stdbool.h>
#include <stddef.h>

#include "../model/words.h"
#include "session.h"

#define CMD_ARGS_MAX 32
#define CMD_OPTIONS_MAX 16

enum cmd_status {
	CMD_OK,
	CMD_ERROR,   /* the command failed and said why; nothing changed */
	CMD_USAGE,   /* it was not asked for right (an unknown option, the
	              * wrong number of arguments); said why, nothing changed */
	CMD_QUIT,    /* the player asked to leave */
};

/* An option "--NAME VALUE" (or "--NAME=VALUE"), or a flag "--NAME" when it
 * takes no value. Numbers are SI, named by their unit, whatever the output
 * units; negative numbers are fine ("--alt -500"). */
struct cmd_option {
	const char *name;     /* without the dashes */
	const char *value;    /* what the value is called in help ("M"); NULL
	                       * for a flag */
	bool text;            /* the value is a text (a path), not a number */
	double min, max;      /* a number's accepted range */
	const char *unit;
	const char *help;
};

/* What a handler gets: the positional arguments (argv[0] is the command's
 * name) and the options given. */
struct cmd_call {
	int argc;
	char **argv;
	const struct cmd_option *options;
	bool given[CMD_OPTIONS_MAX];
	double number[CMD_OPTIONS_MAX];
	const char *text[CMD_OPTIONS_MAX];
	bool common_given;    /* --json or --units: for this command only */
};

/* What a command's positional argument is, for completion. */
enum cmd_arg {
	CMD_ARG_NONE,
	CMD_ARG_COMMAND,      /* a command's name (help) */
	CMD_ARG_DESIGN,       /* a design file or a starter design's name */
	CMD_ARG_PART,         /* a catalog entry's id */
	CMD_ARG_DESIGN_PART,  /* a part of the open design, by id */
	CMD_ARG_CATEGORY,     /* a catalog category */
	CMD_ARG_PARAMETER,    /* a parameter of the part named before it */
};

struct cmd_entry {
	const char *name;
	const char *usage;    /* the arguments, e.g. "ALTITUDE_M" */
	const char *summary;  /* what it does, in a few words, for lists */
	const char *help;     /* what it does, one or two sentences */
	int min_args, max_args;   /* positional ones */
	enum cmd_status (*exec)(struct session *s, const struct cmd_call *c);
	const struct cmd_option *options;   /* ends with a NULL name; may be
	                                     * NULL */
	enum cmd_arg arg, arg2;   /* the first and second positional ones */
	const char *group;        /* for the list: "designing", "flying"... */
};

/* Options every command takes: --json (one JSON document, SI units) and
 * --units metric|aviation (for text). Ends with a NULL name. */
const struct cmd_option *cmd_common_options(void);

/* Whether option name was given, and its value (def when not given). */
bool cmd_given(const struct cmd_call *c, const char *name);
double cmd_number(const struct cmd_call *c, const char *name, double def);
const char *cmd_text(const struct cmd_call *c, const char *name);

/* The command table, n entries. Static. */
const struct cmd_entry *cmd_table(size_t *n);

/* A command's line in a list of them: "  NAME USAGE  summary" in two
 * columns, or, when the name and usage do not fit the first (21), the
 * usage on lines of its own broken after a '|' or a space to fit 78
 * columns, never cut, then the summary. Each line goes to line(user,
 * text), without its newline. */
void cmd_list_entry(const struct cmd_entry *e,
    void (*line)(void *user, const char *text), void *user);

/* The entry of name or of the one command it is a prefix of, or NULL with
 * why (unknown, with the nearest name, or ambiguous) in err. */
const struct cmd_entry *cmd_find(const char *name, char *err, size_t err_size);

/* Completion: calls add(user, word) for each word that could stand where
 * prefix is being typed, after the words of line (the text before it):
 * command names first, then the command's options and its argument (the
 * starter designs, catalog ids, categories, an option's values). Returns
 * false when the word is a file path the face should complete itself. */
bool cmd_complete(struct session *s, const char *line, const char *prefix,
    void (*add)(void *user, const char *word), void *user);

/* The game's first line for a face ("text mode"): where to begin, the
 * tutorial for someone who has not passed it, else where they left off;
 * and that the units can be said in words. */
void cmd_welcome(struct session *s, const char *face, char *buf,
    size_t size);

/* Runs a command from its words (argv[0] its name). */
enum cmd_status cmd_run_argv(struct session *s, int argc, char **argv);

/* The longest line cmd_run_line() takes, in bytes (characters past ASCII
 * take two to four); a longer one is refused, not cut. */
#define CMD_LINE_MAX WORDS_LINE_MAX

/* Splits a line into words (words_split(): double quotes group, '#' starts
 * a comment) and runs it; an empty line does nothing. */
enum cmd_status cmd_run_line(struct session *s, const char *line);

#endif
