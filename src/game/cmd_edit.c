/*
 * Commands that make and change the design being edited: new, open, save,
 * design (what is in it), add, remove, move, rotate, set, show, undo, redo.
 * Each change is checked whole (design_check()) on a copy before it
 * replaces the design, so a failed command changes nothing, and each is one
 * undo step.
 */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "../mission/mission.h"
#include "../model/catalog.h"
#include "../model/design_file.h"
#include "../model/fileio.h"
#include "../model/names.h"
#include "../model/sanitize.h"
#include "../model/userdir.h"
#include "../physics/airfoil.h"
#include "../physics/lift.h"
#include "../physics/perf.h"
#include "commands.h"
#include "recovery.h"
#include "report.h"

static const struct design *open_or_say(struct session *s)
{
	const struct design *d = session_design(s);

	if (d == NULL)
		session_errorf(s, "no design is open: 'new NAME' starts one, 'open "
		    "trainer' opens a starter");
	return d;
}

bool cmd_arg_name(struct session *s, const char *text, const char *what)
{
	char why[96];
	size_t chars;

	if (!sanitize_check(text, why, sizeof why)) {
		session_errorf(s, "%s must be UTF-8 text a reader can see; it %s",
		    what, why);
		return false;
	}
	chars = sanitize_utf8_length(text);
	if (chars == 0 || chars > DESIGN_NAME_MAX) {
		session_errorf(s, "%s is 1 to %d characters, got %zu", what,
		    DESIGN_NAME_MAX, chars);
		return false;
	}
	return true;
}

/* The part called id in d, or -1 after saying which ids there are. */
static int part_or_say(struct session *s, const struct design *d,
    const char *id)
{
	const char *ids[DESIGN_PARTS_MAX], *near;
	char list[DESIGN_PARTS_MAX * (DESIGN_ID_SIZE + 2)] = "";
	int i = design_find_part(d, id);

	if (i >= 0)
		return i;
	for (int k = 0; k < d->n_parts; k++) {
		ids[k] = d->parts[k].id;
		snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
		    k ? ", " : "", ids[k]);
	}
	near = names_nearest(id, ids, (size_t)d->n_parts, 3);
	if (near != NULL)
		session_errorf(s, "no part '%s'; did you mean '%s'? (the parts: "
		    "%s)", id, near, list);
	else if (d->n_parts > 0)
		session_errorf(s, "no part '%s'; the parts are %s", id, list);
	else
		session_errorf(s, "no part '%s': the design has no parts yet "
		    "('parts' lists the catalog, 'add ID' adds one)", id);
	return -1;
}

/* "Now", and the field and day where they are not sea level on a
 * standard day in calm air: "Now, from a field at 1600 m, ISA +20 K". */
static void now_words(struct session *s, const struct perf_conditions *pc,
    char *buf, size_t size)
{
	char field[256];

	if (pc->field_elevation_m == 0.0 && pc->isa_offset_k == 0.0 &&
	    !(pc->wind_mps > 0.0)) {
		snprintf(buf, size, "Now");
		return;
	}
	cmd_field_words(s, pc, field, sizeof field);
	snprintf(buf, size, "Now, %s", field);
}

/* A one-line reading of what a change did to the figures that matter
 * most, so every edit shows its consequence. */
static void say_key_figures(struct session *s, const struct design *d)
{
	struct airplane_def a;
	struct perf_conditions pc;
	struct perf_figures f;
	const struct clmax_table *t = session_clmax(s, NULL);
	struct report *r;
	char err[256], line[1024], v[4][64], why[256], now[320];
	enum phys_status st;

	if (session_verbosity(s) == 0)
		return;
	if (session_json(s) || t == NULL ||
	    !design_to_airplane(d, &a, NULL, err, sizeof err)) {
		if (!session_json(s) && t != NULL)
			session_printf(s, "Not yet an airplane: %s", err);
		return;
	}
	cmd_conditions_airplane(s, d, &a);
	cmd_conditions_for(s, d, &pc);
	now_words(s, &pc, now, sizeof now);
	if ((st = perf_figures(&a, t, &pc, &f)) != PHYS_OK) {
		session_printf(s, "%s: its figures cannot be worked out (%s).",
		    now, phys_status_text(st));
		return;
	}
	r = report_begin(s, NULL);
	report_format(r, f.mass_kg, Q_MASS, v[0], sizeof v[0]);
	report_format(r, f.static_margin, Q_MARGIN, v[1], sizeof v[1]);
	if (!f.trimmable) {
		report_missing_text(f.why_untrimmable, why, sizeof why);
		snprintf(line, sizeof line, "%s: mass %s, static margin %s; it "
		    "cannot be trimmed to fly: %s.", now, v[0], v[1], why);
	} else {
		/* Trimmable: the stall speed and best L/D are found. */
		report_format(r, f.stall_speed_mps, Q_SPEED, v[2], sizeof v[2]);
		report_format(r, f.best_ld, Q_RATIO, v[3], sizeof v[3]);
		snprintf(line, sizeof line, "%s: mass %s, static margin %s, stall "
		    "speed %s, best %s %s, takeoff roll ", now, v[0], v[1], v[2],
		    session_speech(s) ? "lift to drag" : "L/D",
		    v[3]);
		if (a.n_engines == 0) {
			snprintf(why, sizeof why, "none (no engine)");
		} else if (perf_found(&f, PERF_FIG_TAKEOFF)) {
			report_format(r, f.takeoff_roll_m, Q_GROUND, why, sizeof why);
		} else {
			snprintf(why, sizeof why, "cannot be found: ");
			report_missing_text(f.missing[PERF_FIG_TAKEOFF], why +
			    strlen(why), sizeof why - strlen(why));
		}
		snprintf(line + strlen(line), sizeof line - strlen(line), "%s.",
		    why);
	}
	report_end(r);       /* nothing in it: it only lent its units */
	session_printf(s, "%s", line);
	{
		static const char *const shown[] = { "mass_kg", "static_margin",
			"stall_speed_m_s", "best_ld", "takeoff_ground_roll_m" };
		for (size_t i = 0; i < (f.trimmable ? 5u : 2u); i++)
			session_note_shown(s, shown[i]);
	}
}

/* The figures of d, or false when it is not an airplane that trims. */
static bool figures_of(struct session *s, const struct design *d,
    struct perf_figures *f)
{
	struct airplane_def a;
	struct perf_conditions pc;
	const struct clmax_table *t = session_clmax(s, NULL);
	char err[256];

	cmd_conditions_for(s, d, &pc);
	if (t == NULL || !design_to_airplane(d, &a, NULL, err, sizeof err))
		return false;
	cmd_conditions_airplane(s, d, &a);
	return perf_figures(&a, t, &pc, f) == PHYS_OK && f->trimmable;
}

