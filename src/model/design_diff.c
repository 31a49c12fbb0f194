/*
 * The walk over two designs that `compare` and `diff` read: see
 * design_diff.h.
 */
#include "design_diff.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

struct walk {
	void (*each)(void *user, const struct design_diff *diff);
	void *user;
	int count;
};

static void emit(struct walk *w, struct design_diff *d)
{
	w->count++;
	w->each(w->user, d);
}

static void word(struct walk *w, const struct design_part *p, int side,
    int panel, const char *key, const char *label, const char *a,
    const char *b)
{
	struct design_diff d = { DIFF_WORD, p->id, p->name, side, panel, key,
		label, "", NAN, NAN, a, b, false };

	if (strcmp(a, b) != 0)
		emit(w, &d);
}

static const char *yes_no(bool v)
{
	return v ? "yes" : "no";
}

/* The part's settings that are words, where the part has them. */
static void part_words(struct walk *w, const struct design_part *x,
    const struct design_part *y)
{
	word(w, y, -1, 0, "name", "name", x->name, y->name);
	switch (y->type) {
	case PART_FUSELAGE:
		word(w, y, -1, 0, "nose_shape", "nose shape",
		    design_end_shape_name(x->nose_shape),
		    design_end_shape_name(y->nose_shape));
		word(w, y, -1, 0, "tail_shape", "tail shape",
		    design_end_shape_name(x->tail_shape),
		    design_end_shape_name(y->tail_shape));
		break;
	case PART_ENGINE:
		word(w, y, -1, 0, "engine_kind", "kind of engine",
		    design_engine_kind_names()[x->engine_kind],
		    design_engine_kind_names()[y->engine_kind]);
		if (x->engine_kind != PROP_JET && y->engine_kind != PROP_JET)
			word(w, y, -1, 0, "fixed_pitch", "fixed-pitch propeller",
			    yes_no(x->fixed_pitch), yes_no(y->fixed_pitch));
		break;
	case PART_GEAR:
		word(w, y, -1, 0, "retractable", "retractable",
		    yes_no(x->retractable), yes_no(y->retractable));
		break;
	default:
		if (PART_SURFACES & PART_BIT(y->type))
			word(w, y, -1, 0, "asymmetric", "sides differ",
			    yes_no(x->asymmetric), yes_no(y->asymmetric));
		break;
	}
}

/* The part-wide numbers of the parameter table both parts have. */
static void part_values(struct walk *w, const struct design_part *x,
    const struct design_part *y)
{
	size_t n;
	const struct design_param *t = design_params(&n);

	for (size_t k = 0; k < n; k++) {
		struct design_diff d = { DIFF_VALUE, y->id, y->name, -1, 0,
			t[k].key, t[k].label, t[k].unit, 0, 0, NULL, NULL, false };
		if (t[k].scope != PARAM_PART || !design_param_applies(&t[k], x) ||
		    !design_param_applies(&t[k], y))
			continue;
		d.a = design_param_get(&t[k], x);
		d.b = design_param_get(&t[k], y);
		d.follows_area = strcmp(t[k].key, "mass_kg") == 0 &&
		    design_mass_follows_area(x, y);
		if (d.a != d.b)
			emit(w, &d);
	}
}

/* One panel against its match: every panel number, its section and its
 * flap. */
static void panel_values(struct walk *w, const struct design_part *y,
    int side, int i, const struct design_panel *a,
    const struct design_panel *b)
{
	size_t n;
	const struct design_param *t = design_params(&n);

	for (size_t k = 0; k < n; k++) {
		struct design_diff d = { DIFF_VALUE, y->id, y->name, side, i + 1,
			t[k].key, t[k].label, t[k].unit, 0, 0, NULL, NULL, false };
		if (t[k].scope != PARAM_PANEL || !design_param_applies(&t[k], y))
			continue;
		d.a = design_param_get(&t[k], a);
		d.b = design_param_get(&t[k], b);
		if (d.a != d.b)
			emit(w, &d);
	}
	word(w, y, side, i + 1, "naca", "section", a->naca, b->naca);
	if (y->type != PART_VTAIL)
		word(w, y, side, i + 1, "flap", "flap", design_flap_name(a->flap),
		    design_flap_name(b->flap));
}

/* A surface's panels: one side when both parts are symmetric (or a fin),
 * each side apart when either is not. */
