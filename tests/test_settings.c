/*
 * The player's settings file: defaults, a round trip, where it lives, and
 * a clear message for each kind of bad file.
 */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/model/settings.h"
#include "test_util.h"

static char err[1024];

static void expect_bad(const char *text, const char *want)
{
	struct settings s = { .aviation_units = true, .speech = true };

	assert_false(settings_parse("s.json", text, strlen(text), &s, err,
	    sizeof err));
	if (strstr(err, want) == NULL || strncmp(err, "s.json: ", 8) != 0)
		fail_msg("message '%s' lacks '%s'", err, want);
	assert_true(s.aviation_units && s.speech);   /* untouched */
}

static void test_defaults_and_round_trip(void **state)
{
	char path[1024];
	struct settings s = settings_default(), back;
	bool missing;

	(void)state;
	assert_false(s.aviation_units);
	assert_false(s.speech);
	snprintf(path, sizeof path, "%s/deep/er/settings.json", test_dir);
	assert_true(settings_load(path, &back, &missing, err, sizeof err));
	assert_true(missing);
	s.aviation_units = s.speech = s.bell = true;
	s.verbosity = VERBOSITY_FULL;
	s.announce_s = 12.5;
	s.drawing = DRAWING_BRAILLE;
	assert_true(settings_save(path, &s, err, sizeof err));
	assert_true(settings_load(path, &back, &missing, err, sizeof err));
	assert_false(missing);
	assert_true(back.aviation_units && back.speech && back.bell);
	assert_int_equal(back.verbosity, VERBOSITY_FULL);
	assert_near(back.announce_s, 12.5, 0.0);
	assert_int_equal(back.drawing, DRAWING_BRAILLE);
}

static void test_where_it_lives(void **state)
{
	char p[1024];

	(void)state;
	setenv("XDG_CONFIG_HOME", "/x/cfg", 1);
	assert_true(settings_path(p, sizeof p));
	assert_string_equal(p, "/x/cfg/rbt/settings.json");
	setenv("XDG_CONFIG_HOME", "relative", 1);
	setenv("HOME", "/home/s", 1);
	assert_true(settings_path(p, sizeof p));
	assert_string_equal(p, "/home/s/.config/rbt/settings.json");
	/* A relative or empty HOME is no home, not the current folder. */
	setenv("HOME", "rel", 1);
	assert_false(settings_path(p, sizeof p));
	setenv("HOME", "", 1);
	assert_false(settings_path(p, sizeof p));
}

static void test_bad_files(void **state)
{
	(void)state;
	expect_bad("", "unexpected end of file");
	expect_bad("[]", "must be a JSON object");
	expect_bad("{\"format\": \"rbt-design\", \"version\": 1}",
	    "format: must be \"rbt-settings\"");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 2}",
	    "version: 2 is newer than this rbt reads (up to 1)");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, \"units\": "
	    "\"furlongs\"}", "units: must be \"metric\" or \"aviation\"");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, \"speech\": "
	    "1}", "speech: must be true or false, got a number");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, \"unit\": "
	    "\"metric\"}", "unit: unknown field; did you mean 'units'?");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, \"units\": "
	    "[[1]]}", "nested deeper");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, "
	    "\"verbosity\": \"loud\"}", "verbosity: must be \"brief\", \"normal\" "
	    "or \"full\"");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, \"bell\": "
	    "\"yes\"}", "bell: must be true or false, got a string");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, "
	    "\"announce_s\": -1}", "announce_s: must be a number from 0 to 600 s");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, "
	    "\"drawing\": \"dots\"}", "drawing: must be \"ascii\", \"utf8\" "
	    "or \"braille\"");
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1, "
	    "\"drawing\": true}", "drawing: must be");
}

/* Inputs that once broke a fuzzer (tests/fuzz/regress/settings/): each is
 * refused with a message, nothing worse. The first: a version number too
 * large for an int, once converted to one. */
static void test_fuzz_regressions(void **state)
{
	DIR *dir = opendir("tests/fuzz/regress/settings");
	struct dirent *e;

	(void)state;
	assert_non_null(dir);
	while ((e = readdir(dir)) != NULL) {
		char p[1024];
		struct settings s;
		bool missing;
		if (e->d_name[0] == '.')
			continue;
		snprintf(p, sizeof p, "tests/fuzz/regress/settings/%s", e->d_name);
		if (!settings_load(p, &s, &missing, err, sizeof err))
			assert_non_null(strstr(err, p));
	}
	closedir(dir);
	expect_bad("{\"format\": \"rbt-settings\", \"version\": 1e300}",
	    "version: must be a whole number from 1 to 1000000, got 1e+300");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_defaults_and_round_trip),
		cmocka_unit_test(test_where_it_lives),
		cmocka_unit_test(test_bad_files),
		cmocka_unit_test(test_fuzz_regressions),
	};
	return cmocka_run_group_tests_name("settings", tests, test_make_dir,
	    test_remove_dir);
}
