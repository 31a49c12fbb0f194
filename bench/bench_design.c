/*
 * Benchmarks of the aircraft model and the headless command line: loading
 * the starter trainer, turning it into the physics' airplane, a whole
 * analysis with a 100-point drag polar, an edit and a step of the wing
 * designer's slider, a JSON file of small keys checked for keys given
 * twice (1 and 4 MiB: the check must stay near-linear), and `rbt analyze`
 * as a whole process (wall time and peak memory) beside a program that
 * does nothing but link the same libraries (bench/idle.c), the median of
 * 21 runs of each, taken in turns; and grading a class of 30 designs
 * (`rbt mission grade`) as a process. Each prints one line: name, value,
 * unit.
 *
 * Usage: bench_design PATH/TO/rbt [PATH/TO/idle] (run from the source
 * tree's top).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "../src/game/command.h"
#include "../src/game/sensitivity.h"
#include "../src/game/summary.h"
#include "../src/physics/airfoil.h"
#include "../src/render/views.h"
#include "../src/model/clmax_file.h"
#include "../src/model/design_file.h"
#include "../src/model/fileio.h"
#include "../src/model/polar_file.h"
#include "../src/physics/perf.h"
#include "bench_util.h"

#define TRAINER "data/designs/trainer.json"
#define POLAR_POINTS 100

static volatile double sink;
static struct design d;
static struct clmax_table table;

static void die(const char *what)
{
	fprintf(stderr, "bench_design: %s\n", what);
	exit(1);
}

static void bench_load(void)
{
	const int n = 500;
	char err[1024];
	double t0 = now_s();

	for (int i = 0; i < n; i++)
		if (!design_load(TRAINER, &d, err, sizeof err))
			die(err);
	printf("load the trainer design file: %.3g microseconds\n",
	    1e6 * (now_s() - t0) / n);
}

/* Everything `analyze` works out, without the printing. */
static void analyse(void)
{
	struct airplane_def a;
	struct perf_conditions c = perf_default_conditions();
	struct perf_figures f;
	struct aero_model m;
	static struct perf_point polar[POLAR_POINTS];
	char err[256];

	if (!design_to_airplane(&d, &a, NULL, err, sizeof err) ||
	    perf_figures(&a, &table, &c, &f) != PHYS_OK ||
	    aero_build(&a, &table, &m) != PHYS_OK ||
	    perf_curve(&m, &a, &c, c.cruise_altitude_m, 0.55 *
	    f.best_ld_speed_mps, 2.0 * f.best_ld_speed_mps, POLAR_POINTS,
	    polar) != PHYS_OK)
		die("the trainer does not analyse");
	sink = f.range_m + polar[POLAR_POINTS / 2].cd;
}

static void bench_analysis(void)
{
	const int n = 200;
	struct airplane_def a;
	char err[256];
	double t0 = now_s();

	for (int i = 0; i < 20000; i++)
		design_to_airplane(&d, &a, NULL, err, sizeof err);
	printf("design to airplane: %.3g microseconds\n",
	    1e6 * (now_s() - t0) / 20000);
	t0 = now_s();
	for (int i = 0; i < n; i++)
		analyse();
	printf("analyse a design with a %d-point drag polar: %.3g microseconds\n",
	    POLAR_POINTS, 1e6 * (now_s() - t0) / n);
}

static int compare_doubles(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

/* Runs argv to its end with stdout to /dev/null; its wall time (s), and
 * its peak resident size (kB) into *peak_kb when larger. */
static double run_once(char *const *argv, long *peak_kb)
{
	double t0 = now_s();
	struct rusage ru;
	int status;
	pid_t pid;

	fflush(stdout);   /* or the child writes our buffer again */
	pid = fork();
	if (pid < 0)
		die("cannot fork");
	if (pid == 0) {
		if (freopen("/dev/null", "w", stdout) == NULL)
			_exit(127);
		execv(argv[0], argv);
		_exit(127);
	}
	if (wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) ||
	    WEXITSTATUS(status) != 0)
		die("a timed process failed");
	if (ru.ru_maxrss > *peak_kb)
		*peak_kb = ru.ru_maxrss;
	return now_s() - t0;
}

/* `rbt analyze` as a process beside a program that only links the same
 * libraries (idle, may be NULL), taken in turns in the same run: the
 * median of 21 of each, and the largest peak resident size rbt reached. */
