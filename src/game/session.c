/* A game session: see session.h. */
#include "session.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../model/catalog.h"
#include "../model/clmax_file.h"
#include "../model/polar_file.h"
#include "../model/design.h"
#include "../model/sanitize.h"
#include "../model/spoken.h"
#include "../model/xalloc.h"
#include "../mission/mission.h"
#include "flightrun.h"
#include "keys.h"
#include "report.h"

#define UNDO_MAX 32
#define FAILED_LOADS_MAX 16
#define SESSION_SHOWN_MAX 64          /* figures noted as shown per step */
#define SESSION_HELD_MAX 4            /* T.B.D.'s lines held in a command */

/* A design being edited: where it came from, whether it has unsaved
 * changes, and its undo and redo steps (oldest first). */
struct edit_state {
	struct design *design;
	char path[4096];              /* where it was opened or saved; "" */
	bool dirty;
	char recovered_from[4200];    /* the recovery file it came from; "" */
	struct design *undo[UNDO_MAX], *redo[UNDO_MAX];
	int n_undo, n_redo;
	/* The design as its file holds it, last opened from or saved to
	 * filed_path (NULL: it has none yet), for `diff`. */
	struct design *filed;
	char filed_path[4096];
};

struct session {
	char *data_dir;
	session_output_fn output;
	void *output_user;
	session_event_fn events;
	void *events_user;
	char *history[SESSION_HISTORY_LINES];
	int history_head, history_count;

	enum session_units units;
	bool json, speech, read_only, edits_only, bell, ascii_only;
	enum drawing_style drawing;
	int page_width;             /* session_page_width() */
	bool charset_utf8;            /* the face shows UTF-8 text */
	int verbosity;
	double announce_s;
	char settings_file[4096];
	bool settings_writable;

	struct catalog *catalog;
	char catalog_error[1024];
	bool catalog_tried;

	/* The design being edited, and the one with unsaved changes it
	 * replaced (undo reopens it: see session_open_design()). */
	struct edit_state cur, replaced;
	bool has_replaced;            /* replaced holds a design */
	unsigned long recovered_generation;   /* when cur was recovered */
	bool replaced_is_redo;        /* undo already reopened it: redo goes
	                               * back to the one that replaced it */
	bool batch, batch_stepped;    /* changes made one step; its first made */
	unsigned long generation;     /* counts every change of the design */
	bool interactive;             /* at a terminal: answers can wait */
	bool full_words;              /* no keyword from its start */
	bool full_screen;             /* the hangar's face: keys are there */
	struct session_conditions conditions;
	char command[1024];           /* the command line being run */
	char warned[1024];            /* the one told of unsaved changes */
	char live_file[4200];         /* the copy kept after each change; "" */
	int live_fd;                  /* its lock, held while the game runs */
	unsigned long live_generation;
	void (*live_drop)(struct session *s);   /* removes them at the end */
	struct flight_run *flight;    /* the flight being flown, or NULL */
	struct mission *mission;      /* the mission being played, or NULL */
	int step;                     /* its scripted step now */
	/* T.B.D.'s next lines, held while a command runs so that they come
	 * after what it says (session_hold_remarks()). */
	int hold_depth, n_held;
	char held[SESSION_HELD_MAX][MISSION_LINE_SIZE];
	struct prediction predictions[SESSION_PREDICTIONS_MAX];
	int n_predictions;
	/* The figures shown since the step began, by key. */
	char shown[SESSION_SHOWN_MAX][64];
	int n_shown;
	/* Files that failed to load: never written over. */
	char *failed_loads[FAILED_LOADS_MAX];
	int n_failed_loads;

	bool clmax_tried;
	bool clmax_ok;
	struct clmax_table clmax;
	char clmax_note[CLMAX_FILE_SOURCE_LEN + 256]; /* source, or the error */
	char *notes;         /* start-up notes not yet said, a line each; NULL */
};

