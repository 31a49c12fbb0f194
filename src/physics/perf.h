/*
 * The performance figures the hangar shows live (physics-spec section 8),
 * each from the same functions the simulator uses: mass and balance, the
 * wing's figures, the drag build-up, stall speeds, best L/D, the power
 * curves, maximum level speed, best climb, the takeoff ground roll (flown by
 * the simulator itself), range and endurance, the cruise C_L and the
 * critical Mach number.
 *
 * SI units. Pure functions: no I/O, no allocation.
 */
#ifndef RBT_PERF_H
#define RBT_PERF_H

#include <stdbool.h>

#include "aero.h"
#include "airplane.h"
#include "clmax.h"
#include "flight.h"
#include "lift.h"
#include "modes.h"
#include "phys_status.h"
#include "stability.h"

struct perf_conditions {
	double cruise_altitude_m;     /* range, cruise C_L, critical Mach */
	double cruise_speed_mps;      /* 0: the best-range speed there */
	double isa_offset_k;
	double field_elevation_m;     /* takeoff, and the stall speeds */
	double takeoff_flap_setting;  /* 0..1 */
	double landing_flap_setting;  /* 0..1, for the stall speed with flaps */
	double wind_mps;              /* over the field, for the takeoff and */
	double wind_from_rad;         /* the landing (flight_start's) */
	/* The maximum operating speed (VMO), equivalent airspeed (a
	 * handbook's is calibrated: the same below Mach 0.3, a few per cent
	 * more at 0.5), the top speed's limit below the thrust's; 0 none. */
	double vmo_eas_mps;
	/* The flaps' limit speed (VFE), equivalent airspeed: a flight says
	 * when the flaps are out above it; 0 none. The figures fly their
	 * flaps below it already (1.3 times the stall at most). */
	double vfe_eas_mps;
	/* Every surface rough (bugs, rain, rivets: the boundary layer
	 * turbulent from the leading edge, aero_condition's rough); false:
	 * clean. */
	bool rough_surface;
};

struct perf_conditions perf_default_conditions(void);

/* The searches for speeds stay below this Mach number, inside the model's
 * PHYS_MACH_MAX. */
#define PERF_MACH_LIMIT 0.88
/* A service ceiling's climb, 100 ft/min (a light airplane's and the
 * US standard's), and the highest the ceilings are searched to: below
 * the model's atmosphere's top. */
#define PERF_SERVICE_CLIMB_MPS 0.508
#define PERF_CEILING_TOP_M 19500.0
/* The takeoff is flown for this long at most (s). */
#define PERF_TAKEOFF_LIMIT_S 120.0
#define PERF_CLIMB_OUT_LIMIT_S 60.0     /* from the lift-off to 50 ft */

/* The landing (perf_landing()): from the handbooks' obstacle height at
 * 1.3 times the stall speed with the landing flaps, flown for this long
 * at most. */
#define PERF_LANDING_HEIGHT_M 15.24     /* 50 ft */
#define PERF_LANDING_LIMIT_S 300.0
#define PERF_APPROACH_FACTOR 1.3
struct perf_landing {
	double distance_m;        /* from the height to the stop */
	double roll_m;            /* from the touchdown to the stop */
	double touchdown_mps, sink_mps, approach_mps;
	enum flight_end end;      /* how the landing flight ended */
};

/* Why a figure could not be found. The physics says which; the game turns
 * it into words. */
