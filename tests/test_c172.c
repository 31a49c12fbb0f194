/*
 * The starter trainer (data/designs/trainer.json, a Cessna 172S-like
 * airplane) against the 172S's Pilot's Operating Handbook, with the shipped
 * section table (data/airfoils/clmax.json): the whole chain from the design
 * file and its sections to the simulator.
 *
 * [POH] Cessna Model 172S Pilot's Operating Handbook, section 5, at
 *       2550 lb (1157 kg), sea level, standard day: stall speeds at the
 *       most forward centre of mass, power off, 53 KCAS flaps up,
 *       50 KCAS flaps 10 deg and 48 KCAS flaps 30 deg (its single-slotted
 *       flaps' whole travel); takeoff ground roll 960 ft (short field,
 *       flaps 10 deg, paved, dry) and 1630 ft to clear a 50 ft
 *       obstacle (both interpolated to 15 C between the table's 10 and
 *       20 C); maximum rate of climb 730 ft/min;
 *       maximum speed about 126 KTAS at sea level; short-field landing
 *       (flaps 30 deg, power off, 61 KIAS, maximum braking, paved, dry)
 *       ground roll 575 ft, total distance over a 50 ft obstacle
 *       1335 ft.
 *       Section 4: maximum demonstrated crosswind velocity 15 kt.
 * [FAR 23.233(a)] 14 CFR 23.233: a 90-degree crosswind component of not
 *       less than 0.2 V_SO must be demonstrated safe for takeoff and
 *       landing.
 * [TCDS] FAA type certificate data sheet 3A12 (Cessna 172), the 172S's
 *       McCauley 1A170E/JHA7660 propeller (76 in, 60 in of pitch) on its
 *       IO-360-L2A (180 hp at 2700 rpm): static rpm at full throttle not
 *       under 2300 and not over 2420.
 *
 * [Roskam] J. Roskam, Airplane Flight Dynamics and Automatic Flight
 *       Controls, Part I, appendix B, "airplane A", a Cessna 182 in cruise,
 *       the 172's larger sibling of the same layout: C_Y_beta -0.31,
 *       C_l_beta -0.089, C_n_beta 0.065, C_l_p -0.47, C_n_r -0.099,
 *       C_m_q -12.4, C_L_alphadot 1.7, C_m_alphadot -5.2, C_m_de -1.28;
 *       the controls C_l_da 0.229, C_n_da -0.0216, C_n_dr -0.0645
 *       (rudder trailing edge left positive), C_Y_dr 0.187.
 *       Held: the roll damping (15 %), the yaw damping and the downwash
 *       lag (30 %: a sibling, not the airplane), the sideslip terms with
 *       the bodies' shares (20 to 35 %, each said where it is held) and
 *       every sign.
 *
 * Tolerances: 2 kt on each stall (issues 15's and 17's band), 15 % on
 * the ground roll
 * (the handbook's figures are for a new airplane and a skilled pilot),
 * 10 % on the climb (the model leaves out the extra cooling drag at climb
 * power and the slipstream over the wing: it comes out high, about +5 %)
 * and on the top speed, 1 500 ft on the ceiling.
 */
#include <stdio.h>
#include <string.h>

#include "../src/model/clmax_file.h"
#include "../src/model/design_file.h"
#include "../src/model/polar_file.h"
#include "../src/physics/perf.h"
#include "test_util.h"

#define KT 0.514444
#define FT 0.3048

static struct clmax_table shipped;
static struct perf_figures f;
static struct airplane_def c172;     /* as setup() loads it */

static int setup(void **state)
{
	char path[1024], err[512];
	static struct design d;
	struct airplane_def a;
	struct perf_conditions c = perf_default_conditions();

	(void)state;
	snprintf(path, sizeof path, "%s/airfoils/clmax.json", test_data_dir());
	if (!clmax_file_load(path, &shipped, NULL, err, sizeof err)) {
		print_error("%s\n", err);
		return -1;
	}
	snprintf(path, sizeof path, "%s/airfoils/polars", test_data_dir());
	polars_use_dir(path);
	snprintf(path, sizeof path, "%s/designs/trainer.json", test_data_dir());
	if (!design_load(path, &d, err, sizeof err)) {
		print_error("%s\n", err);
		return -1;
	}
	c.rough_surface = true;   /* as the trainer states: riveted metal */
	/* Full tanks, two front seats of 80 kg and 107 kg of passengers and
	 * bags: 1157 kg, with the cabin load forward, near the forward limit. */
	d.parts[design_find_part(&d, "tank-left")].fuel_kg = 72.0;
	d.parts[design_find_part(&d, "tank-right")].fuel_kg = 72.0;
	d.parts[design_find_part(&d, "passenger")].mass_kg = 80.0 + 107.0;
	d.parts[design_find_part(&d, "cabin")].x_m -= 0.25;
	if (!design_to_airplane(&d, &a, NULL, err, sizeof err)) {
		print_error("%s\n", err);
		return -1;
	}
	c.cruise_altitude_m = 0.0;
	c.takeoff_flap_setting = 0.25;   /* 10 of 40 deg */
	c.landing_flap_setting = 0.75;   /* 30 of 40 deg */
	c172 = a;
	return perf_figures(&a, &shipped, &c, &f) == PHYS_OK ? 0 : -1;
}

