/*
 * A flight the player is flying: the simulator, the design it flies, the
 * climb and level-off helper, what has happened so far (for the debrief),
 * and the events a step can bring (lift-off, stall warning, touchdown, the
 * end), said in sentences. Time moves only when a command moves it, at the
 * simulator's fixed step, so a flight replays exactly.
 */
#ifndef RBT_FLIGHTRUN_H
#define RBT_FLIGHTRUN_H

#include <stdbool.h>
#include <stddef.h>

#include "../mission/mission.h"
#include "../model/design.h"
#include "../physics/flight.h"
#include "../physics/perf.h"
#include "../physics/pilot.h"
#include "session.h"

#define FLIGHTRUN_SAMPLES_MAX 2048
#define FLIGHTRUN_SAMPLE_S 0.5
/* How long a stall or its warning must stay away before its end is said. */
#define FLIGHTRUN_ALL_CLEAR_S 2.0

struct flight_run {
	struct flight_sim sim;
	struct design design;        /* as it was when the tag was pulled */
	/* The conditions it was flown at (the session's when the tag was
	 * pulled, and the flight's own field, day and wind): the debrief
	 * predicts at these. */
	struct perf_conditions conditions;
	char mass_asked[24];         /* session_conditions' mass then */
	struct pilot_plan plan;
	struct session *session;     /* whose units its events speak in (NULL:
	                              * metric) */
	bool helper;                 /* the helper flies (pilot_fly()) */
	bool glider;                 /* launched in the air, no engine */
	/* What has happened, for the debrief. */
	double max_altitude_m, max_airspeed_mps, max_load, min_load;
	double liftoff_x_m, liftoff_t_s;
	double fuel_out_t_s, fuel_out_x_m;   /* when and where it ran dry */
	const char *ran_dry;         /* "fuel" or "battery", once it has */
	bool liftoff_seen, touchdown_seen, fuel_out_seen;
	double clear_since_contact_m;  /* highest above the field since the
	                                * wheels last touched */
	/* The wheels after lift-off: when they last touched and last left
	 * the ground, the contacts since the last line about them, whether
	 * the roll and the leaving have been said, and since when it has been
	 * rolling faster than flying speed. */
	double contact_t_s, left_t_s;
	bool cleared_runway;         /* TOUCHDOWN_HEIGHT_M above it once */
	int contacts;
	bool rolling_said, left_said, fast_roll_said;
	/* The design's limit speeds (equivalent airspeed, 0 none) and
	 * whether the flight is past each now, said once each time. */
	double vfe_eas_mps, vmo_eas_mps;
	bool vfe_said, vmo_said;
	double fast_roll_since_t_s;    /* < 0 when it is not */
	/* The stall and its warning as said, and when each was last on. */
	bool stall_said, warning_said;
	double stall_clear_t_s, warning_clear_t_s;
	struct flight_state last;    /* the state before the last step */
	/* The flight's history for the debrief's plots: a sample every
	 * FLIGHTRUN_SAMPLE_S, the oldest dropped two by two to make room. */
	int n_samples;
	double sample_every_s;
	double t_s[FLIGHTRUN_SAMPLES_MAX], height_m[FLIGHTRUN_SAMPLES_MAX];
	double airspeed_mps[FLIGHTRUN_SAMPLES_MAX];
	double alpha_rad[FLIGHTRUN_SAMPLES_MAX];
	double x_m[FLIGHTRUN_SAMPLES_MAX];      /* along the ground track */
	/* For a face that runs in real time: held, and how many times faster
	 * than real time (the physics step stays the same). */
	bool paused;
	double warp;
	/* Each of the mission's requirements decided in flight, said once. */
	bool verdict_said[MISSION_REQUIREMENTS_MAX];
	/* The flaps as last set, and when and how fast they last moved: for
	 * the ending's cause. */
	double flaps_last, flaps_moved_t_s, flaps_moved_mps;
};

/* What ends an advance early. */
enum flightrun_until {
	UNTIL_TIME,        /* only the time asked for */
	UNTIL_LIFTOFF,
	UNTIL_LANDED,      /* on the ground again, or the end */
	UNTIL_STALL,       /* the stall warning */
	UNTIL_ALTITUDE,    /* passing an altitude, up or down */
	UNTIL_SPEED,       /* passing an airspeed */
};

typedef void (*flightrun_event_fn)(void *user, enum session_event_kind kind,
    double t_s, const char *text);

/* Starts the flight of design d (as airplane a) from start; NULL with why
 * in err when the simulator cannot (free it with flightrun_free()). */
struct flight_run *flightrun_start(const struct design *d,
    const struct airplane_def *a, const struct clmax_table *table,
    const struct flight_start *start, char *err, size_t err_size);
void flightrun_free(struct flight_run *r);

/* Flies up to seconds more, or until the condition (value: the altitude,
 * m, or speed, m/s) or the end of the flight; says each event on the way.
 * Returns whether the condition was met (true for UNTIL_TIME when the time
 * was flown). */
bool flightrun_advance(struct flight_run *r, double seconds,
    enum flightrun_until until, double value, flightrun_event_fn event,
    void *user);

/* How this flight judges requirement q: FLOWN_ELSEWHERE when it cannot
 * (not a figure judged in flight, the hands-off bank being flown on its
 * own, or not at q's field and day in calm air), FLOWN_UNDECIDED while it
 * has not decided, else met or failed, with *value the figure flown (m,
 * s; NAN when the flight ended first) and why in words ("takeoff: the
 * ground roll 257 m, needs at most 300"). */
enum flown_verdict {
	FLOWN_ELSEWHERE, FLOWN_UNDECIDED, FLOWN_MET, FLOWN_FAILED
};
enum flown_verdict flightrun_requirement(const struct flight_run *r,
    const struct requirement *q, double *value, char *why, size_t size);

/* The next of mission m's requirements this flight has decided and not
 * yet said, marked said: its verdict (FLOWN_MET or FLOWN_FAILED) and why,
 * or FLOWN_UNDECIDED when there is none. Each face says them as they
 * come. */
enum flown_verdict flightrun_next_verdict(struct flight_run *r,
    const struct mission *m, char *why, size_t size);

/* Why a flight ended, in a sentence ("crashed: it hit the ground sinking at
 * 4.2 m/s ..."), in session ses's units (metric when NULL); for a running
 * flight, "still flying". */
const char *flightrun_end_reason(const struct session *ses,
    const struct flight_state *s, char *buf, size_t size);

/* The same for a flight flown, with what led to it: "landed and rolled to
 * a stop, the fuel out since 3 h 12 min, 512 km from the start". */
const char *flightrun_ending(const struct flight_run *r, char *buf,
    size_t size);

/* What led to the ending, in words with the command or figure behind it
 * (an overstress from flaps lowered too fast, from the pitch helper
 * pulling in a steep bank, from a pull above the manoeuvring speed; a
 * crash's sink, bank or pitch and what would have softened it); an empty
 * string when the ending needs none. buf is returned. */
/* The slip ball in words: centred within FLIGHTRUN_BALL_CENTRED of a g,
 * else which side it lies to and the pedal that centres it. */
#define FLIGHTRUN_BALL_CENTRED 0.01
const char *flightrun_ball_words(double slip_ball);

const char *flightrun_ending_cause(const struct flight_run *r, char *buf,
    size_t size);

#endif
