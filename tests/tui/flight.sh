#!/bin/sh
# The full-screen flight, driven in tmux: the tag pulled, a takeoff, the
# controls, pause and warp, an abort and the debrief; an unstable design
# that pitches away into the stall.
#
# Usage: tests/tui/flight.sh PATH/TO/rbt
# Locales: both
bin=$1
. "$(dirname "$0")/../tui_lib.sh"

start
wait_for "the hangar opens" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter
wait_for "the trainer open" "hangar - Trainer"

keys t
wait_for "t hangs the tag" "REMOVE BEFORE TAKEOFF"
wait_for "with the preflight warnings read first" "Preflight: nothing to report"
keys Escape
wait_for "Esc leaves the tag on, back in the hangar" "hangar - Trainer"
keys t Down
wait_for "Down pulls it a notch" "pulled 1 of 5 notches"
t resize-window -t game -x 100 -y 30
wait_for "a resize lays the tag out again, the notch still pulled" \
    "^$V *pulled 1 of 5 notches *$V\$"
t resize-window -t game -x 80 -y 24
wait_for "...and back at 80x24" "pulled 1 of 5 notches"
keys Down Down Down Down
wait_for "five notches take it off: the flight display" "Flight: Trainer"
wait_for "on the runway, throttle closed" "throttle    0 %"
wait_for "the attitude shown in numbers and a horizon" "attitude: pitch 0, bank 0 deg"
keys + +
wait_for "+ opens the throttle too, for keyboards without PgUp" "throttle   20 %"
keys -
wait_for "- closes it a step" "throttle   10 %"
keys_times 9 PPage
wait_for "PgUp opens the throttle, a command at a time" "throttle  100 %"
keys w w w
wait_for "w warps time, up to 8 times here" "warp 8x"
wait_for "it lifts off, and says so" "lift-off at"
wait_for "and climbs" "height    [1-9][0-9]* m"
keys Space
wait_for "Space holds the flight" "PAUSED"
keys i
wait_for "i shows every reading on a page" "Instruments at "
wait_for "...over the flight display, not the hangar" "Flight: Trainer  [0-9.]* s"
keys Escape
wait_gone "Esc closes it" "Instruments at "
keys Space
wait_for "and lets it go on" "  flying "
keys Up
wait_for "Up raises the pitch it holds" "holds 11"
keys Right
wait_for "Right banks it, and the horizon says so" "bank 5 deg"
wait_for "the slip ball sits in its tube beside the helper's rudder" "slip      (.*) helper -*[0-9]* %"
keys .
wait_for "the . key takes the pedals from the helper, more to the right" \
    "Rudder [1-9][0-9]* % to the right"
keys /
wait_for "/ takes the feet off the pedals" ") feet off"
keys .
wait_for "from there the . key pushes the right pedal" "Rudder 10 % to the right"
keys .
wait_for "and further" "Rudder 20 % to the right"
wait_for "the gauge shows the rudder" ") rudder 20 %"
keys ,
wait_for "and , the left one: back to 10 %" ") rudder 10 %"
t resize-window -t game -x 60 -y 20
wait_for "a small screen holds the flight and says why" "the flight is held: make the window larger"
t resize-window -t game -x 80 -y 24
wait_for "back at 80x24 it shows the flight, still held" "PAUSED"
wait_for "...and says why, and how to go on" "Held while the screen was too small: Space flies on"
keys Space
keys x
wait_for "x aborts it, the reason in words" "Ended: aborted in the air"
keys Escape
wait_for "Esc gives the debrief" "Debrief of the Trainer flight"
wait_for "how it ended, with the numbers" "how it ended *aborted in the air"
keys PgDn PgDn PgDn PgDn
wait_for "and its plots, each in words too" "In words: .* against time"
keys Escape
wait_for "then the hangar, the design kept" "hangar - Trainer"

# An unstable design: warned before the pull, it pitches away after
# lift-off and stalls.
keys ':' 'move cabin 2' Enter
wait_for "the cabin moved aft" "UNSTABLE"
keys t
wait_for "the preflight warns it will pitch away" "Preflight: unstable in pitch"
keys Down Down Down Down Down
wait_for "pulled anyway" "Flight: Trainer"
keys_times 10 PPage
keys w
wait_for "after lift-off it pitches up into the stall warning" "stall warning"
keys x Escape
wait_for "the debrief" "Debrief of the Trainer flight"
keys Escape
keys q q
wait_for "and it leaves" "rbt ended:"
restored "the terminal is restored after a flight"
stop_server

# Ctrl-C in the flight: out of it, to the debrief, and on to the quit
# question the hangar asks (not ignored, nor kept for later).
start
wait_for "the hangar again" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter ':' 'move cabin 0.1' Enter
wait_for "a change not saved" "Trainer (not saved)"
keys t Down Down Down Down Down
wait_for "flying again" "Flight: Trainer"
keys C-c
wait_for "Ctrl-C leaves the flight, and the game asks about the change" \
    "':quit' again"
keys q
wait_for "then q leaves" "rbt ended: 0"
stop_server

# A vt100's terminfo has no PgUp, yet terminals send ESC [ 5 ~: it must
# still open the throttle, not read as Esc (which would end the flight).
TERM_FOR_TEST=vt100 start
wait_for "a vt100 hangar" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter t Down Down Down Down Down
wait_for "flying on a vt100" "Flight: Trainer"
keys PPage PPage
wait_for "PgUp opens the throttle on a vt100" "throttle   20 %"
wait_for "...and the flight goes on" "Flight: Trainer"
stop_server

# In aviation units the path beside the gauges is in feet, as they are.
start
wait_for "a hangar for aviation units" "Remove Before Takeoff - hangar"
keys ':' 'units aviation' Enter ':' 'open trainer' Enter t Down Down Down \
    Down Down
wait_for "flying in aviation units" "Flight: Trainer"
keys_times 10 PPage
keys w w w
wait_for "...it lifts off" "lift-off at"
wait_for "the path's height in feet" "height (ft)"
wait_gone "...and no metres on its axes" "(m)"
exit 0
