/*
 * The command handlers, one group per file (cmd_*.c), and the argument
 * helpers they share. Private to src/game: faces use command.h.
 */
#ifndef RBT_COMMANDS_H
#define RBT_COMMANDS_H

#include <stdbool.h>

#include "command.h"
#include "report.h"
#include "../mission/mission.h"
#include "../model/fileio.h"

struct airplane_def;
struct design;
struct mission;
struct perf_conditions;
struct cJSON;
struct clmax_table;
struct report;
struct req_result;
struct requirement;

#include "../version.h"

/* cmd_info.c */
enum cmd_status cmd_help(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_version(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_quit(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_units(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_history(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_keys(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_verbosity(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_bell(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_announce(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_drawing(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_speech(struct session *s, const struct cmd_call *c);

/* cmd_physics.c */
enum cmd_status cmd_atmosphere(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_airfoil(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_section(struct session *s, const struct cmd_call *c);

/* cmd_catalog.c */
enum cmd_status cmd_parts(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_part(struct session *s, const struct cmd_call *c);

/* cmd_edit.c */
enum cmd_status cmd_new(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_open(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_save(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_design(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_add(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_remove(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_move(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_rotate(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_inertia(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_operations(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_set(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_show(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_undo(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_redo(struct session *s, const struct cmd_call *c);

/* cmd_mission.c */
enum cmd_status cmd_mission(struct session *s, const struct cmd_call *c);
/* `mission start ID`: the mission on, its flawed start open. */
enum cmd_status cmd_mission_begin(struct session *s, const char *id);

/* cmd_conditions.c */
#define CONDITIONS_USAGE "[field M|isa-dt K|wind V [FROM_DEG]|alt M|" \
	"mass MASS|takeoff-flaps DEG|landing-flaps DEG|reset]"
enum cmd_status cmd_conditions(struct session *s, const struct cmd_call *c);
/* The conditions of d's figures: the design's operations, then the
 * session's conditions over them. */
void cmd_conditions_for(struct session *s, const struct design *d,
    struct perf_conditions *pc);
/* The same, then c's own options over them (--alt, --speed, --field,
 * --isa-dt, --wind, --wind-from, --surface, where c takes them); false,
 * said, for a bad --surface. */
bool cmd_conditions_of_call(struct session *s, const struct cmd_call *c,
    const struct design *d, struct perf_conditions *pc);
/* "from a field at 1600 m, ISA +20 K" and the wind, in s's units. */
void cmd_field_words(struct session *s, const struct perf_conditions *pc,
    char *buf, size_t size);
/* "cruising at 2000 m, from a field at 0 m, ISA +0 K" and the wind, for a
 * header. */
void cmd_conditions_words(struct session *s, const struct perf_conditions *pc,
    char *buf, size_t size);
/* The same as a JSON object (SI keys), for report_json(). */
struct cJSON *cmd_conditions_json(const struct perf_conditions *pc);
/* The session's conditions set to the field and day mission m's
 * requirements are judged at (the game's when they state none). */
void cmd_conditions_from_mission(struct session *s, const struct mission *m);

/* cmd_mission.c: a mission by id or path, loaded and prepared (said why
 * not: NULL; free() it); a requirement's bound in words ("at most 340 m,
 * from a field at 1600 m, ISA +20 K"); why its figure (res, not known)
 * cannot be found for d. */
struct mission *cmd_mission_find(struct session *s, const char *which);
/* cmd_predict.c: `predict`; whether prediction p came true with the
 * figure now (SI), and in words ("you said the best lift-to-drag ratio
 * would go up, from 11.2; it is 12.9: as you said", now_is naming where
 * now came from); the session's predictions as JSON. */
enum cmd_status cmd_predict(struct session *s, const struct cmd_call *c);
bool cmd_prediction_right(struct session *s, const struct prediction *p,
    double now);
void cmd_prediction_words(struct session *s, const struct prediction *p,
    double now, const char *now_is, char *buf, size_t size);
struct cJSON *cmd_predictions_json(struct session *s, const double *now);
/* Each prediction's figure for design d now (one analysis for all), into
 * now (room for SESSION_PREDICTIONS_MAX); how many of them came true. */
int cmd_predictions_now(struct session *s, const struct design *d,
    double *now);

/* A number for JSON, null where it is not finite (not found). */
struct cJSON *cmd_json_number(double v);

/* The units figure f is said in. */
enum qty cmd_figure_qty(enum req_figure f);
/* Figure f of design d at the session's conditions (its mass, field, day
 * and cruise, as every figure command has them); NAN when it cannot be
 * found. */
double cmd_figure_now(struct session *s, const struct design *d,
    enum req_figure f);
/* The same for n figures, from one analysis, into out. */
void cmd_figures_now(struct session *s, const struct design *d,
    const enum req_figure *f, int n, double *out);
/* The same at the conditions of c's options over the session's (c NULL:
 * the session's alone), which go into pc; false, said, for an option the
 * design cannot take (a mass lighter than its parts, a bad --surface). */
bool cmd_figures_at(struct session *s, const struct cmd_call *c,
    const struct design *d, const enum req_figure *f, int n, double *out,
    struct perf_conditions *pc);
void cmd_requirement_bound(const struct report *r,
    const struct requirement *q, char *buf, size_t size);
/* A value of q's figure as the report writes it ("27.4 m/s"). */
void cmd_requirement_value(const struct report *r,
    const struct requirement *q, double v, char *buf, size_t size);
void cmd_requirement_unknown(const struct design *d,
    const struct clmax_table *t, const struct requirement *q,
    const struct req_result *res, char *buf, size_t size);

/* cmd_grade.c: `mission grade MISSION FILE...` (c for --csv); `mission
 * handin FOLDER` (c for --setup and --group). */
enum cmd_status cmd_mission_grade(struct session *s, const struct cmd_call *c,
    const char *which, int n, char **args);
enum cmd_status cmd_mission_handin(struct session *s, const struct cmd_call *c,
    const char *dir);
/* `mission report FOLDER`: a drop folder's hand-ins copied, graded again,
 * the class by students and missions. */
enum cmd_status cmd_mission_report(struct session *s, const struct cmd_call *c,
    const char *dir);

/* Whether the player's progress has the tutorial passed. */
bool cmd_tutorial_passed(void);

/* cmd_recover.c */
enum cmd_status cmd_recover(struct session *s, const struct cmd_call *c);

/* cmd_compare.c */
enum cmd_status cmd_compare(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_diff(struct session *s, const struct cmd_call *c);

/* cmd_sensitivity.c */
enum cmd_status cmd_sensitivity(struct session *s, const struct cmd_call *c);

/* cmd_export.c */
enum cmd_status cmd_export(struct session *s, const struct cmd_call *c);

/* cmd_plot.c */
enum cmd_status cmd_plot(struct session *s, const struct cmd_call *c);

/* cmd_view.c */
enum cmd_status cmd_view(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_describe(struct session *s, const struct cmd_call *c);

/* cmd_why.c */
enum cmd_status cmd_why(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_glossary(struct session *s, const struct cmd_call *c);

/* cmd_flight.c */
enum cmd_status cmd_fly(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_throttle(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_pitch(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_bank(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_free(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_rudder(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_flaps(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_gear(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_autopilot(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_wait(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_step(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_until(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_instruments(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_engine(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_abort(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_pause(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_warp(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_debrief(struct session *s, const struct cmd_call *c);

/* cmd_design.c */
enum cmd_status cmd_analyze(struct session *s, const struct cmd_call *c);
enum cmd_status cmd_simulate(struct session *s, const struct cmd_call *c);

enum cmd_status cmd_figures(struct session *s, const struct cmd_call *c);

/* Loads a to the mass asked ("design", "max" or kilograms; "" or NULL
 * the design's maximum takeoff mass, as design_to_airplane() loads it);
 * false for a mass it cannot be flown at, said unless quiet. */
bool cmd_load_mass(struct session *s, const struct design *d,
    struct airplane_def *a, const char *asked, bool quiet);
/* The same for c's --mass, else the session's conditions' mass. */
bool cmd_load_asked_mass(struct session *s, const struct cmd_call *c,
    const struct design *d, struct airplane_def *a);
/* Loads a to the session's conditions' mass (its own where the design
 * cannot take it). */
void cmd_conditions_airplane(struct session *s, const struct design *d,
    struct airplane_def *a);
/* "1157.0 kg (its maximum takeoff mass)", "(as loaded)", for a header. */
void cmd_mass_words(struct session *s, const struct design *d,
    const struct airplane_def *a, double mass_kg, char *buf, size_t size);

/* The file a design argument names: the path itself, or one of the
 * player's or a starter design by its name, and how to open it; false with
 * why in err (no such file nor name). */
bool cmd_design_path(struct session *s, const char *arg, char *path,
    size_t path_size, enum fileio_origin *origin, char *err, size_t err_size);

/* Loads a design from a path, or one of the player's or a starter design by
 * its name; path gets the file read. On failure says why (and notes a file
 * that exists but failed to load, which a save will not write over). */
bool cmd_load_design(struct session *s, const char *arg, struct design *d,
    char *path, size_t path_size);

/* The starter designs' names, sorted and comma-separated ("bizjet,
 * trainer"), from the data directory's designs/. */
void cmd_starter_names(struct session *s, char *buf, size_t size);

/* A file name from a design's name: lower case, letters and digits, the
 * rest as '-'; "" when nothing of it is left. */
void cmd_slug_of(const char *name, char *out, size_t size);

/* v in plain digits, to four significant figures and no exponent: 3600,
 * 0.008333, 12.5. */
void cmd_plain_number(double v, char *buf, size_t size);

/* Parses text as a number within [min, max] into *out. On failure says
 * "WHAT must be a number from MIN to MAX UNIT, got 'TEXT'" and returns
 * false. */
bool cmd_arg_number(struct session *s, const char *text, const char *what,
    double min, double max, const char *unit, double *out);

/* Whether the command being run may replace the open design now: with
 * unsaved changes, at a terminal the first time it only warns (false);
 * otherwise they are set aside first (recovery.h), said in one line, and
 * undo reopens them. */
bool cmd_may_replace(struct session *s);

/* Checks text as a name to keep (a design's or a part's): 1 to
 * DESIGN_NAME_MAX characters of UTF-8 with no hidden character
 * (sanitize.h). On failure says "WHAT ..." why and returns false. */
bool cmd_arg_name(struct session *s, const char *text, const char *what);

#endif
