/*
 * The command table and dispatch: lookup by name and prefix, "did you
 * mean", argument checks, the line splitter, and that failures say one line
 * of why.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cjson/cJSON.h>

#include "../src/game/command.h"
#include "../src/game/keys.h"
#include "../src/game/plots.h"
#include "../src/game/sensitivity.h"
#include "../src/game/summary.h"
#include "../src/mission/mission.h"
#include "../src/mission/require.h"
#include "../src/model/design.h"
#include "../src/model/design_file.h"
#include "../src/render/plot.h"
#include "test_util.h"

struct capture {
	char text[65536];
	int lines, errors;
};

static void capture_line(void *user, enum session_line kind, const char *line)
{
	struct capture *c = user;
	size_t len = strlen(c->text);

	snprintf(c->text + len, sizeof c->text - len, "%s\n", line);
	c->lines++;
	c->errors += kind == SESSION_LINE_ERROR;
}

static struct capture out;

static enum cmd_status run(struct session *s, const char *line)
{
	memset(&out, 0, sizeof out);
	return cmd_run_line(s, line);
}

static int setup(void **state)
{
	struct session *s = session_create(test_data_dir());

	session_set_output(s, capture_line, &out);
	*state = s;
	return 0;
}

static int teardown(void **state)
{
	session_destroy(*state);
	return 0;
}

static void expect_output(const char *fragment)
{
	if (strstr(out.text, fragment) == NULL) {
		print_error("output lacks '%s':\n%s", fragment, out.text);
		fail();
	}
}

static void test_table_is_complete(void **state)
{
	size_t n;
	const struct cmd_entry *t = cmd_table(&n);

	(void)state;
	assert_true(n >= 5);
	for (size_t i = 0; i < n; i++) {
		assert_non_null(t[i].name);
		assert_non_null(t[i].usage);
		assert_true(strlen(t[i].summary) > 5 && strlen(t[i].summary) < 50);
		assert_non_null(t[i].group);
		assert_true(strlen(t[i].help) > 10);
		assert_true(t[i].min_args >= 0 && t[i].min_args <= t[i].max_args);
		assert_true(t[i].max_args < CMD_ARGS_MAX);
		assert_non_null(t[i].exec);
		for (int k = 0; t[i].options != NULL && t[i].options[k].name; k++) {
			assert_true(k < CMD_OPTIONS_MAX);
			assert_non_null(t[i].options[k].help);
		}
		for (size_t k = 0; k < i; k++)
			assert_string_not_equal(t[i].name, t[k].name);
	}
}

static void test_find_by_name_and_prefix(void **state)
{
	char err[256];

	(void)state;
	assert_string_equal(cmd_find("atmosphere", err, sizeof err)->name,
	    "atmosphere");
	assert_string_equal(cmd_find("atm", err, sizeof err)->name, "atmosphere");
	assert_string_equal(cmd_find("q", err, sizeof err)->name, "quit");
	assert_null(cmd_find("a", err, sizeof err));
	assert_non_null(strstr(err, "could be"));
	/* An ambiguous start lists what it could be. */
	assert_null(cmd_find("fl", err, sizeof err));
	assert_string_equal(err, "'fl' could be fly or flaps: type more letters");
	assert_null(cmd_find("atmosphre", err, sizeof err));
	assert_string_equal(err, "no command 'atmosphre'; did you mean "
	    "'atmosphere'? ('help' lists them)");
	assert_null(cmd_find("xyzzy", err, sizeof err));
	assert_string_equal(err, "no command 'xyzzy'; 'help' lists the commands");
	assert_null(cmd_find("", NULL, 0));
}

/* A command's first word is found from its start as a command's name is,
 * read off its usage line; several it could be are listed, a near miss is
 * named; a word that may be a value (a number, a design) is left to the
 * command. */
static void test_subcommands_by_their_start(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "mission req"), CMD_ERROR);
	expect_output("no mission is on");
	assert_int_equal(run(s, "mission s"), CMD_USAGE);
	expect_output("'mission s' could be start or submit: type more letters");
	assert_int_equal(run(s, "mission strat"), CMD_USAGE);
	expect_output("mission has no 'strat'; did you mean 'mission start'?");
	assert_int_equal(run(s, "plot a"), CMD_USAGE);
	expect_output("could be altitude, airspeed or alpha");
	assert_int_equal(run(s, "units av"), CMD_OK);
	expect_output("Units: aviation");
	assert_int_equal(run(s, "units m"), CMD_OK);
	expect_output("Units: metric");
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "view fr"), CMD_OK);
	expect_output("front view");
	/* bank DEGREES|free: a word that is none of its keywords is the
	 * command's to judge. */
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "bank fr"), CMD_OK);
	expect_output("Hands off the bank");
	assert_int_equal(run(s, "bank twenty"), CMD_ERROR);
	/* A fixed gear stays down, and says so. */
	assert_int_equal(run(s, "gear u"), CMD_ERROR);
	expect_output("the gear is fixed: it stays down");
	/* Ranges read in plain digits. */
	assert_int_equal(run(s, "wait 0.001"), CMD_ERROR);
	expect_output("from 0.008333 to 3600 s");
	assert_int_equal(run(s, "warp 1"), CMD_OK);
	expect_output("Time warp off: a real-time flight runs at real time.");
}

static void test_atmosphere_reads_in_labelled_lines(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "atmosphere 1500"), CMD_OK);
	expect_output("Atmosphere at 1500 m, ISA +0 K:\n");
	expect_output("  temperature        278.40 K (5.2 degrees Celsius)\n");
	expect_output("  pressure           84556 Pa\n");
	expect_output("  density            1.0581 kg/m3\n");
	expect_output("  density ratio      86.4 %\n");
	expect_output("  speed of sound     334.5 m/s\n");
	assert_int_equal(out.errors, 0);
	assert_int_equal(run(*state, "atmosphere 0 --isa-dt 20"), CMD_OK);
	expect_output("ISA +20 K");
	expect_output("density altitude   69");
	/* Negative numbers are values, not options. */
	assert_int_equal(run(*state, "atmosphere -500 --isa-dt -10"), CMD_OK);
	expect_output("Atmosphere at -500 m, ISA -10 K:");
	assert_int_equal(run(*state, "atmosphere 1500 --units aviation"),
	    CMD_OK);
	expect_output("  altitude           4921 ft\n");
	expect_output("  pressure           845.6 hPa\n");
	expect_output("  speed of sound     650.2 kt\n");
	/* The units were for that command only. */
	assert_int_equal(run(*state, "atmosphere 1500"), CMD_OK);
	expect_output("334.5 m/s");
}

static void test_json_is_si_with_unit_keys(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "atmosphere 11000 --json --units "
	    "aviation"), CMD_OK);
	expect_output("\"altitude_m\":\t11000,\n");
	expect_output("\"temperature_k\":\t216.65");
	expect_output("\"speed_of_sound_m_s\":\t295.0");
	expect_output("\"warnings\":\t[]\n}\n");
	assert_true(out.text[0] == '{');
	assert_int_equal(run(*state, "version --json"), CMD_OK);
	expect_output("\"version\":\t\"");
	assert_int_equal(run(*state, "airfoil 0012 --points 7 --json"), CMD_OK);
	expect_output("\"thickness\":\t0.12,");
	expect_output("\"coordinates\":\t[{");
	expect_output("\"x\":\t1,\n");
}

