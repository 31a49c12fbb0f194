#!/bin/sh
# The headless command line as a script or a teacher uses it: exit codes
# (0 done, 1 the request failed, 2 bad usage), results on standard output
# and messages on standard error, options anywhere after the command, and
# the files it writes. One line per check: "[       OK ] cli: ..." or
# "[  FAILED  ] cli: ...".
#
# Usage: tests/cli.sh PATH/TO/rbt
bin=$1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

ok() { echo "[       OK ] cli: $1"; }
bad() { echo "[  FAILED  ] cli: $1"; shift; for l in "$@"; do echo "    $l"; done; }

# check NAME WANT_STATUS STDOUT_GREP STDERR_GREP -- ARGS...
# An empty grep pattern means that stream must be empty.
check() {
	name=$1 want=$2 out_re=$3 err_re=$4
	shift 5
	"$bin" "$@" >"$tmp/out" 2>"$tmp/err"
	got=$?
	if [ "$got" -ne "$want" ]; then
		bad "$name" "exit status $got, wanted $want" "stderr: $(head -c 300 "$tmp/err")"
		return
	fi
	for stream in out err; do
		if [ "$stream" = out ]; then re=$out_re; else re=$err_re; fi
		if [ -z "$re" ]; then
			if [ -s "$tmp/$stream" ]; then
				bad "$name" "std$stream should be empty:" "$(head -c 300 "$tmp/$stream")"
				return
			fi
		elif ! grep -q -e "$re" "$tmp/$stream"; then
			bad "$name" "std$stream lacks '$re':" "$(head -c 300 "$tmp/$stream")"
			return
		fi
	done
	ok "$name"
}

check "atmosphere below sea level" 0 "Atmosphere at -500 m" "" -- atmosphere -500
check "options before and after the command" 0 '"density_kg_m3":' "" -- --json atmosphere 2000 --isa-dt -15
check "aviation units" 0 "speed of sound     661.5 kt" "" -- atmosphere 0 --units aviation
check "out of range is a failed request" 1 "" "^rbt: ALTITUDE_M must be a number from -500 to 20000 m, got '30000'" -- atmosphere 30000
check "a missing argument is bad usage" 2 "" "^rbt: usage: atmosphere ALTITUDE_M" -- atmosphere
check "an unknown option is bad usage" 2 "" "did you mean --alt" -- analyze trainer --altitude 3000
check "an unknown command is bad usage" 2 "" "did you mean 'analyze'" -- analyse trainer
check "a prefix is not enough on the command line" 2 "" "write names in full" -- atmos 0
check "nor for a command's first word" 2 "" "did you mean 'plot polar'" -- plot pol trainer
acc_cfg="$tmp/acc-config"
mkdir -p "$acc_cfg"
if ACCESSIBLE=1 XDG_CONFIG_HOME="$acc_cfg" "$bin" atmosphere 0 | grep -q "metres per second"; then
	ok "ACCESSIBLE says the units in words"
else
	bad "ACCESSIBLE says the units in words" "$(ACCESSIBLE=1 XDG_CONFIG_HOME="$acc_cfg" "$bin" atmosphere 0 2>&1 | head -3)"
fi
printf 'speech off\n' | ACCESSIBLE=1 XDG_CONFIG_HOME="$acc_cfg" "$bin" --text >/dev/null 2>&1
if ACCESSIBLE=1 XDG_CONFIG_HOME="$acc_cfg" "$bin" atmosphere 0 | grep -q "m/s"; then
	ok "unless the saved settings say otherwise"
else
	bad "unless the saved settings say otherwise" "$(ACCESSIBLE=1 XDG_CONFIG_HOME="$acc_cfg" "$bin" atmosphere 0 2>&1 | head -3)"
fi
check "a first word in full runs" 0 "drag polar" "" -- plot polar trainer
check "a missing design file" 1 "" "no-such.json: No such file" -- analyze "$tmp/no-such.json"
check "analyze a starter design" 0 "static margin" "" -- analyze trainer
check "analyze as JSON" 0 '"stall_speed_m_s":' "" -- analyze trainer --json
check "compare two designs" 0 "best lift-to-drag ratio *12.3 to 29.9" "" -- \
    compare trainer sailplane
