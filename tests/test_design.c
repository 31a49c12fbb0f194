/*
 * Designs and their files: the parameter table, the conversion to the
 * physics' airplane, round trips, atomic saves, and a clear message for
 * every kind of bad file.
 */
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../src/model/design_diff.h"
#include "../src/model/design_file.h"
#include "../src/model/fileio.h"
#include "../src/model/userdir.h"
#include "../src/physics/mass.h"
#include "../src/physics/propulsion.h"
#include "test_util.h"

static char err[1024];

static const char *path_of(const char *name)
{
	static char p[4][1024];
	static int i;

	i = (i + 1) % 4;
	snprintf(p[i], sizeof p[i], "%s/%s", test_dir, name);
	return p[i];
}

static const char *starter(const char *name)
{
	static char p[1024];

	snprintf(p, sizeof p, "%s/designs/%s", test_data_dir(), name);
	return p;
}

static void write_file(const char *path, const char *text, size_t len)
{
	FILE *f = fopen(path, "wb");

	assert_non_null(f);
	assert_int_equal(fwrite(text, 1, len, f), len);
	assert_int_equal(fclose(f), 0);
}

static struct design *load_trainer(void)
{
	static struct design d;

	if (!design_load(starter("trainer.json"), &d, err, sizeof err))
		fail_msg("%s", err);
	return &d;
}

/* --- The table and the conversion ----------------------------------------- */

static void test_every_parameter_is_sane(void **state)
{
	size_t n;
	const struct design_param *t = design_params(&n);

	(void)state;
	assert_true(n > 20);
	for (size_t i = 0; i < n; i++) {
		assert_true(t[i].min < t[i].max);
		assert_true(t[i].def >= t[i].min && t[i].def <= t[i].max);
		assert_true(t[i].types != 0);
		assert_non_null(t[i].help);
		/* Keys end in their unit, as the JSON output's do. */
		if (strcmp(t[i].unit, "m") == 0)
			assert_non_null(strstr(t[i].key, "_m"));
		if (strcmp(t[i].unit, "deg") == 0)
			assert_non_null(strstr(t[i].key, "_deg"));
	}
	assert_non_null(design_param_find("span_m", PARAM_PANEL, PART_WING, 0));
	assert_null(design_param_find("span_m", PARAM_PART, PART_WING, 0));
	assert_null(design_param_find("dihedral_deg", PARAM_PANEL, PART_VTAIL,
	    0));
	assert_null(design_param_find("power_kw", PARAM_PART, PART_ENGINE,
	    PROP_JET));
	assert_non_null(design_param_find("thrust_kn", PARAM_PART, PART_ENGINE,
	    PROP_JET));
}

static void test_default_parts_pass_the_checks(void **state)
{
	struct design d;

	(void)state;
	design_init(&d, "Defaults");
	for (int t = 0; t < PART_TYPE_COUNT; t++) {
		char id[24];
		snprintf(id, sizeof id, "part-%d", t);
		d.parts[d.n_parts++] = design_default_part((enum part_type)t,
		    PROP_PISTON, id);
	}
	if (!design_check(&d, err, sizeof err))
		fail_msg("%s", err);
}

static void test_trainer_becomes_the_airplane_it_describes(void **state)
{
	struct design *d = load_trainer();
	struct airplane_def a;
	struct design_map map;
	struct mass_props m;
	double area = 0.0;
	int w;

	(void)state;
	assert_true(design_to_airplane(d, &a, &map, err, sizeof err));
	w = airplane_main_wing(&a);
	assert_int_equal(w, 0);      /* parts[1], after the fuselage */
	assert_int_equal(map.surface_part[w], design_find_part(d, "wing"));
	assert_int_equal(a.n_surfaces, 3);
	assert_int_equal(a.n_bodies, 1);
	assert_int_equal(a.n_engines, 1);
	assert_int_equal(a.n_tanks, 2);
	assert_int_equal(a.n_masses, 4);      /* gear and three payloads */
	assert_int_equal(a.n_drag_areas, 4);  /* fuselage, wing, engine, gear */
	/* Cessna 172S POH: span 36 ft 1 in (11.0 m), wing area 174 ft^2
	 * (16.2 m^2). Within 1.5 %: the design's panels run to the centre line
	 * and round the tip chord. */
	for (int side = 0; side < 2; side++)
		for (int k = 0; k < a.surfaces[w].n_panels[side]; k++) {
			const struct panel_def *p = &a.surfaces[w].panels[side][k];
			area += p->span_m * (p->root_chord_m + p->tip_chord_m) / 2.0 *
			    cos(p->dihedral_rad);
		}
	assert_rel(area, 16.2, 0.015);
	assert_near(a.surfaces[w].panels[SIDE_LEFT][1].tip_chord_m, 1.12, 0.005);
	assert_near(a.surfaces[w].incidence_rad, 1.5 * M_PI / 180.0, 1e-12);
	/* Degrees and kilowatts in, SI out. */
	assert_near(a.engines[0].prop.rated_power_w, 134.0e3, 1e-9);
	assert_near(a.surfaces[2].panels[SIDE_RIGHT][0].dihedral_rad, M_PI / 2.0,
	    1e-12);
	assert_int_equal(a.surfaces[2].n_panels[SIDE_LEFT], 0);
	/* Its parts near the 172S's basic empty mass (about 767 kg) plus two
	 * people and half fuel, loaded to its maximum takeoff mass, 2550 lb
	 * (1157 kg), by payload at their centre of mass. */
	assert_near(a.load.mass_kg, 1157.0 - 978.0, 0.5);
	assert_int_equal(mass_properties(&a, &m), PHYS_OK);
	assert_near(m.mass_kg, 1157.0, 1e-9);
	mass_load_to(&a, 0.0);
	assert_int_equal(mass_properties(&a, &m), PHYS_OK);
	assert_near(m.mass_kg, 767.0 + 160.0 + 72.0, 25.0);
}

