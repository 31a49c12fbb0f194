/* The stability derivatives' names and places: see derivatives.h. */
#include "derivatives.h"

#include <string.h>

#define LS(field) offsetof(struct lattice_stability, field), 0
#define SR(field) DERIVATIVE_IN_STAB, offsetof(struct stab_result, field)

static const struct derivative_row rows[] = {
	{ "side_force_beta_per_rad", "C_Y_beta, side force with sideslip",
	  LS(cy_beta) },
	{ "roll_moment_beta_per_rad", "C_l_beta, roll with sideslip "
	  "(below 0: levels the wings)", LS(cl_beta) },
	{ "yaw_moment_beta_per_rad", "C_n_beta, yaw with sideslip "
	  "(above 0: weathercock)", LS(cn_beta) },
	{ "roll_damping_per_rad", "C_l_p, roll damping", LS(cl_p) },
	{ "yaw_moment_roll_rate_per_rad", "C_n_p, yaw with roll rate",
	  LS(cn_p) },
	{ "side_force_roll_rate_per_rad", "C_Y_p, side force with roll rate",
	  LS(cy_p) },
	{ "yaw_damping_per_rad", "C_n_r, yaw damping", LS(cn_r) },
	{ "roll_moment_yaw_rate_per_rad", "C_l_r, roll with yaw rate",
	  LS(cl_r) },
	{ "side_force_yaw_rate_per_rad", "C_Y_r, side force with yaw rate",
	  LS(cy_r) },
	{ "pitch_damping_per_rad", "C_m_q, pitch damping", LS(cm_q) },
	{ "lift_pitch_rate_per_rad", "C_L_q, lift with pitch rate",
	  LS(cl_q_lift) },
	{ "aileron_roll_per_rad", "C_l_da, roll per radian of aileron",
	  LS(cl_da) },
	{ "aileron_adverse_yaw_per_rad", "C_n_da, yaw per radian of aileron "
	  "(below 0: adverse)", LS(cn_da) },
	{ "rudder_yaw_per_rad", "C_n_dr, yaw per radian of rudder", LS(cn_dr) },
	{ "rudder_side_force_per_rad", "C_Y_dr, the rudder's side force",
	  LS(cy_dr) },
	{ "rudder_roll_per_rad", "C_l_dr, the rudder's roll", LS(cl_dr) },
	{ "lift_alphadot_per_rad", "C_L_alphadot, the downwash's lag",
	  SR(cl_alphadot_per_rad) },
	{ "pitch_moment_alphadot_per_rad", "C_m_alphadot, the downwash's lag",
	  SR(cm_alphadot_per_rad) },
	{ "elevator_lift_per_rad", "C_L_de, lift per radian of elevator",
	  SR(cl_elevator_per_rad) },
	{ "elevator_pitch_per_rad", "C_m_de, pitch per radian of elevator",
	  SR(cm_elevator_per_rad) },
};

const struct derivative_row *derivative_rows(size_t *n)
{
	*n = sizeof rows / sizeof rows[0];
	return rows;
}

const struct derivative_row *derivative_row_of(const char *key)
{
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++)
		if (strcmp(rows[i].key, key) == 0)
			return &rows[i];
	return NULL;
}

double derivative_value(const struct derivative_row *row,
    const struct perf_figures *f)
{
	double v;

	if (row->at != DERIVATIVE_IN_STAB)
		memcpy(&v, (const char *)&f->derivatives + row->at, sizeof v);
	else
		memcpy(&v, (const char *)&f->stability + row->stab_at, sizeof v);
	return v;
}
