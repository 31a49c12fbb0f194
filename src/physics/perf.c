/*
 * Performance figures: see perf.h, and docs/physics.md section 8 for what
 * each one is and how it is found.
 */
#include "perf.h"

#include <math.h>
#include <string.h>

#include "atmo.h"
#include "flight.h"
#include "geometry.h"
#include "mass.h"
#include "pilot.h"
#include "stability.h"
#include "trim.h"

#define G ATMO_G0_MPS2
#define GOLDEN 0.6180339887498949
#define SPEED_TOLERANCE_MPS 0.05
#define SCAN_POINTS 24           /* a search's second look, evenly spaced */
#define SLOPE_STEP_RAD 0.01

struct perf_conditions perf_default_conditions(void)
{
	struct perf_conditions c;

	memset(&c, 0, sizeof c);
	c.cruise_altitude_m = 2000.0;
	c.takeoff_flap_setting = 0.0;
	c.landing_flap_setting = 1.0;
	return c;
}

double perf_breguet_propeller(double eta, double sfc_kgpj, double lift_to_drag,
    double m0_kg, double m1_kg)
{
	if (!(sfc_kgpj > 0.0) || !(m1_kg > 0.0) || m0_kg <= m1_kg)
		return 0.0;
	return eta / (sfc_kgpj * G) * lift_to_drag * log(m0_kg / m1_kg);
}

double perf_breguet_jet(double v_mps, double sfc_kgpns, double lift_to_drag,
    double m0_kg, double m1_kg)
{
	if (!(sfc_kgpns > 0.0) || !(m1_kg > 0.0) || m0_kg <= m1_kg)
		return 0.0;
	return v_mps / (sfc_kgpns * G) * lift_to_drag * log(m0_kg / m1_kg);
}

double perf_electric_range(double energy_j, double eta_total,
    double lift_to_drag, double mass_kg)
{
	if (!(mass_kg > 0.0))
		return 0.0;
	return energy_j * eta_total * lift_to_drag / (mass_kg * G);
}

/* What every search needs: the model, the airplane, its mass; and the
 * last trim, which starts the next one near its answer. */
struct ctx {
	const struct aero_model *m;
	const struct airplane_def *a;
	const struct perf_conditions *c;
	struct mass_props mass;
	double flaps;
	bool gear_down;
	double last_alpha_rad, last_elevator_rad;
	enum trim_failure last_failure;   /* of the last point() */
};

bool perf_found(const struct perf_figures *f, enum perf_figure g)
{
	return f->missing[g] == PERF_FOUND;
}

static enum phys_status condition_at(const struct ctx *x, double h, double v,
    struct atmo_state *at, struct aero_condition *c)
{
	enum phys_status st = atmo_at(h, x->c->isa_offset_k, at);

	if (st != PHYS_OK)
		return st;
	memset(c, 0, sizeof *c);
	c->airspeed_mps = v;
	c->density_kgpm3 = at->density_kgpm3;
	c->viscosity_pas = at->viscosity_pas;
	c->mach = v / at->speed_of_sound_mps;
	c->flap_setting = x->flaps;
	c->gear_down = x->gear_down;
	c->rough = x->c->rough_surface;
	memcpy(c->cg_m, x->mass.cg_m, sizeof c->cg_m);
	return c->mach > PHYS_MACH_MAX ? PHYS_ERR_MACH : PHYS_OK;
}

static enum phys_status point(struct ctx *x, double h, double v,
    struct perf_point *out)
{
	struct atmo_state at;
	struct aero_condition c;
	struct trim_result t;
	struct engine_sum e;
	struct perf_point p;
	double w = x->mass.mass_kg * G, q;
	enum phys_status st = condition_at(x, h, v, &at, &c);

	if (st != PHYS_OK)
		return st;
	memset(&p, 0, sizeof p);
	p.airspeed_mps = v;
	q = 0.5 * at.density_kgpm3 * v * v;
	st = trim_solve_from(x->m, &c, w / (q * x->m->s_ref_m2), x->last_alpha_rad,
	    x->last_elevator_rad, &t);
	if (st != PHYS_OK)
		return st;
	x->last_failure = t.failure;
	if (t.failure == TRIM_OK) {
		x->last_alpha_rad = t.alpha_rad;
		x->last_elevator_rad = t.elevator_rad;
	}
	flight_engines(x->a, x->mass.cg_m, 1.0, &at, v, true, true, &e);
	p.thrust_available_n = e.thrust_n;
	p.power_available_w = e.thrust_n * v;
	p.full_fuel_kgps = e.fuel_kgps;
	p.full_battery_w = e.battery_w;
	p.trimmed = t.failure == TRIM_OK;
	if (p.trimmed) {
		p.cl = t.aero.cl;
		p.cd = t.aero.cd.total;
		p.lift_to_drag = p.cl / p.cd;
		p.drag_n = q * x->m->s_ref_m2 * p.cd;
		p.power_required_w = p.drag_n * v;
		p.climb_mps = (p.power_available_w - p.power_required_w) / w;
	}
	*out = p;
	return PHYS_OK;
}

enum phys_status perf_point_at(const struct aero_model *m,
    const struct airplane_def *a, const struct perf_conditions *c,
    double altitude_m, double v, struct perf_point *out)
{
	struct ctx x = { .m = m, .a = a, .c = c };
	enum phys_status st = mass_properties(a, &x.mass);

	if (st != PHYS_OK)
		return st;
	return point(&x, altitude_m, v, out);
}

enum phys_status perf_curve(const struct aero_model *m,
    const struct airplane_def *a, const struct perf_conditions *c,
    double altitude_m, double v_lo, double v_hi, int n,
    struct perf_point *out)
{
	struct ctx x = { .m = m, .a = a, .c = c };
	enum phys_status st;

	if (n < 2 || !(v_lo > 0.0) || !(v_hi > v_lo) || !isfinite(v_hi))
		return PHYS_ERR_RANGE;
	if ((st = mass_properties(a, &x.mass)) != PHYS_OK)
		return st;
	/* From the fast end down: the angle of attack grows step by step, and
	 * each trim starts from its neighbour's. */
	for (int i = n - 1; i >= 0; i--) {
		double v = v_lo + (v_hi - v_lo) * i / (n - 1);
		if ((st = point(&x, altitude_m, v, &out[i])) != PHYS_OK)
			return st;
	}
	return PHYS_OK;
}

static double mach_limit_speed(const struct ctx *x, double h)
{
	struct atmo_state at;

	if (atmo_at(h, x->c->isa_offset_k, &at) != PHYS_OK)
		return 0.0;
	return PERF_MACH_LIMIT * at.speed_of_sound_mps;
}

/* The VMO's true airspeed at h (its equivalent airspeed over the root of
 * the density ratio); 0 without one. */
static double vmo_true_speed(const struct ctx *x, double h)
{
	struct atmo_state at;

	if (!(x->c->vmo_eas_mps > 0.0) ||
	    atmo_at(h, x->c->isa_offset_k, &at) != PHYS_OK)
		return 0.0;
	return x->c->vmo_eas_mps * sqrt(atmo_sea_level_density() /
	    at.density_kgpm3);
}

