/*
 * A class's drop folder on one multi-user machine, without a network: the
 * teacher makes it (handin_setup), students write into it but cannot list
 * it or change what others wrote, and each hand-in is a new file that is
 * never replaced and never written through a link (handin_write).
 *
 * The folder is mode 1733 (anyone may add a file, no one but its owner may
 * list it, the sticky bit keeps each file its writer's), or 3730 with a
 * class group (only the group may add; files take the group). A hand-in's
 * name is LOGIN-MISSION-UTC-RANDOM.json: the random part, 64 bits from the
 * kernel, is what keeps another student from guessing it, as the file is
 * readable (the teacher, who owns the folder but not the file, must read
 * it).
 */
#ifndef RBT_HANDIN_H
#define RBT_HANDIN_H

#include <stdbool.h>
#include <stddef.h>

/* Makes dir the drop folder (or makes an existing folder of the caller's
 * one): mode 1733, or 3730 owned by group when group is not NULL. False
 * with "PATH: reason". */
bool handin_setup(const char *dir, const char *group, char *err,
    size_t err_size);

/* Whether dir is safe to hand in to: a folder (not a link to one) that
 * others can write only with the sticky bit set. False with the reason. */
bool handin_folder_safe(const char *dir, char *err, size_t err_size);

/* The login of the real user (not the effective one), or its uid in
 * digits. */
void handin_login(char *buf, size_t size);

/* Writes len bytes as a new file LOGIN-MISSION-UTC-RANDOM.json in dir,
 * under a temporary name first and linked into place: it never replaces
 * a file and never follows a link. Its name (not the folder) into name.
 * False with "PATH: reason", nothing left behind. */
bool handin_write(const char *dir, const char *mission, const char *data,
    size_t len, char *name, size_t name_size, char *err, size_t err_size);

#endif
