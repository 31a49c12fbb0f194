/*
 * `why FIGURE`: the equation behind a figure of the open design, the same
 * equation with the design's own numbers in it, and what would change it;
 * and `glossary TERM`, the words of the game in a sentence or two each.
 * The numbers come from the same functions the figures do, so the
 * equation adds up to the figure shown.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../model/design.h"
#include "../model/names.h"
#include "../model/polar_file.h"
#include "../model/spoken.h"
#include "../physics/aero.h"
#include "../physics/atmo.h"
#include "../physics/clmax.h"
#include "../physics/flight.h"
#include "../physics/perf.h"
#include "commands.h"
#include "../mission/derivatives.h"
#include "report.h"

#define G ATMO_G0_MPS2

struct derivative_why;
struct why_ctx;

struct why_entry {
	const char *name;
	const char *aliases;   /* other words for it, space-separated */
	const char *what;      /* for the list */
	void (*explain)(struct report *r, const struct why_ctx *x);
	const struct derivative_why *derivative;   /* why_derivative()'s */
};

struct why_ctx {
	const struct design *d;
	struct airplane_def a;
	struct perf_conditions c;
	struct perf_figures f;
	const struct clmax_table *t;
	struct atmo_state field, cruise;
	double weight_n;
	const struct why_entry *entry;   /* the one being explained */
};

static void say(struct report *r, const char *equation, const char *numbers,
    const char *levers)
{
	report_string(r, "equation", "equation", equation);
	if (report_session(r) != NULL &&
	    session_verbosity(report_session(r)) == 2) {
		/* For a listener: the mathematics in words, brackets and all. */
		char words[1024];
		spoken_equation(equation, words, sizeof words);
		if (words[0] != '\0')
			report_string(r, "equation_read", "the equation, read", words);
	}
	report_string(r, "with_numbers", "with this design's numbers (SI)",
	    numbers);
	report_string(r, "to_change_it", "to change it", levers);
}

/* When figure g cannot be found: its value as missing, the equation, why
 * in place of the numbers, and the levers; true. False when it is there. */
static bool say_missing(struct report *r, const struct why_ctx *x,
    enum perf_figure g, const char *key, const char *label,
    const char *equation, const char *levers)
{
	char why[300], numbers[320];

	if (perf_found(&x->f, g))
		return false;
	report_missing(r, key, label, x->f.missing[g]);
	report_missing_text(x->f.missing[g], why, sizeof why);
	snprintf(numbers, sizeof numbers, "cannot be found: %s", why);
	say(r, equation, numbers, levers);
	return true;
}

/* Where C_L,max comes from: the wing's spanload against its sections
 * (the critical section), the stall's spread, and the trim. */
static void why_cl_max(struct report *r, const struct why_ctx *x)
{
	const struct stall_onset *o = &x->f.stall_onset;
	char text[600], re[32];

	report_format(r, o->strip_reynolds, Q_NUMBER, re, sizeof re);
	snprintf(text, sizeof text, "the lattice's spanload first reaches a "
	    "section's limit at the %s (%.0f %% of the half-span), where the "
	    "strip's c_l,max is %.2f (the table's at Reynolds number %s, "
	    "times %.1f for XFOIL's optimism and the cosine of the sweep), at a "
	    "wing C_L of %.3f; as the angle grows the stall spreads and the "
	    "wing's lift peaks at %.3f with %.0f %% of the span stalled",
	    o->where, 100.0 * o->eta, o->strip_cl_max, re,
	    AERO_CLMAX_KNOCKDOWN, o->cl, o->cl_max, 100.0 * o->stalled_share);
	report_string(r, "wing_cl_max", "the wing's C_L,max", text);
	if (x->f.cl_max_trim_limited)
		snprintf(text, sizeof text, "limited by trim: with the elevator at "
		    "its stop the tail cannot hold the nose up past an airplane "
		    "C_L of %.3f, below what the wing could give (%.3f); move the "
		    "centre of mass (now %.2f m, neutral point %.2f m) toward the "
		    "neutral point, or give the tail more area or arm",
		    x->f.cl_max_clean, o->cl_max, x->f.cg_m[0],
		    x->f.neutral_point_m);
	else
		snprintf(text, sizeof text, "the wing's stall, trimmed: the tail's "
		    "own lift to hold the nose takes the airplane's C_L,max to %.3f",
		    x->f.cl_max_clean);
	report_string(r, "cl_max_set_by", "the airplane's C_L,max", text);
}

/* What the landing flaps do to the stall: their deflection, the wing's
 * C_L,max with them and the stall speed; nothing for a wing without. */
static void why_flaps(struct report *r, const struct why_ctx *x)
{
	double delta = lift_flap_deflection_rad(x->a.lattice.flap_kind,
	    x->c.landing_flap_setting);
	struct aero_flaps fl;
	struct aero_model m;
	char text[800];

	if (x->a.lattice.flap_kind == FLAP_NONE ||
	    !(x->c.landing_flap_setting > 0.0) ||
	    !perf_found(&x->f, PERF_FIG_STALL_FLAPS) ||
	    aero_build(&x->a, x->t, &m) != PHYS_OK)
		return;
	fl = aero_flaps_at(&m, x->c.landing_flap_setting);
	report_value(r, "landing_flaps_rad", "landing flaps", delta, Q_ANGLE);
	report_value(r, "stall_speed_flaps_m_s", "stall speed, landing flaps",
	    x->f.stall_speed_flaps_mps, Q_SPEED);
	snprintf(text, sizeof text, "at %.0f degrees a %s flap counts as "
	    "%.1f degrees of an ideal one (%.2f of it, DATCOM's share at that "
	    "deflection), each strip it covers turned by that times its "
	    "thin-airfoil effectiveness; it raises their c_l,max by %.0f %% of "
	    "its increment at the reference deflection (DATCOM's k2 k3); the "
	    "lattice moves lift inboard to them, their sections pitch the nose "
	    "down and the tail trims it: the airplane's C_L,max goes from %.3f "
	    "to %.3f ('plot spanload --flaps landing' draws where it stalls)",
	    delta * 180.0 / M_PI, design_flap_name(x->a.lattice.flap_kind),
	    fl.angle_rad * 180.0 / M_PI, lift_flap_lift_factor(
	    x->a.lattice.flap_kind, delta), 100.0 * fl.clmax_share,
	    x->f.cl_max_clean, x->f.cl_max_flaps);
	report_string(r, "flaps", "with the landing flaps", text);
}

static void why_stall(struct report *r, const struct why_ctx *x)
{
	char n[400];

	snprintf(n, sizeof n, "sqrt(2 x %.0f N / (%.4f kg/m3 x %.2f m2 x %.3f)) "
	    "= %.1f m/s", x->weight_n, x->field.density_kgpm3, x->f.wing_area_m2,
	    x->f.cl_max_clean, x->f.stall_speed_mps);
	report_value(r, "stall_speed_m_s", "stall speed, flaps up",
	    x->f.stall_speed_mps, Q_SPEED);
	say(r, "V_s = sqrt(2 W / (rho S C_L,max)): the speed at which the most "
	    "lift the wing can be trimmed to just holds the weight", n,
	    "a larger wing area S, a higher C_L,max (flaps, a more cambered "
	    "section, less sweep, the centre of mass further aft so the tail "
	    "pushes down less) or less weight W all lower it; a high field or a "
	    "hot day (lower rho) raises the true airspeed");
	why_cl_max(r, x);
	why_flaps(r, x);
}

/* The parts that pull the centre of mass furthest: mass times the
 * distance of their own centroid from it, the three largest. */
static void say_levers(struct report *r, const struct why_ctx *x)
{
	const struct design *d = x->d;
	int best[3] = { -1, -1, -1 };
	double moment[DESIGN_PARTS_MAX], arm_of[DESIGN_PARTS_MAX];
	char text[600] = "";

	for (int i = 0; i < d->n_parts; i++) {
		const struct design_part *p = &d->parts[i];
		double c[3];
		design_part_centroid(d, i, c);
		arm_of[i] = c[0] - x->f.cg_m[0];
		moment[i] = fabs((p->mass_kg + (p->type == PART_TANK ? p->fuel_kg :
		    0.0)) * arm_of[i]);
		for (int k = 0; k < 3; k++)
			if (best[k] < 0 || moment[i] > moment[best[k]]) {
				for (int j = 2; j > k; j--)
					best[j] = best[j - 1];
				best[k] = i;
				break;
			}
	}
	for (int k = 0; k < 3 && best[k] >= 0; k++) {
		const struct design_part *p = &d->parts[best[k]];
		double m = p->mass_kg + (p->type == PART_TANK ? p->fuel_kg : 0.0);
		double arm = arm_of[best[k]];
		snprintf(text + strlen(text), sizeof text - strlen(text),
		    "%s%s, %.0f kg %.2f m %s", k ? "; " : "", p->id, m, fabs(arm),
		    arm < 0.0 ? "ahead of it" : "behind it");
	}
	report_string(r, "heaviest_levers", "the parts that place the centre of "
	    "mass most", text);
}

static void why_margin(struct report *r, const struct why_ctx *x)
{
	char n[400];

	snprintf(n, sizeof n, "(%.3f m - %.3f m) / %.3f m = %.1f %% of the MAC",
	    x->f.neutral_point_m, x->f.cg_m[0], x->f.mac_m,
	    100.0 * x->f.static_margin);
	report_value(r, "static_margin", "static margin", x->f.static_margin,
	    Q_MARGIN);
	say(r, "SM = (x_np - x_cg) / MAC: how far the centre of mass is ahead "
	    "of the neutral point, the point the whole airplane's lift changes "
	    "act at. Positive is stable: a gust that raises the nose makes a "
	    "moment that lowers it", n,
	    "moving heavy parts forward (engine, batteries, payload) or the wing "
	    "aft raises it; a bigger tail or a longer tail arm moves the neutral "
	    "point aft and raises it too. Below 0 the airplane diverges in pitch; "
	    "above about 30 % it is so nose-heavy it is hard to flare");
	say_levers(r, x);
}

static void why_ld(struct report *r, const struct why_ctx *x)
{
	double ar = x->f.aspect_ratio, e = x->f.drag.oswald;
	double cd0 = x->f.drag.parasite, est;
	char n[600];

	if (say_missing(r, x, PERF_FIG_BEST_LD, "best_ld",
	    "best lift-to-drag ratio", "(L/D)max = 1/2 sqrt(pi AR e / C_D0)",
	    "a speed at which it trims level") ||
	    say_missing(r, x, PERF_FIG_CRUISE, "best_ld",
	    "best lift-to-drag ratio", "(L/D)max = 1/2 sqrt(pi AR e / C_D0): "
	    "C_D0 and e come from the cruise point", "a cruise speed at which "
	    "it trims level"))
		return;
	est = 0.5 * sqrt(M_PI * ar * e / cd0);
	snprintf(n, sizeof n, "1/2 x sqrt(pi x %.2f x %.3f / %.4f) = %.1f; the "
	    "trimmed search over speeds gives %.1f at %.1f m/s%s", ar, e, cd0,
	    est, x->f.best_ld, x->f.best_ld_speed_mps, x->f.drag.profile_lift !=
	    0.0 ? ", counting also the wing's profile drag of lift, which its "
	    "sections' polars hold and this e leaves out ('why profile_drag'), "
	    "and the trim" : ", counting also the trim");
	report_value(r, "best_ld", "best lift-to-drag ratio", x->f.best_ld,
	    Q_RATIO);
	say(r, "(L/D)max = 1/2 sqrt(pi AR e / C_D0), at the speed where induced "
	    "drag equals the zero-lift drag", n,
	    "a longer, slimmer wing (higher aspect ratio AR), a cleaner airplane "
	    "(lower C_D0: less wetted area, faired or retracted gear, no "
	    "struts) and a better span loading (Oswald's e) all raise it");
}

