/* A player's progress through the missions: see progress.h. */
#include "progress.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "../model/design_file.h"
#include "../model/fileio.h"
#include "../model/msg.h"

#define FORMAT_NAME "rbt-progress"

const struct mission_progress *progress_find(const struct progress *p,
    const char *id)
{
	for (int i = 0; i < p->n; i++)
		if (strcmp(p->missions[i].id, id) == 0)
			return &p->missions[i];
	return NULL;
}

void progress_record(struct progress *p, const char *id, int met,
    bool passed)
{
	struct mission_progress *e = (struct mission_progress *)progress_find(p,
	    id);

	if (e == NULL) {
		if (p->n == PROGRESS_MISSIONS_MAX)
			return;
		e = &p->missions[p->n++];
		memset(e, 0, sizeof *e);
		snprintf(e->id, sizeof e->id, "%s", id);
	}
	e->submits++;
	e->passed = e->passed || passed;
	if (met > e->best_met)
		e->best_met = met;
}

void progress_note_predictions(struct progress *p, const char *id, int made,
    int right)
{
	struct mission_progress *e = (struct mission_progress *)progress_find(p,
	    id);

	if (e != NULL) {
		e->predictions = made;
		e->predictions_right = right;
	}
}

static bool whole(const cJSON *v, int min, int max, int *out)
{
	if (!cJSON_IsNumber(v) || v->valuedouble != floor(v->valuedouble) ||
	    v->valuedouble < min || v->valuedouble > max)
		return false;
	*out = (int)v->valuedouble;
	return true;
}

static bool from_root(const cJSON *root, struct progress *p, char *err,
    size_t size)
{
	static const char *const keys[] = { "format", "version", "missions" };
	static const char *const entry_keys[] = { "passed", "submits",
		"best_met", "predictions", "predictions_right" };
	const cJSON *list, *item;

	memset(p, 0, sizeof *p);
	if (!cJSON_IsObject(root))
		return msg_fail(err, size, "must be a JSON object {...}");
	if (!design_json_format(root, FORMAT_NAME, "a progress file",
	    PROGRESS_FORMAT_VERSION, err, size) ||
	    !design_json_known_keys(root, "", keys, 3, err, size))
		return false;
	list = cJSON_GetObjectItemCaseSensitive(root, "missions");
	if (list == NULL)
		return true;
	if (!cJSON_IsObject(list))
		return msg_fail(err, size, "missions: must be an object of mission "
		    "ids");
	cJSON_ArrayForEach(item, list) {
		struct mission_progress *e;
		char path[DESIGN_ID_SIZE + 16];
		const cJSON *passed = cJSON_GetObjectItemCaseSensitive(item, "passed");
		if (p->n == PROGRESS_MISSIONS_MAX)
			return msg_fail(err, size, "missions: more than %d",
			    PROGRESS_MISSIONS_MAX);
		if (!design_id_valid(item->string) || strlen(item->string) >=
		    DESIGN_ID_SIZE)
			return msg_fail(err, size, "missions: '%.64s' is not a mission "
			    "id", item->string);
		snprintf(path, sizeof path, "missions.%s", item->string);
		e = &p->missions[p->n];
		memset(e, 0, sizeof *e);
		snprintf(e->id, sizeof e->id, "%s", item->string);
		if (!cJSON_IsObject(item) ||
		    !design_json_known_keys(item, path, entry_keys, 5, err, size))
			return cJSON_IsObject(item) ? false :
			    msg_fail(err, size, "%s: must be an object", path);
		if (passed != NULL && !cJSON_IsBool(passed))
			return msg_fail(err, size, "%s.passed: must be true or false",
			    path);
		e->passed = cJSON_IsTrue(passed);
		if ((cJSON_GetObjectItemCaseSensitive(item, "submits") != NULL &&
		    !whole(cJSON_GetObjectItemCaseSensitive(item, "submits"), 0,
		    1000000, &e->submits)) ||
		    (cJSON_GetObjectItemCaseSensitive(item, "best_met") != NULL &&
		    !whole(cJSON_GetObjectItemCaseSensitive(item, "best_met"), 0, 64,
		    &e->best_met)) ||
		    (cJSON_GetObjectItemCaseSensitive(item, "predictions") != NULL &&
		    !whole(cJSON_GetObjectItemCaseSensitive(item, "predictions"), 0,
		    64, &e->predictions)) ||
		    (cJSON_GetObjectItemCaseSensitive(item, "predictions_right") !=
		    NULL && !whole(cJSON_GetObjectItemCaseSensitive(item,
		    "predictions_right"), 0, e->predictions, &e->predictions_right)))
			return msg_fail(err, size, "%s: submits, best_met, predictions "
			    "and predictions_right must be whole numbers (no more right "
			    "than made)", path);
		p->n++;
	}
	return true;
}

