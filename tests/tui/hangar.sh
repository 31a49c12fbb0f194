#!/bin/sh
# The full-screen hangar, driven as a player would in tmux: keys sent with
# send-keys, the screen read with capture-pane. One line per check:
# "[       OK ] tui: ..." or "[  FAILED  ] tui: ...".
#
# Usage: tests/tui/hangar.sh PATH/TO/rbt
# It waits for what it expects (up to a minute each) rather than sleeping a
# fixed time, so a slow machine is slower, not wrong.
# Locales: both
bin=$1
. "$(dirname "$0")/../tui_lib.sh"

# --- A session in the hangar ------------------------------------------------
start
wait_for "the hangar opens" "Remove Before Takeoff - hangar"
if [ "$utf8" = 1 ]; then
	wait_for "in a UTF-8 locale the boxes are UTF-8 lines" "^┌> Parts ─"
else
	wait_for "in the C locale the boxes are ASCII" "^+> Parts ---"
	no_mojibake "...and nothing else on the screen is past ASCII"
fi
wait_for "the help bar names the keys" "? keys  q quit"
keys ':'
wait_for "':' opens the command line" "^rbt>"
keys 'open trainer' Enter
wait_for "a design opened from the command line" "hangar - Trainer"
wait_for "its figures show" "static margin 23.5 % MAC"
wait_for "its parts are listed, the first selected" "> fuselage"
wait_for "the top view is drawn with its marks" "C"

keys Down
wait_for "Down selects the next part" "> wing"
keys Right
wait_for "Right moves the part aft, and the figures follow" \
    "static margin 28.7 % MAC"
wait_for "the change is said" "static margin 28.7 % MAC, stall"
wait_for "the title says it is not saved" "Trainer (not saved)"
keys D
wait_for "D puts the file's value under each figure that differs" \
    "$V  saved        23.5 % MAC   $V\$"
wait_for "...and names what it compares with" "Figures, and saved"
keys D
wait_for "D again: the figures alone" "$TL Figures $H"
keys u
wait_for "u undoes it" "static margin 23.5 % MAC"

keys Tab Tab
wait_for "Tab moves the focus to the figures" "> Figures"
# Mass, load to its maximum, margin, loading, C_D0, Oswald e: the stall.
keys Down Down Down Down Down Down Down Enter
wait_for "Enter on a figure asks why" "Why the stall speed is [0-9]"
keys Escape
wait_gone "Esc closes the page" "$H why stall $H"

keys B
wait_for "B shows the selected figure in big digits" "stall speed (m/s)"
wait_for "...drawn in blocks" "$V $BLOCK$BLOCK$BLOCK"
keys B
wait_gone "B again makes it small" "stall speed (m/s)"
keys p
wait_for "p plots the drag polar, sized to the page" "plot polar --width 74"
wait_for "with its words" "In words: The drag polar"
keys Escape
wait_gone "and Esc closes it" "plot polar --width"
keys ':'
wait_for "a command line for a section's polar" "^rbt>"
keys 'plot section 2412' Enter
wait_for "plot section draws to fit the page, not the text mode's 78" "c_d  *[0-9.]*$V\$"
keys Escape
wait_gone "and Esc closes it" "$H plot section 2412 $H"

keys '?'
wait_for "? lists every key" "The keys (the text mode's 'keys'"
keys Escape
wait_gone "and Esc closes it" "The keys (the text mode"

keys v
wait_for "v turns to the side view" "Side view (v)"
keys Tab
wait_for "Tab moves the focus to the parts" "> Parts"
keys Tab
wait_for "and to the drawing" "> Side view"
wait_gone "where a and s pan, so the bar does not offer add and save" "a add"
keys +
wait_for "+ zooms in" "zoom 2x"
keys 0
wait_for "0 shows the whole airplane again" "zoom 1x"
keys Enter
wait_for "Enter in the drawing says the view shown in words" \
    "side view, described:"