static void clear_state(struct edit_state *e);

struct session *session_create(const char *data_dir)
{
	struct session *s = xcalloc(1, sizeof *s);
	char polars[4096];

	s->data_dir = xstrdup(data_dir);
	/* The sections' polars are read from this folder as designs need
	 * them (polar_file.h). */
	snprintf(polars, sizeof polars, "%s/airfoils/polars", data_dir);
	polars_use_dir(polars);
	s->verbosity = 1;
	s->charset_utf8 = true;
	s->live_fd = -1;
	return s;
}

void session_destroy(struct session *s)
{
	if (s == NULL)
		return;
	if (s->live_drop != NULL)
		s->live_drop(s);
	catalog_free(s->catalog);
	flightrun_free(s->flight);
	free(s->mission);
	for (int i = 0; i < SESSION_HISTORY_LINES; i++)
		free(s->history[i]);
	clear_state(&s->cur);
	clear_state(&s->replaced);
	for (int i = 0; i < s->n_failed_loads; i++)
		free(s->failed_loads[i]);
	free(s->data_dir);
	free(s->notes);
	free(s);
}

void session_set_output(struct session *s, session_output_fn fn, void *user)
{
	s->output = fn;
	s->output_user = user;
}

static void remember(struct session *s, const char *line)
{
	int at = (s->history_head + s->history_count) % SESSION_HISTORY_LINES;

	if (s->history_count == SESSION_HISTORY_LINES) {
		at = s->history_head;
		s->history_head = (s->history_head + 1) % SESSION_HISTORY_LINES;
	} else {
		s->history_count++;
	}
	free(s->history[at]);
	s->history[at] = xstrdup(line);
}

int session_history_count(const struct session *s)
{
	return s->history_count;
}

const char *session_history_line(const struct session *s, int i)
{
	if (i < 0 || i >= s->history_count)
		return "";
	return s->history[(s->history_head + i) % SESSION_HISTORY_LINES];
}

void session_set_events(struct session *s, session_event_fn fn, void *user)
{
	s->events = fn;
	s->events_user = user;
}

/* Whether an event is the one a step waits for. */
static bool step_done(const struct mission_step *st,
    enum session_event_kind kind, const char *text)
{
	static const struct {
		const char *word;
		enum session_event_kind kind;
	} words[] = {
		{ "design_changed", EVENT_DESIGN_CHANGED }, { "liftoff", EVENT_LIFTOFF },
		{ "touchdown", EVENT_TOUCHDOWN },
		{ "stall_warning", EVENT_STALL_WARNING },
		{ "flight_over", EVENT_FLIGHT_OVER },
		{ "passed", EVENT_MISSION_PASSED },
		{ "predicted", EVENT_PREDICTED },
	};

	if (strncmp(st->until, "command ", 8) == 0)
		return kind == EVENT_COMMAND && strcmp(st->until + 8, text) == 0;
	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		if (strcmp(words[i].word, st->until) == 0)
			return words[i].kind == kind;
	return false;
}

/* A step's line in the face's own words: its keys in the full-screen
 * hangar, its commands in the text mode. */
static const char *step_line(const struct session *s,
    const struct mission_step *st)
{
	return s->full_screen && st->say_keys[0] != '\0' ? st->say_keys : st->say;
}

/* T.B.D.'s remark: said now, or held until the command that caused it has
 * said its own result. */
static void remark(struct session *s, const char *line)
{
	if (s->hold_depth > 0 && s->n_held < SESSION_HELD_MAX) {
		snprintf(s->held[s->n_held++], sizeof s->held[0], "%s", line);
		return;
	}
	report_tbd(s, line);
}

void session_hold_remarks(struct session *s)
{
	s->hold_depth++;
}

void session_release_remarks(struct session *s)
{
	if (s->hold_depth > 0 && --s->hold_depth > 0)
		return;
	for (int i = 0; i < s->n_held; i++)
		report_tbd(s, s->held[i]);
	s->n_held = 0;
}

