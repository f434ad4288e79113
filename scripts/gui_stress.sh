#!/usr/bin/env bash
# GUI stress (not in CI; docs/RELIABILITY.md records the results): chute-gui under a virtual X server receives
# random commands for DURATION seconds, as a user with a keyboard and a mouse would give them:
#  - keys: its shortcuts (play/pause, step, N steps, reset, angle up/down, faster/slower, seams, tilt, fit, zoom,
#    presentation mode, colour modes, the snapshot dialog and the user guide), values typed into the fields
#    reached with Tab (valid, out-of-range and garbage values), the menus walked with Alt and the arrow keys
#    (Simulation, View, Export, Explore, Reproduce, Help: every command without a shortcut, figure runs
#    included), presets from File > New from preset, scenario files opened with Ctrl+O (valid, corrupt, missing);
#  - the mouse: clicks, double-clicks, Shift+clicks (obstacles) and drags (the spring on a disk, or a pan) on the
#    view, the wheel over the view, the Controls panel and the plots, clicks and drags on the timeline (scrubber,
#    Live / Replay / Continue), clicks in the Controls panel and on the plots.
# It must neither crash nor, in a sanitizer build, report anything, and its keys must keep working: every
# PROBE commands (and at the end) F1 must open the user guide, and Ctrl+Q must quit at the end.
# Build the GUI with the `asan` preset for the sanitizer run: CHUTE_GUI=build/asan/app/chute-gui scripts/gui_stress.sh 600
# Usage: scripts/gui_stress.sh [DURATION_S=600] [SEED=1]
#   CHUTE_GUI=PATH (default build/asan/app/chute-gui), STRESS_LOG=FILE (default out/gui_stress.log; the commands
#   go to FILE.keys), STRESS_PROBE=N (default 25), STRESS_SHOTS=DIR (a screenshot every 20 commands),
#   STRESS_SLOW=1 (the GUI stopped half of the time: as slow as the ASan build, with a release build).
set -euo pipefail
SELF="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"
cd "$(dirname "$0")/.."
DURATION=${1:-600}
SEED=${2:-1}
GUI=${CHUTE_GUI:-build/asan/app/chute-gui}
LOG=${STRESS_LOG:-out/gui_stress.log}
PROBE=${STRESS_PROBE:-25}

if [ -z "${GUI_STRESS_INSIDE_X:-}" ]; then
  [ -x "$GUI" ] || { echo "gui_stress: $GUI not built" >&2; exit 1; }
  for t in xdotool xprop xwininfo xvfb-run; do
    command -v $t >/dev/null || { echo "gui_stress: needs $t (scripts/install-deps.sh)" >&2; exit 1; }
  done
  mkdir -p "$(dirname "$LOG")"
  export ASAN_OPTIONS=detect_leaks=0:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
  rc=0
  GUI_STRESS_INSIDE_X=1 xvfb-run -a -s "-screen 0 1600x1000x24" bash "$SELF" "$DURATION" "$SEED" || rc=$?
  if grep -E "ERROR: AddressSanitizer|runtime error|SUMMARY: " "$LOG"; then
    echo "gui_stress: sanitizer report in $LOG" >&2
    exit 1
  fi
  echo "gui_stress: no sanitizer report ($LOG)"
  exit $rc
fi

# ---- From here on, inside the virtual X server. ----
set +e
FILES=$(mktemp -d)
trap 'rm -rf "$FILES"' EXIT
# Files for File > Open scenario: a valid scenario, a corrupt one and one that is out of range.
echo '{"n": 150, "angle_deg": 24}' >"$FILES/good.json"
echo '{"n": 150, "angle_deg": ' >"$FILES/corrupt.json"
echo '{"n": 150, "angle_deg": 400}' >"$FILES/range.json"
# Settings of its own: the run neither depends on nor changes the user's remembered layout, theme and files.
export XDG_CONFIG_HOME="$FILES/config"
KEYS="$LOG.keys"
: >"$KEYS"
say() { echo "$*" >>"$KEYS"; }
fail() { echo "gui_stress: $*" >&2; say "FAIL $*"; kill "$gui" 2>/dev/null; exit 1; }

"$GUI" --preset demo --size 1400x900 >"$LOG" 2>&1 &
gui=$!
# STRESS_SLOW=1: the GUI is stopped half of the time (30 ms on, 30 ms off), about as slow as the ASan build, so
# that timing races between the GUI and the commands show up with a release build too.
if [ -n "${STRESS_SLOW:-}" ]; then
  (while kill -STOP $gui 2>/dev/null; do sleep 0.03; kill -CONT $gui 2>/dev/null; sleep 0.03; done) &
fi
main=""
for _ in $(seq 60); do
  main=$(xdotool search --all --pid $gui --onlyvisible --name "granular flow" 2>/dev/null | head -1)
  [ -n "$main" ] && break
  sleep 1
