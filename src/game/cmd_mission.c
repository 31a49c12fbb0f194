/*
 * The mission commands, one command with verbs so both faces have them:
 * list, start, briefing, requirements (with their live state), hint,
 * submit, retry; and for teachers check (each mission's start design fails
 * and its reference solution passes) and grade (a student's design,
 * requirement by requirement). Missions come from the install's missions
 * folder, lab-wide folders in $XDG_DATA_DIRS and $XDG_DATA_HOME/rbt/missions.
 */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "../mission/figures.h"
#include "../mission/progress.h"
#include "../mission/require.h"
#include "../model/design_file.h"
#include "../model/msg.h"
#include "../model/names.h"
#include "../model/userdir.h"
#include "../model/xalloc.h"
#include "commands.h"
#include "flightrun.h"
#include "report.h"

#define FOLDERS_MAX 12
#define MISSIONS_MAX 256   /* shipped, a lab's and the player's own */

/* Whether dirs[n] is a folder not already among dirs[0..n-1]: an
 * installation's own missions folder is often in XDG_DATA_DIRS too
 * (/usr/local/share/rbt/missions), and must not be read twice. */
static bool new_folder(char dirs[][4096], int n)
{
	struct stat st, other;

	if (stat(dirs[n], &st) != 0 || !S_ISDIR(st.st_mode))
		return false;
	for (int i = 0; i < n; i++)
		if (stat(dirs[i], &other) == 0 && other.st_dev == st.st_dev &&
		    other.st_ino == st.st_ino)
			return false;
	return true;
}

/* The folders missions are read from, in order, each once. */
static int mission_folders(struct session *s, char dirs[][4096])
{
	const char *xdg = getenv("XDG_DATA_DIRS");
	int n = 0;

	snprintf(dirs[n], 4096, "%s/missions", session_data_dir(s));
	if (new_folder(dirs, n))
		n++;
	else {
		/* The source tree keeps missions/ beside data/. */
		snprintf(dirs[n], 4096, "%s/../missions", session_data_dir(s));
		if (new_folder(dirs, n))
			n++;
	}
	if (xdg == NULL || xdg[0] == '\0')
		xdg = "/usr/local/share:/usr/share";
	for (const char *p = xdg; *p != '\0' && n < FOLDERS_MAX - 1;) {
		const char *end = strchr(p, ':');
		size_t len = end ? (size_t)(end - p) : strlen(p);
		if (len > 0 && p[0] == '/') {
			snprintf(dirs[n], 4096, "%.*s/rbt/missions", (int)len, p);
			if (new_folder(dirs, n))
				n++;
		}
		p += len + (end != NULL);
	}
	if (userdir_path("missions", dirs[n], 4096) && new_folder(dirs, n))
		n++;
	return n;
}

/* Every mission file's path, sorted within each folder (free each). */
static int mission_files(struct session *s, char **paths)
{
	static char dirs[FOLDERS_MAX][4096];
	int n = 0, folders = mission_folders(s, dirs);

	for (int f = 0; f < folders; f++) {
		int got = fileio_json_files(dirs[f], paths + n, MISSIONS_MAX - n);
		if (got > 0)
			n += got;
	}
	return n;
}

static void free_paths(char **paths, int n)
{
	for (int i = 0; i < n; i++)
		free(paths[i]);
}

/* Whether each step that waits for "command NAME" names a command of the
 * table in full: the step comes when the command's event carries that
 * name, so a typo or a prefix would hold the script there for ever. The
 * loader (src/mission) cannot see the table; this is its check, made
 * wherever the game loads a mission. */
static bool steps_name_commands(const char *path, const struct mission *m,
    char *err, size_t size)
{
	size_t n;
	const struct cmd_entry *t = cmd_table(&n);
	const char *names[128], *near;

	for (size_t k = 0; k < n && k < 128; k++)
		names[k] = t[k].name;
	for (int i = 0; i < m->n_steps; i++) {
		const char *name = m->steps[i].until + 8;
		const struct cmd_entry *e;
		if (strncmp(m->steps[i].until, "command ", 8) != 0)
			continue;
		e = cmd_find(name, NULL, 0);
		if (e != NULL && strcmp(e->name, name) == 0)
			continue;
		near = e != NULL ? e->name : names_nearest(name, names,
		    n < 128 ? n : 128, 2);
		snprintf(err, size, "%s: steps[%d].until: '%s' is not a "
		    "command%s%s%s", path, i, name, near ? "; did you mean '" :
		    " ('help' lists them)", near ? near : "", near ? "'?" : "");
		return false;
	}
	return true;
}

/* A mission file loaded, opened as origin says (fileio.h), with the
 * checks only the game can make. */
static bool load_mission(struct session *s, const char *path,
    enum fileio_origin origin, struct mission *m, char *err, size_t size)
{
	return mission_load_from(path, origin, session_data_dir(s), m, err,
	    size) && steps_name_commands(path, m, err, size);
}

/* Runs the mission's prepare commands on its start design, in a session of
 * its own that writes nothing: the flawed design the player meets. */
/* The last error a session of a mission's own steps said: the game's
 * reason a step failed ("a wing has no 'spam_m'; did you mean ..."). */
struct step_errors {
	char last[600];
};

static void keep_error(void *user, enum session_line kind, const char *line)
{
	struct step_errors *e = user;

	if (kind == SESSION_LINE_ERROR)
		snprintf(e->last, sizeof e->last, "%s", line);
}

/* A session to run a mission's steps in, on its start, saying nothing but
 * keeping the last error in e. */
static struct session *steps_session(struct session *s,
    const struct design *start, struct step_errors *e)
{
	struct session *t = session_create(session_data_dir(s));

	e->last[0] = '\0';
	session_set_read_only(t, true);
	session_set_edits_only(t, true);
	session_set_verbosity(t, 0);
	session_open_design(t, start, "");
	session_set_output(t, keep_error, e);
	return t;
}

static bool prepare(struct session *s, const char *path, struct mission *m,
    char *err, size_t size)
{
	struct step_errors e;
	struct session *t;
	bool ok = true;

	if (m->n_prepare == 0)
		return true;
	t = steps_session(s, &m->start, &e);
	for (int i = 0; i < m->n_prepare && ok; i++)
		if (cmd_run_line(t, m->prepare[i]) != CMD_OK) {
			snprintf(err, size, "%s: prepare[%d]: '%s' fails: %s", path, i,
			    m->prepare[i], e.last[0] ? e.last : "it gives no reason");
			ok = false;
		}
	if (ok)
		m->start = *session_design(t);
	session_destroy(t);
	for (int i = 0; ok && i < m->n_allowed; i++) {
		int k = design_find_part(&m->start, m->allowed[i].part);
		if (k < 0) {
			snprintf(err, size, "%s: changes.parts[%d].part: the start design "
			    "has no part '%s', even after prepare", path, i,
			    m->allowed[i].part);
			ok = false;
		} else if (m->allowed[i].panel > m->start.parts[k].n_panels[
		    SIDE_RIGHT]) {
			snprintf(err, size, "%s: changes.parts[%d].panel: '%s' has no "
			    "panel %d, even after prepare", path, i, m->allowed[i].part,
			    m->allowed[i].panel);
			ok = false;
		}
	}
	return ok;
}

