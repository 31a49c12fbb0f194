/*
 * Missions: the shipped ones load; every kind of bad mission file gets a
 * message naming the file and the field; each requirement kind is judged
 * against figures worked out independently here; the allowed changes are
 * enforced.
 */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/mission/progress.h"
#include "../src/mission/require.h"
#include "../src/model/clmax_file.h"
#include "../src/model/design_file.h"
#include "../src/model/polar_file.h"
#include "../src/physics/mass.h"
#include "../src/physics/perf.h"
#include "test_util.h"

static char err[2048];
static struct clmax_table table;
static struct mission m;

static int setup(void **state);

static int setup_all(void **state)
{
	return test_make_dir(state) == 0 ? setup(state) : -1;
}

static int setup(void **state)
{
	char path[1024];

	(void)state;
	/* The sections' polars, as the game reads them. */
	snprintf(path, sizeof path, "%s/airfoils/polars", test_data_dir());
	polars_use_dir(path);
	snprintf(path, sizeof path, "%s/airfoils/clmax.json", test_data_dir());
	return clmax_file_load(path, &table, NULL, err, sizeof err) ? 0 : -1;
}

static const char *head =
    "{\"format\": \"rbt-mission\", \"version\": 1, \"id\": \"t\", "
    "\"title\": \"T\", \"goal\": \"g\", \"briefing\": [\"b\"], "
    "\"design\": \"designs/trainer.json\", ";

/* A mission from the head and the rest. */
static bool parse_with(const char *rest)
{
	char text[4096];

	snprintf(text, sizeof text, "%s%s", head, rest);
	return mission_parse("m.json", text, strlen(text), test_data_dir(), &m,
	    err, sizeof err);
}

static void expect_bad(const char *rest, const char *want)
{
	if (parse_with(rest))
		fail_msg("loaded, but should fail with '%s'", want);
	if (strncmp(err, "m.json: ", 8) != 0 || strstr(err, want) == NULL)
		fail_msg("message '%s' lacks '%s'", err, want);
}

/* Every campaign mission loads, teaches one idea with where a book
 * explains it, and gives a hint for each requirement; the campaign holds
 * at least 20 of them, 8 declaring the changes their lesson needs (which
 * `mission check` in `make test` proves). */
static void test_shipped_missions_load(void **state)
{
	DIR *dir = opendir("missions");
	const struct dirent *e;
	int n = 0, trade_offs = 0;

	(void)state;
	assert_non_null(dir);
	while ((e = readdir(dir)) != NULL) {
		char path[512];
		size_t len = strlen(e->d_name);
		if (len < 5 || strcmp(e->d_name + len - 5, ".json") != 0)
			continue;
		snprintf(path, sizeof path, "missions/%s", e->d_name);
		if (!mission_load(path, test_data_dir(), &m, err, sizeof err))
			fail_msg("%s", err);
		assert_true(m.n_requirements > 0);
		assert_true(m.n_solution > 0);
		assert_true(m.n_briefing > 0);
		if (strcmp(m.id, "tutorial") == 0)
			assert_true(m.n_steps >= 8);     /* the tutorial's script */
		if (strlen(m.reading) < 20)
			fail_msg("%s: no reading", path);
		for (int k = 0; k < m.n_requirements; k++)
			assert_true(strlen(m.requirements[k].hint) > 10);
		trade_offs += m.min_changes >= 2;
		n++;
	}
	closedir(dir);
	assert_true(n >= 20);
	assert_true(trade_offs >= 8);
}

