/*
 * A command's result as labelled values, written either as aligned text in
 * the player's units ("  stall speed, flaps up   51.9 kt") or as one JSON
 * document in SI with keys that end in their unit ("stall_speed_m_s":
 * 26.7). A command fills a report the same way for both, so the text, the
 * JSON and a screen reader's reading never disagree.
 *
 *     struct report *r = report_begin(s, "Atmosphere at 1000 m");
 *     report_value(r, "density_kg_m3", "density", rho, Q_DENSITY);
 *     return report_end(r);
 *
 * Values are SI; each quantity kind knows its text units. Private to
 * src/game (faces see only the lines it prints).
 */
#ifndef RBT_REPORT_H
#define RBT_REPORT_H

#include <stdbool.h>
#include <stddef.h>

#include "../physics/perf.h"
#include "command.h"
#include "session.h"

struct cJSON;

enum qty {
	Q_NUMBER,        /* a plain number, 3 significant decimals */
	Q_RATIO,         /* L/D, aspect ratio: one decimal */
	Q_COEFF,         /* a lift coefficient: 3 decimals */
	Q_DRAG_COEFF,    /* a drag coefficient: 4 decimals */
	Q_DERIV,         /* a stability derivative: 4 decimals */
	Q_FRACTION,      /* 0..1, shown as a percentage */
	Q_MARGIN,        /* static margin: a fraction of the MAC, as % MAC */
	Q_LENGTH,        /* m | ft */
	Q_ALTITUDE,      /* m | ft */
	Q_GROUND,        /* a distance on the ground: m | ft, whole */
	Q_DISTANCE,      /* m: km | NM */
	Q_AREA,          /* m2 | ft2 */
	Q_SPEED,         /* m/s | kt */
	Q_CLIMB,         /* m/s | ft/min */
	Q_MASS,          /* kg | lb */
	Q_FUEL_FLOW,     /* kg/s: kg/h | lb/h */
	Q_FORCE,         /* N | lbf */
	Q_POWER,         /* W: kW | hp */
	Q_ANGLE,         /* rad: deg */
	Q_SLOPE,         /* per rad: per deg */
	Q_TIME,          /* s */
	Q_DURATION,      /* s: h and min */
	Q_TEMPERATURE,   /* K | deg C */
	Q_TEMP_DIFF,     /* K */
	Q_PRESSURE,      /* Pa | hPa */
	Q_DENSITY,       /* kg/m3 | slug/ft3 */
	Q_VISCOSITY,     /* Pa s */
	Q_WING_LOADING,  /* N/m2: kg/m2 | lb/ft2 */
	Q_POWER_LOADING, /* W/kg | hp/lb */
	Q_MACH,
	Q_COORD,         /* a coordinate as a fraction of chord: 6 decimals */
	Q_FREQ,          /* rad/s */
	Q_INERTIA,       /* kg m2 | slug ft2 */
	Q_RPM,           /* revolutions per second: rpm, whole */
	Q_TEXT,          /* a table column of text, not a number */
};

struct report;

/* Starts a report; title is its first line in text (not in JSON). */
struct report *report_begin(struct session *s, const char *title);

/* Starts a group: a nested object "key" in JSON (or the top level when key
 * is NULL), an indented block under its heading in text. Groups do not
 * nest; the next one closes this. */
void report_group(struct report *r, const char *key, const char *heading);

void report_value(struct report *r, const char *key, const char *label,
    double si, enum qty q);
void report_string(struct report *r, const char *key, const char *label,
    const char *value);

/* A value that is not there by choice (none stated): text in the text
 * faces, null in JSON. */
void report_none(struct report *r, const char *key, const char *label,
    const char *text);

/* A figure that cannot be found: "label  cannot be found: REASON" in text;
 * in JSON the key is null, and "not_found" (an object after the figures)
 * holds the reason under the same key. */
void report_unknown(struct report *r, const char *key, const char *label,
    const char *reason);

/* The same for a performance figure, the reason in words from why. */
void report_missing(struct report *r, const char *key, const char *label,
    enum perf_missing why);

/* Why a performance figure cannot be found, in words a student can read
 * ("no speed where lift equals weight ..."), into buf; no full stop. */