static void test_analyze_json_parses_with_every_key(void **state)
{
	static const char *const keys[] = { "stall_speed_m_s",
		"takeoff_ground_roll_m", "max_climb_rate_m_s", "max_level_speed_m_s",
		"best_ld", "best_ld_speed_m_s", "cd0", "oswald_e", "static_margin",
		"neutral_point_x_m", "cg_x_m", "range_m", "endurance_s" };
	cJSON *root, *item;

	(void)state;
	assert_int_equal(run(*state, "analyze trainer --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	assert_non_null(root);
	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++) {
		item = cJSON_GetObjectItemCaseSensitive(root, keys[i]);
		if (!cJSON_IsNumber(item) || !isfinite(item->valuedouble))
			fail_msg("%s is not a finite number", keys[i]);
	}
	/* The breakdown adds up to the total. */
	{
		double sum = 0.0, total = 0.0;
		cJSON_ArrayForEach(item, cJSON_GetObjectItem(root,
		    "drag_breakdown")) {
			const char *part = cJSON_GetObjectItem(item, "part")->valuestring;
			double cd = cJSON_GetObjectItem(item, "cd")->valuedouble;
			if (strcmp(part, "total") == 0)
				total = cd;
			else
				sum += cd;
		}
		assert_near(sum, total, 1e-9);
	}
	assert_true(cJSON_GetArraySize(cJSON_GetObjectItem(root, "polar")) > 50);
	assert_true(cJSON_IsArray(cJSON_GetObjectItem(root, "warnings")));
	cJSON_Delete(root);
}

/* A figure that cannot be found is "cannot be found: REASON" in words and
 * null in JSON with its reason under not_found, never 0; in the figures,
 * the line after each change, `why` and the hangar's rows alike. */
static void test_figures_not_found_say_why(void **state)
{
	struct summary_row rows[SUMMARY_ROWS_MAX];
	char why[256];
	cJSON *root, *nf;
	int n;
	bool range_row = false;

	/* A 10 W motor: it trims, but cannot hold level flight. */
	assert_int_equal(run(*state, "open drone"), CMD_OK);
	assert_int_equal(run(*state, "set motor power_kw 0.01"), CMD_OK);
	expect_output("takeoff roll cannot be found: it does not lift off within "
	    "2 minutes at full throttle.\n");
	assert_int_equal(run(*state, "figures"), CMD_OK);
	expect_output("  can be trimmed to fly  yes\n");
	expect_output("  top speed in level flight  cannot be found: even at full "
	    "throttle the thrust is below the drag from the best lift-to-drag "
	    "speed up, so it cannot hold level flight\n");
	expect_output("range                                  cannot be found: at "
	    "the cruise speed even full throttle gives less thrust than the "
	    "drag, so it cannot hold that speed level\n");
	assert_null(strstr(out.text, "none"));
	assert_int_equal(run(*state, "figures --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	assert_non_null(root);
	assert_true(cJSON_IsTrue(cJSON_GetObjectItem(root, "trimmable")));
	assert_true(cJSON_IsNull(cJSON_GetObjectItem(root, "max_level_speed_m_s")));
	assert_true(cJSON_IsNull(cJSON_GetObjectItem(root, "range_m")));
	assert_true(cJSON_IsNull(cJSON_GetObjectItem(root, "takeoff_ground_roll_m")));
	assert_true(cJSON_IsNumber(cJSON_GetObjectItem(root, "best_ld")));
	nf = cJSON_GetObjectItem(root, "not_found");
	assert_non_null(strstr(cJSON_GetObjectItem(nf, "range_m")->valuestring,
	    "less thrust than the drag"));
	assert_null(cJSON_GetObjectItem(nf, "best_ld"));
	cJSON_Delete(root);
	assert_int_equal(run(*state, "why max_speed"), CMD_OK);
	expect_output("cannot be found: even at full throttle the thrust is below");
	n = summary_rows(*state, NULL, rows, why, sizeof why);
	for (int i = 0; i < n; i++)
		if (strcmp(rows[i].label, "range") == 0) {
			range_row = true;
			assert_string_equal(rows[i].value, "not found");
			assert_non_null(strstr(rows[i].missing, "less thrust than"));
		} else if (strcmp(rows[i].label, "stall speed") == 0) {
			assert_string_equal(rows[i].missing, "");
		}
	assert_true(range_row);

	/* The design: a 38 m fuselage, the tail at the nose. It does
	 * not trim level at any speed, and says so, with no figure beside. */
	assert_int_equal(run(*state, "open drone"), CMD_OK);
	assert_int_equal(run(*state, "set fuselage length_m 38"), CMD_OK);
	assert_int_equal(run(*state, "move htail -0.76"), CMD_OK);
	expect_output("; it cannot be trimmed to fly: no speed where lift equals "
	    "weight with the nose held, from just above the stall up to six "
	    "times the stall speed or Mach 0.88.\n");
	assert_int_equal(run(*state, "figures"), CMD_OK);
	expect_output("  can be trimmed to fly  no\n");
	assert_null(strstr(out.text, "lift slope"));
	assert_null(strstr(out.text, "best lift-to-drag"));
	assert_int_equal(run(*state, "analyze --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	assert_non_null(root);
	assert_true(cJSON_IsFalse(cJSON_GetObjectItem(root, "trimmable")));
	assert_null(cJSON_GetObjectItem(root, "best_ld"));
	assert_null(cJSON_GetObjectItem(root, "cl_alpha_per_rad"));
	assert_null(cJSON_GetObjectItem(root, "cd0"));
	cJSON_Delete(root);
	assert_int_equal(run(*state, "why best_ld"), CMD_ERROR);
	expect_output("it cannot be trimmed to fly: no speed where lift equals");
	n = summary_rows(*state, NULL, rows, why, sizeof why);
	assert_string_equal(rows[n - 1].cue, "CANNOT TRIM");
	assert_non_null(strstr(rows[n - 1].missing, "no speed where lift"));

	/* 100 t of battery: the stall beyond the model, said, not refused. */
	assert_int_equal(run(*state, "open drone"), CMD_OK);
	assert_int_equal(run(*state, "set battery mass_kg 100000"), CMD_OK);
	expect_output("it cannot be trimmed to fly: even at Mach 0.88, where the "
	    "model stops, the most lift the wing can be trimmed to is less than "
	    "the weight.\n");
	assert_int_equal(run(*state, "analyze"), CMD_OK);
	expect_output("  can be trimmed to fly  no\n");
}

static void test_bad_arguments_say_what_is_accepted(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "atmosphere high"), CMD_ERROR);
	assert_string_equal(out.text, "ALTITUDE_M must be a number from -500 to "
	    "20000 m, got 'high'\n");
	assert_int_equal(out.errors, 1);
	assert_int_equal(run(*state, "atmosphere 25000"), CMD_ERROR);
	expect_output("got '25000'");
	assert_int_equal(run(*state, "atmosphere 100 --isa-dt nan"), CMD_ERROR);
	expect_output("--isa-dt must be a number from -60 to 60 K");
	assert_int_equal(run(*state, "atmosphere 100 --isa-dt"), CMD_USAGE);
	assert_string_equal(out.text, "--isa-dt needs a value: --isa-dt K\n");
	assert_int_equal(run(*state, "atmosphere 100 --isadt 5"), CMD_USAGE);
	assert_string_equal(out.text, "atmosphere has no option --isadt; did you "
	    "mean --isa-dt? ('help atmosphere' lists them)\n");
	assert_int_equal(run(*state, "atmosphere 100 --json=yes"), CMD_USAGE);
	expect_output("--json takes no value");
	assert_int_equal(run(*state, "atmosphere 100 --units imperial"),
	    CMD_ERROR);
	expect_output("--units must be metric or aviation, got 'imperial'");
	assert_int_equal(run(*state, "atmosphere"), CMD_USAGE);
	assert_string_equal(out.text, "usage: atmosphere ALTITUDE_M "
	    "('help atmosphere' explains it)\n");
	assert_int_equal(run(*state, "atmosphere 1 2"), CMD_USAGE);
	assert_int_equal(run(*state, "quit now"), CMD_USAGE);
	assert_string_equal(out.text, "quit takes no arguments\n");
	assert_int_equal(run(*state, "section 24x2"), CMD_ERROR);
	assert_string_equal(out.text, "'24x2' is not a NACA 4-digit (e.g. 2412) "
	    "or 5-digit (e.g. 23012) code\n");
	assert_int_equal(run(*state, "airfoil 2412 --points 10.5"), CMD_ERROR);
	expect_output("--points must be a whole number");
	assert_int_equal(run(*state, "airfoil 2412 --points=5"), CMD_ERROR);
	expect_output("--points must be a number from 7 to 1001");
	assert_int_equal(run(*state, "xyzzy"), CMD_USAGE);
}

static void test_section_and_airfoil(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "section naca2412"), CMD_OK);
	expect_output("NACA 2412, a 4-digit section:\n");
	expect_output("  zero-lift angle (thin airfoil)       -2.08 deg\n");
	expect_output("  maximum camber at                    40.0 %\n");
	expect_output("  Reynolds number                      3000000\n");
	assert_int_equal(run(*state, "section 23012 --re 1e6"), CMD_OK);
	expect_output("design lift coefficient");
	expect_output("0.300");
	/* A Selig file: a name line and the points, nothing else. */
	assert_int_equal(run(*state, "airfoil 0012 --points 7"), CMD_OK);
	assert_int_equal(out.lines, 8);
	expect_output("NACA 0012\n 1.000000  0.001260\n");
}

static void test_catalog_commands(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "parts"), CMD_OK);
	expect_output("Fuselages:\n");
	expect_output("Gear:\n");
	expect_output("  wing-high-trainer: Strut-braced trainer wing\n");
	assert_int_equal(run(*state, "parts engines"), CMD_OK);
	assert_null(strstr(out.text, "Wings:"));
	expect_output("engine-turbofan");
	assert_int_equal(run(*state, "parts engine"), CMD_ERROR);
	expect_output("no category 'engine'; did you mean 'engines'?");
	assert_int_equal(run(*state, "part tail-conventional"), CMD_OK);
	expect_output("  what it is  A fixed tailplane");
	expect_output("Fin (vtail):\n");
	expect_output("  panel 1 sweep        35.00 deg\n");
	assert_null(strstr(out.text, "flap span"));   /* it has no flaps */
	assert_int_equal(run(*state, "part wing-hi"), CMD_ERROR);
	expect_output("did you mean 'wing-high-trainer'?");
	assert_int_equal(run(*state, "part engine-turbofan --json"), CMD_OK);
	expect_output("\"kind\":\t\"jet\"");
	expect_output("\"thrust_kn\":");
}

static char completions[2048];

static void add_completion(void *user, const char *word)
{
	(void)user;
	snprintf(completions + strlen(completions),
	    sizeof completions - strlen(completions), "%s ", word);
}

static bool complete(struct session *s, const char *line, const char *prefix)
{
	completions[0] = '\0';
	return cmd_complete(s, line, prefix, add_completion, NULL);
}

static void test_completion(void **state)
{
	struct session *s = *state;

	assert_true(complete(s, "", "ana"));
	assert_string_equal(completions, "analyze ");
	assert_true(complete(s, "  ", "si"));
	assert_string_equal(completions, "simulate ");
	assert_true(complete(s, "help ", "ai"));
	assert_string_equal(completions, "airfoil ");
	assert_true(complete(s, "analyze ", "tr"));
	assert_string_equal(completions, "trainer ");
	assert_true(complete(s, "part ", "tail-c"));
	assert_string_equal(completions, "tail-conventional ");
	assert_true(complete(s, "parts ", "ta"));
	assert_string_equal(completions, "tails tanks ");
	assert_true(complete(s, "analyze trainer ", "--a"));
	assert_string_equal(completions, "--alt ");
	assert_true(complete(s, "atmosphere 100 ", "--"));
	assert_string_equal(completions, "--isa-dt --json --units ");
	assert_true(complete(s, "analyze trainer --units ", "a"));
	assert_string_equal(completions, "aviation ");
	/* A number comes next: nothing to offer. */
	assert_true(complete(s, "analyze trainer --alt ", ""));
	assert_string_equal(completions, "");
	/* The open design's parts, and a part's parameters. */
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_true(complete(s, "set ", "tank"));
	assert_string_equal(completions, "tank-left tank-right ");
	assert_true(complete(s, "set wing ", "sw"));
	assert_string_equal(completions, "sweep_deg ");
	/* A fixed-pitch propeller's: its pitch, not a constant-speed one's
	 * design speed. */
	assert_true(complete(s, "show engine ", "prop_"));
	assert_string_equal(completions, "prop_diameter_m prop_pitch_ratio ");
	/* Made constant-speed, it has a design speed and no pitch; and the
	 * refusal says why. */
	assert_int_equal(run(s, "set engine fixed_pitch false"), CMD_OK);
	assert_true(complete(s, "show engine ", "prop_d"));
	assert_string_equal(completions, "prop_diameter_m prop_design_speed_m_s ");
	assert_int_equal(run(s, "set engine prop_pitch_ratio 0.7"), CMD_ERROR);
	expect_output("'prop_pitch_ratio' is a fixed-pitch propeller's");
	assert_int_equal(run(s, "set engine fixed_pitch true"), CMD_OK);
	assert_true(complete(s, "set wing span_m ", ""));
	assert_string_equal(completions, "");
	/* Paths are the face's to complete. */
	assert_false(complete(s, "analyze ", "data/des"));
	assert_false(complete(s, "simulate trainer --trace ", "fl"));
}

/* Editing the open design: each change one undo step, a failed one no
 * step at all, and a file that failed to load never written over. */
static void test_editing(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "set wing span_m 3"), CMD_ERROR);
	expect_output("no design is open");
	assert_int_equal(run(s, "new \"Box kite\""), CMD_OK);
	assert_int_equal(run(s, "undo"), CMD_ERROR);
	expect_output("nothing to undo");
	assert_int_equal(run(s, "add wing-drone"), CMD_OK);
	expect_output("Added Small drone wing as 'wing'.");
	assert_int_equal(run(s, "set wing span_m 0.01"), CMD_ERROR);
	expect_output("span_m must be a number from 0.05 to 40 m, got '0.01'");
	assert_int_equal(session_undo_depth(s, false), 1);
	assert_int_equal(run(s, "set wing naca 9999"), CMD_ERROR);
	expect_output("'9999' is not a NACA");
	assert_int_equal(session_undo_depth(s, false), 1);
	for (int i = 0; i < 40; i++)
		assert_int_equal(run(s, "move wing 0.01"), CMD_OK);
	assert_int_equal(session_undo_depth(s, false), 32);   /* the oldest go */
	assert_int_equal(run(s, "set wing --side left span_m 0.5"), CMD_OK);
	assert_true(session_design(s)->parts[0].asymmetric);
	assert_int_equal(run(s, "undo"), CMD_OK);
	assert_false(session_design(s)->parts[0].asymmetric);
	/* A batch (a designer's Enter) is one undo step, however many. */
	{
		double x = session_design(s)->parts[0].x_m;
		int depth = session_undo_depth(s, false);
		session_begin_batch(s);
		assert_int_equal(run(s, "move wing 0.1"), CMD_OK);
		assert_int_equal(run(s, "set wing sweep 5"), CMD_OK);
		session_end_batch(s);
		assert_int_equal(session_undo_depth(s, false), depth < 32 ?
		    depth + 1 : 32);
		assert_int_equal(run(s, "undo"), CMD_OK);
		assert_near(session_design(s)->parts[0].x_m, x, 1e-12);
		assert_int_equal(run(s, "move wing 0.1"), CMD_OK);   /* after it, */
		assert_int_equal(run(s, "move wing 0.1"), CMD_OK);   /* one each */
		assert_int_equal(run(s, "undo"), CMD_OK);
		assert_near(session_design(s)->parts[0].x_m, x + 0.1, 1e-9);
	}
	assert_int_equal(run(s, "set wing sweep 10 --side up"), CMD_ERROR);
	expect_output("--side must be left, right or both");
	assert_int_equal(run(s, "remove tail"), CMD_ERROR);
	expect_output("no part 'tail'; the parts are wing");
	assert_int_equal(run(s, "open tests/data/broken-design.json"), CMD_ERROR);
	assert_string_equal(session_design(s)->name, "Box kite");
	assert_int_equal(run(s, "save tests/data/broken-design.json"), CMD_ERROR);
	expect_output("failed to load, so it is not written over");
	/* At a terminal, the first quit warns and the same again leaves; on
	 * a pipe (not interactive) nothing waits for an answer. */
	session_set_interactive(s, true);
	assert_int_equal(run(s, "quit"), CMD_OK);
	expect_output("not saved");
	assert_int_equal(run(s, "quit"), CMD_QUIT);
	session_set_interactive(s, false);
	assert_int_equal(run(s, "quit"), CMD_QUIT);
}