keys Escape
wait_gone "...and Esc closes its page" "$H describe side $H"

keys Tab Tab
wait_for "back in the parts" "> Parts"
keys a
wait_for "a opens the catalog's grid" "The catalog: 33 parts"
wait_for "with a card about the highlighted part" "the part $H"
wait_for "the first is highlighted and on the card" "$V Four-seat cabin fuselage *$V"
wait_for "at 80 columns the names take two columns, the card under them" \
    "> Four-seat cabin fuselage  *Slim glider fuselage"
keys Right
wait_for "the card follows the cursor" "$V Slim glider fuselage *$V"
keys Enter
wait_for "Enter pins the card" "pinned (Enter unpins)"
keys Left Down
wait_for "a pinned card stays on its part" "> Pressurised small-jet fuselage"
wait_for "...still the pinned one" "$V Slim glider fuselage *$V"
wait_for "...and beside it the part looked at, compared with it" \
    "630.0 kg heavier than pinned"
t resize-window -t game -x 110 -y 30
wait_for "a resize lays the grid out again, the highlight where it was" \
    "> Pressurised small-jet fuselage"
wait_for "...the pinned card still there" "$V Slim glider fuselage *$V"
t resize-window -t game -x 60 -y 20
wait_for "too small, the catalog waits" "the catalog waits"
t resize-window -t game -x 80 -y 24
wait_for "back at 80x24, the card still pinned" "$V Slim glider fuselage *$V"
keys Enter
wait_for "Enter again unpins it, and it follows again" \
    "$V Pressurised small-jet fuselage *$V"
keys_times 8 Down
keys Right
wait_for "the grid scrolls to the tanks" "$V Small fuel tank, 60 litres *$V"
keys a
wait_for "a adds the highlighted part" "Added Small fuel tank, 60 litres as 'tank'"
wait_for "and the hangar selects it" "> tank  "
keys u

# The wing designer: a slider, a typed value, the panels; Esc drops it all.
keys_times 12 Up
keys Down
wait_for "the wing selected" "> wing  "
keys w
wait_for "w opens the wing designer" "Wing designer: wing, panel 1 of 2"
wait_for "with the wing drawn from above" "from above"
wait_for "and from ahead" "from ahead"
wait_for "and its section" "section NACA 2412"
wait_for "and the figures it moves, stall onset among them" "stall at  *root"
keys_times 6 Down
wait_for "Down walks the parameters to the span" "> span .*2.5 m"
wait_for "what a step of it does to the figure selected" \
    "step +0.1 m: stall speed -0.3 m/s"
keys_times 7 Down
wait_for "a flap's slider shows the flaps-down figures it changes" \
    "stall flaps *24.8 m/s"
wait_for "...and what its step does to the figure selected in the hangar" \
    "step -0.1: stall speed unchanged"
keys L
wait_for "L on a flap's row draws the landing flaps' spanload live" \
    "flaps down: .clean ostall -max"
wait_for "...its c_l,max line and the stall's o's" "oooo"
keys Up Up
wait_for "a row that is not a flap's: the spanload at the cruise" \
    "c_l: \*cruise ostall -max (L)"
keys L
wait_for "L again: the section" "section NACA 2412"
keys_times 5 Up
wait_for "each with its limits and meaning" "0.05 to 40 m: root to tip"
keys Right
wait_for "Right moves the slider a step" "Set the span of 'wing' to 2.6 m"
wait_for "the title says it changed" "panel 1 of 2 (changed)"
wait_for "the figures follow at once" "span  *11.20 m"
keys 3 . 2 Enter
wait_for "typing a value sets it" "Set the span of 'wing' to 3.2 m"
keys 9 9 Enter
wait_for "a value out of range is refused in words" "! span_m must be a number from 0.05 to 40"
keys PgDn
wait_for "PgDn goes to the next panel" "panel 2 of 2"
keys PgDn
wait_for "then to all panels at once" "all 2 panels"
keys Escape
wait_for "Esc drops the changes, saying which" \
    "The designer's 1 change dropped (span_m on panel 1)"
