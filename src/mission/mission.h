/*
 * Missions (format "rbt-mission", docs/missions.md): what T.B.D. says, the
 * flawed design the player starts from, what the player may change, and the
 * requirements the physics must find met. A mission is a value read from a
 * JSON file with every field checked, like a design: errors name the file,
 * the field and the reason.
 *
 * Depends on model/ (designs, files) and physics/; no curses, no readline.
 * Evaluating requirements is in require.h.
 */
#ifndef RBT_MISSION_H
#define RBT_MISSION_H

#include <stdbool.h>
#include <stddef.h>

#include "../model/design.h"
#include "../model/fileio.h"

#define MISSION_FORMAT_VERSION 1
#define MISSION_FILE_MAX_BYTES (1u << 20)
#define MISSION_LINES_MAX 16          /* briefing and story lines */
#define MISSION_LINE_SIZE (4 * 400 + 1)
#define MISSION_REQUIREMENTS_MAX 12
#define MISSION_ALLOWED_MAX 16
#define MISSION_PARAMS_MAX 16
#define MISSION_SOLUTION_MAX 24       /* command lines */
#define MISSION_COMMAND_SIZE 256

/* What a requirement measures; each is a figure of the analysis or of a
 * flight flown by the autopilot. */
enum req_figure {
	REQ_STALL_SPEED,        /* m/s, flaps up, at the field */
	REQ_STALL_SPEED_FLAPS,  /* m/s, landing flaps */
	REQ_TAKEOFF_ROLL,       /* m, flown by the simulator */
	REQ_CLIMB_RATE,         /* m/s, best, at the field */
	REQ_MAX_SPEED,          /* m/s, level, at the altitude */
	REQ_BEST_LD,            /* ratio */
	REQ_RANGE,              /* m */
	REQ_ENDURANCE,          /* s */
	REQ_CRUISE_CL,          /* at the speed and altitude */
	REQ_STATIC_MARGIN,      /* fraction of the MAC, as loaded */
	REQ_STATIC_MARGIN_EMPTY,/* the same with the tanks empty */
	REQ_CRITICAL_MACH,
	REQ_MASS,               /* kg */
	REQ_CLIMB_TIME,         /* s to climb to the altitude, flown */
	REQ_CD0,                /* zero-lift drag coefficient at cruise */
	REQ_STALL_ONSET,        /* where stall starts: 0 root .. 1 tip */
	REQ_BANK_DRIFT,         /* rad of bank 20 s after letting go of the
	                         * ailerons, wings level at cruise; flown */
	REQ_STALL_REYNOLDS,     /* the wing's, at the clean stall speed */
	REQ_CRUISE_REYNOLDS,    /* the wing's, at cruise */
	REQ_SERVICE_CEILING,    /* m where the best climb falls to 100 ft/min */
	REQ_LANDING_DISTANCE,   /* m from 15 m (50 ft) to the stop, flown by
	                         * the landing autopilot */
	REQ_TAKEOFF_DISTANCE,   /* m from the start of the roll to 15 m
	                         * (50 ft), flown by the takeoff autopilot */
	REQ_RANGE_RESERVE,      /* m, the reserve fuel kept back */
	REQ_FIGURE_COUNT
};

enum req_compare { REQ_AT_MOST, REQ_AT_LEAST, REQ_BETWEEN };

struct requirement {
	char id[DESIGN_ID_SIZE];
	enum req_figure figure;
	enum req_compare compare;
	double value, value2;       /* SI; value2 the top of a between */
	/* The conditions it is judged at (0 when not given), and its
	 * surface where it states one (rain, bugs: rough), else the
	 * design's. */
	double altitude_m, speed_m_s, isa_dt_k, field_m;
	bool surface_stated, rough_surface;
	/* Its mass where it states one: the parts' as loaded ("design",
	 * mass_kg 0) or kilograms; else the design's (its maximum takeoff
	 * mass where it states one: design_to_airplane()). */
	bool mass_stated;
	double mass_kg;
	char hint[MISSION_LINE_SIZE];   /* T.B.D.'s nudge when it fails */
};

/* A part the player may change, and which of its parameters within which
 * ranges (none listed: any parameter, within the table's ranges). */
struct allowed_change {
	char part[DESIGN_ID_SIZE];
	int panel;            /* its panel parameters on this panel alone (from
	                       * 1, both sides), 0 on every panel */
	int n_params;
	char params[MISSION_PARAMS_MAX][40];
	double min[MISSION_PARAMS_MAX], max[MISSION_PARAMS_MAX];
};

#define MISSION_STEPS_MAX 24

/* What a step asks the player to predict with `predict`, before seeing
 * it: which way a figure moves (up, down or the same), or its value
 * within a share of it. */
struct mission_predict {
	bool asked;
	enum req_figure figure;
	bool value;          /* a number; false: a direction */
	double tolerance;    /* for a number: within this share of the outcome */
};

/* A step of a scripted mission (the tutorial): T.B.D. says `say`, and the
 * next step comes when `until` happens: "command NAME" (that command done),
 * or an event: "design_changed", "liftoff", "touchdown", "stall_warning",
 * "flight_over", "passed" (the mission submitted and passed), "predicted"
 * (the step's question answered with `predict`). */
struct mission_step {
	char say[MISSION_LINE_SIZE];
	/* The same for the full-screen face, keys where it has keys ("" the
	 * same words in both). */
	char say_keys[MISSION_LINE_SIZE];
	char until[64];
	struct mission_predict predict;
};