static int events_seen[EVENT_KIND_COUNT];

static void count_event(void *user, const struct session_event *e)
{
	(void)user;
	assert_non_null(e->text);
	events_seen[e->kind]++;
}

/* The helper's climb takes the controls back, the pedals too: after
 * 'bank free' on the runway it still steers along the centre line and
 * takes off as it would have (a helper without feet ground-looped). */
static void test_the_climb_helper_takes_the_pedals_back(void **state)
{
	assert_int_equal(run(*state, "open trainer"), CMD_OK);
	assert_int_equal(run(*state, "fly"), CMD_OK);
	assert_int_equal(run(*state, "bank free"), CMD_OK);
	expect_output("feet off the pedals");
	assert_int_equal(run(*state, "autopilot climb"), CMD_OK);
	assert_int_equal(run(*state, "throttle 100"), CMD_OK);
	assert_int_equal(run(*state, "until liftoff"), CMD_OK);
	expect_output("lift-off at 33.4 m/s, 326 m down the runway.");
	assert_int_equal(run(*state, "instruments"), CMD_OK);
	expect_output("the helper's feet, the ball centred");
}

/* Faces that listen get events, the text mode its lines, for the same
 * things. */
static void test_events(void **state)
{
	struct session *s = *state;

	memset(events_seen, 0, sizeof events_seen);
	session_set_events(s, count_event, NULL);
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(events_seen[EVENT_DESIGN_CHANGED], 1);
	assert_int_equal(run(s, "set wing sweep_deg 5 --panel 2"), CMD_OK);
	assert_int_equal(run(s, "undo"), CMD_OK);
	assert_int_equal(events_seen[EVENT_DESIGN_CHANGED], 3);
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	assert_int_equal(events_seen[EVENT_LIFTOFF], 1);
	expect_output("lift-off at 33.4 m/s, 326 m down the runway.");
	assert_int_equal(run(s, "pitch 25"), CMD_OK);
	assert_int_equal(run(s, "until stall"), CMD_OK);
	assert_int_equal(events_seen[EVENT_STALL_WARNING], 1);
	assert_true(session_history_count(s) > 5);
	assert_non_null(strstr(session_history_line(s,
	    session_history_count(s) - 1), "Time "));
	session_set_events(s, NULL, NULL);
}

/* The cue of the open design's wing row labelled label ("" when the row
 * is not there, NULL when it has no cue). */
static const char *surface_cue(struct session *s, const char *label)
{
	static struct summary_row rows[SUMMARY_ROWS_MAX];
	char why[256];
	int n = summary_rows_of(s, NULL, SUMMARY_SURFACE, rows, why, sizeof why);

	for (int i = 0; i < n; i++)
		if (strcmp(rows[i].label, label) == 0)
			return rows[i].cue;
	return "";
}

/* A C_L,max that trim limits is said in every face: the designer's and
 * the hangar's row of a wing cues it, analyze names it and warns, and
 * 'why stall' says the tail cannot hold the nose up at more. */
static void test_trim_limited_cl_max_is_said(void **state)
{
	const char *cue;

	assert_int_equal(run(*state, "open trainer"), CMD_OK);
	assert_int_equal(run(*state, "set wing sweep_deg 10 --panel 1"), CMD_OK);
	cue = surface_cue(*state, "C_L,max");
	assert_non_null(cue);
	assert_string_equal(cue, "TRIM-LIMITED");
	assert_int_equal(run(*state, "figures wing"), CMD_OK);
	expect_output("  maximum lift, flaps up, set by           trim\n");
	expect_output("is limited by trim: the tail cannot hold the nose up at "
	    "more");
	assert_int_equal(run(*state, "why stall"), CMD_OK);
	expect_output("limited by trim: with the elevator at its stop the tail "
	    "cannot hold the nose up");
	assert_int_equal(run(*state, "undo"), CMD_OK);
	assert_null(surface_cue(*state, "C_L,max"));
}

/* The spanload with the landing flaps, as the wing designer draws it on
 * a flap's row and `plot spanload --flaps landing` prints it: at the
 * flapped stall no strip is past its c_l,max and one reaches it (the
 * critical-section method the figures use, docs/physics.md), the flaps
 * add lift where they are and raise c_l,max there (Raymer, Aircraft
 * Design, 6th ed., table 12.2: a slotted flap fully down adds about
 * 1.3 c'/c to a section's c_l,max; the trainer's 30 degrees, knocked down
 * as every limit is, at least a third of that), and the clean stall stays
 * drawn beside it. */
static void test_spanload_with_the_landing_flaps(void **state)
{
	static struct plot clean, flapped;
	char why[256];
	double top = -INFINITY;
	int flapped_strips = 0;

	assert_int_equal(run(*state, "open trainer"), CMD_OK);
	assert_true(plots_spanload(*state, session_design(*state), false, &clean,
	    why, sizeof why));
	assert_true(plots_spanload(*state, session_design(*state), true,
	    &flapped, why, sizeof why));
	assert_non_null(strstr(flapped.title, "with the landing flaps (30 deg)"));
	assert_int_equal(flapped.n_series, 3);
	assert_int_equal(flapped.series[1].n, clean.series[1].n);
	for (int i = 0; i < flapped.series[1].n; i++) {
		double o = flapped.series[1].y[i], limit = flapped.series[2].y[i];
		assert_true(o <= limit + 1e-9);
		top = fmax(top, o - limit);
		/* The clean stall, as the flaps-up plot draws it. */
		assert_true(fabs(flapped.series[0].y[i] - clean.series[1].y[i]) <
		    1e-12);
		/* Where the flap is, its c_l,max above the clean one. */
		if (flapped.series[2].y[i] > clean.series[2].y[i] + 0.2) {
			flapped_strips++;
			assert_true(flapped.series[2].y[i] - clean.series[2].y[i] >
			    1.3 / 3.0);
			assert_true(o > flapped.series[0].y[i]);
		}
	}
	assert_true(fabs(top) < 1e-6);
	/* Panel 1 (2.5 m, flapped over all of it) and a fifth of panel 2,
	 * outside the fuselage: both sides, more than a quarter of the strips. */
	assert_true(flapped_strips > flapped.series[1].n / 4);
	assert_non_null(strstr(flapped.note, "With the flaps the stall starts "
	    "where o meets -"));
	assert_non_null(strstr(clean.note, "The stall starts where o meets -"));
	assert_int_equal(run(*state, "plot spanload --flaps down"), CMD_ERROR);
	expect_output("--flaps is up, takeoff or landing");
	assert_int_equal(run(*state, "plot lift --flaps landing"), CMD_ERROR);
	expect_output("--flaps is for 'plot spanload'");
}

/* The helper raises the gear once clear of the field only where it folds
 * away: the trainer's fixed gear is down in the readings after a climb,
 * as it is in the airplane (and a landing is then on the wheels). */
static void test_a_fixed_gear_stays_down_under_the_helper(void **state)
{
	assert_int_equal(run(*state, "open trainer"), CMD_OK);
	assert_int_equal(run(*state, "fly"), CMD_OK);
	assert_int_equal(run(*state, "autopilot level 100"), CMD_OK);
	assert_int_equal(run(*state, "wait 60"), CMD_OK);
	assert_int_equal(run(*state, "instruments"), CMD_OK);
	expect_output("  gear                               down\n");
}

static void test_design_commands(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "analyze trainer --polar"), CMD_OK);
	/* At its maximum takeoff mass; as loaded, slower by the root of the
	 * masses (28.3 = 30.8 sqrt(978 / 1157)) at about the same C_L. */
	expect_output("Drag polar, trimmed level at the cruise altitude:\n"
	    "  speed 30.8 m/s, C_L 1.450, C_D 0.1487, L/D 9.7\n");
	assert_int_equal(run(*state, "analyze trainer --polar --mass design"),
	    CMD_OK);
	expect_output("Drag polar, trimmed level at the cruise altitude:\n"
	    "  speed 28.3 m/s, C_L 1.455, C_D 0.1505, L/D 9.7\n");
	expect_output(", at 978.0 kg (as loaded), cruising at 2000 m");
	assert_int_equal(run(*state, "analyze trainer --mass 1300"), CMD_OK);
	expect_output(", at 1300.0 kg (loaded to it), ");
	expect_output("  load to that mass                 322.0 kg\n");
	expect_output("Warning: at 1300.0 kg it is 143.0 kg over its maximum "
	    "takeoff mass of 1157.0 kg");
	assert_int_equal(run(*state, "analyze trainer --mass 500"), CMD_ERROR);
	expect_output("a mass of 500 kg: its parts alone weigh 978.0 kg");
	assert_int_equal(run(*state, "analyze trainer --mass full"), CMD_ERROR);
	expect_output("the mass is design, max or a mass in kg above 0, not 'full'");
	assert_int_equal(run(*state, "analyze trainer"), CMD_OK);
	expect_output("/designs/trainer.json), at 1157.0 kg (its "
	    "maximum takeoff mass), cruising at");
	expect_output("  static margin ");
	expect_output("Drag at cruise, by part:\n");
	assert_int_equal(out.errors, 0);
	assert_int_equal(run(*state, "analyze no-such-design"), CMD_ERROR);
	expect_output("no-such-design: no such file, and no design of yours or "
	    "starter design of that name (the starters: bizjet, drone, "
	    "sailplane, trainer)");
	expect_output("trainer");
	assert_int_equal(run(*state, "analyze trainer --alt 99999"), CMD_ERROR);
	expect_output("--alt must be a number from 0 to 15000 m, got '99999'");
	assert_int_equal(run(*state, "simulate trainer --duration 60"), CMD_OK);
	expect_output("  why it ended           flew the whole time asked for\n");
	assert_int_equal(run(*state, "simulate trainer --trace "
	    "/nonexistent/dir/t.csv"), CMD_ERROR);
	expect_output("cannot write the trace");
}

static void test_line_splitting(void **state)
{
	(void)state;
	assert_int_equal(run(*state, ""), CMD_OK);
	assert_int_equal(run(*state, "   # a comment"), CMD_OK);
	assert_int_equal(out.lines, 0);
	assert_int_equal(run(*state, "  help   \"atmosphere\"  "), CMD_OK);
	expect_output("atmosphere ALTITUDE_M [OPTION]...\n");
	assert_int_equal(run(*state, "help \"atmos"), CMD_ERROR);
	assert_string_equal(out.text, "a quote (\") is not closed\n");
	assert_int_equal(run(*state, "help a b c d e f g h i j k l m n o p q r s "
	    "t u v w x y z 1 2 3 4 5 6 7"), CMD_ERROR);
	expect_output("too many words");
	assert_int_equal(run(*state, "quit"), CMD_QUIT);
}

/* A flight's controls for the key table's placeholders: a fixed word. */
static const char *test_control(void *user, char which, int step)
{
	(void)user;
	(void)step;
	return which == 'G' ? "up" : "50";
}

/* The hangar's live figures: labelled rows in the player's units, a cue in
 * words when one is in trouble, and the key table behind the help. */