static void test_bad_missions(void **state)
{
	(void)state;
	expect_bad("\"requirements\": []}", "requirements: must be");
	/* A lesson needs two changes at least, whole ones. */
	expect_bad("\"min_changes\": 1, \"requirements\": [{\"id\": \"a\", "
	    "\"figure\": \"mass_kg\", \"at_most\": 1}]}", "min_changes: must be "
	    "a whole number from 2 to 8");
	expect_bad("\"min_changes\": 2.5, \"requirements\": [{\"id\": \"a\", "
	    "\"figure\": \"mass_kg\", \"at_most\": 1}]}", "min_changes: must be");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"stall_sped_m_s\", \"at_most\": 25}]}",
	    "requirements[0].figure: 'stall_sped_m_s' is not a figure; did you "
	    "mean 'stall_speed_m_s'?");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"stall_speed_m_s\"}]}", "requirements[0]: needs exactly one of "
	    "at_most, at_least or between");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"stall_speed_m_s\", \"between\": [30, 20]}]}",
	    "requirements[0].between: must be [LOW, HIGH]");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"mass_kg\", \"at_most\": 1}, {\"id\": \"a\", \"figure\": "
	    "\"mass_kg\", \"at_least\": 0}]}",
	    "requirements[1].id: 'a' is already the id of requirements[0]");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"climb_time_s\", \"at_most\": 240}]}",
	    "requirements[0].altitude_m: a climb_time_s needs the height");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1, \"field_m\": 9000}]}",
	    "requirements[0].field_m: must be a number from -400 to 5000");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"best_ld\", "
	    "\"at_least\": 1, \"surface\": \"wet\"}]}",
	    "requirements[0].surface: must be \"clean\" or \"rough\"");
	expect_bad("\"changes\": {\"parts\": [{\"part\": \"rudder\"}]}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}", "changes.parts[0].part: the start design has no "
	    "part 'rudder'");
	expect_bad("\"changes\": {\"parts\": [{\"part\": \"wing\", \"params\": "
	    "{\"span_m\": [1]}}]}, \"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"mass_kg\", \"at_most\": 1}]}",
	    "changes.parts[0].params.span_m: must be [MIN, MAX] or true");
	expect_bad("\"changes\": {\"parts\": [{\"part\": \"wing\", \"params\": "
	    "{\"spam_m\": true}}]}, \"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"mass_kg\", \"at_most\": 1}]}",
	    "changes.parts[0].params.spam_m: no such parameter");
	expect_bad("\"changes\": {\"budget\": {\"changes\": 1.5}}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}", "changes.budget.changes: must be a whole number");
	expect_bad("\"changes\": {\"budget\": {\"changes\": 0}}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}", "changes.budget.changes: must be a number from 1 "
	    "to 100");
	expect_bad("\"changes\": {\"budget\": {\"money\": 5}}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}", "changes.budget.money: unknown field");
	expect_bad("\"changes\": {\"budget\": 3}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}", "changes.budget: must be an object");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"say\": \"hi\", \"until\": "
	    "\"sunrise\"}]}", "steps[0].until: 'sunrise' is not \"command NAME\"");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"until\": \"liftoff\"}]}",
	    "steps[0].say: missing");
	/* An allowed change may name one panel, one that the part has, and
	 * lists each part (or each of its panels) once. */
	expect_bad("\"changes\": {\"parts\": [{\"part\": \"wing\", \"panel\": 0, "
	    "\"params\": {\"twist_deg\": true}}]}, \"requirements\": [{\"id\": "
	    "\"a\", \"figure\": \"mass_kg\", \"at_most\": 1}]}",
	    "changes.parts[0].panel: must be a panel's number, 1 to");
	expect_bad("\"changes\": {\"parts\": [{\"part\": \"wing\", \"panel\": 3, "
	    "\"params\": {\"twist_deg\": true}}]}, \"requirements\": [{\"id\": "
	    "\"a\", \"figure\": \"mass_kg\", \"at_most\": 1}]}",
	    "changes.parts[0].panel: 'wing' has no panel 3");
	expect_bad("\"changes\": {\"parts\": [{\"part\": \"wing\", \"params\": "
	    "{\"twist_deg\": true}}, {\"part\": \"wing\", \"params\": "
	    "{\"taper\": true}}]}, \"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"mass_kg\", \"at_most\": 1}]}", "changes.parts[1]: 'wing' is already "
	    "listed, at changes.parts[0]");
	/* A step that asks for a prediction says what, of which kind, and
	 * waits for it; only such a step waits for "predicted". */
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"say\": \"hi\", \"until\": "
	    "\"predicted\", \"predict\": {\"figure\": \"best_ld\", \"kind\": "
	    "\"guess\"}}]}", "steps[0].predict.kind: must be \"direction\"");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"say\": \"hi\", \"until\": "
	    "\"predicted\", \"predict\": {\"figure\": \"climb_time_s\", "
	    "\"kind\": \"value\"}}]}", "steps[0].predict.figure: 'climb_time_s' is "
	    "not a figure the analysis gives");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"say\": \"hi\", \"until\": "
	    "\"liftoff\", \"predict\": {\"figure\": \"best_ld\", \"kind\": "
	    "\"direction\"}}]}", "steps[0]: a step that asks for a prediction "
	    "waits until \"predicted\"");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"say\": \"hi\", \"until\": "
	    "\"predicted\"}]}", "a step that asks for a prediction waits");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"steps\": [{\"say\": \"hi\", \"until\": "
	    "\"predicted\", \"predict\": {\"figure\": \"best_ld\", \"kind\": "
	    "\"direction\", \"tolerance\": 0.1}}]}", "steps[0].predict.tolerance: "
	    "only a \"value\" has one");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"solutoin\": []}",
	    "solutoin: unknown field; did you mean 'solution'?");
	{
		char text[512];
		snprintf(text, sizeof text, "{\"format\": \"rbt-mission\", \"version\": "
		    "1, \"id\": \"t\", \"title\": \"T\", \"goal\": \"g\", \"briefing\": "
		    "[\"b\"], \"design\": \"../../etc/passwd\", \"requirements\": []}");
		assert_false(mission_parse("m.json", text, strlen(text),
		    test_data_dir(), &m, err, sizeof err));
		assert_non_null(strstr(err, "design: a path under the data "
		    "directory"));
		snprintf(text, sizeof text, "{\"format\": \"rbt-mission\", \"version\": "
		    "1, \"id\": \"t\", \"title\": \"T\", \"goal\": \"g\", \"briefing\": "
		    "[\"b\"], \"design\": \"designs/none.json\", \"requirements\": []}");
		assert_false(mission_parse("m.json", text, strlen(text),
		    test_data_dir(), &m, err, sizeof err));
		assert_non_null(strstr(err, "design: "));
		assert_non_null(strstr(err, "none.json: No such file"));
	}
	{
		const char *text = "{\"format\": \"rbt-mission\", \"version\": 1, "
		    "\"id\": \"t\", \"title\": \"T\", \"goal\": \"g\", "
		    "\"briefing\": [\"a bell\\u0007\"], \"design\": "
		    "\"designs/trainer.json\", \"requirements\": [{\"id\": \"a\", "
		    "\"figure\": \"mass_kg\", \"at_most\": 1}]}";
		assert_false(mission_parse("m.json", text, strlen(text),
		    test_data_dir(), &m, err, sizeof err));
		assert_non_null(strstr(err, "briefing[0]: holds U+0007, a control "
		    "character, at character 7"));
	}
}