/* The scripted mission moves on when its step's event comes. */
static void advance_step(struct session *s, enum session_event_kind kind,
    const char *text)
{
	const struct mission *m = s->mission;

	if (m == NULL || s->step >= m->n_steps ||
	    !step_done(&m->steps[s->step], kind, text))
		return;
	s->step++;
	s->n_shown = 0;
	if (s->step < m->n_steps)
		remark(s, step_line(s, &m->steps[s->step]));
	else
		remark(s, m->success[0] ? m->success :
		    "That is all of it. Go and fix something real.");
}

void session_emit(struct session *s, enum session_event_kind kind,
    double t_s, const char *text)
{
	struct session_event e = { kind, t_s, text };

	if (s->events != NULL)
		s->events(s->events_user, &e);
	advance_step(s, kind, text);
}

/* Every line said goes out through here: shown by the one rule for text
 * from outside (sanitize.h), since a line may quote a file or what was
 * typed; JSON is UTF-8 whatever the terminal's locale. */
/* A line to the face; data (a CSV row) is never passed through speech. */
static void emit(struct session *s, enum session_line kind, const char *line,
    bool data)
{
	bool json = s->json && kind == SESSION_LINE_RESULT;
	char *shown = sanitize_dup(line, json ? SANITIZE_TABS :
	    s->charset_utf8 ? 0 : SANITIZE_ASCII);

	if (s->full_screen && !json && !data) {
		/* A command to type is typed at ':' there, whoever quotes it. */
		char *keys = keys_typed_dup(shown);
		free(shown);
		shown = keys;
	}
	if (s->speech && !json && !data) {
		/* Whatever wrote the line, a screen reader hears no symbol. */
		char *said = spoken_dup(shown);
		free(shown);
		shown = said;
	}
	remember(s, shown);
	s->output(s->output_user, kind, shown);
	free(shown);
}

static void emit_line(struct session *s, enum session_line kind,
    const char *line)
{
	emit(s, kind, line, false);
}

void session_put_data(struct session *s, const char *line)
{
	if (s->output != NULL)
		emit(s, SESSION_LINE_RESULT, line, true);
}

static void send_lines(struct session *s, enum session_line kind,
    const char *fmt, va_list ap)
{
	char buf[4096];
	char *line, *next;

	vsnprintf(buf, sizeof buf, fmt, ap);
	if (s->output == NULL)
		return;   /* nobody listens: nothing to remember either */
	for (line = buf; line != NULL; line = next) {
		next = strchr(line, '\n');
		if (next != NULL)
			*next++ = '\0';
		if (next == NULL && *line == '\0' && line != buf)
			break;   /* a trailing newline ends the text */
		emit_line(s, kind, line);
	}
}

void session_printf(struct session *s, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	send_lines(s, SESSION_LINE_RESULT, fmt, ap);
	va_end(ap);
}

void session_errorf(struct session *s, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	send_lines(s, SESSION_LINE_ERROR, fmt, ap);
	va_end(ap);
}

void session_puts(struct session *s, const char *text)
{
	const char *line = text;

	if (s->output == NULL)
		return;
	while (*line != '\0') {
		const char *end = strchr(line, '\n');
		size_t n = end != NULL ? (size_t)(end - line) : strlen(line);
		char *copy = xcalloc(n + 1, 1);
		memcpy(copy, line, n);
		copy[n] = '\0';
		emit_line(s, SESSION_LINE_RESULT, copy);
		free(copy);
		line += n + (end != NULL);
	}
}

void session_set_units(struct session *s, enum session_units u)
{
	s->units = u;
}

enum session_units session_units(const struct session *s)
{
	return s->units;
}

void session_set_json(struct session *s, bool on)
{
	s->json = on;
}

bool session_json(const struct session *s)
{
	return s->json;
}