struct mission {
	char id[DESIGN_ID_SIZE];
	char title[DESIGN_NAME_SIZE];
	char goal[MISSION_LINE_SIZE];   /* what it teaches, in a sentence */
	char reading[MISSION_LINE_SIZE];   /* where a book explains it, or "" */
	int n_briefing, n_story;
	char briefing[MISSION_LINES_MAX][MISSION_LINE_SIZE];
	char story[MISSION_LINES_MAX][MISSION_LINE_SIZE];
	char success[MISSION_LINE_SIZE];   /* T.B.D. when it passes */
	struct design start;
	int n_allowed;
	struct allowed_change allowed[MISSION_ALLOWED_MAX];
	bool may_add_parts, may_remove_parts;
	/* The budget of the changes as a whole: how many values may differ
	 * from the start (-1: any number), and how much heavier, as loaded,
	 * the design may get (INFINITY: any). */
	int budget_changes;
	double budget_added_mass_kg;
	/* How many changes its lesson needs ("min_changes", 0: not said):
	 * `mission check` proves that no single allowed change passes. */
	int min_changes;
	int n_requirements;
	struct requirement requirements[MISSION_REQUIREMENTS_MAX];
	/* Commands that turn the design file into the flawed start (run by the
	 * game when the mission loads), and a reference solution: commands
	 * from the start that pass it. */
	int n_prepare, n_solution;
	char prepare[MISSION_SOLUTION_MAX][MISSION_COMMAND_SIZE];
	char solution[MISSION_SOLUTION_MAX][MISSION_COMMAND_SIZE];
	int n_steps;
	struct mission_step steps[MISSION_STEPS_MAX];
};

/* The commands a mission's prepare and solution may run: the design's
 * edits (add, remove, move, rotate, set, undo, redo), nothing that opens,
 * saves or writes a file, flies, or starts a mission (which would run its
 * own prepare again, for ever). Each line is split as the command line
 * splits it (words_split()) and its command written in full, so the
 * loader refuses any other. Static, ends with NULL. */
const char *const *mission_commands(void);
/* Whether name, a command's full name, is one of them. */
bool mission_command_allowed(const char *name);

/* The event words a step may wait for, besides "command NAME". Static,
 * ends with NULL. */
const char *const *mission_step_events(void);

/* Names of figures ("stall_speed_m_s", keys ending in their unit) and of
 * comparisons ("at_most"), and back (-1: none). Static. */
const char *mission_figure_key(enum req_figure f);
const char *mission_figure_label(enum req_figure f);   /* "stall speed" */
const char *mission_figure_unit(enum req_figure f);    /* SI: "m/s", "" */
int mission_figure_from_key(const char *key);

/* How many figures a requirement may name: the enum's, then every other
 * number of the analysis (figures.h), from REQ_FIGURE_COUNT on. */
#define MISSION_FIGURES_MAX 160
int mission_figure_count(void);

/* Loads the mission at path, opened as a file the game found (fileio.h);
 * data_dir resolves a start design given as a path under it. On failure
 * false with "PATH: FIELD: reason", and *out untouched but for its id: the
 * id the file gives, "" when it gives none that could be read (so a search
 * by id can say why the one asked for did not load). The mission is large:
 * the caller gives the storage. */
bool mission_load(const char *path, const char *data_dir, struct mission *out,
    char *err, size_t err_size);
/* The same, opened as origin says (a path a teacher typed). */
bool mission_load_from(const char *path, enum fileio_origin origin,
    const char *data_dir, struct mission *out, char *err, size_t err_size);
bool mission_parse(const char *name, const char *text, size_t len,
    const char *data_dir, struct mission *out, char *err, size_t err_size);

/* What design d spends of mission m's budget: the values that differ
 * from the start (a parameter of a part counts once, however many panels
 * or sides it changed on; a part added or removed counts one), and the
 * mass it gained as loaded (kg, negative when lighter). */
struct mission_spent {
	int changes;
	double added_mass_kg;
};
void mission_budget_spent(const struct mission *m, const struct design *d,
    struct mission_spent *out);

/* What mission m lets the player do with parameter key of part: change it
 * freely (within the table's range), within [*lo, *hi], or not at all. */
enum mission_leeway { LEEWAY_FREE, LEEWAY_RANGE, LEEWAY_NONE };

/* Whether allowed entry a lists key (or lists nothing: any key). */
bool mission_entry_lists(const struct allowed_change *a, const char *key);
enum mission_leeway mission_leeway_of(const struct mission *m,
    const char *part, int panel, const char *key, double *lo, double *hi);

/* Every way design d leaves what mission m lets the player change from its
 * start, its budget included, each said to each(user, why) in words; how
 * many. A surface's mass that follows its area is not a change of its
 * own (the budget does not count it either). */
int mission_breaches(const struct mission *m, const struct design *d,
    void (*each)(void *user, const char *why), void *user);

/* Whether design d stays within what mission m lets the player change from
 * its start, its budget included; false with the first change it does not
 * allow in why. */
bool mission_changes_allowed(const struct mission *m, const struct design *d,
    char *why, size_t why_size);

/* Of the values after changed from start, how many only put back what
 * original (the design file before prepare) had; the others, changed to
 * something new, into *others. A solution made only of restorations is
 * one a student finds by comparing with the file. */
int mission_restorations(const struct design *original,
    const struct design *start, const struct design *after, int *others);

#endif