static void test_summary_and_keys(void **state)
{
	struct summary_row rows[SUMMARY_ROWS_MAX];
	char why[256];
	size_t n;
	const struct key_binding *k = key_bindings(&n);
	char line[128];
	int count;

	assert_int_equal(summary_rows(*state, NULL, rows, why, sizeof why), 0);
	assert_string_equal(why, "no design is open");
	assert_int_equal(run(*state, "open trainer"), CMD_OK);
	count = summary_rows(*state, NULL, rows, why, sizeof why);
	/* Each row that is one figure names it by analyze's key. */
	for (int i = 0; i < count; i++)
		if (summary_key_of(&rows[i]) != NULL &&
		    mission_figure_from_key(summary_key_of(&rows[i])) < 0)
			fail_msg("'%s' names no figure '%s'", rows[i].label,
			    summary_key_of(&rows[i]));
	assert_string_equal(summary_key_of(&rows[0]), "mass_kg");
	assert_true(count >= 10);
	/* At its maximum takeoff mass, with the load that brings it there. */
	assert_string_equal(rows[0].value, "1157.0 kg");
	assert_string_equal(rows[1].label, "load to max");
	assert_string_equal(rows[1].value, "179.0 kg");
	assert_string_equal(rows[2].label, "static margin");
	assert_non_null(strstr(rows[2].value, "% MAC"));
	assert_null(rows[2].cue);
	assert_string_equal(rows[2].why, "static_margin");
	/* The cabin 2 m aft: unstable, and said so in a word. */
	assert_int_equal(run(*state, "move cabin 2"), CMD_OK);
	summary_rows(*state, NULL, rows, why, sizeof why);
	assert_non_null(rows[2].cue);
	assert_string_equal(rows[2].cue, "UNSTABLE");
	assert_int_equal(run(*state, "units aviation"), CMD_OK);
	summary_rows(*state, NULL, rows, why, sizeof why);
	assert_non_null(strstr(rows[0].value, " lb"));

	/* Every key's command is one the table knows; %p and %f fill in. */
	for (size_t i = 0; i < n; i++) {
		char err[256], first[64];
		if (k[i].action != ACT_COMMAND)
			continue;
		assert_true(key_command_line(&k[i], &(struct key_context){ .part = "wing",
		    .figure = "stall", .catalog = "tank-small", .view = "side",
		    .page_w = 74, .page_h = 16, .control = test_control }, line,
		    sizeof line));
		sscanf(line, "%63s", first);
		if (cmd_find(first, err, sizeof err) == NULL)
			fail_msg("key %s runs '%s': %s", k[i].key, line, err);
		assert_null(strstr(line, "%"));
	}
	assert_non_null(key_find(AREA_PARTS, "Left"));
	assert_string_equal(key_find(AREA_PARTS, "q")->command, "quit");
	assert_int_equal(key_find(AREA_VIEW, "Left")->action, ACT_PAN_LEFT);
	assert_false(key_command_line(key_find(AREA_PARTS, "Left"),
	    &(struct key_context){ .part = "" }, line, sizeof line));
	assert_true(key_command_line(key_find(AREA_CATALOG, "a"),
	    &(struct key_context){ .catalog = "tank-small" }, line,
	    sizeof line));
	assert_string_equal(line, "add tank-small");
	/* In the full-screen face a command quoted to type is typed at ':';
	 * a quote that is not a command, or a line about ':' itself, stays. */
	{
		char *typed = keys_typed_dup("'undo' takes it back; 'why takeoff' "
		    "shows it; 'takeoff' is a figure, 'm' a key, the customer's "
		    "'save'");
		assert_string_equal(typed, "':undo' takes it back; ':why takeoff' "
		    "shows it; 'takeoff' is a figure, 'm' a key, the customer's "
		    "':save'");
		free(typed);
		typed = keys_typed_dup("Type ':' then 'design'.");
		assert_string_equal(typed, "Type ':' then 'design'.");
		free(typed);
	}
	/* Enter in the drawing describes the view it shows. */
	assert_true(key_command_line(key_find(AREA_VIEW, "Enter"),
	    &(struct key_context){ .view = "front" }, line, sizeof line));
	assert_string_equal(line, "describe front");
	assert_true(key_command_line(key_find(AREA_PARTS, "p"),
	    &(struct key_context){ .part = "wing", .page_w = 74, .page_h = 16 },
	    line, sizeof line));
	assert_string_equal(line, "plot polar --width 74 --height 16");
	assert_false(key_command_line(key_find(AREA_PARTS, "p"),
	    &(struct key_context){ .part = "wing" }, line, sizeof line));
}

/* A mission's flown requirement judged by the player's own flight: the
 * tutorial's takeoff roll fails on its start design and passes once the
 * wing is fixed, said once. */
/* Under aviation units the texts written in metres (a mission's lines, a
 * drawing's description, the ranges a mission allows, a change's echo)
 * are in feet and knots too, rounded as the figures are; with speech on,
 * no symbol is left after a number, whatever wrote the line. */
static void test_written_texts_in_units(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "units aviation"), CMD_OK);
	assert_int_equal(run(s, "mission start tutorial"), CMD_OK);
	/* The tutorial's 28 m/s and 340 m, as its requirements say them. */
	expect_output("stall at 54.4 kt or less, and to lift off within 1115 ft");
	assert_int_equal(run(s, "mission requirements"), CMD_OK);
	expect_output("needs at most 54.4 kt");
	expect_output("needs at most 1115 ft");
	/* show gives each value as the design holds it and in the player's
	 * units: 99.57 kg is 219.5 lb, 2.5 m is 8.2 ft. */
	assert_int_equal(run(s, "show wing"), CMD_OK);
	expect_output("99.57 kg (219.5 lb) (0 to 100000)");
	expect_output("2.5 m (8.2 ft) (0.05 to 40)");
	/* A change gives the value as typed and in the player's units. */
	assert_int_equal(run(s, "set wing span_m 3 --panel 2"), CMD_OK);
	expect_output("to 3 m (9.8 ft; it was 2.2); its mass follows its area, "
	    "now 253.5 lb.");
	assert_int_equal(run(s, "describe"), CMD_OK);
	expect_output("top view, described");
	expect_output("front view, described");
	expect_output("A fuselage 26.2 ft long");
	assert_false(strstr(out.text, " m long") != NULL);
	assert_int_equal(run(s, "plot power --describe"), CMD_OK);
	expect_output("true airspeed (kt) across, power (hp) up");
	assert_int_equal(run(s, "mission start hot-and-high"), CMD_OK);
	expect_output("From a 5249 ft field");
	assert_int_equal(run(s, "mission changes"), CMD_OK);
	expect_output("power_kw from 60 kW (80 hp) to 125 kW (168 hp)");
	assert_int_equal(run(s, "set engine power_kw 200"), CMD_OK);
	expect_output("must stay from 80 hp to 168 hp here, and is 268 hp");
	assert_int_equal(run(s, "undo"), CMD_OK);

	assert_int_equal(run(s, "units metric"), CMD_OK);
	assert_int_equal(run(s, "speech on"), CMD_OK);
	assert_int_equal(run(s, "mission briefing"), CMD_OK);
	expect_output("within 575 metres and still climb");
	expect_output("20 kelvin hotter");
	assert_int_equal(run(s, "set engine power_kw 134"), CMD_OK);
	expect_output("to 134 kilowatts (it was 90)");
	/* A command to type is left as it must be typed. */
	assert_int_equal(run(s, "mission briefing"), CMD_OK);
	expect_output("'analyze --field 1600 --isa-dt 20'");
}

static void test_mission_judged_in_flight(void **state)
{
	assert_int_equal(run(*state, "mission start tutorial"), CMD_OK);
	/* Whose flight judged it, and the player's own. */
	assert_int_equal(run(*state, "mission requirements"), CMD_OK);
	expect_output("NOT MET (the autopilot's flight, as submit judges it); "
	    "your flight: not flown yet");
	assert_int_equal(run(*state, "fly"), CMD_OK);
	assert_int_equal(run(*state, "throttle 100"), CMD_OK);
	assert_int_equal(run(*state, "until liftoff"), CMD_OK);
	expect_output("Mission: failed in flight (takeoff: the ground roll");
	assert_int_equal(run(*state, "wait 10"), CMD_OK);
	assert_null(strstr(out.text, "Mission:"));
	assert_int_equal(run(*state, "abort"), CMD_OK);
	assert_int_equal(run(*state, "set wing span_m 3 --panel 2"), CMD_OK);
	assert_int_equal(run(*state, "fly"), CMD_OK);
	assert_int_equal(run(*state, "throttle 100"), CMD_OK);
	assert_int_equal(run(*state, "until liftoff"), CMD_OK);
	expect_output("Mission: met in flight (takeoff: the ground roll 326 m, "
	    "needs at most 340 m)");
	assert_int_equal(run(*state, "mission requirements"), CMD_OK);
	expect_output("met (the autopilot's flight, as submit judges it); your "
	    "last flight: met (takeoff: the ground roll 326 m, needs at most "
	    "340 m)");
	/* A headwind shortens the roll: such a flight does not count. */
	assert_int_equal(run(*state, "abort"), CMD_OK);
	assert_int_equal(run(*state, "fly --wind 10"), CMD_OK);
	expect_output("in calm air: this flight does not count for them");
	assert_int_equal(run(*state, "throttle 100"), CMD_OK);
	assert_int_equal(run(*state, "until liftoff"), CMD_OK);
	assert_null(strstr(out.text, "Mission:"));
}

/* A change outside what the mission allows is named in the reply to the
 * change itself, each breach, with what it breaks; undoing it says so. A
 * wing's mass that follows its span is not a change of its own: the
 * breach names the span, and the budget counts the span once. */
/* Every breach of what a mission allows is listed where the rules are
 * judged, once each: two on the wing (a span the mission does not
 * allow, a twist on a panel it does not let change) and one on the
 * tailplane; a symmetric wing's mirrored left side is not a second. */
static void test_every_breach_listed_once(void **state)
{
	static const char *const breaches[] = {
		"Warning: only some of 'wing' may change here, not its span_m\n",
		"Warning: only panel 2 of 'wing' may change here, not panel 1 (its "
		    "twist_deg was)\n",
		"Warning: 'htail' may not be changed in this mission (its span_m "
		    "was)\n",
	};
	const char *commands[] = { "mission requirements", "mission submit" };

	assert_int_equal(run(*state, "mission start tip-stall"), CMD_OK);
	assert_int_equal(run(*state, "set wing span_m 3.5 --panel 2"), CMD_OK);
	assert_int_equal(run(*state, "set htail span_m 2"), CMD_OK);
	assert_int_equal(run(*state, "set wing twist_deg -3 --panel 1"), CMD_OK);
	for (int c = 0; c < 2; c++) {
		int warnings = 0;
		run(*state, commands[c]);
		for (int i = 0; i < 3; i++) {
			const char *at = strstr(out.text, breaches[i]);
			assert_non_null(at);
			assert_null(strstr(at + 1, breaches[i]));
		}
		for (const char *p = out.text; (p = strstr(p, "Warning: ")) != NULL;
		    p++)
			warnings++;
		assert_int_equal(warnings, 3);
	}
}

static void test_the_rules_as_they_happen(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "mission start draggy"), CMD_OK);
	assert_int_equal(run(s, "set fuselage length_m 12"), CMD_OK);
	expect_output("Mission: outside what it allows: the length_m of "
	    "'fuselage' must stay from 7 m to 10 m here, and is 12 m");
	assert_int_equal(run(s, "set wing span_m 3.2 --panel 2"), CMD_OK);
	expect_output("Mission: outside what it allows: 'wing' may not be "
	    "changed in this mission (its span_m was)");
	assert_null(strstr(out.text, "mass_kg"));
	assert_int_equal(run(s, "set gear drag_area_m2 0.2"), CMD_OK);
	expect_output("3 values were changed, and the budget is 2");
	assert_int_equal(run(s, "undo"), CMD_OK);
	assert_int_equal(run(s, "undo"), CMD_OK);
	assert_int_equal(run(s, "undo"), CMD_OK);
	expect_output("Mission: within what it allows again.");
	/* Within the rules, a change says nothing of them. */
	assert_int_equal(run(s, "set gear drag_area_m2 0.2"), CMD_OK);
	assert_null(strstr(out.text, "Mission:"));
}

/* A bank asked for while the helper climbs or levels off is held: the
 * helper turns as asked and keeps its height (it held wings level over
 * every bank asked for, saying "holds 10 degrees" at 0). */
