/*
 * `mission grade MISSION FILE...`: a class's designs graded against
 * one mission in one call, in the order given (a folder's .json files in
 * name order), as text, one JSON document (numbers as numbers) or CSV
 * (RFC 4180, one row per design and requirement). A design that does not
 * load is a row with its error, never a missing row; the status is 0 when
 * every design was graded, passed or not, 1 when one could not be.
 *
 * `mission handin FOLDER` (and the teacher's `--setup`): the open mission
 * design and its record, written as a new file in a class's drop folder
 * (src/model/handin.h), graded the same way.
 */
#include <math.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "../mission/mission.h"
#include "../mission/require.h"
#include "../model/design_file.h"
#include "../model/fileio.h"
#include "../model/handin.h"
#include "../model/userdir.h"
#include "../model/xalloc.h"
#include "commands.h"
#include "flightrun.h"
#include "report.h"

#define GRADE_FILES_MAX 2000   /* designs in one call: a large class's */

/* The files to grade: each argument, a folder's .json files in name
 * order (not those below it, and not links: a hand-in folder's contents
 * are the students'). */
struct grade_files {
	int n;
	char *path[GRADE_FILES_MAX];   /* as given, for the rows */
	bool from_folder[GRADE_FILES_MAX];
};

static void add_file(struct grade_files *f, const char *path, bool folder)
{
	if (f->n >= GRADE_FILES_MAX)
		return;
	f->from_folder[f->n] = folder;
	f->path[f->n++] = xstrdup(path);
}

static void add_folder(struct grade_files *f, const char *dir)
{
	int got = fileio_json_files(dir, f->path + f->n, GRADE_FILES_MAX - f->n);

	if (got < 0) {
		add_file(f, dir, false);   /* its row says why */
		return;
	}
	for (int i = 0; i < got; i++)
		f->from_folder[f->n + i] = true;
	f->n += got;
}

/* The login of the file's owner, or its uid in digits; "" for none. */
static void owner_login(const char *path, char *buf, size_t size)
{
	struct stat st;
	struct passwd *pw;

	buf[0] = '\0';
	if (lstat(path, &st) != 0)
		return;
	if ((pw = getpwuid(st.st_uid)) != NULL)
		snprintf(buf, size, "%s", pw->pw_name);
	else
		snprintf(buf, size, "%lu", (unsigned long)st.st_uid);
}

/* One design's grade. */
struct graded {
	const char *path;
	char login[64];
	bool loaded;
	char error[1024];
	struct design d;
	struct req_result res[MISSION_REQUIREMENTS_MAX];
	char unknown[MISSION_REQUIREMENTS_MAX][300];
	int met;
	bool fair;
	char unfair[512];
	/* From a hand-in: what it says of itself, to set beside the file's
	 * owner and this rbt. */
	bool handin;
	char stated_login[64], version[32], mission[DESIGN_ID_SIZE];
	int predictions, predictions_right;   /* what it says the student
	                                       * predicted (`predict`) */
};

static void judge(const struct mission *m, const struct clmax_table *t,
    struct graded *g);

/* A design file, or a hand-in (`mission handin`'s file), whose design is
 * graded from the design it holds: the grade stored beside it is never
 * trusted. Its stated login and rbt version into g. */
static bool load_design_or_handin(const char *path, enum fileio_origin origin,
    struct graded *g)
{
	size_t len;
	char *text = fileio_read(path, origin, FILEIO_MAX_BYTES, &len, g->error,
	    sizeof g->error), *design;
	cJSON *root;
	const cJSON *format, *inner, *v;
	bool ok;

	if (text == NULL)
		return false;
	root = cJSON_ParseWithLength(text, len);
	format = cJSON_GetObjectItemCaseSensitive(root, "format");
	if (!cJSON_IsString(format) || strcmp(format->valuestring,
	    "rbt-handin") != 0) {
		cJSON_Delete(root);
		ok = design_parse(path, text, len, &g->d, g->error, sizeof g->error);
		free(text);
		return ok;
	}
	free(text);
	g->handin = true;
	if (cJSON_IsString(v = cJSON_GetObjectItemCaseSensitive(root, "login")))
		snprintf(g->stated_login, sizeof g->stated_login, "%s",
		    v->valuestring);
	if (cJSON_IsString(v = cJSON_GetObjectItemCaseSensitive(root,
	    "rbt_version")))
		snprintf(g->version, sizeof g->version, "%s", v->valuestring);
	if (cJSON_IsString(v = cJSON_GetObjectItemCaseSensitive(root,
	    "mission")))
		snprintf(g->mission, sizeof g->mission, "%s", v->valuestring);
	cJSON_ArrayForEach(v, cJSON_GetObjectItemCaseSensitive(root,
	    "predictions")) {
		g->predictions++;
		g->predictions_right += cJSON_IsTrue(
		    cJSON_GetObjectItemCaseSensitive(v, "right"));
	}
	inner = cJSON_GetObjectItemCaseSensitive(root, "design");
	if (!cJSON_IsObject(inner) || (design = cJSON_Print(inner)) == NULL) {
		cJSON_Delete(root);
		snprintf(g->error, sizeof g->error, "%.900s: design: a hand-in without "
		    "its design", path);
		return false;
	}
	cJSON_Delete(root);
	ok = design_parse(path, design, strlen(design), &g->d, g->error,
	    sizeof g->error);
	free(design);
	return ok;
}

