/* Reading, parsing and writing the game's files: see fileio.h. */
#define _GNU_SOURCE     /* O_TMPFILE */
#include "fileio.h"

#include "msg.h"
#include "sanitize.h"
#include "xalloc.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <stdint.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* "PATH: reason" for a file the game will not read as one of its own:
 * owned by another user or writable by others (as ssh's StrictModes
 * refuses keys), so nobody else can put words in the player's files. */
static bool own_enough(const char *what, const struct stat *st, char *err,
    size_t err_size)
{
	if (st->st_uid != geteuid())
		return msg_fail(err, err_size, "%s: belongs to another user (uid "
		    "%ld), so the game does not read it as yours", what,
		    (long)st->st_uid);
	if (st->st_mode & 022)
		return msg_fail(err, err_size, "%s: others may write it (mode "
		    "%04o), so the game does not trust it ('chmod go-w' it if "
		    "it is yours)", what, (unsigned)(st->st_mode & 07777));
	return true;
}

/* The folder of one of the player's files, checked before the file is
 * opened (the file itself is checked by fstat once it is open): a folder
 * others may write lets them swap the file. */
static bool own_folder(const char *path, char *err, size_t err_size)
{
	char dir[4096];
	struct stat st;

	fileio_dir_of(path, dir, sizeof dir);
	return stat(dir, &st) != 0 || own_enough(dir, &st, err, err_size);
}

/* What kind of file st is, for a refusal. */
static const char *kind_of(const struct stat *st)
{
	if (S_ISDIR(st->st_mode))
		return "a folder";
	if (S_ISFIFO(st->st_mode))
		return "a pipe (FIFO)";
	if (S_ISSOCK(st->st_mode))
		return "a socket";
	if (S_ISCHR(st->st_mode) || S_ISBLK(st->st_mode))
		return "a device";
	if (S_ISLNK(st->st_mode))
		return "a link";
	return "not a regular file";
}

/* Opens path for reading as its origin allows; -1 with "PATH: reason". */
static int open_for_reading(const char *path, enum fileio_origin origin,
    char *err, size_t err_size)
{
	int flags = O_RDONLY | O_CLOEXEC | O_NOCTTY;
	struct stat st;
	int fd;

	/* What the game finds by itself is never a link and never waits: a
	 * FIFO put in place of a settings file would block for ever. */
	if (origin != FILEIO_TYPED)
		flags |= O_NOFOLLOW | O_NONBLOCK;
	if (origin == FILEIO_OWN && !own_folder(path, err, err_size))
		return -1;
	do
		fd = open(path, flags);
	while (fd < 0 && errno == EINTR && origin != FILEIO_TYPED);
	if (fd < 0 && errno == ELOOP && origin != FILEIO_TYPED) {
		msg_fail(err, err_size, "%s: is a link; the game reads its own "
		    "files only as themselves, not through links", path);
		return -1;
	}
	if (fd < 0 && errno == EINTR) {
		msg_fail(err, err_size, "%s: interrupted while waiting to open "
		    "it", path);
		return -1;
	}
	if (fd < 0) {
		int saved = errno;
		/* A socket cannot be opened at all (ENXIO): say what it is. */
		if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) &&
		    !S_ISFIFO(st.st_mode))
			msg_fail(err, err_size, "%s: is %s, not a file the game "
			    "reads", path, kind_of(&st));
		else
			msg_fail(err, err_size, "%s: %s", path, strerror(saved));
		return -1;
	}
	if (fstat(fd, &st) != 0) {
		msg_fail(err, err_size, "%s: %s", path, strerror(errno));
		close(fd);
		return -1;
	}
	/* A path the player types may be a pipe (`analyze <(generate)`);
	 * anything else must be a plain file. */
	if (!S_ISREG(st.st_mode) && !(origin == FILEIO_TYPED &&
	    S_ISFIFO(st.st_mode))) {
		msg_fail(err, err_size, "%s: is %s, not a file the game reads",
		    path, kind_of(&st));
		close(fd);
		return -1;
	}
	if (origin == FILEIO_OWN && !own_enough(path, &st, err, err_size)) {
		close(fd);
		return -1;
	}
	return fd;
}

