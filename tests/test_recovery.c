/*
 * The recovery file (src/game/recovery.h): unsaved work kept when the game
 * is stopped from outside, listed newest first, opened again unchanged and
 * still unsaved, dropped once saved; bad recovery files are refused with
 * the file and field named, and never removed by a failed load.
 */
#include <signal.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../src/game/command.h"
#include "../src/game/recovery.h"
#include "../src/mission/mission.h"
#include "../src/model/design_file.h"
#include "../src/model/fileio.h"
#include "test_util.h"

static char said[16384];

static void capture(void *user, enum session_line kind, const char *line)
{
	size_t n = strlen(said);

	(void)user;
	(void)kind;
	snprintf(said + n, sizeof said - n, "%s\n", line);
}

static struct session *game(void)
{
	struct session *s = session_create(test_data_dir());

	session_set_output(s, capture, NULL);
	return s;
}

static void run(struct session *s, const char *line, enum cmd_status want)
{
	enum cmd_status got;

	said[0] = '\0';
	got = cmd_run_line(s, line);
	if (got != want) {
		print_error("'%s' gave %d, wanted %d:\n%s", line, got, want, said);
		fail();
	}
}

static void expect_said(const char *fragment)
{
	if (strstr(said, fragment) == NULL) {
		print_error("lacks '%s':\n%s", fragment, said);
		fail();
	}
}

/* Each test in a state folder of its own. */
static int fresh_state(void **state)
{
	static int n;
	char dir[256], data[256];

	(void)state;
	snprintf(dir, sizeof dir, "%s/state%d", test_dir, ++n);
	snprintf(data, sizeof data, "%s/data%d", test_dir, n);
	setenv("XDG_STATE_HOME", dir, 1);
	setenv("XDG_DATA_HOME", data, 1);
	return 0;
}

static void test_nothing_to_keep(void **state)
{
	struct session *s = game();
	char file[4200], err[4400], *files[RECOVERY_MAX];

	(void)state;
	assert_false(recovery_keep(s, "SIGTERM", file, sizeof file, err,
	    sizeof err));
	assert_string_equal(err, "");     /* no design: nothing, no error */
	run(s, "open trainer", CMD_OK);
	assert_false(recovery_keep(s, "SIGTERM", file, sizeof file, err,
	    sizeof err));
	assert_string_equal(file, "");    /* unchanged: nothing either */
	assert_int_equal(recovery_list(files, RECOVERY_MAX), 0);
	said[0] = '\0';
	recovery_offer(s);
	assert_string_equal(said, "");
	run(s, "recover", CMD_ERROR);
	expect_said("nothing is kept");
	session_destroy(s);
}

static void test_kept_opened_and_dropped_on_save(void **state)
{
	struct session *s = game(), *next;
	char file[4200], err[4400], *files[RECOVERY_MAX];
	struct design before;
	int n;

	(void)state;
	run(s, "mission start stubby-wing", CMD_OK);
	run(s, "set wing span 3.5 --panel 2", CMD_OK);
	before = *session_design(s);
	assert_true(recovery_keep(s, "hang-up", file, sizeof file, err,
	    sizeof err));
	n = recovery_list(files, RECOVERY_MAX);
	assert_int_equal(n, 1);
	assert_string_equal(files[0], file);
	recovery_free_list(files, n);
	session_destroy(s);

	/* The next start: offered, then opened as it was, mission and all. */
	next = game();
	said[0] = '\0';
	recovery_offer(next);
	expect_said("Unsaved changes to 'Trainer' were kept");
	expect_said("(hang-up, ");
	run(next, "recover", CMD_OK);
	expect_said("not saved yet");
	assert_non_null(session_mission(next));
	assert_string_equal(session_mission(next)->id, "stubby-wing");
	assert_true(session_design_dirty(next));
	{
		char *was = design_to_text(&before);
		char *is = design_to_text(session_design(next));
		assert_string_equal(is, was);
		free(was);
		free(is);
	}
	/* Saved, the kept copy goes. */
	run(next, "save mine", CMD_OK);
	expect_said("The copy kept when the game stopped is dropped.");
	assert_int_equal(access(file, F_OK), -1);
	session_destroy(next);
}

