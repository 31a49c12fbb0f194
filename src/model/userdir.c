/* The player's data folder: see userdir.h. */
#include "userdir.h"

#include "fileio.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* $VAR/rbt/SUB, or ~/FALLBACK/rbt/SUB when VAR is unset or relative. */
static bool xdg_path(const char *var, const char *fallback, const char *sub,
    char *buf, size_t size)
{
	const char *xdg = getenv(var);
	const char *home = getenv("HOME");
	int n;

	if (xdg != NULL && xdg[0] == '/')
		n = snprintf(buf, size, "%s/rbt%s%s", xdg, sub[0] ? "/" : "", sub);
	else if (home != NULL && home[0] != '\0')
		n = snprintf(buf, size, "%s/%s/rbt%s%s", home, fallback,
		    sub[0] ? "/" : "", sub);
	else
		return false;
	return n > 0 && (size_t)n < size;
}

bool userdir_path(const char *sub, char *buf, size_t size)
{
	return xdg_path("XDG_DATA_HOME", ".local/share", sub, buf, size);
}

bool userdir_state_path(const char *sub, char *buf, size_t size)
{
	return xdg_path("XDG_STATE_HOME", ".local/state", sub, buf, size);
}

bool userdir_make(const char *sub, char *buf, size_t size, char *err,
    size_t err_size)
{
	if (!userdir_path(sub, buf, size)) {
		snprintf(err, err_size, "no folder for your files: set HOME or "
		    "XDG_DATA_HOME");
		return false;
	}
	return fileio_make_dirs(buf, err, err_size);
}