/* A pipe's first buffer; it doubles as it fills. */
#define READ_FIRST_ROOM 65536

char *fileio_read(const char *path, enum fileio_origin origin,
    size_t max_bytes, size_t *len, char *err, size_t err_size)
{
	int fd = open_for_reading(path, origin, err, err_size);
	size_t n = 0, room;
	struct stat st;
	char *buf;

	if (len != NULL)
		*len = 0;
	if (fd < 0)
		return NULL;
	/* Room for the file as it stands (a pipe's, a first guess), grown as
	 * it reads, never past the limit: a buffer of the limit for every
	 * small file is megabytes the allocator then keeps handing out
	 * dirty. */
	room = fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size >= 0 &&
	    (size_t)st.st_size < max_bytes ? (size_t)st.st_size + 2 :
	    READ_FIRST_ROOM;
	if (room > max_bytes + 2)
		room = max_bytes + 2;
	buf = malloc(room);
	if (buf == NULL) {
		close(fd);
		msg_fail(err, err_size, "%s: out of memory", path);
		return NULL;
	}
	/* One byte past the limit tells a file at the limit from one over. */
	while (n <= max_bytes) {
		ssize_t got;
		if (n + 1 >= room) {
			size_t more = room * 2 > max_bytes + 2 ? max_bytes + 2 :
			    room * 2;
			char *bigger = realloc(buf, more);
			if (bigger == NULL) {
				free(buf);
				close(fd);
				msg_fail(err, err_size, "%s: out of memory", path);
				return NULL;
			}
			buf = bigger;
			room = more;
		}
		got = read(fd, buf + n, (room - 1 - n < max_bytes + 1 - n ?
		    room - 1 - n : max_bytes + 1 - n));
		if (got == 0)
			break;
		if (got > 0) {
			n += (size_t)got;
			continue;
		}
		/* A signal while a pipe waits (Ctrl-C) ends the read. */
		if (errno == EINTR)
			msg_fail(err, err_size, "%s: interrupted while reading it",
			    path);
		else
			msg_fail(err, err_size, "%s: %s", path, strerror(errno));
		free(buf);
		close(fd);
		return NULL;
	}
	close(fd);
	if (n > max_bytes) {
		msg_fail(err, err_size, "%s: larger than %zu bytes (%zu KiB); this "
		    "is not one of our files", path, max_bytes, max_bytes >> 10);
		free(buf);
		return NULL;
	}
	buf[n] = '\0';
	if (len != NULL)
		*len = n;
	return buf;
}

/* Line and column (both from 1) of the byte at offset in text. */
static void position_of(const char *text, size_t offset, int *line, int *col)
{
	*line = 1;
	*col = 1;
	for (size_t i = 0; i < offset && text[i] != '\0'; i++) {
		if (text[i] == '\n') {
			(*line)++;
			*col = 1;
		} else {
			(*col)++;
		}
	}
}

/* Deepest nesting of arrays and objects outside strings, whether the
 * text ends inside a string or an unclosed bracket (a truncated file), and
 * where the first \u0000 escape is (len when none): cJSON would keep it as
 * a NUL that silently cuts the text short. */
static int json_scan(const char *t, size_t len, bool *ends_open,
    size_t *nul_at)
{
	int depth = 0, deepest = 0;
	bool in_string = false;

	*nul_at = len;
	for (size_t i = 0; i < len; i++) {
		char c = t[i];
		if (in_string) {
			if (c == '\\') {
				if (*nul_at == len && i + 5 < len && t[i + 1] == 'u' &&
				    strncmp(t + i + 2, "0000", 4) == 0)
					*nul_at = i;
				i++;
			} else if (c == '"') {
				in_string = false;
			}
		} else if (c == '"') {
			in_string = true;
		} else if (c == '[' || c == '{') {
			if (++depth > deepest)
				deepest = depth;
		} else if (c == ']' || c == '}') {
			depth--;
		}
	}
	*ends_open = in_string || depth > 0;
	return deepest;
}

/* Whether the parser stopped at the end of a truncated text: nothing after
 * the position but the one token it could not finish. */
