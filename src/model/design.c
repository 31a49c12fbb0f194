/*
 * Designs: the parameter table, defaults, checks, and the one conversion
 * from parts to the physics' airplane.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <sys/random.h>
#include <time.h>
#include <unistd.h>

#include "../physics/airfoil.h"
#include "../physics/flight.h"
#include "../physics/lattice.h"
#include "../physics/lift.h"
#include "../physics/perf.h"
#include "../physics/mass.h"
#include "../physics/propeller.h"
#include "../physics/propulsion.h"
#include "design.h"
#include "msg.h"
#include "polar_file.h"
#include "xalloc.h"

#define DEG (M_PI / 180.0)
#define KG_PER_J_PER_KG_PER_KWH (1.0 / 3.6e6)
#define KG_PER_NS_PER_KG_PER_KN_H (1.0 / 3.6e6)

#define P_(f) PARAM_PART, offsetof(struct design_part, f)
#define L_(f) PARAM_PANEL, offsetof(struct design_panel, f)
#define ALL ((1u << PART_TYPE_COUNT) - 1u)
#define BIT PART_BIT
#define KIND(k) (1u << (k))
#define PROPELLERS (KIND(PROP_PISTON) | KIND(PROP_TURBOPROP) | \
	KIND(PROP_ELECTRIC))
#define BURNS_POWER (KIND(PROP_PISTON) | KIND(PROP_TURBOPROP))
#define PITCH_FIXED DESIGN_PITCH_FIXED
#define PITCH_CS DESIGN_PITCH_CONSTANT_SPEED

static const struct design_param params[] = {
	/* Every part. */
	{ "x_m", "fore-aft position", "m", -30.0, 80.0, 0.0, P_(x_m), ALL, 0,
	  "distance aft of the nose datum (surfaces: root leading edge; "
	  "bodies: nose tip; others: centre of mass)" },
	{ "y_m", "lateral position", "m", -40.0, 40.0, 0.0, P_(y_m), ALL, 0,
	  "distance toward the right wing; 0 is the centre line" },
	{ "z_m", "vertical position", "m", -10.0, 10.0, 0.0, P_(z_m), ALL, 0,
	  "height above the datum" },
	{ "rotation_deg", "rotation", "deg", -15.0, 15.0, 0.0, P_(rotation_deg),
	  BIT(PART_WING) | BIT(PART_HTAIL) | BIT(PART_CANARD) | BIT(PART_ENGINE),
	  0, "nose-up rotation: a surface's incidence, an engine's thrust line" },
	{ "mass_kg", "mass", "kg", 0.0, 100000.0, 10.0, P_(mass_kg), ALL, 0,
	  "the part itself (a tank empty, a battery whole)" },
	{ "drag_area_m2", "extra drag area", "m2", 0.0, 10.0, 0.0,
	  P_(drag_area_m2), ALL, 0,
	  "drag its shape does not show, as drag over dynamic pressure: struts, "
	  "a cooling inlet, wheels and legs" },
	/* Fuselage. */
	{ "length_m", "length", "m", 0.3, 80.0, 8.0, P_(length_m),
	  BIT(PART_FUSELAGE), 0, "nose tip to tail" },
	{ "diameter_m", "diameter", "m", 0.05, 8.0, 1.2, P_(diameter_m),
	  BIT(PART_FUSELAGE), 0, "the widest section" },
	{ "nose_length_m", "nose length", "m", 0.0, 40.0, 1.2,
	  P_(nose_length_m), BIT(PART_FUSELAGE), 0,
	  "the nose taper, from its tip to the full diameter" },
	{ "nose_diameter_m", "nose tip diameter", "m", 0.0, 8.0, 0.0,
	  P_(nose_diameter_m), BIT(PART_FUSELAGE), 0,
	  "0 for a point, larger for a blunt or cut-off nose" },
	{ "tail_length_m", "tail cone length", "m", 0.0, 60.0, 3.5,
	  P_(tail_length_m), BIT(PART_FUSELAGE), 0,
	  "from the full diameter back to the tail's end" },
	{ "tail_diameter_m", "tail end diameter", "m", 0.0, 8.0, 0.2,
	  P_(tail_diameter_m), BIT(PART_FUSELAGE), 0,
	  "0 for a point; a blunt end adds base drag" },
	{ "upsweep_deg", "tail upsweep", "deg", 0.0, 25.0, 0.0, P_(upsweep_deg),
	  BIT(PART_FUSELAGE), 0,
	  "the tail cone's underside angle; upsweep adds drag" },
	/* Panels of lifting surfaces. */
	{ "span_m", "span", "m", 0.05, 40.0, 4.0, L_(span_m), PART_SURFACES, 0,
	  "root to tip of this panel, one side" },
	{ "root_chord_m", "root chord", "m", 0.02, 15.0, 1.5, L_(root_chord_m),
	  PART_SURFACES, 0, "chord at the panel's root" },
	{ "taper", "taper ratio", "", 0.05, 2.0, 1.0, L_(taper), PART_SURFACES, 0,
	  "tip chord over root chord; 1 is a rectangle" },
	{ "sweep_deg", "sweep", "deg", -45.0, 60.0, 0.0, L_(sweep_deg),
	  PART_SURFACES, 0, "of the quarter-chord line, positive aft" },
	{ "dihedral_deg", "dihedral", "deg", -20.0, 20.0, 0.0, L_(dihedral_deg),
	  BIT(PART_WING) | BIT(PART_HTAIL) | BIT(PART_CANARD), 0,
	  "tip up; negative is anhedral" },
	{ "twist_deg", "twist", "deg", -10.0, 10.0, 0.0, L_(twist_deg),
	  PART_SURFACES, 0, "tip incidence minus root; negative is washout" },
	{ "flap_chord_fraction", "flap chord", "", 0.05, 0.45, 0.25,
	  L_(flap_chord_fraction),
	  BIT(PART_WING) | BIT(PART_HTAIL) | BIT(PART_CANARD), 0,
	  "the flap's share of the local chord" },
	{ "flap_span_fraction", "flap span", "", 0.0, 1.0, 0.6,
	  L_(flap_span_fraction),
	  BIT(PART_WING) | BIT(PART_HTAIL) | BIT(PART_CANARD), 0,
	  "the share of this panel's span with flap, from its root" },
	/* Engines. */
	{ "power_kw", "rated power", "kW", 0.01, 20000.0, 119.3, P_(power_kw),
	  BIT(PART_ENGINE), PROPELLERS, "shaft power at sea level, full throttle" },
	{ "thrust_kn", "rated thrust", "kN", 0.001, 1000.0, 8.45, P_(thrust_kn),
	  BIT(PART_ENGINE), KIND(PROP_JET), "static thrust at sea level" },
	{ "prop_diameter_m", "propeller diameter", "m", 0.05, 8.0, 1.905,
	  P_(prop_diameter_m), BIT(PART_ENGINE), PROPELLERS,
	  "a larger disk gives more static thrust for the same power; a "
	  "fixed-pitch one also loads the engine, which then turns slower" },
	{ "rated_rpm", "rated rpm", "rpm", PROP_RPM_MIN, PROP_RPM_MAX, 2700.0,
	  P_(rated_rpm), BIT(PART_ENGINE), PROPELLERS,
	  "the propeller's speed at the rated power, and the most the engine "
	  "turns it" },
	{ "prop_pitch_ratio", "propeller pitch", "", PROPELLER_PITCH_RATIO_MIN,
	  PROPELLER_PITCH_RATIO_MAX, 0.76, P_(prop_pitch_ratio),
	  BIT(PART_ENGINE), PROPELLERS | PITCH_FIXED,
	  "how far a blade would screw forward in a turn, over the diameter: "
	  "more pitch is a cruise propeller, less a climb one" },
	{ "prop_efficiency", "propeller efficiency", "", 0.3, 0.92, 0.80,
	  P_(prop_efficiency), BIT(PART_ENGINE), PROPELLERS | PITCH_CS,
	  "thrust power over shaft power at the design speed" },
	{ "prop_design_speed_m_s", "propeller design speed", "m/s", 5.0, 250.0,
	  55.0, P_(prop_design_speed_m_s), BIT(PART_ENGINE),
	  PROPELLERS | PITCH_CS,
	  "true airspeed where the propeller is at its best" },
	{ "prop_figure_of_merit", "static figure of merit", "", 0.3, 0.9, 0.65,
	  P_(prop_figure_of_merit), BIT(PART_ENGINE), PROPELLERS | PITCH_CS,
	  "how well the disk makes thrust at rest" },
	{ "bsfc_kg_kwh", "fuel consumption", "kg/kWh", 0.1, 1.5, 0.274,
	  P_(bsfc_kg_kwh), BIT(PART_ENGINE), BURNS_POWER,
	  "fuel burnt per unit of shaft energy" },
	{ "tsfc_kg_kn_h", "fuel consumption", "kg/(kN h)", 5.0, 150.0, 46.5,
	  P_(tsfc_kg_kn_h), BIT(PART_ENGINE), KIND(PROP_JET),
	  "fuel burnt per unit of thrust and hour, at rest at sea level; it "
	  "rises with Mach number" },
	{ "bypass_ratio", "bypass ratio", "", 0.0, PROP_BYPASS_RATIO_MAX, 3.3,
	  P_(bypass_ratio), BIT(PART_ENGINE), KIND(PROP_JET),
	  "air through the fan over air through the core: below 0.1 a "
	  "turbojet, up to 1 a low-bypass turbofan, from 5 a high-bypass one, "
	  "whose thrust falls fastest with speed, and a blend between" },
	{ "throttle_ratio", "throttle ratio", "", PROP_THROTTLE_RATIO_MIN,
	  PROP_THROTTLE_RATIO_MAX, 1.0, P_(throttle_ratio), BIT(PART_ENGINE),
	  KIND(PROP_JET),
	  "the intake's temperature over the standard sea-level one up to "
	  "which the engine keeps its rated thrust; hotter, it is held at its "
	  "turbine's limit and the thrust falls" },
	{ "lapse_exponent", "power lapse exponent", "", 0.0, 2.0, 0.7,
	  P_(lapse_exponent), BIT(PART_ENGINE), KIND(PROP_TURBOPROP),
	  "power goes as the density ratio to this power" },
	{ "motor_efficiency", "motor efficiency", "", 0.3, 1.0, 0.90,
	  P_(motor_efficiency), BIT(PART_ENGINE), KIND(PROP_ELECTRIC),
	  "shaft power over battery power" },
	/* Tanks and batteries. */
	{ "capacity_kg", "fuel capacity", "kg", 0.0, 50000.0, 100.0,
	  P_(capacity_kg), BIT(PART_TANK), 0, "fuel it holds when full" },
	{ "fuel_kg", "fuel", "kg", 0.0, 50000.0, 50.0, P_(fuel_kg),
	  BIT(PART_TANK), 0, "fuel on board at the start" },
	{ "energy_wh", "battery energy", "Wh", 0.0, 1.0e6, 1000.0,
	  P_(energy_wh), BIT(PART_BATTERY), 0, "rated energy" },
	{ "usable_fraction", "usable share", "", 0.0, 1.0, 0.8,
	  P_(usable_fraction), BIT(PART_BATTERY), 0,
	  "of the rated energy; a battery is not drained to empty" },
	/* Gear. */
	{ "wheel_drop_m", "wheel drop", "m", 0.0, 5.0, 0.3, P_(wheel_drop_m),
	  BIT(PART_GEAR), 0,
	  "how far the wheels' bottom is below the gear's point: the runway's "
	  "level under the airplane at rest" },
};