/* Every figure a change moved, old and new (verbosity full). */
static void say_changes(struct session *s, const struct perf_figures *was,
    const struct perf_figures *now)
{
	/* fig: the group whose reason says why it is missing, or
	 * PERF_FIG_COUNT for a figure always found. */
	static const struct {
		const char *label;
		size_t offset;
		enum qty q;
		enum perf_figure fig;
	} shown[] = {
		{ "mass", offsetof(struct perf_figures, mass_kg), Q_MASS,
		  PERF_FIG_COUNT },
		{ "static margin", offsetof(struct perf_figures, static_margin),
		  Q_MARGIN, PERF_FIG_COUNT },
		{ "stall speed", offsetof(struct perf_figures, stall_speed_mps),
		  Q_SPEED, PERF_FIG_STALL },
		{ "best L/D", offsetof(struct perf_figures, best_ld), Q_RATIO,
		  PERF_FIG_BEST_LD },
		{ "best L/D speed", offsetof(struct perf_figures, best_ld_speed_mps),
		  Q_SPEED, PERF_FIG_BEST_LD },
		{ "top speed", offsetof(struct perf_figures, max_speed_mps), Q_SPEED,
		  PERF_FIG_MAX_SPEED },
		{ "best climb", offsetof(struct perf_figures, best_climb_mps),
		  Q_CLIMB, PERF_FIG_CLIMB },
		{ "takeoff roll", offsetof(struct perf_figures, takeoff_roll_m),
		  Q_GROUND, PERF_FIG_TAKEOFF },
		{ "range", offsetof(struct perf_figures, range_m), Q_DISTANCE,
		  PERF_FIG_RANGE },
		{ "wing loading", offsetof(struct perf_figures, wing_loading_npm2),
		  Q_WING_LOADING, PERF_FIG_COUNT },
	};
	struct report *r = report_begin(s, NULL);
	char a[64], b[64], why[256];
	int n = 0;

	for (size_t i = 0; i < sizeof shown / sizeof shown[0]; i++) {
		double x = *(const double *)((const char *)was + shown[i].offset);
		double y = *(const double *)((const char *)now + shown[i].offset);
		enum perf_figure g = shown[i].fig;
		bool had = g == PERF_FIG_COUNT || perf_found(was, g);
		bool has = g == PERF_FIG_COUNT || perf_found(now, g);
		if (!had && !has)
			continue;
		if (had && has && fabs(y - x) <= 1e-3 * fmax(fabs(x), 1e-9))
			continue;
		report_format(r, x, shown[i].q, a, sizeof a);
		report_format(r, y, shown[i].q, b, sizeof b);
		if (n++ == 0)
			session_printf(s, "What it changed:");
		if (had && has) {
			session_printf(s, "  %s from %s to %s", shown[i].label, a, b);
		} else if (had) {
			report_missing_text(now->missing[g], why, sizeof why);
			session_printf(s, "  %s was %s; now it cannot be found: %s",
			    shown[i].label, a, why);
		} else {
			session_printf(s, "  %s could not be found; now it is %s",
			    shown[i].label, b);
		}
	}
	if (n == 0)
		session_printf(s, "It changed none of the figures.");
	report_end(r);
}

/* Makes d the design, as one undo step, and says what it did. */
/* A mission's breaches of what it allows, in words, for comparing a
 * design before and after a change. */
#define BREACHES_MAX 16
struct breach_list {
	int n;
	char why[BREACHES_MAX][512];
};

static void add_breach(void *user, const char *why)
{
	struct breach_list *l = user;

	if (l->n < BREACHES_MAX)
		snprintf(l->why[l->n++], sizeof l->why[0], "%s", why);
}

static bool listed(const struct breach_list *l, const char *why)
{
	for (int i = 0; i < l->n; i++)
		if (strcmp(l->why[i], why) == 0)
			return true;
	return false;
}

/* Each breach of the mission's rules a change made, said with the change
 * itself, and that it is back within them when it was not before. */
static void say_breaches(struct session *s, const struct design *before,
    const struct design *after)
{
	static struct breach_list was, now;
	const struct mission *m = session_mission(s);

	if (m == NULL)
		return;
	was.n = now.n = 0;
	if (before != NULL)
		mission_breaches(m, before, add_breach, &was);
	mission_breaches(m, after, add_breach, &now);
	for (int i = 0; i < now.n; i++)
		if (!listed(&was, now.why[i])) {
			char *why = report_text_in(s, now.why[i]);
			session_printf(s, "Mission: outside what it allows: %s ('mission "
			    "changes' says what it allows; 'undo' takes it back).", why);
			free(why);
		}
	if (now.n == 0 && was.n > 0)
		session_printf(s, "Mission: within what it allows again.");
}

static enum cmd_status change(struct session *s, const struct design *d,
    const char *what)
{
	static struct perf_figures was, now;
	static struct design before;
	bool full = session_verbosity(s) == 2 && !session_json(s);
	bool had = full && session_design(s) != NULL &&
	    figures_of(s, session_design(s), &was);
	bool had_design = session_design(s) != NULL;
	char err[1024];

	if (!design_check(d, err, sizeof err)) {
		session_errorf(s, "%s", err);
		return CMD_ERROR;
	}
	if (had_design)
		before = *session_design(s);
	session_change_design(s, d);
	session_printf(s, "%s", what);
	say_breaches(s, had_design ? &before : NULL, d);
	if (had && figures_of(s, d, &now))
		say_changes(s, &was, &now);
	else
		say_key_figures(s, d);
	return CMD_OK;
}

/* --- new, open, save, design ----------------------------------------------- */

bool cmd_may_replace(struct session *s)
{
	const struct design *d = session_design(s);

	if (!session_may_replace(s)) {
		session_printf(s, "'%s' has changes that are not saved: 'save' keeps "
		    "them; '%s' again goes ahead (%s'undo' reopens them).", d->name,
		    session_command(s), recovery_enabled() ? "they are then kept, "
		    "and " : "");
		return false;
	}
	recovery_set_aside(s, RECOVERY_REPLACED, NULL);
	return true;
}

enum cmd_status cmd_new(struct session *s, const struct cmd_call *c)
{
	static struct design d;
	const char *name = c->argc > 1 ? c->argv[1] : "Untitled";

	if (!cmd_arg_name(s, name, "a design's name"))
		return CMD_ERROR;
	if (!cmd_may_replace(s))
		return CMD_OK;
	design_init(&d, name);
	session_open_design(s, &d, "");
	session_printf(s, "A new, empty design: %s. 'parts' lists what can be "
	    "added, 'add ID' adds it.", name);
	return CMD_OK;
}

/* Whether path is one of the starters in the data directory, which a save
 * must not write over (they belong to the install). */
static bool is_starter(struct session *s, const char *path)
{
	char dir[4200], real[4096];

	if (snprintf(dir, sizeof dir, "%s/designs/", session_data_dir(s)) <
	    (int)sizeof dir && strncmp(path, dir, strlen(dir)) == 0)
		return true;
	/* The same folder by another path (a link, "..", a relative one). */
	if (realpath(session_data_dir(s), real) == NULL)
		return false;
	return snprintf(dir, sizeof dir, "%s/designs/", real) < (int)sizeof dir &&
	    strncmp(path, dir, strlen(dir)) == 0;
}