static void grade_one(struct session *s, const struct mission *m,
    const struct clmax_table *t, const char *path, bool from_folder,
    struct graded *g)
{
	enum fileio_origin origin = FILEIO_FOUND;
	char file[4096];

	g->path = path;
	/* A folder's files are as found there; an argument may also name a
	 * design of the player's or a starter. */
	snprintf(file, sizeof file, "%s", path);
	g->loaded = from_folder || cmd_design_path(s, path, file, sizeof file,
	    &origin, g->error, sizeof g->error);
	if (g->loaded)
		g->loaded = load_design_or_handin(file, origin, g);
	owner_login(file, g->login, sizeof g->login);
	if (g->loaded)
		judge(m, t, g);
}

/* g's design judged against m: each requirement, and the allowed
 * changes. */
static void judge(const struct mission *m, const struct clmax_table *t,
    struct graded *g)
{
	g->error[0] = '\0';
	g->met = mission_judge(m, &g->d, t, g->res);
	for (int i = 0; i < m->n_requirements; i++)
		if (!g->res[i].known)
			cmd_requirement_unknown(&g->d, t, &m->requirements[i], &g->res[i],
			    g->unknown[i], sizeof g->unknown[i]);
	g->fair = mission_changes_allowed(m, &g->d, g->unfair, sizeof g->unfair);
}

static bool passed(const struct mission *m, const struct graded *g)
{
	return g->loaded && g->fair && g->met == m->n_requirements;
}

/* A requirement's bounds as numbers: low and high, NAN for none. */
static void bounds(const struct requirement *q, double *low, double *high)
{
	*low = q->compare == REQ_AT_MOST ? NAN : q->value;
	*high = q->compare == REQ_AT_LEAST ? NAN : q->compare == REQ_BETWEEN ?
	    q->value2 : q->value;
}

/* --- CSV (RFC 4180) ------------------------------------------------------ */

/* A text cell: quoted when it holds a comma, a quote or a line break, and
 * when it begins as a formula would (= + - @), with a ' before it so a
 * spreadsheet shows it as text. */
static void csv_text(char *buf, size_t size, const char *text)
{
	bool formula = strchr("=+-@", text[0]) != NULL && text[0] != '\0';
	bool quote = formula || strpbrk(text, ",\"\r\n") != NULL;
	size_t n = strlen(buf);

	if (quote && n + 1 < size)
		buf[n++] = '"';
	if (formula && n + 1 < size)
		buf[n++] = '\'';
	for (const char *p = text; *p != '\0' && n + 2 < size; p++) {
		if (*p == '"')
			buf[n++] = '"';
		buf[n++] = *p;
	}
	if (quote && n + 1 < size)
		buf[n++] = '"';
	buf[n] = '\0';
}

static void csv_number(char *buf, size_t size, double v)
{
	size_t n = strlen(buf);

	if (isfinite(v))
		snprintf(buf + n, size - n, "%.10g", v);
}

static void csv_comma(char *buf, size_t size)
{
	size_t n = strlen(buf);

	if (n + 1 < size) {
		buf[n] = ',';
		buf[n + 1] = '\0';
	}
}

static void csv_row(struct session *s, const char *file, const char *login,
    const char *design, const char *mission, const char *requirement,
    double value, double low, double high, const char *met,
    const char *error, const char *stamp)
{
	char row[4096] = "";
	const size_t n = sizeof row;

	csv_text(row, n, file);
	csv_comma(row, n);
	csv_text(row, n, login);
	csv_comma(row, n);
	csv_text(row, n, design);
	csv_comma(row, n);
	csv_text(row, n, mission);
	csv_comma(row, n);
	csv_text(row, n, requirement);
	csv_comma(row, n);
	csv_number(row, n, value);
	csv_comma(row, n);
	csv_number(row, n, low);
	csv_comma(row, n);
	csv_number(row, n, high);
	csv_comma(row, n);
	csv_text(row, n, met);
	csv_comma(row, n);
	csv_text(row, n, error);
	csv_comma(row, n);
	csv_text(row, n, RBT_VERSION);
	csv_comma(row, n);
	csv_text(row, n, stamp);
	session_put_data(s, row);
}

