/*
 * Reports: see report.h. A report keeps the JSON tree and the text lines
 * side by side as it is filled, and writes one of them at the end.
 */
#include "report.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "../model/numbers.h"
#include "../model/spoken.h"
#include "../model/xalloc.h"

#define COLS_MAX 8
#define CELL_LEN 64

enum line_kind { LINE_TITLE, LINE_HEADING, LINE_PAIR, LINE_ROW,
	LINE_WARNING };

struct text_line {
	enum line_kind kind;
	int block;                  /* lines of a block align together */
	int n_cells;
	char cells[COLS_MAX][CELL_LEN];
	char *text;                 /* title, heading, warning, a pair's value */
};

struct report {
	struct session *s;
	cJSON *root, *group, *table, *warnings, *not_found;
	const char *table_keys[COLS_MAX];
	const char *table_labels[COLS_MAX];
	const char *table_first_key;
	enum qty table_qty[COLS_MAX];
	int table_cols;
	struct text_line *lines;
	int n_lines, cap_lines, block;
	bool indented;
	bool symbols;        /* units as symbols whatever the speech setting */
};

/* How a quantity reads in text: unit, factor from SI, decimals. */
struct qty_text {
	const char *unit;
	double factor;
	int decimals;
};

#define KT (1.0 / 0.514444)
#define FT (1.0 / 0.3048)

static const struct qty_text qty_texts[][2] = {
	[Q_NUMBER] = { { "", 1, -1 }, { "", 1, -1 } },
	[Q_RATIO] = { { "", 1, 1 }, { "", 1, 1 } },
	[Q_COEFF] = { { "", 1, 3 }, { "", 1, 3 } },
	[Q_DRAG_COEFF] = { { "", 1, 4 }, { "", 1, 4 } },
	[Q_DERIV] = { { "", 1, 4 }, { "", 1, 4 } },
	[Q_FRACTION] = { { "%", 100, 1 }, { "%", 100, 1 } },
	[Q_MARGIN] = { { "% MAC", 100, 1 }, { "% MAC", 100, 1 } },
	[Q_LENGTH] = { { "m", 1, 2 }, { "ft", FT, 1 } },
	[Q_ALTITUDE] = { { "m", 1, 0 }, { "ft", FT, 0 } },
	[Q_GROUND] = { { "m", 1, 0 }, { "ft", FT, 0 } },
	[Q_DISTANCE] = { { "km", 1e-3, 1 }, { "NM", 1.0 / 1852.0, 1 } },
	[Q_AREA] = { { "m2", 1, 2 }, { "ft2", FT * FT, 1 } },
	[Q_SPEED] = { { "m/s", 1, 1 }, { "kt", KT, 1 } },
	[Q_CLIMB] = { { "m/s", 1, 2 }, { "ft/min", FT * 60.0, 0 } },
	[Q_MASS] = { { "kg", 1, 1 }, { "lb", 1.0 / 0.45359237, 1 } },
	[Q_FUEL_FLOW] = { { "kg/h", 3600.0, 1 },
		{ "lb/h", 3600.0 / 0.45359237, 1 } },
	[Q_FORCE] = { { "N", 1, 0 }, { "lbf", 1.0 / 4.4482216152605, 0 } },
	[Q_POWER] = { { "kW", 1e-3, 1 }, { "hp", 1.0 / 745.69987158, 0 } },
	[Q_ANGLE] = { { "deg", 180.0 / M_PI, 2 }, { "deg", 180.0 / M_PI, 2 } },
	[Q_SLOPE] = { { "per deg", M_PI / 180.0, 4 },
		{ "per deg", M_PI / 180.0, 4 } },
	[Q_TIME] = { { "s", 1, 1 }, { "s", 1, 1 } },
	[Q_DURATION] = { { "", 1, 0 }, { "", 1, 0 } },
	[Q_TEMPERATURE] = { { "K", 1, 2 }, { "deg C", 1, 1 } },
	[Q_TEMP_DIFF] = { { "K", 1, 1 }, { "K", 1, 1 } },
	[Q_PRESSURE] = { { "Pa", 1, 0 }, { "hPa", 0.01, 1 } },
	[Q_DENSITY] = { { "kg/m3", 1, 4 }, { "slug/ft3", 0.00194032, 6 } },
	[Q_VISCOSITY] = { { "Pa s", 1, -1 }, { "Pa s", 1, -1 } },
	[Q_WING_LOADING] = { { "kg/m2", 1.0 / 9.80665, 1 },
		{ "lb/ft2", 1.0 / 47.880259, 1 } },
	[Q_POWER_LOADING] = { { "W/kg", 1, 1 },
		{ "hp/lb", 0.45359237 / 745.69987158, 4 } },
	[Q_MACH] = { { "", 1, 3 }, { "", 1, 3 } },
	[Q_COORD] = { { "", 1, 6 }, { "", 1, 6 } },
	[Q_FREQ] = { { "rad/s", 1, 2 }, { "rad/s", 1, 2 } },
	[Q_INERTIA] = { { "kg m2", 1, -1 }, { "slug ft2", 1.0 / 1.3558179, -1 } },
	[Q_RPM] = { { "rpm", 60, 0 }, { "rpm", 60, 0 } },
	[Q_TEXT] = { { "", 1, 0 }, { "", 1, 0 } },
};