/* Stall speed at altitude h: where the trimmed C_L,max just holds the
 * weight; C_L,max depends on the Reynolds number, so a few passes.
 * *trim_limited (may be NULL) says whether the elevator's stop, not the
 * wing's stall, set it.
 * PHYS_ERR_RANGE when no positive lift can be trimmed, PHYS_ERR_MACH when
 * even the C_L,max at the Mach limit's Reynolds number needs more speed
 * than that. */
static enum phys_status stall_speed(const struct ctx *x, double h, double *v,
    double *cl_max, bool *trim_limited)
{
	struct atmo_state at;
	struct aero_condition c;
	double speed = 30.0, elev, top = mach_limit_speed(x, h);
	enum phys_status st;

	for (int i = 0; i < 6; i++) {
		double next;
		if ((st = condition_at(x, h, speed, &at, &c)) != PHYS_OK ||
		    (st = trim_cl_max(x->m, &c, cl_max, &elev, trim_limited)) !=
		    PHYS_OK)
			return st;
		if (!(*cl_max > 0.0))
			return PHYS_ERR_RANGE;
		next = sqrt(2.0 * x->mass.mass_kg * G / (at.density_kgpm3 *
		    x->m->s_ref_m2 * *cl_max));
		if (next > top) {
			/* The next pass would leave the model: look once at the
			 * limit itself, where the Reynolds number (and C_L,max) is
			 * highest. */
			if (speed >= top)
				return PHYS_ERR_MACH;
			next = top;
		}
		if (fabs(next - speed) < 0.01) {
			speed = next;
			break;
		}
		speed = next;
	}
	*v = speed;
	return PHYS_OK;
}

/* The largest of f over speeds lo..hi by golden-section search; f of an
 * untrimmed point counts as -infinity. */
typedef double (*speed_fn)(const struct ctx *x, double h,
    const struct perf_point *p);

/* f at speed v, -infinity where the point does not trim. */
static double score(struct ctx *x, double h, double v, speed_fn f)
{
	struct perf_point p;

	return point(x, h, v, &p) == PHYS_OK && p.trimmed ? f(x, h, &p) :
	    -INFINITY;
}

/* The largest of f over lo..hi to within tolerance, by Brent's method:
 * golden-section steps, and where a parabola through the three best
 * points so far peaks inside the bracket and the step shrinks, that peak
 * instead: a smooth curve's top in about half the points of golden steps
 * alone. An untrimmed point (-infinity) takes the golden step. */
static void golden_to(struct ctx *x, double h, double lo, double hi,
    speed_fn f, double tolerance, double *best_v, double *best_f)
{
	const double shrink = 1.0 - GOLDEN;
	double a = lo, b = hi, t1 = 0.25 * tolerance, t2 = 2.0 * t1;
	double u0 = a + shrink * (b - a), fu0 = score(x, h, u0, f);
	/* The best point, the second best and the one before it. */
	double xb = u0, w = u0, v = u0, fx = fu0, fw = fu0, fv = fu0;
	double d = 0.0, e = 0.0;

	for (int i = 0; i < 200; i++) {
		double m = 0.5 * (a + b), u, fu;
		bool parabola = false;
		if (fabs(xb - m) <= t2 - 0.5 * (b - a))
			break;
		if (fabs(e) > t1 && isfinite(fx) && isfinite(fw) && isfinite(fv)) {
			/* The vertex of the parabola through (v, w, x), as a step
			 * p / q from x. */
			double r = (xb - w) * (fx - fv), q = (xb - v) * (fx - fw);
			double p = (xb - v) * q - (xb - w) * r, last = e;
			q = 2.0 * (q - r);
			if (q > 0.0)
				p = -p;
			q = fabs(q);
			if (q > 0.0 && fabs(p) < fabs(0.5 * q * last) &&
			    p > q * (a - xb) && p < q * (b - xb)) {
				e = d;
				d = p / q;
				u = xb + d;
				if (u - a < t2 || b - u < t2)
					d = m > xb ? t1 : -t1;
				parabola = u > a && u < b;
			}
		}
		if (!parabola) {
			e = xb >= m ? a - xb : b - xb;
			d = shrink * e;
		}
		u = xb + (fabs(d) >= t1 ? d : d >= 0.0 ? t1 : -t1);
		fu = score(x, h, u, f);
		if (fu >= fx) {
			if (u >= xb)
				a = xb;
			else
				b = xb;
			v = w;
			fv = fw;
			w = xb;
			fw = fx;
			xb = u;
			fx = fu;
		} else {
			if (u < xb)
				a = u;
			else
				b = u;
			if (fu >= fw || w == xb) {
				v = w;
				fv = fw;
				w = u;
				fw = fu;
			} else if (fu >= fv || v == xb || v == w) {
				v = u;
				fv = fu;
			}
		}
	}
	*best_v = xb;
	*best_f = fx;
}

static void golden(struct ctx *x, double h, double lo, double hi,
    speed_fn f, double *best_v, double *best_f)
{
	golden_to(x, h, lo, hi, f, SPEED_TOLERANCE_MPS, best_v, best_f);
}

/* The same, and false when no speed of lo..hi trims. When the
 * golden-section search meets only untrimmed points (an airplane that
 * trims in a narrow band of speeds), a second look at SCAN_POINTS speeds
 * evenly over lo..hi finds the band, and the search is made again around
 * the best of them. */
static bool maximise(struct ctx *x, double h, double lo, double hi,
    speed_fn f, double *best_v, double *best_f)
{
	double scan_v = 0.0, scan_f = -INFINITY, step;
	struct perf_point p;

	golden(x, h, lo, hi, f, best_v, best_f);
	if (isfinite(*best_f))
		return true;
	if (!(hi > lo))
		return false;
	step = (hi - lo) / (SCAN_POINTS - 1);
	for (int i = 0; i < SCAN_POINTS; i++) {
		double v = lo + step * i, fv = score(x, h, v, f);
		if (isfinite(fv) && fv > scan_f) {
			scan_f = fv;
			scan_v = v;
		}
	}
	if (!isfinite(scan_f))
		return false;
	golden(x, h, fmax(lo, scan_v - step), fmin(hi, scan_v + step), f, best_v,
	    best_f);
	if (!(*best_f >= scan_f) ||
	    point(x, h, *best_v, &p) != PHYS_OK || !p.trimmed) {
		*best_v = scan_v;
		*best_f = scan_f;
	}
	return true;
}

static double ld_of(const struct ctx *x, double h,
    const struct perf_point *p)
{
	(void)x;
	(void)h;
	return p->lift_to_drag;
}

static double climb_of(const struct ctx *x, double h,
    const struct perf_point *p)
{
	(void)x;
	(void)h;
	return p->climb_mps;
}

/* Less power required, better. */
static double least_power_of(const struct ctx *x, double h,
    const struct perf_point *p)
{
	(void)x;
	(void)h;
	return -p->power_required_w;
}