/* A mission file loaded and prepared. */
static bool load_prepared(struct session *s, const char *path,
    struct mission *m, char *err, size_t size)
{
	return load_mission(s, path, FILEIO_TYPED, m, err, size) &&
	    prepare(s, path, m, err, size);
}

/* A mission by id (from the folders) or by file path; NULL after saying
 * why. The caller frees it. */
struct mission *cmd_mission_find(struct session *s, const char *which)
{
	struct mission *m = xcalloc(1, sizeof *m);
	char *paths[MISSIONS_MAX], err[2048], refused[2048];
	int n;

	if (strchr(which, '/') != NULL || strstr(which, ".json") != NULL) {
		if (load_prepared(s, which, m, err, sizeof err))
			return m;
		session_errorf(s, "%s", err);
		free(m);
		return NULL;
	}
	n = mission_files(s, paths);
	refused[0] = '\0';
	for (int i = 0; i < n; i++) {
		bool loaded = load_mission(s, paths[i], FILEIO_FOUND, m, err,
		    sizeof err);
		if (!loaded && refused[0] == '\0' && strcmp(m->id, which) == 0)
			snprintf(refused, sizeof refused, "%s", err);
		if (loaded && strcmp(m->id, which) == 0) {
			/* prepare() names the file in its errors: the paths are
			 * freed only after it. */
			bool ok = prepare(s, paths[i], m, err, sizeof err);
			free_paths(paths, n);
			if (ok)
				return m;
			session_errorf(s, "%s", err);
			free(m);
			return NULL;
		}
	}
	free_paths(paths, n);
	/* A file with that id that was refused says why. */
	if (refused[0] != '\0')
		session_errorf(s, "%s", refused);
	else
		session_errorf(s, "no mission '%s'; 'mission list' lists them",
		    which);
	free(m);
	return NULL;
}

/* The units a figure of the analysis's kind k is said in. */
static enum qty qty_of_kind(enum figure_kind k)
{
	static const enum qty q[FK_KIND_COUNT] = {
		[FK_SPEED] = Q_SPEED, [FK_CLIMB] = Q_CLIMB, [FK_GROUND] = Q_GROUND,
		[FK_ALTITUDE] = Q_ALTITUDE, [FK_LENGTH] = Q_LENGTH,
		[FK_AREA] = Q_AREA, [FK_MASS] = Q_MASS, [FK_TIME] = Q_TIME,
		[FK_COEFF] = Q_COEFF, [FK_RATIO] = Q_RATIO,
		[FK_DRAG_COEFF] = Q_DRAG_COEFF, [FK_DERIV] = Q_DERIV,
		[FK_SLOPE] = Q_SLOPE, [FK_ANGLE] = Q_ANGLE, [FK_FREQ] = Q_FREQ,
		[FK_WING_LOADING] = Q_WING_LOADING,
		[FK_POWER_LOADING] = Q_POWER_LOADING, [FK_MACH] = Q_MACH,
		[FK_RATE] = Q_NUMBER,
	};

	return (int)k >= 0 && k < FK_KIND_COUNT ? q[k] : Q_NUMBER;
}

/* The units a figure is said in. */
enum qty cmd_figure_qty(enum req_figure f)
{
	switch (f) {
	case REQ_STALL_SPEED:
	case REQ_STALL_SPEED_FLAPS:
	case REQ_MAX_SPEED:
		return Q_SPEED;
	case REQ_TAKEOFF_ROLL:
	case REQ_LANDING_DISTANCE:
	case REQ_TAKEOFF_DISTANCE:
		return Q_GROUND;
	case REQ_SERVICE_CEILING:
		return Q_ALTITUDE;
	case REQ_CLIMB_RATE:
		return Q_CLIMB;
	case REQ_BEST_LD:
		return Q_RATIO;
	case REQ_RANGE:
	case REQ_RANGE_RESERVE:
		return Q_DISTANCE;
	case REQ_ENDURANCE:
		return Q_DURATION;
	case REQ_CRUISE_CL:
		return Q_COEFF;
	case REQ_STATIC_MARGIN:
	case REQ_STATIC_MARGIN_EMPTY:
		return Q_MARGIN;
	case REQ_CRITICAL_MACH:
		return Q_MACH;
	case REQ_MASS:
		return Q_MASS;
	case REQ_CD0:
		return Q_DRAG_COEFF;
	case REQ_STALL_ONSET:
		return Q_FRACTION;
	case REQ_BANK_DRIFT:
		return Q_ANGLE;
	case REQ_STALL_REYNOLDS:
	case REQ_CRUISE_REYNOLDS:
		return Q_NUMBER;
	case REQ_CLIMB_TIME:
		return Q_TIME;
	case REQ_FIGURE_COUNT:
		break;
	}
	return qty_of_kind(analysis_figure_kind((int)f - REQ_FIGURE_COUNT));
}

/* "at most 25.0 m/s, at 1500 m, ISA +20 K" */
void cmd_requirement_value(const struct report *r,
    const struct requirement *q, double v, char *buf, size_t size)
{
	report_format(r, v, cmd_figure_qty(q->figure), buf, size);
}

void cmd_requirement_bound(const struct report *r,
    const struct requirement *q, char *buf, size_t size)
{
	char a[64], b[64];

	report_format(r, q->value, cmd_figure_qty(q->figure), a, sizeof a);
	report_format(r, q->value2, cmd_figure_qty(q->figure), b, sizeof b);
	if (q->compare == REQ_BETWEEN)
		snprintf(buf, size, "between %s and %s", a, b);
	else
		snprintf(buf, size, "%s %s", q->compare == REQ_AT_MOST ? "at most" :
		    "at least", a);
	if (q->altitude_m > 0.0) {
		report_format(r, q->altitude_m, Q_ALTITUDE, a, sizeof a);
		snprintf(buf + strlen(buf), size - strlen(buf), ", %s %s",
		    q->figure == REQ_CLIMB_TIME ? "to" : "at", a);
	}
	if (q->speed_m_s > 0.0) {
		report_format(r, q->speed_m_s, Q_SPEED, a, sizeof a);
		snprintf(buf + strlen(buf), size - strlen(buf), ", at %s", a);
	}
	if (q->field_m != 0.0) {
		report_format(r, q->field_m, Q_ALTITUDE, a, sizeof a);
		snprintf(buf + strlen(buf), size - strlen(buf), ", from a field at "
		    "%s", a);
	}
	if (q->isa_dt_k != 0.0)
		snprintf(buf + strlen(buf), size - strlen(buf), ", ISA %+.0f K",
		    q->isa_dt_k);
	if (q->surface_stated)
		snprintf(buf + strlen(buf), size - strlen(buf), ", its surface %s",
		    q->rough_surface ? "rough" : "clean");
	if (q->mass_stated && q->mass_kg > 0.0) {
		report_format(r, q->mass_kg, Q_MASS, a, sizeof a);
		snprintf(buf + strlen(buf), size - strlen(buf), ", at %s", a);
	} else if (q->mass_stated)
		snprintf(buf + strlen(buf), size - strlen(buf), ", at its mass as "
		    "loaded");
}

/* A value not met that rounds to its limit says which side it is on, so
 * "12.5, needs at least 12.5: NOT MET" is never read. */