enum perf_missing {
	PERF_FOUND = 0,
	PERF_NO_POSITIVE_LIFT,   /* even at its stop the elevator cannot hold
	                          * the nose for any positive lift */
	PERF_STALL_PAST_MACH,    /* the stall speed lies beyond PERF_MACH_LIMIT:
	                          * the wing cannot carry the weight below it */
	PERF_NO_LEVEL_FLIGHT,    /* no speed from just above the stall up to the
	                          * top of the search (six times the stall or
	                          * PERF_MACH_LIMIT) trims with lift equal to
	                          * weight and no pitching moment */
	PERF_NO_LIFT_SLOPE,      /* where it trims, its lift does not rise with
	                          * the angle of attack (past the stall) */
	PERF_THRUST_BELOW_DRAG,  /* at full throttle the thrust is below the drag
	                          * from the best-L/D speed up */
	PERF_FASTER_THAN_MODEL,  /* the thrust still exceeds the drag at
	                          * PERF_MACH_LIMIT, where the search stops */
	PERF_NO_LIFTOFF,         /* no lift-off within PERF_TAKEOFF_LIMIT_S at
	                          * full throttle */
	PERF_NO_LANDING,         /* the landing autopilot did not bring it to a
	                          * stop in one piece (landing.end says how it
	                          * ended) */
	PERF_NO_ENGINE,          /* the figure needs an engine */
	PERF_CRUISE_BEYOND_LIFT, /* at the cruise speed asked for the lift
	                          * needed is beyond the most it can trim */
	PERF_CRUISE_ELEVATOR,    /* at the cruise speed the elevator reaches its
	                          * stop before the nose is held */
	PERF_CRUISE_NO_TRIM,     /* at the cruise speed the trim finds no
	                          * solution */
	PERF_CRUISE_PAST_MACH,   /* the cruise speed asked for is beyond
	                          * PHYS_MACH_MAX */
	PERF_CRUISE_THRUST_SHORT, /* at the cruise speed full throttle gives
	                          * less thrust than the drag */
	PERF_OUTSIDE_MODEL,      /* a formula was asked outside its range */
	PERF_NO_GEAR,            /* its wheels reach no lower than its centre
	                          * of mass: it cannot stand on them */
	PERF_CLIMB_BELOW_FIELD,  /* even at the field it climbs no faster than
	                          * the ceiling's rate */
	PERF_CLIMB_PAST_MODEL,   /* it still climbs at PERF_CEILING_TOP_M,
	                          * where the search stops */
	PERF_NO_CLIMB_OUT,       /* it lifts off but does not climb to
	                          * PERF_LANDING_HEIGHT_M within
	                          * PERF_CLIMB_OUT_LIMIT_S */
	PERF_NO_RESERVE_RULE,    /* a battery: no rule says what reserve it
	                          * keeps */
	PERF_RESERVE_TAKES_ALL,  /* the reserve needs all its fuel, or more */
	PERF_MISSING_COUNT
};

/* The figures that can be missing, each with what belongs to it. */
enum perf_figure {
	PERF_FIG_STALL,          /* stall_speed_mps, cl_max_clean, stall_onset,
	                          * stall_reynolds */
	PERF_FIG_STALL_FLAPS,    /* stall_speed_flaps_mps, cl_max_flaps */
	PERF_FIG_CLIMB,          /* best_climb_mps, best_climb_speed_mps */
	PERF_FIG_CEILING,        /* service_ceiling_m */
	PERF_FIG_ABSOLUTE_CEILING, /* absolute_ceiling_m */
	PERF_FIG_BEST_LD,        /* best_ld, best_ld_speed_mps */
	PERF_FIG_MAX_SPEED,      /* max_speed_mps */
	PERF_FIG_TAKEOFF,        /* takeoff_roll_m, takeoff_speed_mps */
	PERF_FIG_TAKEOFF_DISTANCE, /* takeoff_distance_m */
	PERF_FIG_CRUISE,         /* cruise_cl, drag (C_D0, Oswald, by part) */
	PERF_FIG_LIFT_SLOPE,     /* cl_alpha_per_rad */
	PERF_FIG_CRITICAL_MACH,  /* critical_mach */
	PERF_FIG_CRUISE_CF,      /* cruise_wing_cf */
	PERF_FIG_RANGE,          /* range_m, cruise_lift_to_drag,
	                          * cruise_propulsive_efficiency */
	PERF_FIG_MODES,          /* modes */
	PERF_FIG_ENDURANCE,      /* endurance_s, endurance_speed_mps,
	                          * min_power_speed_mps */
	PERF_FIG_LANDING,        /* landing */
	PERF_FIG_RANGE_RESERVE,  /* range_reserve_m, reserve_fuel_kg */
	PERF_FIG_COUNT
};

