/*
 * The airplane as the player builds it: a design is a list of parts, each
 * placed in design axes (origin at the nose datum, x aft, y toward the right
 * wing, z up), in the units the player sees (metres, degrees, kilograms,
 * kilowatts). design_to_airplane() turns it into the physics' airplane
 * definition; the editor, the simulator, the missions and the command line
 * all go through it, so every figure comes from the parts.
 *
 * Every number a part has is a row of one parameter table (design_params()):
 * its key in files and in `set`, its unit, its range, its default and its
 * help. The loader, the saver, validation and the editor all read that table;
 * a new parameter is one new row.
 *
 * A design is a value (fixed capacities, no pointers): copy it to keep an
 * undo step. Depends on physics/ only; no I/O here (design_file.h reads and
 * writes files).
 */
#ifndef RBT_DESIGN_H
#define RBT_DESIGN_H

#include <stdbool.h>
#include <stddef.h>

#include "../physics/airplane.h"

#define DESIGN_FORMAT_VERSION 8       /* 2 added design_id, 3 the gear's
                                       * wheel_drop_m and the stated
                                       * inertia, 4 a jet's bypass_ratio
                                       * and throttle_ratio (its
                                       * lapse_exponent is read and
                                       * dropped), 5 the operations, 6
                                       * their surface and VFE, 7 the
                                       * maximum takeoff mass, 8 the
                                       * double-slotted flap */
#define DESIGN_NAME_MAX 64           /* characters of a name or an id */
#define DESIGN_TEXT_MAX 480          /* characters of a description */
/* Bytes to hold them in UTF-8 (ids and NACA codes are ASCII). */
#define DESIGN_NAME_SIZE (4 * DESIGN_NAME_MAX + 1)
#define DESIGN_TEXT_SIZE (4 * DESIGN_TEXT_MAX + 1)
#define DESIGN_ID_SIZE (DESIGN_NAME_MAX + 1)
#define DESIGN_NACA_SIZE 8
#define DESIGN_UID_SIZE 33            /* 32 hex digits: 128 random bits */
#define DESIGN_PARTS_MAX 32
#define DESIGN_PANELS_MAX AIRPLANE_PANELS_MAX

enum part_type {
	PART_FUSELAGE,    /* a body of revolution: fuselage, pod, nacelle */
	PART_WING,        /* the main wing: exactly one per airplane */
	PART_HTAIL,       /* horizontal tail */
	PART_VTAIL,       /* fin: one side, standing up */
	PART_CANARD,      /* horizontal surface ahead of the wing */
	PART_ENGINE,
	PART_TANK,
	PART_BATTERY,
	PART_PAYLOAD,     /* crew, passengers, cargo, equipment: mass only */
	PART_GEAR,        /* landing gear: mass and drag, fixed or retractable */
	PART_TYPE_COUNT
};

/* Bit of a part type in a parameter's mask. */
#define PART_BIT(t) (1u << (t))
#define PART_SURFACES (PART_BIT(PART_WING) | PART_BIT(PART_HTAIL) | \
	PART_BIT(PART_VTAIL) | PART_BIT(PART_CANARD))

/* One trapezoidal panel of one side of a lifting surface, root outward. */
struct design_panel {
	double span_m;            /* root to tip, in the panel's plane */
	double root_chord_m;      /* the first panel's; later panels start
	                           * with the previous tip chord */
	double taper;             /* tip chord / root chord */
	double sweep_deg;         /* quarter-chord line, + aft */
	double dihedral_deg;      /* + tip up (a fin stands at 90 by itself) */
	double twist_deg;         /* tip minus root incidence, - is washout */
	double flap_chord_fraction;
	double flap_span_fraction;
	char naca[DESIGN_NACA_SIZE];
	enum flap_kind flap;
};