wait_for "...and how to bring them back" "'u' brings it back"
wait_for "and the design is as it was" "static margin 23.5 % MAC"
keys u
wait_for "u right after brings the dropped changes back" \
    "The designer's 1 change put back"
wait_for "...the span of 3.2 m with them" "span  *12.40 m\|static margin 2[0-2]"
keys u
wait_for "u again takes them away" "static margin 23.5 % MAC"
keys w
wait_for "the designer again" "Wing designer: wing"
keys_times 6 Down
keys Right Right
wait_for "two slider steps" "span  *\[.*\] 2.7 m"
t resize-window -t game -x 60 -y 20
wait_for "too small, the designer waits and says the changes are kept" \
    "the designer waits, changes kept"
t resize-window -t game -x 80 -y 24
wait_for "back at 80x24 the designer is there, the steps still taken" \
    "span  *\[.*\] 2.7 m"
keys Enter
wait_for "Enter keeps the changes as commands" "The designer's 1 change kept"
wait_for "and the hangar's figures show them" "static margin 22.7 % MAC"
keys u
wait_for "one undo takes the span back" "static margin 23.5 % MAC"
# One panel, then all, then the one again: kept in the order of the last
# changes, the design ends as the designer's copy did.
keys w
wait_for "the designer for the order of changes" "Wing designer: wing"
keys_times 6 Down
keys Right PgDn PgDn
wait_for "all panels" "all 2 panels"
wait_for "with all panels, the span is the total" "> span .*5.6 m in all"
keys Right
wait_for "a step moves the total one step, the panels scaled together" \
    "> span .*5.7 m in all"
wait_for "...and says so" "all 2 panels together, to a total of 5.7 m"
keys PgUp PgUp
wait_for "panel 1 again" "panel 1 of 2 (changed)"
keys Right Enter
wait_for "the changes kept" "The designer's 2 changes kept"
keys ':' 'show wing span_m' Enter
wait_for "panel 1 ends at its last value" "panel 1 span (span_m)  2.7 m"
wait_for "panel 2 where all panels together put it" \
    "panel 2 span (span_m)  3.054 m"
keys Escape u
wait_for "one undo takes the designer's two changes back" "static margin 23.5 % MAC"
keys ':' 'show wing span_m' Enter
wait_for "...both of them" "panel 1 span (span_m)  2.5 m"
keys Escape
keys Up w
wait_for "a fuselage has its designer too" "Fuselage designer: fuselage"
wait_for "drawn from the side" "from the side"
keys Escape
wait_gone "and Esc leaves it" "Fuselage designer"
# An engine's: its propeller's rows follow its pitch.
keys Down Down Down Down w
wait_for "an engine has a designer" "Part designer: engine"
wait_for "a fixed-pitch propeller has a pitch" "propeller pitch .*0.79"
keys_times 12 Down
keys Right
wait_for "made constant-speed" "> fixed pitch .* no"
wait_for "it has a design speed instead" "prop design speed .*55 m/s"
wait_gone "and no pitch" "propeller pitch "
keys Escape
wait_gone "and Esc leaves it" "Part designer: engine"
keys Up Up Up Up

# The design has changes not saved: the first start only warns, the same
# again goes ahead and keeps them.
keys ':'
keys 'mission start stubby-wing' Enter
wait_for "a mission over unsaved changes warns first" \
    "has changes that are not saved"
keys ':'
keys 'mission start stubby-wing' Enter
wait_for "a mission's briefing opens as a page" "T.B.D.: Your predecessor left in a hurry"
keys Escape
wait_for "the mission line says how it stands, live" "0 of 3 met, not yet 'glide'"
keys ':'
keys 'set wing span_m 3.5 --panel 2' Enter
wait_for "and follows each change" "all 3 met; ':mission submit' hands it in"

keys ':'
keys 'set wing span_m 99 --panel 1' Enter
wait_for "a bad value is said, marked as an error" "^! "