/* A part's own centroid: a point part's is where it is placed; a body's
 * and a surface's are where the physics spreads their mass, and they sum
 * back to the airplane's centre of mass. */
static void test_part_centroids(void **state)
{
	struct design *d = load_trainer();
	struct airplane_def a;
	struct mass_props m;
	double c[3], sum = 0.0, mass = 0.0;

	(void)state;
	assert_true(design_part_centroid(d, design_find_part(d, "pilot"), c));
	assert_near(c[0], 2.05, 0.0);
	assert_near(c[1], -0.3, 0.0);
	assert_true(design_part_centroid(d, design_find_part(d, "fuselage"), c));
	assert_true(c[0] > 2.5 && c[0] < 4.5);    /* an 8 m body, nose at 0 */
	assert_true(design_part_centroid(d, design_find_part(d, "wing"), c));
	assert_true(c[0] > 1.8 && c[0] < 1.8 + 1.63);
	assert_near(c[1], 0.0, 1e-9);             /* symmetric */
	assert_false(design_part_centroid(d, 99, c));
	for (int i = 0; i < d->n_parts; i++) {
		double pm = d->parts[i].mass_kg + (d->parts[i].type == PART_TANK ?
		    d->parts[i].fuel_kg : 0.0);
		assert_true(design_part_centroid(d, i, c));
		sum += pm * c[0];
		mass += pm;
	}
	assert_true(design_to_airplane(d, &a, NULL, err, sizeof err));
	assert_int_equal(mass_properties(&a, &m), PHYS_OK);
	assert_near(sum / mass, m.cg_m[0], 1e-9);
}

static void test_asymmetric_wing_stays_asymmetric(void **state)
{
	struct design d = *load_trainer();
	struct design back;
	struct airplane_def a;
	struct design_part *wing = &d.parts[design_find_part(&d, "wing")];
	char *text;

	(void)state;
	wing->asymmetric = true;
	wing->panels[SIDE_RIGHT][1].span_m += 0.5;
	assert_true(design_to_airplane(&d, &a, NULL, err, sizeof err));
	assert_near(a.surfaces[0].panels[SIDE_RIGHT][1].span_m, 3.5, 1e-12);
	assert_near(a.surfaces[0].panels[SIDE_LEFT][1].span_m, 3.0, 1e-12);
	text = design_to_text(&d);
	assert_non_null(strstr(text, "\"left_panels\""));
	assert_null(strstr(text, "\"panels\": [{\n\t\t\t\t\t\"naca\": \"2412\""));
	assert_true(design_parse("mem", text, strlen(text), &back, err,
	    sizeof err));
	assert_near(back.parts[1].panels[SIDE_RIGHT][1].span_m, 3.5, 0.0);
	assert_true(back.parts[1].asymmetric);
	free(text);
}

static void test_conversion_needs_a_wing(void **state)
{
	struct design d = *load_trainer();
	struct airplane_def a;
	int w = design_find_part(&d, "wing");

	(void)state;
	memmove(&d.parts[w], &d.parts[w + 1],
	    (size_t)(d.n_parts - w - 1) * sizeof d.parts[0]);
	d.n_parts--;
	assert_true(design_check(&d, err, sizeof err));  /* work in progress */
	assert_false(design_to_airplane(&d, &a, NULL, err, sizeof err));
	assert_non_null(strstr(err, "no main wing"));
}

/* --- Round trips and saving ------------------------------------------------ */

static void test_round_trip_is_exact(void **state)
{
	static const char *names[] = { "trainer.json" };

	(void)state;
	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
		struct design a, b;
		char *t1, *t2;
		assert_true(design_load(starter(names[i]), &a, err, sizeof err));
		t1 = design_to_text(&a);
		assert_true(design_parse("mem", t1, strlen(t1), &b, err,
		    sizeof err));
		t2 = design_to_text(&b);
		assert_string_equal(t1, t2);
		assert_memory_equal(&a, &b, sizeof a);
		free(t1);
		free(t2);
	}
}

static void test_unrounded_numbers_survive(void **state)
{
	struct design d = *load_trainer(), back;

	(void)state;
	d.parts[0].x_m = 0.1 + 0.2;           /* 0.30000000000000004 */
	d.parts[0].mass_kg = 1.0 / 3.0;
	assert_true(design_save(path_of("odd.json"), &d, 0, err, sizeof err));
	assert_true(design_load(path_of("odd.json"), &back, err, sizeof err));
	assert_true(back.parts[0].x_m == 0.1 + 0.2);
	assert_true(back.parts[0].mass_kg == 1.0 / 3.0);
}