static void test_a_bank_while_the_helper_flies(void **state)
{
	struct session *s = *state;
	const char *at;
	double bank = 0.0;

	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	assert_int_equal(run(s, "autopilot level 300"), CMD_OK);
	assert_int_equal(run(s, "bank -10"), CMD_OK);
	expect_output("holds 10 degrees of bank to the left, the helper keeping "
	    "its level-off");
	assert_int_equal(run(s, "wait 10"), CMD_OK);
	assert_int_equal(run(s, "instruments"), CMD_OK);
	expect_output("helper autopilot                   level off");
	at = strstr(out.text, "bank, right wing down");
	assert_non_null(at);
	assert_int_equal(sscanf(at, "bank, right wing down %lf", &bank), 1);
	assert_true(bank < -8.0 && bank > -12.0);
	assert_int_equal(run(s, "autopilot level 300"), CMD_OK);
	assert_int_equal(run(s, "wait 20"), CMD_OK);
	assert_int_equal(run(s, "instruments"), CMD_OK);
	at = strstr(out.text, "bank, right wing down");
	assert_int_equal(sscanf(at, "bank, right wing down %lf", &bank), 1);
	assert_true(fabs(bank) < 2.0);   /* engaged again: wings level */
	assert_int_equal(run(s, "abort"), CMD_OK);
}

/* An allowed change for one panel: the outer panel's twist may change in
 * tip-stall, the inner's may not, said in the reply and by the designer's
 * leeway; the range is that panel's. */
static void test_an_allowed_change_of_one_panel(void **state)
{
	struct session *s = *state;
	const struct mission *m;
	double lo = 0.0, hi = 0.0;

	assert_int_equal(run(s, "mission start tip-stall"), CMD_OK);
	m = session_mission(s);
	assert_int_equal(mission_leeway_of(m, "wing", 2, "twist_deg", &lo, &hi),
	    LEEWAY_RANGE);
	assert_true(lo == -6.0 && hi == 6.0);
	assert_int_equal(mission_leeway_of(m, "wing", 1, "twist_deg", &lo, &hi),
	    LEEWAY_NONE);
	assert_int_equal(run(s, "mission changes"), CMD_OK);
	expect_output("  wing, panel 2  ");
	assert_int_equal(run(s, "set wing twist_deg -1 --panel 2"), CMD_OK);
	assert_null(strstr(out.text, "Mission:"));
	assert_int_equal(run(s, "set wing twist_deg -1 --panel 1"), CMD_OK);
	expect_output("Mission: outside what it allows: only panel 2 of 'wing' "
	    "may change here, not panel 1 (its twist_deg was)");
	assert_int_equal(run(s, "undo"), CMD_OK);
	expect_output("Mission: within what it allows again.");
	assert_int_equal(run(s, "set wing twist_deg -7 --panel 2"), CMD_OK);
	expect_output("the twist_deg of 'wing' must stay from -6 deg to 6 deg "
	    "here, and is -7 deg");
}

/* Under verbosity brief, figures gives its headline in under eight lines
 * (three minutes of speech otherwise); a group still gives all of it. */
static void test_brief_figures_are_the_headline(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "verbosity brief"), CMD_OK);
	assert_int_equal(run(s, "figures"), CMD_OK);
	print_message("%d lines\n", out.lines);
	assert_true(out.lines <= 8);
	expect_output("from a field at 0 m");
	expect_output("stall speed, flaps up    27.4 m/s");
	expect_output("takeoff ground roll      326 m");
	assert_int_equal(run(s, "figures speeds"), CMD_OK);
	assert_true(out.lines > 8);
	assert_int_equal(run(s, "verbosity normal"), CMD_OK);
	assert_int_equal(run(s, "figures"), CMD_OK);
	assert_true(out.lines > 40);
}

/* The debrief's flown climb is the steady one, as the analysis's is: the
 * rise of the energy height over 10 s, so that a zoom (pulling up to trade
 * speed for height) is not counted as climb. [Anderson, Aircraft
 * Performance and Design, 5.10: the rate of climb is the specific excess
 * power, dh/dt + (V/g) dV/dt, of a steady climb.] */
static void test_the_flown_climb_is_the_steady_one(void **state)
{
	struct session *s = *state;
	double predicted, flown;
	const char *at;

	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	assert_int_equal(run(s, "wait 30"), CMD_OK);
	assert_int_equal(run(s, "pitch 25"), CMD_OK);   /* a zoom */
	assert_int_equal(run(s, "wait 4"), CMD_OK);
	assert_int_equal(run(s, "pitch 8"), CMD_OK);
	assert_int_equal(run(s, "wait 60"), CMD_OK);
	assert_int_equal(run(s, "abort"), CMD_OK);
	assert_int_equal(run(s, "debrief"), CMD_OK);
	at = strstr(out.text, "  predicted ");
	assert_non_null(strstr(at + 1, "  predicted "));
	at = strstr(at + 1, "  predicted ");
	assert_int_equal(sscanf(at, "  predicted %lf m/s, flown %lf m/s",
	    &predicted, &flown), 2);
	print_message("climb predicted %.2f, flown %.2f m/s\n", predicted, flown);
	assert_true(flown <= predicted * 1.05);
	assert_true(flown >= predicted * 0.85);
}

/* The same figure at the same conditions is the same number in every
 * answer: a mission's start sets the session's conditions to where it is
 * judged (hot-and-high: a field at 1600 m, ISA +20 K), and the
 * requirement, why, figures, analyze and the Now line all give the one
 * ground roll there; `conditions` changes them for every answer but the
 * requirement, which keeps its own. */
static void test_one_truth_at_the_sessions_conditions(void **state)
{
	struct session *s = *state;
	char roll[32], sea[32], line[128];
	const char *at;

	assert_int_equal(run(s, "mission start hot-and-high"), CMD_OK);
	expect_output("The figures are now found where the mission is judged: "
	    "from a field at 1600 m, ISA +20 K");
	assert_int_equal(run(s, "set engine power_kw 125"), CMD_OK);
	assert_int_equal(run(s, "set engine prop_diameter_m 1.8"), CMD_OK);
	at = strstr(out.text, "takeoff roll ");
	assert_non_null(at);
	assert_int_equal(sscanf(at, "takeoff roll %31[0-9] m", roll), 1);
	expect_output("Now, from a field at 1600 m, ISA +20 K: ");
	snprintf(line, sizeof line, "takeoff ground roll %s m, needs at most",
	    roll);
	assert_int_equal(run(s, "mission requirements"), CMD_OK);
	expect_output(line);
	snprintf(line, sizeof line, "takeoff ground roll              %s m",
	    roll);
	assert_int_equal(run(s, "why takeoff"), CMD_OK);
	expect_output("from a field at 1600 m, ISA +20 K:");
	expect_output(line);
	snprintf(line, sizeof line, "takeoff ground roll         %s m", roll);
	assert_int_equal(run(s, "figures speeds"), CMD_OK);
	expect_output("from a field at 1600 m, ISA +20 K");
	expect_output(line);
	/* analyze's JSON, unrounded, rounds to it; the debrief predicts it, and
	 * the flight at the mission's field flies it. */
	assert_int_equal(run(s, "analyze --json"), CMD_OK);
	at = strstr(out.text, "\"takeoff_ground_roll_m\":");
	assert_non_null(at);
	assert_int_equal(lround(strtod(at + strlen("\"takeoff_ground_roll_m\":"),
	    NULL)), atoi(roll));
	assert_non_null(strstr(out.text, "\"field_elevation_m\":\t1600"));
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	snprintf(line, sizeof line, "the ground roll %s m, needs at most", roll);
	expect_output(line);
	assert_int_equal(run(s, "debrief"), CMD_OK);
	snprintf(line, sizeof line, "predicted %s m, flown %s m", roll, roll);
	expect_output(line);
	assert_int_equal(run(s, "abort"), CMD_OK);
	/* Elsewhere, every answer moves but the requirement. */
	assert_int_equal(run(s, "conditions field 0"), CMD_OK);
	expect_output("whose                                  yours");
	assert_int_equal(run(s, "why takeoff"), CMD_OK);
	expect_output("from a field at 0 m, ISA +20 K:");
	at = strstr(out.text, "\n  takeoff ground roll ");
	assert_non_null(at);
	assert_int_equal(sscanf(at, " takeoff ground roll %31[0-9] m", sea), 1);
	assert_true(atoi(sea) < atoi(roll));   /* thicker air, shorter */
	assert_int_equal(run(s, "mission requirements"), CMD_OK);
	snprintf(line, sizeof line, "takeoff ground roll %s m, needs at most",
	    roll);
	expect_output(line);
	assert_int_equal(run(s, "conditions reset"), CMD_OK);
	expect_output("the game's: sea level, a standard day, calm air");
	assert_int_equal(run(s, "conditions isa-dt 99"), CMD_ERROR);
	assert_int_equal(run(s, "conditions altitude 3"), CMD_USAGE);
}

/* Predict, observe, explain: a step asks, `predict` answers it (a word of
 * the wrong kind is refused and changes nothing), the figure as it was is
 * kept with whether it had been shown, and `predict`, the debrief, the
 * progress and a hand-in set it beside what happened. */
static void test_predict_then_see(void **state)
{
	struct session *s = *state;
	char drop[600], cmd[700];
	cJSON *root, *list;
	FILE *f;
	static char text[65536];
	size_t n;

	assert_int_equal(run(s, "predict up"), CMD_ERROR);
	expect_output("nothing to predict now");
	assert_int_equal(run(s, "mission start stubby-wing"), CMD_OK);
	expect_output("will the best glide, the best L/D, go up, down or stay "
	    "the same?");
	assert_int_equal(run(s, "predict 12"), CMD_USAGE);
	expect_output("this step asks which way the best lift-to-drag ratio "
	    "will move: 'predict up', 'predict down' or 'predict same'");
	assert_int_equal(run(s, "predict"), CMD_OK);
	expect_output("No predictions yet");
	assert_int_equal(run(s, "predict down"), CMD_OK);
	expect_output("Noted: the best lift-to-drag ratio will go down, from 9.5 "
	    "now.");
	expect_output("T.B.D.: Noted. Now make the outer panels longer");
	assert_int_equal(run(s, "set wing span_m 3.5 --panel 2"), CMD_OK);
	/* T.B.D.'s next step comes after the reply to the change. */
	assert_non_null(strstr(out.text, "T.B.D.: 'predict' alone"));
	assert_true(strstr(out.text, "Set the span of 'wing'") <
	    strstr(out.text, "T.B.D.: 'predict' alone"));
	assert_int_equal(run(s, "predict"), CMD_OK);
	expect_output("step 1  you said the best lift-to-drag ratio would go "
	    "down, from 9.5; it is 13.2: it went up");
	assert_int_equal(run(s, "predict --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	list = cJSON_GetObjectItemCaseSensitive(root, "predictions");
	assert_int_equal(cJSON_GetArraySize(list), 1);
	assert_string_equal(cJSON_GetObjectItemCaseSensitive(
	    cJSON_GetArrayItem(list, 0), "said")->valuestring, "down");
	assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(
	    cJSON_GetArrayItem(list, 0), "right")));
	assert_true(cJSON_IsFalse(cJSON_GetObjectItemCaseSensitive(
	    cJSON_GetArrayItem(list, 0), "seen_before")));
	cJSON_Delete(root);
	assert_int_equal(run(s, "mission submit"), CMD_OK);
	assert_int_equal(run(s, "mission progress"), CMD_OK);
	expect_output("predicted 0 right of 1");
	/* A number, after the figure was shown: noted as such, and the
	 * debrief sets it beside the roll flown. */
	assert_int_equal(run(s, "mission start hot-and-high"), CMD_OK);
	assert_int_equal(run(s, "mission requirements"), CMD_OK);
	assert_int_equal(run(s, "predict up"), CMD_USAGE);
	expect_output("this step asks what the takeoff ground roll will be: "
	    "'predict NUMBER', in m");
	assert_int_equal(run(s, "predict 1100"), CMD_OK);
	expect_output("Noted: the takeoff ground roll will be 1100 m, within "
	    "15 %.");
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	assert_int_equal(run(s, "debrief"), CMD_OK);
	expect_output("Your predictions, beside what happened:\n  step 1  you "
	    "said the takeoff ground roll would be 1100 m, within 15 % (after it "
	    "was shown); it rolled 1172 m: within it, as you said");
	assert_int_equal(run(s, "abort"), CMD_OK);
	snprintf(drop, sizeof drop, "%s/drop", test_dir);
	snprintf(cmd, sizeof cmd, "mission handin --setup %s", drop);
	assert_int_equal(run(s, cmd), CMD_OK);
	snprintf(cmd, sizeof cmd, "mission handin %s", drop);
	assert_int_equal(run(s, cmd), CMD_OK);
	snprintf(cmd, sizeof cmd, "cat %s/*-hot-and-high-*.json", drop);
	f = popen(cmd, "r");
	assert_non_null(f);
	n = fread(text, 1, sizeof text - 1, f);
	text[n] = '\0';
	pclose(f);
	root = cJSON_Parse(text);
	list = cJSON_GetObjectItemCaseSensitive(root, "predictions");
	assert_int_equal(cJSON_GetArraySize(list), 1);
	assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(
	    cJSON_GetArrayItem(list, 0), "seen_before")));
	assert_true(fabs(cJSON_GetObjectItemCaseSensitive(cJSON_GetArrayItem(
	    list, 0), "said")->valuedouble - 1100.0) < 1e-9);
	cJSON_Delete(root);
	snprintf(cmd, sizeof cmd, "mission report %s", drop);
	assert_int_equal(run(s, cmd), CMD_OK);
	expect_output("predicted 1 right of 1");
}