/* path as an absolute path without links, "." or "..": what a session
 * keeps, so a recovery copy names the file and not a folder's guess. */
static void canonical(const char *path, char *out, size_t size)
{
	char real[4096];
	const char *from = realpath(path, real) != NULL ? real : path;

	if (snprintf(out, size, "%s", from) >= (int)size)
		out[0] = '\0';    /* too long to be a path of ours */
}

enum cmd_status cmd_open(struct session *s, const struct cmd_call *c)
{
	static struct design d;
	char path[4096], real[4096];
	bool starter;

	if (!cmd_load_design(s, c->argv[1], &d, path, sizeof path))
		return CMD_ERROR;
	if (!cmd_may_replace(s))
		return CMD_OK;
	canonical(path, real, sizeof real);
	starter = is_starter(s, real);
	/* A starter opens as a copy, a design of its own: the first save
	 * goes to the player's folder. */
	if (starter)
		design_new_uid(&d);
	session_open_design(s, &d, starter ? "" : real);
	session_design_filed(s, real);
	session_printf(s, "Opened %s (%s): %d parts.%s", d.name, path, d.n_parts,
	    starter ? " It is a starter design: 'save' keeps your copy in your "
	    "own folder." : "");
	say_key_figures(s, &d);
	return CMD_OK;
}

/* Where `save [TARGET]` writes: a path as given, a bare name in the
 * player's folder, or (no target) where the design came from, else a
 * name made from the design's. */
static bool save_target(struct session *s, const struct cmd_call *c,
    const struct design *d, char *path, size_t size)
{
	char dir[4096], err[4200], slug[DESIGN_NAME_SIZE], why[96];
	const char *name = NULL;

	if (c->argc > 1 && !sanitize_check(c->argv[1], why, sizeof why)) {
		session_errorf(s, "'%s' cannot name a file: it %s", c->argv[1], why);
		return false;
	}
	if (c->argc > 1 && (strchr(c->argv[1], '/') != NULL)) {
		snprintf(path, size, "%s", c->argv[1]);
		return true;
	}
	if (c->argc > 1)
		name = c->argv[1];
	else if (session_design_path(s)[0] != '\0') {
		snprintf(path, size, "%s", session_design_path(s));
		return true;
	}
	if (name == NULL) {
		cmd_slug_of(d->name, slug, sizeof slug);
		if (slug[0] == '\0') {
			session_errorf(s, "the name '%s' gives no file name (it keeps "
			    "only letters a-z and digits): 'save NAME' says which",
			    d->name);
			return false;
		}
		name = slug;
	}
	/* "" would be ".json", a hidden file; "." and ".." a folder's. */
	if (name[0] == '\0' || name[0] == '.' || strcmp(name, ".json") == 0) {
		session_errorf(s, "'%s' makes an empty or hidden file name: give a "
		    "name that starts with a letter or a digit", name);
		return false;
	}
	if (!userdir_make("designs", dir, sizeof dir, err, sizeof err)) {
		session_errorf(s, "cannot make your designs folder: %s", err);
		return false;
	}
	if (snprintf(path, size, "%s/%s%s", dir, name,
	    strlen(name) > 5 && strcmp(name + strlen(name) - 5, ".json") == 0 ?
	    "" : ".json") >= (int)size) {
		session_errorf(s, "that name is too long for a file");
		return false;
	}
	return true;
}

/* Whether the save may write over what is at path without --replace:
 * nothing there, or a design of the game that is this one (the same uid,
 * or the file it came from written before designs had one). Says why
 * not, with what --replace would do. */
static bool may_write_over(struct session *s, const struct design *d,
    const char *path)
{
	static struct design there;
	char err[4400], real[4096], forced[4400];
	struct stat st;

	if (!fileio_may_replace(path, 0, err, sizeof err)) {
		if (fileio_may_replace(path, FILEIO_REPLACE, forced, sizeof forced))
			session_errorf(s, "%s: not saved ('save --replace %s' replaces "
			    "it anyway)", err, path);
		else
			session_errorf(s, "%s: not saved", err);
		return false;
	}
	if (stat(path, &st) != 0)
		return true;             /* nothing there yet */
	canonical(path, real, sizeof real);
	if (!design_load_from(path, FILEIO_TYPED, &there, err, sizeof err)) {
		session_errorf(s, "%s is not a design of the game, so it is not "
		    "written over ('save --replace %s' replaces it; 'save NAME' "
		    "saves elsewhere). It says: %s", path, path, err);
		return false;
	}
	if (strcmp(there.uid, d->uid) == 0 || (there.uid[0] == '\0' &&
	    strcmp(real, session_design_path(s)) == 0))
		return true;
	session_errorf(s, "%s holds another design ('%s'), so it is not "
	    "written over: 'save NAME' saves under another name ('save --replace "
	    "%s' replaces it)", path, there.name, path);
	return false;
}

/* A design recovered from a kept copy goes back only to the file it came
 * from, and only while that is still a design of the player's: the copy's
 * path may be old, or not the player's to write. */
static bool recovered_may_return(struct session *s, const char *path)
{
	static struct design there;
	char err[4400];

	if (session_recovered_from(s)[0] == '\0' ||
	    strcmp(path, session_design_path(s)) != 0)
		return true;
	if (design_load_from(path, FILEIO_OWN, &there, err, sizeof err))
		return true;
	session_errorf(s, "the kept design came from %s, which is no longer a "
	    "design of yours (%s): 'save NAME' saves it under a name of your "
	    "own", path, err);
	return false;
}

enum cmd_status cmd_save(struct session *s, const struct cmd_call *c)
{
	const struct design *d = open_or_say(s);
	bool replace = cmd_given(c, "replace"), kept;
	char path[4200], real[4096], err[4400];

	if (d == NULL)
		return CMD_ERROR;
	if (session_read_only(s)) {
		session_errorf(s, "this session writes no files");
		return CMD_ERROR;
	}
	if (!save_target(s, c, d, path, sizeof path))
		return CMD_ERROR;
	canonical(path, real, sizeof real);
	if (session_load_failed(s, path) || session_load_failed(s, real)) {
		session_errorf(s, "%s failed to load, so it is not written over: "
		    "save under another name, or fix or move that file first", path);
		return CMD_ERROR;
	}
	if (is_starter(s, real)) {
		session_errorf(s, "%s is a starter design of the installation: "
		    "save under a name of your own ('save my-trainer')", path);
		return CMD_ERROR;
	}
	if (!recovered_may_return(s, real) ||
	    (!replace && !may_write_over(s, d, path)))
		return CMD_ERROR;
	if (!design_save(path, d, replace ? FILEIO_REPLACE : 0, err,
	    sizeof err)) {
		session_errorf(s, "%s (the design is still here; 'save PATH' "
		    "tries elsewhere)", err);
		return CMD_ERROR;
	}
	/* Saved, the copy kept when the game stopped has done its work. */
	kept = session_recovered_from(s)[0] != '\0' &&
	    recovery_drop(session_recovered_from(s), err, sizeof err);
	canonical(path, real, sizeof real);
	session_design_saved(s, real);
	session_printf(s, "Saved %s to %s.%s", d->name, path, kept ?
	    " The copy kept when the game stopped is dropped." : "");
	return CMD_OK;
}