/* Ranges and limits no airplane can reach are refused at load: a reversed
 * [5, 1] or a limit of 1e308 loaded, and were never met. */
static void test_ranges_and_limits_in_reach(void **state)
{
	static const char *const req = "\"requirements\": [{\"id\": \"a\", "
	    "\"figure\": \"mass_kg\", \"at_most\": 1}]}";
	char rest[1024];

	(void)state;
	snprintf(rest, sizeof rest, "\"changes\": {\"parts\": [{\"part\": "
	    "\"wing\", \"params\": {\"span_m\": [5, 1]}}]}, %s", req);
	expect_bad(rest, "changes.parts[0].params.span_m: [5, 1] must be [MIN, "
	    "MAX], low first, within 0.05 to 40 m");
	snprintf(rest, sizeof rest, "\"changes\": {\"parts\": [{\"part\": "
	    "\"wing\", \"params\": {\"span_m\": [1, 1e308]}}]}, %s", req);
	expect_bad(rest, "changes.parts[0].params.span_m: [1, 1e+308] must be "
	    "[MIN, MAX], low first, within 0.05 to 40 m");
	snprintf(rest, sizeof rest, "\"changes\": {\"parts\": [{\"part\": "
	    "\"wing\", \"params\": {\"panels\": [1, 9]}}]}, %s", req);
	expect_bad(rest, "changes.parts[0].params.panels: [1, 9] must be [MIN, "
	    "MAX], low first, within 1 to 4");
	snprintf(rest, sizeof rest, "\"changes\": {\"parts\": [{\"part\": "
	    "\"wing\", \"params\": {\"naca\": [0, 1]}}]}, %s", req);
	expect_bad(rest, "changes.parts[0].params.naca: takes only true");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"stall_speed_m_s\", \"at_most\": 1e308}]}",
	    "requirements[0].at_most: 1e+308 is out of any airplane's reach: a "
	    "stall speed is from 0 to 300 m/s (the analysis searches speeds below "
	    "Mach 0.88, 300 m/s at sea level)");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": \"range_m\", "
	    "\"at_least\": -5}]}", "requirements[0].at_least: -5 is out of any "
	    "airplane's reach: a range is from 0 to 4e+07 m");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"mass_kg\", \"at_most\": 1}, {\"id\": \"b\", \"figure\": "
	    "\"static_margin\", \"between\": [0.05, 1e308]}]}",
	    "requirements[1].between[1]: 1e+308 is out of any airplane's reach: a "
	    "static margin is from -1 to 1");
	expect_bad("\"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"climb_time_s\", \"at_most\": 3600, \"altitude_m\": 300}]}",
	    "requirements[0].at_most: 3600 is out of any airplane's reach: a time "
	    "to climb is from 0 to 1800 s (the climb-out autopilot flies for at "
	    "most 30 minutes)");
	/* The edges themselves are fine. */
	assert_true(parse_with("\"changes\": {\"parts\": [{\"part\": \"wing\", "
	    "\"params\": {\"span_m\": [0.05, 40], \"panels\": [1, 4], \"naca\": "
	    "true}}]}, \"requirements\": [{\"id\": \"a\", \"figure\": "
	    "\"critical_mach\", \"between\": [0, 1]}]}"));
}