static void say_near_miss(const struct report *r,
    const struct requirement *q, double v, char *value, size_t size)
{
	char limit[64];
	double near = q->compare == REQ_BETWEEN && fabs(v - q->value2) <
	    fabs(v - q->value) ? q->value2 : q->value;

	report_format(r, near, cmd_figure_qty(q->figure), limit, sizeof limit);
	if (strcmp(limit, value) == 0)
		snprintf(value + strlen(value), size - strlen(value), ", just %s",
		    v < near ? "under" : "over");
}

/* Why requirement q's figure (res, not known) cannot be found for design
 * d, in words. */
void cmd_requirement_unknown(const struct design *d,
    const struct clmax_table *t, const struct requirement *q,
    const struct req_result *res, char *buf, size_t size)
{
	struct airplane_def a;
	char err[256];

	if (res->missing != PERF_FOUND)
		report_missing_text(res->missing, buf, size);
	else if (t == NULL || !design_to_airplane(d, &a, NULL, err, sizeof err))
		snprintf(buf, size, "it is not an airplane yet");
	else if (q->figure == REQ_CLIMB_TIME)
		snprintf(buf, size, "flown at full throttle it does not reach that "
		    "height within %.0f minutes", MISSION_CLIMB_TIME_LIMIT_S / 60.0);
	else if (q->figure == REQ_BANK_DRIFT)
		snprintf(buf, size, "the simulator cannot start it trimmed at that "
		    "speed and height");
	else
		snprintf(buf, size, "the model's formulas do not reach this case");
}

/* "your last flight: met (takeoff: the ground roll 326 m, needs at most
 * 340)", or that it has not flown one that counts for q. */
static void your_flight(struct session *s, const struct requirement *q,
    char *buf, size_t size)
{
	const struct flight_run *r = session_flight(s);
	enum flown_verdict k;
	char why[256];
	double v;

	if (r == NULL) {
		snprintf(buf, size, "your flight: not flown yet");
		return;
	}
	k = flightrun_requirement(r, q, &v, why, sizeof why);
	if (k == FLOWN_ELSEWHERE)
		snprintf(buf, size, "your last flight was not at its field and "
		    "day in calm air, so it does not count");
	else if (k == FLOWN_UNDECIDED)
		snprintf(buf, size, "your last flight has not decided it yet");
	else
		snprintf(buf, size, "your last flight: %s (%s)", k == FLOWN_MET ?
		    "met" : "failed", why);
}

/* Each requirement's state, a line each (and a JSON list); the number met. */
static int report_requirements(struct session *s, struct report *r,
    const struct mission *m, const struct design *d)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	const char *note;
	const struct clmax_table *t = session_clmax(s, &note);
	cJSON *list = cJSON_CreateArray();
	char bound[256], value[64], line[1024], why[300];
	int met;

	if (t == NULL) {
		report_warning(r, "the section table is missing: %s", note);
		cJSON_Delete(list);
		return 0;
	}
	met = mission_judge(m, d, t, res);
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		cJSON *o = cJSON_CreateObject();
		cmd_requirement_bound(r, q, bound, sizeof bound);
		if (res[i].known) {
			session_note_shown(s, mission_figure_key(q->figure));
			report_format(r, res[i].value, cmd_figure_qty(q->figure), value,
			    sizeof value);
			if (!res[i].met)
				say_near_miss(r, q, res[i].value, value, sizeof value);
		} else {
			snprintf(value, sizeof value, "cannot be found");
			cmd_requirement_unknown(d, t, q, &res[i], why, sizeof why);
		}
		snprintf(line, sizeof line, "%s %s%s%s%s, needs %s: %s (%s)",
		    mission_figure_label(q->figure), value, res[i].known ? "" :
		    " (", res[i].known ? "" : why, res[i].known ? "" : ")", bound,
		    res[i].met ? "met" : "NOT MET", mission_in_flight(q->figure) ?
		    "the autopilot's flight, as submit judges it" : "by analysis");
		if (mission_in_flight(q->figure)) {
			char yours[320];
			your_flight(s, q, yours, sizeof yours);
			snprintf(line + strlen(line), sizeof line - strlen(line), "; %s",
			    yours);
			cJSON_AddStringToObject(o, "your_flight", yours);
		}
		report_note(r, q->id, line);
		cJSON_AddStringToObject(o, "id", q->id);
		cJSON_AddStringToObject(o, "figure", mission_figure_key(q->figure));
		if (res[i].known)
			cJSON_AddNumberToObject(o, "value", res[i].value);
		else
			cJSON_AddNullToObject(o, "value");
		if (!res[i].known)
			cJSON_AddStringToObject(o, "not_found", why);
		cJSON_AddStringToObject(o, "needs", bound);
		cJSON_AddBoolToObject(o, "met", res[i].met);
		cJSON_AddItemToArray(list, o);
	}
	report_json(r, "requirements", list);
	return met;
}

/* What of the budget design d has spent, when the mission has one. */
static void report_budget(struct report *r, const struct mission *m,
    const struct design *d)
{
	struct mission_spent sp;

	mission_budget_spent(m, d, &sp);
	if (m->budget_changes >= 0) {
		report_value(r, "changes_made", "values changed", sp.changes,
		    Q_NUMBER);
		report_value(r, "changes_budget", "of a budget of",
		    m->budget_changes, Q_NUMBER);
	}
	if (isfinite(m->budget_added_mass_kg)) {
		report_value(r, "added_mass_kg", "mass added", sp.added_mass_kg,
		    Q_MASS);
		report_value(r, "added_mass_budget_kg", "of a budget of",
		    m->budget_added_mass_kg, Q_MASS);
	}
}

static void warn_breach(void *user, const char *why)
{
	report_warning(user, "%s", why);
}

/* Whether design d keeps to the mission's allowed changes and budget,
 * said in the report with every breach (the first also left in why)
 * when it does not. */
static bool report_fairness(struct report *r, const struct mission *m,
    const struct design *d, char *why, size_t size)
{
	bool fair = mission_changes_allowed(m, d, why, size);

	report_budget(r, m, d);
	report_bool(r, "within_allowed_changes", "within the allowed changes",
	    fair);
	if (!fair && mission_breaches(m, d, warn_breach, r) == 0)
		report_warning(r, "%s", why);
	return fair;
}

/* The player's progress file's path; false with why in err when there is
 * no home for it. */
static bool progress_path(char *buf, size_t size, char *err, size_t err_size)
{
	return userdir_path_err("progress.json", buf, size, err, err_size);
}

/* The progress so far (empty when there is none yet). When there is no
 * home for it or it cannot be read, *ok is false with why in err, and it
 * must not be written over. */
static void load_progress(struct progress *p, bool *ok, char *err,
    size_t size)
{
	char path[4096];

	*ok = progress_path(path, sizeof path, err, size) &&
	    progress_load(path, p, err, size);
	if (!*ok)
		memset(p, 0, sizeof *p);
}

bool cmd_tutorial_passed(void)
{
	static struct progress p;
	const struct mission_progress *t;
	char err[512];
	bool ok;

	load_progress(&p, &ok, err, sizeof err);
	t = ok ? progress_find(&p, "tutorial") : NULL;
	return t != NULL && t->passed;
}

/* Where the design last submitted for m is kept (the folder made when
 * make is set); false with why in err. */
static bool kept_design_path(const struct mission *m, bool make, char *path,
    size_t size, char *err, size_t err_size)
{
	size_t used;

	if (make ? !userdir_make("mission-designs", path, size, err, err_size) :
	    !userdir_path_err("mission-designs", path, size, err, err_size))
		return false;
	used = strlen(path);
	if ((size_t)snprintf(path + used, size - used, "/%s.json", m->id) >=
	    size - used)
		return msg_fail(err, err_size, "%s: the path is too long for the "
		    "design of '%s'", path, m->id);
	return true;
}