check "compare as JSON" 0 '"parameters_differ":' "" -- compare trainer \
    sailplane --json
check "diff needs an open design" 1 "" "no design is open" -- diff
check "export for AVL" 0 "^  geometry *$tmp/t.avl" "" -- export avl trainer \
    --to "$tmp/t"
check "export for XFLR5" 0 "^  plane *$tmp/t.xml" "" -- export xflr5 trainer \
    --to "$tmp/t"
check "...which says what XFLR5's file leaves out" 0 \
    "^  left out *the fuselage's shape.*the flaps, ailerons, elevator and rudder" \
    "" -- export xflr5 trainer --to "$tmp/t2"
check "...and AVL's" 0 "^  left out *the fuselage's shape (AVL's" "" -- \
    export avl trainer --to "$tmp/t3"
check "export as JSON" 0 '"geometry":.*t4.avl' "" -- export avl trainer \
    --to "$tmp/t4" --json
check "sensitivity of a starter" 0 "wing, panel 1 root chord *a step up, +0.1 m" \
    "" -- sensitivity trainer stall_speed_m_s
check "sensitivity as JSON" 0 '"per_unit":' "" -- sensitivity sailplane --json
check "a Selig airfoil file" 0 "^NACA 2412$" "" -- airfoil 2412
check "simulate a flight" 0 "why it ended" "" -- simulate trainer --duration 30 --trace "$tmp/t.csv"
# A random airplane of make soak's that rolls into the ground: the reason
# once said "sinking at 0.6 m/s", the bank in radians, as the bank was
# levelled before it was read.
check "analyze's JSON has the spanload" 0 '"spanload":' "" -- analyze trainer --json
check "plot spanload" 0 "o where the stall starts" "" -- plot spanload trainer
check "plot spanload with the landing flaps" 0 \
    "With the flaps the stall starts where o meets -" "" -- plot spanload \
    trainer --flaps landing
check "the polar's tangent from the origin" 0 \
    ". the line from the origin that touches it: best L/D" "" -- \
    plot polar trainer
check "the lift curve's peak" 0 "X its peak: C_L,max, elevator neutral" "" \
    -- plot lift trainer
check "analyze's JSON has the stability derivatives" 0 \
    '"yaw_moment_beta_per_rad":' "" -- analyze trainer --json
sed '/"id": "fin"/,/^\t\t}, {/d' data/designs/trainer.json >"$tmp/finless.json"
check "a finless airplane is said to be directionally unstable" 0 \
    "^Warning: it is directionally unstable: C_n_beta is -" "" -- \
    analyze "$tmp/finless.json"
check "a crash on a wing tip is said as one" 0 \
    "why it ended  *crashed: it touched down banked [1-9][0-9]* degrees" "" -- \
    simulate tests/data/soak-bank-crash.json

# Figures that cannot be found: the drone on a 10 W motor trims but cannot
# hold level flight; with a 38 m fuselage and its tail at the nose it trims
# at no speed. Each missing figure is null in JSON with its reason under
# not_found, and "cannot be found: REASON" in words, never 0.
tab=$(printf '\t')
sed 's/"power_kw": 0.12/"power_kw": 0.01/' data/designs/drone.json >"$tmp/weak.json"
sed 's/"length_m": 0.92/"length_m": 38/; s/"x_m": 0.76/"x_m": 0/' \
    data/designs/drone.json >"$tmp/untrimmable.json"
check "a figure that cannot be found is null in JSON" 0 \
    "\"range_m\":${tab}null" "" -- analyze "$tmp/weak.json" --json
check "JSON says why a figure cannot be found" 0 \
    "\"max_level_speed_m_s\":${tab}\"even at full throttle the thrust is below the drag" \
    "" -- analyze "$tmp/weak.json" --json
check "words say why a figure cannot be found" 0 \
    "^  range  *cannot be found: at the cruise speed even full throttle gives less thrust than the drag" \
    "" -- analyze "$tmp/weak.json"