static void why_span_efficiency(struct report *r, const struct why_ctx *x)
{
	double cl = x->f.cruise_cl_wing, ar = x->f.aspect_ratio;
	double e = x->f.span_efficiency;
	char n[400];

	if (say_missing(r, x, PERF_FIG_CRUISE, "span_efficiency",
	    "span efficiency of the wing", "e_span = C_L^2 / (pi AR C_Di), the "
	    "wing's own induced drag at its cruise lift", "a cruise speed at "
	    "which it trims level"))
		return;
	snprintf(n, sizeof n, "%.3f^2 / (pi x %.2f x %.5f) = %.3f at the "
	    "cruise; with the fuselage and the parasite drag's growth with lift "
	    "the Oswald factor is %.3f", cl, ar, e > 0.0 ? cl * cl / (M_PI * ar *
	    e) : 0.0, e, x->f.drag.oswald);
	report_value(r, "span_efficiency", "span efficiency of the wing", e,
	    Q_COEFF);
	say(r, "e_span = C_L^2 / (pi AR C_Di), C_Di the wing's induced drag from "
	    "the vortex lattice's Trefftz plane: 1 for the elliptic spanload, "
	    "the least drag for its lift and span", n,
	    "a taper near 0.4 comes closest to the ellipse; a rectangle or a "
	    "pointed wing falls short; washout costs span efficiency at the "
	    "cruise (it unloads the tips) but keeps the tips flying in the "
	    "stall; a kink or a gap in the span costs too");
}

static void why_downwash(struct report *r, const struct why_ctx *x)
{
	double g = x->f.stability.downwash_gradient;
	char n[300];

	report_value(r, "downwash_gradient", "downwash gradient at the tail", g,
	    Q_COEFF);
	if (!(g > 0.0)) {
		say(r, "d eps/d alpha: the wing's mean downwash over the tail per "
		    "radian of angle", "it has no tail behind the wing",
		    "a horizontal tail behind the wing meets its downwash");
		return;
	}
	snprintf(n, sizeof n, "d eps/d alpha = %.3f: of each degree more the "
	    "wing meets, the tail meets %.2f of a degree, so its share of the "
	    "stability is (1 - %.3f) of what it would be in clean air", g,
	    1.0 - g, g);
	say(r, "d eps/d alpha: the mean downwash the wing's vortices make over "
	    "the tail, per radian of the wing's angle (the vortex lattice's)", n,
	    "a longer tail arm, or a tail well above or below the wing's wake "
	    "(a T-tail), meets less of it; a wing of higher aspect ratio makes "
	    "less for the same lift slope");
}

/* A stability derivative's value, or why it is missing (false): they are
 * found at the cruise trim. */
static bool derivative_found(struct report *r, const struct why_ctx *x,
    const char *key, const char *label, const char *what, double v)
{
	if (say_missing(r, x, PERF_FIG_CRUISE, key, label, what,
	    "a cruise speed at which it trims level"))
		return false;
	report_value(r, key, label, v, Q_DERIV);
	return true;
}

static void why_weathercock(struct report *r, const struct why_ctx *x)
{
	const struct lattice_stability *d = &x->f.derivatives;
	char n[300];

	if (!derivative_found(r, x, "yaw_moment_beta_per_rad", "C_n_beta, yaw "
	    "with sideslip", "C_n_beta, the yaw moment per radian of sideslip",
	    d->cn_beta))
		return;
	snprintf(n, sizeof n, "C_n_beta = %.4f per radian: the surfaces (the "
	    "fin most) %.4f, the bodies' (Munk's moment) %.4f", d->cn_beta,
	    d->cn_beta - x->f.cn_beta_bodies, x->f.cn_beta_bodies);
	say(r, "C_n_beta: the yaw moment per radian of sideslip, about the "
	    "centre of mass. Above 0 the nose turns into the wind (a weathercock); "
	    "below 0 a sideslip grows", n,
	    "a bigger fin, further aft, raises it; a long fuselage ahead of the "
	    "centre of mass lowers it (it turns its nose away from the wind)");
}

static void why_dihedral_effect(struct report *r, const struct why_ctx *x)
{
	const struct lattice_stability *d = &x->f.derivatives;
	char n[300];

	if (!derivative_found(r, x, "roll_moment_beta_per_rad", "C_l_beta, roll "
	    "with sideslip", "C_l_beta, the roll moment per radian of sideslip",
	    d->cl_beta))
		return;
	snprintf(n, sizeof n, "C_l_beta = %.4f per radian (the surfaces %.4f, "
	    "the wing's height on the body %.4f): a sideslip of 5 degrees makes "
	    "a roll moment of C_l %.4f, which the roll damping (C_l_p %.4f) "
	    "balances at a roll rate of p b/2V %.4f", d->cl_beta,
	    d->cl_beta - x->f.cl_beta_bodies, x->f.cl_beta_bodies,
	    d->cl_beta * 5.0 * M_PI / 180.0, d->cl_p, d->cl_p != 0.0 ?
	    d->cl_beta * 5.0 * M_PI / 180.0 / -d->cl_p : 0.0);
	say(r, "C_l_beta: the roll moment per radian of sideslip (the dihedral "
	    "effect). Below 0 the wing the slip comes from rises: the airplane "
	    "rolls away from the slip and its wings level", n,
	    "more dihedral and sweep back make it more negative, and so do a "
	    "fin high above the roll axis and a wing high on the fuselage (the "
	    "air flowing round the body in the slip lifts the windward root of "
	    "a high wing); anhedral, sweep forward and a low wing less");
}

static void why_roll_damping(struct report *r, const struct why_ctx *x)
{
	const struct lattice_stability *d = &x->f.derivatives;
	char n[300];

	if (!derivative_found(r, x, "roll_damping_per_rad", "C_l_p, roll "
	    "damping", "C_l_p, the roll moment per unit of p b/2V", d->cl_p))
		return;
	snprintf(n, sizeof n, "C_l_p = %.4f: rolling so the tips move at 5 %% "
	    "of the airspeed (p b/2V 0.05) meets a moment of C_l %.4f against "
	    "it", d->cl_p, 0.05 * d->cl_p);
	say(r, "C_l_p: the roll moment per unit of p b/2V. A rolling wing's "
	    "descending side meets more angle and its rising side less, so the "
	    "roll is resisted (below 0)", n,
	    "span and area far out damp most: a long wing, little taper; a "
	    "stalled wing tip loses it, which is how a spin begins");
}

static void why_adverse_yaw(struct report *r, const struct why_ctx *x)
{
	const struct lattice_stability *d = &x->f.derivatives;
	char n[400];

	if (!derivative_found(r, x, "aileron_adverse_yaw_per_rad", "C_n_da, "
	    "yaw per radian of aileron", "C_n_da, the yaw moment per radian of "
	    "aileron", d->cn_da))
		return;
	snprintf(n, sizeof n, "C_n_da = %.4f and C_l_da = %.4f per radian: "
	    "10 degrees of aileron to roll right make a roll moment of C_l "
	    "%.4f and a yaw moment of C_n %.4f (%s); the rudder (C_n_dr %.4f) "
	    "holds it with %.1f degrees", d->cn_da, d->cl_da,
	    d->cl_da * 10.0 * M_PI / 180.0, d->cn_da * 10.0 * M_PI / 180.0,
	    d->cn_da < 0.0 ? "the nose to the left, away from the turn" :
	    "the nose into the turn", d->cn_dr, d->cn_dr != 0.0 ?
	    -d->cn_da * 10.0 / d->cn_dr : 0.0);
	say(r, "C_n_da: the yaw moment per radian of aileron. The wing whose "
	    "aileron goes down lifts more, so it makes more induced drag and is "
	    "held back: the nose swings away from the roll (adverse yaw, below "
	    "0), and the rudder must follow the ailerons", n,
	    "it grows with the lift coefficient, so it is worst slow; ailerons "
	    "further out roll more per yaw; a bigger fin or rudder holds it "
	    "(differential and Frise ailerons, which add drag to the rising "
	    "aileron, are not in the game)");
}

/* A stability derivative explained by its mechanism, with what a usual
 * input makes of it on this design; key names its row (derivatives.h),
 * whose label and value it shows. */
struct derivative_why {
	const char *key, *symbol;
	const char *per;        /* what it is per */
	const char *input;      /* an example of that input */
	double amount;          /* the example's size, in the derivative's
	                         * unit */
	const char *effect;     /* what it makes */
	const char *mechanism, *levers;
};

static void why_derivative(struct report *r, const struct why_ctx *x)
{
	const struct derivative_why *w = x->entry->derivative;
	const struct derivative_row *row = derivative_row_of(w->key);
	double v = derivative_value(row, &x->f);
	char what[200], n[400];

	snprintf(what, sizeof what, "%s, per %s", w->symbol, w->per);
	if (!derivative_found(r, x, row->key, row->label, what, v))
		return;
	snprintf(n, sizeof n, "%s = %.4f per %s: %s makes %s = %.4f",
	    w->symbol, v, w->per, w->input, w->effect, v * w->amount);
	say(r, w->mechanism, n, w->levers);
}

#define DEG_AMOUNT(d) ((d) * M_PI / 180.0)
#define SLIP "radian of sideslip", "a sideslip of 5 degrees (the wind from " \
	"the right)", DEG_AMOUNT(5.0)
#define ROLLING "unit of p b/2V", "rolling right wing down at p b/2V 0.05 " \
	"(the tips moving at 5 % of the airspeed)", 0.05
#define YAWING "unit of r b/2V", "yawing nose right at r b/2V 0.05 (the " \
	"tips moving at 5 % of the airspeed)", 0.05
#define PITCHING "unit of q c/2V", "pitching nose up at q c/2V 0.01", 0.01
#define ALPHADOT "unit of alphadot c/2V", "the angle of attack growing at " \
	"alphadot c/2V 0.01", 0.01
#define AILERON "radian of aileron", "10 degrees of aileron to roll right", \
	DEG_AMOUNT(10.0)
#define RUDDER "radian of rudder", "10 degrees of rudder to yaw the nose " \
	"right", DEG_AMOUNT(10.0)
#define ELEVATOR "radian of elevator", "5 degrees of elevator (trailing " \
	"edge down)", DEG_AMOUNT(5.0)

