/*
 * The full-screen face's insides, shared by its files: the screen's state,
 * the panes, and the pieces that draw them.
 */
#ifndef RBT_TUI_INT_H
#define RBT_TUI_INT_H

#include <stdbool.h>
#include <curses.h>

#include "../game/command.h"
#include "../game/keys.h"
#include "../game/session.h"
#include "../game/summary.h"
#include "../model/design.h"
#include "../render/views.h"

/* The smallest screen the hangar lays out on. */
#define TUI_MIN_W 80
#define TUI_MIN_H 24

#define TUI_OUT_LINES 2000
/* A name or an id from outside as shown (tui_shown()): its characters at
 * up to 9 bytes each ("<U+1F600>"). */
#define TUI_SHOWN_NAME_SIZE (DESIGN_NAME_MAX * 9 + 1)
/* A command line, as long as the command layer takes one. */
#define TUI_PROMPT_MAX (CMD_LINE_MAX + 1)
/* Frames a second of the flight display by default. */
#define TUI_FLIGHT_FPS 10
/* How long a key read waits before the loop looks at signals again. */
#define TUI_KEY_WAIT_MS 200

enum tui_colour { COL_TROUBLE = 1, COL_MARK, COL_TITLE };

#define TUI_DROPPED_MAX 64

struct tui {
	struct session *s;
	bool ascii, colour, quit;
	bool text_utf8;   /* the terminal's locale takes UTF-8 text */
	bool gone;        /* killed, hung up, or the terminal lost */
	bool big;         /* the selected figure in big digits */
	bool compare;     /* each figure beside the saved file's (`diff`) */
	int cuts;         /* cells tui_cell() had to cut */
	/* The designer's changes Esc dropped, as the commands Enter would
	 * have run, while the design is as it was then: the hangar's 'u'
	 * puts them back. */
	int n_dropped;
	char dropped[TUI_DROPPED_MAX][TUI_PROMPT_MAX];
	char dropped_id[DESIGN_ID_SIZE];
	double dropped_mass;
	unsigned long dropped_generation;
	const char *compare_what;   /* the row's word: "saved", "start" */
	int fps;             /* of the flight display */
	int w, h;
	bool too_small;
	enum key_area focus;
	int part_sel, fig_sel;
	enum view view;
	struct view_camera cam;

	/* What a page opens over: the flight display while one is flown
	 * (NULL: the hangar). */
	void (*draw_below)(struct tui *t, void *user);
	void *below_user;

	/* What the last command said, line by line. */
	char *out[TUI_OUT_LINES];
	bool out_error[TUI_OUT_LINES];
	int n_out;
	char out_title[TUI_PROMPT_MAX];

	/* The live figures, worked out after each change. */
	struct summary_row figs[SUMMARY_ROWS_MAX];
	int n_figs;
	char figs_why[256];
	/* The mission's requirements met now (-1: no mission), and the id of
	 * the first not met. */
	int mission_met;
	char mission_next[DESIGN_NAME_SIZE];
	bool mission_fair;   /* within what the mission allows: submit passes */

	WINDOW *title, *parts, *drawing, *figures, *status, *line, *bar;
	bool dirty;       /* the panes need drawing again */
};

/* tui_hangar.c: lays the panes out for the screen's size (or says it is
 * too small), and draws them. */
void hangar_layout(struct tui *t);
void hangar_free(struct tui *t);
void hangar_draw(struct tui *t);
/* On a screen below the minimum, in w: the size it needs and has, and what
 * waits meanwhile ("(the designer waits: make the window larger)"). */
void tui_draw_too_small(struct tui *t, WINDOW *w, const char *waiting);
/* While the screen is too small, says so and waits for a resize; false
 * when the player left (Esc, q) or the game is ending. */
bool tui_wait_for_room(struct tui *t, const char *waiting);
/* After a resize: the hangar laid out again and a window of the whole
 * screen in place of old (NULL: none), reading keys every delay_ms. */
WINDOW *tui_full_window(struct tui *t, WINDOW *old, int delay_ms);
void hangar_refresh_figures(struct tui *t);
/* What the figures are compared with under 'D': the open design's file
 * as last opened or saved, else the mission's start (*what "saved" or
 * "start"); NULL when there is neither. */
const struct design *hangar_compared_design(const struct tui *t,
    const char **what);
/* Puts the cursor where it belongs when nothing else has it, the focused
 * item, and returns that window: keys are read there. */
WINDOW *hangar_place_cursor(struct tui *t);
/* The help bar's text for the focused area, into buf. */
void hangar_bar_text(const struct tui *t, char *buf, size_t size);

/* tui.c: runs a command line as a key would (its answer to the status,
 * or a page when long), and shows the page of every key. */
enum cmd_status tui_run_command(struct tui *t, const char *line);
/* Draws what a page opens over: the flight display, or the hangar. */
void tui_draw_below(struct tui *t);
/* Runs the lines one after another at verbosity 0 (each says only what it
 * did, or why not), after the line done (NULL: none): no page per
 * command. */
void tui_run_quietly(struct tui *t, char lines[][TUI_PROMPT_MAX], int n,
    const char *done);
void tui_show_keys(struct tui *t, enum key_area here);
/* Reads a key in w (ERR after a wait with none). A kill, a hang-up or a
 * lost terminal sets quit and gone, so every loop leaves. */
