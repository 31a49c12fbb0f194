/*
 * The player's settings (format "rbt-settings", docs/file-formats.md):
 * the units of text and whether units are spoken as words. Kept in
 * $XDG_CONFIG_HOME/rbt/settings.json (by default ~/.config/rbt), loaded at
 * the start and saved, atomically, when one changes. No curses, no
 * readline.
 */
#ifndef RBT_SETTINGS_H
#define RBT_SETTINGS_H

#include <stdbool.h>
#include <stddef.h>

#define SETTINGS_FORMAT_VERSION 1
#define SETTINGS_FILE_MAX_BYTES (64u << 10)

enum settings_verbosity { VERBOSITY_BRIEF, VERBOSITY_NORMAL, VERBOSITY_FULL };

#define SETTINGS_ANNOUNCE_MAX_S 600.0

/* How pictures are drawn: plain ASCII, UTF-8 line characters, or those
 * with the designer's views in braille dots (two by four to a cell). */
enum drawing_style { DRAWING_ASCII, DRAWING_UTF8, DRAWING_BRAILLE };

/* The style's name in the settings file and the drawing command ("ascii",
 * "utf8", "braille"), and back (false for another word). */
const char *drawing_style_name(enum drawing_style d);
bool drawing_style_parse(const char *word, enum drawing_style *out);

struct settings {
	bool aviation_units;    /* ft, kt, lb, hp instead of m, m/s, kg, kW */
	bool speech;            /* "metres per second" instead of "m/s" */
	bool speech_stated;     /* the file says which (ACCESSIBLE then does
	                         * not turn it on) */
	enum settings_verbosity verbosity;
	bool bell;              /* a bell at the stall warning and the end */
	double announce_s;      /* a reading every so many seconds of a long
	                         * wait; 0: none */
	enum drawing_style drawing;
};

/* The defaults: metric, symbols, normal verbosity, no bell, no
 * announcements. */
struct settings settings_default(void);

/* Where the settings file is ($XDG_CONFIG_HOME/rbt/settings.json, else
 * ~/.config/rbt/settings.json); false when there is no home for it. */
bool settings_path(char *buf, size_t size);

/* Loads path into *out. A missing file is not an error (the defaults,
 * true, *missing set); any other failure returns false with "PATH: FIELD:
 * reason" in err and *out untouched. */
bool settings_load(const char *path, struct settings *out, bool *missing,
    char *err, size_t err_size);

/* The same from len bytes of text named name (for the fuzzer). */
bool settings_parse(const char *name, const char *text, size_t len,
    struct settings *out, char *err, size_t err_size);

/* Saves atomically, making the folder; false with "PATH: reason". */
bool settings_save(const char *path, const struct settings *s, char *err,
    size_t err_size);

#endif