keys ':' 'set wing span_m 3 --pan'
wait_for "a command half typed" "^rbt> set wing span_m 3 --pan"
t resize-window -t game -x 100 -y 30
wait_for "a resize keeps the command line and what is typed" \
    "^rbt> set wing span_m 3 --pan"
t resize-window -t game -x 80 -y 24
keys Escape
wait_gone "Esc puts it away" "^rbt> set wing"

keys '?'
wait_for "a page open when the window shrinks" "The keys (the text mode"
t resize-window -t game -x 60 -y 20
wait_for "a small screen says what it needs" "needs 80x24, have 60x20"
wait_for "...and that the page waits" "the page waits: make the window larger"
# page_width NAME COLUMNS: the open page's top line is that wide.
top_line_is() {
	n=$(screen_now | sed -n "/^$TL$TL$H The keys.*$TR$TR\$/p" |
	    tr -d '\n' | LC_ALL=C.UTF-8 wc -m)
	[ "$n" = "$1" ]
}
page_width() {
	if eventually top_line_is "$2"; then
		ok "$1"
	else
		bad "$1 (the page's top line is ${n:-not there} wide, not $2)"
	fi
}
t resize-window -t game -x 100 -y 30
page_width "a larger screen is used, the page still open over it" 100
t resize-window -t game -x 80 -y 24
page_width "back at 80x24 the page is laid out again" 80
keys Escape
wait_for "and the hangar under it is whole" "? keys  q quit"

keys q
wait_for "quitting with unsaved changes asks first" "not saved"
keys q
wait_for "q again leaves" "rbt ended: 0"
restored "the terminal is restored after quit"
stop_server

# --- Ways out that are not quit ----------------------------------------------
for sig in TERM HUP SEGV; do
	start
	wait_for "started for SIG$sig" "Remove Before Takeoff - hangar"
	pid=$(game_pid)
	if [ -n "$pid" ]; then
		kill -"$sig" "$pid"
	else
		bad "SIG$sig sent to the game (no game process found)"
	fi
	wait_for "SIG$sig ends the game" "rbt ended:"
	restored "the terminal is restored after SIG$sig"
	stop_server
done

# The window closed under it, with a page open: no signal comes, the
# terminal just goes; the game must notice and end, not spin. Built with
# AddressSanitizer, the game's leak check at exit can hang here for good:
# the hang-up leaves its process group orphaned, and LeakSanitizer's
# tracer then waits for a stop that never comes (about one run in
# twenty). What is tested is that the game ends, so this one game runs
# without the leak check; every other way out keeps it.
GAME_ENV="ASAN_OPTIONS=detect_leaks=0" start
wait_for "started for a closed window" "Remove Before Takeoff - hangar"
child=$(game_pid)
keys '?'
wait_for "a page is open" "The keys (the text mode"
t kill-server     # the window closed under it, the game left running
if [ -z "$child" ]; then
	echo "[  FAILED  ] tui: the game ends when its terminal goes (no game process found)"
elif eventually gone "$child"; then
	ok "the game ends when its terminal goes"
else
	echo "[  FAILED  ] tui: the game ends when its terminal goes (pid $child is still running)"
	kill -9 "$child"
fi

start
wait_for "started for Ctrl-C" "Remove Before Takeoff - hangar"
keys C-c
wait_for "Ctrl-C is a quit" "rbt ended: 0"
restored "the terminal is restored after Ctrl-C"
stop_server

# --- The mouse, when asked for: a click picks ------------------------------
start --mouse
wait_for "started with --mouse" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter
wait_for "a design open" "> fuselage"
# An SGR mouse report, as xterm sends it: press and release at column 5,
# row 5 (counted from 1): the third part, htail.
t send-keys -t game -l "$(printf '\033[<0;5;5M')"
t send-keys -t game -l "$(printf '\033[<0;5;5m')"
wait_for "a click picks a part" "> htail"
t send-keys -t game -l "$(printf '\033[<0;60;11M')"
t send-keys -t game -l "$(printf '\033[<0;60;11m')"
wait_for "a click in the figures focuses them and picks one" ">best L/D"
stop_server