int tui_get_key(struct tui *t, WINDOW *w, wint_t *ch);

/* Puts text in the status rows, as if a command had said it (or had
 * failed saying it). */
void tui_say(struct tui *t, const char *text);
void tui_say_error(struct tui *t, const char *text);

/* tui_catalog.c: the catalog's grid, until the player adds a part (which
 * the hangar then selects) or goes back. */
void catalog_screen(struct tui *t);

/* tui_designer.c: the designer of part id (a wing, tail, fuselage or any
 * other part): its parameters as sliders and typed values on a copy of the
 * design, with live drawings and figures; Enter keeps the changes as `set`
 * commands, Esc drops them. */
void designer_screen(struct tui *t, const char *id);
/* The designer's changes Esc last dropped, put back as one undo step,
 * when the design is still as it was then; false when there are none. */
bool designer_restore_dropped(struct tui *t);

/* tui_flight.c: the tag with the preflight warnings, pulled a notch at a
 * time; the flight display in real time; the debrief as a page. */
void flight_screen(struct tui *t);

/* Selects what is on row (from the top of the list) of the focused area:
 * a part, or a figure. */
void hangar_pick_row(struct tui *t, int row);

/* Selects the design's last part: the one just added. */
void hangar_select_newest(struct tui *t);

/* tui_popup.c: a page of lines over the hangar, scrolled with the arrows
 * and closed with Esc, q or Enter. */
void popup_lines(struct tui *t, const char *title, char *const *lines,
    const bool *error, int n);
/* The columns and rows inside a page at the screen's size. */
int popup_inner_w(const struct tui *t);
int popup_inner_h(const struct tui *t);

/* The command line on the screen's second row from the bottom: text to
 * start with; false when Esc left it, or Enter on a line that had more
 * than CMD_LINE_MAX bytes typed or pasted into it (said in the status
 * rows: nothing is run). Keys that come together (a paste) are drawn
 * once they are all in. */
bool prompt_read(struct tui *t, const char *start, char *out, size_t size);

/* Text from outside (a design's, a mission's or the catalog's words, what
 * was typed) as the hangar draws it: by the rule of model/sanitize.h,
 * hidden characters as <U+XXXX>, and every character past ASCII too when
 * the terminal's locale is not UTF-8. tui_shown() copies it into out (size
 * bytes, cut between characters) and returns out; tui_shown_dup() returns
 * a new string (free() it). */
const char *tui_shown(const struct tui *t, const char *text, char *out,
    size_t size);
char *tui_shown_dup(const struct tui *t, const char *text);

/* How many bytes of text, whole characters, fill at most width columns:
 * each character counts its wcwidth() (2 for a CJK character or an emoji,
 * 1 for an accented letter, 0 for a combining mark), a stray byte 1. */
int tui_fit(const char *text, int width);

/* The columns text takes as drawn, counted as tui_fit() counts them. */
int tui_width(const char *text);

/* text in at most cols columns (at least 4), into out: whole when it
 * fits, else cut between characters and ended with "..."; returns out. */
const char *tui_cut(const char *text, int cols, char *out, size_t size);

/* Draws text in w from (y, x) within width columns: the one way a cell of
 * text is drawn where it may not fit. Whole when it fits; else by the
 * rule, what is in parentheses left out; else cut, ended with "...", and
 * the cut noted (t->cuts, and a line in the file RBT_CUT_LOG names, for
 * the test that looks at every screen). The columns it took. */
int tui_cell(struct tui *t, WINDOW *w, int y, int x, int width,
    const char *text);

/* Draws text in w from (y, x) wrapped at words within width columns, on
 * at most rows rows: the one way a paragraph is drawn where it may not
 * fit. When it does not, the last row ends at a word with more (where the
 * whole of it is said, "... ('part ID')"); with more NULL, what is left is
 * drawn there by tui_cell(), so a cut is made by its rule and noted. The
 * rows it took. */
int tui_paragraph(struct tui *t, WINDOW *w, int y, int x, int width,
    int rows, const char *text, const char *more);

/* How much of text (bytes) fits a row of width columns, broken at a space
 * when one is in the second half. */
int tui_wrap(const char *text, int width);

/* A curses key as the bindings name it ("Up", "Enter", "a"), into buf. */
void tui_key_name(int is_key, wint_t ch, char *buf, size_t size);

/* tui_term.c: whether the terminal newterm() found can move the cursor
 * to a place (terminfo's cup); kept apart because term.h's macros ("lines",
 * "columns") would clash with ordinary names. */
bool tui_can_place_cursor(void);
/* Whether it has an alternate screen to leave (terminfo's rmcup). */
bool tui_has_alternate_screen(void);
/* Whether TERM names a terminal with a terminfo entry: asked before
 * newterm(), which on an unknown one fails leaving ncurses' memory behind. */
bool tui_terminal_known(void);
/* For a crash: the terminal's modes saved before curses takes it, the
 * reset strings worked out once curses has it, and both given back with
 * only what a signal handler may call. */
void tui_save_modes(void);
void tui_prepare_crash_reset(void);
void tui_crash_reset(void);

/* Draws the box around w, in ASCII when the face must. */
void tui_box(const struct tui *t, WINDOW *w);

#endif
