/*
 * `mission grade MISSION FILE|FOLDER...`: a class's designs graded against
 * one mission in one call, in the order given (a folder's .json files in
 * name order), as text, one JSON document (numbers as numbers) or CSV
 * (RFC 4180, one row per design and requirement). A design that does not
 * load is a row with its error, never a missing row; the status is 0 when
 * every design was graded, passed or not, 1 when one could not be.
 */
#include <dirent.h>
#include <math.h>
#include <pwd.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <cjson/cJSON.h>

#include "../mission/mission.h"
#include "../mission/require.h"
#include "../model/design_file.h"
#include "../model/xalloc.h"
#include "commands.h"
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

static int by_name(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

static void add_file(struct grade_files *f, const char *path, bool folder)
{
	if (f->n >= GRADE_FILES_MAX)
		return;
	f->from_folder[f->n] = folder;
	f->path[f->n++] = xstrdup(path);
}

static void add_folder(struct grade_files *f, const char *dir)
{
	DIR *d = opendir(dir);
	struct dirent *e;
	int first = f->n;

	if (d == NULL) {
		add_file(f, dir, false);   /* its row says why */
		return;
	}
	while ((e = readdir(d)) != NULL) {
		size_t len = strlen(e->d_name);
		char path[4096];
		if (e->d_name[0] == '.' || len < 6 ||
		    strcmp(e->d_name + len - 5, ".json") != 0)
			continue;
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		add_file(f, path, true);
	}
	closedir(d);
	qsort(f->path + first, (size_t)(f->n - first), sizeof f->path[0],
	    by_name);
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
};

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
		g->loaded = design_load_from(file, origin, &g->d, g->error,
		    sizeof g->error);
	owner_login(file, g->login, sizeof g->login);
	if (!g->loaded)
		return;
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

static cJSON *number_or_null(double v)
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
		cJSON_AddItemToObject(r, "value", number_or_null(g->res[i].known ?
		    g->res[i].value : NAN));
		cJSON_AddItemToObject(r, "low", number_or_null(low));
		cJSON_AddItemToObject(r, "high", number_or_null(high));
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