static void grade_csv(struct session *s, const struct mission *m,
    const struct graded *g, const char *stamp)
{
	if (!g->loaded) {
		csv_row(s, g->path, g->login, "", m->id, "", NAN, NAN, NAN, "false",
		    g->error, stamp);
		return;
	}
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		double low, high;
		bounds(q, &low, &high);
		csv_row(s, g->path, g->login, g->d.name, m->id, q->id,
		    g->res[i].known ? g->res[i].value : NAN, low, high,
		    g->res[i].met ? "true" : "false", g->res[i].known ? "" :
		    g->unknown[i], stamp);
	}
	csv_row(s, g->path, g->login, g->d.name, m->id, "allowed_changes", NAN,
	    NAN, NAN, g->fair ? "true" : "false", g->fair ? "" : g->unfair,
	    stamp);
}

/* --- JSON and text -------------------------------------------------------- */

cJSON *cmd_json_number(double v)
{
	return isfinite(v) ? cJSON_CreateNumber(v) : cJSON_CreateNull();
}

static cJSON *grade_json(const struct mission *m, const struct graded *g)
{
	cJSON *o = cJSON_CreateObject(), *list;

	cJSON_AddStringToObject(o, "file", g->path);
	cJSON_AddStringToObject(o, "login", g->login);
	cJSON_AddBoolToObject(o, "loaded", g->loaded);
	if (!g->loaded) {
		cJSON_AddNullToObject(o, "design");
		cJSON_AddStringToObject(o, "error", g->error);
		cJSON_AddBoolToObject(o, "passed", false);
		return o;
	}
	cJSON_AddStringToObject(o, "design", g->d.name);
	cJSON_AddNullToObject(o, "error");
	cJSON_AddBoolToObject(o, "passed", passed(m, g));
	cJSON_AddNumberToObject(o, "met", g->met);
	cJSON_AddBoolToObject(o, "within_allowed_changes", g->fair);
	if (!g->fair)
		cJSON_AddStringToObject(o, "not_allowed", g->unfair);
	if (m->budget_changes >= 0 || isfinite(m->budget_added_mass_kg)) {
		struct mission_spent sp;
		mission_budget_spent(m, &g->d, &sp);
		if (m->budget_changes >= 0) {
			cJSON_AddNumberToObject(o, "changes_made", sp.changes);
			cJSON_AddNumberToObject(o, "changes_budget", m->budget_changes);
		}
		if (isfinite(m->budget_added_mass_kg)) {
			cJSON_AddNumberToObject(o, "added_mass_kg", sp.added_mass_kg);
			cJSON_AddNumberToObject(o, "added_mass_budget_kg",
			    m->budget_added_mass_kg);
		}
	}
	list = cJSON_AddArrayToObject(o, "requirements");
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		cJSON *r = cJSON_CreateObject();
		double low, high;
		bounds(q, &low, &high);
		cJSON_AddStringToObject(r, "id", q->id);
		cJSON_AddStringToObject(r, "figure", mission_figure_key(q->figure));
		cJSON_AddItemToObject(r, "value", cmd_json_number(g->res[i].known ?
		    g->res[i].value : NAN));
		cJSON_AddItemToObject(r, "low", cmd_json_number(low));
		cJSON_AddItemToObject(r, "high", cmd_json_number(high));
		cJSON_AddBoolToObject(r, "met", g->res[i].met);
		if (!g->res[i].known)
			cJSON_AddStringToObject(r, "not_found", g->unknown[i]);
		cJSON_AddItemToArray(list, r);
	}
	return o;
}

static void grade_text(struct report *r, const struct mission *m,
    const struct graded *g)
{
	char heading[4400], line[1200], value[64], bound[256];

	snprintf(heading, sizeof heading, "%s%s%s%s", g->path, g->login[0] ?
	    " (" : "", g->login, g->login[0] ? ")" : "");
	report_group(r, NULL, heading);
	if (!g->loaded) {
		report_note(r, "not graded", g->error);
		return;
	}
	snprintf(line, sizeof line, "%s: %d of %d met%s", passed(m, g) ?
	    "passed" : "not passed", g->met, m->n_requirements, g->fair ? "" :
	    ", and outside the allowed changes");
	report_note(r, g->d.name, line);
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		cmd_requirement_bound(r, q, bound, sizeof bound);
		if (g->res[i].known)
			cmd_requirement_value(r, q, g->res[i].value, value,
			    sizeof value);
		snprintf(line, sizeof line, "%s %s, needs %s: %s",
		    mission_figure_label(q->figure), g->res[i].known ? value :
		    "cannot be found", bound, g->res[i].met ? "met" : "NOT MET");
		if (!g->res[i].known)
			snprintf(line + strlen(line), sizeof line - strlen(line),
			    " (%s)", g->unknown[i]);
		report_note(r, q->id, line);
	}
	if (!g->fair)
		report_note(r, "allowed changes", g->unfair);
}

