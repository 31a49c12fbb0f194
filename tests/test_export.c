/*
 * `export avl`: the files are read back as AVL reads them (avl_doc.txt:
 * keywords, then their data lines; '#' and '!' comments) by a reader of
 * this test's own, and their geometry is held to the design's: each
 * surface's area, the wing's span and root chord, the places, the
 * sections, the controls; the mass file's masses, centre of mass and
 * inertias to rbt's totals. AVL itself is not in Debian: where it is
 * installed (`avl` on the PATH), it also loads the files.
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../src/game/command.h"
#include "../src/model/design.h"
#include "../src/model/design_file.h"
#include "../src/physics/mass.h"
#include "test_util.h"
#include "test_session.h"

#define SURF_MAX 24
#define SECT_MAX 8

struct avl_section {
	double le[3], chord, ainc;
	char naca[8], afile[256];
	int n_controls;
	char control[3][16];
	double hinge[3];
};

struct avl_surface {
	char name[128];
	int component;
	bool duplicated;
	double ydup, angle, translate[3];
	int n;
	struct avl_section sec[SECT_MAX];
};

struct avl_file {
	char title[128];
	double sref, cref, bref, ref[3], cdp;
	int n;
	struct avl_surface s[SURF_MAX];
};

/* The next line with data: not blank, not a comment; what follows a '!'
 * taken off. */
static bool data_line(FILE *f, char *buf, size_t size)
{
	while (fgets(buf, (int)size, f) != NULL) {
		char *bang = strchr(buf, '!'), *p = buf;
		if (bang != NULL)
			*bang = '\0';
		buf[strcspn(buf, "\n")] = '\0';
		while (*p == ' ' || *p == '\t')
			p++;
		if (*p != '\0' && *p != '#')
			return true;
	}
	return false;
}

static bool keyword(const char *line, const char *word)
{
	return strncmp(line, word, 4) == 0;
}

static void read_avl(const char *path, struct avl_file *out)
{
	FILE *f = fopen(path, "r");
	char line[512];
	struct avl_surface *s = NULL;
	struct avl_section *c = NULL;
	int mach_sym[2];
	double mach, zsym;

	assert_non_null(f);
	memset(out, 0, sizeof *out);
	assert_true(data_line(f, out->title, sizeof out->title));
	assert_true(data_line(f, line, sizeof line));
	assert_int_equal(sscanf(line, "%lf", &mach), 1);
	assert_true(data_line(f, line, sizeof line));
	assert_int_equal(sscanf(line, "%d %d %lf", &mach_sym[0], &mach_sym[1],
	    &zsym), 3);
	assert_int_equal(mach_sym[0], 0);   /* YDUPLICATE needs iYsym 0 */
	assert_true(data_line(f, line, sizeof line));
	assert_int_equal(sscanf(line, "%lf %lf %lf", &out->sref, &out->cref,
	    &out->bref), 3);
	assert_true(data_line(f, line, sizeof line));
	assert_int_equal(sscanf(line, "%lf %lf %lf", &out->ref[0], &out->ref[1],
	    &out->ref[2]), 3);
	assert_true(data_line(f, line, sizeof line));
	assert_int_equal(sscanf(line, "%lf", &out->cdp), 1);
	while (data_line(f, line, sizeof line)) {
		char data[512];
		if (keyword(line, "SURF")) {
			int nchord, nspan;
			double cs, ss;
			assert_true(out->n < SURF_MAX);
			s = &out->s[out->n++];
			c = NULL;
			assert_true(data_line(f, s->name, sizeof s->name));
			assert_true(data_line(f, data, sizeof data));
			assert_int_equal(sscanf(data, "%d %lf %d %lf", &nchord, &cs,
			    &nspan, &ss), 4);
			assert_true(nchord > 0 && nspan > 0);
			continue;
		}
		assert_non_null(s);
		assert_true(data_line(f, data, sizeof data));
		if (keyword(line, "COMP")) {
			s->component = atoi(data);
		} else if (keyword(line, "YDUP")) {
			s->duplicated = true;
			s->ydup = atof(data);
		} else if (keyword(line, "ANGL")) {
			s->angle = atof(data);
		} else if (keyword(line, "TRAN")) {
			assert_int_equal(sscanf(data, "%lf %lf %lf", &s->translate[0],
			    &s->translate[1], &s->translate[2]), 3);
		} else if (keyword(line, "SECT")) {
			assert_true(s->n < SECT_MAX);
			c = &s->sec[s->n++];
			assert_int_equal(sscanf(data, "%lf %lf %lf %lf %lf", &c->le[0],
			    &c->le[1], &c->le[2], &c->chord, &c->ainc), 5);
		} else if (keyword(line, "NACA")) {
			assert_non_null(c);
			snprintf(c->naca, sizeof c->naca, "%.7s", data);
		} else if (keyword(line, "AFIL")) {
			assert_non_null(c);
			snprintf(c->afile, sizeof c->afile, "%.255s", data);
		} else if (keyword(line, "CONT")) {
			assert_non_null(c);
			assert_true(c->n_controls < 3);
			assert_int_equal(sscanf(data, "%15s %*f %lf",
			    c->control[c->n_controls], &c->hinge[c->n_controls]), 2);
			c->n_controls++;
		} else {
			fail_msg("%s: a keyword AVL does not have: %s", path, line);
		}
	}
	fclose(f);
}