/* The throttle for level flight at the cruise point, and the engines there. */
static void cruise_engines(const struct ctx *x, double h,
    const struct perf_point *p, struct engine_sum *e)
{
	struct atmo_state at;

	atmo_at(h, x->c->isa_offset_k, &at);
	flight_engines(x->a, x->mass.cg_m, flight_throttle_for(x->a,
	    x->mass.cg_m, &at, p->airspeed_mps, p->drag_n), &at,
	    p->airspeed_mps, true, true, e);
}

/* Less fuel flow (or battery power, by the first engine's kind) in level
 * flight, better, at the throttle that holds the speed; none where the
 * engines cannot hold it. */
static double least_flow_of(const struct ctx *x, double h,
    const struct perf_point *p)
{
	struct engine_sum e;

	if (!(p->thrust_available_n > p->drag_n))
		return -INFINITY;
	cruise_engines(x, h, p, &e);
	return -(x->a->engines[0].prop.kind == PROP_ELECTRIC ? e.battery_w :
	    e.fuel_kgps);
}

static double range_factor_jet(const struct ctx *x, double h,
    const struct perf_point *p)
{
	(void)x;
	(void)h;
	return p->airspeed_mps * p->lift_to_drag;
}

/* Where the best L/D and the best climb are searched: above the stall, and
 * below six times it (no airplane's optimum lies higher) or the Mach
 * limit. */
static double search_top(const struct ctx *x, double h, double v_stall)
{
	return fmin(mach_limit_speed(x, h), 6.0 * v_stall);
}

/* Steps of the ceilings' search up from the field, and how close it
 * closes on them. */
#define CEILING_STEP_M 3000.0
#define CEILING_TOLERANCE_M 5.0
#define CEILING_ITERATIONS 30

/* The best climb at altitude h, gear up: first near the field's best
 * climb speed v_climb_f (in true airspeed for the density; the climb
 * is flat about its best, so a coarse search finds its value), then, if
 * nothing trims there or the best lies at an end, from 1.1 times the stall
 * speed (the field's v_stall_f, likewise) to the search's top; -INFINITY
 * where nothing holds level. */
#define CEILING_SPEED_TOLERANCE_MPS 0.5

static double best_climb_at(struct ctx *x, double h, double hf,
    double v_stall_f, double v_climb_f)
{
	struct atmo_state af, ah;
	double k, vs, v, c, lo, hi;

	if (atmo_at(hf, x->c->isa_offset_k, &af) != PHYS_OK ||
	    atmo_at(h, x->c->isa_offset_k, &ah) != PHYS_OK)
		return -INFINITY;
	k = sqrt(af.density_kgpm3 / ah.density_kgpm3);
	vs = v_stall_f * k;
	lo = fmax(1.1 * vs, 0.7 * v_climb_f * k);
	hi = fmin(search_top(x, h, vs), 1.4 * v_climb_f * k);
	golden_to(x, h, lo, hi, climb_of, CEILING_SPEED_TOLERANCE_MPS, &v, &c);
	/* Found inside the bracket, not pressed against an end of it. */
	if (isfinite(c) && v > lo + 2.0 * CEILING_SPEED_TOLERANCE_MPS &&
	    v < hi - 2.0 * CEILING_SPEED_TOLERANCE_MPS)
		return c;
	if (!maximise(x, h, 1.1 * vs, search_top(x, h, vs), climb_of, &v, &c))
		return -INFINITY;
	return c;
}

/* The altitude between lo (where the best climb is clo, above target) and
 * hi (chi, at or below it) where the best climb is target: the Illinois
 * form of regula falsi, the climb falling near linearly with height. */
static double ceiling_between(struct ctx *x, double hf, double v_stall_f,
    double v_climb_f, double target, double lo, double clo, double hi,
    double chi)
{
	double h = hi, fa = clo - target, fb = fmax(chi, target - 1.0) - target;
	int side = 0;

	for (int i = 0; i < CEILING_ITERATIONS &&
	    hi - lo > CEILING_TOLERANCE_M; i++) {
		double fh;
		h = fmin(fmax((lo * fb - hi * fa) / (fb - fa), lo + 0.5 *
		    CEILING_TOLERANCE_M), hi - 0.5 * CEILING_TOLERANCE_M);
		fh = fmax(best_climb_at(x, h, hf, v_stall_f, v_climb_f), target - 1.0) -
		    target;
		if (fh > 0.0) {
			lo = h;
			fa = fh;
			if (side > 0)
				fb *= 0.5;
			side = 1;
		} else {
			hi = h;
			fb = fh;
			if (side < 0)
				fa *= 0.5;
			side = -1;
		}
	}
	return 0.5 * (lo + hi);
}

/* The service ceiling (PERF_FIG_CEILING) from the field hf, where the
 * best climb is c0: up in steps to the first altitude that climbs no
 * faster than the service climb, then closed on; *hi and *chi return the
 * step's top and its climb, where the absolute ceiling's search goes on. */
static enum perf_missing service_ceiling(struct ctx *x, double hf, double c0,
    double v_stall_f, double v_climb_f, double *hi, double *chi,
    struct perf_figures *f)
{
	double lo = hf, clo = c0;

	if (!(c0 > PERF_SERVICE_CLIMB_MPS))
		return PERF_CLIMB_BELOW_FIELD;
	for (;;) {
		*hi = fmin(lo + CEILING_STEP_M, PERF_CEILING_TOP_M);
		*chi = best_climb_at(x, *hi, hf, v_stall_f, v_climb_f);
		if (*chi <= PERF_SERVICE_CLIMB_MPS)
			break;
		if (*hi >= PERF_CEILING_TOP_M)
			return PERF_CLIMB_PAST_MODEL;
		lo = *hi;
		clo = *chi;
	}
	f->service_ceiling_m = ceiling_between(x, hf, v_stall_f, v_climb_f,
	    PERF_SERVICE_CLIMB_MPS, lo, clo, *hi, *chi);
	return PERF_FOUND;
}

/* The absolute ceiling (PERF_FIG_ABSOLUTE_CEILING): up from lo, where the
 * best climb is clo > 0 (the field, or the service ceiling), through hi
 * (chi, no lower) in steps to where nothing climbs. */
static enum perf_missing absolute_ceiling(struct ctx *x, double hf,
    double v_stall_f, double v_climb_f, double lo, double clo, double hi,
    double chi, struct perf_figures *f)
{
	if (!(clo > 0.0))
		return PERF_CLIMB_BELOW_FIELD;
	while (chi > 0.0) {
		if (hi >= PERF_CEILING_TOP_M)
			return PERF_CLIMB_PAST_MODEL;
		lo = hi;
		clo = chi;
		hi = fmin(hi + CEILING_STEP_M, PERF_CEILING_TOP_M);
		chi = best_climb_at(x, hi, hf, v_stall_f, v_climb_f);
	}
	f->absolute_ceiling_m = ceiling_between(x, hf, v_stall_f, v_climb_f, 0.0,
	    lo, clo, hi, chi);
	return PERF_FOUND;
}

/* Both ceilings, each found or missing for its own reason: the absolute
 * one searched from the service ceiling when that was found, else from
 * the field (which may climb, if no faster than the service climb). */