struct design_part {
	char id[DESIGN_ID_SIZE];          /* unique in the design, [a-z0-9_-] */
	char name[DESIGN_NAME_SIZE];     /* what the player reads */
	enum part_type type;
	/* Every part. */
	double x_m, y_m, z_m;     /* surfaces: root leading edge; bodies: nose;
	                           * the rest: their centre of mass */
	double rotation_deg;      /* about y, + nose up: a surface's incidence,
	                           * an engine's thrust line */
	double mass_kg;           /* the part itself (a tank's empty mass) */
	double drag_area_m2;      /* drag not in its shape (D/q): struts on a
	                           * wing, a cooling inlet, the gear's legs */
	/* Fuselage. */
	double length_m, diameter_m;
	double nose_length_m, nose_diameter_m, tail_length_m, tail_diameter_m;
	double upsweep_deg;
	enum drag_end_shape nose_shape, tail_shape;
	/* Lifting surfaces. Symmetric ones have the same panels on both sides;
	 * a fin has right-side panels only. */
	bool asymmetric;
	int n_panels[2];                                /* by enum side */
	struct design_panel panels[2][DESIGN_PANELS_MAX];
	/* Engine. */
	enum prop_kind engine_kind;
	double power_kw;          /* shaft power (piston, turboprop, motor) */
	double thrust_kn;         /* static thrust (jet) */
	double prop_diameter_m;
	double prop_efficiency;   /* at and above the design speed */
	double prop_design_speed_m_s;
	double prop_figure_of_merit;
	bool fixed_pitch;
	double prop_pitch_ratio;  /* geometric pitch over diameter (fixed) */
	double rated_rpm;         /* of the rated power (propellers) */
	double bsfc_kg_kwh;       /* fuel per shaft energy (piston, turboprop) */
	double tsfc_kg_kn_h;      /* fuel per thrust and hour, static (jet) */
	double bypass_ratio;      /* fan over core air: its class (jet) */
	double throttle_ratio;    /* theta_0 of its flat rating (jet) */
	double lapse_exponent;    /* power ~ sigma^n (turboprop) */
	double motor_efficiency;  /* shaft / battery power (electric) */
	/* Tank. */
	double capacity_kg, fuel_kg;
	/* Battery. */
	double energy_wh, usable_fraction;
	/* Gear. */
	bool retractable;
	double wheel_drop_m;      /* the wheels' bottom below the part's point */
};

/* Moments of inertia the designer states (from a weighing, a swing test
 * or a handbook) in place of the estimate from the parts, about the
 * centre of mass as the design is loaded, in body axes (x forward, z
 * down): kg m^2. */
struct design_inertia {
	bool stated;
	double ixx_kgm2, iyy_kgm2, izz_kgm2, ixz_kgm2;
};

#define DESIGN_INERTIA_MAX_KGM2 1.0e9

/* How the design is flown for its figures, each where it states it (else
 * the game's defaults, perf_default_conditions()): the cruise altitude,
 * the flaps for takeoff and for landing, degrees of deflection (0 to the
 * travel of the wing's kind of flap, lift_flap_full_rad(): design_check()
 * holds them to it), its maximum operating speed (VMO) and the
 * flaps' limit speed (VFE; each none unless stated), its surface: clean
 * (laminar where it can be: a smooth composite) or rough (turbulent from
 * the leading edge: rivets, seams, bugs), and its maximum takeoff mass
 * (the figures' mass when stated: design_to_airplane()). */
enum design_operation {
	DESIGN_OP_CRUISE_ALTITUDE,   /* m above mean sea level */
	DESIGN_OP_TAKEOFF_FLAPS,     /* deg */
	DESIGN_OP_LANDING_FLAPS,     /* deg */
	DESIGN_OP_VMO,               /* m/s, equivalent airspeed */
	DESIGN_OP_VFE,               /* m/s, equivalent airspeed: the flaps' */
	DESIGN_OP_SURFACE,           /* a word: DESIGN_SURFACE_* its value */
	DESIGN_OP_MAX_MASS,          /* kg */
	DESIGN_OP_COUNT
};

enum { DESIGN_SURFACE_CLEAN, DESIGN_SURFACE_ROUGH };

struct design_operations {
	bool stated[DESIGN_OP_COUNT];
	double value[DESIGN_OP_COUNT];
};

/* Each operation's key in files and commands, its words, unit and range;
 * an operation stated as a word has its words (NULL-ended), its value
 * the word's index. */
struct design_operation_info {
	const char *key, *label, *unit;
	double min, max;
	const char *const *words;   /* NULL: a number */
};
const struct design_operation_info *design_operation_info(
    enum design_operation op);
/* The index of word among o's words, or -1 (always for a number). */
int design_operation_word(const struct design_operation_info *o,
    const char *word);
/* The operation named key, or DESIGN_OP_COUNT. */
enum design_operation design_operation_find(const char *key);
/* Whether any operation is stated. */
bool design_operations_stated(const struct design_operations *o);