enum cmd_status cmd_mission_grade(struct session *s, const struct cmd_call *c,
    const char *which, int n, char **args)
{
	static struct grade_files files;
	static struct graded g;
	struct mission *m = cmd_mission_find(s, which);
	const struct clmax_table *t;
	const char *note;
	bool csv = cmd_given(c, "csv"), json = session_json(s);
	struct report *r = NULL;
	cJSON *list = NULL;
	char stamp[32], title[600];
	int failed = 0;
	time_t now = time(NULL);
	struct tm tm;

	if (m == NULL)
		return CMD_ERROR;
	if ((t = session_clmax(s, &note)) == NULL) {
		session_errorf(s, "the section table is missing, so nothing can be "
		    "graded: %s", note);
		free(m);
		return CMD_ERROR;
	}
	if (csv && json) {
		session_errorf(s, "mission grade answers in --csv or --json, not "
		    "both");
		free(m);
		return CMD_USAGE;
	}
	gmtime_r(&now, &tm);
	strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &tm);
	files.n = 0;
	for (int i = 0; i < n; i++) {
		struct stat st;
		if (stat(args[i], &st) == 0 && S_ISDIR(st.st_mode))
			add_folder(&files, args[i]);
		else
			add_file(&files, args[i], false);
	}
	if (csv) {
		session_put_data(s, "file,login,design,mission,requirement,value,"
		    "low,high,met,error,rbt_version,graded_at");
	} else {
		snprintf(title, sizeof title, "%s (%s), %d design%s graded:",
		    m->title, m->id, files.n, files.n == 1 ? "" : "s");
		r = report_begin(s, title);
		report_string(r, "mission", "mission", m->id);
		report_string(r, "rbt_version", "rbt version", RBT_VERSION);
		report_string(r, "graded_at", "graded at", stamp);
		list = cJSON_CreateArray();
	}
	for (int i = 0; i < files.n; i++) {
		memset(&g, 0, sizeof g);
		grade_one(s, m, t, files.path[i], files.from_folder[i], &g);
		failed += !g.loaded;
		if (csv)
			grade_csv(s, m, &g, stamp);
		else if (json)
			cJSON_AddItemToArray(list, grade_json(m, &g));
		else
			grade_text(r, m, &g);
	}
	if (r != NULL) {
		report_json(r, "designs", list);
		if (failed > 0)
			report_warning(r, "%d of %d design%s could not be graded: %s "
			    "says why", failed, files.n, files.n == 1 ? "" : "s",
			    failed == 1 ? "its row" : "their rows");
		report_end(r);
	}
	for (int i = 0; i < files.n; i++)
		free(files.path[i]);
	free(m);
	return failed > 0 ? CMD_ERROR : CMD_OK;
}

/* --- Hand-in --------------------------------------------------------------- */

/* The flight's record for the hand-in, or NULL when none of this mission's
 * design was flown: how it ended, and each flown requirement's verdict. */
static cJSON *flight_record(struct session *s, const struct mission *m)
{
	const struct flight_run *r = session_flight(s);
	cJSON *o, *list;
	char why[300];

	if (r == NULL)
		return NULL;
	o = cJSON_CreateObject();
	cJSON_AddStringToObject(o, "design", r->design.name);
	cJSON_AddStringToObject(o, "ended", flightrun_ending(r, why, sizeof why));
	cJSON_AddNumberToObject(o, "time_s", r->sim.s.t_s);
	cJSON_AddItemToObject(o, "liftoff_distance_m", cmd_json_number(
	    r->liftoff_seen ? r->liftoff_x_m : NAN));
	cJSON_AddNumberToObject(o, "max_height_m", r->max_altitude_m -
	    r->sim.field_elevation_m);
	cJSON_AddNumberToObject(o, "field_elevation_m", r->sim.field_elevation_m);
	cJSON_AddNumberToObject(o, "isa_offset_k", r->sim.isa_offset_k);
	cJSON_AddNumberToObject(o, "wind_m_s", r->sim.wind_mps);
	list = cJSON_AddArrayToObject(o, "requirements");
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		enum flown_verdict k;
		cJSON *v;
		double value;
		if (!mission_in_flight(q->figure))
			continue;
		k = flightrun_requirement(r, q, &value, why, sizeof why);
		v = cJSON_CreateObject();
		cJSON_AddStringToObject(v, "id", q->id);
		cJSON_AddStringToObject(v, "verdict", k == FLOWN_MET ? "met" :
		    k == FLOWN_FAILED ? "failed" : k == FLOWN_ELSEWHERE ?
		    "not at its conditions" : "not decided");
		cJSON_AddItemToObject(v, "value", cmd_json_number(value));
		cJSON_AddItemToArray(list, v);
	}
	return o;
}

/* The hand-in's document: who, when, the mission, the design as saved,
 * its grade as `mission grade --json` gives it, and the flight. */