const struct design_param *design_params(size_t *n)
{
	*n = sizeof params / sizeof params[0];
	return params;
}

static bool param_fits(const struct design_param *p, enum param_scope scope,
    enum part_type type, enum prop_kind kind)
{
	return p->scope == scope && (p->types & BIT(type)) != 0 &&
	    (type != PART_ENGINE || p->engine_kinds == 0 ||
	    (p->engine_kinds & KIND(kind)) != 0);
}

const struct design_param *design_param_find(const char *key,
    enum param_scope scope, enum part_type type, enum prop_kind kind)
{
	for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
		if (strcmp(params[i].key, key) == 0 &&
		    param_fits(&params[i], scope, type, kind))
			return &params[i];
	return NULL;
}

const char *design_param_unit(const char *key)
{
	for (size_t i = 0; i < sizeof params / sizeof params[0]; i++)
		if (strcmp(params[i].key, key) == 0)
			return params[i].unit;
	return "";
}

bool design_param_applies(const struct design_param *p,
    const struct design_part *part)
{
	unsigned pitch = p->engine_kinds & (PITCH_FIXED | PITCH_CS);

	return (p->types & BIT(part->type)) != 0 &&
	    (part->type != PART_ENGINE || ((p->engine_kinds == 0 ||
	    (p->engine_kinds & KIND(part->engine_kind)) != 0) &&
	    (pitch == 0 || (pitch & (part->fixed_pitch ? PITCH_FIXED :
	    PITCH_CS)) != 0)));
}

