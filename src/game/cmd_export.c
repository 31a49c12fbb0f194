/*
 * `export avl|xflr5 [DESIGN]`: a design carried into AVL (its geometry
 * and mass files, and a coordinate file for each section AVL cannot name)
 * or XFLR5 (its plane XML and a coordinate file for each section), each
 * written atomically beside the others, in the player's exports folder or
 * where --to says. A file already there is replaced only when rbt wrote
 * it.
 */
#define _GNU_SOURCE     /* open_memstream */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

#include "commands.h"
#include "../model/design.h"
#include "../model/export.h"
#include "../model/fileio.h"
#include "../model/userdir.h"
#include "../physics/perf.h"

/* Whether the file at path may be replaced: there is none, or rbt wrote
 * it (one of its first four lines says so: the AVL files' title or
 * comment, the XML's comment), or it is a section file of ours. */
static bool ours(const char *path)
{
	char line[512], first[8] = "";
	bool said = false;
	FILE *f = fopen(path, "r");

	if (f == NULL)
		return errno == ENOENT;
	for (int i = 0; i < 4 && fgets(line, sizeof line, f) != NULL; i++) {
		if (i == 0)
			snprintf(first, sizeof first, "%.5s", line);
		said |= strstr(line, "ritten by rbt") != NULL;
	}
	fclose(f);
	return said || (strstr(path, "-naca") != NULL &&
	    strcmp(first, "NACA ") == 0);
}

/* What writer made of a stream, saved at path; false, said, when not. */
struct stream {
	char *text;
	size_t len;
	FILE *f;
};

static bool stream_open(struct stream *st)
{
	st->text = NULL;
	st->len = 0;
	st->f = open_memstream(&st->text, &st->len);
	return st->f != NULL;
}

static bool stream_save(struct session *s, struct stream *st,
    const char *path)
{
	char err[4400];
	bool ok;

	fclose(st->f);
	if (!ours(path)) {
		session_errorf(s, "%s: a file rbt did not write is there; give "
		    "another --to (nothing was written)", path);
		free(st->text);
		return false;
	}
	ok = fileio_write_atomic(path, st->text, st->len, 0, err, sizeof err);
	if (!ok)
		session_errorf(s, "%s", err);
	free(st->text);
	return ok;
}

/* The coordinate file of each section in codes, beside base. */
static bool write_sections(struct session *s, const char *base,
    const struct export_afiles *codes, struct report *r)
{
	cJSON *sections = cJSON_CreateArray();
	struct stream st;
	char path[4200];

	for (int i = 0; i < codes->n; i++) {
		snprintf(path, sizeof path, "%s-naca%s.dat", base, codes->code[i]);
		if (!stream_open(&st) || (export_section(st.f, codes->code[i]),
		    !stream_save(s, &st, path))) {
			cJSON_Delete(sections);
			return false;
		}
		report_note(r, "section", path);
		cJSON_AddItemToArray(sections, cJSON_CreateString(path));
	}
	report_json(r, "sections", sections);
	return true;
}

/* The base of the files' names: --to (without a .avl), else the design's
 * name in the player's exports folder. */
static bool export_base(struct session *s, const struct cmd_call *c,
    const struct design *d, char *base, size_t size)
{
	const char *to = cmd_text(c, "to");
	char dir[3800], slug[DESIGN_NAME_SIZE], err[4400];
	size_t n;

	if (to != NULL) {
		snprintf(base, size, "%s", to);
		n = strlen(base);
		if (n > 4 && (strcmp(base + n - 4, ".avl") == 0 ||
		    strcmp(base + n - 4, ".xml") == 0))
			base[n - 4] = '\0';
		return base[0] != '\0';
	}
	if (!userdir_make("exports", dir, sizeof dir, err, sizeof err)) {
		session_errorf(s, "%s ('export ... --to PATH' writes elsewhere)",
		    err);
		return false;
	}
	cmd_slug_of(d->name, slug, sizeof slug);
	snprintf(base, size, "%s/%s", dir, slug[0] ? slug : "design");
	return true;
}

static bool write_avl(struct session *s, const struct design *d,
    const struct airplane_def *a, const struct design_map *map,
    const struct export_reference *ref, const char *base,
    struct report *r)
{
	struct export_afiles afiles;
	struct stream st;
	char path[4200], prefix[4200];
	const char *slash = strrchr(base, '/');

	/* AFILE names are read beside the geometry file: no folder. */
	snprintf(prefix, sizeof prefix, "%s", slash ? slash + 1 : base);
	snprintf(path, sizeof path, "%s.avl", base);
	if (!stream_open(&st))
		return false;
	export_avl(st.f, d, a, map, ref, prefix, &afiles);
	if (!stream_save(s, &st, path))
		return false;
	report_string(r, "geometry", "geometry", path);
	snprintf(path, sizeof path, "%s.mass", base);
	if (!stream_open(&st))
		return false;
	export_avl_mass(st.f, d, a);
	if (!stream_save(s, &st, path))
		return false;
	report_string(r, "mass", "masses", path);
	return write_sections(s, base, &afiles, r);
}

/* Every section of d's lifting parts, each once. */
static void all_sections(const struct design *d, struct export_afiles *out)
{
	out->n = 0;
	for (int i = 0; i < d->n_parts; i++)
		for (int side = 0; side < 2; side++)
			for (int k = 0; k < d->parts[i].n_panels[side]; k++) {
				const char *code = d->parts[i].panels[side][k].naca;
				bool have = false;
				if (!(PART_SURFACES & PART_BIT(d->parts[i].type)))
					continue;
				for (int j = 0; j < out->n; j++)
					have |= strcmp(out->code[j], code) == 0;
				if (!have && out->n < EXPORT_AFILES_MAX)
					snprintf(out->code[out->n++], DESIGN_NACA_SIZE, "%s", code);
			}
}