done
[ -n "$main" ] || fail "no chute-gui window after 60 s"
root=$(printf '%d' "$(xwininfo -root | awk '/Window id:/ {print $4}')")
sleep 5
# The windows at start: the main window and the GL view's native child window. Any other visible window of
# the GUI is one a command opened: a dialog, a menu or a combo box's list (closed before the next command) or a
# tooltip (left alone: it takes no input).
base=" $(xdotool search --pid $gui --onlyvisible 2>/dev/null | tr '\n' ' ') "
view=$(for w in $base; do [ "$w" != "$main" ] && xwininfo -id "$w" |
  awk -v w="$w" '/Width:/ {a=$2} /Height:/ {b=$2} END {print a * b, w}'; done | sort -n | tail -1 | cut -d' ' -f2)
[ -n "$view" ] || fail "the GL view has no native window"

viewable() { xwininfo -id "$1" 2>/dev/null | grep -q IsViewable; }
wintype() { xprop -id "$1" _NET_WM_WINDOW_TYPE 2>/dev/null | grep -o '_NET_WM_WINDOW_TYPE_[A-Z_]*' | head -1; }
opened() {
  for w in $(xdotool search --pid $gui --onlyvisible 2>/dev/null); do
    case "$base" in *" $w "*) continue ;; esac
    [ "$(wintype "$w")" = _NET_WM_WINDOW_TYPE_TOOLTIP ] || echo "$w"
  done
}
# Where the X input focus is: main, view, another window of the GUI (its name), or root / none.
where() {
  local f
  f=$(xdotool getwindowfocus -f 2>/dev/null) || { echo none; return; }
  case "$f" in
    "$main") echo main ;; "$view") echo view ;; "$root") echo root ;;
    *) echo "$f:$(xdotool getwindowname "$f" 2>/dev/null | tr ' ' '_')" ;;
  esac
}
closed=0
# Closes what the last command opened, the newest window first, each one before the next is looked at (a file
# dialog's "not found" box closes before the dialog). It waits for each window to be unmapped: if the main
# window were focused while a modal dialog is still up, Qt would hand the focus back to the dialog with a
# timestamp older than the focus change xdotool just made, the X server would ignore that, and Qt would be left
# without an active window while the X focus sits on the main window, so that no later focus change reaches Qt
# and no shortcut works again (docs/RELIABILITY.md, "Why the keys stopped").
close_opened() {
  local w i
  for _ in $(seq 20); do
    w=$(opened | tail -1)
    [ -n "$w" ] || return 0
    xdotool windowfocus --sync "$w" 2>/dev/null
    xdotool key Escape 2>/dev/null
    closed=$((closed + 1))
    for i in $(seq 100); do viewable "$w" || break; sleep 0.1; done
    if viewable "$w"; then # not a dialog (a floating dock?): logged, and left alone from now on
      say "WARN window $w ($(xdotool getwindowname "$w" 2>/dev/null)) still open 10 s after Escape"
      base="$base$w "
    fi
  done
}
focus_main() {
  close_opened
  xdotool windowfocus --sync "$main" 2>/dev/null
}
# The keys must be seen to arrive: F1 opens the user guide within 20 s (the ASan GUI is slow).
probes=0
probe() {
  local i
  focus_main
  xdotool key F1 2>/dev/null
  for i in $(seq 100); do
    if xdotool search --all --pid $gui --onlyvisible --name "^Chute user guide" >/dev/null 2>&1; then
      probes=$((probes + 1))
      close_opened
      return 0
    fi
    sleep 0.2
  done
  return 1
}
rss() { awk '/VmRSS/ {print $2}' /proc/$gui/status 2>/dev/null; }
rss_first=$(rss)
rss_max=$rss_first

probe || fail "keys do not reach chute-gui (F1 opened no window)"
[ -z "$(opened)" ] || fail "Escape did not close the user guide"
closed=0
RANDOM=$SEED
# Key commands: play/pause, step, N steps, reset, angle +-1, faster/slower, seams, tilt, fit, zoom in/out,
# presentation mode, colour modes, sticks, bold clusters, the PNG snapshot dialog and the user guide (both
# dismissed before the next command). FIELD, MENU, PRESET and OPEN are compound key commands; the upper-case
# names after them are mouse commands (below), about a third of all commands.
cmds=(space Right shift+Right ctrl+r ctrl+Up ctrl+Down plus minus g t f ctrl+plus ctrl+minus F11 Escape
  1 2 3 4 v b ctrl+e F1 Escape Escape FIELD FIELD FIELD FIELD MENU MENU MENU PRESET OPEN
  VIEW_CLICK VIEW_CLICK VIEW_DOUBLE VIEW_SHIFT VIEW_SHIFT VIEW_DRAG VIEW_DRAG VIEW_DRAG VIEW_WHEEL VIEW_WHEEL
  TIMELINE_CLICK TIMELINE_CLICK TIMELINE_DRAG PANEL_CLICK PANEL_WHEEL PLOTS_CLICK PLOTS_WHEEL)