/* A submission kept: the count, the best, passed; and the design itself
 * in the player's folder, to come back to. */
static void keep_submission(struct session *s, const struct mission *m,
    int met, bool passed)
{
	static struct progress p;
	char path[4200], file[4096], err[4400];   /* file: as load_progress's */
	int lock = -1;
	bool ok;

	if (session_read_only(s))
		return;
	/* Read, added to and written under the lock: another session on the
	 * same home waits its turn, and both submissions are kept. */
	if (!progress_path(file, sizeof file, err, sizeof err) ||
	    (lock = progress_lock(file, err, sizeof err)) < 0) {
		session_printf(s, "(Not recorded: %s.)", err);
		return;
	}
	load_progress(&p, &ok, err, sizeof err);
	if (!ok) {
		progress_unlock(lock);
		session_printf(s, "(Not recorded: %s.)", err);
		return;
	}
	progress_record(&p, m->id, met, passed);
	{
		double now[SESSION_PREDICTIONS_MAX];
		progress_note_predictions(&p, m->id, session_prediction_count(s),
		    cmd_predictions_now(s, session_design(s), now));
	}
	if (!progress_save(file, &p, err, sizeof err))
		session_errorf(s, "the progress was not saved: %s", err);
	progress_unlock(lock);
	if (!kept_design_path(m, true, path, sizeof path, err, sizeof err) ||
	    !design_save(path, session_design(s), 0, err, sizeof err))
		session_errorf(s, "your design for it was not kept: %s", err);
}

static const struct mission *mission_or_say(struct session *s)
{
	const struct mission *m = session_mission(s);

	if (m == NULL)
		session_errorf(s, "no mission is on: 'mission list', then 'mission "
		    "start ID'");
	return m;
}

static enum cmd_status verb_list(struct session *s)
{
	static struct progress p;
	char *paths[MISSIONS_MAX], err[2048], line[DESIGN_NAME_SIZE + 32];
	struct mission *m = xcalloc(1, sizeof *m);
	struct report *r = report_begin(s, "Missions ('mission start ID' begins "
	    "one):");
	int n = mission_files(s, paths), good = 0;
	static char ids[MISSIONS_MAX][DESIGN_ID_SIZE];
	int seen[MISSIONS_MAX];
	bool ok;
	cJSON *list = cJSON_CreateArray();

	load_progress(&p, &ok, err, sizeof err);
	for (int i = 0; i < n; i++) {
		const struct mission_progress *e;
		cJSON *o;
		int same = -1;
		if (!load_mission(s, paths[i], FILEIO_FOUND, m, err, sizeof err)) {
			report_warning(r, "%s", err);
			continue;
		}
		/* 'mission start ID' takes the first with the id: say which one
		 * a teacher's file is hidden by. */
		for (int k = 0; k < good && same < 0; k++)
			if (strcmp(ids[k], m->id) == 0)
				same = seen[k];
		if (same >= 0) {
			report_warning(r, "%s: id '%s' is taken by %s, so this one is "
			    "hidden: give it an id of its own", paths[i], m->id,
			    paths[same]);
			continue;
		}
		snprintf(ids[good], sizeof ids[good], "%s", m->id);
		seen[good] = i;
		e = progress_find(&p, m->id);
		snprintf(line, sizeof line, "%s%s", m->title, e == NULL ? "" :
		    e->passed ? " (passed)" : " (tried)");
		report_note(r, m->id, line);
		o = cJSON_CreateObject();
		cJSON_AddStringToObject(o, "id", m->id);
		cJSON_AddStringToObject(o, "title", m->title);
		cJSON_AddStringToObject(o, "goal", m->goal);
		cJSON_AddStringToObject(o, "reading", m->reading);
		cJSON_AddStringToObject(o, "file", paths[i]);
		cJSON_AddNumberToObject(o, "requirements", m->n_requirements);
		cJSON_AddStringToObject(o, "state", e == NULL ? "not tried" :
		    e->passed ? "passed" : "tried");
		cJSON_AddItemToArray(list, o);
		good++;
	}
	if (good == 0)
		report_warning(r, "no missions found");
	report_json(r, "missions", list);
	free_paths(paths, n);
	free(m);
	return report_end(r);
}

static void say_briefing(struct session *s, const struct mission *m)
{
	{
		char *goal = report_text_in(s, m->goal);
		session_printf(s, "%s: %s", m->title, goal);
		free(goal);
	}
	if (m->reading[0] != '\0')
		session_printf(s, "To read: %s", m->reading);
	for (int i = 0; i < m->n_story; i++)
		report_tbd(s, m->story[i]);
	for (int i = 0; i < m->n_briefing; i++)
		report_tbd(s, m->briefing[i]);
}

/* The session's conditions set to where m is judged, said when they
 * change. */
static void say_mission_conditions(struct session *s, const struct mission *m)
{
	struct session_conditions was = *session_conditions(s);
	const struct session_conditions *now;
	struct perf_conditions pc = perf_default_conditions();
	char field[256];

	cmd_conditions_from_mission(s, m);
	now = session_conditions(s);
	if (now->field_m == was.field_m && now->isa_dt_k == was.isa_dt_k &&
	    now->wind_mps == was.wind_mps && now->cruise_set == was.cruise_set)
		return;
	if (!now->from_mission) {
		session_printf(s, "The figures are found at sea level on a standard "
		    "day again, where the mission is judged ('conditions' shows "
		    "them).");
		return;
	}
	pc.field_elevation_m = now->field_m;
	pc.isa_offset_k = now->isa_dt_k;
	cmd_field_words(s, &pc, field, sizeof field);
	session_printf(s, "The figures are now found where the mission is "
	    "judged: %s ('conditions' shows them).", field);
}

/* Starts a mission: its flawed start opens (a design of its own each
 * time) unless open_start is false, when the caller opens another. */
static enum cmd_status verb_start(struct session *s, const char *which,
    bool open_start)
{
	struct mission *m = cmd_mission_find(s, which);

	if (m == NULL)
		return CMD_ERROR;
	if (open_start && !cmd_may_replace(s)) {
		free(m);
		return CMD_OK;
	}
	if (open_start) {
		design_new_uid(&m->start);
		session_open_design(s, &m->start, "");
	}
	say_briefing(s, m);
	say_mission_conditions(s, m);
	if (m->n_steps == 0)
		session_printf(s, "The design is open: 'mission requirements' says "
		    "where it stands, 'mission submit' when you think it passes.");
	session_set_mission(s, m);     /* a tutorial's first step speaks */
	return CMD_OK;
}

enum cmd_status cmd_mission_begin(struct session *s, const char *id)
{
	return verb_start(s, id, false);
}

static enum cmd_status verb_requirements(struct session *s)
{
	const struct mission *m = mission_or_say(s);
	struct report *r;
	char title[DESIGN_NAME_SIZE + 32], why[512];
	int met;

	if (m == NULL || session_design(s) == NULL)
		return CMD_ERROR;
	snprintf(title, sizeof title, "%s, the requirements:", m->title);
	r = report_begin(s, title);
	met = report_requirements(s, r, m, session_design(s));
	report_value(r, "met", "met", met, Q_NUMBER);
	report_value(r, "of", "of", m->n_requirements, Q_NUMBER);
	report_fairness(r, m, session_design(s), why, sizeof why);
	return report_end(r);
}

