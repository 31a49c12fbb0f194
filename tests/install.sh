#!/bin/sh
# `make install` and `make uninstall` as a player without root, or a
# packager with DESTDIR, would run them: into a temporary prefix, with the
# installed copy built in a tree of its own (so the repository's build/ and
# its rbt keep their DATADIR), then the INSTALLED program run from / with
# a home of its own and no RBT_DATA_DIR: it must find its data, its
# missions and its man page by itself. Uninstall must leave nothing. All
# of it happens under one temporary folder, removed at the end. One line
# per check: "[       OK ] install: ..." or "[  FAILED  ] install: ...".
#
# Usage: tests/install.sh PATH/TO/rbt (only says which tree it tests; the
# tree is the one this script is in)
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

ok() { echo "[       OK ] install: $1"; }
bad() { echo "[  FAILED  ] install: $1"; shift; for l in "$@"; do echo "    $l"; done; }

prefix=$tmp/prefix
stage=$tmp/stage
jobs=$(nproc 2>/dev/null || echo 2)

# make in the tree, into $tmp/build. What a calling make passes down (make
# test's jobserver, make check's sanitizer flags, -Werror, its BUILD and
# BIN) and the caller's install variables are left out: this is a plain
# build, as a player would make it.
mk() {
	(cd "$root" && env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u MAKEOVERRIDES \
	    -u CFLAGS -u LDFLAGS -u WERROR -u BUILD -u BIN -u PREFIX -u BINDIR \
	    -u DATADIR -u MANDIR -u DESTDIR \
	    make --no-print-directory -j"$jobs" BUILD="$tmp/build" \
	    BIN="$tmp/build/rbt" "$@") >"$tmp/make.log" 2>&1
}

# The installed program as a player runs it: from /, a home of its own,
# no data directory named, and no lab-wide mission folder of this machine.
mkdir -p "$tmp/home"
run() {
	(cd / && env -u RBT_DATA_DIR HOME="$tmp/home" \
	    XDG_DATA_HOME="$tmp/home/.local/share" \
	    XDG_CONFIG_HOME="$tmp/home/.config" \
	    XDG_STATE_HOME="$tmp/home/.local/state" \
	    XDG_DATA_DIRS="$tmp/home/no-lab" "$@")
}

# A tree of all that is under a folder, to compare before and after.
listing() { (cd "$1" && find . | LC_ALL=C sort); }

datadir_stamp_before=$(cat "$root/build/.datadir" 2>/dev/null)

# --- make install PREFIX=... ----------------------------------------------
# A prefix has its bin and share before anything is installed in it.
mkdir -p "$prefix/bin" "$prefix/share"
listing "$prefix" >"$tmp/before"
if mk install PREFIX="$prefix"; then
	ok "make install PREFIX=DIR, built in a BUILD tree of its own"
else
	bad "make install PREFIX=DIR, built in a BUILD tree of its own" \
	    "$(tail -n 15 "$tmp/make.log")"
	exit 0
fi

missing=""
for f in bin/rbt share/rbt/parts.json share/rbt/designs/trainer.json \
    share/rbt/airfoils/clmax.json share/man/man6/rbt.6; do
	[ -f "$prefix/$f" ] || missing="$missing $f"