void session_set_verbosity(struct session *s, int level)
{
	s->verbosity = level < 0 ? 0 : level > 2 ? 2 : level;
}

int session_verbosity(const struct session *s)
{
	return s->verbosity;
}

void session_set_drawing(struct session *s, enum drawing_style d)
{
	s->drawing = d;
}

enum drawing_style session_drawing(const struct session *s)
{
	return s->drawing;
}

void session_set_ascii_only(struct session *s, bool on)
{
	s->ascii_only = on;
}

bool session_ascii_only(const struct session *s)
{
	return s->ascii_only;
}

bool session_draw_utf8(const struct session *s)
{
	return s->drawing != DRAWING_ASCII && !s->ascii_only && s->charset_utf8;
}

bool session_draw_braille(const struct session *s)
{
	return s->drawing == DRAWING_BRAILLE && session_draw_utf8(s);
}

void session_set_charset_utf8(struct session *s, bool on)
{
	s->charset_utf8 = on;
}

bool session_charset_utf8(const struct session *s)
{
	return s->charset_utf8;
}

void session_set_bell(struct session *s, bool on)
{
	s->bell = on;
}

bool session_bell(const struct session *s)
{
	return s->bell;
}

void session_set_announce(struct session *s, double seconds)
{
	s->announce_s = seconds;
}

double session_announce(const struct session *s)
{
	return s->announce_s;
}

void session_set_read_only(struct session *s, bool on)
{
	s->read_only = on;
}

bool session_read_only(const struct session *s)
{
	return s->read_only;
}

void session_set_edits_only(struct session *s, bool on)
{
	s->edits_only = on;
}

bool session_edits_only(const struct session *s)
{
	return s->edits_only;
}

void session_set_speech(struct session *s, bool on)
{
	s->speech = on;
}

bool session_speech(const struct session *s)
{
	return s->speech;
}

void session_set_page_width(struct session *s, int columns)
{
	s->page_width = columns > 0 ? columns : 0;
}

int session_page_width(const struct session *s)
{
	return s->page_width;
}

void session_set_settings_file(struct session *s, const char *path,
    bool writable)
{
	snprintf(s->settings_file, sizeof s->settings_file, "%s", path);
	s->settings_writable = writable;
}

const char *session_settings_file(const struct session *s, bool *writable)
{
	*writable = s->settings_writable && s->settings_file[0] != '\0' &&
	    !s->read_only;
	return s->settings_file;
}

const char *session_data_dir(const struct session *s)
{
	return s->data_dir;
}

const struct clmax_table *session_clmax(struct session *s, const char **source)
{
	if (!s->clmax_tried) {
		char path[4096], err[sizeof s->clmax_note];

		s->clmax_tried = true;
		snprintf(path, sizeof path, "%s/airfoils/clmax.json", s->data_dir);
		s->clmax_ok = clmax_file_load(path, &s->clmax, s->clmax_note, err,
		    sizeof err);
		if (!s->clmax_ok)
			snprintf(s->clmax_note, sizeof s->clmax_note, "%s", err);
	}
	if (source != NULL)
		*source = s->clmax_note;
	return s->clmax_ok ? &s->clmax : NULL;
}

const struct catalog *session_catalog(struct session *s, const char **error)
{
	if (!s->catalog_tried) {
		char path[4096];

		s->catalog_tried = true;
		snprintf(path, sizeof path, "%s/parts.json", s->data_dir);
		s->catalog = catalog_load(path, s->catalog_error,
		    sizeof s->catalog_error);
	}
	if (error != NULL)
		*error = s->catalog_error;
	return s->catalog;
}

/* --- The design being edited ------------------------------------------------ */

static struct design *copy_design(const struct design *d)
{
	struct design *c = xcalloc(1, sizeof *c);

	*c = *d;
	return c;
}