static const struct derivative_why derivative_whys[] = {
	{ "side_force_beta_per_rad", "C_Y_beta", SLIP, "a side force of C_Y",
	  "C_Y_beta: the side force per radian of sideslip. The fin, a wing "
	  "with dihedral and the fuselage meet the slipping air at an angle "
	  "and push back against it (below 0); 'figures stability' gives the "
	  "bodies' share (DATCOM's -2 K_i S_0 / S)",
	  "a bigger fin, or one on the fuselage (the body closes its root); a "
	  "deeper fuselage aft, or a high or low wing on it (the wing's "
	  "interference raises the body's part)" },
	{ "yaw_moment_roll_rate_per_rad", "C_n_p", ROLLING,
	  "a yaw moment of C_n",
	  "C_n_p: the yaw moment per unit of p b/2V. A rolling wing's "
	  "descending side meets the air at more angle, so its lift tilts "
	  "forward and the rising side's back, and the fin meets a sidewash: "
	  "the nose swings away from the roll when this is below 0",
	  "it grows with the lift coefficient, so it is worst slow; a fin high "
	  "above the roll axis pulls it the other way" },
	{ "side_force_roll_rate_per_rad", "C_Y_p", ROLLING,
	  "a side force of C_Y",
	  "C_Y_p: the side force per unit of p b/2V. Rolling, a fin above the "
	  "roll axis swings sideways through the air and meets it at an angle",
	  "a taller fin, higher above the centre of mass, makes more of it" },
	{ "yaw_damping_per_rad", "C_n_r",
	  YAWING, "a yaw moment of C_n",
	  "C_n_r: the yaw moment per unit of r b/2V. Yawing, the fin swings "
	  "sideways and meets the air at an angle that resists the turn, and "
	  "the outer wing, moving faster, drags more: the yaw is damped "
	  "(below 0), which calms the dutch roll",
	  "a bigger fin, further aft, damps most (its share grows with the "
	  "square of its arm)" },
	{ "roll_moment_yaw_rate_per_rad", "C_l_r", YAWING,
	  "a roll moment of C_l",
	  "C_l_r: the roll moment per unit of r b/2V. Yawing, the outer wing "
	  "moves faster and lifts more, so the airplane rolls into the yaw "
	  "(above 0): what tightens a spiral",
	  "it grows with the lift coefficient; more dihedral effect (C_l_beta) "
	  "works against the spiral it drives" },
	{ "side_force_yaw_rate_per_rad", "C_Y_r", YAWING, "a side force of C_Y",
	  "C_Y_r: the side force per unit of r b/2V. Yawing, the fin behind "
	  "the centre of mass swings sideways and meets the air at an angle",
	  "a bigger fin, further aft" },
	{ "pitch_damping_per_rad", "C_m_q",
	  PITCHING, "a pitch moment of C_m",
	  "C_m_q: the pitch moment per unit of q c/2V. Pitching, the tail "
	  "moves up or down through the air and meets it at an angle that "
	  "resists the motion (below 0), which damps the short-period "
	  "oscillation",
	  "a bigger tail, further aft: its share grows with the square of its "
	  "arm" },
	{ "lift_pitch_rate_per_rad", "C_L_q", PITCHING, "a lift of C_L",
	  "C_L_q: the lift per unit of q c/2V. Pitching nose up, the tail "
	  "behind the centre of mass moves down and lifts more",
	  "a bigger tail, further aft" },
	{ "aileron_roll_per_rad", "C_l_da", AILERON, "a roll moment of C_l",
	  "C_l_da: the roll moment per radian of aileron. One aileron goes "
	  "down and the other up, which changes each wing's lift near its "
	  "tip, where the arm is longest",
	  "ailerons further out, or of more chord, roll more (the game places "
	  "them on the outer panel, outboard of the flap)" },
	{ "rudder_yaw_per_rad", "C_n_dr", RUDDER, "a yaw moment of C_n",
	  "C_n_dr: the yaw moment per radian of rudder. The rudder bends the "
	  "fin's section, which changes the fin's side force behind the centre "
	  "of mass",
	  "a bigger fin, further aft (the game gives it a rudder of 30 % of "
	  "its chord)" },
	{ "rudder_side_force_per_rad", "C_Y_dr", RUDDER, "a side force of C_Y",
	  "C_Y_dr: the side force per radian of rudder: the fin's change of "
	  "side force that yaws the airplane",
	  "a bigger fin" },
	{ "rudder_roll_per_rad", "C_l_dr", RUDDER, "a roll moment of C_l",
	  "C_l_dr: the roll moment per radian of rudder: the fin's side force "
	  "acts above or below the roll axis",
	  "a fin whose force acts at the height of the centre of mass rolls "
	  "least" },
	{ "lift_alphadot_per_rad", "C_L_alphadot", ALPHADOT, "a lift of C_L",
	  "C_L_alphadot: the lift per unit of alphadot c/2V. The downwash the "
	  "tail meets left the wing a moment earlier, so while the angle of "
	  "attack grows the tail sees less downwash than it will, and lifts "
	  "more",
	  "a tail further aft, or more downwash (a longer wing span closer to "
	  "the tail)" },
	{ "pitch_moment_alphadot_per_rad", "C_m_alphadot", ALPHADOT,
	  "a pitch moment of C_m",
	  "C_m_alphadot: the pitch moment per unit of alphadot c/2V: the "
	  "tail's extra lift while the downwash lags, behind the centre of "
	  "mass, so nose down (below 0); it adds to the pitch damping",
	  "a tail further aft" },
	{ "elevator_lift_per_rad", "C_L_de", ELEVATOR, "a lift of C_L",
	  "C_L_de: the lift per radian of elevator: the elevator bends the "
	  "tail's section, as a flap does (its effectiveness 0.45)",
	  "a bigger tail" },
	{ "elevator_pitch_per_rad", "C_m_de", ELEVATOR, "a pitch moment of C_m",
	  "C_m_de: the pitch moment per radian of elevator: the tail's change "
	  "of lift times its arm behind the centre of mass (below 0: trailing "
	  "edge down pitches the nose down)",
	  "a bigger tail, further aft: more control power, so the trim "
	  "reaches further" },
};

/* The range with reserves: the same Breguet down to a landing with the
 * reserve still aboard. */
static void why_reserves(struct report *r, const struct why_ctx *x,
    const struct prop_engine_def *e, double m0, double m1)
{
	char n[300], rule[300];

	if (e->kind == PROP_ELECTRIC || !perf_found(&x->f, PERF_FIG_RANGE_RESERVE))
		return;
	report_value(r, "range_reserve_m", "range with reserves",
	    x->f.range_reserve_m, Q_DISTANCE);
	report_value(r, "reserve_fuel_kg", "reserve fuel", x->f.reserve_fuel_kg,
	    Q_MASS);
	if (e->kind == PROP_JET)
		snprintf(rule, sizeof rule, "NBAA's IFR reserves, which business "
		    "jets' published ranges keep: %.0f nm to an alternate at the "
		    "cruise, then %.0f minutes holding at %.0f ft above the field at "
		    "the least fuel flow", PERF_RESERVE_ALTERNATE_M / 1852.0,
		    PERF_RESERVE_HOLD_S / 60.0, PERF_RESERVE_HOLD_HEIGHT_M / 0.3048);
	else
		snprintf(rule, sizeof rule, "%.0f minutes at the cruise (FAR "
		    "91.167's for IFR; the Cessna 172S handbook's ranges keep 45 "
		    "minutes too)", PERF_RESERVE_PROPELLER_S / 60.0);
	snprintf(n, sizeof n, "the same, ln(%.1f / (%.1f + %.1f)): %.0f km",
	    m0, m1, x->f.reserve_fuel_kg, x->f.range_reserve_m / 1000.0);
	say(r, rule, n, "a published range keeps a reserve: compare with it, "
	    "not with the range to dry tanks");
}

static void why_range(struct report *r, const struct why_ctx *x)
{
	const struct prop_engine_def *e = x->a.n_engines > 0 ?
	    &x->a.engines[0].prop : NULL;
	double m0 = x->f.mass_kg, m1 = m0 - x->f.fuel_kg;
	char n[500];

	if (e == NULL) {
		report_missing(r, "range_m", "range", PERF_NO_ENGINE);
		say(r, "no engine: a glider's range is its height times its glide "
		    "ratio", "none", "more height, or a better L/D");
		return;
	}
	if (say_missing(r, x, PERF_FIG_RANGE, "range_m", "range", "R = eta / "
	    "(c g) (L/D) ln(m0 / m1) for fuel, R = E eta (L/D) / (m g) for a "
	    "battery: Breguet's range at the cruise speed", "more thrust at the "
	    "cruise speed (or a slower cruise) so it can hold it level, then "
	    "more fuel or energy and a better L/D"))
		return;
	report_value(r, "range_m", "range", x->f.range_m, Q_DISTANCE);
	if (x->f.electric) {
		double energy = 0.0;
		for (int i = 0; i < x->a.n_batteries; i++)
			energy += x->a.batteries[i].energy_wh * PROP_J_PER_WH *
			    x->a.batteries[i].usable_fraction;
		snprintf(n, sizeof n, "%.3g J x %.3f x %.2f / (%.1f kg x %.2f m/s2) "
		    "= %.1f km", energy, x->f.cruise_propulsive_efficiency,
		    x->f.cruise_lift_to_drag, m0, G, x->f.range_m / 1000.0);
		say(r, "R = E eta (L/D) / (m g): the usable battery energy E, the "
		    "share of it that becomes thrust power eta (motor and propeller), "
		    "the lift-to-drag ratio at cruise and the weight", n,
		    "more battery energy per kilogram, a better L/D at the cruise "
		    "speed, a more efficient propeller, or less weight");
	} else if (e->kind == PROP_JET) {
		snprintf(n, sizeof n, "%.1f m/s / (%.3g kg/(N s) x %.2f) x %.2f x "
		    "ln(%.1f / %.1f) = %.0f km", x->f.cruise_speed_mps,
		    x->f.cruise_thrust_sfc_kgpns, G, x->f.cruise_lift_to_drag, m0,
		    m1, x->f.range_m / 1000.0);
		say(r, "R = V / (c g) (L/D) ln(m0 / m1), Breguet's for a jet: the "
		    "speed, the fuel burnt per newton of thrust and second c at "
		    "the cruise's Mach number and air (more than at rest), L/D, "
		    "and the masses full and empty of fuel", n,
		    "more fuel (a higher m0 / m1), a better L/D, flying faster and "
		    "higher where the engine burns less per thrust");
	} else {
		snprintf(n, sizeof n, "%.3f / (%.3g kg/J x %.2f) x %.2f x ln(%.1f / "
		    "%.1f) = %.0f km", x->f.cruise_propulsive_efficiency,
		    e->power_sfc_kgpj, G, x->f.cruise_lift_to_drag, m0, m1,
		    x->f.range_m / 1000.0);
		say(r, "R = eta / (c g) (L/D) ln(m0 / m1), Breguet's for a propeller: "
		    "the propeller's efficiency (net of its slipstream's drag on the "
		    "airframe), the fuel burnt per joule of shaft work c, L/D at "
		    "cruise, and the masses full and empty of fuel", n,
		    "more fuel, a better L/D at the cruise speed (cruising near the "
		    "best-L/D speed), a propeller made for that speed, an engine "
		    "that burns less");
	}
	why_reserves(r, x, e, m0, m1);
}