double *design_param_ref(const struct design_param *p, void *part_or_panel)
{
	return (double *)((char *)part_or_panel + p->offset);
}

double design_param_get(const struct design_param *p,
    const void *part_or_panel)
{
	return *(const double *)((const char *)part_or_panel + p->offset);
}

/* --- Names ---------------------------------------------------------------- */

static const char *const type_names[PART_TYPE_COUNT] = {
	[PART_FUSELAGE] = "fuselage", [PART_WING] = "wing",
	[PART_HTAIL] = "htail", [PART_VTAIL] = "vtail",
	[PART_CANARD] = "canard", [PART_ENGINE] = "engine",
	[PART_TANK] = "tank", [PART_BATTERY] = "battery",
	[PART_PAYLOAD] = "payload", [PART_GEAR] = "gear",
};
static const char *const flap_names[] = {
	[FLAP_NONE] = "none", [FLAP_PLAIN] = "plain", [FLAP_SPLIT] = "split",
	[FLAP_SLOTTED] = "slotted", [FLAP_FOWLER] = "fowler",
	[FLAP_DOUBLE_SLOTTED] = "double_slotted",
};
static const char *const end_names[] = {
	[DRAG_END_CONE] = "cone", [DRAG_END_OGIVE] = "ogive",
};

static const char *engine_names[PROP_KIND_COUNT];

static int name_index(const char *const *names, int n, const char *name)
{
	for (int i = 0; i < n; i++)
		if (names[i] != NULL && strcmp(names[i], name) == 0)
			return i;
	return -1;
}

const char *const *design_part_type_names(void)
{
	return type_names;
}

const char *const *design_flap_names(void)
{
	return flap_names;
}

const char *const *design_end_shape_names(void)
{
	return end_names;
}

const char *const *design_engine_kind_names(void)
{
	for (int k = 0; k < PROP_KIND_COUNT; k++)
		engine_names[k] = prop_kind_name((enum prop_kind)k);
	return engine_names;
}

const char *design_part_type_name(enum part_type t)
{
	return (int)t >= 0 && t < PART_TYPE_COUNT ? type_names[t] : "unknown";
}

enum part_type design_part_type_from_name(const char *name)
{
	int i = name_index(type_names, PART_TYPE_COUNT, name);
	return i < 0 ? PART_TYPE_COUNT : (enum part_type)i;
}

static const char *const surface_words[] = { "clean", "rough", NULL };

static const struct design_operation_info operations[DESIGN_OP_COUNT] = {
	[DESIGN_OP_CRUISE_ALTITUDE] = { "cruise_altitude_m", "cruise altitude",
		"m", 0.0, 15000.0 },
	[DESIGN_OP_TAKEOFF_FLAPS] = { "takeoff_flaps_deg", "takeoff flaps", "deg",
		0.0, LIFT_FLAP_TRAVEL_MAX_RAD * 180.0 / M_PI },
	[DESIGN_OP_LANDING_FLAPS] = { "landing_flaps_deg", "landing flaps", "deg",
		0.0, LIFT_FLAP_TRAVEL_MAX_RAD * 180.0 / M_PI },
	[DESIGN_OP_VMO] = { "vmo_m_s", "maximum operating speed (VMO)", "m/s",
		10.0, 300.0, NULL },
	[DESIGN_OP_VFE] = { "vfe_m_s", "flaps' limit speed (VFE)", "m/s", 10.0,
		300.0, NULL },
	[DESIGN_OP_SURFACE] = { "surface", "surface", "", DESIGN_SURFACE_CLEAN,
		DESIGN_SURFACE_ROUGH, surface_words },
	[DESIGN_OP_MAX_MASS] = { "max_takeoff_mass_kg", "maximum takeoff mass",
		"kg", 0.1, 600000.0, NULL },
};

const struct design_operation_info *design_operation_info(
    enum design_operation op)
{
	return (int)op >= 0 && op < DESIGN_OP_COUNT ? &operations[op] : NULL;
}

enum design_operation design_operation_find(const char *key)
{
	for (int k = 0; k < DESIGN_OP_COUNT; k++)
		if (strcmp(operations[k].key, key) == 0)
			return (enum design_operation)k;
	return DESIGN_OP_COUNT;
}

bool design_operations_stated(const struct design_operations *o)
{
	for (int k = 0; k < DESIGN_OP_COUNT; k++)
		if (o->stated[k])
			return true;
	return false;
}

static struct surface_def to_surface(const struct design_part *p);

enum flap_kind design_flap_kind(const struct design *d)
{
	for (int i = 0; i < d->n_parts; i++)
		if (d->parts[i].type == PART_WING) {
			struct surface_def s = to_surface(&d->parts[i]);
			return airplane_wing_flap_kind(&s);
		}
	return FLAP_NONE;
}

void design_conditions(const struct design *d, struct perf_conditions *c)
{
	const struct design_operations *o = &d->operations;
	double full = lift_flap_full_rad(design_flap_kind(d)) * 180.0 / M_PI;

	*c = perf_default_conditions();
	if (o->stated[DESIGN_OP_CRUISE_ALTITUDE])
		c->cruise_altitude_m = o->value[DESIGN_OP_CRUISE_ALTITUDE];
	if (o->stated[DESIGN_OP_TAKEOFF_FLAPS])
		c->takeoff_flap_setting = o->value[DESIGN_OP_TAKEOFF_FLAPS] / full;
	if (o->stated[DESIGN_OP_LANDING_FLAPS])
		c->landing_flap_setting = o->value[DESIGN_OP_LANDING_FLAPS] / full;
	if (o->stated[DESIGN_OP_VMO])
		c->vmo_eas_mps = o->value[DESIGN_OP_VMO];
	if (o->stated[DESIGN_OP_VFE])
		c->vfe_eas_mps = o->value[DESIGN_OP_VFE];
	c->rough_surface = o->stated[DESIGN_OP_SURFACE] &&
	    o->value[DESIGN_OP_SURFACE] == DESIGN_SURFACE_ROUGH;
}

double design_part_planform_area(const struct design_part *p)
{
	double a = 0.0;

	for (int side = 0; side < 2; side++)
		for (int k = 0; k < p->n_panels[side]; k++) {
			const struct design_panel *pn = &p->panels[side][k];
			a += pn->span_m * pn->root_chord_m * (1.0 + pn->taper) / 2.0;
		}
	return a;
}

double design_param_step(const struct design_param *p, double v)
{
	double size = fabs(v);

	if (strcmp(p->unit, "deg") == 0)
		return 1.0;
	if (size < 1e-9)
		size = fmax((p->max - p->min) / 100.0, 1e-3);
	return pow(10.0, floor(log10(size))) / 10.0;
}