const char *report_unit(const struct session *s, const char *unit)
{
	return s != NULL && session_speech(s) ? spoken_unit(unit) : unit;
}

/* Symbols a screen reader would spell out, as words. */
static const char *spoken_symbol(const char *label)
{
	static const char *const words[][2] = {
		{ "C_D", "drag coefficient" }, { "C_L", "lift coefficient" },
		{ "L/D", "lift to drag" },
	};

	for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
		if (strcmp(words[i][0], label) == 0)
			return words[i][1];
	return label;
}

/* The report's units and speech: metric, in symbols, without a session
 * (a flight run outside any). */
static bool aviation(const struct report *r)
{
	return r->s != NULL && session_units(r->s) == UNITS_AVIATION;
}

static bool speech(const struct report *r)
{
	return r->s != NULL && !r->symbols && session_speech(r->s);
}

static const struct qty_text *text_of(const struct report *r, enum qty q)
{
	return &qty_texts[q][aviation(r)];
}

/* The number in text units, without the unit. */
static void format_number(const struct report *r, double si, enum qty q,
    char *buf, size_t size)
{
	const struct qty_text *t = text_of(r, q);
	double v = si * t->factor;

	if (q == Q_TEMPERATURE && aviation(r))
		v = si - 273.15;
	if (!isfinite(v))
		snprintf(buf, size, "none");
	else if (t->decimals < 0 && (q == Q_NUMBER || q == Q_INERTIA) &&
	    fabs(v) >= 1e4 && fabs(v) < 1e15) {
		/* A Reynolds number (or a jet's inertia) in full, to three
		 * figures: the rest is noise, and long to hear. */
		double step = pow(10.0, floor(log10(fabs(v))) - 2.0);
		snprintf(buf, size, "%.0f", round(v / step) * step);
	}
	else if (t->decimals < 0 && speech(r))
		numbers_plain(v, 4, buf, size);   /* an exponent is said as letters */
	else if (t->decimals < 0)
		snprintf(buf, size, "%.4g", v);
	else if (q == Q_TIME && v != 0.0 && fabs(v) < 1.0)
		snprintf(buf, size, "%.2f", v);   /* a time constant: 0.15 s */
	else
		snprintf(buf, size, "%.*f", t->decimals, v);
	if (strcmp(buf, "-0") == 0 || strncmp(buf, "-0.", 3) == 0) {
		bool zero = true;
		for (const char *c = buf + 1; *c; c++)
			zero &= *c == '0' || *c == '.';
		if (zero)
			memmove(buf, buf + 1, strlen(buf));
	}
}

