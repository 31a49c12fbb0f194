/*
 * `predict`: predict, observe, explain. A mission's step asks which way a
 * figure will move, or what it will be; the player answers with
 * `predict`, never at a prompt that would block a pipe. The answer is kept
 * with the figure as it was and whether it had been shown since the step
 * began; `predict` alone, the debrief, the progress file and the hand-in
 * set it beside what happened.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cjson/cJSON.h>

#include "../mission/require.h"
#include "commands.h"

/* The figure's value in the player's units, and what a number typed in
 * them is in SI. */
static double typed_to_si(struct session *s, enum req_figure f, double typed)
{
	const char *unit;
	double k = report_factor_in(s, cmd_figure_qty(f), &unit);

	return k != 0.0 ? typed / k : typed;
}

/* "up", "down" or "the same": how `before` became `now`, as the player
 * sees them (the same when both round to the same shown value). */
static int moved(struct session *s, enum req_figure f, double before,
    double now)
{
	char a[64], b[64];

	report_format_in(s, before, cmd_figure_qty(f), a, sizeof a);
	report_format_in(s, now, cmd_figure_qty(f), b, sizeof b);
	if (strcmp(a, b) == 0)
		return 0;
	return now > before ? 1 : -1;
}

static const char *direction_words(int d)
{
	return d > 0 ? "go up" : d < 0 ? "go down" : "stay the same";
}

bool cmd_prediction_right(struct session *s, const struct prediction *p,
    double now)
{
	if (!isfinite(now))
		return false;
	if (p->value)
		return fabs(p->guess - now) <= p->tolerance * fabs(now);
	return isfinite(p->before) && moved(s, p->figure, p->before, now) ==
	    p->direction;
}

/* What happened, against what was said. */
static const char *outcome_words(struct session *s,
    const struct prediction *p, double now)
{
	static const char *const went[] = { "it went down", "it stayed the same",
		"it went up" };

	if (!isfinite(now) || (!p->value && !isfinite(p->before)))
		return "it cannot be judged";
	if (cmd_prediction_right(s, p, now))
		return p->value ? "within it, as you said" : "as you said";
	return p->value ? "outside it" :
	    went[moved(s, p->figure, p->before, now) + 1];
}

void cmd_prediction_words(struct session *s, const struct prediction *p,
    double now, const char *now_is, char *buf, size_t size)
{
	enum qty q = cmd_figure_qty(p->figure);
	const char *label = mission_figure_label(p->figure);
	const char *seen = p->seen ? " (after it was shown)" : "";
	char said[160], at[64] = "not found", v[64];

	if (isfinite(now))
		report_format_in(s, now, q, at, sizeof at);
	if (p->value) {
		report_format_in(s, p->guess, q, v, sizeof v);
		snprintf(said, sizeof said, "be %s, within %.0f %%", v,
		    100.0 * p->tolerance);
	} else {
		report_format_in(s, p->before, q, v, sizeof v);
		snprintf(said, sizeof said, "%s, from %s",
		    direction_words(p->direction), v);
	}
	snprintf(buf, size, "you said the %s would %s%s; %s %s: %s", label, said,
	    seen, now_is, at, outcome_words(s, p, now));
}

int cmd_predictions_now(struct session *s, const struct design *d,
    double *now)
{
	enum req_figure f[SESSION_PREDICTIONS_MAX];
	int n = session_prediction_count(s), right = 0;

	for (int i = 0; i < n; i++)
		f[i] = (enum req_figure)session_prediction(s, i)->figure;
	cmd_figures_now(s, d, f, n, now);
	for (int i = 0; i < n; i++)
		right += cmd_prediction_right(s, session_prediction(s, i), now[i]);
	return right;
}

struct cJSON *cmd_predictions_json(struct session *s, const double *now)
{
	cJSON *list = cJSON_CreateArray();

	for (int i = 0; i < session_prediction_count(s); i++) {
		const struct prediction *p = session_prediction(s, i);
		cJSON *o = cJSON_CreateObject();
		cJSON_AddNumberToObject(o, "step", p->step + 1);
		cJSON_AddStringToObject(o, "figure", mission_figure_key(p->figure));
		cJSON_AddStringToObject(o, "kind", p->value ? "value" : "direction");
		if (p->value) {
			cJSON_AddNumberToObject(o, "said", p->guess);
			cJSON_AddNumberToObject(o, "tolerance", p->tolerance);
		} else
			cJSON_AddStringToObject(o, "said", p->direction > 0 ? "up" :
			    p->direction < 0 ? "down" : "same");
		cJSON_AddItemToObject(o, "before", cmd_json_number(p->before));
		cJSON_AddItemToObject(o, "now", cmd_json_number(now[i]));
		cJSON_AddBoolToObject(o, "right", cmd_prediction_right(s, p,
		    now[i]));
		cJSON_AddBoolToObject(o, "seen_before", p->seen);
		cJSON_AddNumberToObject(o, "at", (double)p->at);
		cJSON_AddItemToArray(list, o);
	}
	return list;
}