static bool write_xflr5(struct session *s, const struct design *d,
    const struct airplane_def *a, const struct design_map *map,
    const char *base, struct report *r)
{
	struct export_afiles codes;
	struct stream st;
	char path[4200];

	snprintf(path, sizeof path, "%s.xml", base);
	if (!stream_open(&st))
		return false;
	export_xflr5(st.f, d, a, map);
	if (!stream_save(s, &st, path))
		return false;
	report_string(r, "plane", "plane", path);
	all_sections(d, &codes);
	return write_sections(s, base, &codes, r);
}

/* What the file leaves out that rbt's figures hold, in words, into buf
 * ("" for nothing). */
static void left_out(const struct design *d, bool avl, char *buf,
    size_t size)
{
	bool body = false;
	size_t n = 0;

	buf[0] = '\0';
	for (int i = 0; i < d->n_parts; i++)
		body = body || d->parts[i].type == PART_FUSELAGE;
	if (body)
		n += (size_t)snprintf(buf, size, "%s", avl ? "the fuselage's shape "
		    "(AVL's surfaces are the lifting ones; its mass is in the mass "
		    "file)" : "the fuselage's shape (a point mass at its centre of "
		    "mass)");
	if (avl)
		return;
	if (n < size)
		n += (size_t)snprintf(buf + n, size - n, "%sthe flaps, ailerons, "
		    "elevator and rudder (XFLR5 takes them from flapped foils)",
		    n > 0 ? "; " : "");
	for (int i = 0; i < d->n_parts && n < size; i++)
		if (d->parts[i].asymmetric)
			n += (size_t)snprintf(buf + n, size - n, "; the left side of "
			    "%s (XFLR5's wings are symmetric: it is written by its "
			    "right)", d->parts[i].id);
}

enum cmd_status cmd_export(struct session *s, const struct cmd_call *c)
{
	static struct design file;
	static struct perf_figures f;
	const char *format = c->argv[1];
	const struct design *d = session_design(s);
	const struct clmax_table *t = session_clmax(s, NULL);
	struct export_reference ref;
	struct airplane_def a;
	struct design_map map;
	struct perf_conditions pc;
	struct report *r;
	char base[4096], path[4096], err[1024], title[DESIGN_NAME_SIZE + 128];

	bool avl = strcmp(format, "avl") == 0;

	if (!avl && strcmp(format, "xflr5") != 0) {
		session_errorf(s, "export writes 'avl' or 'xflr5' files, not '%s'",
		    format);
		return CMD_ERROR;
	}
	if (c->argc > 2) {
		if (!cmd_load_design(s, c->argv[2], &file, path, sizeof path))
			return CMD_ERROR;
		d = &file;
	} else if (d == NULL) {
		session_errorf(s, "no design is open: give one ('export avl "
		    "trainer'), or 'open' one first");
		return CMD_ERROR;
	}
	if (!design_to_airplane(d, &a, &map, err, sizeof err)) {
		session_errorf(s, "%s: %s", d->name, err);
		return CMD_ERROR;
	}
	cmd_conditions_airplane(s, d, &a);
	cmd_conditions_for(s, d, &pc);
	if (t == NULL || perf_figures(&a, t, &pc, &f) != PHYS_OK) {
		session_errorf(s, "%s: its figures cannot be worked out, so its "
		    "reference values are not known", d->name);
		return CMD_ERROR;
	}
	ref = (struct export_reference){ f.wing_area_m2, f.mac_m, f.span_m,
		{ f.cg_m[0], f.cg_m[1], f.cg_m[2] }, f.drag.parasite };
	/* Before any folder is made: a session that writes nothing makes
	 * none either. */
	if (session_read_only(s)) {
		session_errorf(s, "this session writes no files (nothing was "
		    "exported)");
		return CMD_ERROR;
	}
	if (!export_base(s, c, d, base, sizeof base))
		return CMD_ERROR;
	snprintf(title, sizeof title, avl ? "%s, written for AVL (open it with "
	    "'avl FILE.avl', then 'mass FILE.mass'):" : "%s, written for XFLR5 "
	    "(open the sections, then the plane: File, Import, plane from XML):",
	    d->name);
	r = report_begin(s, title);
	if (avl ? !write_avl(s, d, &a, &map, &ref, base, r) :
	    !write_xflr5(s, d, &a, &map, base, r)) {
		report_free(r);
		return CMD_ERROR;
	}
	report_value(r, "s_ref_m2", "reference area", ref.s_ref_m2, Q_AREA);
	report_value(r, "c_ref_m", "reference chord", ref.c_ref_m, Q_LENGTH);
	report_value(r, "b_ref_m", "reference span", ref.b_ref_m, Q_LENGTH);
	report_value(r, "x_ref_m", "centre of mass, aft of the datum",
	    ref.cg_m[0], Q_LENGTH);
	report_value(r, "neutral_point_surfaces_x_m", "rbt's neutral point of the "
	    "surfaces alone, to set beside theirs", f.stability.x_np_surfaces_m,
	    Q_LENGTH);
	{
		char what[1024];
		left_out(d, avl, what, sizeof what);
		if (what[0] != '\0')
			report_string(r, "left_out", "left out", what);
	}
	return report_end(r);
}