/* One speed on the power curves, trimmed level at the cruise altitude. */
struct perf_point {
	double airspeed_mps;
	bool trimmed;                 /* false: cannot fly level at this speed */
	double cl, cd, lift_to_drag;
	double drag_n;                /* thrust required */
	double thrust_available_n;    /* full throttle */
	double power_required_w;      /* drag times speed */
	double power_available_w;     /* thrust times speed */
	double climb_mps;             /* excess power over weight */
	/* At full throttle: fuel burnt (kg/s) and battery power drawn (W). */
	double full_fuel_kgps, full_battery_w;
};

/* What sets the largest crosswind. */
enum perf_crosswind_limit {
	CROSSWIND_BY_RUDDER,          /* the rudder reaches its stop first */
	CROSSWIND_BY_AILERONS,
	CROSSWIND_BY_MODEL            /* PERF_SIDESLIP_LINEAR_RAD, first */
};

struct perf_figures {
	bool trimmable;               /* true when it flies steady and level:
	                               * at the field and at the cruise altitude
	                               * some speed trims (lift equal to weight,
	                               * no pitching moment) with a positive lift
	                               * slope and a finite L/D, and the stall
	                               * speed is found. False: why_untrimmable
	                               * says why, and only mass and balance are
	                               * filled */
	enum perf_missing why_untrimmable;   /* PERF_FOUND when trimmable */
	/* Why each figure is missing, PERF_FOUND when it is there. A missing
	 * figure is 0, never NaN; every one is missing, for why_untrimmable,
	 * when the airplane cannot be trimmed. */
	enum perf_missing missing[PERF_FIG_COUNT];
	/* Mass and balance */
	double mass_kg, fuel_kg, cg_m[3];
	double neutral_point_m, static_margin, mac_m;
	/* The neutral point's own terms (stab_neutral_point() at Mach 0.2,
	 * about the centre of mass): the surfaces' neutral point, the
	 * downwash gradient, C_m_alpha, the downwash's lag, the elevator. */
	struct stab_result stability;
	/* The wing */
	double wing_area_m2, span_m, aspect_ratio, taper, sweep_qc_rad;
	double wing_loading_npm2;
	double cl_alpha_per_rad;      /* whole airplane, tail and downwash in */
	double cl_max_clean, cl_max_flaps;   /* trimmed */
	bool cl_max_trim_limited;     /* the clean C_L,max is where the elevator
	                               * reaches its stop, below the wing's
	                               * stall: the tail cannot hold the nose up
	                               * at more */
	struct stall_onset stall_onset;      /* clean, at the stall speed: where
	                                      * the wing's stall starts and the
	                                      * wing's own C_L,max */
	double stall_reynolds;        /* the wing's, on its mean aerodynamic
	                               * chord, at the clean stall speed */
	/* Power and drag */
	double power_to_weight_wpkg;  /* rated shaft power (propellers) */
	double thrust_to_weight;      /* rated thrust (jets) over weight */
	struct aero_drag drag;        /* at the cruise point */
	/* Speeds (true airspeed) */
	double stall_speed_mps, stall_speed_flaps_mps;   /* at the field */
	double best_ld, best_ld_speed_mps;               /* at cruise altitude */
	double max_speed_mps;         /* level, full throttle, cruise altitude */
	bool max_speed_at_vmo;        /* it is the VMO's: more thrust than drag
	                               * there */
	double best_climb_mps, best_climb_speed_mps;     /* at the field */
	/* Where the best climb, clean and gear up at full throttle, falls to
	 * PERF_SERVICE_CLIMB_MPS and to nothing (standard pressure altitude
	 * with the conditions' ISA offset). */
	double service_ceiling_m, absolute_ceiling_m;
	double takeoff_roll_m, takeoff_speed_mps;
	/* From the start of the roll to PERF_LANDING_HEIGHT_M (50 ft) above
	 * the field, the lift-off's attitude held in the climb-out. */
	double takeoff_distance_m;
	struct perf_landing landing;  /* at the field, the landing flaps (with
	                               * PERF_FIG_LANDING) */
	bool takeoff_ok;              /* lifted off within the simulated limit:
	                               * missing[PERF_FIG_TAKEOFF] is PERF_FOUND */
	/* Cruise */
	double cruise_speed_mps, cruise_cl, cruise_mach;
	double cruise_cl_wing;        /* the wing's own share of it */
	double span_efficiency;       /* the wing's, Trefftz plane, at its
	                               * cruise C_L (with the PERF_FIG_CRUISE
	                               * figures) */
	/* The stability derivatives at the cruise trim about the centre of
	 * mass (with the PERF_FIG_CRUISE figures): the lattice's, with the
	 * bodies' terms added and also kept apart: Munk's to C_n,beta
	 * (cn_beta_bodies), the wing's height on the body to C_l,beta
	 * (cl_beta_bodies, stab_wing_height_roll()), their side force to
	 * C_Y,beta (cy_beta_bodies, stab_bodies_side_force()). */
	struct lattice_stability derivatives;
	double cn_beta_bodies, cl_beta_bodies, cy_beta_bodies;
	/* The dynamic modes at the cruise trim, stick fixed (modes.h), and
	 * the dimensional derivatives they come from (with the
	 * PERF_FIG_MODES figures). */
	struct modes modes;
	struct modes_derivatives modes_derivatives;
	double critical_mach;         /* Korn at the cruise C_L */
	double cruise_reynolds;       /* the wing's, on its mean aerodynamic
	                               * chord */
	double cruise_wing_cf;        /* the wing's skin-friction coefficient */
	double range_m;               /* Breguet at the cruise speed, or
	                               * E eta (L/D) / (m g) */
	/* The range as handbooks and makers publish it, with the fuel kept
	 * back that the rules ask for (perf_reserve_fuel()): Breguet's at the
	 * cruise down to the landing mass with that fuel still aboard. */
	double range_reserve_m, reserve_fuel_kg;
	/* At the cruise altitude: the speed of the least power required,
	 * and the endurance at the speed of the least fuel flow (or battery
	 * power), where it is flown: Breguet's endurance, or E / P. */
	double min_power_speed_mps;
	double endurance_s, endurance_speed_mps;
	double cruise_lift_to_drag;   /* what the range was worked out with */
	double cruise_thrust_sfc_kgpns;   /* a jet's fuel per thrust impulse at
	                                   * the cruise point (else 0) */
	double cruise_propulsive_efficiency;  /* thrust power over shaft power
	                               * (over battery power, electric); 0 for
	                               * a jet */
	bool electric;
	/* The largest crosswind on the approach (perf_crosswind(), at 1.3
	 * times the stall speed with the landing flaps): NAN where the
	 * derivatives or that speed are not found. */
	double crosswind_mps;
	enum perf_crosswind_limit crosswind_limit;
};

