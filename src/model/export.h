/*
 * A design written for the tools a student meets next: AVL's geometry and
 * mass files, as AVL's own documentation (avl_doc.txt) defines them, and
 * XFLR5's plane XML. The writers take the design and the airplane the
 * physics made of it, so the file holds the geometry rbt flies; each
 * writes to a stream the caller owns (the command saves it atomically).
 */
#ifndef RBT_EXPORT_H
#define RBT_EXPORT_H

#include <stdbool.h>
#include <stdio.h>

#include "design.h"

/* Sections AVL's NACA keyword cannot name (5-digit ones): their codes,
 * for coordinate files written beside the geometry (AFILE). */
#define EXPORT_AFILES_MAX 16
struct export_afiles {
	int n;
	char code[EXPORT_AFILES_MAX][DESIGN_NACA_SIZE];
};

/* The reference values of the file's header, from rbt's figures: the
 * wing's area, mean aerodynamic chord and span, the centre of mass, the
 * zero-lift drag coefficient at cruise. */
struct export_reference {
	double s_ref_m2, c_ref_m, b_ref_m;
	double cg_m[3];
	double cd0;
};

/* AVL's geometry file of design d (a, map: from design_to_airplane()):
 * each panel of each lifting surface its own SURFACE of the part's
 * COMPONENT, mirrored by YDUPLICATE where symmetric, with its flap,
 * aileron, elevator and rudder where the physics puts them; the bodies
 * are left out (AVL's slender bodies are not rbt's). The name of a
 * section file is "PREFIX-nacaCODE.dat", listed in afiles. */
void export_avl(FILE *f, const struct design *d, const struct airplane_def *a,
    const struct design_map *map, const struct export_reference *ref,
    const char *afile_prefix, struct export_afiles *afiles);

/* AVL's mass file: each part at its centre of mass with its own
 * inertias, the load that brings it to its mass (a->load), and a line of
 * no mass that carries what the total inertias rbt uses (stated ones
 * included) differ from the items' sum, so AVL's totals are rbt's. */
void export_avl_mass(FILE *f, const struct design *d,
    const struct airplane_def *a);

/* XFLR5 6's plane XML (the "explane" its XMLPlaneWriter writes): each
 * lifting part a wing of its type (main wing, elevator, fin...) with
 * its sections, tilt and structural mass; every other mass a point mass
 * (the fuselage too: it is left out as a shape). Its sections name
 * foils "NACA CODE", which XFLR5 makes or opens from export_section()'s
 * files. XFLR5's wings are symmetric: an asymmetric part's right side is
 * written. */
void export_xflr5(FILE *f, const struct design *d,
    const struct airplane_def *a, const struct design_map *map);

/* A section's coordinates in XFOIL's format (its name, then x y from the
 * trailing edge over the top and back), as AFILE reads them. */
void export_section(FILE *f, const char *code);

#endif
