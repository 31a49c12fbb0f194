/*
 * Reading and writing the game's files: every file read is opened by one
 * rule (fileio_read()), every JSON parsed by one parser that says where it
 * failed, every file written atomically. Every message starts with the
 * file's path, so the player knows which file to open.
 */
#ifndef RBT_FILEIO_H
#define RBT_FILEIO_H

#include <stdbool.h>
#include <stddef.h>

#include <cjson/cJSON.h>

#define FILEIO_MAX_BYTES (4u << 20)   /* no data file of ours is near 4 MiB */

/* Where a path to read came from, which says what the game opens there:
 * every file is opened close-on-exec and never as a controlling terminal,
 * and only a path the player typed may wait. */
enum fileio_origin {
	/* typed by the player: links are followed, and it may be a pipe
	 * (`analyze <(generate)`), whose wait a signal (Ctrl-C) ends */
	FILEIO_TYPED,
	/* found by the game itself (a starter, a mission, a data file): a
	 * regular file, never a link, never waited on (a FIFO in its place
	 * is refused at once) */
	FILEIO_FOUND,
	/* one of the player's own files (settings, progress, recovery,
	 * designs by name, hand-ins): as FOUND, and the file and its folder
	 * owned by the effective user and writable by nobody else */
	FILEIO_OWN,
};

/* Reads the file at path, at most max_bytes, into a new NUL-terminated
 * buffer (free() it), its length in *len (may be NULL). On failure NULL
 * with "PATH: reason" in err. */
char *fileio_read(const char *path, enum fileio_origin origin,
    size_t max_bytes, size_t *len, char *err, size_t err_size);

/* Reads and parses a JSON file (cJSON_Delete() the result) with the
 * format's limits: over max_bytes, or nested deeper than max_depth (0:
 * cJSON's own limit), it is refused. On failure NULL with "PATH: line L,
 * column C: reason", "PATH: FIELD: reason" or the read's error. */
cJSON *fileio_read_json(const char *path, enum fileio_origin origin,
    size_t max_bytes, int max_depth, char *err, size_t err_size);

/* The folder part of path ("." when it has none). */
void fileio_dir_of(const char *path, char *dir, size_t size);

/* Parses len bytes of text named name (for messages): refuses NUL bytes
 * and \u0000 escapes, text that is not UTF-8, nesting past max_depth (0:
 * no limit of ours), anything but one JSON value, with "NAME: line L,
 * column C: reason", and a key given twice in one object, with "NAME:
 * FIELD: given more than once". */
cJSON *fileio_parse_json(const char *name, const char *text, size_t len,
    int max_depth, char *err, size_t err_size);

/* How a save may replace what is at its path. */
enum {
	/* replace a file that is read-only, another user's, or has other
	 * names (hard links), and a link itself rather than follow it */
	FILEIO_REPLACE = 1u << 0,
	/* no fsync: a copy that must outlive a crash of the game, not of the
	 * machine (the recovery copy kept after every change) */
	FILEIO_NO_SYNC = 1u << 1,
	/* a new file only the player may read (settings, progress,
	 * recovery, history) */
	FILEIO_PRIVATE = 1u << 2,
};

/* Replaces the file at path with len bytes of data, atomically: written to
 * a temporary file beside it (unnamed where the file system allows, so a
 * kill leaves nothing), flushed to disk, then renamed over it, so a crash
 * at any point leaves the old file or the new. The mode of an existing
 * file is kept; a new one is never writable by others. A link is followed
 * only when it and its target are the player's and its folder is not
 * writable by others; a FIFO, device or folder is never replaced; without
 * FILEIO_REPLACE, neither is a file that is read-only, another user's or
 * has other hard links. The player's own temporary files of that name
 * older than an hour are removed. On failure the old file is untouched,
 * and err says "PATH: reason". */
bool fileio_write_atomic(const char *path, const char *data, size_t len,
    unsigned how, char *err, size_t err_size);

/* Writes all len bytes to fd, going on after a signal; false on an
 * error (errno says which). */
bool fileio_write_fully(int fd, const char *data, size_t len);

/* Whether fileio_write_atomic() with how would write at path, without
 * writing: false with its "PATH: reason". */
bool fileio_may_replace(const char *path, unsigned how, char *err,
    size_t err_size);

/* The .json files of folder dir (not those below it), as "DIR/NAME"
 * paths in name order, at most max (free each); -1 when dir cannot be
 * opened. */
int fileio_json_files(const char *dir, char **paths, int max);

/* Makes the folder dir and every missing one above it (mode 0700, for a
 * player's own files); false with "PATH: reason" when one cannot be. */
bool fileio_make_dirs(const char *dir, char *err, size_t err_size);

#endif