/* What a step says of the figures is true: hot-and-high's prediction
 * gives the sea-level roll of its start, and it is that. */
static void test_a_step_says_true_figures(void **state)
{
	struct session *s = *state;
	const struct mission *m;
	const char *at;
	char line[96];
	int said = 0;

	assert_int_equal(run(s, "mission start hot-and-high"), CMD_OK);
	m = session_mission(s);
	assert_non_null(m);
	at = strstr(m->steps[0].say, "rolls ");
	assert_non_null(at);
	assert_int_equal(sscanf(at, "rolls %d m", &said), 1);
	assert_int_equal(run(s, "conditions field 0"), CMD_OK);
	assert_int_equal(run(s, "conditions isa-dt 0"), CMD_OK);
	assert_int_equal(run(s, "why takeoff"), CMD_OK);
	snprintf(line, sizeof line, "takeoff ground roll              %d m",
	    said);
	expect_output(line);
}

/* Every number `analyze --json` gives (but the conditions it is at) can
 * be a requirement, and a requirement on it judges the same number at the
 * same conditions, for each starter: one table of keys, one value. */
static void test_every_analysis_figure_is_a_requirement(void **state)
{
	static const char *const starters[] = { "trainer", "bizjet",
		"sailplane", "drone" };
	static const char *const conditions[] = { "cruise_altitude_m",
		"load_kg", "landing_flaps_rad", "takeoff_flaps_rad" };
	static struct mission m;
	static struct design d;
	struct session *s = *state;
	struct req_result res;
	char text[1024], err[512], path[256];
	int tried = 0;

	for (size_t k = 0; k < 4; k++) {
		cJSON *root, *item;
		char cmd[64];
		snprintf(cmd, sizeof cmd, "open %s", starters[k]);
		assert_int_equal(run(s, cmd), CMD_OK);
		assert_int_equal(run(s, "analyze --json"), CMD_OK);
		root = cJSON_Parse(out.text);
		assert_non_null(root);
		snprintf(path, sizeof path, "%s/designs/%s.json", test_data_dir(),
		    starters[k]);
		assert_true(design_load(path, &d, err, sizeof err));
		cJSON_ArrayForEach(item, root) {
			bool condition = false;
			if (!cJSON_IsNumber(item))
				continue;
			for (size_t c = 0; c < 4; c++)
				condition |= strcmp(item->string, conditions[c]) == 0;
			if (condition)
				continue;
			if (mission_figure_from_key(item->string) < 0)
				fail_msg("%s: '%s' is not a figure", starters[k],
				    item->string);
			snprintf(text, sizeof text, "{\"format\": \"rbt-mission\", "
			    "\"version\": 1, \"id\": \"t\", \"title\": \"T\", "
			    "\"goal\": \"g\", \"briefing\": [\"b\"], \"design\": "
			    "\"designs/%s.json\", \"requirements\": [{\"id\": \"r\", "
			    "\"figure\": \"%s\", \"at_most\": 0}]}", starters[k],
			    item->string);
			if (!mission_parse("m.json", text, strlen(text),
			    test_data_dir(), &m, err, sizeof err))
				fail_msg("%s: %s", item->string, err);
			mission_judge(&m, &d, session_clmax(s, NULL), &res);
			if (!res.known || fabs(res.value - item->valuedouble) >
			    1e-9 * fmax(1.0, fabs(item->valuedouble)))
				fail_msg("%s: %s is %.10g in analyze, %.10g (%s) judged",
				    starters[k], item->string, item->valuedouble,
				    res.value, res.known ? "known" : "not known");
			tried++;
		}
		cJSON_Delete(root);
	}
	assert_true(tried > 4 * 60);
}

static double json_figure(const char *text, const char *key)
{
	cJSON *root = cJSON_Parse(text);
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(root, key);
	double x = cJSON_IsNumber(v) ? v->valuedouble : NAN;

	cJSON_Delete(root);
	return x;
}

/* The entry of compare's JSON list for figure or parameter key (of part,
 * on panel: 0 the part's own), or NULL. */
static const cJSON *compared(const cJSON *list, const char *key,
    const char *part, int panel)
{
	const cJSON *e;

	cJSON_ArrayForEach(e, list) {
		const cJSON *k = cJSON_GetObjectItemCaseSensitive(e, "key");
		const cJSON *p = cJSON_GetObjectItemCaseSensitive(e, "part");
		const cJSON *n = cJSON_GetObjectItemCaseSensitive(e, "panel");
		if (strcmp(k->valuestring, key) == 0 && (part == NULL ||
		    strcmp(p->valuestring, part) == 0) && (part == NULL ||
		    (n == NULL ? 0 : n->valueint) == panel))
			return e;
	}
	return NULL;
}

static double number_of(const cJSON *o, const char *key)
{
	const cJSON *v = cJSON_GetObjectItemCaseSensitive(o, key);

	assert_true(cJSON_IsNumber(v));
	return v->valuedouble;
}

/* `diff` and `compare`: the figures are analyze's, to the digit, and the
 * values that differ are the ones changed, each once; a wing's mass that
 * followed its area is said to have. */
static void test_compare_and_diff(void **state)
{
	static const char *const keys[] = { "stall_speed_m_s", "best_ld",
		"static_margin", "takeoff_ground_roll_m", "span_m" };
	struct session *s = *state;
	double before[5], after[5];
	const cJSON *e;
	cJSON *root;

	assert_int_equal(run(s, "diff"), CMD_ERROR);
	expect_output("no design is open");
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "analyze --json"), CMD_OK);
	for (int i = 0; i < 5; i++)
		before[i] = json_figure(out.text, keys[i]);
	assert_int_equal(run(s, "set wing span_m 3.4 --panel 2"), CMD_OK);
	assert_int_equal(run(s, "analyze --json"), CMD_OK);
	for (int i = 0; i < 5; i++)
		after[i] = json_figure(out.text, keys[i]);

	assert_int_equal(run(s, "diff --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	assert_non_null(root);
	for (int i = 0; i < 5; i++) {
		e = compared(cJSON_GetObjectItemCaseSensitive(root, "figures"),
		    keys[i], NULL, 0);
		assert_non_null(e);
		assert_true(number_of(e, "first") == before[i]);
		assert_true(number_of(e, "second") == after[i]);
	}
	e = cJSON_GetObjectItemCaseSensitive(root, "parameters");
	assert_int_equal(cJSON_GetArraySize(e), 2);
	assert_int_equal(number_of(root, "parameters_differ"), 2);
	e = compared(e, "span_m", "wing", 2);
	assert_non_null(e);
	assert_true(number_of(e, "first") == 3.0);
	assert_true(number_of(e, "second") == 3.4);
	e = compared(cJSON_GetObjectItemCaseSensitive(root, "parameters"),
	    "mass_kg", "wing", 0);
	assert_non_null(e);
	assert_true(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(e,
	    "follows_area")));
	cJSON_Delete(root);

	/* In words: the change and its effect, first to second. */
	assert_int_equal(run(s, "diff"), CMD_OK);
	expect_output("wing, panel 2 span (span_m)  3 m to 3.4 m, +0.4 m");
	expect_output("its structure following its area");

	/* A design against itself: nothing differs. */
	assert_int_equal(run(s, "compare trainer trainer --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	assert_int_equal(number_of(root, "parameters_differ"), 0);
	assert_int_equal(number_of(root, "figures_differ"), 0);
	cJSON_Delete(root);

	/* Parts only one has, and the start of a mission. */
	assert_int_equal(run(s, "compare trainer sailplane"), CMD_OK);
	expect_output("an engine, 180 hp flat-four, fixed-pitch propeller, only "
	    "in the first");
	assert_int_equal(run(s, "compare start"), CMD_ERROR);
	expect_output("no mission is on");
	assert_int_equal(run(s, "compare nosuchdesign"), CMD_ERROR);
}

/* `sensitivity`: a step's effect is what `set` of that step does to the
 * figure, to the digit; its size agrees with V_s = sqrt(2 W / (rho S
 * C_L,max)), dV/V = -dS / 2S (Anderson, Introduction to Flight, 5.19),
 * within 25 % (C_L,max moves a little with the panel too); and in a
 * mission only its allowed changes are stepped, a tenth of their range. */
static void test_sensitivity(void **state)
{
	struct session *s = *state;
	const cJSON *e, *list;
	cJSON *root;
	double before, after, step, area, per_step = NAN;

	assert_int_equal(run(s, "sensitivity"), CMD_ERROR);
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "sensitivity stall_speed_m_s --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	assert_non_null(root);
	e = compared(cJSON_GetObjectItemCaseSensitive(root, "parameters"),
	    "span_m", "wing", 1);
	assert_non_null(e);
	step = number_of(e, "step");
	assert_true(step == 0.1);
	cJSON_ArrayForEach(list, cJSON_GetObjectItemCaseSensitive(e, "effects"))
		per_step = number_of(list, "per_step");
	cJSON_Delete(root);

	assert_int_equal(run(s, "analyze --json"), CMD_OK);
	before = json_figure(out.text, "stall_speed_m_s");
	area = json_figure(out.text, "wing_area_m2");
	assert_int_equal(run(s, "set wing span_m 2.6 --panel 1"), CMD_OK);
	assert_int_equal(run(s, "analyze --json"), CMD_OK);
	after = json_figure(out.text, "stall_speed_m_s");
	assert_true(fabs(per_step - (after - before)) < 1e-9);
	/* Both sides: 2 x 0.1 m of the 1.63 m chord. */
	assert_true(fabs(per_step / (-before * 2 * 0.1 * 1.63 / (2 * area)) -
	    1.0) < 0.25);

	assert_int_equal(run(s, "mission start tip-stall"), CMD_OK);
	assert_int_equal(run(s, "sensitivity --json"), CMD_OK);
	root = cJSON_Parse(out.text);
	cJSON_ArrayForEach(e, cJSON_GetObjectItemCaseSensitive(root,
	    "parameters")) {
		assert_string_equal(cJSON_GetObjectItemCaseSensitive(e,
		    "part")->valuestring, "wing");
		assert_int_equal(number_of(e, "panel"), 2);
	}
	e = compared(cJSON_GetObjectItemCaseSensitive(root, "parameters"),
	    "twist_deg", "wing", 2);
	assert_non_null(e);
	assert_true(fabs(fabs(number_of(e, "step")) - 1.2) < 1e-12);
	cJSON_Delete(root);
	assert_int_equal(run(s, "sensitivity no_such_figure"), CMD_ERROR);
	expect_output("mission figures");

	/* What the designer says under a slider: a flap's span at its top
	 * steps down, and the flaps-down stall speed rises. */
	{
		char words[160];
		const struct design *d;
		const struct design_param *q;
		int wing;
		assert_int_equal(run(s, "open trainer"), CMD_OK);
		d = session_design(s);
		wing = design_find_part(d, "wing");
		q = design_param_find("flap_span_fraction", PARAM_PANEL, PART_WING,
		    PROP_PISTON);
		assert_non_null(q);
		assert_true(sensitivity_step_words(s, d, wing, 0, q, 0.1,
		    "stall_speed_flaps_m_s", words, sizeof words));
		assert_string_equal(words, "step -0.1: stall speed with flaps "
		    "+0.3 m/s");
		assert_true(sensitivity_step_words(s, d, wing, 0, q, 0.1,
		    "stall_speed_m_s", words, sizeof words));
		assert_string_equal(words, "step -0.1: stall speed unchanged");
	}
}

/* All panels as one: the spans scale to the total asked, the angles
 * shift, differences kept; it is one change of the mission's budget. */
static void test_panels_together(void **state)
{
	struct session *s = *state;
	const struct design *d;
	const struct design_part *w;
	struct mission_spent spent;

	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "set wing span_m 6.6 --panel all --together"),
	    CMD_OK);
	expect_output("to a total of 6.6 m (it was 5.5 m)");
	expect_output("each panel's span times 1.2");
	d = session_design(s);
	w = &d->parts[design_find_part(d, "wing")];
	assert_true(fabs(w->panels[SIDE_RIGHT][0].span_m - 3.0) < 1e-9);
	assert_true(fabs(w->panels[SIDE_RIGHT][1].span_m - 3.6) < 1e-9);
	assert_true(fabs(w->panels[SIDE_LEFT][1].span_m - 3.6) < 1e-9);
	assert_int_equal(run(s, "set wing twist_deg 0.25 --panel all --together"),
	    CMD_OK);
	d = session_design(s);
	w = &d->parts[design_find_part(d, "wing")];
	assert_true(fabs(w->panels[SIDE_RIGHT][1].twist_deg - -1.25) < 1e-9);
	/* Beyond a panel's range: nothing is set. */
	assert_int_equal(run(s, "set wing twist_deg -9.5 --panel all "
	    "--together"), CMD_ERROR);
	expect_output("panel 2's twist would be -11");
	assert_int_equal(run(s, "set wing twist_deg 9.5 --panel 1 --together"),
	    CMD_ERROR);
	expect_output("--together goes with --panel all");

	assert_int_equal(run(s, "mission start stubby-wing"), CMD_OK);
	d = session_design(s);
	w = &d->parts[design_find_part(d, "wing")];
	if (w->n_panels[SIDE_RIGHT] > 1) {
		char line[96];
		snprintf(line, sizeof line, "set wing span_m %g --panel all "
		    "--together", w->panels[SIDE_RIGHT][0].span_m +
		    w->panels[SIDE_RIGHT][1].span_m + 0.2);
		assert_int_equal(run(s, line), CMD_OK);
		mission_budget_spent(session_mission(s), session_design(s), &spent);
		assert_int_equal(spent.changes, 1);
	}
}

