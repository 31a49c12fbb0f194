/* The player's settings file: see settings.h. */
#include "settings.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <cjson/cJSON.h>

#include "design_file.h"
#include "fileio.h"
#include "msg.h"
#include "userdir.h"

#define FORMAT_NAME "rbt-settings"

struct settings settings_default(void)
{
	struct settings s = { .aviation_units = false, .speech = false,
		.verbosity = VERBOSITY_NORMAL, .bell = false, .announce_s = 0.0,
		.drawing = DRAWING_ASCII };

	return s;
}

static const char *const drawing_names[] = { "ascii", "utf8", "braille" };

const char *drawing_style_name(enum drawing_style d)
{
	return d <= DRAWING_BRAILLE ? drawing_names[d] : drawing_names[0];
}

bool drawing_style_parse(const char *word, enum drawing_style *out)
{
	for (int i = DRAWING_ASCII; i <= DRAWING_BRAILLE; i++)
		if (strcmp(word, drawing_names[i]) == 0) {
			*out = (enum drawing_style)i;
			return true;
		}
	return false;
}

bool settings_path(char *buf, size_t size)
{
	const char *xdg = getenv("XDG_CONFIG_HOME");
	const char *home = userdir_home();
	int n;

	if (xdg != NULL && xdg[0] == '/')
		n = snprintf(buf, size, "%s/rbt/settings.json", xdg);
	else if (home != NULL)
		n = snprintf(buf, size, "%s/.config/rbt/settings.json", home);
	else
		return false;
	return n > 0 && (size_t)n < size;
}

static bool from_root(const cJSON *root, struct settings *out, char *err,
    size_t size)
{
	static const char *const keys[] = { "format", "version", "units",
		"speech", "verbosity", "bell", "announce_s", "drawing" };
	static const char *const levels[] = { "brief", "normal", "full" };
	const cJSON *u = cJSON_GetObjectItemCaseSensitive(root, "units");
	const cJSON *sp = cJSON_GetObjectItemCaseSensitive(root, "speech");
	const cJSON *vb = cJSON_GetObjectItemCaseSensitive(root, "verbosity");
	const cJSON *bl = cJSON_GetObjectItemCaseSensitive(root, "bell");
	const cJSON *an = cJSON_GetObjectItemCaseSensitive(root, "announce_s");
	const cJSON *dr = cJSON_GetObjectItemCaseSensitive(root, "drawing");
	struct settings s = settings_default();

	if (!cJSON_IsObject(root))
		return msg_fail(err, size, "must be a JSON object {...}, got %s",
		    design_json_kind(root));
	if (!design_json_format(root, FORMAT_NAME, "a settings file",
	    SETTINGS_FORMAT_VERSION, err, size) ||
	    !design_json_known_keys(root, "", keys, 8, err, size))
		return false;
	if (u != NULL) {
		if (!cJSON_IsString(u) || (strcmp(u->valuestring, "metric") != 0 &&
		    strcmp(u->valuestring, "aviation") != 0))
			return msg_fail(err, size, "units: must be \"metric\" or "
			    "\"aviation\"");
		s.aviation_units = strcmp(u->valuestring, "aviation") == 0;
	}
	if (sp != NULL) {
		if (!cJSON_IsBool(sp))
			return msg_fail(err, size, "speech: must be true or false, got "
			    "%s", design_json_kind(sp));
		s.speech = cJSON_IsTrue(sp);
		s.speech_stated = true;
	}
	if (vb != NULL) {
		int k = -1;
		for (int i = 0; i < 3 && cJSON_IsString(vb); i++)
			if (strcmp(vb->valuestring, levels[i]) == 0)
				k = i;
		if (k < 0)
			return msg_fail(err, size, "verbosity: must be \"brief\", "
			    "\"normal\" or \"full\"");
		s.verbosity = (enum settings_verbosity)k;
	}
	if (bl != NULL) {
		if (!cJSON_IsBool(bl))
			return msg_fail(err, size, "bell: must be true or false, got %s",
			    design_json_kind(bl));
		s.bell = cJSON_IsTrue(bl);
	}
	if (an != NULL) {
		if (!cJSON_IsNumber(an) || !(an->valuedouble >= 0.0) ||
		    an->valuedouble > SETTINGS_ANNOUNCE_MAX_S)
			return msg_fail(err, size, "announce_s: must be a number from 0 "
			    "to %g s", SETTINGS_ANNOUNCE_MAX_S);
		s.announce_s = an->valuedouble;
	}
	if (dr != NULL && (!cJSON_IsString(dr) ||
	    !drawing_style_parse(dr->valuestring, &s.drawing)))
		return msg_fail(err, size, "drawing: must be \"ascii\", \"utf8\" "
		    "or \"braille\"");
	*out = s;
	return true;
}

/* "FIELD: reason" as "NAME: FIELD: reason" (a leading "." dropped). */
static void prefix(const char *name, char *err, size_t size)
{
	char copy[1024];

	snprintf(copy, sizeof copy, "%s", err[0] == '.' ? err + 1 : err);
	snprintf(err, size, "%s: %s", name, copy);
}

bool settings_parse(const char *name, const char *text, size_t len,
    struct settings *out, char *err, size_t size)
{
	cJSON *root;
	bool ok;

	if (len > SETTINGS_FILE_MAX_BYTES)
		return msg_fail(err, size, "%s: larger than %u bytes", name,
		    SETTINGS_FILE_MAX_BYTES);
	root = fileio_parse_json(name, text, len, 2, err, size);
	if (root == NULL)
		return false;
	ok = from_root(root, out, err, size);
	if (!ok)
		prefix(name, err, size);
	cJSON_Delete(root);
	return ok;
}

bool settings_load(const char *path, struct settings *out, bool *missing,
    char *err, size_t size)
{
	struct stat st;
	size_t len;
	char *text;
	bool ok;

	*missing = stat(path, &st) != 0 && errno == ENOENT;
	if (*missing) {
		*out = settings_default();
		return true;
	}
	text = fileio_read(path, FILEIO_OWN, FILEIO_MAX_BYTES, &len, err, size);
	if (text == NULL)
		return false;
	ok = settings_parse(path, text, len, out, err, size);
	free(text);
	return ok;
}

bool settings_save(const char *path, const struct settings *s, char *err,
    size_t size)
{
	static const char *const levels[] = { "brief", "normal", "full" };
	char text[512];
	int n = snprintf(text, sizeof text, "{\n\t\"format\": \"%s\",\n\t"
	    "\"version\": %d,\n\t\"units\": \"%s\",\n\t\"speech\": %s,\n\t"
	    "\"verbosity\": \"%s\",\n\t\"bell\": %s,\n\t\"announce_s\": %g,\n\t"
	    "\"drawing\": \"%s\"\n}\n",
	    FORMAT_NAME, SETTINGS_FORMAT_VERSION, s->aviation_units ?
	    "aviation" : "metric", s->speech ? "true" : "false",
	    levels[s->verbosity], s->bell ? "true" : "false", s->announce_s,
	    drawing_style_name(s->drawing));

	char dir[4096];
	const char *slash = strrchr(path, '/');

	if (slash != NULL && slash > path) {
		snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
		if (!fileio_make_dirs(dir, err, size))
			return false;
	}
	return fileio_write_atomic(path, text, (size_t)n, FILEIO_PRIVATE, err,
	    size);
}
