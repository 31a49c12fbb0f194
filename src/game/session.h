/*
 * A game session: what one player has open (for now the data directory and
 * the tables read from it; the design, mission, flight and settings join it
 * as they are built) and where its output goes.
 *
 * Commands (command.h) are the only way a face changes a session, and the
 * output callback the only way a session speaks to a face: the session never
 * prints or draws.
 */
#ifndef RBT_SESSION_H
#define RBT_SESSION_H

#include <stdbool.h>
#include <stddef.h>

#include "../model/settings.h"
#include "../physics/clmax.h"

struct session;

/* What a line of output is: a result, or why a command failed (the
 * headless command line sends those to stderr). */
enum session_line { SESSION_LINE_RESULT, SESSION_LINE_ERROR };

/* Receives one line of output, without its newline. The text is transient:
 * copy it to keep it. */
typedef void (*session_output_fn)(void *user, enum session_line kind,
    const char *line);

/* Creates a session over the data directory data_dir (copied). Never NULL:
 * out of memory is fatal. Free it with session_destroy(). */
/* What happened, for a face to show its own way (the text mode says the
 * lines the commands print; a full-screen face can flash a gauge). */
enum session_event_kind {
	EVENT_DESIGN_CHANGED,   /* the open design is another, or changed */
	EVENT_LIFTOFF,
	EVENT_STALL_WARNING,
	EVENT_STALL_WARNING_OFF,
	EVENT_STALLED,
	EVENT_UNSTALLED,
	EVENT_TOUCHDOWN,
	EVENT_ENGINE_OUT,       /* fuel or battery gone */
	EVENT_FLIGHT_OVER,
	EVENT_COMMAND,          /* a command was done; text is its name */
	EVENT_MISSION_PASSED,
	EVENT_GROUND,           /* the wheels: a skim, a bounce, rolling, a
	                         * roll faster than flying speed */
	EVENT_OVERSPEED,        /* the flaps out above VFE, or beyond VMO */
	EVENT_PREDICTED,        /* a step's question answered with predict */
	EVENT_KIND_COUNT
};

struct session_event {
	enum session_event_kind kind;
	double t_s;             /* flight time, 0 for design events */
	const char *text;       /* the sentence the text mode says */
};

typedef void (*session_event_fn)(void *user, const struct session_event *e);

struct session *session_create(const char *data_dir);
void session_destroy(struct session *s);

void session_set_output(struct session *s, session_output_fn fn, void *user);

/* Where events go (NULL: nowhere); session_emit() sends one. */
void session_set_events(struct session *s, session_event_fn fn, void *user);
void session_emit(struct session *s, enum session_event_kind kind,
    double t_s, const char *text);

/* While a command runs, the lines T.B.D. says of the events it causes (a
 * mission's next step) are held, and said when it is done: after its own
 * result ("Airborne." after the lift-off line). Nested holds are one. */
void session_hold_remarks(struct session *s);
void session_release_remarks(struct session *s);

/* The last lines said (results and errors), oldest first, up to
 * SESSION_HISTORY_LINES: a screen-reader user's way back. line(i) for
 * 0 <= i < session_history_count(). */
#define SESSION_HISTORY_LINES 200
int session_history_count(const struct session *s);
const char *session_history_line(const struct session *s, int i);