bool design_follow_area(struct design_part *p, double area_before)
{
	double area = design_part_planform_area(p);

	if (area_before > 0.0 && area != area_before) {
		p->mass_kg *= area / area_before;
		return true;
	}
	return false;
}

bool design_set_panels(struct design_part *p, const struct design_param *row,
    int s0, int s1, int p0, int p1, double v)
{
	double area = design_part_planform_area(p);

	for (int side = s0; side <= s1; side++)
		for (int k = p0; k <= p1; k++)
			*design_param_ref(row, &p->panels[side][k]) = v;
	return design_follow_area(p, area);
}

double design_panels_together_value(const struct design_part *p,
    const struct design_param *row)
{
	bool span = strcmp(row->key, "span_m") == 0;
	double v = 0.0;

	for (int k = 0; k < (span ? p->n_panels[SIDE_RIGHT] : 1); k++)
		v += design_param_get(row, &p->panels[SIDE_RIGHT][k]);
	return v;
}

bool design_set_panels_together(struct design_part *p,
    const struct design_param *row, int s0, int s1, double v, int *bad,
    double *bad_value)
{
	bool scale = strcmp(row->key, "span_m") == 0 ||
	    strcmp(row->key, "root_chord_m") == 0;
	double was = design_panels_together_value(p, row);
	double by = scale ? v / was : v - was, area = design_part_planform_area(p);

	*bad = -1;
	*bad_value = NAN;
	if (scale && !(was > 0.0))
		return false;
	/* Every panel first, so a refusal leaves them all as they were. */
	for (int pass = 0; pass < 2; pass++)
		for (int side = s0; side <= s1; side++)
			for (int k = 0; k < p->n_panels[side]; k++) {
				double *x = design_param_ref(row, &p->panels[side][k]);
				double to = scale ? *x * by : *x + by;
				if (pass == 1) {
					*x = to;
				} else if (to < row->min || to > row->max) {
					*bad = k;
					*bad_value = to;
					return false;
				}
			}
	design_follow_area(p, area);
	return true;
}

bool design_mass_follows_area(const struct design_part *was,
    const struct design_part *now)
{
	double a0 = design_part_planform_area(was);
	double a1 = design_part_planform_area(now);

	return (PART_SURFACES & PART_BIT(now->type)) && a0 > 0.0 &&
	    fabs(now->mass_kg - was->mass_kg * a1 / a0) <= 1e-6 * fmax(1.0,
	    now->mass_kg);
}

double design_max_takeoff_mass(const struct design *d)
{
	return d->operations.stated[DESIGN_OP_MAX_MASS] ?
	    d->operations.value[DESIGN_OP_MAX_MASS] : 0.0;
}

int design_operation_word(const struct design_operation_info *o,
    const char *word)
{
	for (int i = 0; o->words != NULL && o->words[i] != NULL; i++)
		if (strcmp(o->words[i], word) == 0)
			return i;
	return -1;
}

const char *design_flap_words(enum flap_kind k)
{
	static const char *const words[FLAP_KIND_COUNT] = {
		[FLAP_NONE] = "no", [FLAP_PLAIN] = "plain", [FLAP_SPLIT] = "split",
		[FLAP_SLOTTED] = "single-slotted", [FLAP_FOWLER] = "Fowler",
		[FLAP_DOUBLE_SLOTTED] = "double-slotted",
	};

	return (int)k >= 0 && k < FLAP_KIND_COUNT ? words[k] : "unknown";
}

const char *design_flap_name(enum flap_kind k)
{
	return (int)k >= 0 && k < FLAP_KIND_COUNT ? flap_names[k] : "unknown";
}

const char *design_end_shape_name(enum drag_end_shape s)
{
	return s == DRAG_END_OGIVE ? "ogive" : "cone";
}

/* --- Defaults ------------------------------------------------------------- */

struct design_panel design_default_panel(void)
{
	struct design_panel p;
	size_t n;
	const struct design_param *t = design_params(&n);

	memset(&p, 0, sizeof p);
	for (size_t i = 0; i < n; i++)
		if (t[i].scope == PARAM_PANEL)
			*design_param_ref(&t[i], &p) = t[i].def;
	snprintf(p.naca, sizeof p.naca, "2412");
	p.flap = FLAP_NONE;
	return p;
}

/* The engine fields of a part from the physics' defaults of its kind. */
static void engine_defaults(struct design_part *p, enum prop_kind kind)
{
	struct prop_engine_def e = prop_default_engine_def(kind);

	p->engine_kind = kind;
	p->power_kw = e.rated_power_w / 1000.0;
	p->thrust_kn = e.rated_thrust_n / 1000.0;
	p->prop_diameter_m = e.prop_diameter_m;
	p->prop_efficiency = e.design_efficiency;
	p->prop_design_speed_m_s = e.design_speed_mps;
	p->prop_figure_of_merit = e.figure_of_merit;
	p->fixed_pitch = e.fixed_pitch;
	p->prop_pitch_ratio = e.pitch_ratio;
	p->rated_rpm = e.rated_rpm;
	p->bsfc_kg_kwh = e.power_sfc_kgpj / KG_PER_J_PER_KG_PER_KWH;
	p->tsfc_kg_kn_h = e.thrust_sfc_kgpns / KG_PER_NS_PER_KG_PER_KN_H;
	p->lapse_exponent = e.lapse_exponent;
	p->bypass_ratio = e.bypass_ratio;
	p->throttle_ratio = e.throttle_ratio;
	p->motor_efficiency = e.motor_efficiency;
}

struct design_part design_default_part(enum part_type type,
    enum prop_kind kind, const char *id)
{
	struct design_part p;
	size_t n;
	const struct design_param *t = design_params(&n);

	memset(&p, 0, sizeof p);
	p.type = type;
	for (size_t i = 0; i < n; i++)
		if (t[i].scope == PARAM_PART)
			*design_param_ref(&t[i], &p) = t[i].def;
	snprintf(p.id, sizeof p.id, "%s", id);
	snprintf(p.name, sizeof p.name, "%s", design_part_type_name(type));
	p.nose_shape = DRAG_END_OGIVE;
	p.tail_shape = DRAG_END_CONE;
	engine_defaults(&p, (int)kind >= 0 && kind < PROP_KIND_COUNT ? kind :
	    PROP_PISTON);
	if (PART_SURFACES & BIT(type)) {
		p.n_panels[SIDE_RIGHT] = 1;
		p.n_panels[SIDE_LEFT] = type == PART_VTAIL ? 0 : 1;
		p.panels[SIDE_LEFT][0] = p.panels[SIDE_RIGHT][0] =
		    design_default_panel();
		if (type != PART_WING)
			snprintf(p.panels[SIDE_LEFT][0].naca, DESIGN_NACA_SIZE,
			    "0009");
		p.panels[SIDE_RIGHT][0] = p.panels[SIDE_LEFT][0];
	}
	return p;
}