bool progress_parse(const char *name, const char *text, size_t len,
    struct progress *out, char *err, size_t size)
{
	static struct progress p;
	char inner[512];
	cJSON *root = fileio_parse_json(name, text, len, 4, err, size);
	bool ok;

	if (root == NULL)
		return false;
	ok = from_root(root, &p, inner, sizeof inner);
	cJSON_Delete(root);
	if (!ok)
		return msg_fail(err, size, "%s: %s", name, inner[0] == '.' ?
		    inner + 1 : inner);
	*out = p;
	return true;
}

bool progress_load(const char *path, struct progress *out, char *err,
    size_t size)
{
	struct stat st;
	size_t len;
	char *text;
	bool ok;

	if (stat(path, &st) != 0 && errno == ENOENT) {
		memset(out, 0, sizeof *out);
		return true;
	}
	if ((text = fileio_read(path, FILEIO_OWN, FILEIO_MAX_BYTES, &len, err,
	    size)) == NULL)
		return false;
	ok = progress_parse(path, text, len, out, err, size);
	free(text);
	return ok;
}

bool progress_save(const char *path, const struct progress *p, char *err,
    size_t size)
{
	cJSON *root = cJSON_CreateObject(), *list;
	char *text, dir[4096];
	const char *slash = strrchr(path, '/');
	bool ok;

	cJSON_AddStringToObject(root, "format", FORMAT_NAME);
	cJSON_AddNumberToObject(root, "version", PROGRESS_FORMAT_VERSION);
	list = cJSON_AddObjectToObject(root, "missions");
	for (int i = 0; i < p->n; i++) {
		cJSON *e = cJSON_AddObjectToObject(list, p->missions[i].id);
		cJSON_AddBoolToObject(e, "passed", p->missions[i].passed);
		cJSON_AddNumberToObject(e, "submits", p->missions[i].submits);
		cJSON_AddNumberToObject(e, "best_met", p->missions[i].best_met);
		if (p->missions[i].predictions > 0) {
			cJSON_AddNumberToObject(e, "predictions",
			    p->missions[i].predictions);
			cJSON_AddNumberToObject(e, "predictions_right",
			    p->missions[i].predictions_right);
		}
	}
	text = cJSON_Print(root);
	cJSON_Delete(root);
	if (text == NULL)
		return msg_fail(err, size, "%s: out of memory", path);
	if (slash != NULL && slash > path) {
		snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
		if (!fileio_make_dirs(dir, err, size)) {
			cJSON_free(text);
			return false;
		}
	}
	ok = fileio_write_atomic(path, text, strlen(text), FILEIO_PRIVATE, err,
	    size);
	cJSON_free(text);
	return ok;
}

int progress_lock(const char *path, char *err, size_t err_size)
{
	char lock[4200], dir[4200];
	const char *slash = strrchr(path, '/');
	int fd;

	/* Its folder first, as the first save would make it. */
	if (slash != NULL && slash != path) {
		snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
		if (!fileio_make_dirs(dir, err, err_size))
			return -1;
	}
	snprintf(lock, sizeof lock, "%s.lock", path);
	fd = open(lock, O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0600);
	if (fd < 0) {
		msg_fail(err, err_size, "%s: %s", lock, strerror(errno));
		return -1;
	}
	while (flock(fd, LOCK_EX) != 0) {
		if (errno != EINTR) {
			msg_fail(err, err_size, "%s: %s", lock, strerror(errno));
			close(fd);
			return -1;
		}
	}
	return fd;
}

void progress_unlock(int fd)
{
	if (fd >= 0)
		close(fd);   /* closing the file lets the lock go */
}