/* Formats one or more lines (split at '\n') and sends them to the output. */
void session_printf(struct session *s, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* The same for the line that says why a command failed. */
void session_errorf(struct session *s, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Sends text as result lines, split at its newlines, of any length. */
void session_puts(struct session *s, const char *text);

/* One line of data (a CSV row) as it is: never put into words for
 * speech. */
void session_put_data(struct session *s, const char *line);

/* What went wrong before a face was there to say it (a settings file that
 * did not load, a missing data directory): noted (copied) at the start,
 * then said as error lines, once, by session_say_notes() when the face's
 * output is set, whichever face it is. */
void session_note(struct session *s, const char *text);
void session_say_notes(struct session *s);

const char *session_data_dir(const struct session *s);

/* How results are written: the units of text (JSON is always SI), and
 * whether a command answers with one JSON document instead of text. */
enum session_units { UNITS_METRIC, UNITS_AVIATION };
void session_set_units(struct session *s, enum session_units u);
enum session_units session_units(const struct session *s);
void session_set_json(struct session *s, bool on);
bool session_json(const struct session *s);

/* A session that writes no file (designs, traces, settings): for the
 * fuzzer, and for anyone who wants to look without touching. */
void session_set_read_only(struct session *s, bool on);
bool session_read_only(const struct session *s);

/* A session that runs only the commands a mission may run
 * (mission_commands(): the design's edits), and refuses every other: the
 * sessions of its own where a mission's prepare and solution are played,
 * so that none of their lines can start, check or open anything again,
 * whatever the loader let through. */
void session_set_edits_only(struct session *s, bool on);
bool session_edits_only(const struct session *s);

/* How much the game says: 0 brief (what a change did, the events),
 * 1 normal (and the key figures after each change), 2 full (and every
 * figure that moved, with its old and new values). */
void session_set_verbosity(struct session *s, int level);
int session_verbosity(const struct session *s);

/* A bell at the stall warning and at the end of a flight; a reading every
 * announce_s seconds of a long wait (0: none). */
void session_set_bell(struct session *s, bool on);
bool session_bell(const struct session *s);
void session_set_announce(struct session *s, double seconds);
double session_announce(const struct session *s);

/* The player's drawing setting: pictures in ASCII, with UTF-8 line
 * characters, or those and the designer's views in braille. A face that
 * cannot show UTF-8 (a hangar in a locale that is not, or with --ascii)
 * says so with session_set_ascii_only(); the setting is kept, and
 * session_draw_utf8() (UTF-8 or braille, where they can be shown) and
 * session_draw_braille() are what pictures follow. */
void session_set_drawing(struct session *s, enum drawing_style d);
enum drawing_style session_drawing(const struct session *s);
void session_set_ascii_only(struct session *s, bool on);
bool session_ascii_only(const struct session *s);
bool session_draw_utf8(const struct session *s);
bool session_draw_braille(const struct session *s);

/* Whether the face's terminal takes UTF-8 text (its locale's character
 * set; true until a face says otherwise). When it does not, every line
 * said shows each character past ASCII as <U+XXXX>, and pictures are
 * ASCII; hidden characters (sanitize.h) are shown that way always. */
void session_set_charset_utf8(struct session *s, bool on);
bool session_charset_utf8(const struct session *s);

/* Units said as words ("metres per second") rather than symbols. */
void session_set_speech(struct session *s, bool on);
bool session_speech(const struct session *s);

/* The columns a face shows a long answer in (a page over the hangar), for
 * the plots drawn to fit it; 0: no page (the text mode's lines). */
void session_set_page_width(struct session *s, int columns);
int session_page_width(const struct session *s);

/* The settings file these come from and go to: its path ("" when there is
 * no home for it), and whether it loaded (a file that failed to load is
 * not written over). */
void session_set_settings_file(struct session *s, const char *path,
    bool writable);
const char *session_settings_file(const struct session *s, bool *writable);

/* The c_l,max table, read from the data directory on first use. NULL when it
 * cannot be read; *source (may be NULL) then holds the reason, otherwise the
 * table's source line. The session owns both. */
const struct clmax_table *session_clmax(struct session *s, const char **source);

struct catalog;
struct design;
struct flight_run;
struct mission;

/* The mission being played (NULL: none); setting one frees the last and
 * starts its scripted steps, if it has any: T.B.D. says each step's line,
 * and the next comes when the step's event happens. */
const struct mission *session_mission(const struct session *s);
void session_set_mission(struct session *s, struct mission *m);
int session_mission_step(const struct session *s);

/* A prediction the player made with `predict` for a mission's step: what
 * was said, the figure as it was then (SI), and whether the figure had
 * been shown since the step began (a guess made after seeing it is not a
 * prediction). */
#define SESSION_PREDICTIONS_MAX 16
struct prediction {
	int step;                 /* the mission's step, from 0 */
	int figure;               /* enum req_figure */
	bool value;               /* a number; false: a direction */
	int direction;            /* +1 up, -1 down, 0 the same */
	double guess;             /* SI, for a number */
	double tolerance;         /* a share of the outcome, for a number */
	double before;            /* SI, NAN when it could not be found */
	bool seen;                /* shown since the step began */
	long long at;             /* when, seconds since 1970 */
};
/* The open mission's predictions, oldest first. */
int session_prediction_count(const struct session *s);
const struct prediction *session_prediction(const struct session *s, int i);
/* Keeps p (the oldest dropped when full). */
void session_add_prediction(struct session *s, const struct prediction *p);

/* That the figure of key (as `analyze --json` names it) was shown to the
 * player, and whether it was since the mission's step began; kept only
 * while that step asks for a prediction. */
void session_note_shown(struct session *s, const char *key);
bool session_was_shown(const struct session *s, const char *key);

/* The flight being flown (NULL before the first `fly`); setting one frees
 * the last. The session owns it. */
struct flight_run *session_flight(struct session *s);
void session_set_flight(struct session *s, struct flight_run *r);

/* The design being edited: NULL until one is opened or made, with the path
 * it was opened from or saved to ("" when never), and whether it has
 * changed since. The session owns it; it stays valid until the next change. */
const struct design *session_design(const struct session *s);
const char *session_design_path(const struct session *s);
bool session_design_dirty(const struct session *s);

/* Makes d (copied) the design, from path (may be ""), with no undo steps.
 * A design with unsaved changes it replaces is kept: the next undo
 * reopens it as it was (and redo comes back). */
void session_open_design(struct session *s, const struct design *d,
    const char *path);

/* Opens d as session_open_design() does, from the recovery file named,
 * with its changes still unsaved; session_recovered_from() names that file
 * ("" for any other design) until it is saved or another is opened. */
void session_open_recovered(struct session *s, const struct design *d,
    const char *path, const char *recovery_file);
const char *session_recovered_from(const struct session *s);

/* Whether the design is a recovered one not changed since: its unsaved
 * changes are all in that kept copy still, so replacing it loses nothing. */
bool session_unsaved_only_in_copy(const struct session *s);

/* Replaces the design with d (copied) as one step that undo takes back.
 * The caller has checked d (design_check()). */
void session_change_design(struct session *s, const struct design *d);

/* The changes between these make one undo step (a designer's Enter). */
void session_begin_batch(struct session *s);
void session_end_batch(struct session *s);

/* Takes back the last change, or puts it again; false when there is none.
 * Up to 32 steps are kept; past the first, undo reopens a design with
 * unsaved changes that the open one replaced. */
bool session_undo(struct session *s);
bool session_redo(struct session *s);
int session_undo_depth(const struct session *s, bool redo);

/* Whether the player is at a terminal, where a warning can wait for the
 * same command again (the text mode at a terminal, the hangar); false on
 * a pipe and headless, where nothing waits for an answer. */
void session_set_interactive(struct session *s, bool on);
bool session_interactive(const struct session *s);

/*
 * The conditions every figure is found at, held by the session: the
 * field's elevation, the day's offset from the standard atmosphere, a
 * steady wind over the field, and the cruise altitude where one is set
 * (the design's own otherwise). `conditions` sets them; a mission's start
 * sets them to those its requirements are judged at. Figures, `why`,
 * `plot`, the Now line and the hangar take them; a command's own options
 * (--field, --alt...) win for that command; a requirement is judged at
 * its own, whatever these are.
 */
struct session_conditions {
	double field_m, isa_dt_k;
	double wind_mps, wind_from_rad;   /* from, 0 straight down the runway */
	bool cruise_set;
	double cruise_m;
	/* The mass of the figures and flights, as typed: "design" (the parts
	 * as loaded), "max" (the maximum takeoff mass) or kilograms; "" the
	 * game's (the maximum where the design states one). */
	char mass[24];
	/* The takeoff and landing flaps in degrees, over the design's own. */
	bool takeoff_flaps_set, landing_flaps_set;
	double takeoff_flaps_deg, landing_flaps_deg;
	bool from_mission; /* a mission's start set them */
	char source[96];   /* whose they are, in words ("" the game's) */
};
const struct session_conditions *session_conditions(const struct session *s);
void session_set_conditions(struct session *s,
    const struct session_conditions *c);

/* Whether the player is in the full-screen hangar, which has keys for
 * what the text mode types: what the game says there names the keys. */
void session_set_full_screen(struct session *s, bool on);
bool session_full_screen(const struct session *s);

/* Whether words must be written in full, as on the command line (a
 * script must not change meaning when a command or a keyword is added):
 * a command's first word is then not found from its start. */
void session_set_full_words(struct session *s, bool on);
bool session_full_words(const struct session *s);

/* The command line being run (cmd_run_argv() says it before each): a
 * warning is for that line, and forgotten when another runs. */
void session_begin_command(struct session *s, const char *line);
const char *session_command(const struct session *s);

/* Whether the command being run may now replace or leave a design with
 * unsaved changes: true when there are none, when nothing can wait for
 * an answer, or when the same command was just warned; false (the caller
 * then says so) the first time at a terminal. */
bool session_may_replace(struct session *s);

/* Whether the next undo reopens the design with unsaved changes that
 * session_open_design() replaced, rather than taking back a change. */
bool session_undo_reopens(const struct session *s);

/* Counts every change of the design being edited (opened, changed,
 * undone, saved): a copy kept after a change knows whether it is old. */
unsigned long session_generation(const struct session *s);

/* The copy of unsaved work kept after every change (recovery.h): its
 * file, the lock held while this game runs, and the generation it holds.
 * drop removes them when the session is destroyed. */
void session_set_live(struct session *s, const char *file, int lock_fd,
    void (*drop)(struct session *s));
const char *session_live(const struct session *s, int *lock_fd,
    unsigned long *generation);
void session_live_written(struct session *s, unsigned long generation);

/* The design was saved to path. */
void session_design_saved(struct session *s, const char *path);
/* The open design is as the file at path holds it (just opened from it:
 * a starter's too), kept for `diff` until the next save or open; the
 * same back (NULL and "" when it has none: a new design, a mission's
 * start, a recovered copy). */
void session_design_filed(struct session *s, const char *path);
const struct design *session_design_as_filed(const struct session *s,
    const char **path);

/* Files that failed to load are never written over by a save: noted here,
 * asked here, and forgotten once one loads. */
void session_note_failed_load(struct session *s, const char *path);
void session_forget_failed_load(struct session *s, const char *path);
bool session_load_failed(const struct session *s, const char *path);

/* The parts catalog (data/parts.json), loaded on first use; NULL with why
 * in *error when it cannot be. */
const struct catalog *session_catalog(struct session *s, const char **error);

#endif