static int count_char(const char *text, char c)
{
	int n = 0;

	for (const char *p = text; *p != '\0'; p++)
		n += *p == c;
	return n;
}

/* A part added is drawn where it sits: baggage is an '@' of its own, and
 * the key says what an '@' is. */
static void test_added_loads_are_drawn(void **state)
{
	struct session *s = *state;
	int before;

	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "view top"), CMD_OK);
	before = count_char(out.text, '@');
	expect_output("@ a load: crew, payload, fuel, battery");
	assert_int_equal(run(s, "add payload-baggage"), CMD_OK);
	assert_int_equal(run(s, "move payload 4.6 0 0.9"), CMD_OK);
	assert_int_equal(run(s, "view top"), CMD_OK);
	assert_int_equal(count_char(out.text, '@'), before + 1);
}

/* The mass and the flaps are conditions too: set once, every answer is
 * at them (the header, figures, why, the Now line, the flight and its
 * debrief), and a mass the parts already exceed is refused. */
static void test_conditions_mass_and_flaps(void **state)
{
	struct session *s = *state;
	char roll[32], line[160];
	const char *at;

	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "conditions mass 500"), CMD_ERROR);
	expect_output("its parts alone weigh 978.0 kg");
	assert_int_equal(run(s, "conditions mass design"), CMD_OK);
	expect_output("978.0 kg (as loaded)");
	assert_int_equal(run(s, "conditions takeoff-flaps 50"), CMD_ERROR);
	expect_output("from 0 to 40 deg");   /* its slotted flaps' travel */
	assert_int_equal(run(s, "conditions takeoff-flaps 10"), CMD_OK);
	expect_output("takeoff flaps                          10.00 deg");
	assert_int_equal(run(s, "figures speeds"), CMD_OK);
	expect_output("Trainer (not saved yet), at 978.0 kg (as loaded), cruising");
	at = strstr(out.text, "takeoff ground roll ");
	assert_non_null(at);
	assert_int_equal(sscanf(at, "takeoff ground roll %31[0-9] m", roll), 1);
	assert_int_equal(run(s, "why stall"), CMD_OK);
	expect_output("at 978.0 kg (as loaded)");
	assert_int_equal(run(s, "set gear mass_kg 60"), CMD_OK);
	assert_int_equal(run(s, "undo"), CMD_OK);
	expect_output("Now: mass 978.0 kg");
	snprintf(line, sizeof line, "takeoff roll %s m.", roll);
	expect_output(line);
	assert_int_equal(run(s, "fly"), CMD_OK);
	expect_output("Flaps 10 degrees, the conditions' takeoff flaps");
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	assert_int_equal(run(s, "debrief"), CMD_OK);
	snprintf(line, sizeof line, "predicted %s m, flown ", roll);
	expect_output(line);
	assert_int_equal(run(s, "abort"), CMD_OK);
	assert_int_equal(run(s, "conditions reset"), CMD_OK);
	assert_int_equal(run(s, "figures speeds"), CMD_OK);
	expect_output("at 1157.0 kg (its maximum takeoff mass)");
}

/* A mission file of the player's own, in $XDG_DATA_HOME/rbt/missions
 * (which the caller has pointed at the test's folder), with the given
 * prepare list and steps (JSON text, "" for none); its path in path. */
static void write_mission(const char *name, const char *id,
    const char *prepare, const char *steps, char *path, size_t size)
{
	char dir[1024];
	FILE *f;

	snprintf(dir, sizeof dir, "mkdir -p '%s/rbt/missions'",
	    getenv("XDG_DATA_HOME"));
	assert_int_equal(system(dir), 0);
	snprintf(path, size, "%s/rbt/missions/%s", getenv("XDG_DATA_HOME"),
	    name);
	f = fopen(path, "w");
	assert_non_null(f);
	fprintf(f, "{\"format\": \"rbt-mission\", \"version\": 1, \"id\": "
	    "\"%s\", \"title\": \"T\", \"goal\": \"g\", \"briefing\": "
	    "[\"b\"], \"design\": \"designs/trainer.json\", %s%s%s%s"
	    "\"requirements\": [{\"id\": \"a\", \"figure\": \"mass_kg\", "
	    "\"at_most\": 1}], \"solution\": [\"set wing mass_kg 0\"]}\n", id,
	    prepare[0] ? "\"prepare\": " : "", prepare, prepare[0] ? ", " : "",
	    steps);
	assert_int_equal(fclose(f), 0);
}

/* The player's missions folder is the test's own while a test runs. */
static char *saved_xdg_data;

static int setup_own_missions(void **state)
{
	const char *xdg = getenv("XDG_DATA_HOME");

	saved_xdg_data = xdg != NULL ? strdup(xdg) : NULL;
	setenv("XDG_DATA_HOME", test_dir, 1);
	return setup(state);
}

static int teardown_own_missions(void **state)
{
	if (saved_xdg_data != NULL)
		setenv("XDG_DATA_HOME", saved_xdg_data, 1);
	else
		unsetenv("XDG_DATA_HOME");
	free(saved_xdg_data);
	saved_xdg_data = NULL;
	return teardown(state);
}

/* A mission found by its id whose prepare fails says which file it is
 * (the path was read after the list of paths was freed). */
static void test_mission_errors_name_the_file(void **state)
{
	char path[1024], want[1200];

	write_mission("broken-prepare.json", "broken-prepare",
	    "[\"set wing spam_m 3\"]", "", path, sizeof path);
	assert_int_equal(run(*state, "mission start broken-prepare"), CMD_ERROR);
	snprintf(want, sizeof want, "%s: prepare[0]: 'set wing spam_m 3' fails",
	    path);
	expect_output(want);
	assert_int_equal(run(*state, "mission check broken-prepare"), CMD_ERROR);
	expect_output(want);
}

/* A mission whose prepare starts itself is refused where it is loaded, in
 * the list, at start and at check: it recursed until the stack overflowed
 * (rc 139). */
static void test_mission_that_recurses_is_refused(void **state)
{
	char path[1024], want[1400];

	write_mission("recurse.json", "recurse", "[\"miss start recurse\"]", "",
	    path, sizeof path);
	snprintf(want, sizeof want, "%s: prepare[0]: 'miss start recurse' is not "
	    "a command a mission may run (they are: add, remove, move, rotate, "
	    "set, undo, redo, each written in full)", path);
	assert_int_equal(run(*state, "mission start recurse"), CMD_ERROR);
	expect_output(want);
	assert_null(session_mission(*state));
	assert_int_equal(run(*state, "mission check recurse"), CMD_ERROR);
	expect_output(want);
	assert_int_equal(run(*state, "mission list"), CMD_OK);
	expect_output(want);
	unlink(path);
	/* A tutorial step waits for a command by its full name: the event
	 * carries that, so a typo or a prefix would never come. */
	write_mission("steps.json", "steps", "", "\"steps\": [{\"say\": \"Fly.\", "
	    "\"until\": \"command flyy\"}], ", path, sizeof path);
	assert_int_equal(run(*state, "mission start steps"), CMD_ERROR);
	snprintf(want, sizeof want, "%s: steps[0].until: 'flyy' is not a "
	    "command; did you mean 'fly'?", path);
	expect_output(want);
	write_mission("steps.json", "steps", "", "\"steps\": [{\"say\": \"Look.\", "
	    "\"until\": \"command fig\"}], ", path, sizeof path);
	assert_int_equal(run(*state, "mission check steps"), CMD_ERROR);
	expect_output("steps[0].until: 'fig' is not a command; did you mean "
	    "'figures'?");
	write_mission("steps.json", "steps", "", "\"steps\": [{\"say\": \"Look.\", "
	    "\"until\": \"command figures\"}], ", path, sizeof path);
	assert_int_equal(run(*state, "mission start steps"), CMD_OK);
	unlink(path);
}

/* Where a mission's lines run, only the edits run, whatever the loader let
 * through: the command as it resolves is checked. */
static void test_edits_only_session(void **state)
{
	struct session *s = *state;

	session_set_edits_only(s, true);
	assert_int_equal(run(s, "mission start tutorial"), CMD_ERROR);
	expect_output("'mission' is not a command a mission may run");
	assert_int_equal(run(s, "miss list"), CMD_ERROR);
	expect_output("'mission' is not a command a mission may run");
	assert_int_equal(run(s, "open trainer"), CMD_ERROR);
	assert_null(session_design(s));
	assert_int_equal(run(s, "set wing span_m 3"), CMD_ERROR);
	expect_output("no design is open");      /* an edit, let through */
	session_set_edits_only(s, false);
	assert_int_equal(run(s, "open trainer"), CMD_OK);
}

/* With speech on, the lines that matter most say their units in words:
 * a change's reply, the Now line, the settings and the flight's events. */
static void test_speech_says_the_units_of_the_lines_that_matter(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "speech on"), CMD_OK);
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "set wing span_m 3.2 --panel 2"), CMD_OK);
	expect_output("to 3.2 metres (it was 3); its mass follows its area, now "
	    "118.9 kilograms.");
	expect_output("best lift to drag 12.6");
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	expect_output("Throttle 100 percent.");
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	expect_output(" seconds: lift-off at ");
	expect_output(" metres per second, ");
	assert_null(strstr(out.text, "m/s"));
	assert_null(strstr(out.text, " s:"));
	assert_int_equal(run(s, "flaps 25"), CMD_OK);
	expect_output("Flaps 25 percent down");
	assert_int_equal(run(s, "speech off"), CMD_OK);
}