/* A surface's area in the planes of its panels, both sides when
 * duplicated: each pair of sections a trapezoid. */
static double surface_area(const struct avl_surface *s)
{
	double a = 0.0;

	for (int i = 1; i < s->n; i++) {
		double dy = s->sec[i].le[1] - s->sec[i - 1].le[1];
		double dz = s->sec[i].le[2] - s->sec[i - 1].le[2];
		a += sqrt(dy * dy + dz * dz) * 0.5 * (s->sec[i].chord +
		    s->sec[i - 1].chord);
	}
	return s->duplicated ? 2.0 * a : a;
}

static bool named(const struct avl_surface *s, const char *id)
{
	size_t n = strlen(id);

	return strncmp(s->name, id, n) == 0 && (s->name[n] == '\0' ||
	    s->name[n] == ' ');
}

static void export_design(const char *name, struct avl_file *out,
    char *base, size_t size)
{
	struct session *s = game();
	char line[512];

	snprintf(base, size, "%s/%s", test_dir, name);
	snprintf(line, sizeof line, "export avl %s --to %s", name, base);
	run(s, line, CMD_OK);
	expect_said(".avl");
	session_destroy(s);
	snprintf(line, sizeof line, "%s.avl", base);
	read_avl(line, out);
}

static void load(const char *name, struct design *d, struct airplane_def *a,
    struct design_map *map)
{
	char path[512], err[512];

	snprintf(path, sizeof path, "%s/designs/%s.json", test_data_dir(), name);
	assert_true(design_load(path, d, err, sizeof err));
	assert_true(design_to_airplane(d, a, map, err, sizeof err));
}

/* Every lifting part's area and place, the wing's span and chord, its
 * controls where rbt has them. */
static void test_avl_geometry_is_the_designs(void **state)
{
	static const char *const designs[] = { "trainer", "bizjet", "sailplane",
		"drone" };
	static struct design d;
	static struct avl_file f;
	struct airplane_def a;
	struct design_map map;
	char base[512];

	(void)state;
	for (size_t k = 0; k < 4; k++) {
		double half_span = 0.0;
		bool flap = false, aileron = false, elevator = false, rudder = false;
		export_design(designs[k], &f, base, sizeof base);
		load(designs[k], &d, &a, &map);
		for (int i = 0; i < d.n_parts; i++) {
			const struct design_part *p = &d.parts[i];
			double area = 0.0;
			if (!(PART_SURFACES & PART_BIT(p->type)))
				continue;
			for (int j = 0; j < f.n; j++) {
				if (!named(&f.s[j], p->id))
					continue;
				area += surface_area(&f.s[j]);
				assert_true(fabs(f.s[j].translate[0] - p->x_m) < 1e-4);
				assert_true(fabs(f.s[j].translate[2] - p->z_m) < 1e-4);
				assert_true(fabs(f.s[j].angle - p->rotation_deg) < 1e-3);
				for (int c = 0; c < f.s[j].n; c++) {
					const struct avl_section *sec = &f.s[j].sec[c];
					assert_true(sec->naca[0] != '\0' || sec->afile[0] != '\0');
					if (p->type == PART_WING)
						half_span = fmax(half_span, sec->le[1]);
					for (int n = 0; n < sec->n_controls; n++) {
						flap |= strcmp(sec->control[n], "flap") == 0;
						aileron |= strcmp(sec->control[n], "aileron") == 0;
						elevator |= strcmp(sec->control[n], "elevator") == 0;
						rudder |= strcmp(sec->control[n], "rudder") == 0;
					}
				}
			}
			if (fabs(area - design_part_planform_area(p)) > 1e-3 *
			    design_part_planform_area(p))
				fail_msg("%s: '%s' has %.4f m2 in AVL, %.4f in rbt",
				    designs[k], p->id, area, design_part_planform_area(p));
			if (p->type == PART_WING) {
				const struct avl_surface *root = NULL;
				for (int j = 0; j < f.n && root == NULL; j++)
					if (named(&f.s[j], p->id))
						root = &f.s[j];
				assert_non_null(root);
				assert_true(fabs(root->sec[0].chord -
				    p->panels[SIDE_RIGHT][0].root_chord_m) < 1e-4);
				assert_true(fabs(f.sref - area) < 1e-3 * area);
			}
		}
		/* The span: projected tip to tip, as rbt's reference span. */
		assert_true(fabs(2.0 * half_span - f.bref) < 1e-3 * f.bref);
		assert_true(aileron && elevator && rudder);
		assert_true(flap == (design_flap_kind(&d) != FLAP_NONE));
	}
}