values=(0.3 0.75 25 -3 1e9 abc 0 2.5e-5 400 1e-3 60 "" 1,5)
menus=(alt+s alt+v alt+e alt+r alt+h) # not File: its last entry quits
files=(good.json corrupt.json range.json missing.json)
downs() { for _ in $(seq "$1"); do xdotool key Down 2>/dev/null; done; }

# Mouse regions, from the windows' geometry at the time of the command (presentation mode and captions move
# them): the view is the GL window; the timeline bar is the strip under it; the Controls dock is left of it
# (below its title bar); the Plots dock fills the width below the timeline (below its title bar). A region
# that is not shown (presentation mode hides the docks) falls back to the view. The menu bar and the docks'
# title bars (float / close buttons) are never clicked.
geom() { # window -> "x y w h" in root coordinates (xdotool getwindowgeometry doubles a child window's offset)
  xwininfo -id "$1" 2>/dev/null | awk '/Absolute upper-left X/ {x=$4} /Absolute upper-left Y/ {y=$4}
    /Width:/ {w=$2} /Height:/ {h=$2} END {print x, y, w, h}'
}
# No $RANDOM in a subshell: bash reseeds it there from the pid and the clock, and the run would not follow its
# seed. So these set variables: R (rnd), PX PY (point).
rnd() { R=$(($1 + RANDOM % ($2 - $1 + 1))); }
TIMELINE_H=28 # the bar under the view: Live, Replay, the scrubber, Continue from here
point() { # region -> a random point PX PY in it
  local x0 y0 x1 y1
  read -r MX MY MW MH <<<"$(geom "$main")"
  read -r vx vy vw vh <<<"$(geom "$view")"
  local tb=$((vy + vh)) # top of the timeline bar
  x0=$((vx + 4)) x1=$((vx + vw - 4)) y0=$((vy + 4)) y1=$((vy + vh - 4))
  case "$1" in
    TIMELINE) y0=$((tb + 4)) y1=$((tb + TIMELINE_H - 4)) ;;
    PANEL) [ $((vx - MX)) -gt 120 ] && x0=$((MX + 8)) x1=$((vx - 12)) y0=$((vy + 30)) y1=$((tb - 8)) ;;
    PLOTS) [ $((MY + MH - 30 - (tb + TIMELINE_H + 36))) -gt 60 ] &&
      x0=$((MX + 8)) x1=$((MX + MW - 8)) y0=$((tb + TIMELINE_H + 36)) y1=$((MY + MH - 30)) ;;
  esac
  rnd $x0 $x1
  PX=$R
  rnd $y0 $y1
  PY=$R
}
drag() { # from a random point of region $1, 2-8 moves of up to 120 px inside the window (not the menu bar), release
  local k
  point "$1"
  xdotool mousemove --sync "$PX" "$PY" mousedown 1 2>/dev/null
  rnd 2 8
  for k in $(seq $R); do
    PX=$((PX + RANDOM % 241 - 120))
    PY=$((PY + RANDOM % 241 - 120))
    PX=$((PX < MX + 2 ? MX + 2 : PX > MX + MW - 3 ? MX + MW - 3 : PX))
    PY=$((PY < MY + 30 ? MY + 30 : PY > MY + MH - 3 ? MY + MH - 3 : PY))
    xdotool mousemove "$PX" "$PY" 2>/dev/null
    sleep 0.05
  done
  xdotool mouseup 1 2>/dev/null
}