static void bench_process(const char *bin, const char *idle)
{
	enum { RUNS = 21 };
	double rbt_s[RUNS], idle_s[RUNS];
	long peak_kb = 0, idle_kb = 0;
	char rbt_bin[4096], verb[] = "analyze", design[] = TRAINER;
	char idle_bin[4096];
	char *rbt_argv[] = { rbt_bin, verb, design, NULL };
	char *idle_argv[] = { idle_bin, NULL };

	snprintf(rbt_bin, sizeof rbt_bin, "%s", bin);
	snprintf(idle_bin, sizeof idle_bin, "%s", idle != NULL ? idle : "");

	for (int i = 0; i < RUNS; i++) {
		rbt_s[i] = run_once(rbt_argv, &peak_kb);
		if (idle != NULL)
			idle_s[i] = run_once(idle_argv, &idle_kb);
	}
	qsort(rbt_s, RUNS, sizeof *rbt_s, compare_doubles);
	printf("rbt analyze %s as a process: %.3g milliseconds (median of %d), "
	    "peak memory %.2f MB\n", TRAINER, 1e3 * rbt_s[RUNS / 2], RUNS,
	    peak_kb / 1024.0);
	if (idle == NULL)
		return;
	qsort(idle_s, RUNS, sizeof *idle_s, compare_doubles);
	printf("a program that only links the same libraries: %.3g "
	    "milliseconds (median of %d); rbt analyze takes %.3g more\n",
	    1e3 * idle_s[RUNS / 2], RUNS, 1e3 * (rbt_s[RUNS / 2] -
	    idle_s[RUNS / 2]));
}

/* `rbt mission grade tutorial FOLDER --csv` over a class of 30 designs
 * (the trainer's file, copied): the median of 5 runs, and each design's
 * share. The tutorial's takeoff is flown by the autopilot for each. */
static void bench_grade(const char *bin)
{
	enum { RUNS = 5, CLASS = 30 };
	double run_s[RUNS];
	long peak_kb = 0;
	char dir[] = "/tmp/rbt-bench-class-XXXXXX", rbt_bin[4096];
	char verb[] = "mission", grade[] = "grade", id[] = "tutorial";
	char csv[] = "--csv", *text, err[1024], path[4200];
	char *argv[] = { rbt_bin, verb, grade, id, dir, csv, NULL };
	size_t len;

	if (mkdtemp(dir) == NULL)
		die("cannot make the class's folder");
	if ((text = fileio_read(TRAINER, FILEIO_FOUND, FILEIO_MAX_BYTES, &len,
	    err, sizeof err)) == NULL)
		die(err);
	for (int i = 0; i < CLASS; i++) {
		FILE *f;
		snprintf(path, sizeof path, "%s/student%02d.json", dir, i);
		if ((f = fopen(path, "w")) == NULL || fwrite(text, 1, len, f) != len ||
		    fclose(f) != 0)
			die("cannot write the class's designs");
	}
	free(text);
	snprintf(rbt_bin, sizeof rbt_bin, "%s", bin);
	for (int i = 0; i < RUNS; i++)
		run_s[i] = run_once(argv, &peak_kb);
	qsort(run_s, RUNS, sizeof *run_s, compare_doubles);
	printf("rbt mission grade tutorial, a class of %d designs as CSV: %.3g "
	    "seconds (median of %d), %.3g milliseconds a design, peak memory "
	    "%.2f MB\n", CLASS, run_s[RUNS / 2], RUNS, 1e3 * run_s[RUNS / 2] /
	    CLASS, peak_kb / 1024.0);
	for (int i = 0; i < CLASS; i++) {
		snprintf(path, sizeof path, "%s/student%02d.json", dir, i);
		remove(path);
	}
	rmdir(dir);
}

static void drop_line(void *user, enum session_line kind, const char *line)
{
	(void)user;
	(void)kind;
	sink = (double)strlen(line);
}

/* A session that writes nothing and says nothing, the trainer open. */
static struct session *trainer_session(void)
{
	struct session *s = session_create("data");

	session_set_output(s, drop_line, NULL);
	session_set_read_only(s, true);
	if (cmd_run_line(s, "open trainer") != CMD_OK)
		die("cannot open the trainer");
	return s;
}

/* The heaviest edit: a wing parameter, every figure it shows worked out
 * again, from the command's words to its printed answer. */
static void bench_edit(void)
{
	struct session *s = trainer_session();
	const int n = 200;
	double t0;

	t0 = now_s();
	for (int i = 0; i < n; i++) {
		char line[64];
		/* A new span each time: the model keeps the lattices of the last
		 * few shapes, and a shape seen before would not be solved. */
		snprintf(line, sizeof line, "set wing span_m %.2f --panel 2",
		    3.0 + 0.01 * (i % 50));
		if (cmd_run_line(s, line) != CMD_OK)
			die("the edit failed");
	}
	printf("set a wing parameter, command to printed answer: %.3g "
	    "microseconds\n", 1e6 * (now_s() - t0) / n);
	session_destroy(s);
}

/* `sensitivity` for the trainer: every number of it stepped once and its
 * headline figures found again; and one step against one figure, what a
 * designer would show beside its slider. */
static void bench_sensitivity(void)
{
	static struct sensitivity sv;
	struct session *s = trainer_session();
	const int n = 3;
	double t0;

	t0 = now_s();
	for (int i = 0; i < n; i++)
		if (!sensitivity_find(s, NULL, session_design(s), -1, false, &sv))
			die("the sensitivity failed");
	printf("the trainer's sensitivity, %d parameters by %d figures: %.3g "
	    "ms\n", sv.n_knobs, sv.n_figures, 1e3 * (now_s() - t0) / n);
	printf("one parameter's step against its figures: %.3g ms\n",
	    1e3 * (now_s() - t0) / n / (sv.n_knobs + 1));
	session_destroy(s);
}