check "a design that trims at no speed is not trimmable" 0 \
    "^  can be trimmed to fly  no$" "" -- analyze "$tmp/untrimmable.json"
check "and says why" 0 \
    "^Warning: it cannot be trimmed to fly: no speed where lift equals weight" \
    "" -- analyze "$tmp/untrimmable.json"
check "nor gives a figure in JSON" 0 "\"trimmable\":${tab}false" "" -- \
    analyze "$tmp/untrimmable.json" --json
if "$bin" analyze "$tmp/untrimmable.json" --json | grep -q -e '"best_ld"' -e '"cd0"'; then
	bad "an untrimmable design gives no flight figure in JSON"
else
	ok "an untrimmable design gives no flight figure in JSON"
fi

# A design of the player's own, by name, from $XDG_DATA_HOME/rbt/designs.
mkdir -p "$tmp/xdg/rbt/designs"
sed 's/"name": "Trainer"/"name": "My trainer"/' data/designs/trainer.json >"$tmp/xdg/rbt/designs/mine.json"
XDG_DATA_HOME="$tmp/xdg" "$bin" analyze mine >"$tmp/out" 2>&1
if grep -q "^My trainer (" "$tmp/out"; then
	ok "a design of the player's own is found by name"
else
	bad "a design of the player's own is found by name" "$(head -3 "$tmp/out")"
fi

# The airfoil file: a name, then 161 points, x y each.
"$bin" airfoil 4415 --points 31 >"$tmp/a.dat"
if [ "$(wc -l <"$tmp/a.dat")" -eq 32 ] && [ "$(sed -n 1p "$tmp/a.dat")" = "NACA 4415" ] &&
    ! sed 1d "$tmp/a.dat" | grep -vq -E '^ *-?[0-9]\.[0-9]{6} +-?[0-9]\.[0-9]{6}$'; then
	ok "airfoil --points writes that many x y lines"
else
	bad "airfoil --points writes that many x y lines" "$(head -3 "$tmp/a.dat")"
fi

# The trace: a header and a line per 0.1 s.
lines=$(wc -l <"$tmp/t.csv" 2>/dev/null || echo 0)
if [ "$lines" -ge 300 ] && head -1 "$tmp/t.csv" | grep -q '^t_s,x_m,altitude_m,airspeed_m_s'; then
	ok "simulate --trace writes a CSV line per 0.1 s"
else
	bad "simulate --trace writes a CSV line per 0.1 s" "$lines lines"
fi

# A bad design file names the field, and is left as it was.
sed 's/"span_m": 2.5/"span_m": -3/' data/designs/trainer.json >"$tmp/bad.json"
cp "$tmp/bad.json" "$tmp/bad.orig"
check "a bad design names the field" 1 "" "bad.json: parts\[1\].panels\[0\].span_m: must be from 0.05 to 40 m, got -3" -- analyze "$tmp/bad.json"
if cmp -s "$tmp/bad.json" "$tmp/bad.orig"; then
	ok "a file that failed to load is not touched"
else
	bad "a file that failed to load is not touched"
fi

# Settings are kept for next time, and a bad settings file is said and left
# alone.
cfg="$tmp/cfg"
printf 'units aviation\n' | XDG_CONFIG_HOME="$cfg" "$bin" --text >/dev/null 2>&1
if XDG_CONFIG_HOME="$cfg" "$bin" atmosphere 0 | grep -q "speed of sound     661.5 kt"; then
	ok "the units setting is kept for next time"
else
	bad "the units setting is kept for next time" "$(cat "$cfg/rbt/settings.json" 2>&1)"
fi
echo '{"format": "rbt-settings", "version": 1, "units": "furlongs"}' >"$cfg/rbt/settings.json"
cp "$cfg/rbt/settings.json" "$tmp/settings.orig"
printf 'units metric\n' | XDG_CONFIG_HOME="$cfg" "$bin" --text >"$tmp/out" 2>&1
if grep -q 'settings.json: units: must be "metric" or "aviation"' "$tmp/out" &&
    cmp -s "$cfg/rbt/settings.json" "$tmp/settings.orig"; then
	ok "a bad settings file is said and not written over"
