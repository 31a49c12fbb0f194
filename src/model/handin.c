/*
 * The drop folder and its hand-ins (handin.h).
 */
#include "handin.h"

#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "fileio.h"
#include "msg.h"

bool handin_setup(const char *dir, const char *group, char *err,
    size_t err_size)
{
	struct stat st;
	mode_t mode = group != NULL ? 03730 : 01733;
	gid_t gid = (gid_t)-1;

	if (group != NULL) {
		struct group *g = getgrnam(group);
		if (g == NULL)
			return msg_fail(err, err_size, "%s: no group '%s' on this "
			    "machine", dir, group);
		gid = g->gr_gid;
	}
	if (mkdir(dir, 0700) != 0 && errno != EEXIST)
		return msg_fail(err, err_size, "%s: %s", dir, strerror(errno));
	if (lstat(dir, &st) != 0)
		return msg_fail(err, err_size, "%s: %s", dir, strerror(errno));
	if (!S_ISDIR(st.st_mode))
		return msg_fail(err, err_size, "%s: not a folder (a link or a file "
		    "is in its place)", dir);
	if (st.st_uid != geteuid())
		return msg_fail(err, err_size, "%s: another user's folder: the "
		    "drop folder must be yours", dir);
	if (gid != (gid_t)-1 && chown(dir, (uid_t)-1, gid) != 0)
		return msg_fail(err, err_size, "%s: cannot give it to group '%s': "
		    "%s", dir, group, strerror(errno));
	if (chmod(dir, mode) != 0)
		return msg_fail(err, err_size, "%s: %s", dir, strerror(errno));
	return true;
}

bool handin_folder_safe(const char *dir, char *err, size_t err_size)
{
	struct stat st;

	if (lstat(dir, &st) != 0)
		return msg_fail(err, err_size, "%s: %s", dir, strerror(errno));
	if (!S_ISDIR(st.st_mode))
		return msg_fail(err, err_size, "%s: not a folder%s", dir,
		    S_ISLNK(st.st_mode) ? " (a link: give the folder itself)" : "");
	if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0 && !(st.st_mode & S_ISVTX))
		return msg_fail(err, err_size, "%s: others can write in it and it "
		    "has no sticky bit, so anyone could remove or replace a "
		    "hand-in: the teacher makes it with 'mission handin --setup'",
		    dir);
	return true;
}

void handin_login(char *buf, size_t size)
{
	struct passwd *pw = getpwuid(getuid());

	if (pw != NULL)
		snprintf(buf, size, "%s", pw->pw_name);
	else
		snprintf(buf, size, "%lu", (unsigned long)getuid());
}

/* A word for a file name: letters, digits, '-' and '_' kept, the rest
 * '_'. */
static void name_word(const char *in, char *out, size_t size)
{
	size_t n = 0;

	for (; *in != '\0' && n + 1 < size; in++) {
		char c = *in;
		out[n++] = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
		    (c >= '0' && c <= '9') || c == '-' || c == '_' ? c : '_';
	}
	out[n] = '\0';
}

static bool random_hex(char *buf, size_t bytes)
{
	unsigned char bits[16];
	size_t got = 0;

	if (bytes > sizeof bits)
		bytes = sizeof bits;
	while (got < bytes) {
		ssize_t n = getrandom(bits + got, bytes - got, 0);
		if (n > 0)
			got += (size_t)n;
		else if (errno != EINTR)
			return false;
	}
	for (size_t i = 0; i < bytes; i++)
		snprintf(buf + 2 * i, 3, "%02x", bits[i]);
	return true;
}

bool handin_write(const char *dir, const char *mission, const char *data,
    size_t len, char *name, size_t name_size, char *err, size_t err_size)
{
	char login[64], who[64], what[64], stamp[32], rnd[17], tmp_rnd[17];
	char path[4096], tmp[4096];
	time_t now = time(NULL);
	struct tm tm;
	int fd;

	if (!handin_folder_safe(dir, err, err_size))
		return false;
	handin_login(login, sizeof login);
	name_word(login, who, sizeof who);
	name_word(mission, what, sizeof what);
	gmtime_r(&now, &tm);
	strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
	if (!random_hex(rnd, 8) || !random_hex(tmp_rnd, 8))
		return msg_fail(err, err_size, "%s: no random source for the "
		    "file's name", dir);
	snprintf(name, name_size, "%s-%s-%s-%s.json", who, what, stamp, rnd);
	snprintf(path, sizeof path, "%s/%s", dir, name);
	snprintf(tmp, sizeof tmp, "%s/.%s-%s.tmp", dir, who, tmp_rnd);
	/* A new file of its own, never through a link; readable, as the
	 * teacher who will read it does not own it. */
	fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
	    0644);
	if (fd < 0)
		return msg_fail(err, err_size, "%s: %s", tmp, strerror(errno));
	if (fchmod(fd, 0644) != 0 || !fileio_write_fully(fd, data, len) ||
	    fsync(fd) != 0) {
		int e = errno;
		close(fd);
		unlink(tmp);
		return msg_fail(err, err_size, "%s: %s", tmp, strerror(e));
	}
	if (close(fd) != 0) {
		int e = errno;
		unlink(tmp);
		return msg_fail(err, err_size, "%s: %s", tmp, strerror(e));
	}
	/* link() never replaces: a name taken fails, and nothing is lost. */
	if (link(tmp, path) != 0) {
		int e = errno;
		unlink(tmp);
		return msg_fail(err, err_size, "%s: %s", path, strerror(e));
	}
	unlink(tmp);
	return true;
}