static void why_climb(struct report *r, const struct why_ctx *x)
{
	struct aero_model m;
	struct perf_conditions c = x->c;
	struct perf_point p;
	char n[400];

	if (say_missing(r, x, PERF_FIG_CLIMB, "max_climb_rate_m_s",
	    "best rate of climb", "RC = (P_available - P_required) / W", "a "
	    "speed at which it trims level"))
		return;
	report_value(r, "max_climb_rate_m_s", "best rate of climb",
	    x->f.best_climb_mps, Q_CLIMB);
	c.cruise_altitude_m = c.field_elevation_m;
	if (aero_build(&x->a, x->t, &m) != PHYS_OK ||
	    perf_point_at(&m, &x->a, &c, c.field_elevation_m,
	    x->f.best_climb_speed_mps, &p) != PHYS_OK || !p.trimmed)
		return;
	snprintf(n, sizeof n, "(%.0f W - %.0f W) / %.0f N = %.2f m/s, at %.1f "
	    "m/s", p.power_available_w, p.power_required_w, x->weight_n,
	    p.climb_mps, x->f.best_climb_speed_mps);
	say(r, "RC = (P_available - P_required) / W: the power to spare over "
	    "what level flight takes, lifting the weight; P_available is the "
	    "thrust's power, a propeller's less its slipstream's drag on the "
	    "airframe behind it", n,
	    "more power (or thrust) at the climb speed, less drag (the "
	    "zero-lift drag at speed, induced drag at low speed), or less "
	    "weight; a high, hot field takes power from a piston engine");
}

static void why_endurance(struct report *r, const struct why_ctx *x)
{
	char n[400];

	if (say_missing(r, x, PERF_FIG_ENDURANCE, "endurance_s", "endurance",
	    "the fuel (or battery) over its flow, at the speed where the flow "
	    "is least",
	    "an engine that holds level flight at some speed"))
		return;
	report_value(r, "endurance_s", "endurance", x->f.endurance_s,
	    Q_DURATION);
	report_value(r, "endurance_speed_m_s", "endurance speed",
	    x->f.endurance_speed_mps, Q_SPEED);
	report_value(r, "min_power_speed_m_s", "least-power speed",
	    x->f.min_power_speed_mps, Q_SPEED);
	snprintf(n, sizeof n, "least flow at %.1f m/s; the least power D V at "
	    "%.1f m/s; the range's cruise at %.1f m/s", x->f.endurance_speed_mps,
	    x->f.min_power_speed_mps, x->f.cruise_speed_mps);
	say(r, "E = fuel (or battery energy) / its flow, flown where the flow is "
	    "least: a propeller's near the least power required (slow, at a "
	    "high C_L, C_L^1.5 / C_D at its best), a jet's near the best L/D "
	    "(the thrust it burns for)", n,
	    "more fuel or energy, less drag at a high C_L (a longer wing), "
	    "less weight, an engine that burns less");
}

/* One of the ceilings, its value or why it is missing. */
static void ceiling_value(struct report *r, const struct why_ctx *x,
    enum perf_figure g, const char *key, const char *label, double value)
{
	if (perf_found(&x->f, g))
		report_value(r, key, label, value, Q_ALTITUDE);
	else
		report_missing(r, key, label, x->f.missing[g]);
}

/* "at h m", or why the ceiling is missing, for the numbers' line. */
static void ceiling_where(const struct why_ctx *x, enum perf_figure g,
    double h, char *buf, size_t size)
{
	char why[300];

	if (perf_found(&x->f, g)) {
		snprintf(buf, size, "at %.0f m", h);
		return;
	}
	report_missing_text(x->f.missing[g], why, sizeof why);
	snprintf(buf, size, "not reached (%s)", why);
}

/* What raises a ceiling, by the first engine's kind. */
static const char *ceiling_levers(const struct why_ctx *x)
{
	enum prop_kind k = x->a.n_engines > 0 ? x->a.engines[0].prop.kind :
	    PROP_PISTON;

	if (k == PROP_ELECTRIC)
		return "a motor keeps its power as the air thins, but the wing must "
		    "fly faster there and the propeller turns the power into less "
		    "thrust: a larger propeller, more power, a larger wing that "
		    "flies slower, less weight";
	if (k == PROP_JET)
		return "more thrust that keeps up with height (a turbojet's or a "
		    "low-bypass fan's falls slower than a high-bypass fan's), a "
		    "larger wing that flies slower, less weight";
	return "more power that keeps up with height (a turbocharger, a "
	    "turbine), a larger wing that flies slower, less weight";
}

static void why_ceiling(struct report *r, const struct why_ctx *x)
{
	char n[800], service[340], absolute[340];

	if (!perf_found(&x->f, PERF_FIG_ABSOLUTE_CEILING) &&
	    say_missing(r, x, PERF_FIG_CEILING, "service_ceiling_m",
	    "service ceiling", "where the best climb falls to 100 ft/min",
	    "an engine, and power to spare at the field"))
		return;
	ceiling_value(r, x, PERF_FIG_CEILING, "service_ceiling_m",
	    "service ceiling", x->f.service_ceiling_m);
	ceiling_value(r, x, PERF_FIG_ABSOLUTE_CEILING, "absolute_ceiling_m",
	    "absolute ceiling", x->f.absolute_ceiling_m);
	ceiling_where(x, PERF_FIG_CEILING, x->f.service_ceiling_m, service,
	    sizeof service);
	ceiling_where(x, PERF_FIG_ABSOLUTE_CEILING, x->f.absolute_ceiling_m,
	    absolute, sizeof absolute);
	snprintf(n, sizeof n, "%.2f m/s at the field (%.0f m), %.3f m/s %s, "
	    "0 %s", x->f.best_climb_mps, x->c.field_elevation_m,
	    PERF_SERVICE_CLIMB_MPS, service, absolute);
	say(r, "RC(h) = (P_available(h) - P_required(h)) / W = 0.508 m/s "
	    "(100 ft/min): the best climb at each height, where the power "
	    "available falls as the air thins and the power level flight "
	    "takes rises as the true airspeed does", n,
	    ceiling_levers(x));
}

static void why_takeoff(struct report *r, const struct why_ctx *x)
{
	double v = x->f.takeoff_speed_mps, s = x->f.takeoff_roll_m;
	char n[500], air[80];

	if (say_missing(r, x, PERF_FIG_TAKEOFF, "takeoff_ground_roll_m",
	    "takeoff ground roll", "flown by the simulator: full throttle from "
	    "rest", "more thrust at low speed, less weight, a lower stall speed "
	    "(more wing, flaps)"))
		return;
	report_value(r, "takeoff_ground_roll_m", "takeoff ground roll", s,
	    Q_GROUND);
	if (perf_found(&x->f, PERF_FIG_TAKEOFF_DISTANCE)) {
		report_value(r, "takeoff_distance_m", "takeoff to 15 m (50 ft)",
		    x->f.takeoff_distance_m, Q_GROUND);
		snprintf(air, sizeof air, "; then %.0f m in the air to 15 m",
		    x->f.takeoff_distance_m - s);
	} else {
		report_missing(r, "takeoff_distance_m", "takeoff to 15 m (50 ft)",
		    x->f.missing[PERF_FIG_TAKEOFF_DISTANCE]);
		air[0] = '\0';
	}
	snprintf(n, sizeof n, "%.1f m/s squared / (2 x %.0f m) = a mean "
	    "acceleration of %.2f m/s2 over the roll%s", v, s,
	    v * v / (2.0 * s), air);
	say(r, "s = V_LO^2 / (2 a): the roll is the lift-off speed squared over "
	    "twice the mean acceleration, a = (T - D - mu (W - L)) / m; the "
	    "simulator flies it step by step on the gear's springs, rotating at "
	    "1.05 times the stall speed and lifting off when the wing lifts the "
	    "weight, then climbs out at the lift-off's attitude to 15 m (50 ft), the "
	    "handbooks' obstacle", n,
	    "a lower lift-off speed (more wing area, takeoff flaps, less weight) "
	    "counts twice, as it is squared; more static thrust (a bigger "
	    "propeller, more power) raises the acceleration; a high, hot field "
	    "lengthens it; flaps lower the lift-off speed but add drag, which "
	    "slows the roll's acceleration and the climb to the obstacle");
}

static void why_landing(struct report *r, const struct why_ctx *x)
{
	const struct perf_landing *l = &x->f.landing;
	double air = l->distance_m - l->roll_m;
	char n[500], eq[600];
	const char *levers = "a lower stall speed (more wing, more flap) "
	    "counts twice, as the speeds are squared; more drag in the approach "
	    "(flaps, gear) steepens the glide and shortens the float; less "
	    "weight";

	bool flaps = x->a.lattice.flap_kind != FLAP_NONE &&
	    x->c.landing_flap_setting > 0.0;

	snprintf(eq, sizeof eq, "flown by the simulator's landing autopilot: "
	    "from 15 m (50 ft) on the power-off glide at 1.3 times the stall "
	    "speed%s, the flare, then on the wheels %sthe brakes: the air part "
	    "is the glide, steeper as the "
	    "drag over the weight D/W grows, and the float while the flare "
	    "bleeds the speed; the ground roll is V_TD^2 / (2 a), a = mu g "
	    "(1 - L/W) + D/m with mu %.2f on the braked main wheels' share of "
	    "the weight", flaps ? " with the landing flaps" : "",
	    flaps ? "the flaps up and " : "", FLIGHT_BRAKING_FRICTION);
	if (say_missing(r, x, PERF_FIG_LANDING, "landing_distance_m",
	    "landing from 15 m (50 ft)", eq, levers))
		return;
	report_value(r, "landing_distance_m", "landing from 15 m (50 ft)",
	    l->distance_m, Q_GROUND);
	report_value(r, "landing_ground_roll_m", "landing ground roll",
	    l->roll_m, Q_GROUND);
	snprintf(n, sizeof n, "approach at %.1f m/s (1.3 x %.1f m/s), %.0f m in "
	    "the air to the touchdown at %.1f m/s sinking %.2f m/s, then %.1f "
	    "m/s squared / (2 x %.0f m) = a mean deceleration of %.2f m/s2 over "
	    "the roll", l->approach_mps, x->f.stall_speed_flaps_mps, air,
	    l->touchdown_mps, l->sink_mps, l->touchdown_mps, l->roll_m,
	    l->roll_m > 0.0 ? l->touchdown_mps * l->touchdown_mps /
	    (2.0 * l->roll_m) : 0.0);
	say(r, eq, n, levers);
}

static void why_speed(struct report *r, const struct why_ctx *x)
{
	char n[300];

	if (say_missing(r, x, PERF_FIG_MAX_SPEED, "max_level_speed_m_s",
	    "top speed in level flight", "T_available(V) = D(V) = 1/2 rho V^2 S "
	    "C_D: the speed where the thrust the engines give meets the drag",
	    "more power or thrust; less drag (the zero-lift drag C_D0 S and, "
	    "at low speed, the induced drag)"))
		return;
	report_value(r, "max_level_speed_m_s", "top speed in level flight",
	    x->f.max_speed_mps, Q_SPEED);
	if (x->f.max_speed_at_vmo) {
		snprintf(n, sizeof n, "at %.0f m the maximum operating speed, %.1f "
		    "m/s equivalent, is %.1f m/s true, and full throttle would go "
		    "faster: the VMO, a structural limit, sets the top speed, "
		    "not the thrust", x->c.cruise_altitude_m, x->c.vmo_eas_mps,
		    x->f.max_speed_mps);
		say(r, "V_max = VMO sqrt(rho_0 / rho): the speed the airplane may "
		    "not exceed (its equivalent airspeed, the dynamic pressure its "
		    "structure and controls are built for), as a true airspeed at "
		    "this height", n, "higher up, where the thrust meets the drag "
		    "below the VMO's true airspeed; a stronger airframe for a higher "
		    "VMO");
		return;
	}
	snprintf(n, sizeof n, "full throttle at %.0f m: thrust equals drag at "
	    "%.1f m/s, where C_D0 %.4f is most of the drag",
	    x->c.cruise_altitude_m, x->f.max_speed_mps, x->f.drag.parasite);
	say(r, "T_available(V) = D(V) = 1/2 rho V^2 S C_D: the speed where the "
	    "thrust the engines give meets the drag, which grows with V^2", n,
	    "less zero-lift drag (the drag area C_D0 S: smaller, smoother, "
	    "retracted gear), more power; drag grows with V^2, so twice the "
	    "power buys only about 26 % more speed");
}