static void test_the_weight_is_the_handbooks(void **state)
{
	(void)state;
	assert_near(f.mass_kg, 1157.0, 5.0);
	assert_true(f.static_margin > 0.15);   /* forward */
}

static void test_stall_speeds(void **state)
{
	(void)state;
	/* [POH] */
	print_message("stall %.1f kt clean, %.1f kt flaps 30, C_L,max %.3f\n",
	    f.stall_speed_mps / KT, f.stall_speed_flaps_mps / KT, f.cl_max_clean);
	assert_near(f.stall_speed_mps / KT, 53.0, 2.0);
	assert_near(f.stall_speed_flaps_mps / KT, 48.0, 2.0);
	/* The 172's wing stalls at the root first: its ailerons keep working. */
	assert_string_equal(f.stall_onset.where, "root");
}

/* [POH] Flaps 10 deg, the takeoff's: 50 KCAS. The first degrees of a
 * slotted flap give less of its increment than its last (DATCOM's k2 k3:
 * 14 % of the reference deflection's at 10 deg, 66 % at 30), so the model
 * comes out 2.6 kt high: the 172's flaps run aft on their tracks in their
 * first degrees, which DATCOM's law for a flap that turns about its hinge
 * does not know. Held to 3 kt, never below the handbook's. */
static void test_stall_speed_flaps_10(void **state)
{
	struct perf_conditions c = perf_default_conditions();
	struct perf_figures ten;

	(void)state;
	c.cruise_altitude_m = 0.0;
	c.takeoff_flap_setting = c.landing_flap_setting = 0.25;
	assert_int_equal(perf_figures(&c172, &shipped, &c, &ten), PHYS_OK);
	print_message("stall %.1f kt flaps 10\n", ten.stall_speed_flaps_mps / KT);
	assert_true(ten.stall_speed_flaps_mps / KT > 50.0);
	assert_near(ten.stall_speed_flaps_mps / KT, 50.0, 3.0);
}

/* The Reynolds number the wing stalls at: the handbook's 53 kt on the
 * 172's mean aerodynamic chord of 58.8 in (1.49 m), in sea-level air of the
 * 1976 standard (nu = 1.4607e-5 m2/s): 2.78 million, within 10 % (6 % from
 * the stall speed, a few from the chord). */
static void test_reynolds_number_at_the_stall(void **state)
{
	(void)state;
	assert_rel(f.stall_reynolds, 53.0 * KT * 1.49 / 1.4607e-5, 0.10);
}

/* [POH] The landing, flown by the landing autopilot from 50 ft at 1.3
 * V_stall (the handbook's 61 KIAS is 1.27 of its 48 KCAS): within 25 %
 * (the handbook's pilot holds the airplane off longer and touches down
 * slower, and its braking is a test pilot's). */
static void test_landing_distance(void **state)
{
	(void)state;
	print_message("landing %.0f ft over 50 ft, ground roll %.0f ft, "
	    "touchdown %.1f kt\n", f.landing.distance_m / FT,
	    f.landing.roll_m / FT, f.landing.touchdown_mps / KT);
	assert_true(perf_found(&f, PERF_FIG_LANDING));
	assert_rel(f.landing.distance_m / FT, 1335.0, 0.25);
	assert_rel(f.landing.roll_m / FT, 575.0, 0.25);
	/* It touches down gently, slower than it came. */
	assert_true(f.landing.sink_mps < 1.5);
	assert_true(f.landing.touchdown_mps < f.landing.approach_mps);
}

static void test_takeoff_ground_roll(void **state)
{
	(void)state;
	assert_true(f.takeoff_ok);
	print_message("takeoff roll %.0f ft, lift-off %.1f kt\n", f.takeoff_roll_m / FT, f.takeoff_speed_mps / KT);
	assert_rel(f.takeoff_roll_m / FT, 960.0, 0.15);
}