/* How much sideslip the linear derivatives are trusted to: beyond it the
 * fin and the wing's roots stall and the moments no longer grow with the
 * angle (Etkin and Reid's small-disturbance theory), so the crosswind
 * figure stops there and says so. */
#define PERF_SIDESLIP_LINEAR_RAD (20.0 * M_PI / 180.0)

/* Whether figure g of f was found. */
bool perf_found(const struct perf_figures *f, enum perf_figure g);

/* The power curves' point at speed v at the cruise altitude. */
enum phys_status perf_point_at(const struct aero_model *m,
    const struct airplane_def *a, const struct perf_conditions *c,
    double altitude_m, double v, struct perf_point *out);

/* n (>= 2) points of the power curves at speeds evenly from v_lo to v_hi
 * (0 < v_lo < v_hi) at altitude_m, gear and flaps up: the drag polar, power
 * required and available, climb. Each trim starts from its neighbour's, so
 * this is much cheaper than n calls of perf_point_at(); the points are the
 * same within the trim's tolerance. */
enum phys_status perf_curve(const struct aero_model *m,
    const struct airplane_def *a, const struct perf_conditions *c,
    double altitude_m, double v_lo, double v_hi, int n,
    struct perf_point *out);

/* Every figure for airplane a. Fails when the airplane cannot be evaluated
 * or balanced (no mass, no wing), or the conditions are out of range. A
 * figure that cannot be found is 0 with its reason in missing[]; an
 * airplane that cannot be trimmed (far too tail-heavy for its elevator, too
 * heavy for its wing below the Mach limit, no speed that trims level) gets
 * its mass and balance, trimmable false and why_untrimmable. */