static void why_cd0(struct report *r, const struct why_ctx *x)
{
	const struct aero_drag *dr = &x->f.drag;
	double parts = 0.0;
	char n[300];

	if (say_missing(r, x, PERF_FIG_CRUISE, "cd0",
	    "zero-lift drag coefficient", "C_D0 = sum of C_f FF Q S_wet / S, "
	    "plus the drag areas over S, at the cruise point", "a cruise speed "
	    "at which it trims level"))
		return;
	for (int i = 0; i < x->a.n_surfaces; i++)
		parts += dr->surfaces[i];
	for (int i = 0; i < x->a.n_bodies; i++)
		parts += dr->bodies[i];
	snprintf(n, sizeof n, "%.4f (surfaces and bodies) + %.4f (drag areas) + "
	    "%.4f (leaks and interference) = %.4f", parts, dr->drag_areas,
	    dr->excrescence, dr->parasite);
	report_value(r, "cd0", "zero-lift drag coefficient", dr->parasite,
	    Q_DRAG_COEFF);
	say(r, "C_D0 = sum of C_f FF Q S_wet / S, plus the drag areas D/q of "
	    "gear, struts and inlets over S, plus an allowance for leaks and "
	    "interference: each part's skin friction, raised by its shape's "
	    "form factor", n,
	    "fewer and smaller parts, slender bodies (fineness 3 to 8), thin "
	    "sections, faired or retracted gear; 'analyze' lists the drag part "
	    "by part");
}

/* The terms of the cruise point (its speed, air and Mach number, flaps
 * up) with a clean or a rough surface; false when they cannot be found. */
static bool cruise_terms(const struct why_ctx *x, const struct aero_model *m,
    bool rough, struct aero_terms *t)
{
	struct aero_condition c;

	memset(&c, 0, sizeof c);
	c.airspeed_mps = x->f.cruise_speed_mps;
	c.density_kgpm3 = x->cruise.density_kgpm3;
	c.viscosity_pas = x->cruise.viscosity_pas;
	c.mach = x->f.cruise_mach;
	c.rough = rough;
	return aero_terms_at(m, &c, t) == PHYS_OK;
}

/* The strip nearest the middle of the wing's right half-span (its left
 * one's when it has no right panels). */
static int mid_span_strip(const struct airplane_def *a, int wing)
{
	const struct airplane_lattice *l = &a->lattice;
	const struct surface_def *w = &a->surfaces[wing];
	int side = w->n_panels[SIDE_RIGHT] > 0 ? SIDE_RIGHT : SIDE_LEFT;
	double half = 0.0, best = INFINITY;
	int at = -1;

	for (int i = 0; i < w->n_panels[side]; i++)
		half += w->panels[side][i].span_m;
	for (int i = 0; i < l->n_strips; i++) {
		double d = fabs(fabs(l->strips[i].y_m - w->y_m) - 0.5 * half);
		if (l->strips[i].side == side && d < best) {
			best = d;
			at = i;
		}
	}
	return at;
}

static void why_profile_drag(struct report *r, const struct why_ctx *x)
{
	const struct surface_def *w;
	struct aero_model m;
	struct aero_terms own, other;
	struct aero_strip_profile sp;
	double cl = x->f.cruise_cl_wing, here, zero, then;
	bool rough = x->c.rough_surface;
	const char *why = NULL;
	char n[900], sec[400] = "", re[32];
	int wing, k;

	if (say_missing(r, x, PERF_FIG_CRUISE, "wing_profile_drag",
	    "the wing's profile drag", "C_D,profile = sum of c_d(c_l, Re) c dy "
	    "/ S over the wing's strips", "a cruise speed at which it trims "
	    "level"))
		return;
	if (aero_build(&x->a, x->t, &m) != PHYS_OK ||
	    !cruise_terms(x, &m, rough, &own) ||
	    !cruise_terms(x, &m, !rough, &other)) {
		report_missing(r, "wing_profile_drag", "the wing's profile drag",
		    PERF_OUTSIDE_MODEL);
		return;
	}
	wing = m.wing;
	w = &x->a.surfaces[wing];
	if (!m.wing_polars) {
		const struct naca_section *missing = polars_missing_on(w, &why);
		report_value(r, "wing_profile_drag", "the wing's profile drag",
		    x->f.drag.surfaces[wing], Q_DRAG_COEFF);
		snprintf(n, sizeof n, "NACA %s has no polars here (%s), so the wing's "
		    "drag comes from the build-up: C_f %.5f at Re %.3g on its mean "
		    "chord, %s, times its form factor and wetted area over S: %.5f, "
		    "and its growth with lift in the Oswald factor", missing != NULL ?
		    missing->code : "?", missing != NULL ? why : "none are in use",
		    x->f.cruise_wing_cf,
		    x->f.cruise_reynolds, rough ? "turbulent from the leading edge "
		    "(the surface is rough)" : "laminar up to a Reynolds number of "
		    "500,000 from the leading edge and turbulent after it "
		    "(Prandtl-Schlichting)", x->f.drag.surfaces[wing]);
		say(r, "C_D,wing = C_f FF S_wet / S: a flat plate's skin friction, "
		    "raised by the section's thickness", n, "a smoother, thinner "
		    "wing; a longer chord (a higher Reynolds number, less friction "
		    "per area)");
		return;
	}
	here = aero_wing_profile(&own, cl);
	zero = own.drag.surfaces[wing];
	then = aero_wing_profile(&other, cl);
	report_value(r, "wing_profile_drag", "the wing's profile drag at cruise",
	    here, Q_DRAG_COEFF);
	report_value(r, "wing_profile_drag_zero_lift",
	    "the wing's profile drag at zero lift", zero, Q_DRAG_COEFF);
	report_string(r, "surface", "its surface", rough ? "rough" : "clean");
	report_value(r, rough ? "wing_profile_drag_clean" :
	    "wing_profile_drag_rough", rough ? "the same, the surface clean" :
	    "the same, the surface rough", then, Q_DRAG_COEFF);
	k = mid_span_strip(&x->a, wing);
	if (k >= 0 && aero_wing_strip_profile(&m, &own, k, cl, &sp)) {
		const struct airplane_lattice_strip *t = &x->a.lattice.strips[k];
		report_format(r, sp.reynolds, Q_NUMBER, re, sizeof re);
		snprintf(sec, sizeof sec, "; the strip at mid half-span flies at "
		    "c_l %.2f and Re %s, where NACA %s's polar gives c_d %.5f, "
		    "the boundary layer laminar to %.0f %% of the chord on top and "
		    "%.0f %% below", sp.cl, re,
		    w->panels[t->side][t->panel].section.code, sp.point.cd,
		    100.0 * fmin(sp.point.xtr_top, 1.0),
		    100.0 * fmin(sp.point.xtr_bottom, 1.0));
	}
	snprintf(n, sizeof n, "at the cruise (wing C_L %.3f, %.1f m/s, %s) %d "
	    "strips give %.5f, of which %.5f at zero lift and %+.5f from the "
	    "lift%s; %s it would be %.5f, %+.0f %%", cl, x->f.cruise_speed_mps,
	    x->f.cruise_mach > 0.3 ? "the form factor's compressibility on "
	    "top of Mach 0 polars" : "Mach 0 polars", x->a.lattice.n_strips, here,
	    zero, here - zero, sec, rough ? "clean (laminar where it can be)" :
	    "with a rough surface (tripped at the leading edge)", then,
	    100.0 * (then / here - 1.0));
	say(r, rough ? "C_D,profile = sum over the wing's strips of c_d(c_l, "
	    "Re) c dy / S: each strip at its own lift coefficient from the "
	    "spanload and its own Reynolds number, read in its section's polar "
	    "(XFOIL, the boundary layer tripped at 5 % of the chord: a rough "
	    "surface)" : "C_D,profile = sum over the wing's strips of c_d(c_l, "
	    "Re) c dy / S: each strip at its own lift coefficient from the "
	    "spanload and its own Reynolds number, read in its section's polar "
	    "(XFOIL, free transition: the boundary layer stays laminar until "
	    "it becomes unstable)", n,
	    "keep the strips in their section's drag bucket (the c_l range of "
	    "least drag: camber moves it up); a smooth surface keeps laminar "
	    "flow, and bugs or rain lose it ('operations surface'); a longer "
	    "chord or more speed raises the Reynolds number and lowers c_d; a "
	    "thinner section has less drag but less c_l,max");
}

static void why_wing_loading(struct report *r, const struct why_ctx *x)
{
	char n[200];

	snprintf(n, sizeof n, "%.0f N / %.2f m2 = %.0f N/m2", x->weight_n,
	    x->f.wing_area_m2, x->f.wing_loading_npm2);
	report_value(r, "wing_loading_n_m2", "wing loading",
	    x->f.wing_loading_npm2, Q_WING_LOADING);
	say(r, "W / S: the weight each square metre of wing carries", n,
	    "more wing area lowers it, and with it the stall, takeoff and "
	    "landing speeds; a high wing loading rides gusts better and "
	    "cruises faster for its power");
}

static void why_aspect_ratio(struct report *r, const struct why_ctx *x)
{
	char n[200];

	snprintf(n, sizeof n, "%.2f m squared / %.2f m2 = %.2f", x->f.span_m,
	    x->f.wing_area_m2, x->f.aspect_ratio);
	report_value(r, "aspect_ratio", "aspect ratio", x->f.aspect_ratio,
	    Q_RATIO);
	say(r, "AR = b^2 / S: the span squared over the area, how long and slim "
	    "the wing is", n,
	    "more span for the same area raises it: less induced drag (it goes "
	    "as 1 / (pi AR e)), a better climb and glide, but a heavier wing "
	    "that rolls more slowly");
}

/* The main wing's root section, or NULL. */
static const struct naca_section *wing_root_section(const struct airplane_def *a)
{
	for (int i = 0; i < a->n_surfaces; i++) {
		const struct surface_def *w = &a->surfaces[i];
		int side = w->n_panels[SIDE_RIGHT] > 0 ? SIDE_RIGHT : SIDE_LEFT;
		if (w->role == SURFACE_WING && w->n_panels[side] > 0)
			return &w->panels[side][0].section;
	}
	return NULL;
}