struct design {
	/* Which design this is, whatever its name or file: a save never
	 * replaces a file holding another ("" for a file written before
	 * version 2). */
	char uid[DESIGN_UID_SIZE];
	char name[DESIGN_NAME_SIZE];
	char description[DESIGN_TEXT_SIZE];
	struct design_inertia inertia;
	struct design_operations operations;
	int n_parts;
	struct design_part parts[DESIGN_PARTS_MAX];
};

/* What a parameter belongs to: the part itself or one of its panels. */
enum param_scope { PARAM_PART, PARAM_PANEL };

struct design_param {
	const char *key;          /* in files and `set`: "span_m" */
	const char *label;        /* in sentences: "span" */
	const char *unit;         /* "m", "deg", "" for a pure number */
	double min, max;          /* accepted, inclusive */
	double def;               /* what a new part starts with */
	enum param_scope scope;
	size_t offset;            /* of the double in its struct */
	unsigned types;           /* PART_BIT()s of the parts that have it */
	unsigned engine_kinds;    /* engines: (1 << prop_kind)s, and for a
	                           * propeller's DESIGN_PITCH_* (neither: both);
	                           * 0 for all */
	const char *help;
};

/* In engine_kinds: a parameter of a fixed-pitch or of a constant-speed
 * propeller only. */
#define DESIGN_PITCH_FIXED (1u << 8)
#define DESIGN_PITCH_CONSTANT_SPEED (1u << 9)

/* The parameter table, n rows. Static; never NULL. */
const struct design_param *design_params(size_t *n);

/* The row of key for a part of this type (and engine kind), or NULL. */
const struct design_param *design_param_find(const char *key,
    enum param_scope scope, enum part_type type, enum prop_kind kind);

/* The unit of the parameter key ("m" for span_m), "" for a pure number or
 * a key that is not one. */
const char *design_param_unit(const char *key);

/* One step of a slider for parameter p at value v: a degree for angles,
 * else a round tenth of v's size (0.1 for a span of 5.2 m, 0.01 for a
 * taper of 0.7), a hundredth of its range for a value of 0. A designer
 * takes it when it opens and keeps it, so the steps are even. */
double design_param_step(const struct design_param *p, double v);

/* Whether parameter p belongs on this part. */
bool design_param_applies(const struct design_param *p,
    const struct design_part *part);

/* The parameter's value in a part or panel: a pointer into it, or a copy. */
double *design_param_ref(const struct design_param *p, void *part_or_panel);
double design_param_get(const struct design_param *p,
    const void *part_or_panel);

/* The file and `set` names of part types (PART_TYPE_COUNT of them), flap
 * kinds (FLAP_KIND_COUNT), body-end shapes (2) and engine kinds
 * (PROP_KIND_COUNT), indexed by their enums. Static. */
const char *const *design_part_type_names(void);
const char *const *design_flap_names(void);
const char *const *design_end_shape_names(void);
const char *const *design_engine_kind_names(void);

/* One name of those ("unknown" out of range), and a type back from its
 * name (PART_TYPE_COUNT when there is none). */
const char *design_part_type_name(enum part_type t);
const char *design_flap_name(enum flap_kind k);
/* The same in words: "single-slotted", "Fowler", "no". */
const char *design_flap_words(enum flap_kind k);
/* The kind of flap of the main wing's innermost flapped panel, which the
 * physics takes as every flap's (airplane_wing_flap_kind()). */
enum flap_kind design_flap_kind(const struct design *d);
const char *design_end_shape_name(enum drag_end_shape s);
enum part_type design_part_type_from_name(const char *name);

/* A part of a type with every parameter at its default (an engine of the
 * given kind; ignored for other types), one panel per side for surfaces. */
struct design_part design_default_part(enum part_type type,
    enum prop_kind kind, const char *id);

/* The physics' engine of an engine part. */
struct engine_def design_engine_of(const struct design_part *p);

/* A panel at its defaults. */
struct design_panel design_default_panel(void);

/* An empty design, with a new uid. */
void design_init(struct design *d, const char *name);

/* Gives d a new uid, 128 bits from the kernel's random source: a
 * copy made into a new design (a starter opened, a mission's start) is
 * then another design. */
void design_new_uid(struct design *d);

/* Whether text is a design's uid: 32 lower-case hex digits. */
bool design_uid_valid(const char *text);

/* Checks what the ranges alone cannot: unique ids, one main wing, part
 * counts within what the physics takes, a fuselage's nose and tail within
 * its length, fuel within capacity, valid NACA codes. On failure returns
 * false and writes "FIELD: reason" (e.g. "parts[2].fuel_kg: ...") to err. */
