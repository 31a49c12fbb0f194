/*
 * Unsaved work kept when the game is stopped from outside: a hang-up (the
 * SSH link dropped), SIGTERM, or a terminal that went away. Each stop keeps
 * one file in $XDG_STATE_HOME/rbt/recovery/ (format "rbt-recovery",
 * docs/file-formats.md) holding the design, the file it came from, the
 * mission it was for, and when and why it was kept. The next start offers
 * them back; one stays until its design is saved or the player drops it.
 *
 * The faces call recovery_keep() once their loop has ended, not from a
 * signal handler: the handler only sets a flag.
 */
#ifndef RBT_RECOVERY_H
#define RBT_RECOVERY_H

#include <stdbool.h>
#include <stddef.h>

#include "../model/design.h"

struct session;

#define RECOVERY_MAX 64     /* files looked at; older ones stay on disk */

struct recovery {
	char file[4200];            /* the recovery file itself */
	struct design design;
	char path[4096];            /* where the design came from; "" */
	char mission[DESIGN_ID_SIZE]; /* the mission it was for; "" */
	char kept_at[32];           /* UTC, "2026-12-13 10:04" */
	char why[32];               /* what stopped it: "SIGTERM" */
};

/* Keeps the session's design if it has unsaved changes; why names what
 * stopped the game. True with the file's path in file when one was
 * written; false with nothing to keep (file "") or with the reason in err.
 * A read-only session keeps nothing. */
bool recovery_keep(struct session *s, const char *why, char *file,
    size_t file_size, char *err, size_t err_size);

/* What a face does when it is stopped: keeps the work as recovery_keep()
 * does, and writes the line to say so into msg ("" when nothing needed
 * keeping). sig is what stopped it: SIGHUP, SIGTERM, or 0 for a terminal
 * that went away. */
void recovery_keep_on_stop(struct session *s, int sig, char *msg,
    size_t size);

/* The kept files, newest first (free with recovery_free_list()); their
 * count, 0 when there are none or no folder. */
int recovery_list(char **files, int max);
void recovery_free_list(char **files, int n);

/* Loads one recovery file; false with "PATH: FIELD: reason". */
bool recovery_load(const char *file, struct recovery *out, char *err,
    size_t err_size);

/* The same from len bytes of text; name stands for the file in messages
 * and becomes out->file. */
bool recovery_parse(const char *name, const char *text, size_t len,
    struct recovery *out, char *err, size_t err_size);

/* Removes a recovery file; false with "PATH: reason". */
bool recovery_drop(const char *file, char *err, size_t err_size);

/* What a face says at its start when work is kept: one or two lines of
 * T.B.D.'s through the session's output; nothing when none is. */
void recovery_offer(struct session *s);

#endif