static void format_value(const struct report *r, double si, enum qty q,
    char *buf, size_t size)
{
	const struct qty_text *t;

	/* Under a kilometre (a nautical mile) a distance reads in metres
	 * (feet): "240 m", not "0.2 km". */
	if (q == Q_DISTANCE && fabs(si) < (aviation(r) ? 1852.0 : 1000.0))
		q = Q_GROUND;
	t = text_of(r, q);
	if (q == Q_DURATION && isfinite(si)) {
		long min = lround(si / 60.0);
		if (min >= 60)
			snprintf(buf, size, "%ld h %02ld min", min / 60, min % 60);
		else
			snprintf(buf, size, "%ld min", min);
		return;
	}
	format_number(r, si, q, buf, size);
	if (t->unit[0] != '\0' && isfinite(si))
		snprintf(buf + strlen(buf), size - strlen(buf), " %s",
		    speech(r) ? spoken_unit(t->unit) : t->unit);
	if (q == Q_TEMPERATURE && !aviation(r) &&
	    isfinite(si))
		snprintf(buf + strlen(buf), size - strlen(buf), " (%.1f degrees "
		    "Celsius)", si - 273.15);
}

void report_format(const struct report *r, double si, enum qty q, char *buf,
    size_t size)
{
	format_value(r, si, q, buf, size);
}

double report_factor_in(const struct session *s, enum qty q,
    const char **unit)
{
	const struct qty_text *t = &qty_texts[q][s != NULL &&
	    session_units(s) == UNITS_AVIATION];

	*unit = t->unit;
	return t->factor;
}

void report_format_in(struct session *s, double si, enum qty q, char *buf,
    size_t size)
{
	struct report r = { .s = s };

	format_value(&r, si, q, buf, size);
}

void report_format_cell(struct session *s, double si, enum qty q, char *buf,
    size_t size)
{
	struct report r = { .s = s, .symbols = true };

	format_value(&r, si, q, buf, size);
}

/* Metric units a written text may hold, and the quantity each is. */
static const struct {
	const char *symbol;
	double to_si;
	enum qty q;
} text_units[] = {
	{ "m", 1.0, Q_GROUND }, { "km", 1000.0, Q_DISTANCE },
	{ "m/s", 1.0, Q_SPEED }, { "km/h", 1.0 / 3.6, Q_SPEED },
	{ "kg", 1.0, Q_MASS }, { "kW", 1000.0, Q_POWER }, { "m2", 1.0, Q_AREA },
	{ "N", 1.0, Q_FORCE }, { "kg/h", 1.0 / 3600.0, Q_FUEL_FLOW },
};

struct text_in {
	struct session *s;
	const char *line;
};

/* A speed in a sentence about climbing or sinking is a vertical speed. */
static bool about_climbing(const char *line, const char *at)
{
	const char *from = at - line > 60 ? at - 60 : line;
	char before[64];

	snprintf(before, sizeof before, "%.*s", (int)(at - from), from);
	return strstr(before, "climb") != NULL || strstr(before, "sink") != NULL ||
	    strstr(before, "vertical") != NULL;
}

/* The quantity a metric figure v written in unit is, and its SI value;
 * false for a unit that is the same in every system (or unknown). */
static bool metric_figure(double v, const char *unit, double *si,
    enum qty *q)
{
	for (size_t i = 0; i < sizeof text_units / sizeof text_units[0]; i++) {
		if (strcmp(text_units[i].symbol, unit) != 0)
			continue;
		*q = text_units[i].q;
		if (*q == Q_GROUND && v < 100.0)
			*q = Q_LENGTH;   /* "2.5 m": a part, to a decimal */
		*si = v * text_units[i].to_si;
		return true;
	}
	return false;
}

/* Whether the text before open (a '(') ends in a figure in other units
 * than metric: "984 ft (300 m)". */