enum cmd_status cmd_design(struct session *s, const struct cmd_call *c)
{
	static const char *const keys[] = { "type", "name", "x_m", "y_m", "z_m",
		"mass_kg" };
	static const char *const labels[] = { "type", "name", "x", "y", "z",
		"mass" };
	static const enum qty q[] = { Q_TEXT, Q_TEXT, Q_LENGTH, Q_LENGTH,
		Q_LENGTH, Q_MASS };
	const struct design *d = open_or_say(s);
	struct report *r;
	char title[DESIGN_NAME_SIZE + 32];

	(void)c;
	if (d == NULL)
		return CMD_ERROR;
	snprintf(title, sizeof title, "%s:", d->name);
	r = report_begin(s, title);
	report_string(r, "name", "name", d->name);
	if (d->description[0] != '\0')
		report_string(r, "description", "description", d->description);
	report_string(r, "file", "file", session_design_path(s)[0] ?
	    session_design_path(s) : "not saved yet");
	report_bool(r, "changed", "changed since opened or saved",
	    session_design_dirty(s));
	report_table(r, "parts", "Parts (positions of the datum: x aft, y right, "
	    "z up)", "id", "id", 6, keys, labels, q);
	for (int i = 0; i < d->n_parts; i++) {
		const struct design_part *p = &d->parts[i];
		report_row_text(r, p->id, (const char *const[]){
		    design_part_type_name(p->type), p->name, NULL, NULL, NULL,
		    NULL }, (const double[]){ 0, 0, p->x_m, p->y_m, p->z_m,
		    p->mass_kg });
	}
	return report_end(r);
}

/* --- inertia ---------------------------------------------------------------- */

/* The inertias in use and the parts' estimate beside them. */
static enum cmd_status say_inertia(struct session *s, const struct design *d)
{
	static const char *const keys[] = { "ixx_kgm2", "iyy_kgm2", "izz_kgm2",
		"ixz_kgm2" };
	static const char *const labels[] = { "roll, I_xx", "pitch, I_yy",
		"yaw, I_zz", "product, I_xz" };
	struct airplane_def a;
	struct mass_props est;
	struct report *r;
	char title[DESIGN_NAME_SIZE + 96], err[512], key[32], label[64];
	const double *stated = &d->inertia.ixx_kgm2;
	double parts[4];

	if (!design_to_airplane(d, &a, NULL, err, sizeof err)) {
		session_errorf(s, "no inertia yet: %s", err);
		return CMD_ERROR;
	}
	a.inertia.stated = false;
	if (mass_properties(&a, &est) != PHYS_OK) {
		session_errorf(s, "no inertia yet: the parts have no mass");
		return CMD_ERROR;
	}
	parts[0] = est.ixx_kgm2;
	parts[1] = est.iyy_kgm2;
	parts[2] = est.izz_kgm2;
	parts[3] = est.ixz_kgm2;
	snprintf(title, sizeof title, "Inertia of %s, about its centre of mass "
	    "(x forward, z down):", d->name);
	r = report_begin(s, title);
	report_bool(r, "stated", "stated by the design", d->inertia.stated);
	for (int k = 0; k < 4; k++)
		report_value(r, keys[k], labels[k], d->inertia.stated ? stated[k] :
		    parts[k], Q_INERTIA);
	for (int k = 0; k < 4; k++) {
		snprintf(key, sizeof key, "parts_%s", keys[k]);
		snprintf(label, sizeof label, "%s from the parts", labels[k]);
		report_value(r, key, label, parts[k], Q_INERTIA);
	}
	report_note(r, "how", d->inertia.stated ? "the stated ones fly; "
	    "'inertia estimate' goes back to the parts'" : "the parts' estimate "
	    "flies; 'inertia IXX IYY IZZ [IXZ]' states measured ones");
	return report_end(r);
}

enum cmd_status cmd_inertia(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	static const char *const names[] = { "IXX", "IYY", "IZZ", "IXZ" };
	static struct design d;
	char what[DESIGN_NAME_SIZE + 200], err[512];
	double v[4] = { 0.0, 0.0, 0.0, 0.0 };

	if (open == NULL)
		return CMD_ERROR;
	if (c->argc == 1)
		return say_inertia(s, open);
	d = *open;
	if (c->argc == 2 && strcmp(c->argv[1], "estimate") == 0) {
		if (!d.inertia.stated) {
			session_printf(s, "The inertia is already the parts' estimate.");
			return CMD_OK;
		}
		memset(&d.inertia, 0, sizeof d.inertia);
		return change(s, &d, "The inertia is the parts' estimate again.");
	}
	if (c->argc < 4) {
		session_errorf(s, "usage: inertia [IXX IYY IZZ [IXZ]|estimate] "
		    "(kg m2, about the centre of mass)");
		return CMD_ERROR;
	}
	for (int k = 0; k + 1 < c->argc; k++)
		if (!cmd_arg_number(s, c->argv[k + 1], names[k], k < 3 ? 0.0 :
		    -DESIGN_INERTIA_MAX_KGM2, DESIGN_INERTIA_MAX_KGM2, "kg m2", &v[k]))
			return CMD_ERROR;
	d.inertia = (struct design_inertia){ true, v[0], v[1], v[2], v[3] };
	if (!design_inertia_check(&d.inertia, err, sizeof err)) {
		session_errorf(s, "%s", err);
		return CMD_ERROR;
	}
	snprintf(what, sizeof what, "Stated inertia: I_xx %g, I_yy %g, I_zz %g, "
	    "I_xz %g kg m2, in place of the parts' estimate.", v[0], v[1], v[2],
	    v[3]);
	return change(s, &d, what);
}

/* --- operations ------------------------------------------------------------ */