/* A 5-digit section goes as a coordinate file beside the geometry, in
 * XFOIL's format, named as AFILE says. */
static void test_avl_five_digit_sections_are_files(void **state)
{
	static struct avl_file f;
	char base[512], path[700], line[128];
	bool found = false;
	FILE *in;

	(void)state;
	export_design("bizjet", &f, base, sizeof base);
	for (int j = 0; j < f.n; j++)
		for (int c = 0; c < f.s[j].n; c++)
			if (f.s[j].sec[c].afile[0] != '\0') {
				assert_string_equal(f.s[j].sec[c].afile, "bizjet-naca23014.dat");
				found = true;
			}
	assert_true(found);
	snprintf(path, sizeof path, "%s/bizjet-naca23014.dat", test_dir);
	in = fopen(path, "r");
	assert_non_null(in);
	assert_non_null(fgets(line, sizeof line, in));
	assert_string_equal(line, "NACA 23014\n");
	/* The first point is the trailing edge (its thickness laid
	 * perpendicular to the camber line, so a little past x = 1). */
	assert_non_null(fgets(line, sizeof line, in));
	assert_true(fabs(atof(line) - 1.0) < 1e-3);
	fclose(in);
}

/* The mass file's items add up to rbt's mass, centre of mass and
 * inertias (AVL sums them so: each item's own inertias about its own
 * centre, moved to the whole's). */
static void test_avl_mass_is_rbts(void **state)
{
	static struct design d;
	static struct avl_file f;
	struct airplane_def a;
	struct design_map map;
	struct mass_props mp;
	char base[512], path[700], line[512];
	double m = 0, mx[3] = { 0 }, in[4] = { 0 }, cg[3];
	double items[64][8];
	int n = 0;
	FILE *fp;

	(void)state;
	export_design("trainer", &f, base, sizeof base);
	load("trainer", &d, &a, &map);
	assert_int_equal(mass_properties(&a, &mp), PHYS_OK);
	snprintf(path, sizeof path, "%s.mass", base);
	fp = fopen(path, "r");
	assert_non_null(fp);
	while (data_line(fp, line, sizeof line)) {
		double *v = items[n];
		if (strchr(line, '=') != NULL)
			continue;       /* the units and constants */
		double ixy, iyz;
		/* mass x y z Ixx Iyy Izz Ixy Ixz Iyz, by place (avl_doc.txt). */
		assert_int_equal(sscanf(line, "%lf %lf %lf %lf %lf %lf %lf %lf %lf "
		    "%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &ixy,
		    &v[7], &iyz), 10);
		assert_true(ixy == 0.0 && iyz == 0.0);
		n++;
	}
	fclose(fp);
	for (int i = 0; i < n; i++) {
		m += items[i][0];
		for (int k = 0; k < 3; k++)
			mx[k] += items[i][0] * items[i][1 + k];
	}
	for (int k = 0; k < 3; k++)
		cg[k] = mx[k] / m;
	for (int i = 0; i < n; i++) {
		double dx = items[i][1] - cg[0], dy = items[i][2] - cg[1];
		double dz = items[i][3] - cg[2], w = items[i][0];
		in[0] += items[i][4] + w * (dy * dy + dz * dz);
		in[1] += items[i][5] + w * (dx * dx + dz * dz);
		in[2] += items[i][6] + w * (dx * dx + dy * dy);
		in[3] += items[i][7] + w * dx * dz;
	}
	assert_true(fabs(m - mp.mass_kg) < 1e-3);
	for (int k = 0; k < 3; k++)
		assert_true(fabs(cg[k] - mp.cg_m[k]) < 1e-3);
	assert_true(fabs(f.ref[0] - mp.cg_m[0]) < 1e-4);
	assert_true(fabs(in[0] - mp.ixx_kgm2) < 1e-2 * mp.ixx_kgm2);
	assert_true(fabs(in[1] - mp.iyy_kgm2) < 1e-2 * mp.iyy_kgm2);
	assert_true(fabs(in[2] - mp.izz_kgm2) < 1e-2 * mp.izz_kgm2);
	assert_true(fabs(in[3] - mp.ixz_kgm2) < 1e-2 * fmax(1.0,
	    fabs(mp.ixz_kgm2)));
}