static char *handin_text(struct session *s, const struct mission *m,
    const struct graded *g, const char *stamp)
{
	cJSON *root = cJSON_CreateObject(), *flight;
	char login[64], *design = design_to_text(&g->d), *text;

	handin_login(login, sizeof login);
	cJSON_AddStringToObject(root, "format", "rbt-handin");
	cJSON_AddNumberToObject(root, "version", 1);
	cJSON_AddStringToObject(root, "rbt_version", RBT_VERSION);
	cJSON_AddStringToObject(root, "handed_in_at", stamp);
	cJSON_AddStringToObject(root, "login", login);
	cJSON_AddNumberToObject(root, "uid", (double)getuid());
	cJSON_AddStringToObject(root, "mission", m->id);
	cJSON_AddStringToObject(root, "mission_title", m->title);
	cJSON_AddItemToObject(root, "design", design != NULL ?
	    cJSON_Parse(design) : cJSON_CreateNull());
	cJSON_AddItemToObject(root, "grade", grade_json(m, g));
	flight = flight_record(s, m);
	cJSON_AddItemToObject(root, "flight", flight != NULL ? flight :
	    cJSON_CreateNull());
	{
		double now[SESSION_PREDICTIONS_MAX];
		cmd_predictions_now(s, session_design(s), now);
		cJSON_AddItemToObject(root, "predictions", cmd_predictions_json(s,
		    now));
	}
	free(design);
	text = cJSON_Print(root);
	cJSON_Delete(root);
	return text;
}

enum cmd_status cmd_mission_handin(struct session *s, const struct cmd_call *c,
    const char *dir)
{
	static struct graded g;
	const struct mission *m = session_mission(s);
	const struct design *d = session_design(s);
	const struct clmax_table *t;
	const char *note;
	char err[4200], name[512], stamp[32], *text;
	time_t now = time(NULL);
	struct tm tm;
	bool ok;

	if (cmd_given(c, "setup")) {
		if (!handin_setup(dir, cmd_text(c, "group"), err, sizeof err)) {
			session_errorf(s, "%s", err);
			return CMD_ERROR;
		}
		session_printf(s, "%s is the class's drop folder (mode %s): students "
		    "hand in with 'mission handin %s', and can neither list it nor "
		    "change what another wrote. Your home must let them through to "
		    "it (chmod 711 ~). 'mission report %s' grades what is there.",
		    dir, cmd_given(c, "group") ? "3730" : "1733", dir, dir);
		return CMD_OK;
	}
	if (m == NULL || d == NULL) {
		session_errorf(s, "no mission is on: 'mission start ID', fix it, "
		    "then hand it in");
		return CMD_ERROR;
	}
	if ((t = session_clmax(s, &note)) == NULL) {
		session_errorf(s, "the section table is missing, so it cannot be "
		    "graded: %s", note);
		return CMD_ERROR;
	}
	memset(&g, 0, sizeof g);
	g.d = *d;
	g.loaded = true;
	g.path = "(handed in)";
	handin_login(g.login, sizeof g.login);
	judge(m, t, &g);
	gmtime_r(&now, &tm);
	strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &tm);
	if ((text = handin_text(s, m, &g, stamp)) == NULL) {
		session_errorf(s, "the hand-in could not be written out");
		return CMD_ERROR;
	}
	ok = handin_write(dir, m->id, text, strlen(text), name, sizeof name, err,
	    sizeof err);
	free(text);
	if (!ok) {
		session_errorf(s, "not handed in: %s", err);
		return CMD_ERROR;
	}
	session_printf(s, "Handed in to %s as %s: %d of %d requirements met%s "
	    "(the teacher grades it again from the design).", dir, name, g.met,
	    m->n_requirements, g.fair ? "" : ", outside the allowed changes");
	return CMD_OK;
}

/* --- The class report ------------------------------------------------------ */

#define REPORT_MISSIONS_MAX 64
#define REPORT_STUDENTS_MAX 500

/* One student's results on one mission, over their hand-ins. */
struct attempt_sum {
	int attempts;
	bool passed;
	int best_met;
	double best[MISSION_REQUIREMENTS_MAX];   /* each requirement's best */
	bool flagged;           /* a hand-in whose stated login or rbt
	                         * version is not what it should be */
	int predictions, predictions_right;   /* the latest hand-in's */
};

struct class_report {
	int n_missions, n_students;
	struct mission *missions[REPORT_MISSIONS_MAX];
	char students[REPORT_STUDENTS_MAX][64];
	struct attempt_sum sums[REPORT_STUDENTS_MAX][REPORT_MISSIONS_MAX];
	int files, refused;
};

/* Copies the hand-in at path into the teacher's own folder copies (once:
 * a student who rewrites the file later does not change what was kept);
 * the copy's path into copy. */