/* `predict` alone: each prediction beside the figure now. */
static enum cmd_status list_predictions(struct session *s)
{
	const struct mission *m = session_mission(s);
	struct report *r;
	char title[DESIGN_NAME_SIZE + 96], label[32], line[800];
	double now[SESSION_PREDICTIONS_MAX];

	if (m == NULL || session_prediction_count(s) == 0) {
		session_printf(s, "No predictions yet: a mission's step asks for one "
		    "when it wants one, and 'predict up', 'predict down', 'predict "
		    "same' or 'predict NUMBER' answers it.");
		return CMD_OK;
	}
	snprintf(title, sizeof title, "Your predictions in %s, beside the "
	    "figures now:", m->title);
	r = report_begin(s, title);
	cmd_predictions_now(s, session_design(s), now);
	for (int i = 0; i < session_prediction_count(s); i++) {
		const struct prediction *p = session_prediction(s, i);
		snprintf(label, sizeof label, "step %d", p->step + 1);
		cmd_prediction_words(s, p, now[i], "it is", line, sizeof line);
		report_note(r, label, line);
	}
	report_json(r, "predictions", cmd_predictions_json(s, now));
	return report_end(r);
}

/* The step's question in words, for an answer of the wrong kind. */
static void say_expected(struct session *s, const struct mission_predict *q)
{
	const char *unit;

	report_factor_in(s, cmd_figure_qty(q->figure), &unit);
	if (q->value)
		session_errorf(s, "this step asks what the %s will be: 'predict "
		    "NUMBER', in %s", mission_figure_label(q->figure),
		    unit[0] ? report_unit(s, unit) : "its own terms");
	else
		session_errorf(s, "this step asks which way the %s will move: "
		    "'predict up', 'predict down' or 'predict same'",
		    mission_figure_label(q->figure));
}

enum cmd_status cmd_predict(struct session *s, const struct cmd_call *c)
{
	const struct mission *m = session_mission(s);
	const struct mission_predict *q;
	struct prediction p;
	const char *word = c->argc > 1 ? c->argv[1] : NULL;
	int step = session_mission_step(s);
	char before[64], said[64], *end;

	if (word == NULL)
		return list_predictions(s);
	if (m == NULL || step >= m->n_steps || !m->steps[step].predict.asked) {
		session_errorf(s, "nothing to predict now: a mission's step asks "
		    "for a prediction when it wants one ('predict' alone lists "
		    "yours)");
		return CMD_ERROR;
	}
	q = &m->steps[step].predict;
	memset(&p, 0, sizeof p);
	p.step = step;
	p.figure = (int)q->figure;
	p.value = q->value;
	p.tolerance = q->tolerance;
	p.guess = NAN;
	p.seen = session_was_shown(s, mission_figure_key(q->figure));
	p.at = (long long)time(NULL);
	p.before = cmd_figure_now(s, session_design(s), q->figure);
	if (!q->value) {
		if (strcmp(word, "up") == 0)
			p.direction = 1;
		else if (strcmp(word, "down") == 0)
			p.direction = -1;
		else if (strcmp(word, "same") == 0)
			p.direction = 0;
		else {
			say_expected(s, q);
			return CMD_USAGE;
		}
	} else {
		double v = strtod(word, &end);
		if (end == word || *end != '\0' || !isfinite(v)) {
			say_expected(s, q);
			return CMD_USAGE;
		}
		p.guess = typed_to_si(s, q->figure, v);
	}
	session_add_prediction(s, &p);
	report_format_in(s, p.before, cmd_figure_qty(q->figure), before,
	    sizeof before);
	if (q->value) {
		report_format_in(s, p.guess, cmd_figure_qty(q->figure), said,
		    sizeof said);
		session_printf(s, "Noted: the %s will be %s, within %.0f %%. "
		    "'predict' alone sets it beside what happens.",
		    mission_figure_label(q->figure), said, 100.0 * q->tolerance);
	} else
		session_printf(s, "Noted: the %s will %s, from %s now. 'predict' "
		    "alone sets it beside what happens.",
		    mission_figure_label(q->figure), direction_words(p.direction),
		    before);
	session_emit(s, EVENT_PREDICTED, 0.0, "predicted");
	return CMD_OK;
}