/* The whole file at path (free it), its length in *len; NULL when it
 * cannot be read. */
static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "r");
	char *text;
	long n;

	if (f == NULL)
		return NULL;
	fseek(f, 0, SEEK_END);
	n = ftell(f);
	rewind(f);
	text = calloc((size_t)n + 1, 1);
	*len = fread(text, 1, (size_t)n, f);
	fclose(f);
	return text;
}

/* The text of the next <tag>...</tag> at or after *at, into out; *at
 * moves past it. */
static bool xml_next(const char **at, const char *tag, char *out, size_t size)
{
	char open[64], close[64];
	const char *a, *b;

	snprintf(open, sizeof open, "<%s>", tag);
	snprintf(close, sizeof close, "</%s>", tag);
	if ((a = strstr(*at, open)) == NULL || (b = strstr(a, close)) == NULL)
		return false;
	a += strlen(open);
	snprintf(out, size, "%.*s", (int)(b - a), a);
	*at = b + strlen(close);
	return true;
}

/* XFLR5's plane: each wing's sections (span position, chord) give its
 * area, both sides where symmetric; its masses add up to rbt's. */
static void test_xflr5_plane_is_the_designs(void **state)
{
	static struct design d;
	struct airplane_def a;
	struct design_map map;
	struct mass_props mp;
	struct session *s = game();
	char line[800], v[4096];
	const char *at;
	char *text;
	size_t len;
	double mass = 0.0;
	int wings = 0;

	(void)state;
	snprintf(line, sizeof line, "export xflr5 trainer --to %s/plane",
	    test_dir);
	run(s, line, CMD_OK);
	session_destroy(s);
	snprintf(line, sizeof line, "%s/plane.xml", test_dir);
	text = slurp(line, &len);
	assert_non_null(text);
	assert_non_null(strstr(text, "<!DOCTYPE explane>"));
	load("trainer", &d, &a, &map);
	assert_int_equal(mass_properties(&a, &mp), PHYS_OK);
	at = text;
	while (xml_next(&at, "Mass", v, sizeof v))
		mass += atof(v);
	at = text;
	while ((at = strstr(at, "<wing>")) != NULL) {
		const char *end = strstr(at, "</wing>");
		double y0 = 0, c0 = 0, area = 0;
		bool first = true, symmetric;
		int part;
		assert_non_null(end);
		assert_true(xml_next(&at, "Name", v, sizeof v));
		part = design_find_part(&d, v);
		assert_true(part >= 0);
		assert_true(xml_next(&at, "Symetric", v, sizeof v));
		symmetric = strcmp(v, "true") == 0;
		assert_true(xml_next(&at, "Volume_Mass", v, sizeof v));
		mass += atof(v);
		while (at < end) {
			double y, c;
			const char *before = at;
			if (!xml_next(&at, "y_position", v, sizeof v) || at > end) {
				at = before;
				break;
			}
			y = atof(v);
			assert_true(xml_next(&at, "Chord", v, sizeof v));
			c = atof(v);
			if (!first)
				area += (y - y0) * 0.5 * (c + c0);
			first = false;
			y0 = y;
			c0 = c;
		}
		if (symmetric)
			area *= 2.0;
		if (fabs(area - design_part_planform_area(&d.parts[part])) > 1e-3 *
		    area)
			fail_msg("'%s' has %.4f m2 in XFLR5, %.4f in rbt",
			    d.parts[part].id, area,
			    design_part_planform_area(&d.parts[part]));
		wings++;
		at = end;
	}
	assert_int_equal(wings, 3);
	assert_true(fabs(mass - mp.mass_kg) < 1e-2);
	free(text);
	snprintf(line, sizeof line, "%s/plane-naca2412.dat", test_dir);
	assert_int_equal(access(line, R_OK), 0);
}