static bool keep_copy(const char *path, const char *copies, char *copy,
    size_t size, char *err, size_t err_size)
{
	const char *base = strrchr(path, '/');
	struct stat st;
	size_t len;
	char *text;
	bool ok;

	snprintf(copy, size, "%s/%s", copies, base != NULL ? base + 1 : path);
	if (lstat(copy, &st) == 0)
		return true;
	if ((text = fileio_read(path, FILEIO_FOUND, FILEIO_MAX_BYTES, &len, err,
	    err_size)) == NULL)
		return false;
	ok = fileio_write_atomic(copy, text, len, FILEIO_PRIVATE, err, err_size);
	free(text);
	return ok;
}

static int student_index(struct class_report *c, const char *login)
{
	for (int i = 0; i < c->n_students; i++)
		if (strcmp(c->students[i], login) == 0)
			return i;
	if (c->n_students >= REPORT_STUDENTS_MAX)
		return -1;
	snprintf(c->students[c->n_students], sizeof c->students[0], "%s", login);
	for (int k = 0; k < REPORT_MISSIONS_MAX; k++)
		for (int q = 0; q < MISSION_REQUIREMENTS_MAX; q++)
			c->sums[c->n_students][k].best[q] = NAN;
	return c->n_students++;
}

static int mission_index(struct session *s, struct class_report *c,
    const char *id)
{
	for (int i = 0; i < c->n_missions; i++)
		if (strcmp(c->missions[i]->id, id) == 0)
			return i;
	if (c->n_missions >= REPORT_MISSIONS_MAX ||
	    (c->missions[c->n_missions] = cmd_mission_find(s, id)) == NULL)
		return -1;
	return c->n_missions++;
}

/* The better of two values for requirement q: the lower for an at_most,
 * the higher for an at_least, the nearer the middle for a between. */
static double better(const struct requirement *q, double a, double b)
{
	if (!isfinite(a))
		return b;
	if (!isfinite(b))
		return a;
	if (q->compare == REQ_AT_MOST)
		return fmin(a, b);
	if (q->compare == REQ_AT_LEAST)
		return fmax(a, b);
	return fabs(a - 0.5 * (q->value + q->value2)) <=
	    fabs(b - 0.5 * (q->value + q->value2)) ? a : b;
}

static void add_attempt(struct class_report *c, int st, int mi,
    const struct graded *g)
{
	const struct mission *m = c->missions[mi];
	struct attempt_sum *a = &c->sums[st][mi];

	a->attempts++;
	a->passed |= passed(m, g);
	a->predictions = g->predictions;
	a->predictions_right = g->predictions_right;
	a->flagged |= strcmp(g->stated_login, c->students[st]) != 0 ||
	    strcmp(g->version, RBT_VERSION) != 0;
	if (g->met > a->best_met)
		a->best_met = g->met;
	for (int q = 0; q < m->n_requirements; q++)
		if (g->res[q].known)
			a->best[q] = better(&m->requirements[q], a->best[q],
			    g->res[q].value);
}

static const char *sum_words(const struct mission *m,
    const struct attempt_sum *a, char *buf, size_t size)
{
	if (a->attempts == 0)
		snprintf(buf, size, "none");
	else
		snprintf(buf, size, "%s, %d attempt%s%s", a->passed ? "passed" :
		    "not passed", a->attempts, a->attempts == 1 ? "" : "s",
		    a->flagged ? ", FLAGGED" : "");
	(void)m;
	return buf;
}

static void report_class_csv(struct session *s, const struct class_report *c)
{
	char row[8192] = "", words[128];

	csv_text(row, sizeof row, "login");
	for (int k = 0; k < c->n_missions; k++) {
		csv_comma(row, sizeof row);
		csv_text(row, sizeof row, c->missions[k]->id);
	}
	session_put_data(s, row);
	for (int i = 0; i < c->n_students; i++) {
		row[0] = '\0';
		csv_text(row, sizeof row, c->students[i]);
		for (int k = 0; k < c->n_missions; k++) {
			csv_comma(row, sizeof row);
			csv_text(row, sizeof row, sum_words(c->missions[k],
			    &c->sums[i][k], words, sizeof words));
		}
		session_put_data(s, row);
	}
}

static cJSON *class_json(const struct class_report *c)
{
	cJSON *list = cJSON_CreateArray();

	for (int i = 0; i < c->n_students; i++) {
		cJSON *st = cJSON_CreateObject(), *ms;
		cJSON_AddStringToObject(st, "login", c->students[i]);
		ms = cJSON_AddArrayToObject(st, "missions");
		for (int k = 0; k < c->n_missions; k++) {
			const struct mission *m = c->missions[k];
			const struct attempt_sum *a = &c->sums[i][k];
			cJSON *o, *best;
			if (a->attempts == 0)
				continue;
			o = cJSON_CreateObject();
			cJSON_AddStringToObject(o, "mission", m->id);
			cJSON_AddNumberToObject(o, "attempts", a->attempts);
			cJSON_AddBoolToObject(o, "passed", a->passed);
			cJSON_AddNumberToObject(o, "best_met", a->best_met);
			cJSON_AddBoolToObject(o, "flagged", a->flagged);
			cJSON_AddNumberToObject(o, "predictions", a->predictions);
			cJSON_AddNumberToObject(o, "predictions_right",
			    a->predictions_right);
			best = cJSON_AddObjectToObject(o, "best");
			for (int q = 0; q < m->n_requirements; q++)
				cJSON_AddItemToObject(best, m->requirements[q].id,
				    cmd_json_number(a->best[q]));
			cJSON_AddItemToArray(ms, o);
		}
		cJSON_AddItemToArray(list, st);
	}
	return list;
}