/* A mission's prepare and solution run only the design's edits: any other
 * command, however it is spelt (a prefix, quotes, blanks, an option first,
 * capitals), is refused where the file is loaded, with the field. A
 * mission that ran 'mission start' of itself recursed until the stack
 * overflowed. */
static void test_missions_run_only_edits(void **state)
{
	static const char *const hostile[] = {
		"mission start t",
		"mission check missions/01-stubby-wing.json",
		"mission grade t trainer",
		"mission retry",
		"miss start t",
		"m start t",
		"\\\"mission\\\" start t",
		"mi\\\"ssion\\\" start t",
		"   mission start t",
		"--json mission start t",
		"MISSION start t",
		"ad wing-drone",
		"sav",
		"open trainer",
		"new",
		"save /tmp/x.json",
		"fly",
		"simulate --trace /tmp/t.csv",
		"recover",
		"units aviation",
		"quit",
	};
	const char *lists[] = { "prepare", "solution" };
#define N_HOSTILE (sizeof hostile / sizeof hostile[0])
	char rest[1024], want[512];

	(void)state;
	for (size_t l = 0; l < 2; l++) {
		for (size_t i = 0; i < N_HOSTILE; i++) {
			snprintf(rest, sizeof rest, "\"%s\": [\"move cabin 0.1\", "
			    "\"%s\"], \"requirements\": [{\"id\": \"a\", "
			    "\"figure\": \"mass_kg\", \"at_most\": 1}]}", lists[l],
			    hostile[i]);
			snprintf(want, sizeof want, "%s[1]: '", lists[l]);
			expect_bad(rest, want);
			expect_bad(rest, "' is not a command a mission may run (they "
			    "are: add, remove, move, rotate, set, undo, redo, each "
			    "written in full)");
		}
	}
	/* A line that does not split is refused as the prompt refuses it. */
	expect_bad("\"prepare\": [\"set wing name \\\"Clipped\"], "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}", "prepare[0]: 'set wing name \"Clipped': a quote "
	    "(\") is not closed");
	/* The edits load, in any spelling that splits to them; a comment runs
	 * nothing. */
	assert_true(parse_with("\"prepare\": [\"add tank-nose\", \"remove "
	    "tank-nose\", \"  move cabin 0.1\", \"rotate wing 1\", \"\\\"set\\\" "
	    "wing name \\\"A wing\\\"\", \"undo\", \"redo\", \"# mission start "
	    "t\"], \"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}"));
	assert_int_equal(m.n_prepare, 8);
	for (const char *const *c = mission_commands(); *c != NULL; c++)
		assert_true(mission_command_allowed(*c));
	assert_false(mission_command_allowed("mission"));
	assert_false(mission_command_allowed("se"));
}

/* The judge's numbers are the figures', at the requirement's conditions:
 * worked out here with perf_figures directly. */
static void test_judged_like_the_figures(void **state)
{
	struct req_result res[MISSION_REQUIREMENTS_MAX];
	struct airplane_def a;
	struct perf_conditions c = perf_default_conditions();
	struct perf_figures f;

	(void)state;
	assert_true(parse_with("\"requirements\": ["
	    "{\"id\": \"s\", \"figure\": \"stall_speed_m_s\", \"at_most\": 28},"
	    "{\"id\": \"t\", \"figure\": \"takeoff_ground_roll_m\", \"at_most\": "
	    "600, \"field_m\": 1600, \"isa_dt_k\": 20},"
	    "{\"id\": \"l\", \"figure\": \"best_ld\", \"at_least\": 20},"
	    "{\"id\": \"m\", \"figure\": \"static_margin\", \"between\": [0.05, "
	    "0.25]},"
	    "{\"id\": \"d\", \"figure\": \"static_margin_empty\", \"between\": "
	    "[0.05, 0.3]},"
	    "{\"id\": \"c\", \"figure\": \"cruise_cl\", \"at_most\": 0.5, "
	    "\"speed_m_s\": 60, \"altitude_m\": 2000},"
	    "{\"id\": \"k\", \"figure\": \"climb_time_s\", \"at_most\": 240, "
	    "\"altitude_m\": 300},"
	    "{\"id\": \"w\", \"figure\": \"mass_kg\", \"at_most\": 1200}]}"));
	assert_int_equal(mission_judge(&m, &m.start, &table, res), 7);
	design_conditions(&m.start, &c);
	assert_true(design_to_airplane(&m.start, &a, NULL, err, sizeof err));
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[0].value, f.stall_speed_mps, 1e-9);
	assert_true(res[0].met);
	c.field_elevation_m = 1600.0;
	c.isa_offset_k = 20.0;
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[1].value, f.takeoff_roll_m, 1e-9);
	assert_true(res[1].met);
	assert_false(res[2].met);                   /* a trainer's L/D is ~12 */
	assert_true(res[3].met && res[4].met);
	/* C_L = W / (q S) at 60 m/s and 2000 m: */
	{
		double rho = 1.00649, w = f.mass_kg * 9.80665;
		assert_near(res[5].value, w / (0.5 * rho * 60.0 * 60.0 *
		    f.wing_area_m2), 0.002);
	}
	/* 300 m at about 4.8 m/s after a 15 s roll: 75 s or so. */
	assert_true(res[6].known && res[6].value > 60.0 && res[6].value < 120.0);
	assert_true(res[6].met);
	assert_near(res[7].value, 1157.0, 1e-9);   /* its maximum takeoff mass */
	assert_true(res[7].met);
	/* Not an airplane: nothing is known, nothing met. */
	{
		struct design empty;
		design_init(&empty, "e");
		assert_int_equal(mission_judge(&m, &empty, &table, res), 0);
		assert_false(res[0].known);
	}
}