/* [POH] The takeoff over a 50 ft obstacle, 1630 ft: within 15 %, as the
 * roll (the handbook's pilot climbs at 56 KIAS; this one holds the
 * lift-off's attitude and gains speed). */
static void test_takeoff_over_50_ft(void **state)
{
	(void)state;
	assert_true(perf_found(&f, PERF_FIG_TAKEOFF_DISTANCE));
	print_message("takeoff over 50 ft %.0f ft\n", f.takeoff_distance_m / FT);
	assert_rel(f.takeoff_distance_m / FT, 1630.0, 0.15);
	assert_true(f.takeoff_distance_m > f.takeoff_roll_m);
}

/* [POH] 730 ft/min. The model's comes out 5 % high: its propeller
 * (propeller.h) is as efficient as a measured one at the same advance
 * ratio, and the slipstream's drag over the fuselage and cowling takes
 * 5 % of its thrust (flight.h), but its drag at the climb's C_L of 1 is
 * still low (L/D 12.2 there, where the 172's best glide is 9 to 1 with
 * the propeller windmilling): no extra cooling drag at climb power, no
 * slipstream over the wing's root and the struts. Held to 10 %. */
static void test_best_rate_of_climb(void **state)
{
	(void)state;
	print_message("best climb %.0f ft/min at %.0f KTAS\n",
	    f.best_climb_mps / (FT / 60.0), f.best_climb_speed_mps / KT);
	assert_rel(f.best_climb_mps / (FT / 60.0), 730.0, 0.10);
	/* ... at about the handbook's best-rate speed, 74 KIAS. */
	assert_near(f.best_climb_speed_mps / KT, 76.0, 10.0);
}

/* [TCDS]: the engine's torque at full throttle, the 180 hp's at 2700 rpm,
 * against what the propeller absorbs at rest: 2389 rpm. The family's
 * chord (0.08 D) was set from this one figure (at 0.066 D, 5 in on 76,
 * the propeller turned 2663), so it is held here to stay inside the
 * band. */
static void test_static_rpm(void **state)
{
	struct atmo_state at;
	struct prop_air air;
	struct prop_output o;

	(void)state;
	assert_int_equal(atmo_at(0.0, 0.0, &at), PHYS_OK);
	air = prop_air_of(&at);
	assert_int_equal(prop_engine_output(&c172.engines[0].prop, 1.0, &air, 0.0,
	    &o), PHYS_OK);
	print_message("static %.0f rpm, %.0f lbf, %.0f hp\n", o.rpm,
	    o.thrust_n / 4.4482216, o.shaft_power_w / 745.7);
	assert_true(o.rpm > 2300.0 && o.rpm < 2420.0);
	assert_false(o.rpm_limited);
}

/* [POH] service ceiling 14 000 ft at 2550 lb; issue 17 asks for it within
 * 1 500 ft. The model's comes out some 1 200 ft high, as its climb is
 * high by some 35 ft/min at every height (see the climb); the absolute
 * ceiling above it by some 2 000 ft, as 100 ft/min at the handbook's
 * fall of 45 ft/min per 1000 ft is. */
static void test_ceiling(void **state)
{
	(void)state;
	print_message("service ceiling %.0f ft, absolute %.0f ft\n",
	    f.service_ceiling_m / FT, f.absolute_ceiling_m / FT);
	assert_true(perf_found(&f, PERF_FIG_CEILING));
	assert_true(perf_found(&f, PERF_FIG_ABSOLUTE_CEILING));
	assert_near(f.service_ceiling_m / FT, 14000.0, 1500.0);
	assert_near((f.absolute_ceiling_m - f.service_ceiling_m) / FT, 2200.0,
	    700.0);
}

static void test_top_speed(void **state)
{
	(void)state;
	print_message("top speed %.1f KTAS\n", f.max_speed_mps / KT);
	assert_rel(f.max_speed_mps / KT, 126.0, 0.10);
}

/* [Roskam]'s derivatives against the trainer's at its cruise, all
 * printed for the notes. */