static void clear_steps(struct design **steps, int *n)
{
	for (int i = 0; i < *n; i++)
		free(steps[i]);
	*n = 0;
}

/* Pushes d on a stack of steps, dropping the oldest when it is full. */
static void push_step(struct design **steps, int *n, struct design *d)
{
	if (*n == UNDO_MAX) {
		free(steps[0]);
		memmove(steps, steps + 1, (UNDO_MAX - 1) * sizeof steps[0]);
		(*n)--;
	}
	steps[(*n)++] = d;
}

const struct design *session_design(const struct session *s)
{
	return s->cur.design;
}

const char *session_design_path(const struct session *s)
{
	return s->cur.path;
}

bool session_design_dirty(const struct session *s)
{
	return s->cur.dirty;
}

/* Frees what an edit state holds and empties it. */
static void clear_state(struct edit_state *e)
{
	free(e->design);
	free(e->filed);
	clear_steps(e->undo, &e->n_undo);
	clear_steps(e->redo, &e->n_redo);
	memset(e, 0, sizeof *e);
}

/* The design changed: undo steps, a new file, a save... */
static void changed(struct session *s, const char *what)
{
	s->generation++;
	session_emit(s, EVENT_DESIGN_CHANGED, 0.0, what);
}

void session_open_design(struct session *s, const struct design *d,
    const char *path)
{
	/* A design with unsaved changes is not dropped: undo reopens it.
	 * (The command that replaced it has kept a copy on disk too.) */
	if (s->cur.design != NULL && s->cur.dirty) {
		clear_state(&s->replaced);
		s->replaced = s->cur;
		memset(&s->cur, 0, sizeof s->cur);
		s->has_replaced = true;
		s->replaced_is_redo = false;
	} else {
		clear_state(&s->cur);
		clear_state(&s->replaced);
		s->has_replaced = false;
	}
	s->cur.design = copy_design(d);
	snprintf(s->cur.path, sizeof s->cur.path, "%s", path);
	changed(s, "another design is open");
}

void session_open_recovered(struct session *s, const struct design *d,
    const char *path, const char *recovery_file)
{
	session_open_design(s, d, path);
	s->cur.dirty = true;
	snprintf(s->cur.recovered_from, sizeof s->cur.recovered_from, "%s",
	    recovery_file);
	s->recovered_generation = s->generation;
}

bool session_unsaved_only_in_copy(const struct session *s)
{
	return s->cur.recovered_from[0] != '\0' &&
	    s->generation == s->recovered_generation;
}

const char *session_recovered_from(const struct session *s)
{
	return s->cur.recovered_from;
}

void session_change_design(struct session *s, const struct design *d)
{
	if (s->cur.design == NULL) {
		session_open_design(s, d, "");
		s->cur.dirty = true;
		return;
	}
	/* In a batch only the first change keeps the design before it. */
	if (s->batch && s->batch_stepped)
		free(s->cur.design);
	else
		push_step(s->cur.undo, &s->cur.n_undo, s->cur.design);
	s->batch_stepped = s->batch;
	clear_steps(s->cur.redo, &s->cur.n_redo);
	if (s->has_replaced && s->replaced_is_redo) {
		/* A change after undo reopened a design: the one that had
		 * replaced it is no longer a redo away. */
		clear_state(&s->replaced);
		s->has_replaced = false;
	}
	s->cur.design = copy_design(d);
	s->cur.dirty = true;
	changed(s, "the design changed");
}

void session_begin_batch(struct session *s)
{
	s->batch = true;
	s->batch_stepped = false;
}

void session_end_batch(struct session *s)
{
	s->batch = false;
	s->batch_stepped = false;
}

const struct session_conditions *session_conditions(const struct session *s)
{
	return &s->conditions;
}

void session_set_conditions(struct session *s,
    const struct session_conditions *c)
{
	s->conditions = *c;
}

void session_set_full_screen(struct session *s, bool on)
{
	s->full_screen = on;
}