static bool after_other_units(const char *line, const char *open)
{
	const char *end = open, *word;
	size_t n;

	while (end > line && end[-1] == ' ')
		end--;
	for (word = end; word > line && word[-1] != ' '; word--)
		;
	n = (size_t)(end - word);
	/* An aviation unit of the quantities' table that is not also metric. */
	for (size_t q = 0; q < sizeof qty_texts / sizeof qty_texts[0]; q++) {
		const char *u = qty_texts[q][1].unit;
		if (strcmp(u, qty_texts[q][0].unit) != 0 && strlen(u) == n &&
		    strncmp(word, u, n) == 0)
			return true;
	}
	return false;
}

static bool number_in_units(void *user, const struct spoken_number *n,
    char *buf, size_t size)
{
	const struct text_in *t = user;
	char digits[64];
	size_t k = 0;
	double v, si;
	enum qty q;

	const char *after = n->exponent + n->exponent_length +
	    (n->unit != NULL ? n->unit_gap + strlen(n->unit) : 0);

	if (n->unit == NULL || n->exponent_length > 0)
		return false;
	/* "3 m (9.8 ft)" and "984 ft (300 m)" give both already. */
	if (strncmp(after, " (", 2) == 0 && isdigit((unsigned char)after[2]))
		return false;
	if (n->text > t->line && n->text[-1] == '(' && *after == ')' &&
	    after_other_units(t->line, n->text - 1))
		return false;
	for (size_t i = 0; i < n->length && k + 1 < sizeof digits; i++)
		if (n->text[i] != ',')
			digits[k++] = n->text[i];
	digits[k] = '\0';
	v = strtod(digits, NULL);
	if (!metric_figure(v, n->unit, &si, &q))
		return false;
	if (q == Q_SPEED && about_climbing(t->line, n->text))
		q = Q_CLIMB;
	report_format_in(t->s, si, q, buf, size);
	return true;
}

void report_typed(struct session *s, double v, const char *unit, char *buf,
    size_t size, char *other, size_t other_size)
{
	double si;
	enum qty q;

	snprintf(buf, size, "%g%s%s", v, unit[0] ? " " : "",
	    report_unit(s, unit));
	other[0] = '\0';
	if (s != NULL && session_units(s) == UNITS_AVIATION &&
	    metric_figure(v, unit, &si, &q))
		report_format_in(s, si, q, other, other_size);
}

void report_typed_pair(struct session *s, double v, const char *unit,
    bool theirs_first, char *buf, size_t size)
{
	char typed[64], other[64];

	report_typed(s, v, unit, typed, sizeof typed, other, sizeof other);
	if (other[0] == '\0')
		snprintf(buf, size, "%s", typed);
	else
		snprintf(buf, size, "%s (%s)", theirs_first ? other : typed,
		    theirs_first ? typed : other);
}

char *report_text_in(struct session *s, const char *text)
{
	struct text_in t = { s, text };

	if (s == NULL || session_units(s) != UNITS_AVIATION)
		return xstrdup(text);
	return spoken_rewrite_dup(text, number_in_units, &t);
}

void report_tbd(struct session *s, const char *text)
{
	char *said = report_text_in(s, text);

	session_printf(s, "T.B.D.: %s", said);
	free(said);
}