static void test_newest_first_and_by_number(void **state)
{
	struct session *s = game();
	char file[4200], err[4400], dir[4200];

	(void)state;
	run(s, "open trainer", CMD_OK);
	run(s, "set wing span 6 --panel 2", CMD_OK);
	assert_true(recovery_keep(s, "SIGTERM", file, sizeof file, err,
	    sizeof err));
	/* Names sort by time: an older one, written as a stop an hour ago
	 * would have. */
	snprintf(dir, sizeof dir, "%s", file);
	*strrchr(dir, '/') = '\0';
	{
		char older[4400];
		snprintf(older, sizeof older, "%s/20200101T000000Z-1.json", dir);
		run(s, "open sailplane", CMD_OK);
		run(s, "rotate wing 1", CMD_OK);
		assert_true(recovery_keep(s, "SIGHUP", file, sizeof file, err,
		    sizeof err));
		assert_int_equal(rename(file, older), 0);
	}
	run(s, "recover list", CMD_OK);
	expect_said("1  Trainer, kept ");
	expect_said("2  Sailplane, kept ");
	run(s, "recover", CMD_OK);
	assert_string_equal(session_design(s)->name, "Trainer");
	run(s, "recover 2", CMD_OK);
	assert_string_equal(session_design(s)->name, "Sailplane");
	run(s, "recover 3", CMD_ERROR);
	expect_said("number must be a number from 1 to 2");
	run(s, "recover discard 2", CMD_OK);
	run(s, "recover list", CMD_OK);
	assert_null(strstr(said, "Sailplane"));
	run(s, "recover discard all", CMD_OK);
	expect_said("Dropped 1 kept design.");
	run(s, "recover list", CMD_ERROR);
	session_destroy(s);
}

/* A bad recovery file: the error names it and the field, and it stays. */
static void expect_refused(const char *text, const char *fragment)
{
	char dir[4200], file[4400], err[4400];
	static struct recovery r;
	FILE *f;

	snprintf(dir, sizeof dir, "%s/rbt/recovery", getenv("XDG_STATE_HOME"));
	assert_true(fileio_make_dirs(dir, err, sizeof err));
	snprintf(file, sizeof file, "%s/20260101T000000Z-9.json", dir);
	f = fopen(file, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
	assert_false(recovery_load(file, &r, err, sizeof err));
	if (strstr(err, file) != err || strstr(err, fragment) == NULL) {
		print_error("error '%s' should start with the file and say '%s'\n",
		    err, fragment);
		fail();
	}
	{
		struct session *s = game();
		said[0] = '\0';
		recovery_offer(s);
		expect_said("It stays where it is");
		run(s, "recover", CMD_ERROR);
		session_destroy(s);
	}
	assert_int_equal(access(file, F_OK), 0);
}

static void test_bad_files_are_refused_and_kept(void **state)
{
	(void)state;
	expect_refused("{\"format\": \"rbt-design\", \"version\": 1}",
	    "format");
	expect_refused("{\"format\": \"rbt-recovery\", \"version\": 9}",
	    "version");
	expect_refused("{\"format\": \"rbt-recovery\", \"version\": 1, "
	    "\"kept_at\": \"today\"}", "design: missing");
	expect_refused("{\"format\": \"rbt-recovery\", \"version\": 1, "
	    "\"kept\": \"today\"}", "kept: unknown field; did you mean "
	    "'kept_at'?");
	expect_refused("{\"format\": \"rbt-recovery\", \"version\": 1, "
	    "\"design\": {\"format\": \"rbt-design\", \"version\": 1, "
	    "\"name\": \"x\", \"parts\": 3}}", "design.parts");
	expect_refused("{\"format\": \"rbt-recovery\", \"vers", "line 1");
}

/* A state folder that cannot be made: the reason, and nothing lost from
 * the session. */
static void test_no_folder_is_an_error(void **state)
{
	struct session *s = game();
	char file[4200], err[4400], blocker[4200];
	FILE *f;

	(void)state;
	snprintf(blocker, sizeof blocker, "%s/blocker", test_dir);
	f = fopen(blocker, "w");
	assert_non_null(f);
	fclose(f);
	setenv("XDG_STATE_HOME", blocker, 1);   /* a file, not a folder */
	run(s, "open trainer", CMD_OK);
	run(s, "set wing span 6 --panel 2", CMD_OK);
	assert_false(recovery_keep(s, "SIGTERM", file, sizeof file, err,
	    sizeof err));
	assert_non_null(strstr(err, "blocker/rbt: Not a directory"));
	assert_true(session_design_dirty(s));
	{
		char msg[9000];
		recovery_keep_on_stop(s, SIGTERM, msg, sizeof msg);
		assert_non_null(strstr(msg, "could not be kept"));
	}
	session_destroy(s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup(test_nothing_to_keep, fresh_state),
		cmocka_unit_test_setup(test_kept_opened_and_dropped_on_save,
		    fresh_state),
		cmocka_unit_test_setup(test_newest_first_and_by_number, fresh_state),
		cmocka_unit_test_setup(test_bad_files_are_refused_and_kept,
		    fresh_state),
		cmocka_unit_test_setup(test_no_folder_is_an_error, fresh_state),
	};

	return cmocka_run_group_tests(tests, test_make_dir, test_remove_dir);
}