static bool stopped_at_end(const char *t, size_t len, size_t at,
    bool ends_open)
{
	size_t i = at;

	if (at >= len)
		return true;
	if (!ends_open)
		return false;
	if (t[i] == '"') {
		for (i++; i < len && t[i] != '"'; i++)
			if (t[i] == '\\')
				i++;
		return i >= len;
	}
	while (i < len && strchr(" \t\r\n,:]}", t[i]) == NULL)
		i++;
	while (i < len && strchr(" \t\r\n", t[i]) != NULL)
		i++;
	return i >= len;
}

/* Appends ".key" (or "key" at the top) or "[i]" to the path in where,
 * which holds used bytes; returns the new length (where stays
 * terminated, cut when it is full). */
static size_t path_push(char *where, size_t used, size_t size,
    const cJSON *item, int index)
{
	int n;

	if (item->string != NULL)
		n = snprintf(where + used, size - used, "%s%s", used ? "." : "",
		    item->string);
	else
		n = snprintf(where + used, size - used, "[%d]", index);
	if (n < 0 || (size_t)n >= size - used)
		return size - 1;
	return used + (size_t)n;
}

struct key_at {
	const char *key;
	int index;
};

static int by_key_then_index(const void *a, const void *b)
{
	const struct key_at *x = a, *y = b;
	int c = strcmp(x->key, y->key);

	return c != 0 ? c : (x->index > y->index) - (x->index < y->index);
}

/* The index of the first member of obj (n of them) whose key an earlier
 * member has, or -1: sorted, so a megabyte of small keys stays
 * n log n. */
static int first_repeat(const cJSON *obj, int n)
{
	struct key_at *keys;
	const cJSON *item;
	int i = 0, first = -1;

	if (n < 2)
		return -1;
	keys = malloc((size_t)n * sizeof *keys);
	if (keys == NULL)
		return -1;   /* out of memory: the loaders then read the first */
	cJSON_ArrayForEach(item, obj) {
		keys[i] = (struct key_at){ item->string, i };
		i++;
	}
	qsort(keys, (size_t)n, sizeof *keys, by_key_then_index);
	for (i = 1; i < n; i++)
		if (strcmp(keys[i].key, keys[i - 1].key) == 0 &&
		    (first < 0 || keys[i].index < first))
			first = keys[i].index;
	free(keys);
	return first;
}

/* Whether no object under v gives a key twice; false with the path of
 * the first repeat (in document order within its object) in where. */
static bool keys_once(const cJSON *v, char *where, size_t used, size_t size)
{
	const cJSON *item;
	int i = 0, n = 0, repeat;

	where[used] = '\0';
	if (!cJSON_IsObject(v) && !cJSON_IsArray(v))
		return true;
	cJSON_ArrayForEach(item, v)
		n++;
	repeat = cJSON_IsObject(v) ? first_repeat(v, n) : -1;
	if (repeat >= 0) {
		path_push(where, used, size, cJSON_GetArrayItem(v, repeat), 0);
		return false;
	}
	cJSON_ArrayForEach(item, v) {
		size_t next = path_push(where, used, size, item, i++);
		if (!keys_once(item, where, next, size))
			return false;
	}
	where[used] = '\0';
	return true;
}