void report_wind_words(struct session *s, double wind_mps, double from_rad,
    char *buf, size_t size)
{
	double deg = remainder(from_rad * 180.0 / M_PI, 360.0);
	char v[64], head[64], across[64];

	buf[0] = '\0';
	if (!(wind_mps > 0.0))
		return;
	report_format_in(s, wind_mps, Q_SPEED, v, sizeof v);
	if (fabs(deg) < 0.5 || fabs(deg) > 179.5) {
		snprintf(buf, size, ", a %s of %s", fabs(deg) < 0.5 ? "headwind" :
		    "tailwind", v);
		return;
	}
	if (fabs(fabs(deg) - 90.0) < 0.5) {
		snprintf(buf, size, ", wind %s from the %s of the runway, straight "
		    "across", v, deg > 0.0 ? "right" : "left");
		return;
	}
	report_format_in(s, fabs(wind_mps * cos(from_rad)), Q_SPEED, head,
	    sizeof head);
	report_format_in(s, fabs(wind_mps * sin(from_rad)), Q_SPEED, across,
	    sizeof across);
	snprintf(buf, size, ", wind %s from %.0f degrees %s of the runway (a %s "
	    "of %s, %s across)", v, fabs(deg), deg > 0.0 ? "right" : "left",
	    fabs(deg) <= 90.0 ? "headwind" : "tailwind", head, across);
}

static struct text_line *add_line(struct report *r, enum line_kind kind)
{
	struct text_line *l;

	if (r->n_lines == r->cap_lines) {
		r->cap_lines = r->cap_lines ? 2 * r->cap_lines : 32;
		r->lines = xrealloc(r->lines, (size_t)r->cap_lines * sizeof *l);
	}
	l = &r->lines[r->n_lines++];
	memset(l, 0, sizeof *l);
	l->kind = kind;
	l->block = r->block;
	return l;
}

struct report *report_begin(struct session *s, const char *title)
{
	struct report *r = xcalloc(1, sizeof *r);

	r->s = s;
	r->root = cJSON_CreateObject();
	r->group = r->root;
	if (r->root == NULL) {
		fprintf(stderr, "rbt: out of memory\n");
		abort();
	}
	if (title != NULL)
		add_line(r, LINE_TITLE)->text = xstrdup(title);
	return r;
}

static void end_table(struct report *r)
{
	if (r->table != NULL) {
		r->table = NULL;
		r->block++;
	}
}

void report_group(struct report *r, const char *key, const char *heading)
{
	end_table(r);
	r->block++;
	r->group = key != NULL ? cJSON_AddObjectToObject(r->root, key) : r->root;
	add_line(r, LINE_HEADING)->text = xstrdup(heading);
	r->indented = true;
}

static void add_pair_as_written(struct report *r, const char *label,
    const char *value)
{
	struct text_line *l;

	end_table(r);
	l = add_line(r, LINE_PAIR);
	snprintf(l->cells[0], CELL_LEN, "%s", label);
	l->text = xstrdup(value);     /* a description may be long */
	l->n_cells = 1;
}

/* A pair whose figures are in the player's units, but for an equation's
 * numbers, which are SI by their label. */
static void add_pair(struct report *r, const char *label, const char *value)
{
	char *shown;

	if (strstr(label, "(SI)") != NULL) {
		add_pair_as_written(r, label, value);
		return;
	}
	shown = report_text_in(r->s, value);
	add_pair_as_written(r, label, shown);
	free(shown);
}

void report_value(struct report *r, const char *key, const char *label,
    double si, enum qty q)
{
	char buf[CELL_LEN];

	format_value(r, si, q, buf, sizeof buf);
	add_pair(r, label, buf);
	if (isfinite(si)) {
		cJSON_AddNumberToObject(r->group, key, si);
		session_note_shown(r->s, key);
	} else
		cJSON_AddNullToObject(r->group, key);
}

/* Keys whose value is a name, kept as written: "57.6 kW electric motor"
 * is what the catalog calls it. */
static bool names_something(const char *key)
{
	static const char *const keys[] = { "name", "design", "file", "id",
	    "part", "title", "path" };

	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
		if (strcmp(key, keys[i]) == 0)
			return true;
	return false;
}

void report_string(struct report *r, const char *key, const char *label,
    const char *value)
{
	if (names_something(key))
		add_pair_as_written(r, label, value);
	else
		add_pair(r, label, value);
	cJSON_AddStringToObject(r->group, key, value);
}