static void panels(struct walk *w, const struct design_part *x,
    const struct design_part *y)
{
	bool one_side = y->type == PART_VTAIL ||
	    (!x->asymmetric && !y->asymmetric);

	for (int side = SIDE_RIGHT; side >= (one_side ? SIDE_RIGHT : SIDE_LEFT);
	    side--) {
		int nx = x->n_panels[side], ny = y->n_panels[side];
		int shown_side = one_side ? -1 : side;
		if (nx != ny) {
			struct design_diff d = { DIFF_PANELS, y->id, y->name,
				shown_side, 0, "panels", "panels", "", nx, ny, NULL, NULL,
				false };
			emit(w, &d);
		}
		for (int i = 0; i < nx && i < ny; i++)
			panel_values(w, y, shown_side, i, &x->panels[side][i],
			    &y->panels[side][i]);
	}
}

static void part_pair(struct walk *w, const struct design_part *x,
    const struct design_part *y)
{
	part_words(w, x, y);
	part_values(w, x, y);
	if (PART_SURFACES & PART_BIT(y->type))
		panels(w, x, y);
}

static void only_in(struct walk *w, const struct design_part *p,
    enum design_diff_what what)
{
	struct design_diff d = { what, p->id, p->name, -1, 0, "part",
		design_part_type_name(p->type), "", NAN, NAN, NULL, NULL, false };

	emit(w, &d);
}

static void operations(struct walk *w, const struct design *a,
    const struct design *b)
{
	for (int k = 0; k < DESIGN_OP_COUNT; k++) {
		const struct design_operation_info *o =
		    design_operation_info((enum design_operation)k);
		bool sa = a->operations.stated[k], sb = b->operations.stated[k];
		double va = a->operations.value[k], vb = b->operations.value[k];
		struct design_diff d = { DIFF_OPERATION, "", "", -1, 0, o->key,
			o->label, o->words ? "" : o->unit, sa ? va : NAN,
			sb ? vb : NAN, NULL, NULL, false };
		if (sa == sb && (!sa || va == vb))
			continue;
		if (o->words != NULL) {
			d.a_text = sa ? o->words[(int)va] : "not stated";
			d.b_text = sb ? o->words[(int)vb] : "not stated";
			d.a = d.b = NAN;
		}
		emit(w, &d);
	}
}

static void inertia(struct walk *w, const struct design *a,
    const struct design *b)
{
	static const char *const keys[] = { "ixx_kgm2", "iyy_kgm2", "izz_kgm2",
		"ixz_kgm2" };
	static const char *const labels[] = { "roll inertia", "pitch inertia",
		"yaw inertia", "product of inertia" };
	const struct design_inertia *x = &a->inertia, *y = &b->inertia;
	const double va[] = { x->ixx_kgm2, x->iyy_kgm2, x->izz_kgm2,
		x->ixz_kgm2 };
	const double vb[] = { y->ixx_kgm2, y->iyy_kgm2, y->izz_kgm2,
		y->ixz_kgm2 };

	for (int k = 0; k < 4; k++) {
		struct design_diff d = { DIFF_INERTIA, "", "", -1, 0, keys[k],
			labels[k], "kg m2", x->stated ? va[k] : NAN,
			y->stated ? vb[k] : NAN, NULL, NULL, false };
		if (x->stated != y->stated || (x->stated && va[k] != vb[k]))
			emit(w, &d);
	}
}

int design_diff(const struct design *a, const struct design *b,
    void (*each)(void *user, const struct design_diff *diff), void *user)
{
	struct walk w = { each, user, 0 };

	for (int i = 0; i < b->n_parts; i++) {
		const struct design_part *y = &b->parts[i];
		int j = design_find_part(a, y->id);
		if (j >= 0 && a->parts[j].type == y->type)
			part_pair(&w, &a->parts[j], y);
		else
			only_in(&w, y, DIFF_PART_ONLY_B);
	}
	for (int j = 0; j < a->n_parts; j++) {
		int i = design_find_part(b, a->parts[j].id);
		if (i < 0 || b->parts[i].type != a->parts[j].type)
			only_in(&w, &a->parts[j], DIFF_PART_ONLY_A);
	}
	operations(&w, a, b);
	inertia(&w, a, b);
	return w.count;
}