static void why_reynolds(struct report *r, const struct why_ctx *x)
{
	const struct naca_section *sec = wing_root_section(&x->a);
	struct clmax_result here, big;
	char n[300], levers[600], re[32];

	report_format(r, x->f.stall_reynolds, Q_NUMBER, re, sizeof re);
	snprintf(n, sizeof n, "%.1f m/s x %.3f m / %.3g m2/s = %s at the stall "
	    "speed, at the field", x->f.stall_speed_mps, x->f.mac_m,
	    x->field.kinematic_viscosity_m2ps, re);
	report_value(r, "stall_reynolds", "Reynolds number at the stall speed",
	    x->f.stall_reynolds, Q_NUMBER);
	report_value(r, "cruise_reynolds", "Reynolds number at cruise",
	    x->f.cruise_reynolds, Q_NUMBER);
	snprintf(levers, sizeof levers, "a longer chord or more speed raises "
	    "it; thinner air (height, heat) lowers it. A low Reynolds number "
	    "thickens the boundary layer: it separates sooner, so a section "
	    "gives less maximum lift, and its skin friction is higher");
	if (sec != NULL && clmax_lookup(x->t, sec, fmax(x->f.stall_reynolds,
	    1.0), &here) == PHYS_OK && clmax_lookup(x->t, sec, 3e6, &big) ==
	    PHYS_OK)
		snprintf(levers + strlen(levers), sizeof levers - strlen(levers),
		    ". The wing's NACA %s gives c_l,max %.2f here, against %.2f "
		    "at a Reynolds number of 3 million ('section %s --re N' shows others)", sec->code,
		    here.cl_max, big.cl_max, sec->code);
	say(r, "Re = V c / nu: the airspeed times the chord over the air's "
	    "kinematic viscosity, the ratio of the air's inertia to its "
	    "stickiness", n, levers);
}

/* When the modes cannot be found, or this one does not exist at this
 * trim: its figure as unknown, the equation, why, and the levers; true.
 * False when the mode is there to explain. */
static bool say_no_mode(struct report *r, const struct why_ctx *x,
    bool found, const char *key, const char *label, const char *why,
    const char *equation, const char *levers)
{
	if (say_missing(r, x, PERF_FIG_MODES, key, label, equation, levers))
		return true;
	if (found)
		return false;
	report_unknown(r, key, label, why);
	say(r, equation, why, levers);
	return true;
}

/* The phugoid: the exact root beside Lanchester's approximation, a
 * point mass trading height for speed at a constant angle of attack. */
static void why_phugoid(struct report *r, const struct why_ctx *x)
{
	const struct modes *m = &x->f.modes;
	double v = x->f.modes_derivatives.u0_mps;
	double lanchester = M_PI * sqrt(2.0) * v / G;
	char n[400];
	const char *eq = "Lanchester: T = pi sqrt(2) V / g (a point mass at a "
	    "constant angle of attack trades height for speed); the exact "
	    "figure is the slow pair of roots of the longitudinal state "
	    "matrix [u, w, q, theta], which also feels the pitch stiffness, "
	    "the drag's change with speed and the engine's thrust against speed";
	const char *levers = "a faster cruise lengthens it (it grows with V); "
	    "less drag damps it less (its damping ratio is near 1 / (sqrt(2) "
	    "L/D)); a propeller, whose thrust falls as the speed rises, damps it "
	    "more than a jet";

	if (say_no_mode(r, x, m->phugoid, "phugoid_period_s", "phugoid, period",
	    m->why_no_phugoid, eq, levers))
		return;
	report_value(r, "phugoid_period_s", "phugoid, period", m->phugoid_period_s,
	    Q_TIME);
	report_value(r, "phugoid_lanchester_s", "Lanchester's approximation",
	    lanchester, Q_TIME);
	report_value(r, "phugoid_damping", "phugoid, damping ratio",
	    m->phugoid_damping, Q_COEFF);
	snprintf(n, sizeof n, "Lanchester: pi sqrt(2) %.1f m/s / %.2f m/s2 = "
	    "%.1f s; exact: roots %.4f +- %.4fi per second, 2 pi / %.4f = %.1f s, "
	    "%.0f %% %s Lanchester's (the pitch stiffness and the drag's change "
	    "with speed make the difference)", v, G, lanchester,
	    m->lon_re[0], fabs(m->lon_im[0]), fabs(m->lon_im[0]),
	    m->phugoid_period_s, 100.0 * fabs(m->phugoid_period_s / lanchester -
	    1.0), m->phugoid_period_s >= lanchester ? "over" : "under");
	say(r, eq, n, levers);
}

/* The short period: the exact root beside its two-degree approximation
 * (Nelson, Flight Stability and Automatic Control, eq. 4.71-4.72: the
 * speed held, the pitch and the angle of attack free). */
static void why_short_period(struct report *r, const struct why_ctx *x)
{
	const struct modes *m = &x->f.modes;
	const struct modes_derivatives *d = &x->f.modes_derivatives;
	double u0 = d->u0_mps, za = u0 * d->zw, ma = u0 * d->mw;
	double madot = u0 * d->mwdot, w2 = za * d->mq / u0 - ma, wn, zeta;
	char n[500];
	const char *eq = "two degrees of freedom: omega_n = sqrt(Z_a M_q / u0 - "
	    "M_a), 2 zeta omega_n = -(M_q + M_adot + Z_a / u0): the tail's "
	    "stiffness M_a (the static margin) swings the nose, its damping M_q "
	    "and the downwash lag M_adot stop it; the exact figure is the fast "
	    "pair of roots of the longitudinal state matrix";
	const char *levers = "more static margin stiffens it (a higher "
	    "frequency); a bigger tail further aft damps it; with the centre of "
	    "mass behind the neutral point there is no swing, but a divergence";

	if (say_no_mode(r, x, m->short_period, "short_period_frequency_rad_s",
	    "short period, natural frequency", m->why_no_short_period, eq,
	    levers))
		return;
	wn = sqrt(fmax(w2, 0.0));
	zeta = wn > 0.0 ? -(d->mq + madot + za / u0) / (2.0 * wn) : 0.0;
	report_value(r, "short_period_frequency_rad_s", "short period, natural "
	    "frequency", m->short_period_frequency_rad_s, Q_FREQ);
	report_value(r, "short_period_damping", "short period, damping ratio",
	    m->short_period_damping, Q_COEFF);
	snprintf(n, sizeof n, "Z_a %.1f m/s2, M_a %.2f, M_q %.3f, M_adot %.3f "
	    "per second: omega_n = sqrt(%.1f x %.3f / %.1f + %.2f) = %.2f rad/s, "
	    "zeta %.3f; exact: %.2f rad/s, zeta %.3f", za, ma, d->mq, madot, za,
	    d->mq, u0, -ma, wn, zeta, m->short_period_frequency_rad_s,
	    m->short_period_damping);
	say(r, eq, n, levers);
}

/* The dutch roll: the exact root beside the sideslip-and-yaw
 * approximation (Nelson, eq. 5.x: the roll left out). */
static void why_dutch_roll(struct report *r, const struct why_ctx *x)
{
	const struct modes *m = &x->f.modes;
	const struct modes_derivatives *d = &x->f.modes_derivatives;
	double u0 = d->u0_mps;
	double w2 = (d->yb * d->nr - d->nb * d->yr + u0 * d->nb) / u0, wn, zeta;
	char n[500];
	const char *eq = "sideslip and yaw alone: omega_n = sqrt((Y_b N_r - "
	    "N_b Y_r + u0 N_b) / u0), 2 zeta omega_n = -(Y_b / u0 + N_r): the "
	    "fin's weathercock stiffness N_b swings the nose through the wind, "
	    "the yaw damping N_r and the side force Y_b stop it; the roll the "
	    "dihedral effect adds makes the exact figure, the lateral state "
	    "matrix's complex pair, less damped";
	const char *levers = "a bigger fin further aft stiffens and damps it; "
	    "more dihedral effect (dihedral, a high wing, sweep) rocks the wings "
	    "more with it and damps it less; a swept jet needs a yaw damper";

	if (say_no_mode(r, x, m->dutch_roll, "dutch_roll_period_s",
	    "dutch roll, period", m->why_no_dutch_roll, eq, levers))
		return;
	wn = sqrt(fmax(w2, 0.0));
	zeta = wn > 0.0 ? -(d->yb / u0 + d->nr) / (2.0 * wn) : 0.0;
	report_value(r, "dutch_roll_period_s", "dutch roll, period",
	    m->dutch_roll_period_s, Q_TIME);
	report_value(r, "dutch_roll_damping", "dutch roll, damping ratio",
	    m->dutch_roll_damping, Q_COEFF);
	snprintf(n, sizeof n, "N_b %.2f, N_r %.3f per second, Y_b %.2f m/s2: "
	    "omega_n %.2f rad/s, zeta %.3f; exact: period %.2f s, zeta %.3f",
	    d->nb, d->nr, d->yb, wn, zeta, m->dutch_roll_period_s,
	    m->dutch_roll_damping);
	say(r, eq, n, levers);
}

/* The spiral: the exact root beside its approximation, the ratio of the
 * last two coefficients of the lateral characteristic polynomial (Etkin
 * and Reid, Dynamics of Flight, sec. 6.9): lambda = -(g / u0) (L_b N_r -
 * L_r N_b) / (L_b N_p - L_p N_b). */
static void why_spiral(struct report *r, const struct why_ctx *x)
{
	const struct modes *m = &x->f.modes;
	const struct modes_derivatives *d = &x->f.modes_derivatives;
	double top = d->lb * d->nr - d->lr * d->nb;
	double bottom = d->lb * d->np - d->lp * d->nb;
	double approx = bottom != 0.0 ? -G / d->u0_mps * top / bottom : 0.0;
	char n[500];
	const char *eq = "lambda = -(g / u0) (L_b N_r - L_r N_b) / (L_b N_p - "
	    "L_p N_b): a bank makes a sideslip; the dihedral effect L_b rolls "
	    "the wings level while the fin N_b turns the nose into the slip and "
	    "the yaw rate's lift on the outer wing L_r banks it further; it dies "
	    "away (below 0) when L_b N_r > L_r N_b; the exact figure is the "
	    "lateral state matrix's slowest real root";
	const char *levers = "more dihedral effect (dihedral, a high wing, "
	    "sweep) makes it die away; a bigger fin makes it grow (the nose "
	    "follows the slip into the turn); it is near neutral on most light "
	    "airplanes";

	if (say_no_mode(r, x, m->spiral, "spiral_root_per_s", "spiral, root",
	    m->why_no_spiral, eq, levers))
		return;
	report_value(r, "spiral_root_per_s", "spiral, root (per second)",
	    m->spiral_root_per_s, Q_DERIV);
	snprintf(n, sizeof n, "L_b %.2f, L_p %.2f, L_r %.3f, N_b %.2f, N_p "
	    "%.3f, N_r %.3f, u0 %.1f m/s: -(%.2f / %.1f) x %.3f / %.3f = %.4f "
	    "per second; exact %.4f (%s)", d->lb, d->lp, d->lr, d->nb, d->np,
	    d->nr, d->u0_mps, G, d->u0_mps, top, bottom, approx,
	    m->spiral_root_per_s, m->spiral_root_per_s < 0.0 ? "it dies away" :
	    "it grows");
	say(r, eq, n, levers);
}