cJSON *fileio_parse_json(const char *name, const char *text, size_t len,
    int max_depth, char *err, size_t err_size)
{
	const char *end = NULL;
	char *copy, where[256];
	size_t bad, nul;
	cJSON *root;
	int line, col, depth;
	bool open;

	if (memchr(text, '\0', len) != NULL) {
		snprintf(err, err_size, "%s: not a text file (holds a NUL byte)",
		    name);
		return NULL;
	}
	bad = sanitize_utf8_invalid_at(text, len);
	if (bad < len) {
		position_of(text, bad, &line, &col);
		snprintf(err, err_size, "%s: line %d, column %d: not UTF-8 text "
		    "(save the file as UTF-8)", name, line, col);
		return NULL;
	}
	depth = json_scan(text, len, &open, &nul);
	if (nul < len) {
		position_of(text, nul, &line, &col);
		snprintf(err, err_size, "%s: line %d, column %d: \\u0000 (a NUL "
		    "character) cannot stand in a text", name, line, col);
		return NULL;
	}
	if (max_depth > 0 && depth > max_depth) {
		snprintf(err, err_size, "%s: nested deeper than the format's %d "
		    "levels", name, max_depth);
		return NULL;
	}
	/* cJSON's length-bounded parser refuses a value that ends exactly at
	 * the length when asked for nothing after it, so parse a terminated
	 * copy (the text has no NUL of its own, checked above). */
	copy = malloc(len + 1);
	if (copy == NULL) {
		snprintf(err, err_size, "%s: out of memory", name);
		return NULL;
	}
	memcpy(copy, text, len);
	copy[len] = '\0';
	root = cJSON_ParseWithOpts(copy, &end, 1);
	if (root == NULL) {
		size_t at = end != NULL ? (size_t)(end - copy) : 0;
		position_of(copy, at, &line, &col);
		snprintf(err, err_size, "%s: line %d, column %d: %s", name, line,
		    col, stopped_at_end(copy, len, at, open) ?
		    "unexpected end of file (is it cut short?)" :
		    "not valid JSON here");
	} else if (!keys_once(root, where, 0, sizeof where)) {
		snprintf(err, err_size, "%s: %s: given more than once (a key is "
		    "given once in an object)", name, where);
		cJSON_Delete(root);
		root = NULL;
	}
	free(copy);
	return root;
}

cJSON *fileio_read_json(const char *path, enum fileio_origin origin,
    size_t max_bytes, int max_depth, char *err, size_t err_size)
{
	size_t len;
	char *text = fileio_read(path, origin, max_bytes, &len, err, err_size);
	cJSON *root;

	if (text == NULL)
		return NULL;
	root = fileio_parse_json(path, text, len, max_depth, err, err_size);
	free(text);
	return root;
}

void fileio_dir_of(const char *path, char *dir, size_t size)
{
	const char *slash = strrchr(path, '/');

	if (slash == NULL)
		snprintf(dir, size, ".");
	else if (slash == path)
		snprintf(dir, size, "/");
	else
		snprintf(dir, size, "%.*s", (int)(slash - path), path);
}

bool fileio_write_fully(int fd, const char *data, size_t len)
{
	while (len > 0) {
		ssize_t w = write(fd, data, len);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return false;
		data += w;
		len -= (size_t)w;
	}
	return true;
}

/* Whether a folder lets others change what is in it (write, or the
 * sticky bit of /tmp that lets anyone make names there). */
static bool shared_folder(const struct stat *dir)
{
	return (dir->st_mode & (S_IWGRP | S_IWOTH)) != 0 ||
	    dir->st_uid != geteuid();
}

/* Where a save of path writes: path itself, or the file a link there
 * names when the game may follow it. Fills st with what is there (and
 * *exists); false with "PATH: reason". */
static bool save_target(const char *path, unsigned how, char *target,
    size_t size, struct stat *st, bool *exists, char *err, size_t err_size)
{
	char dir[4096], real[4096];
	struct stat dst, lst;

	snprintf(target, size, "%s", path);
	*exists = false;
	fileio_dir_of(path, dir, sizeof dir);
	if (stat(dir, &dst) != 0 || !S_ISDIR(dst.st_mode))
		return msg_fail(err, err_size, "%s: there is no folder %s", path,
		    dir);
	if (lstat(path, &lst) != 0)
		return errno == ENOENT ? true : msg_fail(err, err_size, "%s: %s",
		    path, strerror(errno));
	*st = lst;
	*exists = true;
	if (S_ISLNK(lst.st_mode)) {
		/* Followed only between the player's own files, and never in
		 * a folder others can write, where the link may be theirs to
		 * point anywhere. --replace replaces the link itself. */
		if (how & FILEIO_REPLACE)
			return true;
		if (shared_folder(&dst))
			return msg_fail(err, err_size, "%s: is a link in a folder "
			    "others can write, so the game does not follow it", path);
		if (realpath(path, real) == NULL || stat(real, st) != 0)
			return msg_fail(err, err_size, "%s: is a link to nothing "
			    "there", path);
		if (lst.st_uid != geteuid() || st->st_uid != geteuid())
			return msg_fail(err, err_size, "%s: is a link to %s, and the "
			    "game follows links only between your own files", path,
			    real);
		snprintf(target, size, "%s", real);
	}
	if (!S_ISREG(st->st_mode))
		return msg_fail(err, err_size, "%s: is %s, not a file to save to",
		    target, kind_of(st));
	if (how & FILEIO_REPLACE)
		return true;
	if (st->st_uid != geteuid())
		return msg_fail(err, err_size, "%s: belongs to another user (uid "
		    "%ld)", target, (long)st->st_uid);
	if (!(st->st_mode & S_IWUSR))
		return msg_fail(err, err_size, "%s: is read-only (mode %04o)",
		    target, (unsigned)(st->st_mode & 07777));
	if (st->st_nlink > 1)
		return msg_fail(err, err_size, "%s: has %ld names (hard links), "
		    "and replacing it would part them", target,
		    (long)st->st_nlink);
	return true;
}