/* "twist_deg from -6 deg to 6 deg, taper from 0.3 to 1, mass_kg" */
static void allowed_text(struct session *s, const struct allowed_change *a,
    char *buf, size_t size)
{
	size_t used = 0;

	buf[0] = '\0';
	if (a->n_params == 0) {
		snprintf(buf, size, "any parameter, within its range");
		return;
	}
	for (int k = 0; k < a->n_params && used < size; k++) {
		const char *u = design_param_unit(a->params[k]);
		char lo[160], hi[160];
		if (isfinite(a->min[k])) {
			report_typed_pair(s, a->min[k], u, false, lo, sizeof lo);
			report_typed_pair(s, a->max[k], u, false, hi, sizeof hi);
			snprintf(buf + used, size - used, "%s%s from %s to %s",
			    k ? ", " : "", a->params[k], lo, hi);
		} else {
			snprintf(buf + used, size - used, "%s%s", k ? ", " : "",
			    a->params[k]);
		}
		used = strlen(buf);
	}
}

static enum cmd_status verb_changes(struct session *s)
{
	const struct mission *m = mission_or_say(s);
	struct report *r;
	char title[DESIGN_NAME_SIZE + 32], text[600], why[512];

	if (m == NULL || session_design(s) == NULL)
		return CMD_ERROR;
	snprintf(title, sizeof title, "%s, what you may change:", m->title);
	r = report_begin(s, title);
	if (m->n_allowed == 0 && !m->may_add_parts && !m->may_remove_parts)
		report_note(r, "nothing", "nothing: the figures are the question");
	for (int i = 0; i < m->n_allowed; i++) {
		char label[DESIGN_ID_SIZE + 16];
		allowed_text(s, &m->allowed[i], text, sizeof text);
		snprintf(label, sizeof label, "%s", m->allowed[i].part);
		if (m->allowed[i].panel > 0)
			snprintf(label + strlen(label), sizeof label - strlen(label),
			    ", panel %d", m->allowed[i].panel);
		report_note(r, label, text);
	}
	report_bool(r, "may_add_parts", "parts may be added", m->may_add_parts);
	report_bool(r, "may_remove_parts", "parts may be removed",
	    m->may_remove_parts);
	report_fairness(r, m, session_design(s), why, sizeof why);
	return report_end(r);
}

static enum cmd_status verb_hint(struct session *s)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	const struct mission *m = mission_or_say(s);
	const struct clmax_table *t;

	if (m == NULL || session_design(s) == NULL ||
	    (t = session_clmax(s, NULL)) == NULL)
		return CMD_ERROR;
	mission_judge(m, session_design(s), t, res);
	for (int i = 0; i < m->n_requirements; i++)
		if (!res[i].met) {
			report_tbd(s, m->requirements[i].hint[0] ?
			    m->requirements[i].hint : "That one is not met yet. 'why' on "
			    "its figure shows what moves it.");
			return CMD_OK;
		}
	report_tbd(s, "Everything is met. Submit it before you break something.");
	return CMD_OK;
}

static enum cmd_status verb_submit(struct session *s)
{
	const struct mission *m = mission_or_say(s);
	struct report *r;
	char why[512], title[DESIGN_NAME_SIZE + 32];
	int met;
	bool fair;

	if (m == NULL || session_design(s) == NULL)
		return CMD_ERROR;
	snprintf(title, sizeof title, "%s, submitted:", m->title);
	r = report_begin(s, title);
	met = report_requirements(s, r, m, session_design(s));
	fair = report_fairness(r, m, session_design(s), why, sizeof why);
	report_bool(r, "passed", "passed", fair && met == m->n_requirements);
	report_end(r);
	keep_submission(s, m, fair ? met : 0, fair && met == m->n_requirements);
	if (fair && met == m->n_requirements) {
		int step = session_mission_step(s);
		/* A tutorial waiting for the pass says its own next line. */
		if (step >= m->n_steps || strcmp(m->steps[step].until, "passed") != 0)
			report_tbd(s, m->success[0] ? m->success :
			    "Passed. I am as surprised as you are.");
		session_emit(s, EVENT_MISSION_PASSED, 0.0, m->id);
	} else if (!fair) {
		char line[700];
		snprintf(line, sizeof line, "Clever, but that is not the job: %s. "
		    "'undo' it, or 'mission retry' to start over.", why);
		report_tbd(s, line);
	} else {
		verb_hint(s);
	}
	return CMD_OK;
}

static enum cmd_status verb_retry(struct session *s)
{
	const struct mission *m = mission_or_say(s);
	static struct design d;

	if (m == NULL)
		return CMD_ERROR;
	if (!cmd_may_replace(s))
		return CMD_OK;
	d = m->start;
	design_new_uid(&d);
	session_open_design(s, &d, "");
	session_printf(s, "Back to the design as it was left for you.");
	return CMD_OK;
}

/* Plays a mission's solution on a session of its own, read-only. */
/* A growing list of reasons, "...; ...". */
struct reasons {
	char *buf;
	size_t size;
};

static void add_reason(void *user, const char *reason)
{
	struct reasons *w = user;
	size_t n = strlen(w->buf);

	snprintf(w->buf + n, w->size - n, "%s%s", n ? "; " : "", reason);
}

/* Whether m's solution, run on its start, passes every requirement within
 * the allowed changes: false with every reason in why (a step's failure in
 * the game's words, each requirement still failed with its value and
 * limit, each breach of the allowed changes). The solution's design into
 * *after when it passes (for the margins). */
static bool solution_passes(struct session *s, const struct mission *m,
    char *why, size_t size, struct design *after)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	struct step_errors e;
	struct session *t = steps_session(s, &m->start, &e);
	const struct clmax_table *table = session_clmax(t, NULL);
	struct report *r;
	bool ok = true;
	int met;

	why[0] = '\0';
	for (int i = 0; i < m->n_solution && ok; i++)
		if (cmd_run_line(t, m->solution[i]) != CMD_OK) {
			snprintf(why, size, "its solution's step %d ('%s') fails: %s",
			    i + 1, m->solution[i], e.last[0] ? e.last :
			    "it gives no reason");
			ok = false;
		}
	if (ok && table != NULL) {
		char value[64], bound[256];
		r = report_begin(s, NULL);   /* for the units only: never ended */
		met = mission_judge(m, session_design(t), table, res);
		for (int i = 0; i < m->n_requirements && met < m->n_requirements;
		    i++) {
			size_t n = strlen(why);
			if (res[i].met)
				continue;
			cmd_requirement_bound(r, &m->requirements[i], bound,
			    sizeof bound);
			if (res[i].known)
				cmd_requirement_value(r, &m->requirements[i], res[i].value,
				    value, sizeof value);
			snprintf(why + n, size - n, "%sits solution still fails '%s': "
			    "%s %s, needs %s", n ? "; " : "", m->requirements[i].id,
			    mission_figure_label(m->requirements[i].figure),
			    res[i].known ? value : "cannot be found", bound);
		}
		report_free(r);
		if (met < m->n_requirements)
			ok = false;
		if (mission_breaches(m, session_design(t), add_reason,
		    &(struct reasons){ why, size }) > 0) {
			size_t n = strlen(why);
			snprintf(why + n, size - n, " (outside the allowed changes: the "
			    "solution made them)");
			ok = false;
		}
		if (ok && after != NULL)
			*after = *session_design(t);
	}
	session_destroy(t);
	return ok;
}