static const struct why_entry figures[] = {
	{ "stall", "stall_speed vs", "the stall speed", why_stall, NULL },
	{ "static_margin", "margin stability sm", "the static margin",
	  why_margin, NULL },
	{ "best_ld", "ld l/d glide", "the best lift-to-drag ratio", why_ld,
	  NULL },
	{ "range", "breguet", "the range", why_range, NULL },
	{ "endurance", "endurance_s loiter", "the endurance", why_endurance,
	  NULL },
	{ "ceiling", "service_ceiling absolute_ceiling", "the service ceiling",
	  why_ceiling, NULL },
	{ "climb", "max_climb_rate rate_of_climb rc", "the best rate of climb",
	  why_climb, NULL },
	{ "takeoff", "takeoff_roll ground_roll takeoff_distance "
	  "takeoff_distance_m", "the takeoff ground roll",
	  why_takeoff, NULL },
	{ "landing", "landing_distance landing_distance_m landing_roll",
	  "the landing distance", why_landing, NULL },
	{ "max_speed", "top_speed speed vmax", "the top speed", why_speed,
	  NULL },
	{ "cd0", "drag parasite", "the zero-lift drag coefficient", why_cd0,
	  NULL },
	{ "profile_drag", "wing_profile_drag section_drag polars",
	  "the wing's profile drag", why_profile_drag, NULL },
	{ "wing_loading", "loading", "the wing loading", why_wing_loading,
	  NULL },
	{ "aspect_ratio", "ar", "the aspect ratio", why_aspect_ratio, NULL },
	{ "reynolds", "re reynolds_number stall_reynolds cruise_reynolds",
	  "the wing's Reynolds number", why_reynolds, NULL },
	{ "span_efficiency", "e_span span efficiency",
	  "the wing's span efficiency", why_span_efficiency, NULL },
	{ "downwash", "downwash_gradient", "the downwash at the tail",
	  why_downwash, NULL },
	{ "weathercock", "cn_beta yaw_moment_beta directional",
	  "the yaw with sideslip, C_n_beta", why_weathercock, NULL },
	{ "dihedral_effect", "cl_beta roll_moment_beta",
	  "the roll with sideslip, C_l_beta", why_dihedral_effect, NULL },
	{ "roll_damping", "cl_p", "the roll damping, C_l_p", why_roll_damping,
	  NULL },
	{ "adverse_yaw", "cn_da aileron_adverse_yaw aileron_yaw",
	  "the ailerons' yaw, C_n_da", why_adverse_yaw, NULL },
	{ "phugoid", "phugoid_period phugoid_period_s modes",
	  "the phugoid's period", why_phugoid, NULL },
	{ "short_period", "short_period_frequency short_period_frequency_rad_s "
	  "short_period_damping", "the short period", why_short_period, NULL },
	{ "dutch_roll", "dutch_roll_period dutch_roll_period_s "
	  "dutch_roll_damping", "the dutch roll", why_dutch_roll, NULL },
	{ "spiral", "spiral_mode spiral_time_to_half_s spiral_time_to_double_s",
	  "the spiral mode", why_spiral, NULL },
#define DERIVATIVE(name, aliases, what, i) \
	{ name, aliases, what, why_derivative, &derivative_whys[i] }
	DERIVATIVE("side_force", "cy_beta side_force_beta", "the side force "
	    "with sideslip, C_Y_beta", 0),
	DERIVATIVE("yaw_roll_rate", "cn_p yaw_moment_roll_rate", "the yaw "
	    "with roll rate, C_n_p", 1),
	DERIVATIVE("side_force_roll_rate", "cy_p", "the side force with roll "
	    "rate, C_Y_p", 2),
	DERIVATIVE("yaw_damping", "cn_r", "the yaw damping, C_n_r", 3),
	DERIVATIVE("roll_yaw_rate", "cl_r roll_moment_yaw_rate", "the roll "
	    "with yaw rate, C_l_r", 4),
	DERIVATIVE("side_force_yaw_rate", "cy_r", "the side force with yaw "
	    "rate, C_Y_r", 5),
	DERIVATIVE("pitch_damping", "cm_q", "the pitch damping, C_m_q", 6),
	DERIVATIVE("lift_pitch_rate", "cl_q", "the lift with pitch rate, "
	    "C_L_q", 7),
	DERIVATIVE("aileron_roll", "cl_da ailerons aileron", "the ailerons' "
	    "roll, C_l_da", 8),
	DERIVATIVE("rudder_yaw", "cn_dr rudder", "the rudder's yaw, C_n_dr", 9),
	DERIVATIVE("rudder_side_force", "cy_dr", "the rudder's side force, "
	    "C_Y_dr", 10),
	DERIVATIVE("rudder_roll", "cl_dr", "the rudder's roll, C_l_dr", 11),
	DERIVATIVE("lift_alphadot", "cl_alphadot", "the lift with alphadot, "
	    "C_L_alphadot", 12),
	DERIVATIVE("pitch_moment_alphadot", "cm_alphadot downwash_lag", "the "
	    "pitch moment with alphadot, C_m_alphadot", 13),
	DERIVATIVE("elevator_lift", "cl_de", "the elevator's lift, C_L_de", 14),
	DERIVATIVE("elevator_pitch", "cm_de elevator", "the elevator's pitch, "
	    "C_m_de", 15),
#undef DERIVATIVE
};

#define N_FIGURES (sizeof figures / sizeof figures[0])

static bool has_word(const char *words, const char *w)
{
	size_t n = strlen(w);

	for (const char *p = words; *p != '\0';) {
		const char *end = strchr(p, ' ');
		size_t len = end != NULL ? (size_t)(end - p) : strlen(p);
		if (len == n && strncmp(p, w, n) == 0)
			return true;
		p += len + (end != NULL);
	}
	return false;
}

static const struct why_entry *find_figure(const char *name)
{
	for (size_t i = 0; i < N_FIGURES; i++)
		if (strcmp(figures[i].name, name) == 0 ||
		    has_word(figures[i].aliases, name) ||
		    (figures[i].derivative != NULL &&
		    strcmp(figures[i].derivative->key, name) == 0))
			return &figures[i];
	return NULL;
}

enum cmd_status cmd_why(struct session *s, const struct cmd_call *c)
{
	static struct why_ctx x;
	const struct why_entry *e;
	struct report *r;
	char err[1024], title[768], list[1024] = "", where[320], mass[200];
	const char *note, *names[N_FIGURES];
	enum phys_status st;

	for (size_t i = 0; i < N_FIGURES; i++) {
		names[i] = figures[i].name;
		snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s",
		    i ? ", " : "", figures[i].name);
	}
	if ((e = find_figure(c->argv[1])) == NULL) {
		const char *near = names_nearest(c->argv[1], names, N_FIGURES, 3);
		if (near != NULL)
			session_errorf(s, "no figure '%s'; did you mean '%s'? ('why' "
			    "explains %s)", c->argv[1], near, list);
		else
			session_errorf(s, "no figure '%s'; 'why' explains %s",
			    c->argv[1], list);
		return CMD_ERROR;
	}
	if ((x.d = session_design(s)) == NULL) {
		session_errorf(s, "no design is open: 'open trainer' first");
		return CMD_ERROR;
	}
	if (!design_to_airplane(x.d, &x.a, NULL, err, sizeof err)) {
		session_errorf(s, "it is not an airplane yet: %s", err);
		return CMD_ERROR;
	}
	if (!cmd_load_asked_mass(s, c, x.d, &x.a) ||
	    !cmd_conditions_of_call(s, c, x.d, &x.c))
		return CMD_ERROR;
	if ((x.t = session_clmax(s, &note)) == NULL) {
		session_errorf(s, "the section table is missing: %s", note);
		return CMD_ERROR;
	}
	if ((st = perf_figures(&x.a, x.t, &x.c, &x.f)) != PHYS_OK ||
	    (st = atmo_at(x.c.field_elevation_m, x.c.isa_offset_k, &x.field)) !=
	    PHYS_OK || (st = atmo_at(x.c.cruise_altitude_m, x.c.isa_offset_k,
	    &x.cruise)) != PHYS_OK) {
		session_errorf(s, "its figures cannot be worked out (%s)",
		    phys_status_text(st));
		return CMD_ERROR;
	}
	if (!x.f.trimmable && e->explain != why_margin) {
		char why[256];
		report_missing_text(x.f.why_untrimmable, why, sizeof why);
		session_errorf(s, "it cannot be trimmed to fly: %s; so %s cannot "
		    "be found ('why static_margin' explains the balance)", why,
		    e->what);
		return CMD_ERROR;
	}
	x.weight_n = x.f.mass_kg * G;
	x.entry = e;
	cmd_conditions_words(s, &x.c, where, sizeof where);
	cmd_mass_words(s, x.d, &x.a, x.f.mass_kg, mass, sizeof mass);
	snprintf(title, sizeof title, "Why %s is what it is, at %s, %s:",
	    e->what, mass, where);
	r = report_begin(s, title);
	report_json(r, "conditions", cmd_conditions_json(&x.c));
	e->explain(r, &x);
	if (report_first_value(r) != NULL) {
		/* The figure itself in the first line, its conditions after. */
		const char *v = report_first_value(r);
		char headline[sizeof title + 256];
		snprintf(headline, sizeof headline, "Why %s %s%s, at %s, %s:",
		    e->what, strncmp(v, "cannot be found", 15) == 0 ? "" : "is ", v,
		    mass, where);
		report_set_title(r, headline);
	}
	if (x.a.load.mass_kg > 0.0) {
		char load[64], text[700];
		report_format(r, x.a.load.mass_kg, Q_MASS, load, sizeof load);
		snprintf(text, sizeof text, "%s, %s of it load to that mass: a "
		    "lighter part leaves room for more payload, not a lighter "
		    "airplane ('why ... --mass design' gives the parts' own)", mass,
		    load);
		report_string(r, "weight", "its weight", text);
	}
	return report_end(r);
}

/* --- The glossary -------------------------------------------------------- */

struct term {
	const char *word;
	const char *meaning;
};