/* One step of a slider in the wing designer, without the terminal: the
 * `set` on the designer's copy (verbosity 0, as the designer runs it), the
 * figures it shows, and the drawings it redraws (the wing from above and
 * ahead, its section) into grids of the designer's size at 80x24. */
static void bench_designer_step(void)
{
	struct session *s = trainer_session();
	struct summary_row rows[SUMMARY_ROWS_MAX];
	struct grid *top = grid_create(30, 9), *front = grid_create(30, 4);
	struct grid *sec = grid_create(30, 5);
	static struct airplane_def a;
	struct design_map map;
	struct naca_section ns;
	const int n = 200;
	char err[256];
	double t0;

	session_set_verbosity(s, 0);
	airfoil_parse_naca("2412", &ns);
	t0 = now_s();
	for (int i = 0; i < n; i++) {
		const struct design *dd;
		char line[64];
		snprintf(line, sizeof line, "set wing span_m %.2f --panel 1",
		    2.5 + 0.01 * (i % 50));     /* each a shape not yet solved */
		if (cmd_run_line(s, line) != CMD_OK)
			die("the step failed");
		sink = summary_rows_of(s, NULL, SUMMARY_SURFACE, rows, err,
		    sizeof err);
		dd = session_design(s);
		if (!design_to_airplane(dd, &a, &map, err, sizeof err))
			die(err);
		design_airplane_keep_part(&a, &map, design_find_part(dd, "wing"));
		render_airplane(top, &a, VIEW_TOP, NULL);
		render_airplane(front, &a, VIEW_FRONT, NULL);
		render_section(sec, &ns);
	}
	printf("wing designer, one slider step without the terminal (set, "
	    "figures, drawings): %.3g microseconds\n", 1e6 * (now_s() - t0) / n);
	grid_free(top);
	grid_free(front);
	grid_free(sec);
	session_destroy(s);
}

/* One object of small keys, bytes long, each key once: the parser's
 * worst case for a check of keys given twice. */
static double parse_keys_ms(size_t bytes)
{
	char *t = malloc(bytes + 64), err[256];
	size_t n = 0;
	int k = 0, reps = 5;
	double t0;

	if (t == NULL)
		die("out of memory");
	t[n++] = '{';
	while (n < bytes - 32)
		n += (size_t)sprintf(t + n, "\"k%d\":%d,", k, k), k++;
	n += (size_t)sprintf(t + n, "\"end\":0}");
	t0 = now_s();
	for (int r = 0; r < reps; r++) {
		cJSON *j = fileio_parse_json("keys.json", t, n, 0, err, sizeof err);
		if (j == NULL)
			die(err);
		cJSON_Delete(j);
	}
	free(t);
	return 1e3 * (now_s() - t0) / reps;
}

static void bench_duplicate_keys(void)
{
	double one = parse_keys_ms(1u << 20), four = parse_keys_ms(4u << 20);

	printf("parse 1 MiB of small keys, each checked once: %.3g ms\n", one);
	printf("parse 4 MiB of small keys: %.3g ms (%.2f times 1 MiB; 4 is "
	    "linear)\n", four, four / one);
}

/* Each starter's whole figure set as the game works it out (its
 * operations, its maximum takeoff mass, the sections' polars): best of
 * five runs of ten. Last, since it turns the polars on. */
static void bench_starters(void)
{
	static const char *const names[] = { "trainer", "sailplane", "bizjet",
		"drone" };
	static struct design s;
	char path[256], err[512];

	polars_use_dir("data/airfoils/polars");
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
		struct airplane_def a;
		struct perf_conditions c;
		struct perf_figures f;
		double best = INFINITY;
		snprintf(path, sizeof path, "data/designs/%s.json", names[i]);
		if (!design_load(path, &s, err, sizeof err) ||
		    !design_to_airplane(&s, &a, NULL, err, sizeof err))
			die(err);
		design_conditions(&s, &c);
		for (int run = 0; run < 5; run++) {
			double t0 = now_s();
			for (int k = 0; k < 10; k++) {
				perf_figures(&a, &table, &c, &f);
				sink = f.range_m;
			}
			best = fmin(best, (now_s() - t0) / 10.0);
		}
		printf("the %s's figures as analyze finds them: %.3g microseconds\n",
		    names[i], 1e6 * best);
	}
}

int main(int argc, char **argv)
{
	char err[1024];

	if (!clmax_file_load("data/airfoils/clmax.json", &table, NULL, err,
	    sizeof err))
		die(err);
	/* The process first: a child's peak resident size counts its
	 * parent's at the fork, which grows with the benchmarks below. */
	if (argc > 1) {
		bench_process(argv[1], argc > 2 ? argv[2] : NULL);
		bench_grade(argv[1]);
	}
	bench_load();
	bench_analysis();
	bench_edit();
	bench_sensitivity();
	bench_designer_step();
	bench_duplicate_keys();
	bench_starters();
	return 0;
}