static void ceilings(struct ctx *x, double hf, double c0, double v_stall_f,
    double v_climb_f, struct perf_figures *f)
{
	double hi = hf, chi = c0;
	enum perf_missing *s = &f->missing[PERF_FIG_CEILING];
	enum perf_missing *a = &f->missing[PERF_FIG_ABSOLUTE_CEILING];

	*s = service_ceiling(x, hf, c0, v_stall_f, v_climb_f, &hi, &chi, f);
	if (*s == PERF_FOUND)
		*a = absolute_ceiling(x, hf, v_stall_f, v_climb_f,
		    f->service_ceiling_m, PERF_SERVICE_CLIMB_MPS, hi, chi, f);
	else if (*s == PERF_CLIMB_PAST_MODEL)
		*a = PERF_CLIMB_PAST_MODEL;
	else
		*a = absolute_ceiling(x, hf, v_stall_f, v_climb_f, hf, c0, hf,
		    c0, f);
}

/* Highest level speed at full throttle: where thrust available falls to
 * the drag, between lo (which must have excess thrust) and the Mach limit.
 * Missing when lo has none, or the limit still has some. */
static enum perf_missing max_level_speed(struct ctx *x, double h, double lo,
    double *v, bool *at_vmo)
{
	double hi = mach_limit_speed(x, h), vmo = vmo_true_speed(x, h);
	struct perf_point p;

	*v = 0.0;
	*at_vmo = false;
	if (point(x, h, lo, &p) != PHYS_OK || !p.trimmed ||
	    p.thrust_available_n < p.drag_n)
		return PERF_THRUST_BELOW_DRAG;
	/* The VMO first: where the thrust would go faster, it is the top
	 * (also below the best-L/D speed, where the thrust is to spare). */
	if (vmo > 0.0 && vmo < hi && point(x, h, vmo, &p) == PHYS_OK &&
	    p.trimmed && p.thrust_available_n >= p.drag_n) {
		*v = vmo;
		*at_vmo = true;
		return PERF_FOUND;
	}
	if (vmo > 0.0 && vmo <= lo)
		return PERF_THRUST_BELOW_DRAG;    /* none it may fly holds level */
	if (vmo > lo && vmo < hi)
		hi = vmo;
	else if (point(x, h, hi, &p) == PHYS_OK && p.trimmed &&
	    p.thrust_available_n >= p.drag_n)
		return PERF_FASTER_THAN_MODEL;
	while (hi - lo > SPEED_TOLERANCE_MPS) {
		double mid = 0.5 * (lo + hi);
		if (point(x, h, mid, &p) == PHYS_OK && p.trimmed &&
		    p.thrust_available_n >= p.drag_n)
			lo = mid;
		else
			hi = mid;
	}
	*v = lo;
	return PERF_FOUND;
}

/* Whether its wheels reach below its centre of mass (gear.h). */
static bool stands_on_its_gear(const struct airplane_def *a)
{
	struct mass_props m;
	struct gear_geometry g;

	return mass_properties(a, &m) != PHYS_OK ||
	    gear_geometry_of(a, &m, FLIGHT_DT_S, &g) != PHYS_ERR_GEAR;
}

bool perf_takeoff(const struct airplane_def *a, const struct clmax_table *t,
    const struct perf_conditions *c, double *roll_m, double *speed_mps,
    double *distance_m)
{
	struct flight_sim sim;
	struct flight_start st = { .field_elevation_m = c->field_elevation_m,
		.isa_offset_k = c->isa_offset_k, .wind_mps = c->wind_mps,
		.wind_from_rad = c->wind_from_rad,
		.rough_surface = c->rough_surface };
	double limit = 0.0;

	*roll_m = *speed_mps = 0.0;
	if (distance_m)
		*distance_m = 0.0;
	st.flap_setting = c->takeoff_flap_setting;
	if (flight_init(&sim, a, t, &st) != PHYS_OK)
		return false;
	sim.controls.throttle = 1.0;
	sim.controls.pitch_target_rad = sim.rotation_pitch_rad;
	while (!sim.s.lifted_off && sim.s.end == FLIGHT_RUNNING &&
	    sim.s.t_s < PERF_TAKEOFF_LIMIT_S)
		flight_step(&sim);
	/* The path rolled: x down the runway, unless it looped. */
	*roll_m = sim.s.ground_run_m;
	*speed_mps = sim.s.airspeed_mps;
	if (!sim.s.lifted_off)
		return false;
	/* The climb-out to the obstacle: the lift-off's attitude held. */
	limit = sim.s.t_s + PERF_CLIMB_OUT_LIMIT_S;
	while (distance_m && sim.s.end == FLIGHT_RUNNING && sim.s.t_s < limit &&
	    sim.s.altitude_m - c->field_elevation_m < PERF_LANDING_HEIGHT_M)
		flight_step(&sim);
	if (distance_m && sim.s.end == FLIGHT_RUNNING &&
	    sim.s.altitude_m - c->field_elevation_m >= PERF_LANDING_HEIGHT_M)
		*distance_m = sim.s.x_m;
	return true;
}

bool perf_landing(const struct airplane_def *a, const struct clmax_table *t,
    const struct perf_conditions *c, double approach_mps,
    struct perf_landing *out)
{
	struct flight_sim sim_room, *sim = &sim_room;
	struct flight_start st = { .field_elevation_m = c->field_elevation_m,
		.isa_offset_k = c->isa_offset_k, .airborne = true,
		.altitude_m = c->field_elevation_m + PERF_LANDING_HEIGHT_M,
		.airspeed_mps = approach_mps, .glide = true,
		.flap_setting = c->landing_flap_setting, .wind_mps = c->wind_mps,
		.wind_from_rad = c->wind_from_rad,
		.rough_surface = c->rough_surface };
	double x_touchdown = 0.0;

	memset(out, 0, sizeof *out);
	out->approach_mps = approach_mps;
	out->end = FLIGHT_MODEL_LIMIT;
	if (!(approach_mps > 0.0) || flight_init(sim, a, t, &st) != PHYS_OK)
		return false;
	while (sim->s.end == FLIGHT_RUNNING && sim->s.t_s < PERF_LANDING_LIMIT_S) {
		bool airborne = !sim->s.on_ground;
		double sink = -sim->s.airspeed_mps * sin(sim->s.gamma_rad);
		pilot_land(sim);
		flight_step(sim);
		if (airborne && sim->s.on_ground && out->touchdown_mps == 0.0) {
			x_touchdown = sim->s.x_m;
			out->touchdown_mps = sim->s.airspeed_mps;
			out->sink_mps = sink;
		}
	}
	out->end = sim->s.end;
	out->distance_m = sim->s.x_m;
	out->roll_m = sim->s.x_m - x_touchdown;
	return sim->s.end == FLIGHT_STOPPED;
}

/* The usable energy of the batteries, J. */
static double battery_energy(const struct airplane_def *a)
{
	double sum = 0.0;

	for (int i = 0; i < a->n_batteries; i++) {
		double j;
		if (prop_battery_energy(a->batteries[i].energy_wh,
		    a->batteries[i].usable_fraction, &j) == PHYS_OK)
			sum += j;
	}
	return sum;
}

/* The range at the cruise point (trimmed), by the first engine's kind (an
 * airplane mixing kinds is figured as if all were that one): missing
 * without an engine, or with too little thrust to hold the cruise. */