/* What a mission file may get wrong without failing: a requirement with
 * no hint (T.B.D. can then only say it is not met), an id another mission
 * on the search path already has (`mission start ID` finds that one).
 * Each said as a warning line, and listed in o's "warnings". */
static void check_warnings(struct session *s, const char *file,
    const struct mission *m, const struct design *after, cJSON *o)
{
	struct mission *other = xcalloc(1, sizeof *other);
	char *paths[MISSIONS_MAX], err[2048], mine[PATH_MAX], theirs[PATH_MAX];
	cJSON *list = cJSON_AddArrayToObject(o, "warnings");
	char line[1200];
	int n = mission_files(s, paths);

	for (int i = 0; i < m->n_requirements; i++)
		if (m->requirements[i].hint[0] == '\0') {
			snprintf(line, sizeof line, "requirements[%d] ('%s') has no "
			    "hint: T.B.D. can only say that it is not met", i,
			    m->requirements[i].id);
			cJSON_AddItemToArray(list, cJSON_CreateString(line));
			if (!session_json(s))
				session_printf(s, "  warning: %s", line);
		}
	int at = -1;      /* this file's place on the search path, if any */

	/* The file as it is before prepare: a solution that only puts its
	 * values back is found by comparing with it. */
	if (after != NULL && m->n_prepare > 0 && load_mission(s, file,
	    FILEIO_TYPED, other, err, sizeof err)) {
		int others, back = mission_restorations(&other->start, &m->start,
		    after, &others);
		if (back > 0 && others == 0) {
			snprintf(line, sizeof line, "its solution only puts back %d "
			    "value%s of the design it starts from: a student who "
			    "compares with that file wins without learning; leave the "
			    "broken value out of the allowed changes, or its original out "
			    "of the range", back, back == 1 ? "" : "s");
			cJSON_AddItemToArray(list, cJSON_CreateString(line));
			if (!session_json(s))
				session_printf(s, "  warning: %s", line);
		}
	}
	if (realpath(file, mine) == NULL)
		snprintf(mine, sizeof mine, "%s", file);
	for (int i = 0; i < n && at < 0; i++)
		if (realpath(paths[i], theirs) != NULL && strcmp(mine, theirs) == 0)
			at = i;
	for (int i = 0; i < n; i++) {
		if (i == at || !load_mission(s, paths[i], FILEIO_FOUND, other, err,
		    sizeof err) || strcmp(other->id, m->id) != 0)
			continue;
		/* The search takes the first file with the id. */
		snprintf(line, sizeof line, "id '%s' is also %s's: 'mission start "
		    "%s' finds %s", m->id, paths[i], m->id, at >= 0 && at < i ?
		    "this one, and that one is hidden" : "that one, not this");
		cJSON_AddItemToArray(list, cJSON_CreateString(line));
		if (!session_json(s))
			session_printf(s, "  warning: %s", line);
		break;
	}
	free_paths(paths, n);
	free(other);
}

/* --- min_changes: no single allowed change passes -------------------------- */

#define GRID_POINTS 21       /* each range tried at its ends and 19 between */

/* The single change that came closest, and how many were tried. */
struct single_search {
	int tried, best_met;
	double best_short;       /* its shortfall() */
	char best[160];
	bool passed;             /* one single change passed: the proof fails */
	char passing[160];
};

/* How far the requirements res does not meet are from their limits, each
 * as a share of its limit (a figure that cannot be found counts 10): of
 * two changes meeting as many, the one nearer passing. */
static double shortfall(const struct mission *m, const struct req_result *res)
{
	double sum = 0.0;

	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		double v = res[i].value, lim = q->compare == REQ_BETWEEN &&
		    fabs(v - q->value2) < fabs(v - q->value) ? q->value2 : q->value;
		if (res[i].met)
			continue;
		sum += res[i].known ? fabs(v - lim) / fmax(fabs(lim), 1e-9) : 10.0;
	}
	return sum;
}

/* Tries one change (a command on the start), judges it and takes it
 * back. */
static void try_change(struct session *t, const struct mission *m,
    const struct clmax_table *table, const char *line,
    struct single_search *ss)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	char why[512];
	int met;

	if (cmd_run_line(t, line) != CMD_OK)
		return;     /* not a change this part takes */
	ss->tried++;
	met = mission_judge(m, session_design(t), table, res);
	if (met == m->n_requirements &&
	    mission_changes_allowed(m, session_design(t), why, sizeof why) &&
	    !ss->passed) {
		ss->passed = true;
		snprintf(ss->passing, sizeof ss->passing, "%s", line);
	}
	if (met > ss->best_met || ss->best[0] == '\0' || (met == ss->best_met &&
	    shortfall(m, res) < ss->best_short)) {
		ss->best_met = met;
		ss->best_short = shortfall(m, res);
		snprintf(ss->best, sizeof ss->best, "%s", line);
	}
	cmd_run_line(t, "undo");
}

/* A numeric parameter of a part over its range, on each panel alone and
 * on all together when it is a panel's. */
static void try_numeric(struct session *t, const struct mission *m,
    const struct clmax_table *table, const struct design_part *p,
    int only_panel, const struct design_param *row, double lo, double hi,
    struct single_search *ss)
{
	int panels = row->scope == PARAM_PANEL ? p->n_panels[SIDE_RIGHT] : 0;

	for (int k = 0; k < GRID_POINTS; k++) {
		double v = lo + (hi - lo) * k / (GRID_POINTS - 1);
		char line[160];
		if (panels == 0) {
			snprintf(line, sizeof line, "set %s %s %.6g", p->id, row->key, v);
			try_change(t, m, table, line, ss);
			continue;
		}
		for (int q = 0; q <= panels; q++) {
			char which[16];
			/* An entry for one panel is tried on that panel alone. */
			if (only_panel > 0 && q != only_panel)
				continue;
			if (q == 0)
				snprintf(which, sizeof which, "all");
			else
				snprintf(which, sizeof which, "%d", q);
			snprintf(line, sizeof line, "set %s %s %.6g --panel %s", p->id,
			    row->key, v, which);
			try_change(t, m, table, line, ss);
			if (panels == 1)
				break;
		}
	}
}

/* Whether the mission allows key on part a, and over which range (the
 * table's where the mission gives none). */
static bool allowed_range(const struct allowed_change *a,
    const struct design_param *row, double *lo, double *hi)
{
	*lo = row->min;
	*hi = row->max;
	if (a->n_params == 0)
		return true;
	for (int k = 0; k < a->n_params; k++)
		if (strcmp(a->params[k], row->key) == 0) {
			if (isfinite(a->min[k])) {
				*lo = a->min[k];
				*hi = a->max[k];
			}
			return true;
		}
	return false;
}

/* Tries every single allowed change of m's start: each numeric parameter
 * on a grid over its range, each kind of flap, the gear retracted or not
 * (a section's NACA code and added parts are left out). */