/* How d is flown for its figures, each its own or the game's default. */
static enum cmd_status say_operations(struct session *s,
    const struct design *d)
{
	struct perf_conditions c;
	struct report *r;
	char title[DESIGN_NAME_SIZE + 64], key[48], label[96];
	double v[DESIGN_OP_COUNT];
	const enum qty q[DESIGN_OP_COUNT] = {
		[DESIGN_OP_CRUISE_ALTITUDE] = Q_ALTITUDE,
		[DESIGN_OP_TAKEOFF_FLAPS] = Q_ANGLE,
		[DESIGN_OP_LANDING_FLAPS] = Q_ANGLE,
		[DESIGN_OP_VMO] = Q_SPEED, [DESIGN_OP_VFE] = Q_SPEED,
		[DESIGN_OP_SURFACE] = Q_NUMBER, [DESIGN_OP_MAX_MASS] = Q_MASS };

	design_conditions(d, &c);
	v[DESIGN_OP_CRUISE_ALTITUDE] = c.cruise_altitude_m;
	v[DESIGN_OP_TAKEOFF_FLAPS] = lift_flap_deflection_rad(
	    design_flap_kind(d), c.takeoff_flap_setting);
	v[DESIGN_OP_LANDING_FLAPS] = lift_flap_deflection_rad(
	    design_flap_kind(d), c.landing_flap_setting);
	v[DESIGN_OP_VMO] = c.vmo_eas_mps;
	v[DESIGN_OP_VFE] = c.vfe_eas_mps;
	v[DESIGN_OP_SURFACE] = c.rough_surface ? DESIGN_SURFACE_ROUGH :
	    DESIGN_SURFACE_CLEAN;
	v[DESIGN_OP_MAX_MASS] = d->operations.value[DESIGN_OP_MAX_MASS];
	snprintf(title, sizeof title, "How %s is flown for its figures:", d->name);
	r = report_begin(s, title);
	for (int k = 0; k < DESIGN_OP_COUNT; k++) {
		const struct design_operation_info *o =
		    design_operation_info((enum design_operation)k);
		/* The key in SI for --json: degrees become radians. */
		snprintf(key, sizeof key, "%s", o->key);
		if (q[k] == Q_ANGLE)
			snprintf(key + strlen(key) - 3, sizeof key - strlen(key) + 3,
			    "rad");
		snprintf(label, sizeof label, "%s%s", o->label,
		    d->operations.stated[k] ? "" : " (the game's default)");
		if ((k == DESIGN_OP_VMO || k == DESIGN_OP_VFE) &&
		    !d->operations.stated[k])
			report_none(r, key, o->label, "none stated");
		else if (k == DESIGN_OP_MAX_MASS && !d->operations.stated[k])
			report_none(r, key, o->label, "none stated: the figures are at "
			    "the parts' mass");
		else if (o->words != NULL)
			report_string(r, key, label, o->words[(int)v[k]]);
		else
			report_value(r, key, label, v[k], q[k]);
		if (k == DESIGN_OP_LANDING_FLAPS) {
			enum flap_kind f = design_flap_kind(d);
			snprintf(label, sizeof label, "flaps' travel (%s flaps)",
			    design_flap_words(f));
			if (f == FLAP_NONE)
				report_none(r, "flap_travel_rad", "flaps' travel",
				    "none: the wing has no flaps");
			else
				report_value(r, "flap_travel_rad", label,
				    lift_flap_full_rad(f), Q_ANGLE);
		}
	}
	report_note(r, "how", "'operations KEY VALUE' states one, "
	    "'operations KEY default' gives it back to the game");
	return report_end(r);
}

enum cmd_status cmd_operations(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	const struct design_operation_info *o;
	enum design_operation op;
	static struct design d;
	char what[256];
	double v;

	if (open == NULL)
		return CMD_ERROR;
	if (c->argc == 1)
		return say_operations(s, open);
	op = design_operation_find(c->argv[1]);
	if (op == DESIGN_OP_COUNT || c->argc != 3) {
		session_errorf(s, "usage: operations [KEY VALUE|KEY default], KEY "
		    "one of cruise_altitude_m, takeoff_flaps_deg, "
		    "landing_flaps_deg, vmo_m_s, vfe_m_s, surface (clean or rough), "
		    "max_takeoff_mass_kg");
		return CMD_ERROR;
	}
	o = design_operation_info(op);
	d = *open;
	if (strcmp(c->argv[2], "default") == 0) {
		d.operations.stated[op] = false;
		d.operations.value[op] = 0.0;
		snprintf(what, sizeof what, "The %s: the game's default again.",
		    o->label);
		return change(s, &d, what);
	}
	if (o->words != NULL) {
		int w = design_operation_word(o, c->argv[2]);
		if (w < 0) {
			session_errorf(s, "the %s is %s or %s (or default), not '%s'",
			    o->label, o->words[0], o->words[1], c->argv[2]);
			return CMD_ERROR;
		}
		d.operations.stated[op] = true;
		d.operations.value[op] = w;
		snprintf(what, sizeof what, "The design's %s: %s.", o->label,
		    o->words[w]);
		return change(s, &d, what);
	}
	if (!cmd_arg_number(s, c->argv[2], o->key, o->min, o->max, o->unit, &v))
		return CMD_ERROR;
	d.operations.stated[op] = true;
	d.operations.value[op] = v;
	snprintf(what, sizeof what, "The design's %s: %g %s.", o->label, v,
	    o->unit);
	return change(s, &d, what);
}

/* --- add, remove, move, rotate --------------------------------------------- */

enum cmd_status cmd_add(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	const char *why;
	const struct catalog *cat;
	const struct catalog_entry *e;
	static struct design d;
	char err[1024], what[1200];
	int before;

	if (open == NULL)
		return CMD_ERROR;
	if ((cat = session_catalog(s, &why)) == NULL) {
		session_errorf(s, "no parts catalog: %s", why);
		return CMD_ERROR;
	}
	if ((e = catalog_find(cat, c->argv[1])) == NULL) {
		session_errorf(s, "no catalog part '%s'; 'parts' lists them",
		    c->argv[1]);
		return CMD_ERROR;
	}
	d = *open;
	before = d.n_parts;
	if (!catalog_add_to_design(e, &d, err, sizeof err)) {
		session_errorf(s, "%s", err);
		return CMD_ERROR;
	}
	snprintf(what, sizeof what, "Added %s as", e->name);
	for (int i = before; i < d.n_parts; i++)
		snprintf(what + strlen(what), sizeof what - strlen(what), "%s '%s'",
		    i > before ? " and" : "", d.parts[i].id);
	snprintf(what + strlen(what), sizeof what - strlen(what), ".");
	return change(s, &d, what);
}

enum cmd_status cmd_remove(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	static struct design d;
	char what[DESIGN_NAME_SIZE + 64];
	int i;

	if (open == NULL || (i = part_or_say(s, open, c->argv[1])) < 0)
		return CMD_ERROR;
	d = *open;
	snprintf(what, sizeof what, "Removed '%s' (%s).", d.parts[i].id,
	    d.parts[i].name);
	memmove(&d.parts[i], &d.parts[i + 1],
	    (size_t)(d.n_parts - i - 1) * sizeof d.parts[0]);
	d.n_parts--;
	return change(s, &d, what);
}