void report_none(struct report *r, const char *key, const char *label,
    const char *text)
{
	add_pair(r, label, text);
	cJSON_AddNullToObject(r->group, key);
}

void report_unknown(struct report *r, const char *key, const char *label,
    const char *reason)
{
	char text[512];

	snprintf(text, sizeof text, "cannot be found: %s", reason);
	add_pair(r, label, text);
	cJSON_AddNullToObject(r->group, key);
	if (r->not_found == NULL)
		r->not_found = cJSON_CreateObject();
	cJSON_DeleteItemFromObject(r->not_found, key);
	cJSON_AddStringToObject(r->not_found, key, reason);
}

void report_missing_text(enum perf_missing why, char *buf, size_t size)
{
	switch (why) {
	case PERF_FOUND:
		snprintf(buf, size, "it was found");
		return;
	case PERF_NO_POSITIVE_LIFT:
		snprintf(buf, size, "even with the elevator at its stop the tail "
		    "cannot hold the nose for any positive lift");
		return;
	case PERF_STALL_PAST_MACH:
		snprintf(buf, size, "even at Mach %.2f, where the model stops, the "
		    "most lift the wing can be trimmed to is less than the weight",
		    PERF_MACH_LIMIT);
		return;
	case PERF_NO_LEVEL_FLIGHT:
		snprintf(buf, size, "no speed where lift equals weight with the "
		    "nose held, from just above the stall up to six times the stall "
		    "speed or Mach %.2f", PERF_MACH_LIMIT);
		return;
	case PERF_NO_LIFT_SLOPE:
		snprintf(buf, size, "the wing gives no lift slope where it trims, "
		    "as past a stall, so more angle of attack gives no more lift");
		return;
	case PERF_THRUST_BELOW_DRAG:
		snprintf(buf, size, "even at full throttle the thrust is below the "
		    "drag from the best lift-to-drag speed up, so it cannot hold "
		    "level flight");
		return;
	case PERF_FASTER_THAN_MODEL:
		snprintf(buf, size, "at full throttle it is still gaining speed at "
		    "Mach %.2f, where the model stops", PERF_MACH_LIMIT);
		return;
	case PERF_NO_CLIMB_OUT:
		snprintf(buf, size, "it lifts off but does not climb to %.0f m "
		    "(50 ft) within %.0f s, the lift-off's attitude held",
		    PERF_LANDING_HEIGHT_M, PERF_CLIMB_OUT_LIMIT_S);
		return;
	case PERF_NO_RESERVE_RULE:
		snprintf(buf, size, "no rule says what reserve a battery keeps (the "
		    "ranges with reserves are a propeller's 45 minutes and a jet's "
		    "NBAA IFR)");
		return;
	case PERF_RESERVE_TAKES_ALL:
		snprintf(buf, size, "the reserve the rules ask for needs all its "
		    "fuel, or more");
		return;
	case PERF_NO_LIFTOFF:
		snprintf(buf, size, "it does not lift off within %.0f minutes at "
		    "full throttle", PERF_TAKEOFF_LIMIT_S / 60.0);
		return;
	case PERF_NO_LANDING:
		snprintf(buf, size, "the landing autopilot did not bring it to a "
		    "stop in one piece, from %.0f m at %.1f times the stall speed "
		    "with the landing flaps, power off", PERF_LANDING_HEIGHT_M,
		    PERF_APPROACH_FACTOR);
		return;
	case PERF_NO_ENGINE:
		snprintf(buf, size, "it has no engine");
		return;
	case PERF_CRUISE_BEYOND_LIFT:
		snprintf(buf, size, "at the cruise speed it needs more lift than it "
		    "can be trimmed to, as that speed is below its stall");
		return;
	case PERF_CRUISE_ELEVATOR:
		snprintf(buf, size, "at the cruise speed the elevator reaches its "
		    "stop before it holds the nose");
		return;
	case PERF_CRUISE_NO_TRIM:
		snprintf(buf, size, "at the cruise speed no trim is found");
		return;
	case PERF_CRUISE_PAST_MACH:
		snprintf(buf, size, "the cruise speed is beyond Mach %.1f, where the "
		    "model stops", PHYS_MACH_MAX);
		return;
	case PERF_CRUISE_THRUST_SHORT:
		snprintf(buf, size, "at the cruise speed even full throttle gives "
		    "less thrust than the drag, so it cannot hold that speed level");
		return;
	case PERF_NO_GEAR:
		snprintf(buf, size, "its wheels are no lower than its centre of "
		    "mass, so it cannot stand on them (lower the gear part's z_m or "
		    "raise its wheel_drop_m)");
		return;
	case PERF_CLIMB_BELOW_FIELD:
		snprintf(buf, size, "even at the field it climbs no faster than "
		    "%.0f ft/min at full throttle", PERF_SERVICE_CLIMB_MPS * 60.0 /
		    0.3048);
		return;
	case PERF_CLIMB_PAST_MODEL:
		snprintf(buf, size, "it still climbs at %.0f m, where the search "
		    "stops below the model's atmosphere's top", PERF_CEILING_TOP_M);
		return;
	case PERF_OUTSIDE_MODEL:
	case PERF_MISSING_COUNT:
		break;
	}
	snprintf(buf, size, "the model's formulas do not reach this case");
}