static enum perf_missing range_at_cruise(const struct ctx *x,
    const struct perf_point *p, struct perf_figures *f)
{
	struct engine_sum e;
	const struct engine_def *first = &x->a->engines[0];
	double battery = 0.0, v = p->airspeed_mps, m0 = x->mass.mass_kg;

	if (x->a->n_engines < 1)
		return PERF_NO_ENGINE;
	if (p->thrust_available_n < p->drag_n)
		return PERF_CRUISE_THRUST_SHORT;
	cruise_engines(x, x->c->cruise_altitude_m, p, &e);
	f->electric = first->prop.kind == PROP_ELECTRIC;
	f->cruise_lift_to_drag = p->lift_to_drag;
	f->cruise_propulsive_efficiency = f->electric ? (e.battery_w > 0.0 ?
	    e.propulsive_power_w / e.battery_w : 0.0) :
	    first->prop.kind == PROP_JET ? 0.0 : (e.shaft_power_w > 0.0 ?
	    e.propulsive_power_w / e.shaft_power_w : 0.0);
	if (f->electric) {
		battery = battery_energy(x->a);
		f->range_m = e.battery_w > 0.0 ? perf_electric_range(battery,
		    e.propulsive_power_w / e.battery_w, p->lift_to_drag, m0) : 0.0;
	} else if (first->prop.kind == PROP_JET) {
		/* The consumption at the cruise point: it rises with Mach. */
		f->cruise_thrust_sfc_kgpns = e.thrust_n > 0.0 ?
		    e.fuel_kgps / e.thrust_n : first->prop.thrust_sfc_kgpns;
		f->range_m = perf_breguet_jet(v, f->cruise_thrust_sfc_kgpns,
		    p->lift_to_drag, m0, m0 - x->mass.fuel_kg);
	} else {
		f->range_m = e.shaft_power_w > 0.0 ? perf_breguet_propeller(
		    e.propulsive_power_w / e.shaft_power_w, first->prop.power_sfc_kgpj,
		    p->lift_to_drag, m0, m0 - x->mass.fuel_kg) : 0.0;
	}
	return PERF_FOUND;
}

/* The endurance at the speed of least fuel flow (or battery power) at h,
 * searched from just above the stall v_lo to the top speed top, and the
 * speed of least power: Breguet's endurance for fuel (a jet's
 * (L/D) / (c g) ln(m0 / m1); a propeller's eta / (c g) C_L^1.5 / C_D
 * sqrt(2 rho S) (1 / sqrt(W1) - 1 / sqrt(W0)), each at a constant C_L),
 * a battery's energy over the power it gives there. */
static enum perf_missing endurance_figures(struct ctx *x, double h,
    double v_lo, double top, struct perf_figures *f)
{
	const struct engine_def *first = &x->a->engines[0];
	double v, best, m0 = x->mass.mass_kg, m1 = m0 - x->mass.fuel_kg;
	struct perf_point p;
	struct engine_sum e;
	struct atmo_state at;

	if (!maximise(x, h, 1.05 * v_lo, top, least_power_of,
	    &f->min_power_speed_mps, &best))
		return PERF_NO_LEVEL_FLIGHT;
	if (!maximise(x, h, 1.05 * v_lo, top, least_flow_of, &v, &best) ||
	    !isfinite(best) || point(x, h, v, &p) != PHYS_OK || !p.trimmed ||
	    atmo_at(h, x->c->isa_offset_k, &at) != PHYS_OK)
		return PERF_THRUST_BELOW_DRAG;
	f->endurance_speed_mps = v;
	cruise_engines(x, h, &p, &e);
	if (first->prop.kind == PROP_ELECTRIC)
		f->endurance_s = e.battery_w > 0.0 ? battery_energy(x->a) /
		    e.battery_w : 0.0;
	else if (first->prop.kind == PROP_JET)
		f->endurance_s = e.thrust_n > 0.0 && m1 > 0.0 ? p.lift_to_drag /
		    (e.fuel_kgps / e.thrust_n * G) * log(m0 / m1) : 0.0;
	else
		f->endurance_s = e.shaft_power_w > 0.0 && m1 > 0.0 ?
		    e.propulsive_power_w / e.shaft_power_w /
		    (first->prop.power_sfc_kgpj * G) * pow(p.cl, 1.5) / p.cd *
		    sqrt(2.0 * at.density_kgpm3 * x->m->s_ref_m2) *
		    (1.0 / sqrt(m1 * G) - 1.0 / sqrt(m0 * G)) : 0.0;
	return PERF_FOUND;
}

/* The reserve fuel of PERF_RESERVE_* at the cruise point p (its fuel
 * flow e_kgps at the airplane's mass), and the range left with it kept
 * back; missing for a battery, or when the reserve needs all the fuel. */
static enum perf_missing range_with_reserves(struct ctx *x,
    const struct perf_point *p, double v_lo, struct perf_figures *f)
{
	const struct engine_def *first = &x->a->engines[0];
	double m0 = x->mass.mass_kg, m1 = m0 - x->mass.fuel_kg, at_m0, best, v,
	    keep = 0.0;
	struct engine_sum e;

	if (first->prop.kind == PROP_ELECTRIC)
		return PERF_NO_RESERVE_RULE;
	cruise_engines(x, x->c->cruise_altitude_m, p, &e);
	/* The reserve at the flows of the mass m0. */
	if (first->prop.kind == PROP_JET) {
		double h = x->c->field_elevation_m + PERF_RESERVE_HOLD_HEIGHT_M;
		/* The search's best is the least flow, negated. */
		if (!maximise(x, h, 1.05 * v_lo, search_top(x, h, v_lo),
		    least_flow_of, &v, &best) || !isfinite(best))
			return PERF_THRUST_BELOW_DRAG;
		at_m0 = PERF_RESERVE_ALTERNATE_M / p->airspeed_mps * e.fuel_kgps +
		    PERF_RESERVE_HOLD_S * -best;
	} else {
		at_m0 = PERF_RESERVE_PROPELLER_S * e.fuel_kgps;
	}
	/* Flows go as the weight at a constant L/D: at the landing mass,
	 * the reserve aboard, found in two passes from the empty one. */
	for (int pass = 0; pass < 2; pass++)
		keep = (m1 + keep) / m0 * at_m0;
	f->reserve_fuel_kg = keep;
	if (!(keep < x->mass.fuel_kg))
		return PERF_RESERVE_TAKES_ALL;
	if (first->prop.kind == PROP_JET)
		f->range_reserve_m = perf_breguet_jet(p->airspeed_mps,
		    f->cruise_thrust_sfc_kgpns, p->lift_to_drag, m0, m1 + keep);
	else
		f->range_reserve_m = perf_breguet_propeller(
		    f->cruise_propulsive_efficiency, first->prop.power_sfc_kgpj,
		    p->lift_to_drag, m0, m1 + keep);
	return PERF_FOUND;
}

static void rated_power(const struct airplane_def *a, double w_n,
    struct perf_figures *f)
{
	double power = 0.0, thrust = 0.0;