/* A requirement that states a surface is judged with it, whatever the
 * design's: the trainer flies rough, and clean it glides further. */
static void test_a_requirement_states_its_surface(void **state)
{
	struct req_result res[MISSION_REQUIREMENTS_MAX];
	struct airplane_def a;
	struct perf_conditions c;
	struct perf_figures f;

	(void)state;
	assert_true(parse_with("\"requirements\": ["
	    "{\"id\": \"own\", \"figure\": \"best_ld\", \"at_least\": 1},"
	    "{\"id\": \"clean\", \"figure\": \"best_ld\", \"at_least\": 1, "
	    "\"surface\": \"clean\"}]}"));
	assert_true(m.requirements[1].surface_stated);
	assert_int_equal(mission_judge(&m, &m.start, &table, res), 2);
	design_conditions(&m.start, &c);
	assert_true(c.rough_surface);
	assert_true(design_to_airplane(&m.start, &a, NULL, err, sizeof err));
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[0].value, f.best_ld, 1e-9);
	c.rough_surface = false;
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[1].value, f.best_ld, 1e-9);
	assert_true(res[1].value > 1.03 * res[0].value);
}

/* A requirement that states a mass is judged at it: the parts' as loaded
 * (design), a number of kilograms, or the design's maximum takeoff mass
 * (max, as when none is given); never below the parts' own. */
static void test_a_requirement_states_its_mass(void **state)
{
	struct req_result res[MISSION_REQUIREMENTS_MAX];
	struct airplane_def a;
	struct perf_conditions c;
	struct perf_figures f;

	(void)state;
	assert_true(parse_with("\"requirements\": ["
	    "{\"id\": \"own\", \"figure\": \"stall_speed_m_s\", \"at_most\": 99},"
	    "{\"id\": \"max\", \"figure\": \"mass_kg\", \"at_most\": 9999, "
	    "\"mass\": \"max\"},"
	    "{\"id\": \"parts\", \"figure\": \"stall_speed_m_s\", \"at_most\": 99, "
	    "\"mass\": \"design\"},"
	    "{\"id\": \"kg\", \"figure\": \"mass_kg\", \"at_most\": 9999, "
	    "\"mass\": 1300},"
	    "{\"id\": \"light\", \"figure\": \"mass_kg\", \"at_most\": 9999, "
	    "\"mass\": 500}]}"));
	assert_int_equal(mission_judge(&m, &m.start, &table, res), 5);
	assert_near(res[1].value, 1157.0, 1e-9);
	assert_near(res[3].value, 1300.0, 1e-9);
	assert_near(res[4].value, 978.0, 1e-9);
	design_conditions(&m.start, &c);
	assert_true(design_to_airplane(&m.start, &a, NULL, err, sizeof err));
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[0].value, f.stall_speed_mps, 1e-9);
	mass_load_to(&a, 0.0);
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[2].value, f.stall_speed_mps, 1e-9);
	/* The stall speed goes as the root of the weight. */
	assert_rel(res[0].value / res[2].value, sqrt(1157.0 / 978.0), 0.01);
	assert_false(parse_with("\"requirements\": [{\"id\": \"x\", \"figure\": "
	    "\"mass_kg\", \"at_most\": 1, \"mass\": \"full\"}]}"));
	assert_non_null(strstr(err, "requirements[0].mass: must be \"design\""));
}

