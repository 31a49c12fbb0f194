/*
 * The writers of export.h. AVL's geometry axes are rbt's design axes (x
 * aft, y out the right wing, z up) in metres, so positions go across as
 * they are; angles are in degrees.
 */
#include "export.h"

#include <math.h>
#include <string.h>

#include "../physics/aero.h"
#include "../physics/airfoil.h"
#include "../physics/geometry.h"
#include "../physics/lattice.h"
#include "../physics/lift.h"
#include "../physics/mass.h"
#include "../version.h"

#define DEG (180.0 / M_PI)

/* Chordwise vortices per strip, and spanwise ones per metre of a panel
 * (at least 4, at most 24): a lattice AVL solves in a moment. */
#define AVL_NCHORD 8
#define AVL_NSPAN_PER_M 3.0

/* v as it is printed: no "-0.00000" for what rounds to nothing. */
static double tidy(double v)
{
	return fabs(v) < 5e-6 ? 0.0 : v;
}

/* The chord share of a flap of effectiveness tau (lift.h), by bisection:
 * rbt states its elevator by its effectiveness, AVL by its hinge. */
static double chord_of_effectiveness(double tau)
{
	double lo = 0.0, hi = 0.9;

	for (int i = 0; i < 60; i++) {
		double mid = 0.5 * (lo + hi);
		if (lift_flap_effectiveness(mid) < tau)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

/* The controls over a panel: each with its span share [from, to] of the
 * panel, its hinge (x/c) and the sign of its mirror image. */
struct control {
	const char *name;
	double from, to, hinge, mirror;
};

static int panel_controls(const struct airplane_def *a, int si, int side,
    int k, struct control *out)
{
	const struct surface_def *s = &a->surfaces[si];
	const struct panel_def *p = &s->panels[side][k];
	int n = 0;

	if (s->role == SURFACE_VTAIL) {
		out[n++] = (struct control){ "rudder", 0.0, 1.0,
			1.0 - LATTICE_RUDDER_CHORD, 1.0 };
		return n;
	}
	if (s->role == SURFACE_HTAIL) {
		out[n++] = (struct control){ "elevator", 0.0, 1.0,
			1.0 - chord_of_effectiveness(AERO_ELEVATOR_TAU), 1.0 };
		return n;
	}
	if (p->flap != FLAP_NONE && p->flap_span_fraction > 0.0)
		out[n++] = (struct control){ "flap", 0.0, p->flap_span_fraction,
			1.0 - p->flap_chord_fraction, 1.0 };
	if (si == airplane_main_wing(a) && k == s->n_panels[side] - 1) {
		bool flap = p->flap != FLAP_NONE && p->flap_span_fraction > 0.0;
		double cf = flap && p->flap_chord_fraction > 0.0 ?
		    p->flap_chord_fraction : 0.25;
		out[n++] = (struct control){ "aileron",
			1.0 - lattice_aileron_share(p), 1.0, 1.0 - cf, -1.0 };
	}
	return n;
}

static void section_line(FILE *f, const double le[3], double chord,
    double twist_rad, const char *code, const char *prefix,
    struct export_afiles *afiles)
{
	bool four = strlen(code) == 4;

	fprintf(f, "SECTION\n#Xle Yle Zle Chord Ainc\n%.5f %.5f %.5f %.5f %.4f\n",
	    tidy(le[0]), tidy(le[1]), tidy(le[2]), chord, tidy(twist_rad * DEG));
	if (four) {
		fprintf(f, "NACA\n%s\n", code);
		return;
	}
	fprintf(f, "AFILE\n%s-naca%s.dat\n", prefix, code);
	for (int i = 0; i < afiles->n; i++)
		if (strcmp(afiles->code[i], code) == 0)
			return;
	if (afiles->n < EXPORT_AFILES_MAX)
		snprintf(afiles->code[afiles->n++], DESIGN_NACA_SIZE, "%s", code);
}

/* The stations of a panel, as shares of its span: its root, where a
 * control starts or ends, its tip; sorted, each once. */
static int stations(const struct control *c, int nc, double *t)
{
	int n = 0;

	t[n++] = 0.0;
	for (int i = 0; i < nc; i++) {
		double ends[2] = { c[i].from, c[i].to };
		for (int e = 0; e < 2; e++) {
			bool have = false;
			for (int k = 0; k < n; k++)
				have |= fabs(t[k] - ends[e]) < 1e-9;
			if (!have)
				t[n++] = ends[e];
		}
	}
	for (int i = 1; i < n; i++)
		for (int k = i; k > 0 && t[k] < t[k - 1]; k--) {
			double x = t[k];
			t[k] = t[k - 1];
			t[k - 1] = x;
		}
	if (t[n - 1] < 1.0 - 1e-9)
		t[n++] = 1.0;
	return n;
}

/* One panel as a SURFACE: its sections relative to the surface's root
 * leading edge (TRANSLATE), the twist accumulated inboard in Ainc. */
static void avl_panel(FILE *f, const struct airplane_def *a, int si, int side,
    int k, bool asym, const char *name, const double root_le[3],
    double twist0, const char *prefix, struct export_afiles *afiles)
{
	const struct surface_def *s = &a->surfaces[si];
	const struct panel_def *p = &s->panels[side][k];
	struct control c[3];
	struct panel_geom g;
	double t[8];
	int nc = panel_controls(a, si, side, k, c), nt = stations(c, nc, t);
	int nspan = (int)fmin(fmax(ceil(p->span_m * AVL_NSPAN_PER_M), 4.0), 24.0);
	bool mirrored = s->role != SURFACE_VTAIL && s->n_panels[SIDE_LEFT] > 0 &&
	    !asym;

	geom_panel(p, root_le, (enum side)side, twist0, &g);
	fprintf(f, "#\n#==========================================\n");
	fprintf(f, "SURFACE\n%s\n#Nchord Cspace Nspan Sspace\n%d 1.0 %d 1.0\n",
	    name, AVL_NCHORD, nspan);
	fprintf(f, "COMPONENT\n%d\n", si + 1);
	if (mirrored)
		fprintf(f, "YDUPLICATE\n%.5f\n", s->y_m);
	fprintf(f, "ANGLE\n%.4f\n", s->incidence_rad * DEG);
	fprintf(f, "TRANSLATE\n%.5f %.5f %.5f\n", tidy(s->x_m), tidy(s->y_m),
	    tidy(s->z_m));
	for (int i = 0; i < nt; i++) {
		double le[3], chord = p->root_chord_m + t[i] * (p->tip_chord_m -
		    p->root_chord_m);
		for (int d = 0; d < 3; d++)
			le[d] = g.root_le_m[d] + t[i] * (g.tip_le_m[d] -
			    g.root_le_m[d]) - (d == 0 ? s->x_m : d == 1 ? s->y_m :
			    s->z_m);
		section_line(f, le, chord, twist0 + t[i] * p->twist_rad,
		    p->section.code, prefix, afiles);
		for (int j = 0; j < nc; j++)
			if (t[i] >= c[j].from - 1e-9 && t[i] <= c[j].to + 1e-9)
				fprintf(f, "CONTROL\n#name gain Xhinge XYZhvec SgnDup\n"
				    "%s 1.0 %.4f 0.0 0.0 0.0 %.1f\n", c[j].name, c[j].hinge,
				    c[j].mirror);
	}
}

void export_avl(FILE *f, const struct design *d, const struct airplane_def *a,
    const struct design_map *map, const struct export_reference *ref,
    const char *afile_prefix, struct export_afiles *afiles)
{
	afiles->n = 0;
	fprintf(f, "%s\n", d->name);
	fprintf(f, "# Written by rbt %s (Remove Before Takeoff) from its design "
	    "'%s'. Lengths in m, angles in deg.\n", RBT_VERSION, d->name);
	fprintf(f, "# Each panel is a SURFACE of its part's COMPONENT; the "
	    "fuselage is left out.\n");
	fprintf(f, "#Mach\n0.0\n#IYsym IZsym Zsym\n0 0 0.0\n");
	fprintf(f, "#Sref Cref Bref\n%.5f %.5f %.5f\n", ref->s_ref_m2, ref->c_ref_m,
	    ref->b_ref_m);
	fprintf(f, "#Xref Yref Zref (the centre of mass)\n%.5f %.5f %.5f\n",
	    tidy(ref->cg_m[0]), tidy(ref->cg_m[1]), tidy(ref->cg_m[2]));
	fprintf(f, "#CDp (rbt's zero-lift drag coefficient at cruise)\n%.5f\n",
	    ref->cd0);
	for (int si = 0; si < a->n_surfaces; si++) {
		const struct surface_def *s = &a->surfaces[si];
		const char *id = d->parts[map->surface_part[si]].id;
		bool asym = d->parts[map->surface_part[si]].asymmetric;
		for (int side = SIDE_RIGHT; side >= SIDE_LEFT; side--) {
			double le[3] = { s->x_m, s->y_m, s->z_m }, twist = 0.0;
			if (side == SIDE_LEFT && !asym)
				break;
			for (int k = 0; k < s->n_panels[side]; k++) {
				struct panel_geom g;
				char name[DESIGN_ID_SIZE + 48];
				snprintf(name, sizeof name, "%s%s", id, asym ? (side ==
				    SIDE_RIGHT ? " right" : " left") : "");
				if (s->n_panels[side] > 1)
					snprintf(name + strlen(name), sizeof name - strlen(name),
					    " panel %d", k + 1);
				avl_panel(f, a, si, side, k, asym, name, le, twist,
				    afile_prefix, afiles);
				geom_panel(&s->panels[side][k], le, (enum side)side, twist,
				    &g);
				memcpy(le, g.tip_le_m, sizeof le);
				twist += s->panels[side][k].twist_rad;
			}
		}
	}
}

/* One line of the mass file. */
static void mass_line(FILE *f, double m, const double cg[3], double ixx,
    double iyy, double izz, double ixz, const char *name)
{
	/* AVL reads the columns by place: Ixy before Ixz, Iyz after; an
	 * airplane symmetric about its x-z plane has neither of the two. */
	fprintf(f, "%10.4f %9.4f %9.4f %9.4f %11.4f %11.4f %11.4f %4.1f %11.4f "
	    "%4.1f  ! %s\n", m, tidy(cg[0]), tidy(cg[1]), tidy(cg[2]), tidy(ixx),
	    tidy(iyy), tidy(izz), 0.0, tidy(ixz), 0.0, name);
}

/* What an item of mass m at x adds about the point c: its inertias'
 * parallel-axis terms, into sum (Ixx, Iyy, Izz, Ixz). */
static void parallel_axis(double m, const double x[3], const double c[3],
    double sum[4])
{
	double dx = x[0] - c[0], dy = x[1] - c[1], dz = x[2] - c[2];

	sum[0] += m * (dy * dy + dz * dz);
	sum[1] += m * (dx * dx + dz * dz);
	sum[2] += m * (dx * dx + dy * dy);
	sum[3] += m * dx * dz;
}

void export_avl_mass(FILE *f, const struct design *d,
    const struct airplane_def *a)
{
	struct mass_props total, part;
	double sum[4] = { 0 };

	fprintf(f, "# %s: masses and inertias, written by rbt %s.\n", d->name,
	    RBT_VERSION);
	fprintf(f, "# Each part at its own centre of mass, with its inertias "
	    "about it (rbt's estimate).\n");
	fprintf(f, "Lunit = 1.0 m\nMunit = 1.0 kg\nTunit = 1.0 s\n");
	fprintf(f, "g   = 9.81\nrho = 1.225\n");
	fprintf(f, "#  mass   x   y   z   Ixx   Iyy   Izz   Ixy   Ixz   Iyz\n");
	if (mass_properties(a, &total) != PHYS_OK)
		return;
	for (int i = 0; i < d->n_parts; i++) {
		if (!design_part_mass(d, i, &part) || part.mass_kg <= 0.0)
			continue;
		mass_line(f, part.mass_kg, part.cg_m, part.ixx_kgm2, part.iyy_kgm2,
		    part.izz_kgm2, part.ixz_kgm2, d->parts[i].id);
		sum[0] += part.ixx_kgm2;
		sum[1] += part.iyy_kgm2;
		sum[2] += part.izz_kgm2;
		sum[3] += part.ixz_kgm2;
		parallel_axis(part.mass_kg, part.cg_m, total.cg_m, sum);
	}
	if (a->load.mass_kg > 0.0) {
		const double at[3] = { a->load.x_m, a->load.y_m, a->load.z_m };
		mass_line(f, a->load.mass_kg, at, 0, 0, 0, 0, "load to the maximum "
		    "takeoff mass");
		parallel_axis(a->load.mass_kg, at, total.cg_m, sum);
	}
	/* What the items do not give of rbt's totals (a stated inertia, the
	 * physics' own terms), on an item of no mass at the centre of mass. */
	mass_line(f, 0.0, total.cg_m, total.ixx_kgm2 - sum[0],
	    total.iyy_kgm2 - sum[1], total.izz_kgm2 - sum[2],
	    total.ixz_kgm2 - sum[3], "the rest of rbt's totals");
}

void export_section(FILE *f, const char *code)
{
	static struct airfoil_point pts[161];
	struct naca_section s;

	if (airfoil_parse_naca(code, &s) != PHYS_OK ||
	    airfoil_coordinates(&s, 161, pts) != PHYS_OK)
		return;
	fprintf(f, "NACA %s\n", s.code);
	for (int i = 0; i < 161; i++)
		fprintf(f, "%9.6f %9.6f\n", pts[i].x, pts[i].y);
}

/* --- XFLR5 ---------------------------------------------------------------- */

/* Text for an XML element: & < > " escaped. */
static void xml_text(FILE *f, const char *text)
{
	for (const char *p = text; *p != '\0'; p++)
		switch (*p) {
		case '&':
			fputs("&amp;", f);
			break;
		case '<':
			fputs("&lt;", f);
			break;
		case '>':
			fputs("&gt;", f);
			break;
		case '"':
			fputs("&quot;", f);
			break;
		default:
			fputc(*p, f);
			break;
		}
}

static void xml_element(FILE *f, int depth, const char *tag, const char *text)
{
	fprintf(f, "%*s<%s>", 4 * depth, "", tag);
	xml_text(f, text);
	fprintf(f, "</%s>\n", tag);
}

static void xml_number(FILE *f, int depth, const char *tag, double v)
{
	fprintf(f, "%*s<%s>%.5f</%s>\n", 4 * depth, "", tag, tidy(v), tag);
}

static void xml_point_mass(FILE *f, int depth, const char *tag, double m,
    const double at[3])
{
	fprintf(f, "%*s<Point_Mass>\n", 4 * depth, "");
	xml_element(f, depth + 1, "Tag", tag);
	xml_number(f, depth + 1, "Mass", m);
	fprintf(f, "%*s<coordinates>%.5f, %.5f, %.5f</coordinates>\n",
	    4 * (depth + 1), "", tidy(at[0]), tidy(at[1]), tidy(at[2]));
	fprintf(f, "%*s</Point_Mass>\n", 4 * depth, "");
}

static const char *xflr5_type(const struct airplane_def *a, int si)
{
	switch (a->surfaces[si].role) {
	case SURFACE_WING:
		return si == airplane_main_wing(a) ? "MAINWING" : "SECONDWING";
	case SURFACE_HTAIL:
		return "ELEVATOR";
	case SURFACE_VTAIL:
		return "FIN";
	default:
		return "OTHERWING";
	}
}

/* One section: its place along the span (in the panels' planes), chord,
 * leading edge's offset aft of the root's, the dihedral of the panel
 * outboard of it, its twist. */
static void xflr5_section(FILE *f, double y, double chord, double offset,
    double dihedral_deg, double twist_deg, int ny, const char *code)
{
	char foil[32];

	snprintf(foil, sizeof foil, "NACA %s", code);
	fprintf(f, "%*s<Section>\n", 20, "");
	xml_number(f, 6, "y_position", y);
	xml_number(f, 6, "Chord", chord);
	xml_number(f, 6, "xOffset", offset);
	xml_number(f, 6, "Dihedral", dihedral_deg);
	xml_number(f, 6, "Twist", twist_deg);
	fprintf(f, "%*s<x_number_of_panels>%d</x_number_of_panels>\n", 24, "",
	    AVL_NCHORD);
	xml_element(f, 6, "x_panel_distribution", "COSINE");
	fprintf(f, "%*s<y_number_of_panels>%d</y_number_of_panels>\n", 24, "",
	    ny);
	xml_element(f, 6, "y_panel_distribution", "COSINE");
	xml_element(f, 6, "Left_Side_FoilName", foil);
	xml_element(f, 6, "Right_Side_FoilName", foil);
	fprintf(f, "%*s</Section>\n", 20, "");
}

static void xflr5_wing(FILE *f, const struct design *d,
    const struct airplane_def *a, const struct design_map *map, int si)
{
	const struct surface_def *s = &a->surfaces[si];
	const struct design_part *part = &d->parts[map->surface_part[si]];
	bool fin = s->role == SURFACE_VTAIL;
	/* A fin's panels stand at 90 degrees by themselves in both tools. */
	double base = fin ? M_PI / 2.0 : 0.0;
	double y = 0.0, twist = 0.0, le[3] = { s->x_m, s->y_m, s->z_m };
	int n = s->n_panels[SIDE_RIGHT];

	fprintf(f, "        <wing>\n");
	xml_element(f, 3, "Name", part->id);
	xml_element(f, 3, "Type", xflr5_type(a, si));
	fprintf(f, "            <Color>\n                <red>200</red>\n"
	    "                <green>60</green>\n                <blue>40</blue>\n"
	    "                <alpha>255</alpha>\n            </Color>\n");
	xml_element(f, 3, "Description", part->name);
	fprintf(f, "            <Position>%.5f, %.5f, %.5f</Position>\n",
	    tidy(s->x_m), tidy(s->y_m), tidy(s->z_m));
	xml_number(f, 3, "Tilt_angle", s->incidence_rad * DEG);
	xml_element(f, 3, "Symetric", fin ? "false" : "true");
	xml_element(f, 3, "isFin", fin ? "true" : "false");
	xml_element(f, 3, "isDoubleFin", "false");
	xml_element(f, 3, "isSymFin", "false");
	fprintf(f, "            <Inertia>\n");
	xml_number(f, 4, "Volume_Mass", s->mass_kg);
	fprintf(f, "            </Inertia>\n            <Sections>\n");
	for (int k = 0; k <= n; k++) {
		const struct panel_def *p = &s->panels[SIDE_RIGHT][k < n ? k : n - 1];
		int ny = k < n ? (int)fmin(fmax(ceil(p->span_m * AVL_NSPAN_PER_M),
		    4.0), 24.0) : 1;
		double chord = k < n ? p->root_chord_m : p->tip_chord_m;
		xflr5_section(f, y, chord, le[0] - s->x_m, k < n ?
		    (p->dihedral_rad - base) * DEG : 0.0, twist * DEG, ny,
		    p->section.code);
		if (k < n) {
			struct panel_geom g;
			geom_panel(p, le, SIDE_RIGHT, twist, &g);
			memcpy(le, g.tip_le_m, sizeof le);
			y += p->span_m;
			twist += p->twist_rad;
		}
	}
	fprintf(f, "            </Sections>\n        </wing>\n");
}

void export_xflr5(FILE *f, const struct design *d,
    const struct airplane_def *a, const struct design_map *map)
{
	struct mass_props part;

	fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
	fprintf(f, "<!DOCTYPE explane>\n<explane version=\"1.0\">\n");
	fprintf(f, "    <!-- %s, written by rbt %s (Remove Before Takeoff). "
	    "Lengths in m, masses in kg, angles in deg. -->\n", d->name,
	    RBT_VERSION);
	fprintf(f, "    <Units>\n        <length_unit_to_meter>1</length_unit_"
	    "to_meter>\n        <mass_unit_to_kg>1</mass_unit_to_kg>\n    "
	    "</Units>\n    <Plane>\n");
	xml_element(f, 2, "Name", d->name);
	xml_element(f, 2, "Description", d->description);
	/* Every mass but the lifting surfaces' (their Volume_Mass) as a
	 * point: the fuselage too, which is left out as a shape. */
	fprintf(f, "        <Inertia>\n");
	for (int i = 0; i < d->n_parts; i++)
		if (!(PART_SURFACES & PART_BIT(d->parts[i].type)) &&
		    design_part_mass(d, i, &part) && part.mass_kg > 0.0)
			xml_point_mass(f, 3, d->parts[i].id, part.mass_kg, part.cg_m);
	if (a->load.mass_kg > 0.0) {
		const double at[3] = { a->load.x_m, a->load.y_m, a->load.z_m };
		xml_point_mass(f, 3, "load to the maximum takeoff mass",
		    a->load.mass_kg, at);
	}
	fprintf(f, "        </Inertia>\n");
	xml_element(f, 2, "has_body", "false");
	for (int si = 0; si < a->n_surfaces; si++)
		xflr5_wing(f, d, a, map, si);
	fprintf(f, "    </Plane>\n</explane>\n");
}