void design_init(struct design *d, const char *name)
{
	memset(d, 0, sizeof *d);
	snprintf(d->name, sizeof d->name, "%s", name);
	design_new_uid(d);
}

void design_new_uid(struct design *d)
{
	unsigned char bits[16];
	size_t got = 0;

	while (got < sizeof bits) {
		ssize_t n = getrandom(bits + got, sizeof bits - got, 0);
		if (n > 0)
			got += (size_t)n;
		else if (errno != EINTR)
			break;
	}
	if (got < sizeof bits) {
		/* No random source (a kernel before 3.17): the time and process
		 * still tell two designs of one machine apart. */
		struct timespec ts;
		clock_gettime(CLOCK_REALTIME, &ts);
		unsigned long long a = (unsigned long long)ts.tv_sec * 1000000007ull ^
		    (unsigned long long)ts.tv_nsec, b = (unsigned long long)getpid();
		memcpy(bits, &a, 8);
		memcpy(bits + 8, &b, 8);
	}
	for (size_t i = 0; i < sizeof bits; i++)
		snprintf(d->uid + 2 * i, 3, "%02x", bits[i]);
}

bool design_uid_valid(const char *text)
{
	size_t n = strlen(text);

	return n == DESIGN_UID_SIZE - 1 && strspn(text, "0123456789abcdef") == n;
}

int design_find_part(const struct design *d, const char *id)
{
	for (int i = 0; i < d->n_parts; i++)
		if (strcmp(d->parts[i].id, id) == 0)
			return i;
	return -1;
}

/* --- Checks --------------------------------------------------------------- */

static bool check_value(const struct design_param *p, double v,
    const char *where, char *err, size_t size)
{
	if (!isfinite(v))
		return msg_fail(err, size, "%s.%s: must be a finite number", where,
		    p->key);
	if (v < p->min || v > p->max)
		return msg_fail(err, size, "%s.%s: must be from %g to %g%s%s, got %g",
		    where, p->key, p->min, p->max, p->unit[0] ? " " : "", p->unit,
		    v);
	return true;
}

static bool check_panel(const struct design_part *part,
    const struct design_panel *pn, const char *where, char *err, size_t size)
{
	size_t n;
	const struct design_param *t = design_params(&n);
	struct naca_section sec;

	for (size_t i = 0; i < n; i++)
		if (t[i].scope == PARAM_PANEL && design_param_applies(&t[i], part) &&
		    !check_value(&t[i], design_param_get(&t[i], pn), where,
		    err, size))
			return false;
	if (airfoil_parse_naca(pn->naca, &sec) != PHYS_OK)
		return msg_fail(err, size, "%s.naca: '%s' is not a NACA 4- or 5-digit "
		    "section with 1 to 40 %% thickness", where, pn->naca);
	if ((int)pn->flap < FLAP_NONE || pn->flap >= FLAP_KIND_COUNT)
		return msg_fail(err, size, "%s.flap: unknown kind", where);
	if (part->type == PART_VTAIL && pn->flap != FLAP_NONE)
		return msg_fail(err, size, "%s.flap: a fin has no flaps (no rudder is "
		    "modelled)", where);
	if (pn->span_m * (1.0 + pn->taper) * pn->root_chord_m / 2.0 <= 0.0)
		return msg_fail(err, size, "%s: has no area", where);
	return true;
}

static bool check_surface(const struct design_part *p, const char *where,
    char *err, size_t size)
{
	char w[96];

	for (int side = 0; side < 2; side++) {
		int np = p->n_panels[side];
		bool want = p->type != PART_VTAIL || side == SIDE_RIGHT;
		if (!want && np != 0)
			return msg_fail(err, size, "%s: a fin has panels on one side only",
			    where);
		if (want && (np < 1 || np > DESIGN_PANELS_MAX))
			return msg_fail(err, size, "%s.%spanels: must have 1 to %d panels, "
			    "has %d", where, !p->asymmetric ? "" :
			    side == SIDE_LEFT ? "left_" : "right_", DESIGN_PANELS_MAX,
			    np);
		for (int k = 0; k < np; k++) {
			snprintf(w, sizeof w, "%s.%spanels[%d]", where,
			    !p->asymmetric ? "" : side == SIDE_LEFT ? "left_" :
			    "right_", k);
			if (!check_panel(p, &p->panels[side][k], w, err, size))
				return false;
		}
	}
	return true;
}

bool design_id_valid(const char *id)
{
	if (id[0] == '\0')
		return false;
	for (const char *c = id; *c; c++)
		if (!((*c >= 'a' && *c <= 'z') || (*c >= '0' && *c <= '9') ||
		    *c == '_' || *c == '-'))
			return false;
	return true;
}

static bool check_part(const struct design *d, int i, char *err, size_t size)
{
	const struct design_part *p = &d->parts[i];
	size_t n;
	const struct design_param *t = design_params(&n);
	char where[32];

	snprintf(where, sizeof where, "parts[%d]", i);
	if ((int)p->type < 0 || p->type >= PART_TYPE_COUNT)
		return msg_fail(err, size, "%s.type: unknown part type", where);
	if (!design_id_valid(p->id))
		return msg_fail(err, size, "%s.id: must be 1 to %d of a-z, 0-9, '_' "
		    "and '-', got '%s'", where, DESIGN_NAME_MAX, p->id);
	for (int j = 0; j < i; j++)
		if (strcmp(d->parts[j].id, p->id) == 0)
			return msg_fail(err, size, "%s.id: '%s' is already the id of "
			    "parts[%d]", where, p->id, j);
	if (p->name[0] == '\0')
		return msg_fail(err, size, "%s.name: must not be empty", where);
	for (size_t k = 0; k < n; k++)
		if (t[k].scope == PARAM_PART && design_param_applies(&t[k], p) &&
		    !check_value(&t[k], design_param_get(&t[k], p), where,
		    err, size))
			return false;
	switch (p->type) {
	case PART_FUSELAGE:
		if (p->nose_length_m + p->tail_length_m > p->length_m)
			return msg_fail(err, size, "%s: nose (%g m) and tail (%g m) are "
			    "longer than the fuselage (%g m)", where, p->nose_length_m,
			    p->tail_length_m, p->length_m);
		if (p->nose_diameter_m > p->diameter_m ||
		    p->tail_diameter_m > p->diameter_m)
			return msg_fail(err, size, "%s: the nose and tail ends must not be "
			    "wider than the diameter (%g m)", where, p->diameter_m);
		if (p->length_m / p->diameter_m < DRAG_FINENESS_MIN)
			return msg_fail(err, size, "%s: must be at least as long as it is "
			    "wide", where);
		break;
	case PART_TANK:
		if (p->fuel_kg > p->capacity_kg)
			return msg_fail(err, size, "%s.fuel_kg: must be at most the "
			    "capacity, %g kg, got %g", where, p->capacity_kg,
			    p->fuel_kg);
		break;
	case PART_ENGINE:
		if ((int)p->engine_kind < 0 || p->engine_kind >= PROP_KIND_COUNT)
			return msg_fail(err, size, "%s.kind: unknown engine kind", where);
		break;
	default:
		if (PART_SURFACES & BIT(p->type))
			return check_surface(p, where, err, size);
		break;
	}
	return true;
}

