/*
 * The full-screen face's key bindings, as one table: key, the command it
 * runs, and a note. The TUI dispatches from it and prints its help bar and
 * `?` page from it; the text mode's `keys` command lists it. There is no
 * second list to drift.
 *
 * A command may hold "%p", the part selected on screen, "%f", the figure
 * selected, "%c", the catalog entry highlighted, "%w" and "%h", the
 * columns and rows a page over the hangar has for a drawing, and in a
 * flight a control's next value (see struct key_context). A binding without a command is an action of the screen
 * itself (moving the selection, panning the view); its note says what.
 */
#ifndef RBT_KEYS_H
#define RBT_KEYS_H

#include <stdbool.h>
#include <stddef.h>

/* Where on the screen a binding works. */
enum key_area {
	AREA_ANY,        /* everywhere on the hangar */
	AREA_PARTS,      /* the list of the design's parts has the focus */
	AREA_VIEW,       /* the drawing has the focus */
	AREA_FIGURES,    /* the figures have the focus */
	AREA_CATALOG,    /* the catalog's grid of parts, to add one */
	AREA_DESIGNER,   /* a part's designer: its parameters as sliders */
	AREA_TAG,        /* the REMOVE BEFORE TAKEOFF tag, before a flight */
	AREA_FLIGHT,     /* the flight display */
	AREA_COUNT
};

/* What a binding without a command does on the screen. */
enum key_action {
	ACT_COMMAND,      /* runs its command */
	ACT_PROMPT,       /* opens the command line */
	ACT_HELP,         /* the page of every binding */
	ACT_NEXT_AREA,    /* the focus to the next area */
	ACT_PREV,         /* the selection up */
	ACT_NEXT,         /* the selection down */
	ACT_PAN_LEFT, ACT_PAN_RIGHT, ACT_PAN_UP, ACT_PAN_DOWN,
	ACT_ZOOM_IN, ACT_ZOOM_OUT, ACT_ZOOM_RESET,
	ACT_NEXT_VIEW,    /* top, side, front in turn */
	ACT_OUTPUT,       /* the last command's whole answer again */
	ACT_REDRAW,       /* repaint the whole screen */
	ACT_CATALOG,      /* the catalog's grid, to add a part */
	ACT_LEFT,         /* the selection left, in a grid */
	ACT_RIGHT,        /* the selection right */
	ACT_PIN,          /* pin the popup about the selection, or unpin it */
	ACT_CLOSE,        /* close what is open over the hangar */
	ACT_DESIGNER,     /* the selected part's designer */
	ACT_MUCH_LESS,    /* a slider ten steps down */
	ACT_MUCH_MORE,    /* ten steps up */
	ACT_PREV_PANEL,   /* the designer on the panel toward the root */
	ACT_NEXT_PANEL,   /* toward the tip, then all of them at once */
	ACT_TYPE,         /* type the value of the selected parameter */
	ACT_APPLY,        /* keep the designer's changes, as commands */
	ACT_BIG,          /* the selected figure in big digits, or not */
	ACT_COMPARE,      /* each figure beside the saved file's, or not */
	ACT_SPANLOAD,     /* a wing's spanload in its section's place, or not */
	ACT_FLY,          /* the tag, then the flight display */
	ACT_PULL,         /* pull the tag a notch */
	ACT_END,          /* end the flight display: the debrief */
};

/* What the placeholders of a command stand for: the part, the figure and
 * the catalog entry selected on the screen ("" or NULL: none), and the
 * size of a page for a drawing (0: none). */
struct key_context {
	const char *part, *figure, *catalog;
	const char *view;         /* the drawing's view: top, side or front */
	int page_w, page_h;
	/* In a flight: the next value of a control (%T throttle, %P pitch,
	 * %B bank, %F flaps, %G gear, %L a height to level at, %W warp),
	 * stepped by +1, -1 or 0, as the command's word; NULL when there is
	 * none. */
	const char *(*control)(void *user, char which, int step);
	void *user;
	/* Each placeholder written as the word for what stands there (PART,
	 * FIGURE, PERCENT...), not filled in: the table shown to a reader. */
	bool named;
};

struct key_binding {
	enum key_area area;
	const char *key;        /* as the help shows it: "u", "Up", "Ctrl-L" */
	enum key_action action;
	const char *command;    /* ACT_COMMAND only: a command line */
	const char *note;       /* what it does, a few words */
	const char *bar;        /* its word in the help bar, or NULL: not
	                         * there (the '?' page has every key) */
};

/* The table, n rows; static. */
const struct key_binding *key_bindings(size_t *n);

/* The name of an area, for the help page and `keys`. */
const char *key_area_name(enum key_area a);

/* The binding of key in area (in the hangar's areas, an AREA_ANY binding
 * when the area has none of its own), or NULL. */
const struct key_binding *key_find(enum key_area area, const char *key);

/* Fills in a binding's command from the screen's selections, into buf
 * (or names each placeholder, when on->named). False when the command
 * needs one that is empty, or it does not fit. */
bool key_command_line(const struct key_binding *b,
    const struct key_context *on, char *buf, size_t size);

/* line with each command quoted to type ('why takeoff') as the
 * full-screen face takes it, after ':' (':why takeoff'); a quote whose
 * first word is not a command's name in full is left, and so is a line
 * that speaks of the ':' key itself ("type ':' then 'design'"). Newly
 * allocated (free it). */
char *keys_typed_dup(const char *line);

#endif