void report_missing(struct report *r, const char *key, const char *label,
    enum perf_missing why)
{
	char reason[256];

	report_missing_text(why, reason, sizeof reason);
	report_unknown(r, key, label, reason);
}

void report_bool(struct report *r, const char *key, const char *label,
    bool value)
{
	add_pair(r, label, value ? "yes" : "no");
	cJSON_AddBoolToObject(r->group, key, value);
}

void report_table(struct report *r, const char *key, const char *heading,
    const char *first_key, const char *first_label, int n_cols,
    const char *const *col_keys, const char *const *col_labels,
    const enum qty *col_qty)
{
	(void)first_label;
	end_table(r);
	r->block++;
	if (n_cols > COLS_MAX - 1)
		n_cols = COLS_MAX - 1;
	r->table = cJSON_AddArrayToObject(r->group, key);
	r->table_first_key = first_key;
	r->table_cols = n_cols;
	add_line(r, LINE_HEADING)->text = xstrdup(heading);
	for (int i = 0; i < n_cols; i++) {
		r->table_keys[i] = col_keys[i];
		r->table_labels[i] = col_labels[i];
		r->table_qty[i] = col_qty[i];
	}
}

void report_row_text(struct report *r, const char *first,
    const char *const *texts, const double *values)
{
	char line[COLS_MAX * (CELL_LEN + 32)], v[CELL_LEN];
	size_t n = 0;
	cJSON *o;

	if (r->table == NULL)
		return;
	o = cJSON_CreateObject();
	cJSON_AddItemToArray(r->table, o);
	/* A row is a sentence with every value labelled, so it reads the same
	 * aloud as on the screen: "wing: C_D 0.0070, share 12.0 %". */
	line[0] = '\0';
	if (r->table_first_key != NULL) {
		n += (size_t)snprintf(line, sizeof line, "%s:", first);
		cJSON_AddStringToObject(o, r->table_first_key, first);
	}
	for (int i = 0; i < r->table_cols; i++) {
		const char *key = r->table_keys[i], *label = r->table_labels[i];
		if (r->table_qty[i] == Q_TEXT) {
			snprintf(v, sizeof v, "%s", texts[i]);
			cJSON_AddStringToObject(o, key, texts[i]);
		} else {
			format_value(r, values[i], r->table_qty[i], v, sizeof v);
			if (isfinite(values[i]))
				cJSON_AddNumberToObject(o, key, values[i]);
			else
				cJSON_AddNullToObject(o, key);
		}
		if (session_speech(r->s))
			label = spoken_symbol(label);
		if (n < sizeof line)
			n += (size_t)snprintf(line + n, sizeof line - n, "%s%s%s%s",
			    i > 0 ? "," : "", n > 0 ? " " : "", label, label[0] ?
			    " " : "");
		if (n < sizeof line)
			n += (size_t)snprintf(line + n, sizeof line - n, "%s", v);
	}
	add_line(r, LINE_ROW)->text = xstrdup(line);
}