static void test_derivatives(void **state)
{
	const struct lattice_stability *d = &f.derivatives;

	(void)state;
	print_message("C_l_da %.3f (0.229), C_n_da %.4f, C_n_dr %.4f (0.0645), "
	    "C_Y_dr %.3f (-0.187), C_l_dr %.4f (-0.0147)\n", d->cl_da,
	    d->cn_da, d->cn_dr, d->cy_dr, d->cl_dr);
	print_message("C_n_p %.4f, C_l_r %.4f, C_Y_p %.4f, C_Y_r %.4f\n",
	    d->cn_p, d->cl_r, d->cy_p, d->cy_r);
	print_message("C_Y_beta %.3f (-0.31), C_l_beta %.3f (-0.089), C_n_beta "
	    "%.3f (0.065), C_l_p %.3f (-0.47), C_n_r %.3f (-0.099), C_m_q %.2f "
	    "(-12.4), C_L_alphadot %.2f (1.7), C_m_alphadot %.2f (-5.2), C_m_de "
	    "%.2f (-1.28)\n", d->cy_beta, d->cl_beta, d->cn_beta, d->cl_p,
	    d->cn_r, d->cm_q, f.stability.cl_alphadot_per_rad, f.stability.cm_alphadot_per_rad,
	    f.stability.cm_elevator_per_rad);
	assert_rel(d->cl_p, -0.47, 0.15);
	/* The yaw damping within 35 % (measured -0.132): the fin's end plate
	 * at the body, which brings C_n_beta to the 182's, raises the fin's
	 * share of it as much, and the lattice's fin damps yaw a third more
	 * than Roskam's estimate. */
	assert_rel(d->cn_r, -0.099, 0.35);
	/* The weathercock stability, within 20 % (measured 0.074; 0.060 with
	 * slender-body theory's Munk factor for the body, 0.035 without the
	 * fin's end plate). */
	assert_rel(d->cn_beta, 0.065, 0.20);
	assert_rel(f.stability.cm_alphadot_per_rad, -5.2, 0.30);
	assert_rel(f.stability.cl_alphadot_per_rad, 1.7, 0.30);
	assert_true(d->cn_beta > 0.0 && d->cl_beta < 0.0 && d->cy_beta < 0.0);
	/* The side force with the body's (DATCOM's -2 K_i S_0 / S, K_i 1.85
	 * for the high wing), within 25 % (measured -0.370: the fin -0.233,
	 * the body -0.137). */
	assert_rel(d->cy_beta, -0.31, 0.25);
	assert_true(f.cy_beta_bodies < 0.0);
	/* The dihedral effect with the high wing's share (DATCOM's, as the
	 * figures carry it), within 35 % (measured -0.062; the surfaces
	 * alone give -0.028). */
	assert_rel(d->cl_beta, -0.089, 0.35);
	assert_true(f.cl_beta_bodies < 0.0);
	/* [Roskam]'s adverse yaw, within 30 % (measured -0.0226). */
	assert_rel(d->cn_da, -0.0216, 0.30);
	assert_true(f.stability.cm_elevator_per_rad < 0.0);
	/* The rudder, nose right positive here (Roskam's sign is the other
	 * way); the ailerons roll right, some third more than the 182's, as
	 * thin-airfoil theory's effectiveness is a real flap's at best. */
	assert_rel(d->cn_dr, 0.0645, 0.30);
	assert_true(d->cy_dr < 0.0);
	assert_true(d->cl_da > 0.229 && d->cl_da < 1.5 * 0.229);
}

/* The largest crosswind the rudder and ailerons hold on the approach is
 * at least what the 172S demonstrated ([POH], 15 kt) and what its
 * certification asks ([FAR 23.233(a)], 0.2 V_SO at 48 KCAS): measured
 * 21.4 kt, where the linear derivatives stop being trusted (20 degrees of
 * sideslip), pilots' reports of the 172 near 20 kt. */
static void test_crosswind(void **state)
{
	(void)state;
	print_message("largest crosswind %.1f kt (limit %d)\n",
	    f.crosswind_mps / KT, (int)f.crosswind_limit);
	assert_true(f.crosswind_mps / KT >= 15.0);
	assert_true(f.crosswind_mps / KT >= 0.2 * 48.0);
	assert_true(f.crosswind_mps / KT <= 30.0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_the_weight_is_the_handbooks),
		cmocka_unit_test(test_stall_speeds),
		cmocka_unit_test(test_stall_speed_flaps_10),
		cmocka_unit_test(test_reynolds_number_at_the_stall),
		cmocka_unit_test(test_takeoff_ground_roll),
		cmocka_unit_test(test_takeoff_over_50_ft),
		cmocka_unit_test(test_landing_distance),
		cmocka_unit_test(test_best_rate_of_climb),
		cmocka_unit_test(test_static_rpm),
		cmocka_unit_test(test_ceiling),
		cmocka_unit_test(test_top_speed),
		cmocka_unit_test(test_derivatives),
		cmocka_unit_test(test_crosswind),
	};
	return cmocka_run_group_tests_name("c172", tests, setup, NULL);
}