	for (int i = 0; i < a->n_engines; i++) {
		if (a->engines[i].prop.kind == PROP_JET)
			thrust += a->engines[i].prop.rated_thrust_n;
		else
			power += a->engines[i].prop.rated_power_w;
	}
	f->power_to_weight_wpkg = power / f->mass_kg;
	f->thrust_to_weight = thrust / w_n;
}

static enum phys_status wing_figures(const struct ctx *x,
    struct perf_figures *f)
{
	const struct surface_def *w = &x->a->surfaces[x->m->wing];
	const struct aero_surface *ws = &x->m->surfaces[x->m->wing];
	struct atmo_state at;
	enum phys_status st;

	f->wing_area_m2 = ws->g.area_m2;
	f->span_m = ws->g.span_m;
	f->aspect_ratio = ws->g.aspect_ratio;
	f->sweep_qc_rad = ws->g.sweep_qc_rad;
	{
		/* Tip chord over root chord of a side that has panels. */
		int side = w->n_panels[SIDE_RIGHT] > 0 ? SIDE_RIGHT : SIDE_LEFT;
		f->taper = w->panels[side][w->n_panels[side] - 1].tip_chord_m /
		    w->panels[side][0].root_chord_m;
	}
	f->wing_loading_npm2 = f->mass_kg * G / f->wing_area_m2;
	if ((st = atmo_at(x->c->field_elevation_m, x->c->isa_offset_k, &at)) !=
	    PHYS_OK)
		return st;
	f->stall_reynolds = f->stall_speed_mps * ws->g.mac_m /
	    at.kinematic_viscosity_m2ps;
	return aero_stall_onset(x->m, fmax(at.density_kgpm3 *
	    f->stall_speed_mps / at.viscosity_pas, 1.0), 0.0, &f->stall_onset);
}

/* The whole airplane's lift slope at angle of attack alpha and elevator
 * elev of condition c (the elevator held). */
static enum phys_status slope_of(const struct ctx *x, struct aero_condition *c,
    double alpha, double elev, double *slope)
{
	struct aero_result r0, r1;
	enum phys_status st;

	c->alpha_rad = alpha;
	c->elevator_rad = elev;
	if ((st = aero_evaluate(x->m, c, &r0)) != PHYS_OK)
		return st;
	c->alpha_rad = alpha + SLOPE_STEP_RAD;
	if ((st = aero_evaluate(x->m, c, &r1)) != PHYS_OK)
		return st;
	*slope = (r1.cl - r0.cl) / SLOPE_STEP_RAD;
	return PHYS_OK;
}

/* Whether speed v at altitude h is a point to fly at: it trims level, and
 * the lift rises with the angle of attack there. What it cannot be is in
 * *why. The searches' starting guess is left as it was. */
static bool flies_level_at(struct ctx *x, double h, double v,
    enum perf_missing *why)
{
	double alpha = x->last_alpha_rad, elev = x->last_elevator_rad, slope = 0.0;
	struct atmo_state at;
	struct aero_condition c;
	struct perf_point p;
	bool ok = false;

	*why = PERF_NO_LEVEL_FLIGHT;
	if (v > 0.0 && point(x, h, v, &p) == PHYS_OK && p.trimmed &&
	    isfinite(p.lift_to_drag) && p.lift_to_drag > 0.0 &&
	    condition_at(x, h, v, &at, &c) == PHYS_OK &&
	    slope_of(x, &c, x->last_alpha_rad, x->last_elevator_rad, &slope) ==
	    PHYS_OK) {
		ok = slope > 0.0;
		*why = ok ? PERF_FOUND : PERF_NO_LIFT_SLOPE;
	}
	x->last_alpha_rad = alpha;
	x->last_elevator_rad = elev;
	return ok;
}

/* Why the cruise point is not flown: the status st of its point(), or
 * else the failure of its trim. */
static enum perf_missing cruise_missing(const struct ctx *x,
    enum phys_status st)
{
	if (st == PHYS_ERR_MACH)
		return PERF_CRUISE_PAST_MACH;
	if (st != PHYS_OK)
		return PERF_OUTSIDE_MODEL;
	switch (x->last_failure) {
	case TRIM_STALL:
		return PERF_CRUISE_BEYOND_LIFT;
	case TRIM_ELEVATOR:
		return PERF_CRUISE_ELEVATOR;
	case TRIM_OK:
	case TRIM_NO_CONVERGENCE:
		break;
	}
	return PERF_CRUISE_NO_TRIM;
}

/* The drag, lift slope and critical Mach number at the cruise point p,
 * which trimmed; the trim is made again from rest, and from p's own
 * solution if that fails. */
static void cruise_figures(const struct ctx *x, const struct perf_point *p,
    struct perf_figures *f)
{
	struct atmo_state at;
	struct aero_condition c;
	struct trim_result t;
	struct aero_result r;
	double q, cl_req;

	f->missing[PERF_FIG_LIFT_SLOPE] = f->missing[PERF_FIG_CRITICAL_MACH] =
	    f->missing[PERF_FIG_MODES] = PERF_OUTSIDE_MODEL;
	if (condition_at(x, x->c->cruise_altitude_m, p->airspeed_mps, &at, &c) !=
	    PHYS_OK)
		return;
	q = 0.5 * at.density_kgpm3 * p->airspeed_mps * p->airspeed_mps;
	cl_req = x->mass.mass_kg * G / (q * x->m->s_ref_m2);
	if ((trim_solve(x->m, &c, cl_req, &t) != PHYS_OK ||
	    t.failure != TRIM_OK) &&
	    (trim_solve_from(x->m, &c, cl_req, x->last_alpha_rad,
	    x->last_elevator_rad, &t) != PHYS_OK || t.failure != TRIM_OK)) {
		f->missing[PERF_FIG_CRUISE] = f->missing[PERF_FIG_LIFT_SLOPE] =
		    f->missing[PERF_FIG_CRITICAL_MACH] =
		    f->missing[PERF_FIG_MODES] = PERF_CRUISE_NO_TRIM;
		return;
	}
	f->drag = t.aero.cd;
	f->cruise_cl_wing = t.aero.cl_wing;
	{
		struct stab_derivatives sd;
		stab_derivatives_at(x->m, t.alpha_rad, x->mass.cg_m, &sd);
		f->derivatives = sd.d;
		f->cn_beta_bodies = sd.cn_beta_bodies;
		f->cl_beta_bodies = sd.cl_beta_bodies;
		f->cy_beta_bodies = sd.cy_beta_bodies;
	}
	{
		/* The modes, stick fixed, about this trim. */
		struct aero_condition mc = c;
		mc.alpha_rad = t.alpha_rad;
		mc.elevator_rad = t.elevator_rad;
		if (modes_derivatives_at(x->m, x->a, &x->mass, &mc, &at,
		    &f->modes_derivatives) == PHYS_OK &&
		    modes_of(&f->modes_derivatives, &f->modes) == PHYS_OK)
			f->missing[PERF_FIG_MODES] = PERF_FOUND;
		else
			memset(&f->modes, 0, sizeof f->modes);
	}
	{
		struct lattice_terms lt;
		lattice_at_mach(&x->a->lattice, c.mach, &lt);
		f->span_efficiency = lattice_span_efficiency(&lt, t.aero.cl_wing,
		    x->m->surfaces[x->m->wing].g.aspect_ratio);
	}
	c.alpha_rad = t.alpha_rad + SLOPE_STEP_RAD;
	c.elevator_rad = t.elevator_rad;
	if (aero_evaluate(x->m, &c, &r) == PHYS_OK) {
		f->cl_alpha_per_rad = (r.cl - t.aero.cl) / SLOPE_STEP_RAD;
		f->missing[PERF_FIG_LIFT_SLOPE] = PERF_FOUND;
	}
	if (drag_mach_dd(DRAG_KORN_KAPPA_CONVENTIONAL,
	    fmin(fmax(x->m->surfaces[x->m->wing].g.thickness, DRAG_THICKNESS_MIN),
	    DRAG_THICKNESS_MAX), fmin(fabs(t.aero.cl_wing), DRAG_CL_ABS_MAX),
	    x->m->surfaces[x->m->wing].g.sweep_qc_rad, &q) == PHYS_OK &&
	    drag_mach_crit(q, &f->critical_mach) == PHYS_OK)
		f->missing[PERF_FIG_CRITICAL_MACH] = PERF_FOUND;
	else
		f->critical_mach = 0.0;
}