/* How many of each physics item the parts need, against what it takes. */
static bool check_counts(const struct design *d, char *err, size_t size)
{
	int count[PART_TYPE_COUNT] = { 0 }, drag = 0, masses;

	for (int i = 0; i < d->n_parts; i++) {
		count[d->parts[i].type]++;
		drag += d->parts[i].drag_area_m2 > 0.0;
	}
	masses = count[PART_PAYLOAD] + count[PART_GEAR];
	if (count[PART_WING] > 1)
		return msg_fail(err, size, "parts: has %d main wings; an airplane has "
		    "one (use a canard or a tail for the others)", count[PART_WING]);
	if (count[PART_WING] + count[PART_HTAIL] + count[PART_VTAIL] +
	    count[PART_CANARD] > AIRPLANE_SURFACES_MAX)
		return msg_fail(err, size, "parts: at most %d wings, tails and canards",
		    AIRPLANE_SURFACES_MAX);
	if (count[PART_FUSELAGE] > AIRPLANE_BODIES_MAX)
		return msg_fail(err, size, "parts: at most %d fuselages",
		    AIRPLANE_BODIES_MAX);
	if (count[PART_ENGINE] > AIRPLANE_ENGINES_MAX)
		return msg_fail(err, size, "parts: at most %d engines",
		    AIRPLANE_ENGINES_MAX);
	if (count[PART_TANK] > AIRPLANE_TANKS_MAX)
		return msg_fail(err, size, "parts: at most %d tanks", AIRPLANE_TANKS_MAX);
	if (count[PART_BATTERY] > AIRPLANE_BATTERIES_MAX)
		return msg_fail(err, size, "parts: at most %d batteries",
		    AIRPLANE_BATTERIES_MAX);
	if (masses > AIRPLANE_MASSES_MAX)
		return msg_fail(err, size, "parts: at most %d payloads and gears "
		    "together", AIRPLANE_MASSES_MAX);
	if (drag > AIRPLANE_DRAG_AREAS_MAX)
		return msg_fail(err, size, "parts: at most %d parts with an extra drag "
		    "area", AIRPLANE_DRAG_AREAS_MAX);
	return true;
}

bool design_inertia_check(const struct design_inertia *in, char *err,
    size_t size)
{
	const double i[3] = { in->ixx_kgm2, in->iyy_kgm2, in->izz_kgm2 };
	static const char *const key[3] = { "ixx_kgm2", "iyy_kgm2", "izz_kgm2" };

	if (!in->stated)
		return true;
	for (int k = 0; k < 3; k++)
		if (!(i[k] > 0.0 && i[k] <= DESIGN_INERTIA_MAX_KGM2))
			return msg_fail(err, size, "inertia.%s: must be above 0 and at "
			    "most %g kg m2, got %g", key[k], DESIGN_INERTIA_MAX_KGM2,
			    i[k]);
	/* Each is m (the squares of two coordinates) summed: no one exceeds
	 * the other two together, as no real body's do. */
	for (int k = 0; k < 3; k++)
		if (i[k] > i[(k + 1) % 3] + i[(k + 2) % 3])
			return msg_fail(err, size, "inertia.%s: %g is more than the "
			    "other two together (%g), which no real airplane's is",
			    key[k], i[k], i[(k + 1) % 3] + i[(k + 2) % 3]);
	if (!isfinite(in->ixz_kgm2) ||
	    in->ixz_kgm2 * in->ixz_kgm2 >= i[0] * i[2])
		return msg_fail(err, size, "inertia.ixz_kgm2: must be smaller in "
		    "size than the root of ixx_kgm2 times izz_kgm2 (%g), got %g",
		    sqrt(i[0] * i[2]), in->ixz_kgm2);
	return true;
}

/* The takeoff and landing flaps within the travel of the wing's kind of
 * flap (lift_flap_full_rad()). */
static bool check_flap_travel(const struct design *d, char *err, size_t size)
{
	static const enum design_operation ops[] = { DESIGN_OP_TAKEOFF_FLAPS,
		DESIGN_OP_LANDING_FLAPS };
	enum flap_kind k = design_flap_kind(d);
	double full = lift_flap_full_rad(k) * 180.0 / M_PI;

	for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++) {
		double v = d->operations.value[ops[i]];
		if (!d->operations.stated[ops[i]] || v <= full + 1e-9)
			continue;
		if (k == FLAP_NONE)
			return msg_fail(err, size, "operations.%s: %g deg, but the wing "
			    "has no flaps (the lever's travel is %g deg, which moves "
			    "nothing)", operations[ops[i]].key, v, full);
		return msg_fail(err, size, "operations.%s: %g deg is past the travel "
		    "of the wing's %s flaps, %g deg", operations[ops[i]].key, v,
		    design_flap_words(k), full);
	}
	return true;
}

bool design_check(const struct design *d, char *err, size_t size)
{
	if (d->n_parts < 0 || d->n_parts > DESIGN_PARTS_MAX)
		return msg_fail(err, size, "parts: at most %d parts", DESIGN_PARTS_MAX);
	if (d->name[0] == '\0')
		return msg_fail(err, size, "name: must not be empty");
	if (!design_inertia_check(&d->inertia, err, size))
		return false;
	for (int i = 0; i < d->n_parts; i++)
		if (!check_part(d, i, err, size))
			return false;
	return check_counts(d, err, size) && check_flap_travel(d, err, size);
}

/* --- Conversion ----------------------------------------------------------- */

static struct panel_def to_panel(const struct design_panel *p, bool fin)
{
	struct panel_def o = airplane_default_panel();

