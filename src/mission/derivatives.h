/*
 * The stability derivatives the figures carry, as every face names them:
 * their keys in `analyze --json`, their labels in `figures stability`,
 * and where each value is in the performance figures. `figures` and
 * `why` read the one table, so a derivative is named the same in both.
 */
#ifndef RBT_DERIVATIVES_H
#define RBT_DERIVATIVES_H

#include <stddef.h>

#include "../physics/perf.h"

#define DERIVATIVE_IN_STAB ((size_t)-1)

struct derivative_row {
	const char *key, *label;
	/* Its offset in struct lattice_stability (perf_figures.derivatives),
	 * or DERIVATIVE_IN_STAB and its offset in struct stab_result
	 * (perf_figures.stability). */
	size_t at, stab_at;
};

/* Every row, in the order `figures stability` shows them; n gets how
 * many. */
const struct derivative_row *derivative_rows(size_t *n);

/* The row of a key, or NULL. */
const struct derivative_row *derivative_row_of(const char *key);

/* Its value in figures f. */
double derivative_value(const struct derivative_row *row,
    const struct perf_figures *f);

#endif