/* What is left of f when the airplane cannot be trimmed: its mass and
 * balance, and every other figure 0 and missing for the reason why. */
static enum phys_status untrimmable(const struct perf_figures *f,
    enum perf_missing why, struct perf_figures *out)
{
	struct perf_figures u;

	memset(&u, 0, sizeof u);
	u.mass_kg = f->mass_kg;
	u.fuel_kg = f->fuel_kg;
	memcpy(u.cg_m, f->cg_m, sizeof u.cg_m);
	u.neutral_point_m = f->neutral_point_m;
	u.stability = f->stability;
	u.static_margin = f->static_margin;
	u.mac_m = f->mac_m;
	u.power_to_weight_wpkg = f->power_to_weight_wpkg;
	u.thrust_to_weight = f->thrust_to_weight;
	u.trimmable = false;
	u.why_untrimmable = why;
	for (int g = 0; g < PERF_FIG_COUNT; g++)
		u.missing[g] = why;
	*out = u;
	return PHYS_OK;
}

/* Why a stall speed search that failed with st failed, or PERF_FOUND when
 * st is an error of another kind (which the caller returns). */
static enum perf_missing stall_missing(enum phys_status st)
{
	return st == PHYS_ERR_RANGE ? PERF_NO_POSITIVE_LIFT :
	    st == PHYS_ERR_MACH ? PERF_STALL_PAST_MACH : PERF_FOUND;
}

bool perf_crosswind(const struct lattice_stability *d, double v_mps,
    double *crosswind_mps, enum perf_crosswind_limit *limit)
{
	/* Per radian of sideslip: C_l_da da + C_l_dr dr = -C_l_beta and
	 * C_n_da da + C_n_dr dr = -C_n_beta (Cramer's rule). */
	double det = d->cl_da * d->cn_dr - d->cl_dr * d->cn_da;
	double da, dr, beta;

	*crosswind_mps = NAN;
	*limit = CROSSWIND_BY_MODEL;
	if (!(fabs(det) > 1e-9) || !(v_mps > 0.0))
		return false;
	da = (-d->cl_beta * d->cn_dr + d->cl_dr * d->cn_beta) / det;
	dr = (-d->cn_beta * d->cl_da + d->cn_da * d->cl_beta) / det;
	beta = PERF_SIDESLIP_LINEAR_RAD;
	if (fabs(dr) > 1e-9 && FLIGHT_RUDDER_MAX_RAD / fabs(dr) < beta) {
		beta = FLIGHT_RUDDER_MAX_RAD / fabs(dr);
		*limit = CROSSWIND_BY_RUDDER;
	}
	if (fabs(da) > 1e-9 && FLIGHT_AILERON_MAX_RAD / fabs(da) < beta) {
		beta = FLIGHT_AILERON_MAX_RAD / fabs(da);
		*limit = CROSSWIND_BY_AILERONS;
	}
	*crosswind_mps = v_mps * sin(beta);
	return true;
}

enum phys_status perf_figures(const struct airplane_def *a,
    const struct clmax_table *table, const struct perf_conditions *c,
    struct perf_figures *out)
{
	struct aero_model model;
	struct ctx x = { .m = &model, .a = a, .c = c };
	struct stab_result sr;
	struct perf_figures f;
	struct perf_point p;
	struct atmo_state at;
	double h = c->cruise_altitude_m, hf = c->field_elevation_m, v_lo, v, dummy;
	enum perf_missing why;
	bool on_gear;
	enum phys_status st;

	memset(&f, 0, sizeof f);
	{
		struct atmo_state check;
		if ((st = atmo_at(h, c->isa_offset_k, &check)) != PHYS_OK ||
		    (st = atmo_at(hf, c->isa_offset_k, &check)) != PHYS_OK)
			return st;
	}
	if ((st = aero_build(a, table, &model)) != PHYS_OK ||
	    (st = mass_properties(a, &x.mass)) != PHYS_OK ||
	    (st = stab_neutral_point(a, 0.2, x.mass.cg_m, &sr)) != PHYS_OK)
		return st;
	f.mass_kg = x.mass.mass_kg;
	f.fuel_kg = x.mass.fuel_kg;
	memcpy(f.cg_m, x.mass.cg_m, sizeof f.cg_m);
	f.neutral_point_m = sr.x_np_m;
	f.stability = sr;
	f.static_margin = sr.static_margin;
	f.mac_m = sr.mac_m;
	rated_power(a, f.mass_kg * G, &f);

	/* Stall speeds at the field: clean with the gear down (the worst a
	 * pilot meets), and with the landing flaps. */
	x.gear_down = true;
	st = stall_speed(&x, hf, &f.stall_speed_mps, &f.cl_max_clean,
	    &f.cl_max_trim_limited);
	if ((why = stall_missing(st)) != PERF_FOUND)
		return untrimmable(&f, why, out);
	if (st != PHYS_OK)
		return st;
	x.flaps = c->landing_flap_setting;
	st = stall_speed(&x, hf, &f.stall_speed_flaps_mps, &f.cl_max_flaps, NULL);
	if ((f.missing[PERF_FIG_STALL_FLAPS] = stall_missing(st)) != PERF_FOUND)
		f.stall_speed_flaps_mps = f.cl_max_flaps = 0.0;
	else if (st != PHYS_OK)
		return st;
	x.flaps = 0.0;
	if ((st = wing_figures(&x, &f)) != PHYS_OK)
		return st;

