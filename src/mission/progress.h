/*
 * A player's progress through the missions (format "rbt-progress", in
 * $XDG_DATA_HOME/rbt/progress.json): for each mission, whether it has been
 * passed, how many times it was submitted, and the best count of
 * requirements met. The design the player last submitted for a mission is
 * kept beside it as a design file (mission-designs/ID.json in the same
 * folder).
 * Saved atomically; a progress file that fails to load is not written over.
 */
#ifndef RBT_PROGRESS_H
#define RBT_PROGRESS_H

#include <stdbool.h>
#include <stddef.h>

#include "../model/design.h"

#define PROGRESS_FORMAT_VERSION 1
#define PROGRESS_MISSIONS_MAX 128

struct mission_progress {
	char id[DESIGN_ID_SIZE];
	bool passed;
	int submits;
	int best_met;
	/* The last submission's predictions (`predict`): how many were made,
	 * and how many came true. */
	int predictions, predictions_right;
};

struct progress {
	int n;
	struct mission_progress missions[PROGRESS_MISSIONS_MAX];
};

/* The entry of mission id, or NULL. */
const struct mission_progress *progress_find(const struct progress *p,
    const char *id);

/* Records a submission of mission id that met `met` requirements. */
void progress_record(struct progress *p, const char *id, int met,
    bool passed);

/* Notes the predictions of mission id's last submission (recorded
 * first). */
void progress_note_predictions(struct progress *p, const char *id, int made,
    int right);

/* Loads path (a missing file is an empty progress, true); false with
 * "PATH: FIELD: reason", *out untouched. */
bool progress_load(const char *path, struct progress *out, char *err,
    size_t err_size);
bool progress_parse(const char *name, const char *text, size_t len,
    struct progress *out, char *err, size_t err_size);
bool progress_save(const char *path, const struct progress *p, char *err,
    size_t err_size);

/* Holds the lock beside path (PATH.lock, the player's own) so that two
 * sessions on one home each add their submission to the file, one after
 * the other, and neither's is lost; a descriptor for progress_unlock(), or
 * -1 with "PATH: reason" when it cannot be taken. */
int progress_lock(const char *path, char *err, size_t err_size);
void progress_unlock(int fd);

#endif