else
	bad "a bad settings file is said and not written over" "$(head -3 "$tmp/out")"
fi
# Said by the face once it is there: the text mode's transcript has it as
# a line of the session, after the banner; a command says it on stderr.
printf 'quit\n' | XDG_CONFIG_HOME="$cfg" "$bin" --text >"$tmp/out" 2>"$tmp/err"
if [ ! -s "$tmp/err" ] && sed -n 2p "$tmp/out" | grep -q \
    'settings.json: units: must be "metric" or "aviation"; going on with the default settings$'; then
	ok "a bad settings file is said in the text mode's transcript, after its banner"
else
	bad "a bad settings file is said in the text mode's transcript, after its banner" \
	    "stdout: $(head -3 "$tmp/out")" "stderr: $(head -3 "$tmp/err")"
fi
(
	XDG_CONFIG_HOME=$cfg
	export XDG_CONFIG_HOME
	check "a bad settings file is said on stderr by a command" 0 \
	    "Atmosphere at 0 m" '^rbt: .*settings.json: units: must be "metric" or "aviation"; going on with the default settings$' \
	    -- atmosphere 0
)

# Every shipped mission can be failed and passed.
check "mission check over missions/" 0 "passes them all" "" -- mission check missions/*.json
# A part named in changes may come from the prepare commands, but it must
# exist once they have run.
sed 's/"part": "tank", "params"/"part": "tanky", "params"/' missions/02-tail-heavy.json >"$tmp/bad-prepare.json"
check "mission check: a changes part missing after prepare" 1 "" "changes.parts\[1\].part: the start design has no part 'tanky', even after prepare" -- mission check "$tmp/bad-prepare.json"

# A mission whose solution checks itself again recursed until the stack
# overflowed (status 139): it is refused where it is loaded.
sed 's|"set wing span_m 3.5 --panel 2"|"mission check '"$tmp"'/recurse.json"|' missions/01-stubby-wing.json >"$tmp/recurse.json"
check "mission check: a mission that runs a mission is refused" 1 "" "solution\[0\]: 'mission check .*recurse.json' is not a command a mission may run (they are: add, remove, move, rotate, set, undo, redo" -- mission check "$tmp/recurse.json"

# The checker says why in the game's own words, every requirement the
# solution still fails with its value and limit, and how thin a passing
# mission's margins are.
sed 's|"set wing span_m 3.5 --panel 2"|"set wing spam_m 3.5 --panel 2"|' missions/01-stubby-wing.json >"$tmp/typo.json"
check "mission check: a failing step gives the game's reason" 1 "warning: id 'stubby-wing' is also" "fails: a wing has no 'spam_m'; did you mean 'span_m'?" -- mission check "$tmp/typo.json"
sed 's|"set wing span_m 3.5 --panel 2"|"set wing span_m 2.6 --panel 2"|' missions/01-stubby-wing.json >"$tmp/short.json"
check "mission check: each requirement still failed, with value and limit" 1 "warning: id 'stubby-wing' is also" "still fails 'glide': best lift-to-drag ratio 11.6, needs at least 12.5; its solution still fails 'range'" -- mission check "$tmp/short.json"
check "mission check: a pass shows each requirement's margin" 0 "glide: best lift-to-drag ratio 9.5 at the start, 13.2 after the solution; needs at least 12.5" "" -- mission check missions/01-stubby-wing.json

# Caught at check: a percent where the figure is a fraction, a figure that
# is not one (the valid ones listed), a requirement without a hint and an
# id another mission has (warnings).
sed 's/"between": \[0.05, 0.25\]/"between": [5, 25]/' missions/02-tail-heavy.json >"$tmp/percent.json"
check "mission check: a percent for a fraction is caught" 1 "" "did you mean 0.05, a fraction, not a percent?" -- mission check "$tmp/percent.json"
sed 's/"figure": "static_margin",/"figure": "happiness",/' missions/02-tail-heavy.json >"$tmp/figure.json"
check "mission check: a figure that is not one says where the figures are" 1 "" "is not a figure (a figure is any number 'rbt analyze --json' gives, or one flown: takeoff_ground_roll_m, climb_time_s, bank_after_20_s_rad; 'mission figures' lists them all)" -- mission check "$tmp/figure.json"
check "mission figures: every figure a requirement may name, with its unit" 0 "  min_sink_rate_m_s                least sink rate, in m/s" "" -- mission figures
check "mission figures --json: each with its key, label, unit and whether flown" 0 "\"figure\":.*\"dutch_roll_damping\"" "" -- mission figures --json
sed 's/"hint": "The static margin is[^"]*"/"hint": ""/' missions/02-tail-heavy.json >"$tmp/nohint.json"
check "mission check: a requirement without a hint is a warning" 0 "warning: requirements\[0\] ('stable') has no hint" "" -- mission check "$tmp/nohint.json"
check "mission check: an id another mission has is a warning" 0 "warning: id 'tail-heavy' is also .*02-tail-heavy.json's: 'mission start tail-heavy' finds that one, not this" "" -- mission check "$tmp/nohint.json"

# A lab folder ships its own start design beside the mission, read from
# there and never from outside it.
mkdir -p "$tmp/labm"
cp data/designs/trainer.json "$tmp/labm/start.json"
sed -e 's|"designs/trainer.json"|"./start.json"|' -e 's/"id": "stubby-wing"/"id": "lab-stubby"/' missions/01-stubby-wing.json >"$tmp/labm/m.json"
check "mission check: a start design beside the mission" 0 "(lab-stubby): the start fails 3 of 3" "" -- mission check "$tmp/labm/m.json"
sed 's|"designs/trainer.json"|"./../start.json"|' missions/01-stubby-wing.json >"$tmp/labm/out.json"
check "mission check: a start design may not leave the mission's folder" 1 "" "never '..' or from '/'" -- mission check "$tmp/labm/out.json"

# min_changes: the checker proves no single allowed change passes, and
# catches a mission that says so wrongly.
check "mission check: min_changes proved for the ferry" 0 "min_changes 2: none of [0-9]* single allowed changes passes" "" -- mission check missions/06-ferry.json
sed 's/"solution": \[/"min_changes": 2, "solution": [/' missions/01-stubby-wing.json >"$tmp/one-change.json"
check "mission check: min_changes with a single change that passes is caught" 1 "warning: id 'stubby-wing'" "says its lesson needs 2 changes, but one passes: 'set wing span_m" -- mission check "$tmp/one-change.json"

sed 's/"set wing span_m 3.2 --panel 2"$/"set wing span_m 3 --panel 2"/' missions/00-tutorial.json >"$tmp/restores.json"
check "mission check: a solution that only puts back the file's values is a warning" 0 "warning: its solution only puts back 1 value of the design it starts from" "" -- mission check "$tmp/restores.json"

# A student's design graded: the trainer as shipped against the stubby-wing
# mission passes its numbers but not the rules (it changed nothing wrong),
# and the JSON says so field by field.
check "mission grade as JSON" 0 '"passed":' "" -- mission grade stubby-wing trainer --json
check "mission grade of a missing mission" 1 "" "no mission 'nothing'" -- mission grade nothing trainer

# A class graded in one call: a folder's designs in name order, one that
# does not load a row with its error (and the status 1), a design name
# that a spreadsheet would take for a formula quoted, as CSV and JSON.
mkdir -p "$tmp/class"
cp data/designs/trainer.json "$tmp/class/alice.json"
printf '{"format": "rbt-design"' >"$tmp/class/bob.json"
sed 's/"name": "Trainer"/"name": "=HYPERLINK(1)"/' data/designs/trainer.json >"$tmp/class/carol.json"
check "mission grade: a folder as CSV, a header first" 1 '^file,login,design,mission,requirement,value,low,high,met,error,rbt_version,graded_at$' "" -- mission grade tutorial "$tmp/class" --csv
check "mission grade: each requirement a row, SI numbers and bounds" 1 "^$tmp/class/alice.json,[^,]*,Trainer,tutorial,takeoff,325\.[0-9]*,,340,true,," "" -- mission grade tutorial "$tmp/class" --csv
check "mission grade: a design that does not load is a row with its error" 1 "^$tmp/class/bob.json,[^,]*,,tutorial,,,,,false,\"$tmp/class/bob.json: line 1" "" -- mission grade tutorial "$tmp/class" --csv
check "mission grade: a formula is quoted as text" 1 "^$tmp/class/carol.json,[^,]*,\"'=HYPERLINK(1)\",tutorial,stall," "" -- mission grade tutorial "$tmp/class" --csv
check "mission grade: in JSON too, loaded false and its error" 1 '"loaded":	false' "" -- mission grade tutorial "$tmp/class" --json
rm "$tmp/class/bob.json"
check "mission grade: every design graded is status 0" 0 "carol.json" "" -- mission grade tutorial "$tmp/class"
check "mission grade: --csv and --json together is bad usage" 2 "" "not both" -- mission grade tutorial "$tmp/class" --csv --json
# A class's drop folder: made by the teacher (students add, none lists),
# a hand-in a new file under its own name, a folder others could change
# refused, and the report grading the copies again, a hand-in that claims
# another login flagged.
drop="$tmp/drop"
check "mission handin --setup makes the drop folder" 0 "is the class's drop folder (mode 1733)" "" -- mission handin --setup "$drop"
if [ "$(stat -c %a "$drop")" = 1733 ]; then ok "the drop folder is mode 1733"; else bad "the drop folder is mode 1733" "$(stat -c %a "$drop")"; fi
printf 'mission start tutorial\nset wing span_m 3 --panel 2\nmission handin %s\n' "$drop" |
    "$bin" --text >"$tmp/out" 2>&1
handed=$(ls "$drop" 2>/dev/null | head -1)
case $handed in
*-tutorial-*T*Z-[0-9a-f]*.json) ok "mission handin writes LOGIN-MISSION-UTC-RANDOM.json" ;;
*) bad "mission handin writes LOGIN-MISSION-UTC-RANDOM.json" "$(cat "$tmp/out")" ;;
esac
mkdir -p "$tmp/open-drop" && chmod 777 "$tmp/open-drop"
printf 'mission start tutorial\nmission handin %s\n' "$tmp/open-drop" | "$bin" --text >"$tmp/out" 2>&1
if grep -q "no sticky bit" "$tmp/out" && [ -z "$(ls "$tmp/open-drop")" ]; then
	ok "a drop folder others can change is refused"
else
	bad "a drop folder others can change is refused" "$(cat "$tmp/out")"
fi
ln -s "$drop" "$tmp/drop-link"
printf 'mission start tutorial\nmission handin %s\n' "$tmp/drop-link" | "$bin" --text >"$tmp/out" 2>&1
if grep -q "a link: give the folder itself" "$tmp/out"; then ok "a link to a drop folder is refused"; else bad "a link to a drop folder is refused" "$(cat "$tmp/out")"; fi
sed 's/"login":[^,]*,/"login": "mallory",/' "$drop/$handed" >"$drop/mallory-tutorial-x.json"
check "mission report grades the class again" 0 "passed, 2 attempts, FLAGGED" "" -- mission report "$drop"
check "mission report --csv: a row per login, a column per mission" 0 '^login,tutorial$' "" -- mission report "$drop" --csv
check "mission report --rank: a leaderboard by a requirement, best first" 0 "1\. [a-z_][a-z0-9_-]*  *2[0-9]\.[0-9] m/s" "" -- mission report "$drop" --rank stall
check "mission report --rank --csv: mission, rank, login, requirement, value" 0 '^tutorial,1,[^,]*,stall,2[0-9]\.' "" -- mission report "$drop" --rank stall_speed_m_s --csv
check "mission report --rank of a requirement no mission has is said" 1 "" "no mission in .* has a requirement 'glide'" -- mission report "$drop" --rank glide --csv
check "mission report of a folder that is not there is said" 1 "" "rbt: $tmp/nowhere: no such folder" -- mission report "$tmp/nowhere"
check "mission grade takes a hand-in, graded from its design" 0 ",tutorial,stall,27\.[0-9]*,,28,true," "" -- mission grade tutorial "$drop/$handed" --csv

# Two sessions at once on one home: each submission is kept (the progress
# file is read, added to and written under a lock), 8 at a time.
shared="$tmp/shared-home"
i=0
while [ $i -lt 4 ]; do
	printf 'mission start stubby-wing\nmission submit\n' |
	    XDG_DATA_HOME="$shared" "$bin" --text >/dev/null 2>&1 &
	printf 'mission start tail-heavy\nmission submit\n' |
	    XDG_DATA_HOME="$shared" "$bin" --text >/dev/null 2>&1 &
	i=$((i + 1))
done
wait
if XDG_DATA_HOME="$shared" "$bin" mission progress 2>&1 |
    grep -q "stubby-wing .*4 submissions" &&
    XDG_DATA_HOME="$shared" "$bin" mission progress 2>&1 |
    grep -q "tail-heavy .*4 submissions"; then
	ok "eight sessions submitting at once on one home lose none"
else
	bad "eight sessions submitting at once on one home lose none" \
	    "$(XDG_DATA_HOME="$shared" "$bin" mission progress 2>&1)"
fi

check "mission list --json lists the missions" 0 '"id":	"tutorial"' "" -- mission list --json
check "mission check --json says each file's result" 0 '"start_fails":	3' "" -- mission check missions/01-stubby-wing.json --json

# A lab-wide missions folder ($XDG_DATA_DIRS/rbt/missions) is read too.
mkdir -p "$tmp/lab/rbt/missions"
sed 's/"id": "stubby-wing"/"id": "lab-wing"/' missions/01-stubby-wing.json >"$tmp/lab/rbt/missions/lab.json"
if XDG_DATA_DIRS="$tmp/lab" "$bin" mission list | grep -q "lab-wing"; then
	ok "a lab-wide missions folder is read"
else
	bad "a lab-wide missions folder is read"
fi
# Named twice (an installation's folder is often in XDG_DATA_DIRS too), it
# is read once.
n=$(XDG_DATA_DIRS="$tmp/lab:$tmp/lab/." "$bin" mission list | grep -c "lab-wing")
if [ "$n" = 1 ]; then
	ok "a missions folder named twice is read once"
else
	bad "a missions folder named twice is read once" "lab-wing listed $n times"
fi
# A teacher's mission with a shipped mission's id is hidden, and said.
cp missions/01-stubby-wing.json "$tmp/lab/rbt/missions/same-id.json"
export XDG_DATA_DIRS="$tmp/lab"
check "a mission whose id is taken is named, and which file took it" 0 \
    "^Warning: .*same-id.json: id 'stubby-wing' is taken by .*01-stubby-wing.json" \
    "" -- mission list
unset XDG_DATA_DIRS
rm "$tmp/lab/rbt/missions/same-id.json"

# Outside a UTF-8 locale every character past ASCII is shown as <U+XXXX>,
# on standard output and error alike; in one it is itself, and what a
# terminal acts on is never.
if printf 'new "Caf\303\251"\n' | LC_ALL=C "$bin" --text 2>&1 |
    grep -q "^A new, empty design: Caf<U+00E9>\."; then
	ok "outside a UTF-8 locale, a name past ASCII is shown as <U+XXXX>"
else
	bad "outside a UTF-8 locale, a name past ASCII is shown as <U+XXXX>"
fi
if printf 'new "Caf\303\251"\n' | LC_ALL=C.UTF-8 "$bin" --text 2>&1 |
    grep -q "^A new, empty design: Caf$(printf '\303\251')\."; then
	ok "in a UTF-8 locale, it is itself"
else
	bad "in a UTF-8 locale, it is itself"
fi
check "an unknown option's escape is shown, not sent" 2 "" \
    "^rbt: unknown option '--<U+001B>\[2J'" -- "--$(printf '\033')[2J"
