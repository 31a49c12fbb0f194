/* Unsaved work kept across a stop from outside: see recovery.h. */
#include "recovery.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "../mission/mission.h"
#include "../model/design_file.h"
#include "../model/fileio.h"
#include "../model/msg.h"
#include "../model/userdir.h"
#include "../model/xalloc.h"
#include "session.h"

#define FORMAT_NAME "rbt-recovery"
#define FORMAT_VERSION 1
/* A design, its file's path and a few words: a design's limit and room. */
#define RECOVERY_MAX_BYTES (DESIGN_FILE_MAX_BYTES + 16384)

/* $XDG_STATE_HOME/rbt/recovery, made when make is set. */
static bool folder(bool make, char *dir, size_t size, char *err,
    size_t err_size)
{
	if (!userdir_state_path("recovery", dir, size))
		return msg_fail(err, err_size, "no folder for the recovery file: "
		    "set HOME or XDG_STATE_HOME");
	return !make || fileio_make_dirs(dir, err, err_size);
}

/* The file's text: the wrapper with the design inside; NULL when out of
 * memory. */
static char *recovery_text(struct session *s, const char *why,
    const char *kept_at)
{
	const struct mission *m = session_mission(s);
	char *design_text = design_to_text(session_design(s)), *text = NULL;
	cJSON *root = cJSON_CreateObject();
	cJSON *design = design_text != NULL ? cJSON_Parse(design_text) : NULL;

	free(design_text);
	if (root != NULL && design != NULL &&
	    cJSON_AddStringToObject(root, "format", FORMAT_NAME) &&
	    cJSON_AddNumberToObject(root, "version", FORMAT_VERSION) &&
	    cJSON_AddStringToObject(root, "kept_at", kept_at) &&
	    cJSON_AddStringToObject(root, "why", why) &&
	    cJSON_AddStringToObject(root, "path", session_design_path(s)) &&
	    cJSON_AddStringToObject(root, "mission", m != NULL ? m->id : "") &&
	    cJSON_AddItemToObject(root, "design", design)) {
		design = NULL;     /* root owns it now */
		text = cJSON_Print(root);
	}
	cJSON_Delete(design);
	cJSON_Delete(root);
	return text;
}

bool recovery_keep(struct session *s, const char *why, char *file,
    size_t file_size, char *err, size_t err_size)
{
	char dir[4096], stamp[32], kept_at[32], *text;
	time_t now = time(NULL);
	struct tm tm;
	bool ok;

	file[0] = '\0';
	err[0] = '\0';
	if (session_design(s) == NULL || !session_design_dirty(s) ||
	    session_read_only(s))
		return false;
	if (!folder(true, dir, sizeof dir, err, err_size))
		return false;
	gmtime_r(&now, &tm);
	strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
	strftime(kept_at, sizeof kept_at, "%Y-%m-%d %H:%M UTC", &tm);
	/* The time first, so names sort by it; the process id keeps two
	 * games stopped in the same second apart, and a count two keeps of
	 * one game. */
	for (int k = 0; ; k++) {
		int n = k == 0 ? snprintf(file, file_size, "%s/%s-%ld.json", dir,
		    stamp, (long)getpid()) : snprintf(file, file_size,
		    "%s/%s-%ld-%d.json", dir, stamp, (long)getpid(), k);
		if (n < 0 || (size_t)n >= file_size)
			return msg_fail(err, err_size, "%s: path too long", dir);
		if (access(file, F_OK) != 0)
			break;
	}
	text = recovery_text(s, why, kept_at);
	if (text == NULL)
		return msg_fail(err, err_size, "%s: out of memory", file);
	ok = fileio_write_atomic(file, text, strlen(text), err, err_size);
	cJSON_free(text);
	if (!ok)
		file[0] = '\0';
	return ok;
}

void recovery_keep_on_stop(struct session *s, int sig, char *msg,
    size_t size)
{
	const char *why = sig == SIGHUP ? "hang-up" : sig == SIGTERM ?
	    "SIGTERM" : sig == SIGINT ? "SIGINT" : "terminal lost";
	char file[4200], err[4400];

	msg[0] = '\0';
	if (recovery_keep(s, why, file, sizeof file, err, sizeof err))
		snprintf(msg, size, "rbt: stopped (%s). '%s' had unsaved changes: "
		    "they are kept in %s, and 'recover' opens them at the next "
		    "start.", why, session_design(s)->name, file);
	else if (err[0] != '\0')
		snprintf(msg, size, "rbt: stopped (%s). The unsaved changes to "
		    "'%s' could not be kept: %s", why, session_design(s)->name, err);
}

static int newest_first(const void *a, const void *b)
{
	return strcmp(*(char *const *)b, *(char *const *)a);
}