bool session_full_screen(const struct session *s)
{
	return s->full_screen;
}

void session_set_full_words(struct session *s, bool on)
{
	s->full_words = on;
}

bool session_full_words(const struct session *s)
{
	return s->full_words;
}

void session_set_interactive(struct session *s, bool on)
{
	s->interactive = on;
}

bool session_interactive(const struct session *s)
{
	return s->interactive;
}

void session_begin_command(struct session *s, const char *line)
{
	snprintf(s->command, sizeof s->command, "%s", line);
	if (strcmp(s->command, s->warned) != 0)
		s->warned[0] = '\0';
}

const char *session_command(const struct session *s)
{
	return s->command;
}

bool session_may_replace(struct session *s)
{
	if (s->cur.design == NULL || !s->cur.dirty || !s->interactive ||
	    session_unsaved_only_in_copy(s) || strcmp(s->warned, s->command) == 0)
		return true;
	snprintf(s->warned, sizeof s->warned, "%s", s->command);
	return false;
}

/* Swaps the design being edited with the one it replaced. */
static void swap_replaced(struct session *s)
{
	struct edit_state t = s->cur;

	s->cur = s->replaced;
	s->replaced = t;
	s->replaced_is_redo = !s->replaced_is_redo;
}

bool session_undo_reopens(const struct session *s)
{
	return s->cur.n_undo == 0 && s->has_replaced && !s->replaced_is_redo;
}

bool session_undo(struct session *s)
{
	if (session_undo_reopens(s)) {
		swap_replaced(s);
		changed(s, "a replaced design is open again");
		return true;
	}
	if (s->cur.n_undo == 0)
		return false;
	push_step(s->cur.redo, &s->cur.n_redo, s->cur.design);
	s->cur.design = s->cur.undo[--s->cur.n_undo];
	s->cur.dirty = true;
	changed(s, "a change was undone");
	return true;
}

bool session_redo(struct session *s)
{
	if (s->cur.n_redo == 0 && s->has_replaced && s->replaced_is_redo) {
		swap_replaced(s);
		changed(s, "the design that replaced it is open again");
		return true;
	}
	if (s->cur.n_redo == 0)
		return false;
	push_step(s->cur.undo, &s->cur.n_undo, s->cur.design);
	s->cur.design = s->cur.redo[--s->cur.n_redo];
	s->cur.dirty = true;
	changed(s, "a change was redone");
	return true;
}

int session_undo_depth(const struct session *s, bool redo)
{
	return redo ? s->cur.n_redo : s->cur.n_undo;
}

void session_design_filed(struct session *s, const char *path)
{
	if (s->cur.design == NULL)
		return;
	free(s->cur.filed);
	s->cur.filed = copy_design(s->cur.design);
	snprintf(s->cur.filed_path, sizeof s->cur.filed_path, "%s", path);
}

const struct design *session_design_as_filed(const struct session *s,
    const char **path)
{
	*path = s->cur.filed_path;
	return s->cur.filed;
}

void session_design_saved(struct session *s, const char *path)
{
	session_design_filed(s, path);
	snprintf(s->cur.path, sizeof s->cur.path, "%s", path);
	s->cur.dirty = false;
	s->cur.recovered_from[0] = '\0';
	s->generation++;
}

unsigned long session_generation(const struct session *s)
{
	return s->generation;
}

void session_set_live(struct session *s, const char *file, int lock_fd,
    void (*drop)(struct session *s))
{
	snprintf(s->live_file, sizeof s->live_file, "%s", file);
	s->live_fd = lock_fd;
	s->live_drop = drop;
}

const char *session_live(const struct session *s, int *lock_fd,
    unsigned long *generation)
{
	if (lock_fd != NULL)
		*lock_fd = s->live_fd;
	if (generation != NULL)
		*generation = s->live_generation;
	return s->live_file;
}