/* The mode a new file gets: private, or what the umask allows but never
 * writable by others (the game would then refuse it as the player's own;
 * mkstemp's 0600 would hide a teacher's shared file). */
static mode_t new_file_mode(unsigned how)
{
	mode_t mask;

	if (how & FILEIO_PRIVATE)
		return 0600;
	mask = umask(022);
	umask(mask);
	return 0666 & ~mask & ~(mode_t)022;
}

/* Removes the player's own temporary files of name in the folder dfd
 * older than an hour: what saves killed half-way left behind. Another
 * user's save in progress in a shared folder is never touched. */
static void sweep_stale(int dfd, const char *name)
{
	char prefix[4096];
	size_t n = (size_t)snprintf(prefix, sizeof prefix, "%s.tmp-", name);
	int fd = dup(dfd);
	DIR *d = fd >= 0 ? fdopendir(fd) : NULL;
	time_t now = time(NULL);
	struct dirent *e;
	struct stat st;

	if (d == NULL) {
		if (fd >= 0)
			close(fd);
		return;
	}
	while ((e = readdir(d)) != NULL)
		if (strncmp(e->d_name, prefix, n) == 0 &&
		    fstatat(dfd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0 &&
		    S_ISREG(st.st_mode) && st.st_uid == geteuid() &&
		    now - st.st_mtime > 3600)
			unlinkat(dfd, e->d_name, 0);
	closedir(d);
}

/* A temporary file in the folder dfd for the new text: unnamed
 * (O_TMPFILE) where the file system has it, so a kill leaves nothing;
 * else named NAME.tmp-XXXXXX. tmp gets its name once it has one. */
static int open_temporary(int dfd, const char *dir, const char *name,
    char *tmp, size_t size, bool *unnamed)
{
	char path[8192];
	int fd;

	*unnamed = false;
	tmp[0] = '\0';
#ifdef O_TMPFILE
	fd = openat(dfd, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0600);
	if (fd >= 0) {
		*unnamed = true;
		return fd;
	}
#endif
	if (snprintf(path, sizeof path, "%s/%s.tmp-XXXXXX", dir, name) >=
	    (int)sizeof path)
		return -1;
	fd = mkstemp(path);
	if (fd >= 0) {
		fcntl(fd, F_SETFD, FD_CLOEXEC);
		snprintf(tmp, size, "%s", strrchr(path, '/') + 1);
	}
	return fd;
}

/* Gives the unnamed file fd a name in dfd (tmp), through /proc as an
 * unprivileged process must. */
static bool name_temporary(int fd, int dfd, const char *name, char *tmp,
    size_t size)
{
	char proc[64];

	for (int attempt = 0; attempt < 8; attempt++) {
		unsigned r = (unsigned)getpid() * 2654435761u ^
		    (unsigned)time(NULL) ^ (unsigned)attempt * 40503u ^
		    (unsigned)(uintptr_t)&proc;
		snprintf(tmp, size, "%s.tmp-%06x", name, r & 0xffffff);
		snprintf(proc, sizeof proc, "/proc/self/fd/%d", fd);
		if (linkat(AT_FDCWD, proc, dfd, tmp, AT_SYMLINK_FOLLOW) == 0)
			return true;
		if (errno != EEXIST)
			break;
	}
	tmp[0] = '\0';
	return false;
}

bool fileio_may_replace(const char *path, unsigned how, char *err,
    size_t err_size)
{
	char target[4096];
	struct stat st;
	bool exists;

	return save_target(path, how, target, sizeof target, &st, &exists, err,
	    err_size);
}

bool fileio_write_atomic(const char *path, const char *data, size_t len,
    unsigned how, char *err, size_t err_size)
{
	char target[4096], dir[4096], tmp[4200];
	const char *name;
	struct stat st;
	bool exists, unnamed;
	int fd, dfd, saved = 0;

	if (!save_target(path, how, target, sizeof target, &st, &exists, err,
	    err_size))
		return false;
	fileio_dir_of(target, dir, sizeof dir);
	name = strrchr(target, '/') != NULL ? strrchr(target, '/') + 1 : target;
	dfd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (dfd < 0)
		return msg_fail(err, err_size, "%s: cannot write beside it: %s",
		    path, strerror(errno));
	sweep_stale(dfd, name);
	fd = open_temporary(dfd, dir, name, tmp, sizeof tmp, &unnamed);
	if (fd < 0) {
		saved = errno;
		close(dfd);
		return msg_fail(err, err_size, "%s: cannot write beside it: %s",
		    path, strerror(saved ? saved : ENAMETOOLONG));
	}
	fchmod(fd, exists && S_ISREG(st.st_mode) ? st.st_mode & 07777 :
	    new_file_mode(how));
	/* The temporary file holds the whole new text, on disk, before the
	 * rename makes it the file: a crash leaves the old one or the new. */
	if (!fileio_write_fully(fd, data, len) ||
	    (!(how & FILEIO_NO_SYNC) && fsync(fd) != 0) ||
	    (unnamed && !name_temporary(fd, dfd, name, tmp, sizeof tmp)))
		saved = errno ? errno : EIO;
	/* Named, then at once renamed: a kill between the two is the only
	 * one that leaves a temporary file. */
	if (saved == 0 && renameat(dfd, tmp, dfd, name) != 0)
		saved = errno;
	if (close(fd) != 0 && saved == 0)
		saved = errno;
	if (saved != 0) {
		if (tmp[0] != '\0')
			unlinkat(dfd, tmp, 0);   /* gone already if the rename went */
		close(dfd);
		return msg_fail(err, err_size, "%s: not saved: %s", path,
		    strerror(saved));
	}
	if (!(how & FILEIO_NO_SYNC))
		fsync(dfd);   /* the rename itself on disk; best effort */
	close(dfd);
	return true;
}

bool fileio_make_dirs(const char *dir, char *err, size_t err_size)
{
	char path[4096];
	size_t n = strlen(dir);

	if (n == 0 || n >= sizeof path) {
		snprintf(err, err_size, "%s: not a usable folder name", dir);
		return false;
	}
	memcpy(path, dir, n + 1);
	for (char *p = path + 1; ; p++) {
		char c = *p;
		if (c != '/' && c != '\0')
			continue;
		*p = '\0';
		if (mkdir(path, 0700) != 0 && errno != EEXIST) {
			snprintf(err, err_size, "%s: %s", path, strerror(errno));
			return false;
		}
		*p = c;
		if (c == '\0')
			return true;
	}
}

static int compare_names(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

int fileio_json_files(const char *dir, char **paths, int max)
{
	DIR *d = opendir(dir);
	struct dirent *e;
	int n = 0;

	if (d == NULL)
		return -1;
	while ((e = readdir(d)) != NULL && n < max) {
		size_t len = strlen(e->d_name);
		char p[8192];
		if (len < 6 || strcmp(e->d_name + len - 5, ".json") != 0)
			continue;
		if (snprintf(p, sizeof p, "%s/%s", dir, e->d_name) < (int)sizeof p)
			paths[n++] = xstrdup(p);
	}
	closedir(d);
	qsort(paths, (size_t)n, sizeof paths[0], compare_names);
	return n;
}