/* A file rbt did not write is not replaced; one it wrote is. */
static void test_export_keeps_other_files(void **state)
{
	struct session *s = game();
	char path[600], line[800];
	FILE *f;

	(void)state;
	snprintf(path, sizeof path, "%s/mine.avl", test_dir);
	f = fopen(path, "w");
	assert_non_null(f);
	fputs("My own wing\n0.0\n", f);
	fclose(f);
	snprintf(line, sizeof line, "export avl trainer --to %s/mine", test_dir);
	run(s, line, CMD_ERROR);
	expect_said("a file rbt did not write is there");
	f = fopen(path, "r");
	assert_non_null(fgets(line, sizeof line, f));
	fclose(f);
	assert_string_equal(line, "My own wing\n");
	snprintf(line, sizeof line, "export avl trainer --to %s/again", test_dir);
	run(s, line, CMD_OK);
	run(s, line, CMD_OK);
	run(s, "export xfoil trainer", CMD_ERROR);
	expect_said("'avl' or 'xflr5'");
	session_destroy(s);
}

/* Where AVL is installed, it reads what was written without a complaint,
 * and its neutral point of the surfaces at 2 degrees is rbt's (the
 * surfaces alone: AVL has no fuselage here) within 3 % of the MAC. AVL
 * 3.32 gave 2.742 m for rbt's 2.71 m (docs/export.md). */
static void test_avl_loads_it(void **state)
{
	static struct avl_file f;
	struct session *s;
	char cmd[1600], base[512], path[700], line[512];
	double xnp = NAN, rbt_np;
	FILE *log;

	(void)state;
	if (system("command -v avl >/dev/null 2>&1") != 0) {
		print_message("avl is not installed here: not run\n");
		return;
	}
	export_design("trainer", &f, base, sizeof base);
	snprintf(cmd, sizeof cmd, "cd %s && printf '%%s\\n' 'LOAD trainer.avl' "
	    "'MASS trainer.mass' 'MSET 0' 'OPER' 'A A 2' 'X' 'ST' '' '' 'QUIT' "
	    "| env -u DISPLAY avl >avl.log 2>&1", test_dir);
	assert_int_equal(system(cmd), 0);
	snprintf(path, sizeof path, "%s/avl.log", test_dir);
	log = fopen(path, "r");
	assert_non_null(log);
	while (fgets(line, sizeof line, log) != NULL) {
		const char *at = strstr(line, "Xnp =");
		if (strstr(line, "Bad data") != NULL || strstr(line, "rror") != NULL)
			fail_msg("AVL: %s", line);
		if (at != NULL)
			xnp = atof(at + 5);
	}
	fclose(log);
	s = game();
	run(s, "analyze trainer --json", CMD_OK);
	rbt_np = atof(strstr(said, "\"neutral_point_surfaces_x_m\":") + 30);
	session_destroy(s);
	if (!(fabs(xnp - rbt_np) < 0.03 * f.cref))
		fail_msg("AVL's Xnp %.4f m, rbt's %.4f m (MAC %.3f m)", xnp, rbt_np,
		    f.cref);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_avl_geometry_is_the_designs),
		cmocka_unit_test(test_avl_five_digit_sections_are_files),
		cmocka_unit_test(test_avl_mass_is_rbts),
		cmocka_unit_test(test_xflr5_plane_is_the_designs),
		cmocka_unit_test(test_export_keeps_other_files),
		cmocka_unit_test(test_avl_loads_it),
	};
	return cmocka_run_group_tests_name("export", tests, test_make_dir,
	    test_remove_dir);
}