end=$(($(date +%s) + DURATION))
n=0
mouse=0
while [ "$(date +%s)" -lt "$end" ]; do
  kill -0 $gui 2>/dev/null || fail "chute-gui died after $n commands"
  focus_main
  cmd=${cmds[RANDOM % ${#cmds[@]}]}
  case "$cmd" in
    FIELD) # Tab to some field, type a value key by key, apply it with Enter (or leave it with Escape)
      k=$((1 + RANDOM % 40))
      for _ in $(seq $k); do xdotool key Tab 2>/dev/null; done
      v=${values[RANDOM % ${#values[@]}]}
      xdotool key ctrl+a 2>/dev/null
      [ -n "$v" ] && xdotool type --delay 40 -- "$v" 2>/dev/null
      if [ $((RANDOM % 4)) -eq 0 ]; then xdotool key Escape; else xdotool key Return; fi 2>/dev/null
      cmd="FIELD:$v" ;;
    MENU) # open a menu with its Alt mnemonic and trigger its k-th entry (submenus opened with Right)
      m=${menus[RANDOM % ${#menus[@]}]}
      k=$((RANDOM % 22))
      xdotool key "$m" 2>/dev/null
      sleep 0.3
      downs $k
      xdotool key Right Return 2>/dev/null
      cmd="MENU:$m:$k" ;;
    PRESET) # File > New from preset > k-th preset
      k=$((RANDOM % 16))
      xdotool key alt+f 2>/dev/null
      sleep 0.3
      xdotool key Right 2>/dev/null
      downs $k
      xdotool key Return 2>/dev/null
      cmd="PRESET:$k" ;;
    OPEN) # File > Open scenario: the file name typed into the dialog
      f=${files[RANDOM % ${#files[@]}]}
      xdotool key ctrl+o 2>/dev/null
      sleep 1
      xdotool type --delay 20 -- "$FILES/$f" 2>/dev/null
      xdotool key Return 2>/dev/null
      cmd="OPEN:$f" ;;
    *_CLICK | VIEW_DOUBLE | VIEW_SHIFT) # a left click (two, or with Shift) at a random point of the region
      point "${cmd%_*}"
      xdotool mousemove --sync "$PX" "$PY" 2>/dev/null
      case "$cmd" in
        VIEW_DOUBLE) xdotool click --repeat 2 --delay 60 1 2>/dev/null ;;
        VIEW_SHIFT) xdotool keydown shift click 1 keyup shift 2>/dev/null ;;
        *) xdotool click 1 2>/dev/null ;;
      esac
      mouse=$((mouse + 1))
      cmd="$cmd:$PX,$PY" ;;
    *_DRAG)
      drag "${cmd%_*}"
      mouse=$((mouse + 1))
      cmd="$cmd:to:$PX,$PY" ;;
    *_WHEEL) # 1-6 notches up (button 4) or down (button 5)
      point "${cmd%_*}"
      b=$((4 + RANDOM % 2))
      k=$((1 + RANDOM % 6))
      xdotool mousemove --sync "$PX" "$PY" click --repeat $k --delay 30 $b 2>/dev/null
      mouse=$((mouse + 1))
      cmd="$cmd:$PX,$PY:$b*$k" ;;
    *) xdotool key "$cmd" 2>/dev/null ;;
  esac
  # One line per command: number, command, dialogs closed so far, where the X focus is after it.
  say "$n $cmd $closed focus=$(where)"
  if [ -n "${STRESS_SHOTS:-}" ] && [ $((n % 20)) -eq 0 ]; then
    ffmpeg -loglevel error -y -f x11grab -video_size 1600x1000 -i "$DISPLAY" -frames:v 1 "$STRESS_SHOTS/$n.png"
  fi
  n=$((n + 1))
  if [ $((n % PROBE)) -eq 0 ]; then
    r=$(rss)
    [ -n "$r" ] && [ "$r" -gt "$rss_max" ] && rss_max=$r
    if probe; then
      say "PROBE ok after $n commands, rss ${r:-?} kB"
    else
      say "PROBE FAILED after $n commands: X focus $(where), windows: $(xdotool search --pid $gui --onlyvisible 2>/dev/null | tr '\n' ' ')"
      # Diagnosis only: move the X focus away and back, which makes the server send the main window a FocusIn.
      xdotool windowfocus --sync "$root" 2>/dev/null
      if probe; then say "  keys work again after the focus went through the root window"; else say "  keys still dead"; fi
      fail "keys stopped working after $n commands (see $KEYS)"
    fi
  fi
  sleep 0.$((RANDOM % 5))
done
kill -0 $gui 2>/dev/null || fail "chute-gui died after $n commands"
rss_last=$(rss)
[ -n "$rss_last" ] && [ "$rss_last" -gt "$rss_max" ] && rss_max=$rss_last
# The keys must still work at the end, and Ctrl+Q must quit.
probe || fail "keys stopped working at the end, after $n commands (X focus $(where))"
focus_main
xdotool key ctrl+q
for _ in $(seq 30); do kill -0 $gui 2>/dev/null || break; sleep 1; done
if kill -0 $gui 2>/dev/null; then
  echo "gui_stress: chute-gui did not quit on Ctrl+Q within 30 s; X focus $(where); its windows:" >&2
  for w in $(xdotool search --pid $gui --onlyvisible 2>/dev/null); do echo "  $w $(xdotool getwindowname $w)" >&2; done
  kill $gui
fi
wait $gui
rc=$?
echo "gui_stress: $n commands ($mouse with the mouse), $closed windows closed, $probes key probes passed;" \
  "RSS ${rss_first} kB at start, ${rss_last} kB at the end, max ${rss_max} kB; exit $rc"
exit $rc