	o.span_m = p->span_m;
	o.root_chord_m = p->root_chord_m;
	o.tip_chord_m = p->root_chord_m * p->taper;
	o.sweep_rad = p->sweep_deg * DEG;
	o.dihedral_rad = fin ? M_PI / 2.0 : p->dihedral_deg * DEG;
	o.twist_rad = p->twist_deg * DEG;
	airfoil_parse_naca(p->naca, &o.section);
	o.flap = p->flap;
	o.flap_chord_fraction = p->flap == FLAP_NONE ? 0.0 :
	    p->flap_chord_fraction;
	o.flap_span_fraction = p->flap == FLAP_NONE ? 0.0 : p->flap_span_fraction;
	return o;
}

static const enum surface_role roles[PART_TYPE_COUNT] = {
	[PART_WING] = SURFACE_WING, [PART_HTAIL] = SURFACE_HTAIL,
	[PART_VTAIL] = SURFACE_VTAIL, [PART_CANARD] = SURFACE_CANARD,
};

static struct surface_def to_surface(const struct design_part *p)
{
	struct surface_def s;

	memset(&s, 0, sizeof s);
	s.role = roles[p->type];
	s.x_m = p->x_m;
	s.y_m = p->y_m;
	s.z_m = p->z_m;
	s.incidence_rad = p->type == PART_VTAIL ? 0.0 : p->rotation_deg * DEG;
	s.mass_kg = p->mass_kg;
	for (int side = 0; side < 2; side++) {
		s.n_panels[side] = p->n_panels[side];
		for (int k = 0; k < p->n_panels[side]; k++) {
			s.panels[side][k] = to_panel(&p->panels[side][k],
			    p->type == PART_VTAIL);
			/* The main wing's sections' polars: its profile drag is
			 * theirs (aero.h); the tails keep the build-up, so their
			 * files are not read. */
			if (p->type == PART_WING)
				s.panels[side][k].polar = polars_find(
				    &s.panels[side][k].section, NULL);
		}
	}
	return s;
}

static struct body_def to_body(const struct design_part *p)
{
	struct body_def b;

	memset(&b, 0, sizeof b);
	b.x_m = p->x_m;
	b.y_m = p->y_m;
	b.z_m = p->z_m;
	b.length_m = p->length_m;
	b.diameter_m = p->diameter_m;
	b.nose = (struct drag_body_end){ p->nose_length_m, p->nose_diameter_m,
		p->nose_shape };
	b.tail = (struct drag_body_end){ p->tail_length_m, p->tail_diameter_m,
		p->tail_shape };
	b.upsweep_rad = p->upsweep_deg * DEG;
	b.mass_kg = p->mass_kg;
	return b;
}

struct engine_def design_engine_of(const struct design_part *p)
{
	struct engine_def e;

	memset(&e, 0, sizeof e);
	e.prop = prop_default_engine_def(p->engine_kind);
	e.prop.rated_power_w = p->power_kw * 1000.0;
	e.prop.rated_thrust_n = p->thrust_kn * 1000.0;
	e.prop.prop_diameter_m = p->prop_diameter_m;
	e.prop.design_efficiency = p->prop_efficiency;
	e.prop.design_speed_mps = p->prop_design_speed_m_s;
	e.prop.figure_of_merit = p->prop_figure_of_merit;
	e.prop.fixed_pitch = p->fixed_pitch;
	e.prop.pitch_ratio = p->prop_pitch_ratio;
	e.prop.rated_rpm = p->rated_rpm;
	e.prop.power_sfc_kgpj = p->bsfc_kg_kwh * KG_PER_J_PER_KG_PER_KWH;
	e.prop.thrust_sfc_kgpns = p->tsfc_kg_kn_h * KG_PER_NS_PER_KG_PER_KN_H;
	e.prop.lapse_exponent = p->lapse_exponent;
	e.prop.bypass_ratio = p->bypass_ratio;
	e.prop.throttle_ratio = p->throttle_ratio;
	e.prop.motor_efficiency = p->motor_efficiency;
	e.prop.thrust_angle_rad = p->rotation_deg * DEG;
	e.x_m = p->x_m;
	e.y_m = p->y_m;
	e.z_m = p->z_m;
	e.mass_kg = p->mass_kg;
	return e;
}

/* Adds part i's physics items to a (the counts were checked). */
static void add_part(const struct design_part *p, int i,
    struct airplane_def *a, struct design_map *map)
{
	/* The lowest gear part is the one the airplane stands on. */
	if (p->type == PART_GEAR && (!a->gear.present ||
	    p->z_m - p->wheel_drop_m < a->gear.z_m - a->gear.wheel_drop_m))
		a->gear = (struct gear_def){ true, p->x_m, p->y_m, p->z_m,
			p->wheel_drop_m };
	switch (p->type) {
	case PART_FUSELAGE:
		map->body_part[a->n_bodies] = i;
		a->bodies[a->n_bodies++] = to_body(p);
		break;
	case PART_ENGINE:
		map->engine_part[a->n_engines] = i;
		a->engines[a->n_engines++] = design_engine_of(p);
		break;
	case PART_TANK:
		a->tanks[a->n_tanks++] = (struct tank_def){ p->x_m, p->y_m, p->z_m,
			p->capacity_kg, p->fuel_kg, p->mass_kg };
		break;
	case PART_BATTERY:
		a->batteries[a->n_batteries++] = (struct battery_def){ p->x_m,
			p->y_m, p->z_m, p->mass_kg, p->energy_wh, p->usable_fraction };
		break;
	case PART_GEAR:
	case PART_PAYLOAD:
		a->masses[a->n_masses++] = (struct point_mass_def){ p->x_m, p->y_m,
			p->z_m, p->mass_kg };
		break;
	default:
		map->surface_part[a->n_surfaces] = i;
		a->surfaces[a->n_surfaces++] = to_surface(p);
		break;
	}
	if (p->drag_area_m2 > 0.0) {
		map->drag_area_part[a->n_drag_areas] = i;
		struct drag_area_def *da = &a->drag_areas[a->n_drag_areas++];
		*da = (struct drag_area_def){ p->drag_area_m2,
			p->type == PART_GEAR && p->retractable, DRAG_AREA_ELSEWHERE, 0 };
		if (p->type == PART_FUSELAGE) {
			da->owner = DRAG_AREA_BODY;
			da->owner_index = a->n_bodies - 1;
		} else if (p->type == PART_ENGINE) {
			da->owner = DRAG_AREA_ENGINE;
			da->owner_index = a->n_engines - 1;
		}
	}
}