static void report_class_text(struct report *r, const struct class_report *c)
{
	char words[128], line[1024], v[64];

	for (int i = 0; i < c->n_students; i++) {
		report_group(r, NULL, c->students[i]);
		for (int k = 0; k < c->n_missions; k++) {
			const struct mission *m = c->missions[k];
			const struct attempt_sum *a = &c->sums[i][k];
			size_t n;
			if (a->attempts == 0)
				continue;
			snprintf(line, sizeof line, "%s; at best %d of %d met",
			    sum_words(m, a, words, sizeof words), a->best_met,
			    m->n_requirements);
			if (a->predictions > 0) {
				n = strlen(line);
				snprintf(line + n, sizeof line - n, "; predicted %d right "
				    "of %d", a->predictions_right, a->predictions);
			}
			for (int q = 0; q < m->n_requirements; q++) {
				if (!isfinite(a->best[q]))
					continue;
				cmd_requirement_value(r, &m->requirements[q], a->best[q], v,
				    sizeof v);
				n = strlen(line);
				snprintf(line + n, sizeof line - n, "; best %s %s",
				    m->requirements[q].id, v);
			}
			report_note(r, m->id, line);
		}
	}
}

/* The requirement of m that key names (its id or its figure), or -1. */
static int requirement_named(const struct mission *m, const char *key)
{
	for (int q = 0; q < m->n_requirements; q++)
		if (strcmp(m->requirements[q].id, key) == 0 ||
		    strcmp(mission_figure_key(m->requirements[q].figure), key) == 0)
			return q;
	return -1;
}

/* Mission mi's students with a value of requirement q, best first, into
 * order; how many. */
static int ranked(const struct class_report *c, int mi, int q, int *order)
{
	const struct requirement *rq = &c->missions[mi]->requirements[q];
	int n = 0;

	for (int i = 0; i < c->n_students; i++) {
		double v = c->sums[i][mi].best[q];
		int k;
		if (c->sums[i][mi].attempts == 0 || !isfinite(v))
			continue;
		/* Insertion: the class is small, and ties keep login order. */
		for (k = n; k > 0; k--) {
			double w = c->sums[order[k - 1]][mi].best[q];
			if (better(rq, w, v) == w)
				break;
			order[k] = order[k - 1];
		}
		order[k] = i;
		n++;
	}
	return n;
}

/* `--rank KEY`: a leaderboard per mission that has the requirement, as
 * text and JSON, or CSV rows (mission, rank, login, requirement, value in
 * SI); false when no mission has it. */
static bool report_ranking(struct session *s, struct report *r,
    const struct class_report *c, const char *key)
{
	static int order[REPORT_STUDENTS_MAX];
	cJSON *list = cJSON_CreateArray();
	char label[96], v[64], row[1024];
	bool any = false;

	for (int mi = 0; mi < c->n_missions; mi++) {
		const struct mission *m = c->missions[mi];
		int q = requirement_named(m, key), n;
		cJSON *o, *rows;
		if (q < 0)
			continue;
		if (r == NULL && !any)
			session_put_data(s, "mission,rank,login,requirement,value");
		any = true;
		n = ranked(c, mi, q, order);
		o = cJSON_CreateObject();
		cJSON_AddStringToObject(o, "mission", m->id);
		cJSON_AddStringToObject(o, "requirement", m->requirements[q].id);
		rows = cJSON_AddArrayToObject(o, "students");
		if (r != NULL) {
			snprintf(row, sizeof row, "%s, ranked by %s (%s), best first",
			    m->id, m->requirements[q].id,
			    mission_figure_label(m->requirements[q].figure));
			report_group(r, NULL, row);
		}
		for (int k = 0; k < n; k++) {
			double best = c->sums[order[k]][mi].best[q];
			cJSON *e = cJSON_CreateObject();
			cJSON_AddNumberToObject(e, "rank", k + 1);
			cJSON_AddStringToObject(e, "login", c->students[order[k]]);
			cJSON_AddNumberToObject(e, "value", best);
			cJSON_AddItemToArray(rows, e);
			if (r != NULL) {
				snprintf(label, sizeof label, "%d. %s", k + 1,
				    c->students[order[k]]);
				cmd_requirement_value(r, &m->requirements[q], best, v,
				    sizeof v);
				report_note(r, label, v);
				continue;
			}
			row[0] = '\0';
			csv_text(row, sizeof row, m->id);
			snprintf(row + strlen(row), sizeof row - strlen(row), ",%d,",
			    k + 1);
			csv_text(row, sizeof row, c->students[order[k]]);
			csv_comma(row, sizeof row);
			csv_text(row, sizeof row, m->requirements[q].id);
			snprintf(row + strlen(row), sizeof row - strlen(row), ",%.17g",
			    best);
			session_put_data(s, row);
		}
		cJSON_AddItemToArray(list, o);
	}
	if (r != NULL)
		report_json(r, "ranking", list);
	else
		cJSON_Delete(list);
	return any;
}