static void search_single_changes(struct session *s, const struct mission *m,
    const struct clmax_table *table, struct single_search *ss)
{
	struct step_errors e;
	struct session *t = steps_session(s, &m->start, &e);
	size_t n;
	const struct design_param *rows = design_params(&n);

	memset(ss, 0, sizeof *ss);
	ss->best_met = -1;
	for (int i = 0; i < m->n_allowed && !ss->passed; i++) {
		const struct allowed_change *a = &m->allowed[i];
		int pi = design_find_part(&m->start, a->part);
		const struct design_part *p;
		if (pi < 0)
			continue;
		p = &m->start.parts[pi];
		for (size_t r = 0; r < n && !ss->passed; r++) {
			double lo, hi;
			if (!design_param_applies(&rows[r], p) ||
			    !allowed_range(a, &rows[r], &lo, &hi))
				continue;
			try_numeric(t, m, table, p, rows[r].scope == PARAM_PANEL ?
			    a->panel : 0, &rows[r], lo, hi, ss);
		}
		if (mission_entry_lists(a, "flap") &&
		    (PART_SURFACES & PART_BIT(p->type)))
			for (int k = 0; k < FLAP_KIND_COUNT; k++) {
				char line[160];
				if (a->panel > 0)
					snprintf(line, sizeof line, "set %s flap %s --panel %d",
					    p->id, design_flap_names()[k], a->panel);
				else
					snprintf(line, sizeof line, "set %s flap %s --panel all",
					    p->id, design_flap_names()[k]);
				try_change(t, m, table, line, ss);
			}
		if (mission_entry_lists(a, "retractable") && p->type == PART_GEAR) {
			try_change(t, m, table, "set gear retractable true", ss);
			try_change(t, m, table, "set gear retractable false", ss);
		}
	}
	session_destroy(t);
}

/* `mission check`'s proof of min_changes: its line in proof ("" when the
 * mission declares none), "min_changes" in o; false (why in why) when a
 * single change passes. */
static bool prove_min_changes(struct session *s, const struct mission *m,
    const struct clmax_table *table, cJSON *o, char *why, size_t size,
    char *proof, size_t proof_size)
{
	struct single_search ss;
	double t0 = (double)clock() / CLOCKS_PER_SEC, secs;
	cJSON *p;

	proof[0] = '\0';
	if (m->min_changes == 0)
		return true;
	search_single_changes(s, m, table, &ss);
	secs = (double)clock() / CLOCKS_PER_SEC - t0;
	p = cJSON_AddObjectToObject(o, "min_changes");
	cJSON_AddNumberToObject(p, "needs", m->min_changes);
	cJSON_AddNumberToObject(p, "single_changes_tried", ss.tried);
	cJSON_AddBoolToObject(p, "proved", !ss.passed);
	cJSON_AddStringToObject(p, ss.passed ? "passing_change" :
	    "closest_change", ss.passed ? ss.passing : ss.best);
	cJSON_AddNumberToObject(p, "closest_met", ss.best_met);
	cJSON_AddNumberToObject(p, "search_s", secs);
	if (ss.passed) {
		snprintf(why, size, "it says its lesson needs %d changes, but one "
		    "passes: '%s'", m->min_changes, ss.passing);
		return false;
	}
	snprintf(proof, proof_size, "min_changes %d: none of %d single allowed "
	    "changes passes (NACA codes and added parts are not tried); the "
	    "closest, '%s', meets %d of %d (searched in %.1f s of processor "
	    "time)", m->min_changes, ss.tried, ss.best, ss.best_met,
	    m->n_requirements, secs);
	return true;
}

/* How thin a passing mission's margins are: each requirement's value at
 * the start and after the solution, beside its limit (a line each in
 * text, "margins" in o). */
static void say_margins(struct session *s, const struct mission *m,
    const struct clmax_table *t, const struct req_result *start,
    const struct design *after, cJSON *o)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	struct report *r = report_begin(s, NULL);
	cJSON *list = cJSON_AddArrayToObject(o, "margins");
	char a[64], b[64], bound[256];

	mission_judge(m, after, t, res);
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		cJSON *e = cJSON_CreateObject();
		cmd_requirement_bound(r, q, bound, sizeof bound);
		snprintf(a, sizeof a, "cannot be found");
		snprintf(b, sizeof b, "cannot be found");
		if (start[i].known)
			cmd_requirement_value(r, q, start[i].value, a, sizeof a);
		if (res[i].known)
			cmd_requirement_value(r, q, res[i].value, b, sizeof b);
		if (!session_json(s))
			session_printf(s, "  %s: %s %s at the start, %s after the "
			    "solution; needs %s", q->id, mission_figure_label(q->figure),
			    a, b, bound);
		cJSON_AddStringToObject(e, "id", q->id);
		/* An unknown figure's value is NAN: null. */
		cJSON_AddItemToObject(e, "start", cmd_json_number(start[i].value));
		cJSON_AddItemToObject(e, "solution", cmd_json_number(res[i].value));
		cJSON_AddNumberToObject(e, "limit", q->compare == REQ_BETWEEN &&
		    res[i].known && fabs(res[i].value - q->value2) <
		    fabs(res[i].value - q->value) ? q->value2 : q->value);
		cJSON_AddItemToArray(list, e);
	}
	report_free(r);
}

static enum cmd_status verb_check(struct session *s, int argc, char **argv)
{
	static struct req_result res[MISSION_REQUIREMENTS_MAX];
	const char *note;
	const struct clmax_table *t = session_clmax(s, &note);
	static struct design after;
	struct report *r = NULL;
	cJSON *list = NULL;
	char why[2000], proof[600];
	int bad = 0;

	if (argc < 1) {
		session_errorf(s, "mission check takes the mission files to check");
		return CMD_USAGE;
	}
	/* Without it nothing is judged: no start fails, no solution passes. */
	if (t == NULL) {
		session_errorf(s, "the section table is missing, so no mission can "
		    "be checked: %s", note);
		return CMD_ERROR;
	}
	if (session_json(s)) {
		r = report_begin(s, NULL);
		list = cJSON_CreateArray();
	}
	for (int i = 0; i < argc; i++) {
		struct mission *m = cmd_mission_find(s, argv[i]);
		cJSON *o = cJSON_CreateObject();
		int met = 0;
		cJSON_AddStringToObject(o, "file", argv[i]);
		why[0] = '\0';
		if (m == NULL) {
			snprintf(why, sizeof why, "it does not load (its error line "
			    "says why)");
		} else if ((met = mission_judge(m, &m->start, t, res)) ==
		    m->n_requirements) {
			snprintf(why, sizeof why, "its start design already passes "
			    "every requirement: nothing to fix");
		} else if (m->n_solution == 0) {
			snprintf(why, sizeof why, "no solution to show it can be "
			    "passed");
		} else if (!solution_passes(s, m, why, sizeof why, &after)) {
			/* why says it */
		} else if (!prove_min_changes(s, m, t, o, why, sizeof why, proof,
		    sizeof proof)) {
			/* why says it */
		} else {
			why[0] = '\0';
			if (r == NULL)
				session_printf(s, "%s (%s): the start fails %d of %d "
				    "requirement%s; the solution, %d command%s, passes %s.",
				    argv[i], m->id, m->n_requirements - met,
				    m->n_requirements, m->n_requirements == 1 ? "" : "s",
				    m->n_solution, m->n_solution == 1 ? "" : "s",
				    m->n_requirements == 1 ? "it" : "them all");
			say_margins(s, m, t, res, &after, o);
			if (proof[0] != '\0' && r == NULL)
				session_printf(s, "  %s", proof);
		}
		if (m != NULL)
			check_warnings(s, argv[i], m, why[0] == '\0' ? &after : NULL,
			    o);
		if (why[0] != '\0') {
			bad++;
			if (m != NULL && r == NULL)
				session_errorf(s, "%s: %s", argv[i], why);
		}
		if (m != NULL) {
			cJSON_AddStringToObject(o, "id", m->id);
			cJSON_AddNumberToObject(o, "requirements", m->n_requirements);
			cJSON_AddNumberToObject(o, "start_fails",
			    m->n_requirements - met);
			cJSON_AddNumberToObject(o, "solution_commands", m->n_solution);
		}
		cJSON_AddBoolToObject(o, "ok", why[0] == '\0');
		if (why[0] != '\0')
			cJSON_AddStringToObject(o, "error", why);
		if (list != NULL)
			cJSON_AddItemToArray(list, o);
		else
			cJSON_Delete(o);
		free(m);
	}
	if (r != NULL) {
		report_json(r, "missions", list);
		report_end(r);
	}
	return bad == 0 ? CMD_OK : CMD_ERROR;
}