/* A number may carry its unit, from a closed table of the same kind: it
 * is converted and the reply says both; one of another kind is refused,
 * naming those it takes. [NIST SP 811: 1 ft = 0.3048 m exactly, 1 lb =
 * 0.45359237 kg exactly, 1 hp = 745.69987 W, 1 kt = 1852/3600 m/s.] */
static void test_numbers_with_their_units(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "atmosphere 5000ft"), CMD_OK);
	expect_output("ALTITUDE_M: 5000ft is 1524 m.");
	expect_output("Atmosphere at 1524 m");
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "set engine power_kw 180hp"), CMD_OK);
	expect_output("power_kw: 180hp is 134.2 kW.");
	assert_int_equal(run(s, "set engine mass_kg 430lb"), CMD_OK);
	expect_output("mass_kg: 430lb is 195 kg.");
	assert_int_equal(run(s, "set wing span_m 3kt --panel 2"), CMD_ERROR);
	expect_output("span_m takes a number in m (m, ft, km or nm after it), "
	    "not 'kt'");
	assert_int_equal(run(s, "analyze --alt 99999ft"), CMD_ERROR);
	expect_output("must be a number from 0 to 15000 m, got '99999ft' "
	    "(30480 m)");
	assert_int_equal(run(s, "analyze --alt 10000ft --json"), CMD_OK);
	assert_null(strstr(out.text, "is 3048 m"));   /* JSON alone */
	expect_output("\"cruise_altitude_m\":\t3048");
	/* The heights until stops at, in feet if the player likes. */
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until altitude 500ft"), CMD_OK);
	expect_output("M: 500ft is 152.4 m.");
	expect_output("height 152 m");
}

/* Under units aviation the flight's events and move's echo are in knots
 * and feet too, not metric beside them. */
static void test_events_speak_the_players_units(void **state)
{
	struct session *s = *state;
	const char *at;

	assert_int_equal(run(s, "units aviation"), CMD_OK);
	assert_int_equal(run(s, "open trainer"), CMD_OK);
	assert_int_equal(run(s, "move wing 0.1"), CMD_OK);
	expect_output("Moved 'wing' to x 6.2 ft, y 0.0 ft, z 4.3 ft.");
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "throttle 100"), CMD_OK);
	assert_int_equal(run(s, "until liftoff"), CMD_OK);
	at = strstr(out.text, "lift-off at ");
	assert_non_null(at);
	assert_non_null(strstr(at, " kt, "));
	assert_non_null(strstr(at, " ft down the runway"));
	assert_null(strstr(out.text, "m/s"));
	assert_int_equal(run(s, "abort"), CMD_OK);
	assert_int_equal(run(s, "debrief"), CMD_OK);
	expect_output("ft above the field at ");
	assert_null(strstr(out.text, "m/s"));
	assert_int_equal(run(s, "units metric"), CMD_OK);
}

/* Each face its own words: T.B.D. names the keys in the full-screen
 * hangar and the commands in the text mode, and holding the flight says
 * how to go on in each. */
static void test_each_face_its_own_words(void **state)
{
	struct session *s = *state;

	assert_int_equal(run(s, "mission start tutorial"), CMD_OK);
	expect_output("T.B.D.: Everything here is a command: type it at the "
	    "prompt");
	session_set_full_screen(s, true);
	assert_int_equal(run(s, "mission start tutorial"), CMD_OK);
	expect_output("T.B.D.: Everything here is a command, and most have a "
	    "key: ':' types any command.");
	assert_int_equal(run(s, "fly"), CMD_OK);
	assert_int_equal(run(s, "pause"), CMD_OK);
	expect_output(": Space flies on.");
	assert_null(strstr(out.text, "wait, step, until"));
	session_set_full_screen(s, false);
	assert_int_equal(run(s, "pause"), CMD_OK);
	expect_output("Here time moves only when you say: wait, step, until.");
}

/* The first line points a newcomer to the tutorial, and someone who has
 * passed it to where they left off; both say the units can be spoken. */
static void test_the_welcome_knows_the_player(void **state)
{
	struct session *s = *state;
	char *xdg = getenv("XDG_DATA_HOME") ? strdup(getenv("XDG_DATA_HOME")) :
	    NULL;
	char home[] = "/tmp/rbt-welcome-XXXXXX", line[512];

	assert_non_null(mkdtemp(home));
	setenv("XDG_DATA_HOME", home, 1);
	cmd_welcome(s, "text mode", line, sizeof line);
	assert_non_null(strstr(line, "text mode. New here? 'mission start "
	    "tutorial' begins"));
	assert_non_null(strstr(line, "'speech on'"));
	assert_int_equal(run(s, "mission start tutorial"), CMD_OK);
	assert_int_equal(run(s, "set wing span_m 3 --panel 2"), CMD_OK);
	assert_int_equal(run(s, "mission submit"), CMD_OK);
	expect_output("passed");
	cmd_welcome(s, "text mode", line, sizeof line);
	assert_non_null(strstr(line, "Welcome back: 'mission list' shows where "
	    "you are"));
	if (xdg != NULL)
		setenv("XDG_DATA_HOME", xdg, 1);
	else
		unsetenv("XDG_DATA_HOME");
	free(xdg);
	snprintf(line, sizeof line, "rm -rf '%s'", home);
	assert_int_equal(system(line), 0);
}

/* With no home, or one too long for a path, a submission says why it is
 * not recorded: the message was printed from a buffer nothing had written
 * ("Not recorded: MET (by analysis)."). */
static void test_mission_without_a_home(void **state)
{
	struct session *s = *state;
	char *home = getenv("HOME") ? strdup(getenv("HOME")) : NULL;
	char *xdg = getenv("XDG_DATA_HOME") ? strdup(getenv("XDG_DATA_HOME")) :
	    NULL;
	static char long_home[5000];

	unsetenv("HOME");
	unsetenv("XDG_DATA_HOME");
	assert_int_equal(run(s, "mission start stubby-wing"), CMD_OK);
	assert_int_equal(run(s, "mission submit"), CMD_OK);
	expect_output("(Not recorded: no folder for your files: set HOME or "
	    "XDG_DATA_HOME.)\n");
	assert_int_equal(run(s, "mission progress"), CMD_ERROR);
	assert_string_equal(out.text, "no folder for your files: set HOME or "
	    "XDG_DATA_HOME\n");
	assert_int_equal(run(s, "mission resume stubby-wing"), CMD_OK);
	expect_output("No design of yours is kept for it (no folder for your "
	    "files: set HOME or XDG_DATA_HOME); you have the flawed start.");
	memset(long_home, 'a', sizeof long_home - 1);
	long_home[0] = '/';
	setenv("HOME", long_home, 1);
	assert_int_equal(run(s, "mission submit"), CMD_OK);
	expect_output("(Not recorded: no folder for your files: the path from "
	    "HOME or XDG_DATA_HOME is longer than 4095 bytes.)\n");
	assert_int_equal(run(s, "mission progress"), CMD_ERROR);
	expect_output("is longer than 4095 bytes");
	if (home != NULL)
		setenv("HOME", home, 1);
	else
		unsetenv("HOME");
	if (xdg != NULL)
		setenv("XDG_DATA_HOME", xdg, 1);
	free(home);
	free(xdg);
}

/* A data folder without the section table judges nothing, so mission
 * check fails saying so: it said the solution passed, never having judged
 * it. */
static void test_mission_check_needs_the_table(void **state)
{
	char cmd[4096], dir[512];
	struct session *s;

	(void)state;
	snprintf(dir, sizeof dir, "%s/no-table", test_dir);
	snprintf(cmd, sizeof cmd, "mkdir -p '%s/designs' && cp '%s/designs/"
	    "trainer.json' '%s/designs/'", dir, test_data_dir(), dir);
	assert_int_equal(system(cmd), 0);
	s = session_create(dir);
	session_set_output(s, capture_line, &out);
	assert_int_equal(run(s, "mission check missions/01-stubby-wing.json"),
	    CMD_ERROR);
	expect_output("the section table is missing, so no mission can be "
	    "checked: ");
	expect_output("airfoils/clmax.json");
	assert_null(strstr(out.text, "passes"));
	session_destroy(s);
}

static void test_help(void **state)
{
	(void)state;
	assert_int_equal(run(*state, "help"), CMD_OK);
	expect_output("  Reference: atmosphere, airfoil, section.\n");
	assert_true(out.lines <= 8);      /* a screenful, a listener's breath */
	assert_int_equal(run(*state, "help all"), CMD_OK);
	expect_output("  atmosphere ALTITUDE_M  the standard atmosphere at an "
	    "altitude\n");
	expect_output("  quit                   leave the game\n");
	/* Ranges in plain digits, as a refusal gives them. */
	assert_int_equal(run(*state, "help until"), CMD_OK);
	expect_output("(0.008333 to 3600 s)");
	assert_int_equal(run(*state, "help plot"), CMD_OK);
	expect_output("(10000 to 100000000)");
	assert_int_equal(run(*state, "help air"), CMD_OK);
	expect_output("airfoil CODE [OPTION]...\n  Surface coordinates");
	expect_output("  --points N  how many surface points (default 161) (7 to "
	    "1001)\n");
	expect_output("  --json  answer with one JSON document");
	assert_int_equal(run(*state, "help nothing"), CMD_ERROR);
	expect_output("no command 'nothing'");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_table_is_complete),
		cmocka_unit_test(test_find_by_name_and_prefix),
		cmocka_unit_test_setup_teardown(test_subcommands_by_their_start,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_one_truth_at_the_sessions_conditions, setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_every_analysis_figure_is_a_requirement, setup, teardown),
		cmocka_unit_test_setup_teardown(test_a_bank_while_the_helper_flies,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_an_allowed_change_of_one_panel,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_a_step_says_true_figures,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_predict_then_see,
		    setup_own_missions, teardown_own_missions),
		cmocka_unit_test_setup_teardown(
		    test_the_flown_climb_is_the_steady_one, setup, teardown),
		cmocka_unit_test_setup_teardown(test_the_rules_as_they_happen, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_brief_figures_are_the_headline,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_the_welcome_knows_the_player,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_each_face_its_own_words, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_events_speak_the_players_units,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_numbers_with_their_units, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(
		    test_speech_says_the_units_of_the_lines_that_matter, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_atmosphere_reads_in_labelled_lines,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_bad_arguments_say_what_is_accepted,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_json_is_si_with_unit_keys,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_figures_not_found_say_why, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_analyze_json_parses_with_every_key,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_section_and_airfoil, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_catalog_commands, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_completion, setup, teardown),
		cmocka_unit_test_setup_teardown(test_editing, setup, teardown),
		cmocka_unit_test_setup_teardown(test_events, setup, teardown),
		cmocka_unit_test_setup_teardown(
		    test_the_climb_helper_takes_the_pedals_back, setup, teardown),
		cmocka_unit_test_setup_teardown(test_spanload_with_the_landing_flaps,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_every_breach_listed_once, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(
		    test_a_fixed_gear_stays_down_under_the_helper, setup, teardown),
		cmocka_unit_test_setup_teardown(test_trim_limited_cl_max_is_said,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_design_commands, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_line_splitting, setup, teardown),
		cmocka_unit_test_setup_teardown(test_help, setup, teardown),
		cmocka_unit_test_setup_teardown(test_summary_and_keys, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_conditions_mass_and_flaps, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_compare_and_diff, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_sensitivity, setup, teardown),
		cmocka_unit_test_setup_teardown(test_panels_together, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_added_loads_are_drawn, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_written_texts_in_units, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_mission_judged_in_flight, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_mission_errors_name_the_file,
		    setup_own_missions, teardown_own_missions),
		cmocka_unit_test_setup_teardown(
		    test_mission_that_recurses_is_refused, setup_own_missions,
		    teardown_own_missions),
		cmocka_unit_test_setup_teardown(test_edits_only_session, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_mission_without_a_home, setup,
		    teardown),
		cmocka_unit_test(test_mission_check_needs_the_table),
	};
	return cmocka_run_group_tests_name("command", tests, test_make_dir,
	    test_remove_dir);
}