# --- A mission's rules in the designer --------------------------------------
# The limits line gives the mission's range before the part's: the stubby
# wing lets the span go from 1 to 5 m, and nothing of the wing's place.
start
wait_for "the hangar for a mission's designer" "Parts"
keys ':'
keys 'mission start stubby-wing' Enter
wait_for "the mission starts" "stubby"
keys Escape Down w
wait_for "the wing's designer" "Wing designer: wing"
wait_for "a place the mission does not allow" "the mission: not this"
keys_times 6 Down
wait_for "the span's range, the mission's first" "the mission: 1 to 5; 0.05 to 40 m"
stop_server

# A mission at a high, hot field: the designer's figures are found where
# the hangar's are, and its title says where; the same stall speed in both.
start
wait_for "the hangar for a high field" "Parts"
keys ':' 'mission start hot-and-high' Enter
wait_for "hot-and-high's briefing" "Esc closes"
keys Escape
wait_gone "...closed" "Esc closes"
wait_for "its field among the hangar's figures" "field *1600 m"
wait_for "...and its stall speed" "stall speed *[0-9.]* m/s"
hangar_stall=$(screen_now | sed -n 's/.*stall speed *\([0-9.]*\) m\/s.*/\1/p' |
    head -n 1)
keys Down w
wait_for "the designer names the field and the day" \
    "designer: wing.*; field 1600 m, ISA +20"
wait_for "...and gives the hangar's stall speed, $hangar_stall m/s" \
    "stall speed $hangar_stall m/s"
stop_server

# --- Half blocks -----------------------------------------------------------
# With drawing utf8 a designer draws its views in half blocks; ASCII else.
start
wait_for "the hangar for half blocks" "Parts"
keys ':' 'drawing utf8' Enter
keys ':' 'open trainer' Enter
wait_for "the trainer open" "hangar - Trainer"
keys Down w
if [ "$utf8" = 1 ]; then
	wait_for "with drawing utf8 the designer's views are half blocks" "▄▄▄▄▄"
	# Braille: the same views in dots, two by four to a cell (U+2800 to
	# U+28FF), and no half block left; the scale bar still in letters.
	keys Escape ':' 'drawing braille' Enter
	wait_for "'drawing braille' said" "views in braille"
	keys w
	wait_for "with drawing braille the views are braille dots" "⣀⣀⣀⣀"
	wait_for "...the scale bar in letters" "|-*| [0-9.]* m"
	wait_gone "...and no half blocks" "▄▄▄"
	# Speech on: lines, neither dots nor half blocks.
	keys Escape ':' 'speech on' Enter w
	wait_for "the designer again, speech on" "Wing designer: wing"
	wait_gone "with speech on, no braille" "⣀⣀⣀"
else
	# A terminal that cannot show them: lines in ASCII, the setting kept.
	wait_for "the designer, drawing utf8" "Wing designer: wing"
	wait_for "...its views in ASCII lines" "|--*| [0-9.]* m"
	no_mojibake "...and nothing past ASCII"
	keys Escape ':' 'drawing braille' Enter o
	wait_for "'drawing braille' says it cannot here" "stay in ASCII all the same"
	keys Escape w
	wait_for "the designer, drawing braille" "Wing designer: wing"
	no_mojibake "...still nothing past ASCII"
fi
keys Escape ':' 'speech off' Enter
stop_server

# --- Faces -----------------------------------------------------------------
start --ascii
wait_for "--ascii draws the boxes in ASCII" "^+> Parts ---"
stop_server
RBT_LOCALE=C start
wait_for "so does a locale that is not UTF-8" "^+> Parts ---"
stop_server
start --text
wait_for "--text gives the text mode in a terminal too" "text mode"
stop_server
exit 0