int recovery_list(char **files, int max)
{
	char dir[4096], err[256];
	struct dirent *e;
	DIR *d;
	int n = 0;

	if (!folder(false, dir, sizeof dir, err, sizeof err) ||
	    (d = opendir(dir)) == NULL)
		return 0;
	while ((e = readdir(d)) != NULL && n < max) {
		size_t len = strlen(e->d_name);
		char path[4400];
		/* Not the temporary files of a save cut short. */
		if (e->d_name[0] == '.' || len < 6 ||
		    strcmp(e->d_name + len - 5, ".json") != 0 ||
		    snprintf(path, sizeof path, "%s/%s", dir, e->d_name) >=
		    (int)sizeof path)
			continue;
		files[n++] = xstrdup(path);
	}
	closedir(d);
	qsort(files, (size_t)n, sizeof *files, newest_first);
	return n;
}

void recovery_free_list(char **files, int n)
{
	for (int i = 0; i < n; i++)
		free(files[i]);
}

static bool read_fields(const cJSON *root, struct recovery *out, char *err,
    size_t size)
{
	static const char *const keys[] = { "format", "version", "kept_at",
		"why", "path", "mission", "design" };
	const cJSON *design = cJSON_GetObjectItemCaseSensitive(root, "design");

	if (!cJSON_IsObject(root))
		return msg_fail(err, size, "must be a JSON object, not %s",
		    design_json_kind(root));
	return design_json_format(root, FORMAT_NAME, "a recovery file",
	    FORMAT_VERSION, err, size) &&
	    design_json_known_keys(root, "", keys, sizeof keys / sizeof *keys,
	    err, size) &&
	    design_json_string(root, "kept_at", "", false, 24, out->kept_at,
	    sizeof out->kept_at, err, size) &&
	    design_json_string(root, "why", "", false, 24, out->why,
	    sizeof out->why, err, size) &&
	    design_json_string(root, "path", "", false, 4000, out->path,
	    sizeof out->path, err, size) &&
	    design_json_string(root, "mission", "", false, DESIGN_NAME_MAX,
	    out->mission, sizeof out->mission, err, size) &&
	    (design != NULL || msg_fail(err, size, "design: missing (the design "
	    "that was kept)")) &&
	    design_from_json(design, "design", &out->design, err, size);
}

bool recovery_parse(const char *name, const char *text, size_t len,
    struct recovery *out, char *err, size_t size)
{
	struct recovery *r = xcalloc(1, sizeof *r);
	char inner[1024];
	cJSON *root = fileio_parse_json(name, text, len, DESIGN_FILE_MAX_DEPTH + 1,
	    err, size);
	bool ok = root != NULL;

	if (ok && !read_fields(root, r, inner, sizeof inner)) {
		/* ".version: ..." from the checks on the top level */
		msg_fail(err, size, "%s: %s", name, inner[0] == '.' ? inner + 1 :
		    inner);
		ok = false;
	}
	cJSON_Delete(root);
	if (ok) {
		snprintf(r->file, sizeof r->file, "%s", name);
		*out = *r;
	}
	free(r);
	return ok;
}

bool recovery_load(const char *file, struct recovery *out, char *err,
    size_t size)
{
	size_t len;
	char *text = fileio_read_all(file, &len, err, size);
	bool ok;

	if (text == NULL)
		return false;
	ok = len <= RECOVERY_MAX_BYTES ? recovery_parse(file, text, len, out,
	    err, size) : msg_fail(err, size, "%s: over %u bytes: not a recovery "
	    "file", file, (unsigned)RECOVERY_MAX_BYTES);
	free(text);
	return ok;
}

bool recovery_drop(const char *file, char *err, size_t size)
{
	if (unlink(file) != 0 && errno != ENOENT)
		return msg_fail(err, size, "%s: %s", file, strerror(errno));
	return true;
}

void recovery_offer(struct session *s)
{
	static struct recovery r;
	char *files[RECOVERY_MAX], err[4400];
	int n = recovery_list(files, RECOVERY_MAX);

	if (n == 0)
		return;
	if (recovery_load(files[0], &r, err, sizeof err))
		session_printf(s, "T.B.D.: Unsaved changes to '%s' were kept when "
		    "the game stopped (%s, %s): 'recover' opens them, 'recover "
		    "discard' drops them.", r.design.name, r.why, r.kept_at);
	else
		session_errorf(s, "%s. It stays where it is: 'recover discard' "
		    "drops it.", err);
	if (n > 1)
		session_printf(s, "T.B.D.: %d designs are kept in all: 'recover "
		    "list' lists them.", n);
	recovery_free_list(files, n);
}