enum cmd_status cmd_mission_report(struct session *s, const struct cmd_call *c,
    const char *dir)
{
	static struct class_report cr;
	static struct grade_files files;
	static struct graded g;
	const struct clmax_table *t;
	const char *note, *base = strrchr(dir, '/');
	char copies[4096], sub[600], err[4200], copy[4600], title[4200];
	bool csv = cmd_given(c, "csv"), json = session_json(s);
	const char *rank = cmd_text(c, "rank");
	struct report *r = NULL;

	if ((t = session_clmax(s, &note)) == NULL) {
		session_errorf(s, "the section table is missing, so nothing can be "
		    "graded: %s", note);
		return CMD_ERROR;
	}
	if (csv && json) {
		session_errorf(s, "mission report answers in --csv or --json, not "
		    "both");
		return CMD_USAGE;
	}
	{
		struct stat st;
		if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
			session_errorf(s, "%s: %s", dir, stat(dir, &st) != 0 ?
			    "no such folder" : "not a folder: give the drop folder");
			return CMD_ERROR;
		}
	}
	/* The teacher's own copies, one folder per drop folder. */
	snprintf(sub, sizeof sub, "collected/%s", base != NULL && base[1] ?
	    base + 1 : dir);
	if (!userdir_make(sub, copies, sizeof copies, err, sizeof err)) {
		session_errorf(s, "no folder of yours to keep the copies in: %s", err);
		return CMD_ERROR;
	}
	for (int i = 0; i < cr.n_missions; i++)
		free(cr.missions[i]);
	memset(&cr, 0, sizeof cr);
	files.n = 0;
	add_folder(&files, dir);
	if (!csv)
		r = report_begin(s, dir);   /* titled once the class is counted */
	for (int i = 0; i < files.n; i++) {
		int st, mi;
		memset(&g, 0, sizeof g);
		cr.files++;
		owner_login(files.path[i], g.login, sizeof g.login);
		if (!keep_copy(files.path[i], copies, copy, sizeof copy, err,
		    sizeof err) || !(g.loaded = load_design_or_handin(copy,
		    FILEIO_OWN, &g)) || !g.handin) {
			cr.refused++;
			if (r != NULL)
				report_warning(r, "%s: not graded: %s", files.path[i],
				    g.loaded || g.error[0] == '\0' ? "not a hand-in" :
				    g.error[0] ? g.error : err);
			continue;
		}
		if ((mi = mission_index(s, &cr, g.mission)) < 0 ||
		    (st = student_index(&cr, g.login)) < 0) {
			cr.refused++;
			if (r != NULL)
				report_warning(r, "%s: not graded: no mission '%s' here",
				    files.path[i], g.mission);
			continue;
		}
		judge(cr.missions[mi], t, &g);
		add_attempt(&cr, st, mi, &g);
	}
	for (int i = 0; i < files.n; i++)
		free(files.path[i]);
	if (csv && rank != NULL) {
		if (!report_ranking(s, NULL, &cr, rank)) {
			session_errorf(s, "no mission in %s has a requirement '%s' (its "
			    "id or its figure)", dir, rank);
			return CMD_ERROR;
		}
		return cr.refused > 0 ? CMD_ERROR : CMD_OK;
	}
	if (csv) {
		report_class_csv(s, &cr);
		return cr.refused > 0 ? CMD_ERROR : CMD_OK;
	}
	snprintf(title, sizeof title, "The class in %s: %d hand-in%s from %d "
	    "student%s, graded again here (copies kept in %s):", dir, cr.files,
	    cr.files == 1 ? "" : "s", cr.n_students, cr.n_students == 1 ? "" :
	    "s", copies);
	report_set_title(r, title);
	report_string(r, "folder", "folder", dir);
	report_string(r, "copies", "copies", copies);
	report_string(r, "rbt_version", "rbt version", RBT_VERSION);
	report_class_text(r, &cr);
	report_json(r, "students", class_json(&cr));
	if (rank != NULL && !report_ranking(s, r, &cr, rank))
		report_warning(r, "no mission here has a requirement '%s' (its id "
		    "or its figure) to rank by", rank);
	report_end(r);
	return cr.refused > 0 ? CMD_ERROR : CMD_OK;
}