enum cmd_status cmd_move(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	static struct design d;
	double delta[3] = { 0.0, 0.0, 0.0 };
	static const char *const names[] = { "DX_M", "DY_M", "DZ_M" };
	char what[DESIGN_ID_SIZE + 256];
	struct design_part *p;
	int i;

	if (open == NULL || (i = part_or_say(s, open, c->argv[1])) < 0)
		return CMD_ERROR;
	for (int k = 0; k < 3 && k + 2 < c->argc; k++)
		if (!cmd_arg_number(s, c->argv[k + 2], names[k], -100.0, 100.0, "m",
		    &delta[k]))
			return CMD_ERROR;
	d = *open;
	p = &d.parts[i];
	p->x_m += delta[0];
	p->y_m += delta[1];
	p->z_m += delta[2];
	{
		char x[64], y[64], z[64];
		report_format_in(s, p->x_m, Q_LENGTH, x, sizeof x);
		report_format_in(s, p->y_m, Q_LENGTH, y, sizeof y);
		report_format_in(s, p->z_m, Q_LENGTH, z, sizeof z);
		snprintf(what, sizeof what, "Moved '%s' to x %s, y %s, z %s.", p->id,
		    x, y, z);
	}
	return change(s, &d, what);
}

enum cmd_status cmd_rotate(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	const struct design_param *rot;
	static struct design d;
	char what[DESIGN_ID_SIZE + 96];
	double delta;
	int i;

	if (open == NULL || (i = part_or_say(s, open, c->argv[1])) < 0)
		return CMD_ERROR;
	rot = design_param_find("rotation_deg", PARAM_PART, open->parts[i].type,
	    open->parts[i].engine_kind);
	if (rot == NULL) {
		session_errorf(s, "'%s' is a %s, which does not rotate (wings, "
		    "tails, canards and engines do)", open->parts[i].id,
		    design_part_type_name(open->parts[i].type));
		return CMD_ERROR;
	}
	if (!cmd_arg_number(s, c->argv[2], "DEGREES", -30.0, 30.0, "deg", &delta))
		return CMD_ERROR;
	d = *open;
	d.parts[i].rotation_deg += delta;
	snprintf(what, sizeof what, "Rotated '%s' to %.3g degrees, nose up.",
	    d.parts[i].id, d.parts[i].rotation_deg);
	return change(s, &d, what);
}

/* --- set and show ------------------------------------------------------------ */

/* Words that are not numbers of the table but can be set. */
static const char *const word_keys[] = { "naca", "flap", "name",
	"nose_shape", "tail_shape", "fixed_pitch", "retractable" };

/* The table's row for key (or key without its unit: "span" for "span_m")
 * on this part, in either scope. */
static const struct design_param *param_for(const struct design_part *p,
    const char *key)
{
	size_t n, len = strlen(key);
	const struct design_param *t = design_params(&n), *found = NULL;
	int matches = 0;

	for (size_t i = 0; i < n; i++) {
		if (!design_param_applies(&t[i], p))
			continue;
		if (strcmp(t[i].key, key) == 0)
			return &t[i];
		if (strncmp(t[i].key, key, len) == 0 && t[i].key[len] == '_' &&
		    strchr(t[i].key + len + 1, '_') == NULL) {
			found = &t[i];
			matches++;
		}
	}
	return matches == 1 ? found : NULL;
}

static bool word_key(const char *key)
{
	for (size_t i = 0; i < sizeof word_keys / sizeof word_keys[0]; i++)
		if (strcmp(word_keys[i], key) == 0)
			return true;
	return false;
}

static void say_unknown_param(struct session *s, const struct design_part *p,
    const char *key)
{
	size_t n, k = 0;
	const struct design_param *t = design_params(&n);
	const char *keys[64], *near;

	for (size_t i = 0; i < n && k < 56; i++)
		if (design_param_applies(&t[i], p))
			keys[k++] = t[i].key;
	for (size_t i = 0; i < sizeof word_keys / sizeof word_keys[0]; i++)
		keys[k++] = word_keys[i];
	/* A propeller's parameter of the other pitch: say which. */
	if (p->type == PART_ENGINE && p->engine_kind != PROP_JET) {
		struct design_part other = *p;
		other.fixed_pitch = !p->fixed_pitch;
		for (size_t i = 0; i < n; i++)
			if (strcmp(t[i].key, key) == 0 &&
			    design_param_applies(&t[i], &other)) {
				session_errorf(s, "'%s' is a %s propeller's, and %s's is "
				    "%s ('set %s fixed_pitch %s' changes it)", key,
				    other.fixed_pitch ? "fixed-pitch" : "constant-speed",
				    p->id, p->fixed_pitch ? "fixed-pitch" :
				    "constant-speed", p->id,
				    other.fixed_pitch ? "true" : "false");
				return;
			}
	}
	near = names_nearest(key, keys, k, 3);
	session_errorf(s, "%s %s has no '%s'%s%s%s ('show %s' lists what it "
	    "has)", strchr("aeiou", design_part_type_name(p->type)[0]) ? "an" :
	    "a", design_part_type_name(p->type), key, near ? "; did you mean '" :
	    "", near ? near : "", near ? "'?" : "", p->id);
}

/* The panels a set or show is about: --panel N (from 1) or all. */
static bool panel_range(struct session *s, const struct cmd_call *c,
    const struct design_part *p, int *first, int *last)
{
	const char *panel = cmd_text(c, "panel");
	int n = p->n_panels[SIDE_RIGHT];
	char *end;
	long k;

	if ((panel == NULL && n == 1) || (panel != NULL &&
	    strcmp(panel, "all") == 0)) {
		*first = 0;
		*last = n - 1;
		return true;
	}
	if (panel == NULL) {
		session_errorf(s, "'%s' has %d panels: say which with --panel 1 to "
		    "%d (from the root out), or --panel all", p->id, n, n);
		return false;
	}
	errno = 0;
	k = strtol(panel, &end, 10);
	if (*end != '\0' || k < 1 || k > n) {
		session_errorf(s, "--panel must be 1 to %d (from the root out) or "
		    "all, got '%s'", n, panel);
		return false;
	}
	*first = *last = (int)k - 1;
	return true;
}

/* The sides a set is about: --side left|right, or both. */
static bool side_range(struct session *s, const struct cmd_call *c,
    const struct design_part *p, int *first, int *last)
{
	const char *side = cmd_text(c, "side");

	*first = p->type == PART_VTAIL ? SIDE_RIGHT : SIDE_LEFT;
	*last = SIDE_RIGHT;
	if (side == NULL || strcmp(side, "both") == 0)
		return true;
	if (p->type == PART_VTAIL || (strcmp(side, "left") != 0 &&
	    strcmp(side, "right") != 0)) {
		session_errorf(s, "--side must be left, right or both%s",
		    p->type == PART_VTAIL ? " (and a fin has one side)" : "");
		return false;
	}
	*first = *last = strcmp(side, "left") == 0 ? SIDE_LEFT : SIDE_RIGHT;
	return true;
}