/* The lattice's room, lent to every solution (allocated once), and the
 * last solutions by the key of the surfaces they were solved for: a change
 * that moves no lifting surface (a mass, a tank, an engine) solves
 * nothing again, nor does undo back to a shape seen before. */
#define LATTICE_KEPT 8
static struct vlm_lattice *lattice_room;
static struct airplane_lattice lattice_kept[LATTICE_KEPT];
static int lattice_next;

static const char *surface_id(const struct design *d,
    const struct design_map *m, int surface)
{
	int part = surface >= 0 && surface < AIRPLANE_SURFACES_MAX ?
	    m->surface_part[surface] : -1;

	return part >= 0 && part < d->n_parts ? d->parts[part].id : "?";
}

/* Why a's lattice could not be solved, naming the parts it blames. */
static bool lattice_failed(const struct design *d, const struct design_map *m,
    const struct airplane_lattice *l, char *err, size_t size)
{
	const char *one = surface_id(d, m, l->fault_surface);

	switch (l->status) {
	case PHYS_ERR_CROSSING:
		return msg_fail(err, size, "parts '%s' and '%s' cross each other away "
		    "from a junction, so their lift cannot be worked out; move one "
		    "so they meet only at an edge (a wing's root, a tail on its fin) "
		    "or not at all", one, surface_id(d, m, l->fault_other_surface));
	case PHYS_ERR_DEGENERATE:
		return msg_fail(err, size, "part '%s', panel %d on the %s: %s; make "
		    "it bigger or remove it", one, l->fault_panel + 1,
		    l->fault_side == SIDE_LEFT ? "left" : "right",
		    phys_status_text(l->status));
	case PHYS_ERR_RANGE:
		if (l->fault_surface >= 0 && l->fault_side < 0)
			return msg_fail(err, size, "part '%s': its lift cannot be worked "
			    "out: it does not grow with the angle of attack, or the "
			    "downwash of the surfaces ahead of it takes all of it; turn "
			    "it level, or move it out of their wake", one);
		/* fall through */
	default:
		if (l->fault_surface >= 0)
			return msg_fail(err, size, "part '%s': its lift cannot be worked "
			    "out (%s)", one, phys_status_text(l->status));
		return msg_fail(err, size, "the lifting surfaces' lift cannot be "
		    "worked out (%s)", phys_status_text(l->status));
	}
}

/* Solves a's lattice, or finds it among those kept. */
static bool solve_lattice(const struct design *d, const struct design_map *m,
    struct airplane_def *a, char *err, size_t size)
{
	unsigned long long key = airplane_lifting_key(a);
	int i = 0;

	while (i < LATTICE_KEPT && lattice_kept[i].key != key)
		i++;
	if (i < LATTICE_KEPT) {
		a->lattice = lattice_kept[i];
	} else {
		if (lattice_room == NULL)
			lattice_room = xcalloc(1, sizeof *lattice_room);
		lattice_solve(a, lattice_room);
		lattice_kept[lattice_next] = a->lattice;
		lattice_next = (lattice_next + 1) % LATTICE_KEPT;
	}
	return a->lattice.status == PHYS_OK ||
	    lattice_failed(d, m, &a->lattice, err, size);
}

bool design_to_airplane(const struct design *d, struct airplane_def *out,
    struct design_map *map, char *err, size_t size)
{
	struct airplane_def a = airplane_default_def();
	struct design_map m;

	if (!design_check(d, err, size))
		return false;
	memset(&m, 0xff, sizeof m);   /* -1 everywhere */
	for (int i = 0; i < d->n_parts; i++)
		add_part(&d->parts[i], i, &a, &m);
	a.inertia.stated = d->inertia.stated;
	a.inertia.ixx_kgm2 = d->inertia.ixx_kgm2;
	a.inertia.iyy_kgm2 = d->inertia.iyy_kgm2;
	a.inertia.izz_kgm2 = d->inertia.izz_kgm2;
	a.inertia.ixz_kgm2 = d->inertia.ixz_kgm2;
	if (airplane_main_wing(&a) < 0)
		return msg_fail(err, size, "parts: has no main wing; add one (type "
		    "\"wing\")");
	for (int i = 0; i < a.n_engines; i++)
		if (prop_engine_def_check(&a.engines[i].prop) != PHYS_OK)
			return msg_fail(err, size, "parts[%d]: this engine is outside what "
			    "the physics takes", m.engine_part[i]);
	if (!solve_lattice(d, &m, &a, err, size))
		return false;
	flight_prepare_scrubbing(&a);
	mass_load_to(&a, design_max_takeoff_mass(d));
	*out = a;
	if (map != NULL)
		*map = m;
	return true;
}

bool design_part_centroid(const struct design *d, int i, double out[3])
{
	const struct design_part *p;
	struct airplane_def a = airplane_default_def();
	struct mass_props mp;

	if (i < 0 || i >= d->n_parts)
		return false;
	p = &d->parts[i];
	out[0] = p->x_m;
	out[1] = p->y_m;
	out[2] = p->z_m;
	if (p->type == PART_FUSELAGE) {
		a.bodies[a.n_bodies++] = to_body(p);
	} else if (PART_SURFACES & BIT(p->type)) {
		a.surfaces[a.n_surfaces++] = to_surface(p);
	} else {
		return true;     /* the rest are placed by their centre of mass */
	}
	/* The physics' own centroid of the part alone; a part of no mass has
	 * none, and keeps its placing point. */
	if (mass_properties(&a, &mp) == PHYS_OK && mp.mass_kg > 0.0)
		memcpy(out, mp.cg_m, 3 * sizeof out[0]);
	return true;
}

bool design_part_mass(const struct design *d, int i, struct mass_props *out)
{
	struct airplane_def a = airplane_default_def();
	struct design_map map;

	if (i < 0 || i >= d->n_parts)
		return false;
	add_part(&d->parts[i], i, &a, &map);
	return mass_properties(&a, out) == PHYS_OK;
}

void design_airplane_keep_part(struct airplane_def *a,
    const struct design_map *map, int i)
{
	struct airplane_def one = airplane_default_def();

	for (int k = 0; k < a->n_surfaces; k++)
		if (map->surface_part[k] == i)
			one.surfaces[one.n_surfaces++] = a->surfaces[k];
	for (int k = 0; k < a->n_bodies; k++)
		if (map->body_part[k] == i)
			one.bodies[one.n_bodies++] = a->bodies[k];
	for (int k = 0; k < a->n_engines; k++)
		if (map->engine_part[k] == i)
			one.engines[one.n_engines++] = a->engines[k];
	*a = one;
}