/* The other figures, each the analysis's own, and the flown bank. */
static void test_every_other_figure(void **state)
{
	struct req_result res[MISSION_REQUIREMENTS_MAX];
	struct airplane_def a;
	struct perf_conditions c = perf_default_conditions();
	struct perf_figures f;

	(void)state;
	assert_true(parse_with("\"requirements\": ["
	    "{\"id\": \"a\", \"figure\": \"stall_speed_flaps_m_s\", \"at_most\": 99},"
	    "{\"id\": \"b\", \"figure\": \"max_climb_rate_m_s\", \"at_least\": 0},"
	    "{\"id\": \"c\", \"figure\": \"max_level_speed_m_s\", \"at_least\": 0},"
	    "{\"id\": \"d\", \"figure\": \"range_m\", \"at_least\": 0},"
	    "{\"id\": \"e\", \"figure\": \"endurance_s\", \"at_least\": 0},"
	    "{\"id\": \"f\", \"figure\": \"critical_mach\", \"at_least\": 0},"
	    "{\"id\": \"g\", \"figure\": \"cd0\", \"at_most\": 1},"
	    "{\"id\": \"h\", \"figure\": \"stall_starts_span_fraction\", "
	    "\"at_most\": 0.5},"
	    "{\"id\": \"i\", \"figure\": \"bank_after_20_s_rad\", \"at_most\": "
	    "0.52},"
	    "{\"id\": \"j\", \"figure\": \"stall_reynolds\", \"at_least\": 1},"
	    "{\"id\": \"k\", \"figure\": \"cruise_reynolds\", \"at_least\": 1}"
	    "]}"));
	assert_int_equal(mission_judge(&m, &m.start, &table, res), 11);
	design_conditions(&m.start, &c);
	assert_true(design_to_airplane(&m.start, &a, NULL, err, sizeof err));
	assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
	assert_near(res[0].value, f.stall_speed_flaps_mps, 1e-9);
	assert_near(res[1].value, f.best_climb_mps, 1e-9);
	assert_near(res[2].value, f.max_speed_mps, 1e-9);
	assert_near(res[3].value, f.range_m, 1e-9);
	assert_near(res[4].value, f.endurance_s, 1e-9);
	assert_near(res[5].value, f.critical_mach, 1e-9);
	assert_near(res[6].value, f.drag.parasite, 1e-9);
	assert_near(res[7].value, f.stall_onset.eta, 1e-9);
	assert_near(res[9].value, f.stall_reynolds, 1e-9);
	assert_near(res[10].value, f.cruise_reynolds, 1e-9);
	/* Symmetric, only the propeller's torque banks it, by less than 30
	 * degrees; a wing 0.6 m longer on the right rolls it over. */
	assert_true(res[8].value < 0.52);
	m.start.parts[design_find_part(&m.start, "wing")].asymmetric = true;
	m.start.parts[design_find_part(&m.start, "wing")].panels[1][1].span_m += 0.6;
	mission_judge(&m, &m.start, &table, res);
	assert_false(res[8].met);
	assert_true(res[8].value > 1.0);
}

/* A figure the analysis cannot find is not met, with its reason, whatever
 * the 0 in its place would say against the bound: the trainer on 8 kW
 * cannot hold level flight (the power required is some 40 kW), and at
 * 10 m/s it is far below its stall. Before, "range at least 0" was met,
 * and so were a C_D0 at most 1 and a critical Mach number at most 1 at
 * 10 m/s, by the zeros. */
static void test_missing_figures_are_not_met(void **state)
{
	struct req_result res[MISSION_REQUIREMENTS_MAX];

	(void)state;
	assert_true(parse_with("\"requirements\": ["
	    "{\"id\": \"r\", \"figure\": \"range_m\", \"at_least\": 0},"
	    "{\"id\": \"e\", \"figure\": \"endurance_s\", \"at_least\": 0},"
	    "{\"id\": \"v\", \"figure\": \"max_level_speed_m_s\", \"at_least\": 0},"
	    "{\"id\": \"d\", \"figure\": \"cd0\", \"at_most\": 1, "
	    "\"speed_m_s\": 10},"
	    "{\"id\": \"m\", \"figure\": \"critical_mach\", \"at_most\": 1, "
	    "\"speed_m_s\": 10},"
	    "{\"id\": \"c\", \"figure\": \"cruise_cl\", \"at_least\": 0, "
	    "\"speed_m_s\": 10},"
	    "{\"id\": \"w\", \"figure\": \"mass_kg\", \"at_most\": 2000}]}"));
	m.start.parts[design_find_part(&m.start, "engine")].power_kw = 8.0;
	assert_int_equal(mission_judge(&m, &m.start, &table, res), 1);
	for (int i = 0; i < 6; i++) {
		assert_false(res[i].known);
		assert_false(res[i].met);
		assert_true(isnan(res[i].value));
	}
	assert_int_equal(res[0].missing, PERF_CRUISE_THRUST_SHORT);
	/* The endurance is flown at its own speed: none holds level. */
	assert_int_equal(res[1].missing, PERF_THRUST_BELOW_DRAG);
	assert_int_equal(res[2].missing, PERF_THRUST_BELOW_DRAG);
	assert_int_equal(res[3].missing, PERF_CRUISE_BEYOND_LIFT);
	assert_int_equal(res[4].missing, PERF_CRUISE_BEYOND_LIFT);
	assert_int_equal(res[5].missing, PERF_CRUISE_BEYOND_LIFT);
	assert_true(res[6].known && res[6].met);
	assert_int_equal(res[6].missing, PERF_FOUND);
	/* The tail at 15 degrees of incidence: it trims at no speed, and only
	 * the mass and balance are known, each figure with the reason the
	 * analysis gives for not trimming. */
	m.start.parts[design_find_part(&m.start, "htail")].rotation_deg = 15.0;
	m.start.parts[design_find_part(&m.start, "engine")].power_kw = 134.0;
	{
		struct airplane_def a;
		struct perf_conditions c = perf_default_conditions();
		struct perf_figures f;
		assert_true(design_to_airplane(&m.start, &a, NULL, err, sizeof err));
		assert_int_equal(perf_figures(&a, &table, &c, &f), PHYS_OK);
		assert_false(f.trimmable);
		mission_judge(&m, &m.start, &table, res);
		assert_false(res[0].known || res[0].met);
		assert_int_equal(res[0].missing, f.why_untrimmable);
		assert_int_equal(res[2].missing, f.why_untrimmable);
		assert_true(res[6].known && res[6].met);
	}
}