static int index_of(const char *const *names, int n, const char *name)
{
	for (int i = 0; i < n; i++)
		if (strcmp(names[i], name) == 0)
			return i;
	return -1;
}

static bool set_word(struct session *s, struct design_part *p,
    const char *key, const char *value, int p0, int p1, int s0, int s1)
{
	int k;

	if (strcmp(key, "name") == 0) {
		if (!cmd_arg_name(s, value, "a name"))
			return false;
		snprintf(p->name, sizeof p->name, "%s", value);
		return true;
	}
	if (strcmp(key, "fixed_pitch") == 0 || strcmp(key, "retractable") == 0) {
		bool on = strcmp(value, "yes") == 0 || strcmp(value, "true") == 0;
		if (!on && strcmp(value, "no") != 0 && strcmp(value, "false") != 0) {
			session_errorf(s, "%s must be yes or no, got '%s'", key, value);
			return false;
		}
		if (strcmp(key, "fixed_pitch") == 0 && p->type == PART_ENGINE)
			p->fixed_pitch = on;
		else if (strcmp(key, "retractable") == 0 && p->type == PART_GEAR)
			p->retractable = on;
		else {
			session_errorf(s, "a %s has no %s",
			    design_part_type_name(p->type), key);
			return false;
		}
		return true;
	}
	if (strcmp(key, "nose_shape") == 0 || strcmp(key, "tail_shape") == 0) {
		if (p->type != PART_FUSELAGE ||
		    (k = index_of(design_end_shape_names(), 2, value)) < 0) {
			session_errorf(s, "%s must be cone or ogive, on a fuselage", key);
			return false;
		}
		*(key[0] == 'n' ? &p->nose_shape : &p->tail_shape) =
		    (enum drag_end_shape)k;
		return true;
	}
	if (!(PART_SURFACES & PART_BIT(p->type))) {
		session_errorf(s, "a %s has no %s: only wings, tails and canards do",
		    design_part_type_name(p->type), key);
		return false;
	}
	k = index_of(design_flap_names(), FLAP_KIND_COUNT, value);
	if (strcmp(key, "flap") == 0 && (p->type == PART_VTAIL || k < 0)) {
		session_errorf(s, "flap must be none, plain, split, slotted or "
		    "fowler%s", p->type == PART_VTAIL ? " (and a fin has none)" : "");
		return false;
	}
	if (strcmp(key, "naca") == 0) {
		struct naca_section sec;
		const char *code = strncmp(value, "naca", 4) == 0 ||
		    strncmp(value, "NACA", 4) == 0 ? value + 4 : value;
		if (strlen(code) >= DESIGN_NACA_SIZE ||
		    airfoil_parse_naca(code, &sec) != PHYS_OK) {
			session_errorf(s, "'%s' is not a NACA 4- or 5-digit section this "
			    "model has (2412, 0012, 4415, 23015...)", value);
			return false;
		}
	}
	for (int side = s0; side <= s1; side++)
		for (int i = p0; i <= p1; i++) {
			struct design_panel *pn = &p->panels[side][i];
			if (strcmp(key, "flap") == 0)
				pn->flap = (enum flap_kind)k;
			else
				snprintf(pn->naca, sizeof pn->naca, "%s",
				    strncmp(value, "naca", 4) == 0 ||
				    strncmp(value, "NACA", 4) == 0 ? value + 4 : value);
		}
	return true;
}


/* `set ... --panel all --together`: every panel of sides s0 to s1 moved
 * as one, their differences kept (the spans or chords scaled, the rest
 * shifted), to v; what it did in words into what. */
static bool set_together(struct session *s, struct design_part *p,
    const struct design_param *row, int s0, int s1, double v, char *what,
    size_t size)
{
	int n = p->n_panels[SIDE_RIGHT], bad;
	bool span = strcmp(row->key, "span_m") == 0;
	bool scale = span || strcmp(row->key, "root_chord_m") == 0;
	double was, area = design_part_planform_area(p), by, to;
	char typed[64], other[64], mass[64], how[96];

	if (row->scope != PARAM_PANEL || n < 2) {
		session_errorf(s, "--together moves a surface's panels as one: "
		    "'%s' has %s", p->id, row->scope != PARAM_PANEL ? "no panels "
		    "in this" : "one panel");
		return false;
	}
	was = design_panels_together_value(p, row);
	by = scale ? v / was : v - was;
	if (!design_set_panels_together(p, row, s0, s1, v, &bad, &to)) {
		if (bad >= 0)
			session_errorf(s, "panel %d's %s would be %.4g %s, outside %g "
			    "to %g: nothing was set", bad + 1, row->label, to,
			    row->unit, row->min, row->max);
		return false;
	}
	report_typed(s, v, row->unit, typed, sizeof typed, other, sizeof other);
	if (scale)
		snprintf(how, sizeof how, "each panel's %s times %.4g", row->label,
		    by);
	else
		snprintf(how, sizeof how, "each panel's %s %+.4g %s", row->label, by,
		    row->unit);
	snprintf(what, size, "Set the %s of '%s', all %d panels together, to "
	    "%s%s%s%s (it was %.4g%s%s): %s, as one change", row->label, p->id,
	    n, span ? "a total of " : "", typed, other[0] ? " " : "", other, was,
	    row->unit[0] ? " " : "", row->unit, how);
	if (design_part_planform_area(p) != area) {
		report_format_in(s, p->mass_kg, Q_MASS, mass, sizeof mass);
		snprintf(what + strlen(what), size - strlen(what), "; its mass "
		    "follows its area, now %s.", mass);
	} else {
		snprintf(what + strlen(what), size - strlen(what), ".");
	}
	return true;
}

enum cmd_status cmd_set(struct session *s, const struct cmd_call *c)
{
	const struct design *open = open_or_say(s);
	static struct design d;
	const struct design_param *row;
	struct design_part *p;
	const char *key = c->argv[2], *value = c->argv[3];
	char what[DESIGN_ID_SIZE + 512], was[64] = "", typed[128], mass[64];
	char other[64 + 2];
	int i, p0 = 0, p1 = 0, s0 = 0, s1 = 0;
	double v;

