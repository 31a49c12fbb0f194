#!/bin/sh
# The tutorial played to its end in the full-screen face, doing only what
# T.B.D. says there: keys where he names keys, ':' and a command where he
# names a command. Each step waits for his next line, so a line that
# names what this face cannot do (a command the flight screen has no key
# for, 'wait 60' where time runs) stops the test at that step.
#
# Usage: tests/tui/tutorial.sh PATH/TO/rbt
bin=$1
. "$(dirname "$0")/../tui_lib.sh"

# T.B.D.'s lines are on the page an answer opens, then under the hangar
# once it is closed, or in the flight's log.

# close_page NAME: a page open ("Esc closes" on its rule) is closed with
# Esc, as it says; none open, nothing is pressed.
close_page() {
	if screen_now | grep -q "Esc closes"; then
		keys Escape
		wait_gone "$1" "Esc closes"
	fi
}

start
wait_for "the hangar opens, naming the tutorial" "'mission start tutorial'"
keys ':' 'mission start tutorial' Enter
wait_for "T.B.D. says to type ':' then 'design'" "Type ':' then 'design'"
keys Escape ':' 'design' Enter
keys Escape
wait_for "after 'design', he names the figures beside the parts" \
    "Parts on the left"
keys ':' 'figures' Enter
keys Escape
wait_for "after 'figures', he says how to ask why by keys" \
    "Tab to the$"
keys Tab Tab
# Down until the selected figure is the stall speed, as a player would:
# each press waited for until the selection has moved, so none is lost or
# doubled however slow the machine.
selected() { screen_now | grep -o '│>[a-zA-Z][a-zA-Z/ ]*[a-zA-Z]' | tail -1; }
moved() { [ "$(selected)" != "$1" ]; }
i=0
while [ $i -lt 30 ] && ! screen_now | grep -q ">stall speed"; do
	was=$(selected)
	keys Down
	eventually moved "$was" || break
	i=$((i + 1))
done
wait_for "Down reaches 'stall speed' in the figures" ">stall speed"
keys Enter
wait_for "Enter on it asks why" "why stall"
keys Escape
wait_for "Esc closes the page, and he says which change to make" \
    "Make the outer wing panels longer"
keys ':' 'set wing span_m 3.2 --panel 2' Enter
wait_for "the change made, he names ':view top'" "':view"
close_page "Esc closes the change's page"
keys ':' 'view top' Enter
wait_for "':view top' draws it on a page" "view top"
keys Escape
wait_for "Esc closes it, and he names the 'm' key" "Now 'm'"
keys m
wait_for "'m' gives the requirements" "the requirements"
keys Escape
wait_for "and he names the tag's keys" "'t' hangs the red REMOVE BEFORE"
keys t
wait_for "t hangs the tag" "notches"
keys_times 5 Down
wait_for "Down pulls it off: the flight, and he names PgUp" \
    "PgUp opens the throttle"
keys_times 10 PPage
wait_for "PgUp to full throttle: it lifts off, and he names the flight's keys" \
    "'l' levels off 300 m up"
keys l
wait_for "'l' has the helper level off" "levels off at"
keys w .
wait_for "'.' presses the right pedal" "Rudder [1-9][0-9]* % to the right"
keys /
wait_for "'/' gives the pedals back" "feet off\|helper's feet"
keys Escape
wait_for "Esc leaves the flight for the debrief" "Debrief"
keys Escape
wait_for "and he names the submit" "':mission submit'"
keys ':' 'mission submit' Enter
wait_for "':mission submit' passes the tutorial" "Passed"