bool design_check(const struct design *d, char *err, size_t err_size);

/* Whether stated inertias could be a real airplane's: each above 0 and
 * no more than the other two together, ixz^2 below ixx izz; the error
 * names the field (inertia.ixx_kgm2) and why. True when none are
 * stated. */
bool design_inertia_check(const struct design_inertia *in, char *err,
    size_t err_size);

/* Where each physics item came from, for breakdowns by part: the index in
 * design.parts of each surface, body, engine and drag area. */
struct design_map {
	int surface_part[AIRPLANE_SURFACES_MAX];
	int body_part[AIRPLANE_BODIES_MAX];
	int engine_part[AIRPLANE_ENGINES_MAX];
	int drag_area_part[AIRPLANE_DRAG_AREAS_MAX];
};

/* Turns a design into the physics' airplane (map may be NULL), its
 * lifting surfaces' lattice solved (or found among the last ones solved,
 * by their shape), loaded to its maximum takeoff mass where it states one
 * and its parts are lighter (mass_load_to(), out->load: every figure,
 * flight and explanation is at that mass; mass_load_to(out, 0) gives the
 * parts as loaded). The design must pass design_check(), and its lattice
 * be solvable (false, with the reason naming the parts, if not). */
bool design_to_airplane(const struct design *d, struct airplane_def *out,
    struct design_map *map, char *err, size_t err_size);

/* Leaves in a (from design_to_airplane() with map) only the shapes of the
 * design's part i: a wing's planform, a fuselage's outline, to draw it
 * alone. */
void design_airplane_keep_part(struct airplane_def *a,
    const struct design_map *map, int i);

/* Whether id is a valid part id: 1 to DESIGN_NAME_MAX of a-z, 0-9, '_'
 * and '-'. */
bool design_id_valid(const char *id);

/* Where part i's own mass sits (m, design axes): a surface's or a
 * fuselage's centroid as the physics spreads its mass, the placing point of
 * the rest. False for an index out of range. */
bool design_part_centroid(const struct design *d, int i, double out[3]);

struct mass_props;
/* Part i alone, as the physics spreads its mass: its mass (a tank's with
 * its fuel), centre of mass and inertias about it (mass.h); false for an
 * index out of range or a part of no mass. */
bool design_part_mass(const struct design *d, int i, struct mass_props *out);

/* A surface part's planform area, both sides (m^2); 0 for other parts. */
double design_part_planform_area(const struct design_part *p);

/* Whether surface now's mass is was's scaled by its planform area: the
 * mass a surface's structure takes with its size (`set` scales it so),
 * not a change of its own. */
bool design_mass_follows_area(const struct design_part *was,
    const struct design_part *now);

/* Sets panel parameter row to v on panels p0 to p1 (from 0) of sides s0
 * to s1 of surface p, and scales p's mass with its planform area, as a
 * surface's structure goes with it to first order (a bigger wing is not
 * free); whether the mass followed. */
bool design_set_panels(struct design_part *p, const struct design_param *row,
    int s0, int s1, int p0, int p1, double v);
/* What `set --panel all --together` sets of surface p's panels: the
 * total span of one side's for span_m, else the first panel's value. */
double design_panels_together_value(const struct design_part *p,
    const struct design_param *row);

/* Moves every panel of sides s0 to s1 of surface p as one, so that the
 * value above becomes v, their differences kept: the spans and root
 * chords scaled, the rest shifted by as much; the mass follows the area.
 * False, p untouched, when a panel would leave row's range (or the value
 * to scale is not above 0): that panel (from 0) into *bad and its value
 * into *bad_value. */
bool design_set_panels_together(struct design_part *p,
    const struct design_param *row, int s0, int s1, double v, int *bad,
    double *bad_value);

/* The same scaling alone, for a change of p's panels that left its area
 * other than area_before; whether the mass followed. */
bool design_follow_area(struct design_part *p, double area_before);

/* The maximum takeoff mass d states, kg; 0 when it states none. */
double design_max_takeoff_mass(const struct design *d);

/* Index of the part with this id, or -1. */
int design_find_part(const struct design *d, const char *id);

struct perf_conditions;
/* The game's default conditions (perf_default_conditions()) with d's
 * stated operations: its cruise altitude, takeoff and landing flaps. */
void design_conditions(const struct design *d, struct perf_conditions *c);

#endif