static const struct term glossary[] = {
	{ "advance ratio", "J = V / (n D): how far the airplane moves in one "
	  "turn of the propeller, over its diameter. A fixed-pitch propeller "
	  "takes less power as J rises, so it speeds up as the airplane "
	  "does." },
	{ "adverse yaw", "Rolling with the ailerons swings the nose the other "
	  "way at first: the wing whose aileron goes down lifts more and so "
	  "drags more. The rudder follows the ailerons to hold it ('why "
	  "adverse_yaw')." },
	{ "aerodynamic centre", "The point on a wing about which its pitching "
	  "moment stays the same as the angle of attack changes; about a "
	  "quarter of the chord back on most sections." },
	{ "angle of attack", "The angle between the wing's chord and the air "
	  "it meets. More angle, more lift, until the stall." },
	{ "aspect ratio", "Span squared over wing area: how long and slim a "
	  "wing is. A high aspect ratio has less induced drag." },
	{ "camber", "How much a section's middle line curves. Camber makes "
	  "lift at zero angle of attack; NACA 2412 has 2 % camber." },
	{ "centre of mass", "The point the airplane's weight acts at. Where it "
	  "sits against the neutral point decides stability in pitch." },
	{ "chord", "The straight line from a wing section's leading edge to "
	  "its trailing edge, and its length." },
	{ "C_D", "The drag coefficient: drag over dynamic pressure times wing "
	  "area. C_D0 is its part that does not depend on lift." },
	{ "C_L", "The lift coefficient: lift over dynamic pressure times wing "
	  "area. C_L,max is the most before the stall." },
	{ "density altitude", "The altitude of the standard atmosphere with "
	  "the same air density as here: a hot day at a high field flies like "
	  "a higher one." },
	{ "dihedral", "The upward angle of the wings from root to tip. It makes "
	  "a banked airplane roll back level; anhedral does the opposite." },
	{ "downwash", "The air a wing deflects down behind it. The tail meets "
	  "it, so it sees less angle of attack than the wing; the downwash "
	  "gradient is how much of each degree more the wing meets the tail "
	  "loses (about a third on the trainer)." },
	{ "drag bucket", "The range of lift coefficients over which a section's "
	  "drag stays near its least: there the boundary layer stays laminar "
	  "far back on both surfaces. Camber moves the bucket up; outside it "
	  "the drag climbs ('plot section 2412')." },
	{ "drag polar", "Drag coefficient against lift coefficient: C_D = C_D0 "
	  "+ C_L^2 / (pi AR e)." },
	{ "dutch roll", "The nose wagging from side to side while the wings "
	  "rock with it, a few seconds a swing, after a gust from the side: "
	  "the fin swings the nose back through the wind and the dihedral "
	  "effect rolls the wings with the sideslip. A bigger fin damps it "
	  "('figures modes')." },
	{ "elevator", "The moving rear part of the tail. Trailing edge up pushes "
	  "the tail down and the nose up." },
	{ "fixed-pitch propeller", "One whose blades are set at one angle: "
	  "fine for a climb propeller, coarse for a cruise one. It sets the "
	  "engine's rpm, low at rest and in a climb, high in the cruise, and "
	  "so its power." },
	{ "flap", "A hinged rear part of the wing that goes down to give more "
	  "lift (and drag) for slow flight, takeoff and landing. Plain and "
	  "split flaps lose their flow past 15 degrees; a slotted flap's slot "
	  "keeps it on longer; a Fowler flap also runs aft, adding wing area." },
	{ "slotted flap", "A flap with a gap to the wing ahead of it: air from "
	  "under the wing blows over its top and keeps the flow on it to larger "
	  "deflections, for more lift than a plain flap." },
	{ "fowler flap", "A slotted flap that runs aft on tracks as it comes "
	  "down, making the wing's chord and area larger: the most lift of the "
	  "game's flaps." },
	{ "incidence", "The angle a wing or tail is set at on the fuselage." },
	{ "induced drag", "The drag of making lift with a finite wing: the "
	  "tip vortices. It goes as C_L^2 / (pi AR e), so it rules at low "
	  "speed." },
	{ "laminar", "A boundary layer whose air slides in smooth layers: its "
	  "skin friction is a fraction of a turbulent one's. It lasts from the "
	  "leading edge while the pressure falls and the surface is smooth, "
	  "then turns turbulent at the transition ('why profile_drag')." },
	{ "lift-to-drag ratio", "Lift over drag, L/D: how many metres a glider "
	  "goes forward for each metre it sinks, and what sets a powered "
	  "airplane's range." },
	{ "load factor", "Lift over weight, n. 1 in level flight, more in a "
	  "turn or pull-up; too much overstresses the airframe." },
	{ "maximum takeoff mass", "The most an airplane may weigh at the start "
	  "of its takeoff (MTOW), for its structure and its certificate. A "
	  "design that states one ('operations max_takeoff_mass_kg') is figured "
	  "at it, as a handbook is: a heavier part then leaves less payload, not "
	  "a heavier airplane ('analyze --mass design' for its parts alone)." },
	{ "mean aerodynamic chord", "The chord of a rectangular wing that would "
	  "behave like this one, MAC: the yardstick of the static margin." },
	{ "Mach number", "Airspeed over the speed of sound. Near the critical "
	  "Mach number shock waves start on the wing and wave drag rises." },
	{ "NACA section", "A wing section from the NACA families: 2412 means 2 % "
	  "camber at 40 % of the chord and 12 % thickness." },
	{ "neutral point", "The point where the airplane's extra lift acts when "
	  "its angle of attack changes. The centre of mass must be ahead of it "
	  "for stability." },
	{ "Oswald factor", "e: how close a wing's induced drag is to the ideal "
	  "elliptical wing's (1), with the fuselage and the profile drag's "
	  "growth with lift counted in. Typical airplanes have 0.7 to 0.85." },
	{ "phugoid", "A slow swing of the whole flight path, tens of seconds "
	  "long, at a nearly constant angle of attack: the airplane climbs "
	  "and slows, dives and speeds up, trading height for speed. "
	  "Lanchester found its period, pi sqrt(2) V / g ('why phugoid')." },
	{ "pitch ratio", "How far a propeller's blade would screw forward "
	  "in one turn, over its diameter: a 76-inch propeller of 60 inches of "
	  "pitch has 0.79. More pitch absorbs more power and works best "
	  "faster." },
	{ "propeller efficiency", "Thrust times airspeed over shaft power: the "
	  "share of the engine's work that pushes the airplane." },
	{ "reserves", "The fuel a flight must still have aboard when it lands, "
	  "for a diversion or a hold. Published ranges keep it: a propeller "
	  "airplane's 45 minutes, a business jet's NBAA IFR reserves (200 nm "
	  "to an alternate, then 30 minutes holding). 'range with reserves' is "
	  "the figure to compare with them ('why range')." },
	{ "roll subsidence", "How quickly the roll rate settles after the "
	  "ailerons move: the wing going down meets more air and lifts more, "
	  "damping the roll, within a fraction of a second ('figures "
	  "modes')." },
	{ "Reynolds number", "Airspeed times chord over the air's kinematic "
	  "viscosity: how the air's stickiness compares with its momentum. Low "
	  "Reynolds numbers (small, slow wings) mean more friction and an "
	  "earlier stall." },
	{ "stall", "When the air stops following the top of the wing: beyond "
	  "C_L,max, lift falls and drag rises. The stall warning comes just "
	  "before." },
	{ "sideslip", "The angle between where the nose points and where the "
	  "airplane goes, beta: the wind meets it from one side. A fin turns "
	  "the nose into it; dihedral rolls the wings away from it." },
	{ "slipstream", "The air a propeller throws back, faster than the "
	  "airplane flies. It makes the tail and rudder work harder at low "
	  "speed and full power, swirls against the fin, and washes the "
	  "fuselage and cowling behind it, whose drag grows with it: the "
	  "airframe gets the propeller's thrust less that drag ('engine' shows "
	  "both)." },
	{ "short period", "The quick swing of the nose in pitch after a gust "
	  "or a jab at the stick, about a second or two, at nearly constant "
	  "speed: the tail's stiffness swings it, its damping stops it. With "
	  "the centre of mass behind the neutral point it is no swing but a "
	  "divergence." },
	{ "slip ball", "The ball in a curved glass tube under the turn "
	  "indicator: it shows the side force. Centred, the airplane flies "
	  "straight through the air; off centre it slips or skids, and the "
	  "pedal on the ball's side centres it ('step on the ball')." },
	{ "span efficiency", "How close a wing's spanload is to the ellipse, "
	  "which makes the least induced drag for its lift and span (1). Taper "
	  "near 0.4 comes closest; a rectangle and a pointed wing fall short." },
	{ "spanload", "How the lift is spread along the span: the local lift "
	  "coefficient of each strip. Where it first reaches the section's "
	  "C_L,max the stall starts." },
	{ "spiral mode", "What a bank left alone does, over tens of seconds: "
	  "with enough dihedral effect the wings come level by themselves; "
	  "with too little (or a big fin) the bank grows and the nose drops "
	  "into a tightening spiral dive ('figures modes')." },
	{ "stability derivative", "How much a force or moment changes with "
	  "one thing the airplane does: C_n_beta, the yaw moment per radian of "
	  "sideslip, or C_l_p, the roll moment per unit of roll rate. Their "
	  "signs say whether the airplane rights itself." },
	{ "static margin", "How far the centre of mass is ahead of the neutral "
	  "point, as a share of the MAC. 5 to 20 % is stable and flyable." },
	{ "sweep", "How far back a wing's quarter-chord line leans. It delays "
	  "shock waves at high speed but lowers C_L,max." },
	{ "taper", "Tip chord over root chord. A tapered wing is lighter and "
	  "closer to elliptical loading, but stalls nearer its tips." },
	{ "thrust", "The forward push of the propeller or jet. It falls with "
	  "air density and with airspeed, a jet's the more the higher its "
	  "bypass ratio." },
	{ "transition", "Where the laminar boundary layer turns turbulent. "
	  "Free transition happens where the flow becomes unstable on its "
	  "own; a rough surface (bugs, rain, rivets) forces it near the "
	  "leading edge and raises the section's drag by half or more." },
	{ "trim", "The setting of the elevator at which the airplane holds its "
	  "attitude by itself: no moment left about the centre of mass." },
	{ "twist", "The change of incidence from root to tip. Washout (the tip "
	  "less than the root) makes the root stall first, keeping the "
	  "ailerons working." },
	{ "vortex lattice", "How the game finds every surface's lift: each "
	  "strip of each wing and tail is a vortex, all solved together so "
	  "the air flows along every surface, as AVL and XFLR5 do." },
	{ "wing loading", "Weight over wing area. Light wing loading: slow "
	  "stall, short takeoff; heavy: fast cruise, a smoother ride." },
};

#define N_TERMS (sizeof glossary / sizeof glossary[0])

static bool same_word(const char *a, const char *b)
{
	for (; *a != '\0' && *b != '\0'; a++, b++) {
		char x = *a == '_' || *a == '-' ? ' ' : *a;
		char y = *b == '_' || *b == '-' ? ' ' : *b;
		if (x >= 'A' && x <= 'Z')
			x = (char)(x - 'A' + 'a');
		if (y >= 'A' && y <= 'Z')
			y = (char)(y - 'A' + 'a');
		if (x != y)
			return false;
	}
	return *a == '\0' && *b == '\0';
}

/* Whether word begins with the whole words of term ("Reynolds" begins
 * "Reynolds number"; "Rey" begins nothing). */
static bool starts_with_words(const char *word, const char *term)
{
	size_t n = strlen(term);
	char head[128];

	if (n == 0 || n >= sizeof head || strlen(word) <= n || word[n] != ' ')
		return false;
	memcpy(head, word, n);
	head[n] = '\0';
	return same_word(head, term);
}

/* The one term that term begins, or NULL when none or several do. */
static const struct term *only_term_starting(const char *term)
{
	const struct term *found = NULL;

	for (size_t i = 0; i < N_TERMS; i++)
		if (starts_with_words(glossary[i].word, term)) {
			if (found != NULL)
				return NULL;
			found = &glossary[i];
		}
	return found;
}

static enum cmd_status say_term(struct session *s, const struct term *t)
{
	struct report *r = report_begin(s, NULL);

	report_string(r, "term", "term", t->word);
	report_string(r, "meaning", "meaning", t->meaning);
	return report_end(r);
}

enum cmd_status cmd_glossary(struct session *s, const struct cmd_call *c)
{
	const struct term *t;
	char term[128] = "";
	const char *words[N_TERMS], *near;
	struct report *r;

	for (int i = 1; i < c->argc; i++)
		snprintf(term + strlen(term), sizeof term - strlen(term), "%s%s",
		    i > 1 ? " " : "", c->argv[i]);
	for (size_t i = 0; i < N_TERMS; i++)
		words[i] = glossary[i].word;
	if (c->argc == 1) {
		r = report_begin(s, "The glossary ('glossary TERM' explains one):");
		for (size_t i = 0; i < N_TERMS; i++)
			report_note(r, glossary[i].word, glossary[i].meaning);
		return report_end(r);
	}
	for (size_t i = 0; i < N_TERMS; i++)
		if (same_word(glossary[i].word, term))
			return say_term(s, &glossary[i]);
	if ((t = only_term_starting(term)) != NULL)
		return say_term(s, t);
	near = names_nearest(term, words, N_TERMS, 3);
	session_errorf(s, "'%s' is not in the glossary%s%s%s ('glossary' lists "
	    "every term)", term, near ? "; did you mean '" : "", near ? near : "",
	    near ? "'?" : "");
	return CMD_ERROR;
}