enum phys_status perf_figures(const struct airplane_def *a,
    const struct clmax_table *table, const struct perf_conditions *c,
    struct perf_figures *out);

/* The fuel reserves. A propeller's, FAR 91.167's for IFR (the Cessna
 * 172S handbook's ranges keep 45 minutes too): 45 minutes at the cruise. A
 * jet's, NBAA's IFR reserves, which business jets' published ranges
 * keep: a 200 nm flight to an alternate at the cruise, then 30 minutes
 * holding at 5000 ft (above the field) at the least fuel flow. Each at
 * the flows of the landing mass: the cruise's (or hold's) scaled by the
 * weight, as at a constant L/D. */
#define PERF_RESERVE_PROPELLER_S 2700.0
#define PERF_RESERVE_ALTERNATE_M 370400.0
#define PERF_RESERVE_HOLD_S 1800.0
#define PERF_RESERVE_HOLD_HEIGHT_M 1524.0

/* The takeoff, flown by the simulator at its fixed step: full throttle
 * from rest at the field, the takeoff flaps, rotation at
 * FLIGHT_ROTATE_OVER_STALL V_stall to the pitch of a lift-off at
 * FLIGHT_LIFTOFF_OVER_STALL V_stall, that pitch held in the climb-out
 * (gear down). Its ground roll (m) and lift-off speed, and its distance
 * over the ground to PERF_LANDING_HEIGHT_M (50 ft, the handbooks'
 * obstacle) above the field, 0 when it does not climb there within
 * PERF_CLIMB_OUT_LIMIT_S of the lift-off (distance may be NULL). False
 * when it does not lift off within PERF_TAKEOFF_LIMIT_S. */
bool perf_takeoff(const struct airplane_def *a, const struct clmax_table *t,
    const struct perf_conditions *c, double *roll_m, double *speed_mps,
    double *distance_m);

/* The largest crosswind (m/s, into *crosswind_mps) an airplane with
 * derivatives d (stability axes, per radian) holds on an approach at
 * v_mps in a steady sideslip, wings near level, its track down the
 * runway: for a sideslip beta the ailerons and rudder that zero the
 * rolling and yawing moments are linear in beta, and the first to reach
 * its stop (FLIGHT_AILERON_MAX_RAD, FLIGHT_RUDDER_MAX_RAD), or
 * PERF_SIDESLIP_LINEAR_RAD, sets the largest beta (which, into *limit);
 * the crosswind is v sin(beta). False when the controls cannot hold any
 * sideslip (no rudder or no ailerons). */
bool perf_crosswind(const struct lattice_stability *d, double v_mps,
    double *crosswind_mps, enum perf_crosswind_limit *limit);

/* The landing, flown by the simulator with the landing autopilot
 * (pilot_land()): from PERF_LANDING_HEIGHT_M above the field at
 * approach_mps (1.3 times the stall speed with the landing flaps), power
 * off, the landing flaps and the gear down, flared, touched down and
 * braked to a stop, into out. False when it does not come to a stop in
 * one piece within PERF_LANDING_LIMIT_S (out->end says how it ended). */
bool perf_landing(const struct airplane_def *a, const struct clmax_table *t,
    const struct perf_conditions *c, double approach_mps,
    struct perf_landing *out);

/* Breguet range (m) of a propeller airplane: eta / (c g) (L/D)
 * ln(m0 / m1), c the power-specific fuel consumption (kg/J). */
double perf_breguet_propeller(double eta, double sfc_kgpj, double lift_to_drag,
    double m0_kg, double m1_kg);

/* Breguet range (m) of a jet: V / (c g) (L/D) ln(m0 / m1), c the
 * thrust-specific fuel consumption (kg/(N s)). */
double perf_breguet_jet(double v_mps, double sfc_kgpns, double lift_to_drag,
    double m0_kg, double m1_kg);

/* Range (m) on batteries: E eta (L/D) / (m g). */
double perf_electric_range(double energy_j, double eta_total,
    double lift_to_drag, double mass_kg);

#endif