static void test_save_replaces_and_keeps_the_mode(void **state)
{
	struct design d = *load_trainer(), back;
	const char *p = path_of("mine.json");
	struct stat st;

	(void)state;
	write_file(p, "old", 3);
	assert_int_equal(chmod(p, 0640), 0);
	assert_true(design_save(p, &d, 0, err, sizeof err));
	assert_true(design_load(p, &back, err, sizeof err));
	assert_string_equal(back.name, "Trainer");
	assert_int_equal(stat(p, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0640);
}

static void test_failed_save_leaves_the_old_file(void **state)
{
	struct design d = *load_trainer();
	char dir[1024], p[1100], *text;
	size_t len;

	(void)state;
	/* A directory that cannot take the temporary file. */
	snprintf(dir, sizeof dir, "%s", path_of("locked"));
	assert_int_equal(mkdir(dir, 0755), 0);
	snprintf(p, sizeof p, "%s/a.json", dir);
	write_file(p, "old text", 8);
	assert_int_equal(chmod(dir, 0555), 0);
	if (access(dir, W_OK) != 0) {     /* root writes anyway */
		assert_false(design_save(p, &d, 0, err, sizeof err));
		assert_non_null(strstr(err, p));
		text = fileio_read(p, FILEIO_TYPED,
	    FILEIO_MAX_BYTES, &len, err, sizeof err);
		assert_string_equal(text, "old text");
		free(text);
	}
	assert_int_equal(chmod(dir, 0755), 0);
	/* The rename fails (a directory is in the way): the temporary file is
	 * gone and what was there is untouched, even for root. */
	{
		char sub[1200];
		snprintf(sub, sizeof sub, "%s/in-the-way", dir);
		assert_int_equal(mkdir(sub, 0755), 0);
		snprintf(sub, sizeof sub, "%s/in-the-way/keep", dir);
		write_file(sub, "x", 1);
		snprintf(sub, sizeof sub, "%s/in-the-way", dir);
		assert_false(design_save(sub, &d, 0, err, sizeof err));
		assert_non_null(strstr(err, "in-the-way: is a folder, not a file to "
		    "save to"));
		snprintf(sub, sizeof sub, "ls '%s' | grep -c tmp- >/dev/null", dir);
		assert_int_not_equal(system(sub), 0);
	}
	/* An invalid design is not written at all. */
	d.parts[0].mass_kg = -1.0;
	assert_false(design_save(p, &d, 0, err, sizeof err));
	assert_non_null(strstr(err, "parts[0].mass_kg"));
	text = fileio_read(p, FILEIO_TYPED,
	    FILEIO_MAX_BYTES, &len, err, sizeof err);
	assert_string_equal(text, "old text");
	free(text);
}

/* Killed at a random moment while saving, over and over: the file on disk
 * always loads, and is the old design or the new one, never a mix. The
 * child saves the two in turn and says each save done down a pipe; the
 * kill comes after a random number of them and a random delay, so it
 * lands while one replaces the other, both ways, however busy the
 * machine is. */
static void test_kill_during_save_leaves_old_or_new(void **state)
{
	struct design old = *load_trainer(), new_design = old, back;
	const char *p = path_of("killed.json");
	int olds = 0, news = 0;

	(void)state;
	snprintf(new_design.name, sizeof new_design.name, "New");
	new_design.parts[0].mass_kg = 141.0;
	srand(7);
	for (int trial = 0; trial < 200; trial++) {
		int done[2], saves = rand() % 4;
		pid_t pid;
		char byte;
		assert_true(design_save(p, &old, 0, err, sizeof err));
		assert_int_equal(pipe(done), 0);
		pid = fork();
		assert_true(pid >= 0);
		if (pid == 0) {
			close(done[0]);
			for (int k = 0; ; k++) {
				design_save(p, k % 2 ? &new_design : &old, 0, err,
				    sizeof err);
				if (write(done[1], "s", 1) != 1)
					_exit(1);
			}
		}
		close(done[1]);
		for (int k = 0; k < saves; k++)
			assert_int_equal(read(done[0], &byte, 1), 1);
		usleep((useconds_t)(rand() % 5000));   /* fsync takes ms */
		kill(pid, SIGKILL);
		waitpid(pid, NULL, 0);
		close(done[0]);
		if (!design_load(p, &back, err, sizeof err))
			fail_msg("trial %d: %s", trial, err);
		if (strcmp(back.name, "New") == 0) {
			assert_near(back.parts[0].mass_kg, 141.0, 0.0);
			news++;
		} else {
			assert_string_equal(back.name, "Trainer");
			assert_near(back.parts[0].mass_kg, 140.0, 0.0);
			olds++;
		}
	}
	{
		/* The temporary file is unnamed (O_TMPFILE) until the instant
		 * before its rename: only a kill in that instant leaves one (the
		 * next save an hour later sweeps it). Before, 113 of 200 did. */
		char cmd[600];
		FILE *ls;
		int left = -1;
		snprintf(cmd, sizeof cmd, "ls -a '%s' | grep -c 'killed.json.tmp-'",
		    test_dir);
		ls = popen(cmd, "r");
		assert_non_null(ls);
		assert_int_equal(fscanf(ls, "%d", &left), 1);
		pclose(ls);
		print_message("200 kills: %d left the old design, %d the new, %d a "
		    "temporary file\n", olds, news, left);
		assert_true(left <= 20);
	}
	assert_true(olds > 0 && news > 0);   /* the kills did land both ways */
}

/* --- Bad files ------------------------------------------------------------- */

/* The trainer's text with one substitution (the first occurrence of from,
 * which must be there). */
static char *trainer_with(const char *from, const char *to)
{
	size_t len;
	char *t = fileio_read(starter("trainer.json"), FILEIO_TYPED,
	    FILEIO_MAX_BYTES, &len, err, sizeof err);
	char *at, *out;

	assert_non_null(t);
	at = strstr(t, from);
	if (at == NULL)
		fail_msg("'%s' is not in trainer.json", from);
	out = malloc(len + strlen(to) + 1);
	sprintf(out, "%.*s%s%s", (int)(at - t), t, to, at + strlen(from));
	free(t);
	return out;
}

static void expect_error(const char *text, size_t len, const char *want)
{
	struct design d;

	memset(&d, 0x5a, sizeof d);
	if (design_parse("bad.json", text, len, &d, err, sizeof err))
		fail_msg("loaded, but should fail with '%s'", want);
	if (strncmp(err, "bad.json: ", 10) != 0 || strstr(err, want) == NULL)
		fail_msg("message '%s' lacks '%s'", err, want);
	/* Nothing changed. */
	for (size_t i = 0; i < sizeof d; i++)
		if (((unsigned char *)&d)[i] != 0x5a)
			fail_msg("the design was changed by a failed load");
}

static void expect_text(const char *text, const char *want)
{
	expect_error(text, strlen(text), want);
}

static void expect_substituted(const char *from, const char *to,
    const char *want)
{
	char *t = trainer_with(from, to);

	expect_error(t, strlen(t), want);
	free(t);
}

static void test_bad_fields_name_the_path_and_the_range(void **state)
{
	(void)state;
	expect_substituted("\"span_m\": 2.5", "\"span_m\": -3",
	    "parts[1].panels[0].span_m: must be from 0.05 to 40 m, got -3");
	expect_substituted("\"span_m\": 3,", "\"span_m\": \"3\",",
	    "parts[1].panels[1].span_m: must be a number from 0.05 to 40 m, "
	    "got a string");
	expect_substituted("\"mass_kg\": 140", "\"mass_kg\": 1e999",
	    "parts[0].mass_kg: must be a finite number");
	expect_substituted("\"span_m\": 2.5,", "",
	    "parts[1].panels[0].span_m: missing");
	expect_substituted("\"type\": \"htail\"", "\"type\": \"elevator\"",
	    "parts[2].type: 'elevator' is not one of 'fuselage', 'wing'");
	expect_substituted("\"id\": \"fin\"", "\"id\": \"htail\"",
	    "parts[3].id: 'htail' is already the id of parts[2]");
	expect_substituted("\"name\": \"Pilot\"", "\"name\": \"Pilot "
	    "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\"",
	    "parts[7].name: longer than 64 characters");
	expect_substituted("\"sweep_deg\": 0,", "\"swep_deg\": 0,",
	    "parts[1].panels[0].swep_deg: unknown field; did you mean "
	    "'sweep_deg'?");
	expect_substituted("\"fuel_kg\": 36", "\"fuel_kg\": 80",
	    "parts[9].fuel_kg: must be at most the capacity, 72 kg, got 80");
	expect_substituted("\"tail_length_m\": 4.2", "\"tail_length_m\": 7.2",
	    "parts[0]: nose (1.2 m) and tail (7.2 m) are longer");
	expect_substituted("\"naca\": \"2412\"", "\"naca\": \"9999\"",
	    "parts[1].panels[0].naca: '9999' is not a NACA");
	expect_substituted("\"naca\": \"2412\"", "\"naca\": 2412",
	    "parts[1].panels[0].naca: must be a text in quotes, got a number");
	expect_substituted("\"type\": \"htail\"", "\"type\": \"wing\"",
	    "has 2 main wings");
	expect_substituted("\"kind\": \"piston\"", "\"kind\": \"steam\"",
	    "parts[4].kind: 'steam' is not one of 'piston'");
	expect_substituted("\"fixed_pitch\": true", "\"fixed_pitch\": 1",
	    "parts[4].fixed_pitch: must be true or false, got a number");
	expect_substituted("\"flap\": \"slotted\"", "\"flap\": \"krueger\"",
	    "parts[1].panels[0].flap: 'krueger' is not one of");
	expect_substituted("\"name\": \"Swept fin\"", "\"name\": \"Swept\\nfin\"",
	    "parts[3].name: holds U+000A, a line break, at character 6");
	expect_substituted("\"panels\": [{\n\t\t\t\t\t\"naca\": \"2412\"",
	    "\"left_panels\": [{\n\t\t\t\t\t\"naca\": \"2412\"",
	    "parts[1].right_panels: missing");
	/* Stated inertias: each present, and each one a body could have. */
	expect_substituted("\"parts\": [", "\"inertia\": { \"ixx_kgm2\": 1000, "
	    "\"iyy_kgm2\": 1500 }, \"parts\": [",
	    "inertia.izz_kgm2: missing (kg m2, about the centre of mass)");
	expect_substituted("\"parts\": [", "\"inertia\": { \"ixx_kgm2\": 100, "
	    "\"iyy_kgm2\": 100, \"izz_kgm2\": 300 }, \"parts\": [",
	    "inertia.izz_kgm2: 300 is more than the other two together (200)");
	expect_substituted("\"parts\": [", "\"inertia\": { \"ixx_kgm2\": 1000, "
	    "\"iyy_kgm2\": 1500, \"izz_kgm2\": 2000, \"ixz_kgm2\": 1500 }, "
	    "\"parts\": [", "inertia.ixz_kgm2: must be smaller in size than the "
	    "root of ixx_kgm2 times izz_kgm2");
	expect_substituted("\"parts\": [", "\"inertia\": { \"ixx_kgm2\": 1000, "
	    "\"iyy_kgm2\": 1500, \"izz_kgm2\": 2000, \"ixz_kg\": 1 }, "
	    "\"parts\": [", "inertia.ixz_kg: unknown field; did you mean "
	    "'ixz_kgm2'?");
	expect_substituted("\"parts\": [", "\"inertia\": 1000, \"parts\": [",
	    "inertia: must be an object {...}");
}

/* Inertias a design states replace the parts' estimate in the physics,
 * the centre of mass still the parts', and survive a save. */
static void test_stated_inertia_flies(void **state)
{
	struct design d = *load_trainer(), back;
	struct airplane_def a;
	struct mass_props est, m;

	(void)state;
	assert_true(design_to_airplane(&d, &a, NULL, err, sizeof err));
	assert_int_equal(mass_properties(&a, &est), PHYS_OK);
	d.inertia = (struct design_inertia){ true, 1285.0, 1825.0, 2667.0,
		-12.5 };
	assert_true(design_to_airplane(&d, &a, NULL, err, sizeof err));
	assert_int_equal(mass_properties(&a, &m), PHYS_OK);
	assert_true(m.ixx_kgm2 == 1285.0 && m.iyy_kgm2 == 1825.0 &&
	    m.izz_kgm2 == 2667.0 && m.ixz_kgm2 == -12.5);
	assert_memory_equal(m.cg_m, est.cg_m, sizeof m.cg_m);
	assert_true(m.mass_kg == est.mass_kg);
	assert_true(design_save(path_of("inertia.json"), &d, 0, err, sizeof err));
	assert_true(design_load(path_of("inertia.json"), &back, err, sizeof err));
	assert_memory_equal(&back.inertia, &d.inertia, sizeof d.inertia);
}

/* How a design is flown for its figures (format 5, its surface 6): read,
 * kept through a save, refused with the field and the reason when
 * wrong. */
static void test_operations_are_read_and_kept(void **state)
{
	struct design d, back;
	char *text;

	(void)state;
	assert_true(design_load(starter("bizjet.json"), &d, err, sizeof err));
	assert_true(d.operations.stated[DESIGN_OP_CRUISE_ALTITUDE]);
	assert_near(d.operations.value[DESIGN_OP_CRUISE_ALTITUDE], 10668.0, 0.0);
	assert_near(d.operations.value[DESIGN_OP_TAKEOFF_FLAPS], 15.0, 0.0);
	assert_near(d.operations.value[DESIGN_OP_LANDING_FLAPS], 30.0, 0.0);
	assert_true(d.operations.stated[DESIGN_OP_SURFACE]);
	assert_near(d.operations.value[DESIGN_OP_SURFACE], DESIGN_SURFACE_ROUGH,
	    0.0);
	text = design_to_text(&d);
	assert_non_null(strstr(text, "\"surface\":\t\"rough\""));
	assert_non_null(text);
	assert_true(design_parse("back", text, strlen(text), &back, err,
	    sizeof err));
	free(text);
	assert_memory_equal(&back.operations, &d.operations,
	    sizeof d.operations);
	/* Any kind's travel is read; past the wing's own kind's, the
	 * design is refused with the key. */
	expect_substituted("\"landing_flaps_deg\": 30",
	    "\"landing_flaps_deg\": 70", "operations.landing_flaps_deg: must "
	    "be from 0 to 60 deg (the landing flaps), got 70");
	expect_substituted("\"landing_flaps_deg\": 30",
	    "\"landing_flaps_deg\": 50", "operations.landing_flaps_deg: 50 deg "
	    "is past the travel of the wing's single-slotted flaps, 40 deg");
	expect_substituted("\"landing_flaps_deg\": 30",
	    "\"landing_flaps_deg\": \"30\"", "operations.landing_flaps_deg: "
	    "must be a number");
	expect_substituted("\"landing_flaps_deg\": 30",
	    "\"landing_flap_deg\": 30", "operations.landing_flap_deg: unknown");
	expect_substituted("\"vfe_m_s\": 43.7", "\"vfe_m_s\": 400",
	    "operations.vfe_m_s: must be from 10 to 300 m/s (the flaps' limit "
	    "speed (VFE)), got 400");
	expect_substituted("\"surface\": \"rough\"", "\"surface\": \"wet\"",
	    "operations.surface: must be \"clean\" or \"rough\", got a string");
	expect_substituted("\"surface\": \"rough\"", "\"surface\": 1",
	    "operations.surface: must be \"clean\" or \"rough\", got a number");
	expect_substituted("\"max_takeoff_mass_kg\": 1157",
	    "\"max_takeoff_mass_kg\": 0", "operations.max_takeoff_mass_kg: must "
	    "be from 0.1 to 600000 kg (the maximum takeoff mass), got 0");
	expect_substituted("\"operations\": {\n\t\t\"max_takeoff_mass_kg\": "
	    "1157,\n\t\t\"landing_flaps_deg\": 30,\n\t\t\"vfe_m_s\": 43.7,\n"
	    "\t\t\"surface\": \"rough\"\n\t}", "\"operations\": [30]",
	    "operations: must be an object");
}

static void test_bad_files_say_what_is_wrong(void **state)
{
	char *t, *big;
	size_t len;

	(void)state;
	expect_error("", 0, "line 1, column 1: unexpected end of file");
	expect_error("{\"format\": [1, 2", 16, "unexpected end of file");
	expect_error("{\"format\": \"rbt-design\", \"vers", 29,
	    "unexpected end of file");
	expect_error("name = trainer\n", 15, "line 1, column 1: not valid JSON");
	expect_error("[1, 2]", 6, "must be a JSON object {...}, got a list");
	expect_error("{\"format\": \"rbt-clmax\"}", 23, "format: must be "
	    "\"rbt-design\"");
	expect_text("{\"format\": \"rbt-design\", \"version\": 9}",
	    "version: 9 is newer than this rbt reads (up to 8)");
	/* A version that is no version: 1e999 read as infinity said "inf is
	 * newer". */
	expect_text("{\"format\": \"rbt-design\", \"version\": 1e999}",
	    "version: must be a whole number from 1 to 1000000, got a number "
	    "too large to read");
	expect_text("{\"format\": \"rbt-design\", \"version\": -1e999}",
	    "version: must be a whole number from 1 to 1000000, got a number "
	    "too large to read");
	expect_text("{\"format\": \"rbt-design\", \"version\": 1e20}",
	    "version: must be a whole number from 1 to 1000000, got 1e+20");
	expect_text("{\"format\": \"rbt-design\", \"version\": 1.5}",
	    "version: must be a whole number from 1 to 1000000, got 1.5");
	expect_text("{\"format\": \"rbt-design\", \"version\": 0}",
	    "version: must be a whole number from 1 to 1000000, got 0");
	expect_text("{\"format\": \"rbt-design\", \"version\": \"1\"}",
	    "version: must be a whole number from 1 to 1000000, got a string");
	expect_text("{\"format\": \"rbt-design\"}", "version: missing (a whole "
	    "number; this rbt reads up to 8)");
	expect_text("{\"format\": \"rbt-design\", \"version\": 999999}",
	    "version: 999999 is newer than this rbt reads (up to 8)");
	expect_text("{\"format\": \"rbt-design\", \"version\": 1}",
	    "name: missing");
	expect_text("{\"format\": \"rbt-design\", \"version\": 1, \"name\": "
	    "\"x\"}", "parts: missing");
	expect_error("{\"name\": \"caf\xe9\"}", 16, "line 1, column 14: not "
	    "UTF-8");
	expect_error("{\"a\": \"\xed\xa0\x80\"}", 11, "not UTF-8");   /* surrogate */
	expect_error("{\"a\": \"\xc0\xaf\"}", 10, "not UTF-8");       /* overlong */
	expect_error("{\"a\": 1\0}", 9, "holds a NUL byte");
	expect_error("[[[[[[[[[[]]]]]]]]]]", 20, "nested deeper than the "
	    "format's 6 levels");
	/* Brackets inside strings are not nesting. */
	expect_text("{\"name\": \"[[[[[[[[[[[[\"}", "format:");
	/* Truncated anywhere: an error, never a crash or a half design. */
	t = fileio_read(starter("trainer.json"), FILEIO_TYPED,
	    FILEIO_MAX_BYTES, &len, err, sizeof err);
	for (size_t cut = 0; cut < len - 2; cut += 7)
		expect_error(t, cut, "bad.json: ");
	free(t);
	/* Over 1 MiB: refused unread. */
	big = malloc(DESIGN_FILE_MAX_BYTES + 2);
	memset(big, ' ', DESIGN_FILE_MAX_BYTES + 1);
	big[0] = '{';
	big[DESIGN_FILE_MAX_BYTES] = '}';
	expect_error(big, DESIGN_FILE_MAX_BYTES + 1, "larger than 1048576 bytes");
	write_file(path_of("big.json"), big, DESIGN_FILE_MAX_BYTES + 1);
	{
		struct design d;
		assert_false(design_load(path_of("big.json"), &d, err, sizeof err));
		assert_non_null(strstr(err, "larger than 1048576 bytes"));
	}
	free(big);
}

/* Inputs that once crashed a fuzzer (tests/fuzz/regress/design/): each
 * loads or is refused with a message, and nothing else. */
static void test_fuzz_regressions(void **state)
{
	DIR *dir = opendir("tests/fuzz/regress/design");
	struct dirent *e;
	int n = 0;

	(void)state;
	assert_non_null(dir);
	while ((e = readdir(dir)) != NULL) {
		char p[1024];
		struct design d;
		if (e->d_name[0] == '.')
			continue;
		snprintf(p, sizeof p, "tests/fuzz/regress/design/%s", e->d_name);
		if (!design_load(p, &d, err, sizeof err))
			assert_non_null(strstr(err, p));
		n++;
	}
	closedir(dir);
	print_message("%d fuzz regression inputs\n", n);
}

/* The player's files: $XDG_DATA_HOME/rbt, else ~/.local/share/rbt. */
static void test_player_folder(void **state)
{
	char p[1024], want[1024], *home = getenv("HOME"), *xdg, *xdg_state;
	struct stat st;

	(void)state;
	home = home != NULL ? strdup(home) : NULL;
	xdg = getenv("XDG_DATA_HOME") ? strdup(getenv("XDG_DATA_HOME")) : NULL;
	setenv("XDG_DATA_HOME", test_dir, 1);
	assert_true(userdir_make("designs", p, sizeof p, err, sizeof err));
	snprintf(want, sizeof want, "%s/rbt/designs", test_dir);
	assert_string_equal(p, want);
	assert_int_equal(stat(p, &st), 0);
	assert_true(S_ISDIR(st.st_mode));
	assert_int_equal(st.st_mode & 0777, 0700);
	/* A relative XDG_DATA_HOME is ignored, as the specification says. */
	setenv("XDG_DATA_HOME", "relative/dir", 1);
	setenv("HOME", "/home/student", 1);
	assert_true(userdir_path("", p, sizeof p));
	assert_string_equal(p, "/home/student/.local/share/rbt");
	unsetenv("XDG_DATA_HOME");
	unsetenv("HOME");
	assert_false(userdir_path("designs", p, sizeof p));
	assert_false(userdir_make("designs", p, sizeof p, err, sizeof err));
	assert_non_null(strstr(err, "set HOME or XDG_DATA_HOME"));
	/* A relative or empty HOME is no home: the player's files would go
	 * wherever the game was started ("rel/.local/share/rbt"). */
	setenv("HOME", "rel", 1);
	assert_null(userdir_home());
	assert_false(userdir_path("designs", p, sizeof p));
	xdg_state = getenv("XDG_STATE_HOME") ?
	    strdup(getenv("XDG_STATE_HOME")) : NULL;
	unsetenv("XDG_STATE_HOME");
	assert_false(userdir_state_path("recovery", p, sizeof p));
	if (xdg_state != NULL)
		setenv("XDG_STATE_HOME", xdg_state, 1);
	free(xdg_state);
	assert_false(userdir_make("designs", p, sizeof p, err, sizeof err));
	assert_string_equal(err, "no folder for your files: HOME ('rel') is not "
	    "an absolute path; set HOME or XDG_DATA_HOME");
	setenv("HOME", "", 1);
	assert_false(userdir_path("designs", p, sizeof p));
	assert_false(userdir_make("designs", p, sizeof p, err, sizeof err));
	assert_string_equal(err, "no folder for your files: set HOME or "
	    "XDG_DATA_HOME");
	setenv("HOME", "/home/student", 1);
	assert_string_equal(userdir_home(), "/home/student");
	if (home != NULL)
		setenv("HOME", home, 1);
	if (xdg != NULL)
		setenv("XDG_DATA_HOME", xdg, 1);
	free(home);
	free(xdg);
}

static void test_missing_file_says_so(void **state)
{
	struct design d;

	(void)state;
	assert_false(design_load(path_of("none.json"), &d, err, sizeof err));
	assert_non_null(strstr(err, "none.json: No such file"));
}

/* A version-3 jet (tests/data/bizjet-v3.json, the bizjet as rbt wrote it
 * before Mattingly's lapse) burnt its tsfc_kg_kn_h, 71.4, at every speed:
 * read now, it takes the default bypass and throttle ratios and the
 * static figure that burns those 71.4 at the old catalog's cruise, Mach
 * 0.6 at 35 000 ft; its lapse_exponent is read and dropped; and it is
 * written back as version 4 with the new keys. */
static void test_version_3_jet_burns_as_it_did(void **state)
{
	static struct design d, back;
	char *text;
	struct engine_def e;
	struct atmo_state at;
	struct prop_air air;
	double r;
	int i;

	(void)state;
	assert_true(design_load("tests/data/bizjet-v3.json", &d, err,
	    sizeof err));
	i = design_find_part(&d, "engine-left");
	assert_true(i >= 0);
	assert_rel(d.parts[i].bypass_ratio, 3.3, 1e-12);
	assert_rel(d.parts[i].throttle_ratio, 1.0, 1e-12);
	e = design_engine_of(&d.parts[i]);
	assert_int_equal(atmo_at(10668.0, 0.0, &at), PHYS_OK);
	air = prop_air_of(&at);
	assert_int_equal(prop_thrust_sfc_ratio(&e.prop, &air, 0.6 *
	    at.speed_of_sound_mps, &r), PHYS_OK);
	assert_rel(d.parts[i].tsfc_kg_kn_h * r, 71.4, 1e-9);
	assert_true(d.parts[i].tsfc_kg_kn_h < 71.4);
	text = design_to_text(&d);
	assert_non_null(text);
	assert_non_null(strstr(text, "\"version\":\t8"));
	assert_non_null(strstr(text, "\"bypass_ratio\""));
	assert_null(strstr(text, "lapse_exponent"));
	assert_true(design_parse("back", text, strlen(text), &back, err,
	    sizeof err));
	free(text);
	assert_rel(back.parts[i].tsfc_kg_kn_h, d.parts[i].tsfc_kg_kn_h, 1e-9);
	assert_rel(back.parts[i].bypass_ratio, 3.3, 1e-12);
}

/* A version-3 fixed-pitch propeller (tests/data/trainer-v3.json, the
 * trainer as rbt wrote it before the blades) had a design speed of 60 m/s
 * and no pitch or rpm; its torque was its power over the rpm of tips at
 * 250 m/s. Read now, that rpm is its rated one, 60 x 250 / (pi 1.93) =
 * 2474, and its pitch the one that absorbs its 134 kW there at 60 m/s at
 * sea level; its old keys are kept for a change of pitch, and not
 * written. A design speed of 20 m/s (a climb propeller) gives a finer
 * pitch. A version-4 file with a key of the other pitch is refused as
 * such. */
static void test_version_3_fixed_pitch_propeller(void **state)
{
	static struct design d, d20;
	struct engine_def e;
	struct atmo_state at;
	struct prop_air air;
	struct prop_output o;
	char *text;
	int i;

	(void)state;
	assert_true(design_load("tests/data/trainer-v3.json", &d, err,
	    sizeof err));
	i = design_find_part(&d, "engine");
	assert_true(i >= 0 && d.parts[i].fixed_pitch);
	assert_rel(d.parts[i].rated_rpm, 60.0 * 250.0 / (M_PI * 1.93), 1e-9);
	assert_rel(d.parts[i].prop_design_speed_m_s, 60.0, 1e-12);
	e = design_engine_of(&d.parts[i]);
	assert_int_equal(atmo_at(0.0, 0.0, &at), PHYS_OK);
	air = prop_air_of(&at);
	assert_int_equal(prop_engine_output(&e.prop, 1.0, &air, 60.0, &o),
	    PHYS_OK);
	assert_rel(o.rpm, d.parts[i].rated_rpm, 1e-6);
	assert_rel(o.shaft_power_w, 134e3, 1e-6);
	text = design_to_text(&d);
	assert_non_null(text);
	assert_null(strstr(text, "prop_design_speed_m_s"));
	assert_non_null(strstr(text, "prop_pitch_ratio"));
	free(text);
	/* The same at 20 m/s. */
	{
		size_t len;
		char *src = fileio_read("tests/data/trainer-v3.json", FILEIO_TYPED,
		    FILEIO_MAX_BYTES, &len, err, sizeof err);
		char *at20;
		assert_non_null(src);
		at20 = strstr(src, "\"prop_design_speed_m_s\": 60");
		assert_non_null(at20);
		memcpy(at20 + strlen("\"prop_design_speed_m_s\": "), "20", 2);
		assert_true(design_parse("v3", src, len, &d20, err, sizeof err));
		free(src);
	}
	assert_true(d20.parts[i].prop_pitch_ratio <
	    d.parts[i].prop_pitch_ratio - 0.1);
	/* Version 4: a constant-speed key on a fixed-pitch propeller. */
	expect_substituted("\"prop_pitch_ratio\": 0.79", "\"prop_efficiency\": 0.8",
	    "parts[4].prop_efficiency: a constant-speed propeller's, and this "
	    "one is fixed-pitch");
}

struct diffs {
	int n;
	struct design_diff d[16];
	char part[16][DESIGN_ID_SIZE], key[16][40];
};

static void collect(void *user, const struct design_diff *diff)
{
	struct diffs *all = user;

	if (all->n < 16) {
		all->d[all->n] = *diff;
		snprintf(all->part[all->n], DESIGN_ID_SIZE, "%s", diff->part);
		snprintf(all->key[all->n], 40, "%s", diff->key);
		all->n++;
	}
}

/* What differs, value by value: one left panel of an asymmetric wing is
 * one entry on its side; a part only one has is named once; the same
 * design has nothing. */
static void test_diff_names_each_value(void **state)
{
	static struct design a, b;
	struct diffs all = { 0 };
	char why[512], path[512];
	int w;

	(void)state;
	snprintf(path, sizeof path, "%s/designs/trainer.json", test_data_dir());
	assert_true(design_load(path, &a, why, sizeof why));
	b = a;
	assert_int_equal(design_diff(&a, &b, collect, &all), 0);
	w = design_find_part(&b, "wing");
	b.parts[w].asymmetric = true;
	b.parts[w].panels[SIDE_LEFT][1].twist_deg -= 1.0;
	assert_int_equal(design_diff(&a, &b, collect, &all), 2);
	assert_string_equal(all.key[0], "asymmetric");
	assert_string_equal(all.key[1], "twist_deg");
	assert_int_equal(all.d[1].side, SIDE_LEFT);
	assert_int_equal(all.d[1].panel, 2);
	assert_true(all.d[1].b - all.d[1].a == -1.0);
	all.n = 0;
	b = a;
	b.n_parts--;         /* the last part gone */
	assert_int_equal(design_diff(&a, &b, collect, &all), 1);
	assert_int_equal(all.d[0].what, DIFF_PART_ONLY_A);
	assert_string_equal(all.part[0], a.parts[a.n_parts - 1].id);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_parameter_is_sane),
		cmocka_unit_test(test_default_parts_pass_the_checks),
		cmocka_unit_test(test_trainer_becomes_the_airplane_it_describes),
		cmocka_unit_test(test_part_centroids),
		cmocka_unit_test(test_asymmetric_wing_stays_asymmetric),
		cmocka_unit_test(test_conversion_needs_a_wing),
		cmocka_unit_test(test_round_trip_is_exact),
		cmocka_unit_test(test_unrounded_numbers_survive),
		cmocka_unit_test(test_save_replaces_and_keeps_the_mode),
		cmocka_unit_test(test_failed_save_leaves_the_old_file),
		cmocka_unit_test(test_kill_during_save_leaves_old_or_new),
		cmocka_unit_test(test_bad_fields_name_the_path_and_the_range),
		cmocka_unit_test(test_stated_inertia_flies),
		cmocka_unit_test(test_operations_are_read_and_kept),
		cmocka_unit_test(test_bad_files_say_what_is_wrong),
		cmocka_unit_test(test_fuzz_regressions),
		cmocka_unit_test(test_player_folder),
		cmocka_unit_test(test_missing_file_says_so),
		cmocka_unit_test(test_version_3_jet_burns_as_it_did),
		cmocka_unit_test(test_version_3_fixed_pitch_propeller),
		cmocka_unit_test(test_diff_names_each_value),
	};
	return cmocka_run_group_tests_name("design", tests, test_make_dir,
	    test_remove_dir);
}