	if (open == NULL || (i = part_or_say(s, open, c->argv[1])) < 0)
		return CMD_ERROR;
	d = *open;
	p = &d.parts[i];
	row = param_for(p, key);
	if (row == NULL && !word_key(key)) {
		say_unknown_param(s, p, key);
		return CMD_ERROR;
	}
	/* Only what belongs to panels asks which panel and side. */
	if ((PART_SURFACES & PART_BIT(p->type)) &&
	    ((row != NULL && row->scope == PARAM_PANEL) ||
	    strcmp(key, "naca") == 0 || strcmp(key, "flap") == 0) &&
	    (!panel_range(s, c, p, &p0, &p1) || !side_range(s, c, p, &s0, &s1)))
		return CMD_ERROR;
	if (cmd_given(c, "side") && s0 == s1)
		p->asymmetric = true;
	if (row == NULL) {
		if (!set_word(s, p, key, value, p0, p1, s0, s1))
			return CMD_ERROR;
		snprintf(what, sizeof what, "Set %s of '%s' to %s.", key, p->id,
		    value);
		return change(s, &d, what);
	}
	if (!cmd_arg_number(s, value, row->key, row->min, row->max, row->unit,
	    &v))
		return CMD_ERROR;
	if (cmd_given(c, "together")) {
		if (p0 != 0 || p1 != p->n_panels[SIDE_RIGHT] - 1) {
			session_errorf(s, "--together goes with --panel all");
			return CMD_ERROR;
		}
		if (!set_together(s, p, row, s0, s1, v, what, sizeof what))
			return CMD_ERROR;
		return change(s, &d, what);
	}
	report_typed(s, v, row->unit, typed, sizeof typed, other, sizeof other);
	if (other[0] != '\0')
		strcat(other, "; ");
	if (row->scope == PARAM_PART) {
		snprintf(was, sizeof was, "%.4g", design_param_get(row, p));
		*design_param_ref(row, p) = v;
	} else {
		snprintf(was, sizeof was, "%.4g", design_param_get(row,
		    &p->panels[s1][p0]));
		if (design_set_panels(p, row, s0, s1, p0, p1, v)) {
			/* A mission's budget counts the player's changes, not what
			 * the game changes by itself: said where one counts. */
			const struct mission *m = session_mission(s);
			report_format_in(s, p->mass_kg, Q_MASS, mass, sizeof mass);
			snprintf(what, sizeof what, "Set the %s of '%s' to %s (%sit "
			    "was %s); its mass follows its area, now %s%s.",
			    row->label, p->id, typed, other, was, mass, m != NULL &&
			    m->budget_changes >= 0 ? ", which the mission's budget does "
			    "not count as a change" : "");
			return change(s, &d, what);
		}
	}
	snprintf(what, sizeof what, "Set the %s of '%s' to %s (%sit was %s).",
	    row->label, p->id, typed, other, was);
	return change(s, &d, what);
}


/* A parameter's value as the design holds it (its key's unit, "2.5 m"),
 * in the player's units beside it where they differ ("2.5 m (8.2 ft)"),
 * then its range. */
static void shown_param(struct session *s, const struct design_param *q,
    double value, char *buf, size_t size)
{
	char pair[96], four[32];

	/* Four figures, as the design's values have always been shown. */
	snprintf(four, sizeof four, "%.4g", value);
	report_typed_pair(s, strtod(four, NULL), q->unit, false, pair,
	    sizeof pair);
	snprintf(buf, size, "%s (%g to %g)", pair, q->min, q->max);
}

enum cmd_status cmd_show(struct session *s, const struct cmd_call *c)
{
	const struct design *d = open_or_say(s);
	const struct design_part *p;
	size_t n;
	const struct design_param *t = design_params(&n);
	const char *only = c->argc > 2 ? c->argv[2] : NULL;
	const struct design_param *row = NULL;
	struct report *r;
	char title[DESIGN_NAME_SIZE + 64], v[128], label[96];
	int i;

	if (d == NULL || (i = part_or_say(s, d, c->argv[1])) < 0)
		return CMD_ERROR;
	p = &d->parts[i];
	if (only != NULL && (row = param_for(p, only)) == NULL &&
	    !word_key(only)) {
		say_unknown_param(s, p, only);
		return CMD_ERROR;
	}
	snprintf(title, sizeof title, "'%s', %s (%s):", p->id, p->name,
	    design_part_type_name(p->type));
	r = report_begin(s, title);
	report_json(r, "part", design_part_to_json(p));
	for (size_t k = 0; k < n; k++) {
		const struct design_param *q = &t[k];
		if (!design_param_applies(q, p) || (only && q != row))
			continue;
		if (q->scope == PARAM_PART) {
			shown_param(s, q, design_param_get(q, p), v, sizeof v);
			snprintf(label, sizeof label, "%s (%s)", q->label, q->key);
			report_note(r, label, v);
		} else {
			for (int side = 0; side < 2; side++)
				for (int j = 0; j < p->n_panels[side]; j++) {
					if (!p->asymmetric && side == SIDE_LEFT &&
					    p->type != PART_VTAIL)
						continue;
					shown_param(s, q, design_param_get(q,
					    &p->panels[side][j]), v, sizeof v);
					snprintf(label, sizeof label, "%spanel %d %s (%s)",
					    p->asymmetric ? (side ? "right " : "left ") : "",
					    j + 1, q->label, q->key);
					report_note(r, label, v);
				}
		}
		if (only != NULL)
			report_note(r, "what it is", q->help);
	}
	if (PART_SURFACES & PART_BIT(p->type) && (only == NULL ||
	    strcmp(only, "naca") == 0 || strcmp(only, "flap") == 0))
		for (int j = 0; j < p->n_panels[SIDE_RIGHT]; j++) {
			const struct design_panel *pn = &p->panels[SIDE_RIGHT][j];
			snprintf(label, sizeof label, "panel %d section (naca)", j + 1);
			snprintf(v, sizeof v, "NACA %s, %s flap", pn->naca,
			    pn->flap == FLAP_NONE ? "no" : design_flap_name(pn->flap));
			report_note(r, label, v);
		}
	return report_end(r);
}

/* --- undo and redo ------------------------------------------------------------ */

static enum cmd_status undo_or_redo(struct session *s, bool redo)
{
	static struct design before;
	bool reopens = !redo && session_undo_reopens(s);
	int redo_before;

	if (open_or_say(s) == NULL)
		return CMD_ERROR;
	before = *session_design(s);
	redo_before = session_undo_depth(s, true);
	if (!(redo ? session_redo(s) : session_undo(s))) {
		session_errorf(s, "nothing to %s", redo ? "redo" : "undo");
		return CMD_ERROR;
	}
	if (reopens)
		session_printf(s, "Reopened %s as it was before it was replaced, "
		    "with its changes not saved (%s); 'redo' goes back.",
		    session_design(s)->name, session_design_path(s)[0] ?
		    session_design_path(s) : "not saved yet");
	else if (redo && redo_before == 0)
		session_printf(s, "Back to %s, which had replaced it.",
		    session_design(s)->name);
	else
		session_printf(s, "%s; %d more step%s to undo, %d to redo.", redo ?
		    "Redone" : "Undone", session_undo_depth(s, false),
		    session_undo_depth(s, false) == 1 ? "" : "s",
		    session_undo_depth(s, true));
	say_breaches(s, &before, session_design(s));
	say_key_figures(s, session_design(s));
	return CMD_OK;
}

enum cmd_status cmd_undo(struct session *s, const struct cmd_call *c)
{
	(void)c;
	return undo_or_redo(s, false);
}

enum cmd_status cmd_redo(struct session *s, const struct cmd_call *c)
{
	(void)c;
	return undo_or_redo(s, true);
}