void report_row(struct report *r, const char *first, const double *values)
{
	report_row_text(r, first, NULL, values);
}

const char *report_first_value(const struct report *r)
{
	for (int i = 0; i < r->n_lines; i++)
		if (r->lines[i].kind == LINE_PAIR)
			return r->lines[i].text;
	return NULL;
}

void report_set_title(struct report *r, const char *title)
{
	if (r->n_lines == 0 || r->lines[0].kind != LINE_TITLE)
		return;
	free(r->lines[0].text);
	r->lines[0].text = xstrdup(title);
}

struct session *report_session(const struct report *r)
{
	return r->s;
}

void report_note(struct report *r, const char *label, const char *text)
{
	add_pair(r, label, text);
}

void report_json(struct report *r, const char *key, cJSON *item)
{
	if (item != NULL)
		cJSON_AddItemToObject(r->group, key, item);
}

void report_warning(struct report *r, const char *fmt, ...)
{
	char buf[1024];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	if (r->warnings == NULL)
		r->warnings = cJSON_CreateArray();
	cJSON_AddItemToArray(r->warnings, cJSON_CreateString(buf));
	add_line(r, LINE_WARNING)->text = report_text_in(r->s, buf);
}

/* Widths of each column over the lines of a block starting at first. */
static void block_widths(const struct report *r, int first, int *w)
{
	memset(w, 0, COLS_MAX * sizeof *w);
	for (int i = first; i < r->n_lines && r->lines[i].block ==
	    r->lines[first].block; i++)
		for (int c = 0; c < r->lines[i].n_cells; c++) {
			int len = (int)strlen(r->lines[i].cells[c]);
			if (len > w[c])
				w[c] = len;
		}
}

static void write_text(struct report *r)
{
	int w[COLS_MAX], block = -1;

	for (int i = 0; i < r->n_lines; i++) {
		const struct text_line *l = &r->lines[i];
		if (l->block != block) {
			block = l->block;
			block_widths(r, i, w);
		}
		switch (l->kind) {
		case LINE_TITLE:
			session_printf(r->s, "%s", l->text);
			break;
		case LINE_HEADING:
			session_printf(r->s, "%s:", l->text);
			break;
		case LINE_WARNING:
			session_printf(r->s, "Warning: %s", l->text);
			break;
		case LINE_PAIR:
			session_printf(r->s, "  %-*s  %s", w[0], l->cells[0],
			    l->text);
			break;
		case LINE_ROW:
			session_printf(r->s, "  %s", l->text);
			break;
		}
	}
}

enum cmd_status report_end(struct report *r)
{
	if (session_json(r->s)) {
		char *text;
		if (r->not_found != NULL)
			cJSON_AddItemToObject(r->root, "not_found", r->not_found);
		r->not_found = NULL;
		if (r->warnings != NULL)
			cJSON_AddItemToObject(r->root, "warnings", r->warnings);
		else
			cJSON_AddArrayToObject(r->root, "warnings");
		r->warnings = NULL;
		text = cJSON_Print(r->root);
		if (text != NULL)
			session_puts(r->s, text);
		cJSON_free(text);
	} else {
		write_text(r);
	}
	report_free(r);
	return CMD_OK;
}

void report_free(struct report *r)
{
	for (int i = 0; i < r->n_lines; i++)
		free(r->lines[i].text);
	free(r->lines);
	cJSON_Delete(r->warnings);
	cJSON_Delete(r->not_found);
	cJSON_Delete(r->root);
	free(r);
}