static enum cmd_status verb_progress(struct session *s)
{
	static struct progress p;
	struct report *r;
	cJSON *list;
	char err[4400], line[192];
	bool ok;

	load_progress(&p, &ok, err, sizeof err);
	if (!ok) {
		session_errorf(s, "%s", err);
		return CMD_ERROR;
	}
	r = report_begin(s, "Your progress:");
	list = cJSON_CreateArray();
	if (p.n == 0)
		report_note(r, "so far", "nothing submitted yet");
	for (int i = 0; i < p.n; i++) {
		cJSON *o = cJSON_CreateObject();
		snprintf(line, sizeof line, "%s, %d submission%s, at best %d "
		    "requirement%s met", p.missions[i].passed ? "passed" :
		    "not passed yet", p.missions[i].submits,
		    p.missions[i].submits == 1 ? "" : "s", p.missions[i].best_met,
		    p.missions[i].best_met == 1 ? "" : "s");
		if (p.missions[i].predictions > 0)
			snprintf(line + strlen(line), sizeof line - strlen(line),
			    "; predicted %d right of %d", p.missions[i].predictions_right,
			    p.missions[i].predictions);
		report_note(r, p.missions[i].id, line);
		cJSON_AddStringToObject(o, "id", p.missions[i].id);
		cJSON_AddBoolToObject(o, "passed", p.missions[i].passed);
		cJSON_AddNumberToObject(o, "submissions", p.missions[i].submits);
		cJSON_AddNumberToObject(o, "best_met", p.missions[i].best_met);
		cJSON_AddNumberToObject(o, "predictions", p.missions[i].predictions);
		cJSON_AddNumberToObject(o, "predictions_right",
		    p.missions[i].predictions_right);
		cJSON_AddItemToArray(list, o);
	}
	report_json(r, "missions", list);
	return report_end(r);
}

/* Every figure a requirement may name, with its words and its unit in a
 * mission file (SI), the flown ones said as such. */
static enum cmd_status verb_figures(struct session *s)
{
	struct report *r = report_begin(s, "The figures a requirement may name "
	    "(in a mission file, in SI units):");
	cJSON *list = cJSON_CreateArray();
	char line[160];

	for (int i = 0; i < mission_figure_count(); i++) {
		enum req_figure f = (enum req_figure)i;
		const char *unit = mission_figure_unit(f);
		cJSON *o = cJSON_CreateObject();
		snprintf(line, sizeof line, "%s%s%s%s", mission_figure_label(f),
		    unit[0] ? ", in " : "", unit, mission_in_flight(f) ?
		    "; flown by the autopilot" : "");
		report_note(r, mission_figure_key(f), line);
		cJSON_AddStringToObject(o, "figure", mission_figure_key(f));
		cJSON_AddStringToObject(o, "label", mission_figure_label(f));
		cJSON_AddStringToObject(o, "unit", unit);
		cJSON_AddBoolToObject(o, "flown", mission_in_flight(f));
		cJSON_AddItemToArray(list, o);
	}
	report_json(r, "figures", list);
	return report_end(r);
}

/* Starts a mission with the design the player last submitted for it. */
static enum cmd_status verb_resume(struct session *s, const char *which)
{
	static struct design d;
	char path[4200], err[4400];
	enum cmd_status st;
	const struct mission *m;

	if (!cmd_may_replace(s))
		return CMD_OK;
	st = verb_start(s, which, false);
	m = session_mission(s);
	if (st != CMD_OK || m == NULL)
		return st;
	d = m->start;
	design_new_uid(&d);
	/* The mission has started: without a kept design it stays at its
	 * flawed start, said as such. */
	if (!kept_design_path(m, false, path, sizeof path, err, sizeof err) ||
	    !design_load_from(path, FILEIO_OWN, &d, err, sizeof err)) {
		session_open_design(s, &d, "");
		session_printf(s, "No design of yours is kept for it (%s); you have "
		    "the flawed start.", err);
		return CMD_OK;
	}
	session_open_design(s, &d, "");
	session_printf(s, "Your last design for it is open again.");
	return CMD_OK;
}

enum cmd_status cmd_mission(struct session *s, const struct cmd_call *c)
{
	const char *verb = c->argv[1];

	if (strcmp(verb, "progress") == 0)
		return verb_progress(s);
	if (strcmp(verb, "resume") == 0 && c->argc == 3)
		return verb_resume(s, c->argv[2]);
	if (strcmp(verb, "list") == 0)
		return verb_list(s);
	if (strcmp(verb, "figures") == 0)
		return verb_figures(s);
	if (strcmp(verb, "start") == 0 && c->argc == 3)
		return verb_start(s, c->argv[2], true);
	if (strcmp(verb, "briefing") == 0) {
		const struct mission *m = mission_or_say(s);
		if (m == NULL)
			return CMD_ERROR;
		say_briefing(s, m);
		return CMD_OK;
	}
	if (strcmp(verb, "requirements") == 0)
		return verb_requirements(s);
	if (strcmp(verb, "changes") == 0)
		return verb_changes(s);
	if (strcmp(verb, "hint") == 0)
		return verb_hint(s);
	if (strcmp(verb, "submit") == 0)
		return verb_submit(s);
	if (strcmp(verb, "retry") == 0)
		return verb_retry(s);
	if (strcmp(verb, "check") == 0)
		return verb_check(s, c->argc - 2, c->argv + 2);
	if (strcmp(verb, "report") == 0 && c->argc == 3)
		return cmd_mission_report(s, c, c->argv[2]);
	if (strcmp(verb, "handin") == 0 && c->argc == 3)
		return cmd_mission_handin(s, c, c->argv[2]);
	if (strcmp(verb, "grade") == 0 && c->argc >= 4)
		return cmd_mission_grade(s, c, c->argv[2], c->argc - 3, c->argv + 3);
	session_errorf(s, "mission takes list, start ID, resume ID, briefing, "
	    "requirements, changes, hint, submit, retry, progress, check FILE..., "
	    "figures, "
	    "grade MISSION FILE..., handin FOLDER or report FOLDER; got "
	    "'%s'%s", verb, strcmp(verb, "start") == 0 ||
	    strcmp(verb, "grade") == 0 ? " with the wrong arguments" : "");
	return CMD_USAGE;
}