done
for m in "$root"/missions/*.json; do
	[ -f "$prefix/share/rbt/missions/$(basename "$m")" ] ||
	    missing="$missing share/rbt/missions/$(basename "$m")"
done
if [ -z "$missing" ] && [ -x "$prefix/bin/rbt" ]; then
	ok "the program, its data, the missions and the man page are installed"
else
	bad "the program, its data, the missions and the man page are installed" \
	    "missing:$missing"
fi
if cmp -s "$root/docs/rbt.6" "$prefix/share/man/man6/rbt.6"; then
	ok "the man page is docs/rbt.6, in man6"
else
	bad "the man page is docs/rbt.6, in man6" "it differs"
fi

rbt=$prefix/bin/rbt
run "$rbt" analyze trainer >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && grep -q "static margin" "$tmp/out"; then
	ok "the installed rbt analyze trainer"
else
	bad "the installed rbt analyze trainer" "exit status $rc" \
	    "$(head -c 300 "$tmp/err")"
fi
run "$rbt" analyze trainer --json >"$tmp/out" 2>"$tmp/err"
if grep -q "\"file\":.*\"$prefix/share/rbt/designs/trainer.json\"" "$tmp/out"; then
	ok "it reads the starter design from the installed DATADIR"
else
	bad "it reads the starter design from the installed DATADIR" \
	    "$(grep '"file"' "$tmp/out")" "$(head -c 300 "$tmp/err")"
fi

run "$rbt" mission list >"$tmp/out" 2>"$tmp/err"
rc=$?
set -- "$root"/missions/*.json
want=$#
got=$(grep -c '^  [a-z0-9_-]*  ' "$tmp/out")
if [ "$rc" -eq 0 ] && grep -q '^  stubby-wing ' "$tmp/out" && [ "$got" -eq "$want" ] &&
    ! grep -q -i warning "$tmp/out" "$tmp/err"; then
	ok "the installed rbt mission list: the $want shipped missions, once each"
else
	bad "the installed rbt mission list: the $want shipped missions, once each" \
	    "exit status $rc, $got listed" "$(head -c 400 "$tmp/out")" \
	    "$(head -c 300 "$tmp/err")"
fi

run "$rbt" mission check "$prefix/share/rbt/missions/01-stubby-wing.json" \
    >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ]; then
	ok "the installed rbt mission check of an installed mission"
else
	bad "the installed rbt mission check of an installed mission" \
	    "exit status $rc" "$(head -c 300 "$tmp/out")" "$(head -c 300 "$tmp/err")"
fi

# A student's design: the mission's start with its solution, saved.
printf 'mission start stubby-wing\nset wing span_m 3.5 --panel 2\nsave %s\n' \
    "$tmp/student.json" | run "$rbt" --text >"$tmp/out" 2>&1
run "$rbt" mission grade stubby-wing "$tmp/student.json" --json \
    >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && grep -q '"passed":[[:space:]]*true' "$tmp/out"; then
	ok "the installed rbt mission grade: the solution passes"
else
	bad "the installed rbt mission grade: the solution passes" \
	    "exit status $rc" "$(head -c 300 "$tmp/out")" "$(head -c 300 "$tmp/err")"
fi
run "$rbt" mission grade stubby-wing trainer >"$tmp/out" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && grep -q 'not passed: 0 of 3 met' "$tmp/out"; then
	ok "the installed rbt mission grade: the starter fails, exit status 0"
else
	bad "the installed rbt mission grade: the starter fails, exit status 0" \
	    "exit status $rc" "$(head -c 300 "$tmp/out")" "$(head -c 300 "$tmp/err")"
fi

if command -v man >/dev/null 2>&1; then
	MANWIDTH=80 man -l "$prefix/share/man/man6/rbt.6" >"$tmp/out" 2>"$tmp/err"
	rc=$?
	if [ "$rc" -eq 0 ] && grep -q "Remove Before Takeoff" "$tmp/out" &&
	    ! [ -s "$tmp/err" ]; then
		ok "man -l renders the installed page"
	else
		bad "man -l renders the installed page" "exit status $rc" \
		    "$(head -c 300 "$tmp/err")"
	fi
	found=$(MANPATH="$prefix/share/man" man -w rbt 2>/dev/null)
	if [ "$found" = "$prefix/share/man/man6/rbt.6" ]; then
		ok "man finds it by name with MANPATH=PREFIX/share/man"
	else
		bad "man finds it by name with MANPATH=PREFIX/share/man" "got '$found'"
	fi
else
	ok "man -l renders the installed page (no man here: skipped)"
fi

# --- make uninstall PREFIX=... --------------------------------------------
if mk uninstall PREFIX="$prefix"; then
	ok "make uninstall PREFIX=DIR"
else
	bad "make uninstall PREFIX=DIR" "$(tail -n 15 "$tmp/make.log")"
fi
listing "$prefix" >"$tmp/after"
if cmp -s "$tmp/before" "$tmp/after"; then
	ok "uninstall leaves the prefix as it was before install"
else
	bad "uninstall leaves the prefix as it was before install" \
	    "$(diff "$tmp/before" "$tmp/after" | sed -n 's/^> //p' | head -n 10)"
fi

# --- make install DESTDIR=... PREFIX=/opt/rbt -----------------------------
opt_before=no
[ -e /opt/rbt ] && opt_before=yes
if mk install DESTDIR="$stage" PREFIX=/opt/rbt; then
	ok "make install DESTDIR=STAGE PREFIX=/opt/rbt"
else
	bad "make install DESTDIR=STAGE PREFIX=/opt/rbt" "$(tail -n 15 "$tmp/make.log")"
fi
missing=""
for f in bin/rbt share/rbt/parts.json share/rbt/missions/01-stubby-wing.json \
    share/man/man6/rbt.6; do
	[ -f "$stage/opt/rbt/$f" ] || missing="$missing $f"
done
outside=$(cd "$stage" && find . ! -type d | grep -v '^\./opt/rbt/' | head -n 5)
if [ -z "$missing" ] && [ -z "$outside" ]; then
	ok "with DESTDIR every file lands under STAGE/opt/rbt"
else
	bad "with DESTDIR every file lands under STAGE/opt/rbt" \
	    "missing:$missing" "outside: $outside"
fi
if [ "$opt_before" = no ] && [ -e /opt/rbt ]; then
	bad "with DESTDIR nothing is written to /opt/rbt itself" "/opt/rbt is there"
else
	ok "with DESTDIR nothing is written to /opt/rbt itself"
fi
# The staged program looks for its data where it will be, not in the stage.
run "$stage/opt/rbt/bin/rbt" version >"$tmp/out" 2>"$tmp/err"
if [ -d /opt/rbt/share/rbt ] || grep -q "at /opt/rbt/share/rbt;" "$tmp/err"; then
	ok "the staged program looks for its data in /opt/rbt/share/rbt"
else
	bad "the staged program looks for its data in /opt/rbt/share/rbt" \
	    "$(head -c 300 "$tmp/err")"
fi
run "$stage/opt/rbt/bin/rbt" --data-dir "$stage/opt/rbt/share/rbt" mission list \
    >"$tmp/out" 2>"$tmp/err"
if grep -q '^  stubby-wing ' "$tmp/out"; then
	ok "the staged data directory is whole (mission list with --data-dir)"
else
	bad "the staged data directory is whole (mission list with --data-dir)" \
	    "$(head -c 300 "$tmp/out")" "$(head -c 300 "$tmp/err")"
fi
if mk uninstall DESTDIR="$stage" PREFIX=/opt/rbt; then
	ok "make uninstall DESTDIR=STAGE PREFIX=/opt/rbt"
else
	bad "make uninstall DESTDIR=STAGE PREFIX=/opt/rbt" "$(tail -n 15 "$tmp/make.log")"
fi
# Left: at most the empty folders above what install made its own
# (BINDIR and PREFIX/share are shared with other programs).
left=$(cd "$stage" && find . ! -type d; cd "$stage" && find . -type d ! -empty |
    grep -v -x -e . -e ./opt -e ./opt/rbt)
kept=$(cd "$stage" && find . -type d -empty | LC_ALL=C sort | tr '\n' ' ')
if [ -z "$left" ]; then
	ok "uninstall with DESTDIR leaves no file (empty folders left: $kept)"
else
	bad "uninstall with DESTDIR leaves no file (empty folders left: $kept)" "$left"
fi

# --- the repository's own build -------------------------------------------
if [ "$(cat "$root/build/.datadir" 2>/dev/null)" = "$datadir_stamp_before" ]; then
	ok "the repository's build/ keeps its DATADIR"
else
	bad "the repository's build/ keeps its DATADIR" \
	    "build/.datadir was '$datadir_stamp_before', now '$(cat "$root/build/.datadir")'"
fi
exit 0