static void test_comparisons(void **state)
{
	struct requirement r = { .compare = REQ_BETWEEN, .value = 1, .value2 = 2 };

	(void)state;
	assert_true(mission_meets(&r, 1.0) && mission_meets(&r, 2.0));
	assert_false(mission_meets(&r, 2.01) || mission_meets(&r, NAN));
	r.compare = REQ_AT_MOST;
	assert_true(mission_meets(&r, 1.0) && !mission_meets(&r, 1.01));
	r.compare = REQ_AT_LEAST;
	assert_true(mission_meets(&r, 1.0) && !mission_meets(&r, 0.99));
}

static void test_allowed_changes(void **state)
{
	struct design d;
	char why[512];

	(void)state;
	assert_true(parse_with("\"changes\": {\"parts\": [{\"part\": \"wing\", "
	    "\"params\": {\"span_m\": [1, 5]}}, {\"part\": \"cabin\"}]}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}"));
	d = m.start;
	assert_true(mission_changes_allowed(&m, &d, why, sizeof why));
	d.parts[design_find_part(&d, "wing")].panels[1][1].span_m = 4.0;
	assert_true(mission_changes_allowed(&m, &d, why, sizeof why));
	d.parts[design_find_part(&d, "wing")].panels[1][1].span_m = 6.0;
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "the span_m of 'wing' must stay from 1 m to 5 m"));
	d = m.start;
	d.parts[design_find_part(&d, "wing")].panels[1][0].sweep_deg = 5.0;
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "not its sweep_deg"));
	d = m.start;
	d.parts[design_find_part(&d, "cabin")].x_m = 3.0;    /* any of it */
	assert_true(mission_changes_allowed(&m, &d, why, sizeof why));
	d.parts[design_find_part(&d, "engine")].power_kw = 200.0;
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "'engine' may not be changed"));
	d = m.start;
	d.n_parts--;                                        /* the last tank */
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "was removed"));
	/* How it is flown for its figures is the mission's to judge at:
	 * stating a landing flap setting of one's own is a change, the
	 * start's own is not. */
	d = m.start;
	d.operations.stated[DESIGN_OP_LANDING_FLAPS] = true;
	d.operations.value[DESIGN_OP_LANDING_FLAPS] = 40.0;
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "landing flaps changed"));
	d.operations = m.start.operations;
	assert_true(mission_changes_allowed(&m, &d, why, sizeof why));
	/* Settings that are not numbers are changes too. */
	d = m.start;
	d.parts[design_find_part(&d, "gear")].retractable = true;
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "'gear' may not be changed in this mission "
	    "(its retractable was)"));
	/* A stated inertia changes how it flies without a part changing: no
	 * mission allows it. */
	d = m.start;
	d.inertia = (struct design_inertia){ true, 2e5, 2e5, 3e5, 0.0 };
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "its inertia was stated"));
}

/* A budget: two values, of which a wing span changed on every panel and
 * both sides is one; and 25 kg. */