void report_missing_text(enum perf_missing why, char *buf, size_t size);
void report_bool(struct report *r, const char *key, const char *label,
    bool value);

/* A table: a JSON list "key" of objects; in text, a heading and a line per
 * row with every value labelled ("wing: C_D 0.0070, share 12.0 %"), never
 * columns a listener would have to keep in mind. The first column is a
 * name when first_key is not NULL; the others are of the given kinds (an
 * empty label leaves a value unlabelled). Rows follow with report_row(). */
void report_table(struct report *r, const char *key, const char *heading,
    const char *first_key, const char *first_label, int n_cols,
    const char *const *col_keys, const char *const *col_labels,
    const enum qty *col_qty);
void report_row(struct report *r, const char *first, const double *values);

/* A row whose columns of kind Q_TEXT take their text from texts[i] (the
 * others their number from values[i]; either array may hold gaps). */
void report_row_text(struct report *r, const char *first,
    const char *const *texts, const double *values);

/* An SI value as the report writes it in text, with its unit. */
void report_format(const struct report *r, double si, enum qty q, char *buf,
    size_t size);

/* The same outside a report, in session s's units and speech (metric, in
 * symbols, when s is NULL). */
void report_format_in(struct session *s, double si, enum qty q, char *buf,
    size_t size);

/* The same for a cell of the full-screen face, which no speech reads (a
 * screen reader has the text mode): units in symbols, so it fits. */
void report_format_cell(struct session *s, double si, enum qty q, char *buf,
    size_t size);

/* How q reads in s's units: the factor from SI, and its unit's symbol
 * ("kt") into *unit. */
double report_factor_in(const struct session *s, enum qty q,
    const char **unit);

/* A unit's symbol ("m/s", "%", "kg") as session s says it: the symbol, or
 * with speech on its words ("metres per second", "percent"). */
const char *report_unit(const struct session *s, const char *unit);

/* The wind in words for a header, in session s's units: "" when there is
 * none, else ", a headwind of 5.0 m/s", ", a tailwind of ...", ", wind
 * 5.0 m/s from the right of the runway, straight across" or ", wind
 * 5.0 m/s from 30 degrees right of the runway (a headwind of 4.3 m/s,
 * 2.5 m/s across)". from_rad is from the runway's heading, + right. */
void report_wind_words(struct session *s, double wind_mps, double from_rad,
    char *buf, size_t size);

/* A written text (a mission's, a design's, a drawing's description) with
 * each metric figure in it ("28 m/s", "1600 m") in session s's units,
 * rounded as a report would; newly allocated (free it). */
char *report_text_in(struct session *s, const char *text);

/* A value as the player typed it, in unit (its usage line's: "3 m"),
 * into buf; into other the same in the session's units when they differ
 * ("9.8 ft"), else "". */
void report_typed(struct session *s, double v, const char *unit, char *buf,
    size_t size, char *other, size_t other_size);

/* The same as one text: "3 m (9.8 ft)", or the player's first, "984 ft
 * (300 m)", when theirs_first; "3 m" alone when the units agree. */
void report_typed_pair(struct session *s, double v, const char *unit,
    bool theirs_first, char *buf, size_t size);

/* Says T.B.D.'s line (a mission's text, or the game's) in s's units. */
void report_tbd(struct session *s, const char *text);

/* The text of the report's first value ("27.4 m/s"), NULL for none: a
 * title can say the answer's headline. */
const char *report_first_value(const struct report *r);

/* Replaces the report's title (begun with one). */
void report_set_title(struct report *r, const char *title);

/* The session the report speaks to (NULL outside any). */
struct session *report_session(const struct report *r);

/* A line of text only ("  label  text"), for what JSON gives another way. */
void report_note(struct report *r, const char *label, const char *text);

/* A JSON value under key (the report takes it), for what text gives
 * another way; NULL is ignored. */
void report_json(struct report *r, const char *key, struct cJSON *item);

/* A warning in words: the "warnings" list in JSON, a "Warning:" line at
 * the end in text. */
void report_warning(struct report *r, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Writes the report to the session and frees it; CMD_OK. */
enum cmd_status report_end(struct report *r);

/* Frees the report without writing it (one begun for its units only). */
void report_free(struct report *r);

#endif