	/* Climb at the field and the rest in cruise, gear up: a handbook's
	 * climb is flown with it retracted (fixed gear is not affected). It
	 * flies only where it trims level at both. */
	x.gear_down = false;
	if (!maximise(&x, hf, 1.1 * f.stall_speed_mps, search_top(&x, hf,
	    f.stall_speed_mps), climb_of, &f.best_climb_speed_mps,
	    &f.best_climb_mps))
		return untrimmable(&f, PERF_NO_LEVEL_FLIGHT, out);
	if (!flies_level_at(&x, hf, f.best_climb_speed_mps, &why))
		return untrimmable(&f, why, out);
	if (a->n_engines > 0)
		ceilings(&x, hf, f.best_climb_mps, f.stall_speed_mps,
		    f.best_climb_speed_mps, &f);
	else
		f.missing[PERF_FIG_CEILING] =
		    f.missing[PERF_FIG_ABSOLUTE_CEILING] = PERF_NO_ENGINE;
	if (!perf_found(&f, PERF_FIG_CEILING))
		f.service_ceiling_m = 0.0;
	if (!perf_found(&f, PERF_FIG_ABSOLUTE_CEILING))
		f.absolute_ceiling_m = 0.0;
	st = stall_speed(&x, h, &v_lo, &dummy, NULL);
	if ((why = stall_missing(st)) != PERF_FOUND)
		return untrimmable(&f, why, out);
	if (st != PHYS_OK)
		return st;
	if (!maximise(&x, h, 1.05 * v_lo, search_top(&x, h, v_lo), ld_of,
	    &f.best_ld_speed_mps, &f.best_ld))
		return untrimmable(&f, PERF_NO_LEVEL_FLIGHT, out);
	if (!flies_level_at(&x, h, f.best_ld_speed_mps, &why))
		return untrimmable(&f, why, out);
	f.trimmable = true;
	f.missing[PERF_FIG_MAX_SPEED] = a->n_engines > 0 ? max_level_speed(&x, h,
	    f.best_ld_speed_mps, &f.max_speed_mps, &f.max_speed_at_vmo) :
	    PERF_NO_ENGINE;
	if (!perf_found(&f, PERF_FIG_MAX_SPEED))
		f.max_speed_mps = 0.0;

	/* Cruise: the speed asked for, or the best-range one the engines
	 * can hold. */
	v = c->cruise_speed_mps;
	if (!(v > 0.0)) {
		double top = mach_limit_speed(&x, h);
		if (perf_found(&f, PERF_FIG_MAX_SPEED))
			top = fmin(top, f.max_speed_mps);
		v = f.best_ld_speed_mps;
		if (a->n_engines > 0 && a->engines[0].prop.kind == PROP_JET &&
		    !maximise(&x, h, 1.05 * v_lo, top, range_factor_jet, &v,
		    &dummy))
			v = f.best_ld_speed_mps;
	}
	f.cruise_speed_mps = v;
	atmo_at(h, c->isa_offset_k, &at);
	f.cruise_mach = v / at.speed_of_sound_mps;
	f.cruise_reynolds = v * model.surfaces[model.wing].g.mac_m /
	    at.kinematic_viscosity_m2ps;
	if (drag_cf_transitional(f.cruise_reynolds, &f.cruise_wing_cf) != PHYS_OK) {
		f.cruise_wing_cf = 0.0;
		f.missing[PERF_FIG_CRUISE_CF] = PERF_OUTSIDE_MODEL;
	}
	st = point(&x, h, v, &p);
	if (st == PHYS_OK && p.trimmed) {
		f.cruise_cl = p.cl;
		cruise_figures(&x, &p, &f);
		if (perf_found(&f, PERF_FIG_CRUISE))
			f.missing[PERF_FIG_RANGE] = range_at_cruise(&x, &p, &f);
		else
			f.missing[PERF_FIG_RANGE] = f.missing[PERF_FIG_CRUISE];
		f.missing[PERF_FIG_RANGE_RESERVE] = perf_found(&f, PERF_FIG_RANGE) ?
		    range_with_reserves(&x, &p, v_lo, &f) :
		    f.missing[PERF_FIG_RANGE];
	} else {
		why = cruise_missing(&x, st);
		f.missing[PERF_FIG_CRUISE] = f.missing[PERF_FIG_LIFT_SLOPE] =
		    f.missing[PERF_FIG_CRITICAL_MACH] = f.missing[PERF_FIG_RANGE] =
		    f.missing[PERF_FIG_MODES] = f.missing[PERF_FIG_RANGE_RESERVE] =
		    why;
	}
	f.missing[PERF_FIG_ENDURANCE] = a->n_engines > 0 ? endurance_figures(&x,
	    h, v_lo, perf_found(&f, PERF_FIG_MAX_SPEED) ? f.max_speed_mps :
	    search_top(&x, h, v_lo), &f) : PERF_NO_ENGINE;
	if (!perf_found(&f, PERF_FIG_ENDURANCE))
		f.endurance_s = f.endurance_speed_mps = f.min_power_speed_mps = 0.0;
	if (!perf_found(&f, PERF_FIG_RANGE_RESERVE))
		f.range_reserve_m = 0.0;
	if (!perf_found(&f, PERF_FIG_RANGE))
		f.range_m = f.cruise_lift_to_drag =
		    f.cruise_propulsive_efficiency =
		    f.cruise_thrust_sfc_kgpns = f.reserve_fuel_kg = 0.0;
	on_gear = stands_on_its_gear(a);
	if (!perf_found(&f, PERF_FIG_STALL_FLAPS))
		f.missing[PERF_FIG_LANDING] = f.missing[PERF_FIG_STALL_FLAPS];
	else if (!on_gear)
		f.missing[PERF_FIG_LANDING] = PERF_NO_GEAR;
	else if (!perf_landing(a, table, c, PERF_APPROACH_FACTOR *
	    f.stall_speed_flaps_mps, &f.landing)) {
		/* Missing figures are 0; how it ended stays, for the words. */
		f.missing[PERF_FIG_LANDING] = PERF_NO_LANDING;
		f.landing.distance_m = f.landing.roll_m = 0.0;
		f.landing.touchdown_mps = f.landing.sink_mps = 0.0;
	}
	f.crosswind_mps = NAN;
	if (perf_found(&f, PERF_FIG_CRUISE) && perf_found(&f,
	    PERF_FIG_STALL_FLAPS))
		perf_crosswind(&f.derivatives, PERF_APPROACH_FACTOR *
		    f.stall_speed_flaps_mps, &f.crosswind_mps, &f.crosswind_limit);
	/* Without an engine there is no takeoff to fly (a glider would sit
	 * out PERF_TAKEOFF_LIMIT_S on the runway). */
	f.takeoff_ok = a->n_engines > 0 && perf_takeoff(a, table, c,
	    &f.takeoff_roll_m, &f.takeoff_speed_mps, &f.takeoff_distance_m);
	if (!f.takeoff_ok) {
		f.missing[PERF_FIG_TAKEOFF] = a->n_engines == 0 ? PERF_NO_ENGINE :
		    !on_gear ? PERF_NO_GEAR : PERF_NO_LIFTOFF;
		f.takeoff_roll_m = f.takeoff_speed_mps = 0.0;
	}
	f.missing[PERF_FIG_TAKEOFF_DISTANCE] = !f.takeoff_ok ?
	    f.missing[PERF_FIG_TAKEOFF] : f.takeoff_distance_m > 0.0 ?
	    PERF_FOUND : PERF_NO_CLIMB_OUT;
	*out = f;
	return PHYS_OK;
}