static void test_budget(void **state)
{
	struct mission_spent sp;
	struct design d;
	char why[512];
	int wing;

	(void)state;
	assert_true(parse_with("\"changes\": {\"parts\": [{\"part\": \"wing\"}, "
	    "{\"part\": \"gear\"}, {\"part\": \"cabin\"}], \"budget\": "
	    "{\"changes\": 2, \"added_mass_kg\": 25}}, \"requirements\": "
	    "[{\"id\": \"a\", \"figure\": \"mass_kg\", \"at_most\": 1}]}"));
	assert_int_equal(m.budget_changes, 2);
	d = m.start;
	wing = design_find_part(&d, "wing");
	mission_budget_spent(&m, &d, &sp);
	assert_int_equal(sp.changes, 0);
	assert_near(sp.added_mass_kg, 0.0, 1e-9);
	for (int side = 0; side < 2; side++)
		for (int k = 0; k < d.parts[wing].n_panels[side]; k++)
			d.parts[wing].panels[side][k].span_m += 0.5;
	snprintf(d.parts[wing].panels[0][0].naca, sizeof
	    d.parts[wing].panels[0][0].naca, "4412");
	mission_budget_spent(&m, &d, &sp);
	assert_int_equal(sp.changes, 2);               /* span, naca */
	assert_true(mission_changes_allowed(&m, &d, why, sizeof why));
	d.parts[design_find_part(&d, "gear")].retractable = true;
	mission_budget_spent(&m, &d, &sp);
	assert_int_equal(sp.changes, 3);
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_string_equal(why, "3 values were changed, and the budget is 2");
	d = m.start;
	d.parts[design_find_part(&d, "cabin")].mass_kg += 30.0;
	mission_budget_spent(&m, &d, &sp);
	assert_near(sp.added_mass_kg, 30.0, 1e-9);
	assert_false(mission_changes_allowed(&m, &d, why, sizeof why));
	assert_non_null(strstr(why, "30.0 kg heavier than at the start, and the "
	    "budget is 25 kg"));
	/* Without a budget, any number of changes and any mass. */
	assert_true(parse_with("\"changes\": {\"parts\": [{\"part\": \"cabin\"}]}, "
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}]}"));
	assert_int_equal(m.budget_changes, -1);
	assert_true(mission_changes_allowed(&m, &d, why, sizeof why));
}

static void test_progress(void **state)
{
	static struct progress p, back;
	char path[1024];

	(void)state;
	memset(&p, 0, sizeof p);
	progress_record(&p, "stubby-wing", 2, false);
	progress_record(&p, "stubby-wing", 3, true);
	progress_record(&p, "stubby-wing", 1, false);   /* passed stays */
	progress_record(&p, "tail-heavy", 0, false);
	assert_int_equal(p.n, 2);
	assert_true(progress_find(&p, "stubby-wing")->passed);
	assert_int_equal(progress_find(&p, "stubby-wing")->submits, 3);
	assert_int_equal(progress_find(&p, "stubby-wing")->best_met, 3);
	snprintf(path, sizeof path, "%s/deep/progress.json", test_dir);
	assert_true(progress_load(path, &back, err, sizeof err));   /* none yet */
	assert_int_equal(back.n, 0);
	assert_true(progress_save(path, &p, err, sizeof err));
	assert_true(progress_load(path, &back, err, sizeof err));
	assert_int_equal(back.n, 2);
	assert_int_equal(progress_find(&back, "tail-heavy")->submits, 1);
	{
		const char *bad = "{\"format\": \"rbt-progress\", \"version\": 1, "
		    "\"missions\": {\"a\": {\"submits\": 1.5}}}";
		assert_false(progress_parse("p.json", bad, strlen(bad), &back, err,
		    sizeof err));
		assert_non_null(strstr(err, "p.json: missions.a: submits, "
		    "best_met, predictions and predictions_right must be whole "
		    "numbers"));
		bad = "{\"format\": \"rbt-progress\", \"version\": 1, "
		    "\"missions\": {\"a\": {\"predictions\": 1, "
		    "\"predictions_right\": 2}}}";
		assert_false(progress_parse("p.json", bad, strlen(bad), &back, err,
		    sizeof err));
		assert_non_null(strstr(err, "(no more right than made)"));
		bad = "{\"format\": \"rbt-progress\", \"version\": 1, "
		    "\"missions\": {\"Not An Id\": {}}}";
		assert_false(progress_parse("p.json", bad, strlen(bad), &back, err,
		    sizeof err));
		assert_non_null(strstr(err, "'Not An Id' is not a mission id"));
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_shipped_missions_load),
		cmocka_unit_test(test_bad_missions),
		cmocka_unit_test(test_missions_run_only_edits),
		cmocka_unit_test(test_ranges_and_limits_in_reach),
		cmocka_unit_test(test_judged_like_the_figures),
		cmocka_unit_test(test_a_requirement_states_its_mass),
		cmocka_unit_test(test_a_requirement_states_its_surface),
		cmocka_unit_test(test_every_other_figure),
		cmocka_unit_test(test_missing_figures_are_not_met),
		cmocka_unit_test(test_comparisons),
		cmocka_unit_test(test_allowed_changes),
		cmocka_unit_test(test_budget),
		cmocka_unit_test(test_progress),
	};
	return cmocka_run_group_tests_name("mission", tests, setup_all,
	    test_remove_dir);
}
