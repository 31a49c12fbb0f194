/*
 * Command lookup and dispatch: see command.h. The handlers live in
 * cmd_*.c files, one per group of commands; the table is built here.
 */
#include "command.h"

#include <stdio.h>
#include <string.h>

#include "../model/catalog.h"
#include "../model/design.h"
#include "../model/names.h"
#include "../model/sanitize.h"
#include "../model/words.h"
#include "../mission/mission.h"
#include "../physics/airfoil.h"
#include "../physics/atmo.h"
#include "../physics/flight.h"
#include "commands.h"
#include "recovery.h"

_Static_assert(WORDS_MAX <= CMD_ARGS_MAX, "a line's words fit a call");

static const struct cmd_option common_options[] = {
	{ "json", NULL, false, 0, 0, "", "answer with one JSON document, in SI "
	  "units (keys end in their unit)" },
	{ "units", "metric|aviation", true, 0, 0, "", "units of text answers: "
	  "metric (m, m/s, kg, kW) or aviation (ft, kt, lb, hp)" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option atmosphere_options[] = {
	{ "isa-dt", "K", false, ATMO_ISA_OFFSET_MIN_K, ATMO_ISA_OFFSET_MAX_K, "K",
	  "a day this much hotter (or colder, negative) than standard" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option airfoil_options[] = {
	{ "points", "N", false, AIRFOIL_POINTS_MIN, AIRFOIL_POINTS_MAX, "",
	  "how many surface points (default 161)" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option section_options[] = {
	{ "re", "REYNOLDS", false, 1e4, 1e8, "",
	  "Reynolds number for the maximum lift coefficient and the drag "
	  "bucket (default 3000000)" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

/* The conditions of a figure, the same for every command that gives one
 * (analyze, figures, why, plot); each wins over the session's
 * `conditions` for that command. */
#define FIGURE_CONDITION_OPTIONS \
	{ "alt", "M", false, 0.0, 15000.0, "m", \
	  "cruise altitude for range, cruise C_L and Mach (default: the " \
	  "session's conditions, else the design's, else 2000)" }, \
	{ "speed", "V", false, 0.0, 300.0, "m/s", \
	  "cruise true airspeed (default: the best-range speed)" }, \
	{ "isa-dt", "K", false, ATMO_ISA_OFFSET_MIN_K, ATMO_ISA_OFFSET_MAX_K, \
	  "K", "a day this much hotter (or colder) than standard (default: " \
	  "the session's conditions)" }, \
	{ "field", "M", false, -400.0, 5000.0, "m", \
	  "airfield elevation for takeoff, climb and stall (default: the " \
	  "session's conditions, sea level)" }, \
	{ "wind", "V", false, 0.0, 20.0, "m/s", \
	  "a steady wind over the field (default: the session's, none)" }, \
	{ "wind-from", "DEG", false, -180.0, 180.0, "deg", "where the wind " \
	  "blows from, from the runway's heading: 0 into the nose, 90 from " \
	  "the right, 180 from behind (default 0)" }, \
	{ "surface", "clean|rough", true, 0, 0, "", "the wing's surface: " \
	  "laminar where it can be, or turbulent from the leading edge " \
	  "(bugs, rain); default the design's operations" }, \
	{ "mass", "design|max|KG", true, 0, 0, "", "the mass of the " \
	  "figures: the parts' as loaded (design), the maximum takeoff mass " \
	  "(max, the default where the design states one) or this many " \
	  "kilograms" }

static const struct cmd_option why_options[] = {
	FIGURE_CONDITION_OPTIONS,
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option analyze_options[] = {
	FIGURE_CONDITION_OPTIONS,
	{ "polar", NULL, false, 0, 0, "", "also list the trimmed drag polar" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option compare_options[] = {
	FIGURE_CONDITION_OPTIONS,
	{ "all", NULL, false, 0, 0, "", "list every figure, also those that "
	  "are the same as shown" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option export_options[] = {
	{ "to", "PATH", true, 0, 0, "", "write PATH.avl and PATH.mass (and "
	  "PATH-nacaCODE.dat for each 5-digit section), or PATH.xml and a "
	  "PATH-nacaCODE.dat for each section, instead of the design's name "
	  "in your exports folder; a file there that rbt did not write is "
	  "never replaced" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option mission_options[] = {
	{ "csv", NULL, false, 0, 0, "", "for 'mission grade': RFC 4180 CSV, a "
	  "header row, then one row per design and requirement (file, login, "
	  "design, mission, requirement, value in SI, low, high, met, error, "
	  "rbt version, time)" },
	{ "setup", NULL, false, 0, 0, "", "for 'mission handin': make FOLDER "
	  "the class's drop folder (mode 1733: students add, none lists)" },
	{ "group", "GROUP", true, 0, 0, "", "for 'mission handin --setup': "
	  "only this group may hand in (mode 3730)" },
	{ "rank", "REQUIREMENT", true, 0, 0, "", "for 'mission report': each "
	  "mission's students in order of their best value of this requirement "
	  "(its id or its figure), best first: a leaderboard" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option simulate_options[] = {
	{ "throttle", "P", false, 0.0, 100.0, "%",
	  "throttle for the climb, percent (default 100)" },
	{ "pitch", "DEG", false, -10.0, 25.0, "deg",
	  "pitch attitude the autopilot holds after lift-off (default 8)" },
	{ "duration", "S", false, 1.0, 36000.0, "s",
	  "how long to fly at most (default 600)" },
	{ "alt", "M", false, 0.0, 15000.0, "m",
	  "level off at this altitude (default: keep climbing)" },
	{ "field", "M", false, -400.0, 5000.0, "m", "airfield elevation" },
	{ "isa-dt", "K", false, ATMO_ISA_OFFSET_MIN_K, ATMO_ISA_OFFSET_MAX_K, "K",
	  "a day this much hotter (or colder) than standard" },
	{ "wind", "V", false, 0.0, 20.0, "m/s",
	  "a steady wind over the field (default none)" },
	{ "wind-from", "DEG", false, -180.0, 180.0, "deg", "where the wind "
	  "blows from, from the runway's heading: 0 into the nose, 90 from the "
	  "right, 180 from behind (default 0)" },
	{ "trace", "FILE.csv", true, 0, 0, "",
	  "write the flight, one line per 0.1 s, as CSV" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option set_options[] = {
	{ "panel", "N|all", true, 0, 0, "",
	  "which panel of a wing or tail, from 1 at the root (default all)" },
	{ "side", "left|right|both", true, 0, 0, "",
	  "one side only, which makes the surface asymmetric (default both)" },
	{ "together", NULL, false, 0, 0, "", "with --panel all: move every "
	  "panel together, keeping their differences: VALUE is the total "
	  "span (the panels' spans scale), the first panel's root chord (the "
	  "chords scale) or the first panel's value (the others shift by as "
	  "much)" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option save_options[] = {
	{ "replace", NULL, false, 0, 0, "", "replace what is there even when it "
	  "holds another design, is not a design, is read-only, is another "
	  "user's or has other links" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option until_options[] = {
	{ "max", "S", false, FLIGHT_DT_S, 3600.0, "s",
	  "wait at most this long (default 600)" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option fly_options[] = {
	{ "check", NULL, false, 0, 0, "", "only the preflight warnings; the "
	  "tag stays on" },
	{ "field", "M", false, -400.0, 5000.0, "m", "airfield elevation "
	  "(default: the mission's, else sea level)" },
	{ "isa-dt", "K", false, ATMO_ISA_OFFSET_MIN_K, ATMO_ISA_OFFSET_MAX_K, "K",
	  "a day this much hotter than standard (default: the mission's, "
	  "else 0)" },
	{ "wind", "V", false, 0.0, 20.0, "m/s",
	  "a steady wind over the field (default none)" },
	{ "wind-from", "DEG", false, -180.0, 180.0, "deg", "where the wind "
	  "blows from, from the runway's heading: 0 into the nose, 90 from the "
	  "right, 180 from behind (default 0)" },
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_option plot_options[] = {
	{ "describe", NULL, false, 0, 0, "", "say it in words instead" },
	{ "width", "COLUMNS", false, 30, 200, "", "how wide to draw it "
	  "(default 78, or the page's width in the full-screen hangar)" },
	{ "height", "ROWS", false, 10, 60, "", "how tall to draw it (default "
	  "20)" },
	{ "re", "REYNOLDS", false, 1e4, 1e8, "", "for 'plot section': the "
	  "Reynolds number (default 3000000)" },
	{ "flaps", "up|takeoff|landing", true, 0, 0, "", "for 'plot "
	  "spanload': the flaps at the conditions' takeoff or landing "
	  "setting, the stall with them beside the clean one (default up)" },
	FIGURE_CONDITION_OPTIONS,
	{ NULL, NULL, false, 0, 0, NULL, NULL },
};

static const struct cmd_entry table[] = {
	{ "help", "[COMMAND]",
	  "the commands, or one command in full",
	  "Lists the commands, or explains one command and its options.",
	  0, 1, cmd_help, NULL, CMD_ARG_COMMAND, CMD_ARG_NONE,
	  "the game" },
	{ "new", "[NAME]",
	  "start an empty design",
	  "Starts a new, empty design (called Untitled without a NAME) to add "
	  "parts to.",
	  0, 1, cmd_new, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "designing" },
	{ "open", "DESIGN",
	  "open a design to edit",
	  "Opens a design file, one of yours by name, or a starter (trainer, "
	  "sailplane, bizjet, drone) as a copy to edit.",
	  1, 1, cmd_open, NULL, CMD_ARG_DESIGN, CMD_ARG_NONE,
	  "designing" },
	{ "save", "[NAME|PATH]",
	  "save the design",
	  "Saves the design where it came from, or under NAME in your designs "
	  "folder ($XDG_DATA_HOME/rbt/designs), or to PATH; without either, "
	  "under its own name made a file name (lower case, letters and "
	  "digits, the rest '-'). The old file is replaced whole or not at "
	  "all, and only when it holds this same design: another design, a "
	  "file that is not a design, a read-only file, another user's or one "
	  "with other hard links is refused unless --replace is given. A link "
	  "is followed only between your own files, never in a folder others "
	  "can write.",
	  0, 1, cmd_save, save_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "designing" },
	{ "recover", "[N|list|discard [N|all]]",
	  "open a design kept unsaved when the game stopped",
	  "When the game is stopped from outside (the SSH link drops, the "
	  "window closes, SIGTERM), a design with unsaved changes is kept in "
	  "$XDG_STATE_HOME/rbt/recovery and offered at the next start. "
	  "'recover' opens the newest as it was, still unsaved, with its "
	  "mission; 'recover N' the Nth of 'recover list'; 'recover discard' "
	  "drops the newest (or N, or all). A kept design stays until it is "
	  "saved or dropped.",
	  0, 2, cmd_recover, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "designing" },
	{ "design", "",
	  "what the open design holds",
	  "The open design: its name, file, and every part with its id, type, "
	  "position and mass.",
	  0, 0, cmd_design, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "designing" },
	{ "add", "CATALOG_ID",
	  "add a catalog part to the design",
	  "Adds a part (or a set, like a tail) from the catalog to the design; "
	  "'parts' lists them. Its id in the design is said back.",
	  1, 1, cmd_add, NULL, CMD_ARG_PART, CMD_ARG_NONE,
	  "designing" },
	{ "remove", "PART",
	  "remove a part from the design",
	  "Removes the part with that id from the design.",
	  1, 1, cmd_remove, NULL, CMD_ARG_DESIGN_PART, CMD_ARG_NONE,
	  "designing" },
	{ "move", "PART DX_M [DY_M [DZ_M]]",
	  "move a part",
	  "Moves a part by DX metres aft (negative: forward), DY to the right "
	  "and DZ up.",
	  2, 4, cmd_move, NULL, CMD_ARG_DESIGN_PART, CMD_ARG_NONE,
	  "designing" },
	{ "rotate", "PART DEGREES",
	  "rotate a wing, tail or engine",
	  "Turns a wing, tail or canard (its incidence) or an engine (its "
	  "thrust line) by DEGREES, positive nose up.",
	  2, 2, cmd_rotate, NULL, CMD_ARG_DESIGN_PART, CMD_ARG_NONE,
	  "designing" },
	{ "inertia", "[IXX IYY IZZ [IXZ]|estimate]",
	  "the design's moments of inertia",
	  "Without numbers, shows the moments of inertia that fly (about the "
	  "centre of mass, kg m2, x forward and z down) beside the estimate "
	  "from the parts. With them, states measured ones in their place (a "
	  "swing test's, a handbook's): each above 0 and no more than the "
	  "other two together, IXZ (default 0) below the root of IXX times "
	  "IZZ. 'inertia estimate' goes back to the parts'. They are kept as "
	  "the fuel burns.",
	  0, 4, cmd_inertia, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "designing" },
	{ "operations", "[KEY VALUE|KEY default]",
	  "how the design is flown for its figures",
	  "Without arguments, shows how the design is flown for its figures: "
	  "its cruise altitude (cruise_altitude_m, 0 to 15000 m), takeoff "
	  "flaps and landing flaps (takeoff_flaps_deg, landing_flaps_deg, 0 "
	  "to its kind of flap's travel: 60 degrees plain or split, 40 "
	  "slotted or Fowler, 50 double-slotted) and its maximum operating "
	  "speed (vmo_m_s, "
	  "equivalent airspeed, 10 to 300 m/s: the top speed's limit), the "
	  "flaps' limit speed (vfe_m_s), its surface (surface, clean or "
	  "rough) and its maximum takeoff mass (max_takeoff_mass_kg: the "
	  "figures' and flights' mass, made up by load at the centre of mass), "
	  "each the design's own or the game's default (2000 m, flaps up to "
	  "take off, fully down to land, no VMO or VFE, clean, the parts' "
	  "mass). With a key and a value, the design states it; 'default' "
	  "gives it back to the game. analyze, why, plot, the hangar's figures "
	  "and missions use them; the flight starts with the takeoff flaps "
	  "set.",
	  0, 2, cmd_operations, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "designing" },
	{ "set", "PART PARAMETER VALUE",
	  "set a parameter of a part",
	  "Sets one parameter of a part: a number within its range (span_m, "
	  "sweep_deg, mass_kg...; the unit may be left off: 'set wing span "
	  "5.2'), or naca, flap, name, nose_shape, tail_shape, fixed_pitch, "
	  "retractable. 'show PART' lists them with their ranges.",
	  3, 3, cmd_set, set_options, CMD_ARG_DESIGN_PART,
	  CMD_ARG_PARAMETER,
	  "designing" },
	{ "show", "PART [PARAMETER]",
	  "a part's parameters and ranges",
	  "Every parameter of a part with its value, unit and range, or one "
	  "with what it does.",
	  1, 2, cmd_show, NULL, CMD_ARG_DESIGN_PART, CMD_ARG_PARAMETER,
	  "designing" },
	{ "undo", "", "take back the last change",
	  "Takes back the last change to the design (up to 32).",
	  0, 0, cmd_undo, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "designing" },
	{ "redo", "", "put back what undo took",
	  "Puts back the change the last undo took back.",
	  0, 0, cmd_redo, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "designing" },
	{ "mission", "list|start ID|resume ID|briefing|requirements|changes|"
	  "hint|submit|retry|progress|check FILE...|figures|"
	  "grade MISSION FILE...|handin FOLDER|report FOLDER",
	  "play, check and grade missions",
	  "The missions: list them, start one (its flawed design opens), hear "
	  "the briefing, see each requirement's state and what you may change "
	  "(with the budget, if any), get T.B.D.'s hint, "
	  "submit (your progress and design are kept), start over, or resume "
	  "with your last design. For teachers: check that mission files can "
	  "be failed and passed, list the figures a requirement may name, and "
	  "grade a class: 'grade MISSION' with design "
	  "files or folders of them (each folder's .json files in name order), "
	  "each design a row even when it does not load, as text, --json or "
	  "--csv; the status is 1 when a design could not be graded. 'handin "
	  "FOLDER' hands the open mission design and its record in to a "
	  "class's drop folder, which the teacher makes with 'handin --setup "
	  "FOLDER' (--group G for a class group); 'report FOLDER' copies what "
	  "is there into the teacher's own folder, grades each again and shows "
	  "the class by students and missions (--csv: a row per student, a "
	  "column per mission).",
	  1, CMD_ARGS_MAX - 1, cmd_mission, mission_options, CMD_ARG_NONE,
	  CMD_ARG_NONE, "missions" },
	{ "predict", "[up|down|same|NUMBER]",
	  "say what a change will do, before seeing it",
	  "Answers a mission step that asks for a prediction: which way a "
	  "figure will move (up, down or same), or what it will be (a number, "
	  "in your units). It is kept with the figure as it was and whether it "
	  "had been shown since the step began; 'predict' alone sets each "
	  "prediction beside the figure now, and the debrief, your progress and "
	  "a hand-in keep them.",
	  0, 1, cmd_predict, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "missions" },
	{ "figures", "[GROUP]",
	  "the open design's figures",
	  "Every performance figure of the open design, or one group: mass, "
	  "wing, speeds, cruise, drag, polar, spanload (the wing's local "
	  "lift coefficient strip by strip, from the vortex lattice, against "
	  "each strip's maximum), stability (the stability derivatives at "
	  "the cruise: sideslip, roll, pitch and yaw rates) or modes (the "
	  "short period, phugoid, roll, spiral and dutch roll at the cruise, "
	  "stick fixed, each with what a pilot feels of it).",
	  0, 1, cmd_figures, analyze_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "compare", "A [B]",
	  "two designs side by side",
	  "Every figure of two designs at the same conditions, with the "
	  "difference, then every value that differs between them, part by "
	  "part and panel by panel. A and B are design files or names, or: "
	  "open (the open design), saved (its file as last saved), start (the "
	  "mission's start). With A alone, A against the open design. Lists "
	  "only the figures that differ as shown; --all lists every one.",
	  1, 2, cmd_compare, compare_options, CMD_ARG_DESIGN, CMD_ARG_DESIGN,
	  "looking at it" },
	{ "sensitivity", "[FIGURE] [DESIGN]",
	  "what one step of each parameter does",
	  "What one step of each parameter does to the figures: every "
	  "parameter the mission allows to change (without one, every number "
	  "of the design), stepped as its slider steps (a tenth of the "
	  "mission's range where it sets one), against the figures the "
	  "mission requires (without one, the headline figures), the largest "
	  "first. With FIGURE (a key of 'mission figures'), that figure alone, "
	  "with its rate per unit and its sense in words. With DESIGN (a file "
	  "or a name), that design's every number instead of the open one's. "
	  "Figures a flight would give are their estimates, so the "
	  "differences are smooth.",
	  0, 2, cmd_sensitivity, analyze_options, CMD_ARG_NONE, CMD_ARG_DESIGN,
	  "looking at it" },
	{ "export", "avl|xflr5 [DESIGN]",
	  "a design's files for AVL or XFLR5",
	  "Writes a design (or the open one) for AVL: its geometry file and "
	  "mass file, as AVL's documentation defines them (each panel of each "
	  "wing, tail and fin a SURFACE with its sections, NACA 4-digit by "
	  "name and others as coordinate files beside it, its flap, aileron, "
	  "elevator and rudder; the reference area, chord and span and the "
	  "centre of mass of rbt's figures; each part's mass and inertias); "
	  "or for XFLR5 6: the plane XML its own writer makes (each lifting "
	  "part a wing with its sections, tilt and mass, every other mass a "
	  "point) and each section's coordinates. The fuselage is left out as "
	  "a shape in both. Into your exports folder, or --to PATH.",
	  1, 2, cmd_export, export_options, CMD_ARG_NONE, CMD_ARG_DESIGN,
	  "looking at it" },
	{ "diff", "",
	  "the open design against its saved file",
	  "What 'compare saved' says: the open design's figures against its "
	  "file's as last saved, and every value changed since.",
	  0, 0, cmd_diff, compare_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "conditions", CONDITIONS_USAGE,
	  "field, day, wind, cruise, mass and flaps",
	  "Without arguments, shows the conditions every figure is found at: "
	  "the field's elevation, the day's offset from the standard "
	  "atmosphere, a steady wind over the field (from FROM_DEG off the "
	  "runway's heading, 0 into the nose, 90 from the right), the mass "
	  "(MASS: kilograms, or 'design' for the parts as loaded, 'max' for the "
	  "maximum takeoff mass, the game's where the design states one), the takeoff "
	  "and landing flaps in degrees (the design's unless set) and the "
	  "cruise altitude (the design's own unless set). With one, sets it "
	  "for this session; 'reset' gives back sea level, a standard day, "
	  "calm air and the design's cruise. figures, analyze, why, plot, the "
	  "Now line, the hangar and a flight's start use them (a command's "
	  "own --field or --alt wins for that command); a mission's start "
	  "sets them to where it is judged, and a requirement is always "
	  "judged at its own.",
	  0, 3, cmd_conditions, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "view", "top|side|front|section [DESIGN|PART|CODE]",
	  "draw the airplane, or a part",
	  "Draws the open design (or DESIGN) from above, the side or ahead, "
	  "with its centre of mass (C), neutral point (N) and centre of thrust "
	  "(T) marked; or one PART of it alone (a wing's planform from above, "
	  "its dihedral from ahead, a fuselage from the side); or a wing "
	  "section (its root section, or a NACA CODE). With speech on it says "
	  "it in words instead.",
	  1, 2, cmd_view, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "describe", "[top|side|front|section [DESIGN|PART|CODE]]",
	  "a view in words",
	  "Says in sentences what 'view' draws: sizes, positions, and where the "
	  "centre of mass sits against the neutral point; with no view named, "
	  "the top, side and front views of the open design one after another.",
	  0, 2, cmd_describe, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "plot",
	  "polar|lift|power|drag|spanload|section|path|altitude|airspeed|alpha "
	  "[DESIGN|CODE]",
	  "plot a curve of the design, a section or a flight",
	  "Plots the drag polar, the lift curve with the stall angle, the power "
	  "required and available against speed, the drag part by part, or the "
	  "wing's spanload (local c_l along the span at the cruise and where "
	  "the stall starts, against the sections' c_l,max), of the open "
	  "design (or DESIGN); a NACA section's polar (section CODE: c_l "
	  "against c_d, clean and rough, with its drag bucket) at a Reynolds "
	  "number; or the last "
	  "flight's path seen from "
	  "the side, or its height, airspeed or angle of attack against time.",
	  1, 2, cmd_plot, plot_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "why", "FIGURE", "the equation behind a figure",
	  "The equation behind a figure of the open design, with the design's "
	  "own numbers in it, and what would change it: stall, static_margin, "
	  "best_ld, range, climb, takeoff, landing, max_speed, cd0, "
	  "wing_loading, aspect_ratio, reynolds, span_efficiency, downwash, "
	  "weathercock (C_n_beta), dihedral_effect (C_l_beta), roll_damping "
	  "(C_l_p), adverse_yaw (C_n_da), the modes (phugoid, against "
	  "Lanchester's period; short_period, dutch_roll, spiral, each against "
	  "its approximation), and every other stability derivative of "
	  "'figures stability', by its analyze key (yaw_damping_per_rad) or "
	  "its short name (yaw_damping, pitch_damping, aileron_roll, "
	  "rudder_yaw, elevator_pitch...).",
	  1, 1, cmd_why, why_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "looking at it" },
	{ "glossary", "[TERM]", "what a word means",
	  "What a word of the game means, in a sentence or two; without a TERM, "
	  "every one.",
	  0, 4, cmd_glossary, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "fly", "",
	  "pull the tag and fly the open design",
	  "Pulls the REMOVE BEFORE TAKEOFF tag: after the preflight warnings, "
	  "the open design stands on the runway, throttle closed (a glider is "
	  "launched at 500 m). It takes off from the field and on the day the "
	  "mission's flown requirements name (a hot and high field), or as "
	  "--field and --isa-dt say, else sea level on a standard day; in "
	  "calm air, or in the steady wind --wind and --wind-from give (then "
	  "the mission does not count the flight). Time moves only with wait, "
	  "step and until. With --check, only the preflight warnings: the tag "
	  "stays on.",
	  0, 0, cmd_fly, fly_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "throttle", "PERCENT", "set the throttle",
	  "Sets the throttle, 0 to 100 %.",
	  1, 1, cmd_throttle, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "pitch", "DEGREES|free", "the pitch the autopilot holds",
	  "Sets the pitch attitude the autopilot holds (on the runway: after "
	  "it rotates at 1.05 times the stall speed). Turns the helper off. "
	  "'pitch free' lets go: the elevator stays where it is and the "
	  "airplane pitches as it will. The pitch helper is a PD on the "
	  "attitude (0.7 of elevator per radian of error, 0.1 s of rate, at "
	  "most 10 degrees either side of the trim, through the pilot's 0.2 s "
	  "and 0.15 s lag) with a trim wheel that follows it (4 s, 1 degree a "
	  "second).",
	  1, 1, cmd_pitch, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "bank", "DEGREES|free", "the bank the autopilot holds",
	  "Sets the bank the autopilot holds, positive right wing down; 0 "
	  "holds the wings level. 'bank free' lets go, hands and feet: the "
	  "ailerons and the rudder stay neutral and the airplane rolls and "
	  "yaws as it will (the dihedral works through the sideslip). The bank "
	  "helper moves the ailerons by 2 of their travel per radian of bank "
	  "error less 0.5 per radian a second of roll rate, with a trim that "
	  "follows it (4 s).",
	  1, 1, cmd_bank, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "free", "", "hands and feet off the controls",
	  "Lets go of all: 'pitch free' and 'bank free' (which takes the feet "
	  "off the pedals too) at once, the helper off too. 'pitch DEGREES' and "
	  "'bank DEGREES' take them back.",
	  0, 0, cmd_free, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "rudder", "PERCENT|free", "the rudder pedals",
	  "Sets the rudder, -100 (full left pedal) to 100 % (full right). The "
	  "rudder yaws the nose; the slip ball ('instruments') shows the "
	  "sideslip it leaves: step on the ball (ball right, right pedal) to "
	  "fly straight through the air. Full travel is 25 degrees. With the "
	  "pedals at rest (0) the helper's feet are on them: on the runway it "
	  "steers along the centre line, in the air it centres the ball (a trim "
	  "that gathers 2 of rudder travel a second per g of the ball's side "
	  "force, steadied by 3 per radian of sideslip and 0.5 per radian a "
	  "second against the yaw rate), as a pilot holds right rudder in a "
	  "full-power climb against the propeller's swirl. 'rudder free' takes "
	  "the feet off: the rudder trails at neutral, and the swirl and the "
	  "fin's rig (set for the cruise) yaw the nose as they will.",
	  1, 1, cmd_rudder, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "flaps", "PERCENT", "set the flaps",
	  "Sets the flap lever, 0 (up) to 100 % (fully down: 60 degrees for "
	  "plain and split flaps, 40 for single-slotted and Fowler flaps, 50 "
	  "for double-slotted ones; 25 % of a slotted flap's is 10 degrees); "
	  "the flaps run to it, the whole travel in 10 seconds.",
	  1, 1, cmd_flaps, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "gear", "up|down", "raise or lower the gear",
	  "Raises or lowers the landing gear (a retractable gear's drag goes "
	  "with it).",
	  1, 1, cmd_gear, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "autopilot", "climb|level ALTITUDE_M|off", "the climb and cruise helper",
	  "The helper flies for you: climb holds a climb attitude and the "
	  "throttle; level ALTITUDE_M climbs and levels off that high above the "
	  "field; off hands back to pitch and bank.",
	  1, 2, cmd_autopilot, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "wait", "SECONDS", "let time pass",
	  "Flies on for SECONDS, saying every event on the way (lift-off, stall "
	  "warning, touchdown, the end), then the readings.",
	  1, 1, cmd_wait, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "step", "", "one step of the simulator",
	  "Flies one step of the simulator (1/120 s).",
	  0, 0, cmd_step, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "until", "liftoff|landed|stall|altitude M|speed V|time S",
	  "fly until something happens",
	  "Flies on until lift-off, landing, the stall warning (the stall "
	  "itself when the warning is on already), passing an altitude above "
	  "the field or an airspeed, or a time into the flight (at most 600 s "
	  "more unless --max says).",
	  1, 2, cmd_until, until_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "instruments", "", "every reading of the flight",
	  "Every instrument: airspeed, height, vertical speed, attitude, angle "
	  "of attack and stall, load factor, throttle, thrust, flaps, gear, "
	  "fuel, distance.",
	  0, 0, cmd_instruments, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "engine", "", "the engines' readings",
	  "Each engine: shaft power, propeller efficiency, thrust (a "
	  "propeller's, its slipstream's drag on the airframe and the net "
	  "thrust the airframe gets), its share of the sea-level rating, fuel "
	  "flow or battery power.",
	  0, 0, cmd_engine, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "pause", "", "hold the flight",
	  "Holds a flight that runs in real time. In the text mode time only "
	  "moves when you say (wait, step, until), so it is always held.",
	  0, 0, cmd_pause, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "flying" },
	{ "warp", "TIMES", "run a real-time flight faster",
	  "How many times faster than real time a real-time flight runs (1 to "
	  "100); the physics step stays the same. The text mode's time moves "
	  "only on command; 'wait' takes any length.",
	  1, 1, cmd_warp, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "flying" },
	{ "abort", "", "end the flight now",
	  "Ends the flight where it is.",
	  0, 0, cmd_abort, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "debrief", "", "how the flight went",
	  "How the flight ended and what it reached: time, height, speed, load "
	  "factors, distance.",
	  0, 0, cmd_debrief, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "flying" },
	{ "analyze", "[DESIGN]",
	  "every performance figure of a design",
	  "Every performance figure of a design file (or a starter design by "
	  "name: trainer, sailplane, bizjet, drone), or of the open design: "
	  "mass and balance, the wing, stall speeds, best L/D, top speed, "
	  "climb, takeoff roll, range; the drag by part; and warnings in words. "
	  "A figure that cannot be found says why instead of a number (null "
	  "in JSON).",
	  0, 1, cmd_analyze, analyze_options, CMD_ARG_DESIGN, CMD_ARG_NONE,
	  "looking at it" },
	{ "simulate", "[DESIGN]",
	  "fly a design from the runway",
	  "Flies a design from the runway with the climb-out autopilot: full "
	  "throttle, rotation, lift-off, climb at a held pitch, then level "
	  "cruise if --alt is given. Says the lift-off distance and time, the "
	  "climb, and why the flight ended. A design with no engine is launched "
	  "at 500 m above the field instead. Without DESIGN, the open one.",
	  0, 1, cmd_simulate, simulate_options, CMD_ARG_DESIGN, CMD_ARG_NONE,
	  "looking at it" },
	{ "parts", "[CATEGORY]",
	  "the parts catalog, by category",
	  "Lists the prefab parts of the catalog (data/parts.json) by category: "
	  "fuselages, wings, tails, engines, tanks, batteries, payload, gear; or "
	  "only one category.",
	  0, 1, cmd_parts, NULL, CMD_ARG_CATEGORY, CMD_ARG_NONE,
	  "designing" },
	{ "part", "ID",
	  "what one catalog part is and does",
	  "Describes one entry of the parts catalog: what it is, what it does to "
	  "the airplane, and every number of its parts.",
	  1, 1, cmd_part, NULL, CMD_ARG_PART, CMD_ARG_NONE,
	  "designing" },
	{ "atmosphere", "ALTITUDE_M",
	  "the standard atmosphere at an altitude",
	  "The standard atmosphere at a geopotential altitude from -500 to "
	  "20000 m: temperature, pressure, density, speed of sound, viscosity "
	  "and density altitude.",
	  1, 1, cmd_atmosphere, atmosphere_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "reference" },
	{ "airfoil", "CODE",
	  "a NACA section's coordinates, for XFOIL",
	  "Surface coordinates of a NACA section (4-digit like 2412, or 5-digit "
	  "like 23012) as a Selig-format .dat file that XFOIL reads: a name "
	  "line, then x y from the trailing edge over the upper surface to the "
	  "leading edge and back along the lower. With --json, also its "
	  "thickness, camber, zero-lift angle and pitching moment.",
	  1, 1, cmd_airfoil, airfoil_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "reference" },
	{ "section", "CODE",
	  "what a NACA section is like",
	  "What a NACA section is like: thickness, camber, zero-lift angle, "
	  "pitching moment, its maximum lift coefficient, and its least drag "
	  "and drag bucket, clean and rough, from its polars.",
	  1, 1, cmd_section, section_options, CMD_ARG_NONE, CMD_ARG_NONE,
	  "reference" },
	{ "units", "[metric|aviation]", "the units of answers",
	  "Shows or sets the units of text answers: metric (m, m/s, kg, kW) or "
	  "aviation (ft, kt, lb, hp). Kept for next time.",
	  0, 1, cmd_units, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "speech", "[on|off]", "units said in words",
	  "Shows or sets whether units are said in words (metres per second) "
	  "for a screen reader, rather than symbols (m/s). Kept for next time.",
	  0, 1, cmd_speech, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "verbosity", "[brief|normal|full]", "how much the game says",
	  "brief: what each command did and the events, and 'figures' only its "
	  "headline figures (under eight lines); normal: and the key figures "
	  "after each change; full: and every figure a change moved, old and "
	  "new. Kept for next time.",
	  0, 1, cmd_verbosity, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "bell", "[on|off]", "a bell at the stall warning",
	  "Rings the terminal's bell at the stall warning, a stall and the end "
	  "of a flight. Kept for next time.",
	  0, 1, cmd_bell, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "the game" },
	{ "announce", "[SECONDS|off]", "readings during a long wait",
	  "Says a short reading every SECONDS of flight during a wait or until, "
	  "as well as its events. Kept for next time.",
	  0, 1, cmd_announce, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "the game" },
	{ "drawing", "[ascii|utf8|braille]", "how pictures are drawn",
	  "Draws views and plots in plain ASCII (the default, which every "
	  "terminal shows) or with UTF-8 line characters; the designer's views "
	  "then in half blocks, or with braille in braille dots. Kept for next "
	  "time.",
	  0, 1, cmd_drawing, NULL, CMD_ARG_NONE, CMD_ARG_NONE, "the game" },
	{ "keys", "", "the full-screen hangar's keys",
	  "Every key of the full-screen hangar, where it works, and the "
	  "command it runs: the same table the hangar's help bar and '?' page "
	  "are printed from.",
	  0, 0, cmd_keys, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "history", "[LINES]", "what was said before",
	  "The last lines the game said (20 unless LINES says), oldest first: "
	  "for hearing again what went past.",
	  0, 1, cmd_history, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "version", "",
	  "the program's version",
	  "The program's name and version.",
	  0, 0, cmd_version, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
	{ "quit", "",
	  "leave the game",
	  "Leaves the game.",
	  0, 0, cmd_quit, NULL, CMD_ARG_NONE, CMD_ARG_NONE,
	  "the game" },
};

const struct cmd_option *cmd_common_options(void)
{
	return common_options;
}

const struct cmd_entry *cmd_table(size_t *n)
{
	*n = sizeof table / sizeof table[0];
	return table;
}

void cmd_list_entry(const struct cmd_entry *e,
    void (*line)(void *user, const char *text), void *user)
{
	char left[512], out[600];
	const char *p = left;
	int indent = 2;

	snprintf(left, sizeof left, "%s%s%s", e->name, e->usage[0] ? " " : "",
	    e->usage);
	if (strlen(left) <= 21) {
		snprintf(out, sizeof out, "  %-21s  %s", left, e->summary);
		line(user, out);
		return;
	}
	while (strlen(p) + (size_t)indent > 78) {
		int room = 78 - indent, cut = 0, blank = 0;
		/* Before an alternative's '|', so a keyword keeps its argument
		 * ("takeoff-flaps DEG") and the next line's '|' says it goes on;
		 * at a blank only when no '|' fits. */
		for (int k = 0; k < room; k++) {
			if (p[k] == '|' && k > 0)
				cut = k;
			else if (p[k] == ' ')
				blank = k + 1;
		}
		if (cut == 0)
			cut = blank > 0 ? blank : room;
		/* A space at the cut stays off the line's end. */
		snprintf(out, sizeof out, "%*s%.*s", indent, "",
		    cut - (p[cut - 1] == ' '), p);
		line(user, out);
		p += cut;
		indent = 4;
	}
	snprintf(out, sizeof out, "%*s%s", indent, "", p);
	line(user, out);
	snprintf(out, sizeof out, "  %-21s  %s", "", e->summary);
	line(user, out);
}

/* Appends word to a list of them in buf: "a, b, c". */
static void list_word(char *buf, size_t size, const char *word)
{
	size_t used = strlen(buf);

	if (used < size)
		snprintf(buf + used, size - used, "%s%s", used > 0 ? ", " : "", word);
}

/* The list's last ", " as " or ": "a, b or c". */
static void list_or(char *buf, size_t size)
{
	char *last = NULL, tail[256];

	for (char *p = strstr(buf, ", "); p != NULL; p = strstr(p + 2, ", "))
		last = p;
	if (last == NULL)
		return;
	snprintf(tail, sizeof tail, "%s", last + 2);
	snprintf(last, size - (size_t)(last - buf), " or %s", tail);
}

const struct cmd_entry *cmd_find(const char *name, char *err, size_t err_size)
{
	size_t n = sizeof table / sizeof table[0], len = strlen(name);
	const struct cmd_entry *match = NULL, *nearest = NULL;
	size_t nearest_d = (size_t)-1;
	int matches = 0;
	char choices[256] = "";

	for (size_t i = 0; i < n; i++) {
		if (strcmp(table[i].name, name) == 0)
			return &table[i];
		if (len > 0 && strncmp(table[i].name, name, len) == 0) {
			match = &table[i];
			matches++;
			list_word(choices, sizeof choices, table[i].name);
		}
		size_t d = names_distance(name, table[i].name);
		if (d < nearest_d) {
			nearest_d = d;
			nearest = &table[i];
		}
	}
	if (matches == 1)
		return match;
	if (err == NULL)
		return NULL;
	list_or(choices, sizeof choices);
	if (matches > 1)
		snprintf(err, err_size, "'%s' could be %s: type more letters",
		    name, choices);
	else if (nearest != NULL && nearest_d <= 2)
		snprintf(err, err_size, "no command '%s'; did you mean '%s'? "
		    "('help' lists them)", name, nearest->name);
	else
		snprintf(err, err_size, "no command '%s'; 'help' lists the commands",
		    name);
	return NULL;
}

static int option_index(const struct cmd_option *opts, const char *name,
    size_t len)
{
	for (int i = 0; opts != NULL && opts[i].name != NULL; i++)
		if (strlen(opts[i].name) == len && strncmp(opts[i].name, name,
		    len) == 0)
			return i;
	return -1;
}

static void say_unknown_option(struct session *s, const struct cmd_entry *e,
    const char *word, size_t len)
{
	const char *names[2 * CMD_OPTIONS_MAX], *near;
	char given[64];
	size_t n = 0;

	for (int i = 0; e->options != NULL && e->options[i].name != NULL; i++)
		names[n++] = e->options[i].name;
	for (int i = 0; common_options[i].name != NULL; i++)
		names[n++] = common_options[i].name;
	snprintf(given, sizeof given, "%.*s", (int)(len < 60 ? len : 60), word);
	near = names_nearest(given, names, n, 2);
	for (size_t i = 0; near == NULL && i < n; i++)
		if (strncmp(names[i], given, strlen(names[i])) == 0 ||
		    strncmp(names[i], given, strlen(given)) == 0)
			near = names[i];   /* --altitude for --alt, --dur for ... */
	if (near != NULL)
		session_errorf(s, "%s has no option --%s; did you mean --%s? "
		    "('help %s' lists them)", e->name, given, near, e->name);
	else
		session_errorf(s, "%s has no option --%s ('help %s' lists them)",
		    e->name, given, e->name);
}

/* Reads one option's value into the call (or the session, for the
 * common ones). */
static bool take_value(struct session *s, const struct cmd_entry *e,
    const struct cmd_option *o, int slot, const char *value,
    struct cmd_call *c)
{
	char what[48];

	snprintf(what, sizeof what, "--%s", o->name);
	if (slot >= 0) {
		c->given[slot] = true;
		c->text[slot] = value;
		if (o->value != NULL && !o->text && !cmd_arg_number(s, value, what,
		    o->min, o->max, o->unit, &c->number[slot]))
			return false;
		return true;
	}
	c->common_given = true;
	if (strcmp(o->name, "json") == 0) {
		session_set_json(s, true);
	} else if (strcmp(o->name, "units") == 0) {
		if (strcmp(value, "metric") == 0) {
			session_set_units(s, UNITS_METRIC);
		} else if (strcmp(value, "aviation") == 0) {
			session_set_units(s, UNITS_AVIATION);
		} else {
			session_errorf(s, "--units must be metric or aviation, got "
			    "'%s'", value);
			return false;
		}
	}
	(void)e;
	return true;
}

/* Splits words into positionals and options; on a wrong one says why and
 * gives CMD_USAGE (not an option or no value) or CMD_ERROR (a value out of
 * range). */
static enum cmd_status parse_call(struct session *s,
    const struct cmd_entry *e, int argc, char **argv, char **pos,
    struct cmd_call *c)
{
	bool options_end = false;

	c->argc = 1;
	c->argv = pos;
	c->options = e->options;
	pos[0] = argv[0];
	/* --json first, wherever it stands: what the other options say of
	 * their values (a unit read, 'ft is m') is then left out of it. */
	for (int i = 1; i < argc && strcmp(argv[i], "--") != 0; i++)
		if (strcmp(argv[i], "--json") == 0) {
			session_set_json(s, true);
			c->common_given = true;
		}
	for (int i = 1; i < argc; i++) {
		const char *w = argv[i], *eq, *value = NULL;
		const struct cmd_option *o;
		size_t len;
		int slot;
		if (options_end || strncmp(w, "--", 2) != 0) {
			pos[c->argc++] = argv[i];
			continue;
		}
		if (w[2] == '\0') {
			options_end = true;
			continue;
		}
		eq = strchr(w + 2, '=');
		len = eq != NULL ? (size_t)(eq - (w + 2)) : strlen(w + 2);
		slot = option_index(e->options, w + 2, len);
		o = slot >= 0 ? &e->options[slot] : NULL;
		if (o == NULL) {
			int k = option_index(common_options, w + 2, len);
			if (k < 0) {
				say_unknown_option(s, e, w + 2, len);
				return CMD_USAGE;
			}
			o = &common_options[k];
		}
		if (o->value == NULL && eq != NULL) {
			session_errorf(s, "--%s takes no value", o->name);
			return CMD_USAGE;
		}
		if (o->value != NULL) {
			value = eq != NULL ? eq + 1 : i + 1 < argc ? argv[++i] : NULL;
			if (value == NULL) {
				session_errorf(s, "--%s needs a value: --%s %s", o->name,
				    o->name, o->value);
				return CMD_USAGE;
			}
		}
		if (!take_value(s, e, o, slot, value != NULL ? value : "", c))
			return CMD_ERROR;
	}
	return CMD_OK;
}

bool cmd_given(const struct cmd_call *c, const char *name)
{
	int i = option_index(c->options, name, strlen(name));
	return i >= 0 && c->given[i];
}

double cmd_number(const struct cmd_call *c, const char *name, double def)
{
	int i = option_index(c->options, name, strlen(name));
	return i >= 0 && c->given[i] ? c->number[i] : def;
}

const char *cmd_text(const struct cmd_call *c, const char *name)
{
	int i = option_index(c->options, name, strlen(name));
	return i >= 0 && c->given[i] ? c->text[i] : NULL;
}

/* Tells the session the command being run, its name in full and its
 * words as typed: what a warning of unsaved changes asks to repeat, and
 * what a copy set aside says replaced it. */
static void say_command(struct session *s, const struct cmd_entry *e,
    int argc, char **argv)
{
	char line[1024];
	size_t used = (size_t)snprintf(line, sizeof line, "%s", e->name);

	for (int i = 1; i < argc && used < sizeof line; i++) {
		bool spaced = strpbrk(argv[i], " \t") != NULL || argv[i][0] == '\0';
		used += (size_t)snprintf(line + used, sizeof line - used,
		    spaced ? " \"%s\"" : " %s", argv[i]);
	}
	session_begin_command(s, line);
}

/*
 * The words a command's first argument may be, read off its usage line:
 * the first word of each of its alternatives at the top level
 * ("list|start ID|resume ID|..." gives list, start, resume), those in lower
 * case. *open says that some alternative is a value instead (DEGREES, N,
 * DESIGN), which a word that is none of them may still be.
 */
#define KEYWORDS_MAX 16
#define KEYWORD_LEN 24

static int usage_keywords(const char *usage, char words[][KEYWORD_LEN],
    bool *open)
{
	int n = 0, depth = 0;
	bool first = true;
	const char *p = usage;

	*open = false;
	if (*p == '[')   /* the whole argument is optional */
		p++;
	while (*p != '\0' && n < KEYWORDS_MAX) {
		size_t len = 0;
		while (*p == ' ' || *p == '\n')
			p++;
		if (first && depth == 0) {
			while ((p[len] >= 'a' && p[len] <= 'z') || (len > 0 &&
			    ((p[len] >= '0' && p[len] <= '9') || p[len] == '_' ||
			    p[len] == '-')))
				len++;
			if (len > 0 && len < KEYWORD_LEN && (p[len] == '\0' ||
			    strchr("| ]\n", p[len]) != NULL)) {
				memcpy(words[n], p, len);
				words[n++][len] = '\0';
			} else if (*p != '\0') {
				*open = true;
			}
			first = false;
		}
		for (; *p != '\0'; p++) {
			if (*p == '[')
				depth++;
			else if (*p == ']')
				depth--;
			else if (*p == '|' && depth <= 0)
				break;
		}
		if (*p == '|') {
			p++;
			first = true;
		}
	}
	return n;
}

/* A first argument that is a keyword of e's usage line, spelt out in full
 * (into room) when it is the start of one and only one of them; false,
 * said, when it could be several, or is none and one is near it. */
static bool resolve_keyword(struct session *s, const struct cmd_entry *e,
    struct cmd_call *c, char room[KEYWORD_LEN])
{
	char words[KEYWORDS_MAX][KEYWORD_LEN], choices[256] = "";
	const char *cand[KEYWORDS_MAX], *near;
	const char *w;
	bool open;
	int n, matches = 0, match = -1;
	size_t len;

	if (c->argc < 2 || e->usage == NULL)
		return true;
	n = usage_keywords(e->usage, words, &open);
	w = c->argv[1];
	len = strlen(w);
	for (int i = 0; i < n; i++) {
		if (strcmp(words[i], w) == 0)
			return true;
		cand[i] = words[i];
		if (len > 0 && strncmp(words[i], w, len) == 0) {
			matches++;
			match = i;
			list_word(choices, sizeof choices, words[i]);
		}
	}
	if (matches == 1 && (session_full_words(s) || session_edits_only(s))) {
		session_errorf(s, "%s has no '%s'; did you mean '%s %s'? (on the "
		    "command line and in a mission file, write words in full)",
		    e->name, w, e->name, words[match]);
		return false;
	}
	if (matches == 1) {
		snprintf(room, KEYWORD_LEN, "%s", words[match]);
		c->argv[1] = room;
		return true;
	}
	if (open || n == 0)
		return true;
	if (matches > 1) {
		list_or(choices, sizeof choices);
		session_errorf(s, "'%s %s' could be %s: type more letters", e->name,
		    w, choices);
		return false;
	}
	near = names_nearest(w, cand, (size_t)n, 2);
	if (near != NULL) {
		session_errorf(s, "%s has no '%s'; did you mean '%s %s'? ('help %s' "
		    "says what it takes)", e->name, w, e->name, near, e->name);
		return false;
	}
	return true;
}

enum cmd_status cmd_run_argv(struct session *s, int argc, char **argv)
{
	char err[256], *pos[CMD_ARGS_MAX + 1], keyword[KEYWORD_LEN];
	const struct cmd_entry *e;
	struct cmd_call call;
	enum session_units units = session_units(s);
	bool json = session_json(s);
	enum cmd_status st;

	if (argc < 1)
		return CMD_OK;
	/* What is not UTF-8 would be kept in a name and then refused by the
	 * game's own loader: refused where it is typed. */
	for (int i = 0; i < argc; i++) {
		size_t len = strlen(argv[i]);
		size_t bad = sanitize_utf8_invalid_at(argv[i], len);
		if (bad < len) {
			session_errorf(s, "'%s' is not UTF-8 text (byte 0x%02X); "
			    "type it again in UTF-8", argv[i],
			    (unsigned char)argv[i][bad]);
			return CMD_USAGE;
		}
	}
	e = cmd_find(argv[0], err, sizeof err);
	if (e == NULL) {
		session_errorf(s, "%s", err);
		return CMD_USAGE;
	}
	/* The command as it resolved, whatever it was spelt as. */
	if (session_edits_only(s) && !mission_command_allowed(e->name)) {
		session_errorf(s, "'%s' is not a command a mission may run", e->name);
		return CMD_ERROR;
	}
	if (argc > CMD_ARGS_MAX) {
		session_errorf(s, "too many words (over %d)", CMD_ARGS_MAX);
		return CMD_USAGE;
	}
	memset(&call, 0, sizeof call);
	/* --json and --units hold for this command only. */
	if ((st = parse_call(s, e, argc, argv, pos, &call)) != CMD_OK) {
		/* said why */
	} else if (!resolve_keyword(s, e, &call, keyword)) {
		st = CMD_USAGE;
	} else if (call.argc - 1 < e->min_args || call.argc - 1 > e->max_args) {
		if (e->max_args == 0)
			session_errorf(s, "%s takes no arguments", e->name);
		else
			session_errorf(s, "usage: %s %s ('help %s' explains it)",
			    e->name, e->usage, e->name);
		st = CMD_USAGE;
	} else {
		say_command(s, e, argc, argv);
		session_hold_remarks(s);
		st = e->exec(s, &call);
		if (st == CMD_OK)
			session_emit(s, EVENT_COMMAND, 0.0, e->name);
		session_release_remarks(s);
		/* What it changed is kept at once: a crash after it loses
		 * nothing. */
		recovery_live_update(s);
	}
	/* --json and --units were for this command only; what a command like
	 * `units aviation` set stays. */
	if (call.common_given) {
		session_set_units(s, units);
		session_set_json(s, json);
	}
	return st;
}

void cmd_welcome(struct session *s, const char *face, char *buf,
    size_t size)
{
	(void)s;
	if (cmd_tutorial_passed())
		snprintf(buf, size, "Remove Before Takeoff %s, %s. Welcome back: "
		    "'mission list' shows where you are, 'open trainer' a design; "
		    "'help' lists the commands, 'speech on' says units in words, "
		    "'quit' leaves.", RBT_VERSION, face);
	else
		snprintf(buf, size, "Remove Before Takeoff %s, %s. New here? "
		    "'mission start tutorial' begins, with T.B.D. to guide you; "
		    "'help' lists the commands, 'speech on' says units in words "
		    "for a screen reader, 'quit' leaves.", RBT_VERSION, face);
}

enum cmd_status cmd_run_line(struct session *s, const char *line)
{
	struct words w;
	char err[128];

	if (!words_split(line, &w, err, sizeof err)) {
		session_errorf(s, "%s", err);
		return CMD_ERROR;
	}
	return cmd_run_argv(s, w.n, w.word);
}

/* --- Completion ------------------------------------------------------------ */

static void add_if(const char *word, const char *prefix,
    void (*add)(void *, const char *), void *user)
{
	if (strncmp(word, prefix, strlen(prefix)) == 0)
		add(user, word);
}

static void complete_options(const struct cmd_option *o, const char *prefix,
    void (*add)(void *, const char *), void *user)
{
	char word[64];

	for (; o != NULL && o->name != NULL; o++) {
		snprintf(word, sizeof word, "--%s", o->name);
		add_if(word, prefix, add, user);
	}
}

static void complete_argument(struct session *s, enum cmd_arg arg,
    const char *prefix, void (*add)(void *, const char *), void *user)
{
	size_t n;
	const struct cmd_entry *t = cmd_table(&n);
	const struct catalog *cat;
	char names[2048], *name, *save;

	switch (arg) {
	case CMD_ARG_COMMAND:
		for (size_t i = 0; i < n; i++)
			add_if(t[i].name, prefix, add, user);
		break;
	case CMD_ARG_DESIGN:
		cmd_starter_names(s, names, sizeof names);
		for (name = strtok_r(names, ", ", &save); name != NULL;
		    name = strtok_r(NULL, ", ", &save))
			add_if(name, prefix, add, user);
		break;
	case CMD_ARG_PART:
		if ((cat = session_catalog(s, NULL)) != NULL)
			for (int i = 0; i < catalog_count(cat); i++)
				add_if(catalog_entry_at(cat, i)->id, prefix, add, user);
		break;
	case CMD_ARG_DESIGN_PART: {
		const struct design *d = session_design(s);
		for (int i = 0; d != NULL && i < d->n_parts; i++)
			add_if(d->parts[i].id, prefix, add, user);
		break;
	}
	case CMD_ARG_CATEGORY:
		for (int k = 0; k < CATALOG_CATEGORY_COUNT; k++)
			add_if(catalog_category_name(k), prefix, add, user);
		break;
	case CMD_ARG_PARAMETER:     /* needs the part: see cmd_complete() */
	case CMD_ARG_NONE:
		break;
	}
}

/* Words of line that are not options (the command counts), skipping the
 * values of options. */
static int positionals(const char *line)
{
	char w[64];
	int n = 0, used;

	while (sscanf(line, " %63s%n", w, &used) == 1) {
		line += used;
		if (strncmp(w, "--", 2) != 0)
			n++;
	}
	return n;
}

/* The parameters of the part named by the second word of line. */
static void complete_parameters(struct session *s, const char *line,
    const char *prefix, void (*add)(void *, const char *), void *user)
{
	static const char *const words[] = { "naca", "flap", "name",
		"nose_shape", "tail_shape", "fixed_pitch", "retractable" };
	const struct design *d = session_design(s);
	char cmd[64], id[DESIGN_ID_SIZE];
	size_t n;
	const struct design_param *t = design_params(&n);
	int i;

	if (d == NULL || sscanf(line, " %63s %64s", cmd, id) != 2 ||
	    (i = design_find_part(d, id)) < 0)
		return;
	for (size_t k = 0; k < n; k++)
		if (design_param_applies(&t[k], &d->parts[i]))
			add_if(t[k].key, prefix, add, user);
	for (size_t k = 0; k < sizeof words / sizeof words[0]; k++)
		add_if(words[k], prefix, add, user);
}

bool cmd_complete(struct session *s, const char *line, const char *prefix,
    void (*add)(void *user, const char *word), void *user)
{
	char first[64] = "", last[64] = "";
	const struct cmd_entry *e;
	size_t n;
	const struct cmd_entry *t = cmd_table(&n);

	if (sscanf(line, " %63s", first) != 1) {
		for (size_t i = 0; i < n; i++)
			add_if(t[i].name, prefix, add, user);
		return true;
	}
	e = cmd_find(first, NULL, 0);
	if (e == NULL)
		return true;
	/* The word before this one: an option that takes a value? */
	for (const char *w = line; *w != '\0';) {
		int used = 0;
		if (sscanf(w, " %63s%n", last, &used) != 1)
			break;
		w += used;
	}
	if (strcmp(last, "--units") == 0) {
		add_if("metric", prefix, add, user);
		add_if("aviation", prefix, add, user);
		return true;
	}
	for (int i = 0; e->options != NULL && e->options[i].name != NULL; i++)
		if (strcmp(last + 2, e->options[i].name) == 0 &&
		    strncmp(last, "--", 2) == 0 && e->options[i].value != NULL)
			return !e->options[i].text;   /* a number, or a path */
	if (strncmp(prefix, "--", 2) == 0 || prefix[0] == '-') {
		complete_options(e->options, prefix, add, user);
		complete_options(common_options, prefix, add, user);
		return true;
	}
	if (positionals(line) >= 2) {
		if (positionals(line) == 2 && e->arg2 == CMD_ARG_PARAMETER)
			complete_parameters(s, line, prefix, add, user);
		return true;
	}
	if (e->arg == CMD_ARG_DESIGN && (strchr(prefix, '/') != NULL ||
	    strchr(prefix, '.') != NULL))
		return false;
	complete_argument(s, e->arg, prefix, add, user);
	return true;
}