void session_live_written(struct session *s, unsigned long generation)
{
	s->live_generation = generation;
}

void session_note_failed_load(struct session *s, const char *path)
{
	if (session_load_failed(s, path))
		return;
	if (s->n_failed_loads == FAILED_LOADS_MAX) {
		free(s->failed_loads[0]);
		memmove(s->failed_loads, s->failed_loads + 1,
		    (FAILED_LOADS_MAX - 1) * sizeof s->failed_loads[0]);
		s->n_failed_loads--;
	}
	s->failed_loads[s->n_failed_loads++] = xstrdup(path);
}

void session_forget_failed_load(struct session *s, const char *path)
{
	for (int i = 0; i < s->n_failed_loads; i++)
		if (strcmp(s->failed_loads[i], path) == 0) {
			free(s->failed_loads[i]);
			s->failed_loads[i] = s->failed_loads[--s->n_failed_loads];
			return;
		}
}

bool session_load_failed(const struct session *s, const char *path)
{
	for (int i = 0; i < s->n_failed_loads; i++)
		if (strcmp(s->failed_loads[i], path) == 0)
			return true;
	return false;
}

struct flight_run *session_flight(struct session *s)
{
	return s->flight;
}

void session_set_flight(struct session *s, struct flight_run *r)
{
	if (s->flight != r)
		flightrun_free(s->flight);
	s->flight = r;
}

const struct mission *session_mission(const struct session *s)
{
	return s->mission;
}

void session_set_mission(struct session *s, struct mission *m)
{
	if (s->mission != m)
		free(s->mission);
	s->mission = m;
	s->step = 0;
	s->n_shown = 0;
	s->n_predictions = 0;
	if (m != NULL && m->n_steps > 0)
		report_tbd(s, step_line(s, &m->steps[0]));
}

int session_mission_step(const struct session *s)
{
	return s->step;
}

int session_prediction_count(const struct session *s)
{
	return s->n_predictions;
}

const struct prediction *session_prediction(const struct session *s, int i)
{
	return i >= 0 && i < s->n_predictions ? &s->predictions[i] : NULL;
}

void session_add_prediction(struct session *s, const struct prediction *p)
{
	if (s->n_predictions == SESSION_PREDICTIONS_MAX) {
		memmove(s->predictions, s->predictions + 1,
		    (SESSION_PREDICTIONS_MAX - 1) * sizeof s->predictions[0]);
		s->n_predictions--;
	}
	s->predictions[s->n_predictions++] = *p;
}

void session_note_shown(struct session *s, const char *key)
{
	/* Only a step that asks for a prediction needs to know: every other
	 * figure shown is no one's business, and costs nothing. */
	if (s == NULL || key == NULL || s->mission == NULL ||
	    s->step >= s->mission->n_steps ||
	    !s->mission->steps[s->step].predict.asked ||
	    session_was_shown(s, key) || s->n_shown == SESSION_SHOWN_MAX)
		return;
	snprintf(s->shown[s->n_shown++], sizeof s->shown[0], "%s", key);
}

bool session_was_shown(const struct session *s, const char *key)
{
	for (int i = 0; i < s->n_shown; i++)
		if (strcmp(s->shown[i], key) == 0)
			return true;
	return false;
}

void session_note(struct session *s, const char *text)
{
	size_t old = s->notes != NULL ? strlen(s->notes) : 0, len = strlen(text);
	char *more = xrealloc(s->notes, old + len + 2);

	if (old > 0)
		more[old++] = '\n';
	memcpy(more + old, text, len + 1);
	s->notes = more;
}

void session_say_notes(struct session *s)
{
	char *notes = s->notes;

	if (notes == NULL)
		return;
	s->notes = NULL;
	for (char *line = notes, *next; line != NULL; line = next) {
		if ((next = strchr(line, '\n')) != NULL)
			*next++ = '\0';
		session_errorf(s, "%s", line);
	}
	free(notes);
}
